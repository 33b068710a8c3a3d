// Presentation mode and the text size of the window. View > Presentation (F11) shows the window
// full screen for a projector: the controls panel hidden (F9 brings it back), one, two or four
// chosen plots beside the 3D view and its key, and text and lines sized for the back of a
// lecture hall (at 1920x1080: text 30 px, plot lines at least 3 px). All the
// hall sees is scaled together: the menus, the plots' bar, the controls panel, the status line.
// A change made in the controls panel is named in a caption over the 3D view for a few
// seconds ("mu = 0.02 (was 0.8)"). Escape or F11 leaves it.
// Ctrl + and Ctrl - make text and lines larger or smaller, in the normal window too.
#pragma once

#include <QList>
#include <QRect>
#include <QFont>
#include <QObject>

#include <vector>

class QAction;
class QDockWidget;
class QLabel;
class QMainWindow;
class QMenu;
class QTimer;
class QWidget;

namespace gyro::ui {

class PlotPanel;

class Presentation final : public QObject {
    Q_OBJECT

public:
    // The text of `scaled` (the status bar, the 3D view's key) and of every plot follows the size;
    // `detail` (the status line's numerical diagnostics) makes room for it while presenting.
    Presentation(QMainWindow* window, QDockWidget* controls, PlotPanel* plots, std::vector<QWidget*> scaled,
                 std::vector<QWidget*> detail);

    void addActions(QMenu* view);  // Presentation, Show Controls, text size, the plots to present
    // A window made later (the Events dialog): its text follows the size too, from now on.
    void adopt(QWidget* window);
    void setPresenting(bool on);
    bool presenting() const { return m_presenting; }
    void setZoom(double zoom);  // 1: the normal size; clamped to [kMinZoom, kMaxZoom]
    double zoom() const { return m_zoom; }
    void zoomBy(int steps);     // Ctrl + (1) and Ctrl - (-1): a step is a factor kZoomStep
    // The plots presentation shows (indices of PlotPanel::plots()), at most four, in order.
    void setPresentedPlots(const std::vector<std::size_t>& plots);
    const std::vector<std::size_t>& presentedPlots() const { return m_presented; }
    // The pixel size of presentation's text now (what a projector shows).
    int textPixels() const;
    // While presenting: names a change over the 3D view for kCaptionMs (a parameter's edit).
    void showCaption(const QString& text);
    QLabel* caption() const { return m_caption; }
    static constexpr int kCaptionMs = 5000;
    // While a recording lays the plots out for its frame, it sizes their text: a plot's resize
    // leaves their titles and legends as they are (it had put the window's back mid-recording).
    void holdPlotText(bool held) { m_plotTextHeld = held; }

    static constexpr double kZoomStep = 1.15;
    static constexpr double kMinZoom = 0.5, kMaxZoom = 2.5;
    static constexpr int kPresentationTextAt1080 = 30;  // px: a line's ink, ascender to descender, about as high

signals:
    // The factor the plots' pens are scaled by now (1: the normal window), for the 3D view's paths.
    void lineScaleChanged(double scale);

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;  // a plot resized: its text fitted anew

private:
    void apply();  // fonts and pens of every plot and scaled widget, for the mode and zoom
    void remember();
    double screenScale() const;  // the screen's height over 1080

    QMainWindow* m_window;
    QDockWidget* m_controls;
    PlotPanel* m_plots;
    std::vector<QWidget*> m_scaled;
    std::vector<QWidget*> m_detail;
    bool m_presenting = false;
    bool m_plotTextHeld = false;
    double m_zoom = 1;
    std::vector<std::size_t> m_presented{1, 6};  // the nutation and the path of the contact
    QAction* m_presentAction = nullptr;
    QAction* m_leaveAction = nullptr;
    std::vector<QAction*> m_plotActions;
    // What the normal window had, to go back to.
    bool m_controlsWereVisible = true;
    QRect m_geometry;
    QList<int> m_splitSizes;  // the 3D view's and the plots' widths
    bool m_wasMaximized = false;
    struct PlotLook {
        QFont title, xLabel, yLabel, xTicks, yTicks, legend;
        std::vector<double> pens;  // every plottable's pen width
    };
    std::vector<PlotLook> m_looks;
    std::vector<QFont> m_titleFonts, m_legendFonts;  // each plot's as apply() sets them: fitting starts from them
    std::vector<int> m_tickCounts;  // each plot's tick count as apply() sets it: the most that fitting leaves
    std::vector<QFont> m_scaledFonts;
    QFont m_tooltipFont;  // the desktop's
    QLabel* m_caption = nullptr;
    QTimer* m_captionTimer = nullptr;
    void placeCaption();
    void fitPlotText();
    bool coversTheScreen() const;  // the window, frame and all, is the screen
    void fitPlotText(QCustomPlot* plot, std::size_t k);
    void fitControls();
    void restoreControls();
    int m_controlsWidth = 0;   // px: the controls panel's width before presenting
    int m_scrollMinimum = -1;  // px: its scroll area's least width then
};

}  // namespace gyro::ui
