// The layout of a recording of the 3D view with the plots, worked out for the size it is
// recorded at: the plots in a grid beside the 3D view, each one whole (no scroll bar), their text
// a share of the frame's height. Plain numbers, no Qt: the command line checks --video-size with
// the same rule the window lays itself out by.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

namespace gyro {

// The plots' text: 2 % of the frame's height, and never below 10 px (smaller tick labels do not
// survive a video's compression).
inline constexpr double kRecordedTextShare = 0.02;
inline constexpr int kRecordedTextMinimum = 10;  // px
// A plot's room in units of its text's size: the longest title across ("Angular momentum H
// about the contact" is 23 text heights wide in bold DejaVu Sans), and the title, the legend's
// row, the tick labels and the axis label above and below a data area of about four lines.
inline constexpr double kPlotWidthInText = 24;
inline constexpr double kPlotHeightInText = 10.5;
// Fixed parts, px: the bar over the plots (time window, freeze), the splitter's handle, and the
// 3D view's narrowest (its own minimum, and a quarter of the width so that it stays a view).
inline constexpr int kPlotBarHeight = 34;
// The bar's height with its text at the plots' size (recorded, it takes their text).
inline int plotBarHeight(int textPixels) { return std::max(kPlotBarHeight, 2 * textPixels); }
inline constexpr int kSplitterHandle = 6;
inline constexpr int kSceneMinimumWidth = 320;
inline constexpr double kSceneMinimumShare = 0.25;
inline constexpr double kScenePreferredShare = 0.45;
// The window's plots: six time plots, the contact's path and the gyro-axis tip's trace.
inline constexpr int kWindowPlots = 8;

struct RecordedLayout {
    int textPixels = 0;   // of the plots' text, in the area's pixels
    int columns = 0;      // of the plot grid; 0: the plots do not fit
    int rows = 0;
    int sceneWidth = 0;   // px of the area for the 3D view's column; the plots have the rest
    bool fits() const { return columns > 0; }
};

// The plots' text in pixels of a frame `frameHeight` high.
inline int recordedTextPixels(int frameHeight) {
    return std::max(kRecordedTextMinimum, static_cast<int>(std::ceil(kRecordedTextShare * frameHeight - 1e-9)));
}

// The grid for `plots` plots with text of textPixels in an area of width x height px: of the
// column counts that hold every plot whole, the one with the most room to spare; the 3D view
// gets its preferred share of the width, less where the plots need it.
inline RecordedLayout recordedLayout(int width, int height, int textPixels, int plots) {
    RecordedLayout best;
    best.textPixels = textPixels;
    if (plots < 1) return best;
    const double needWidth = kPlotWidthInText * textPixels, needHeight = kPlotHeightInText * textPixels;
    const int sceneLeast = std::max(kSceneMinimumWidth, static_cast<int>(std::ceil(kSceneMinimumShare * width)));
    double bestRoom = 0;
    for (int columns = 1; columns <= std::min(plots, 4); ++columns) {
        const int rows = (plots + columns - 1) / columns;
        const int sceneMost = width - kSplitterHandle - static_cast<int>(std::ceil(columns * needWidth));
        if (sceneMost < sceneLeast) continue;
        const int scene = std::clamp(static_cast<int>(std::lround(kScenePreferredShare * width)), sceneLeast, sceneMost);
        const double cellWidth = static_cast<double>(width - kSplitterHandle - scene) / columns;
        const double cellHeight = static_cast<double>(height - plotBarHeight(textPixels)) / rows;
        if (cellHeight < needHeight) continue;
        const double room = std::min(cellWidth / needWidth, cellHeight / needHeight);
        if (room > bestRoom) {
            bestRoom = room;
            best.columns = columns;
            best.rows = rows;
            best.sceneWidth = scene;
        }
    }
    return best;
}

// The layout of a frame recorded at its own size.
inline RecordedLayout recordedLayout(int width, int height, int plots) {
    return recordedLayout(width, height, recordedTextPixels(height), plots);
}

// The smallest frame of width:height's shape (even sides, up to 7680x4320), at least `from`
// high, that holds the layout; {0, 0} when no frame of that shape does (too narrow for the plots
// beside the view). The text's whole pixels make the rule hold in bands of sizes: a frame that
// fails may lie above one that holds, so a proposal starts at the refused frame's height.
inline std::pair<int, int> smallestRecordedSize(int width, int height, int plots, int from = 16) {
    for (int h = std::max(16, from + from % 2); h <= 4320; h += 2) {
        int w = static_cast<int>(std::lround(static_cast<double>(h) * width / height));
        w += w % 2;
        if (w > 7680) break;
        if (recordedLayout(w, h, plots).fits()) return {w, h};
    }
    return {0, 0};
}

// The smallest width of a frame `height` high, at least `from` wide, that holds the layout; 0
// when none does (too low for the plots' rows).
inline int smallestRecordedWidth(int height, int plots, int from = 16) {
    for (int w = std::max(16, from + from % 2); w <= 7680; w += 2)
        if (recordedLayout(w, height, plots).fits()) return w;
    return 0;
}

// The frame to propose in place of width x height when that one does not hold the layout: the
// smallest of its shape, else the narrowest at its height, else the smallest of 16:9.
struct ProposedSize {
    int width = 0, height = 0;
    enum class Kind { SameShape, SameHeight, Widescreen } kind = Kind::SameShape;
};
inline ProposedSize proposedRecordedSize(int width, int height, int plots) {
    if (const auto shaped = smallestRecordedSize(width, height, plots, height); shaped.first > 0)
        return {shaped.first, shaped.second, ProposedSize::Kind::SameShape};
    if (const int w = smallestRecordedWidth(height, plots, width); w > 0) return {w, height, ProposedSize::Kind::SameHeight};
    const auto wide = smallestRecordedSize(16, 9, plots);
    return {wide.first, wide.second, ProposedSize::Kind::Widescreen};
}

// The command line's words for a frame too small for the 3D view with the plots; empty where it
// holds them.
inline std::string recordedSizeRefusal(int width, int height, int plots) {
    if (recordedLayout(width, height, plots).fits()) return {};
    const ProposedSize p = proposedRecordedSize(width, height, plots);
    const char* of = p.kind == ProposedSize::Kind::SameShape    ? "this shape"
                     : p.kind == ProposedSize::Kind::SameHeight ? "this height"
                                                                 : "16:9";
    return "option --video-size: '" + std::to_string(width) + "x" + std::to_string(height) +
           "' is too small for --video-view 3d+plots (allowed: at least " + std::to_string(p.width) + "x" +
           std::to_string(p.height) + " for " + of +
           ", so that every plot is whole beside the 3D view with its text 2 % of the frame's height; or --video-view 3d)";
}

}  // namespace gyro
