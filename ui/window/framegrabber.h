// A recording of the window in lockstep with simulated time: frame k is the state at exactly
// t0 + k * speed / fps, however slow the machine. The grabber holds the simulation's clock
// (SimulationWorker::setLockstep), steps it to each frame's time, waits until the window shows
// that state and the 3D view has rendered it (Qt3D's capture is asynchronous), composes the
// picture (the 3D view's rendered pixels painted into the widgets' picture) and hands it to the
// VideoEncoder, waiting for ffmpeg to take it before the next step. Nothing is dropped.
// A recording of the 3D view with the plots lays the window out for its size while it runs
// (recordedlayout.h): every shown plot whole, no scroll bar, the text of the plots (both axes),
// of the bar above them, of the timeline and of the 3D view's key 2 % of the frame's height,
// each legend and each side's ticks refitted to its plot before a frame is taken; and at a chosen size the area takes
// the frame's shape (the rest of the window stays empty meanwhile), so that the frame is filled
// without borders. The window's own layout comes back when it ends.
#pragma once

#include "core/files/recordedlayout.h"
#include "ui/recording/videorecorder.h"

#include <QFont>
#include <QList>
#include <QObject>
#include <QPointer>
#include <QSize>

#include <vector>

class QDockWidget;

namespace gyro::ui {

class MainWindow;
struct Snapshot;

class FrameGrabber final : public QObject {
    Q_OBJECT

public:
    FrameGrabber(MainWindow* window, const VideoSettings& settings);
    ~FrameGrabber() override;  // a recording not finished is cancelled (its part files removed)

    // Starts at the state the window shows; false with the reason when the file cannot be opened.
    bool start(WriteError* error);
    void stop();  // ends the video with the frames so far (finished follows)
    bool active() const { return m_active; }
    long frames() const;
    qint64 bytes() const;
    double nextFrameTime() const;  // s, simulated
    const VideoSettings& settings() const { return m_settings; }
    const WriteError& error() const;
    // "case2.mp4: 120 frames, 3.4 MB, t = 4.00 s"
    QString progressText() const;
    // The picture frame k shows: what `view` covers, the 3D view's pixels painted in.
    static QImage compose(MainWindow* window, VideoView view, const QImage& scene);
    // The plots the window shows (every plot, or presentation's choice).
    static int shownPlots(MainWindow* window);
    // The layout a recording of the 3D view with the plots at `settings` gives the window now:
    // text in the area's pixels for the frame's share, the grid that holds it. Given setAside,
    // an area too small with the controls panel beside it is laid out with the panel's width
    // too, and *setAside says so (the recording then hides the panel while it runs).
    static RecordedLayout layoutFor(MainWindow* window, const VideoSettings& settings, bool* setAside = nullptr);
    // Why a recording of the 3D view with the plots at `settings` cannot be laid out in the
    // window now, with the smallest size that works; empty where it can.
    static QString layoutRefusal(MainWindow* window, const VideoSettings& settings);
    // The layout in force while recording (textPixels 0: the window's own).
    const RecordedLayout& layout() const { return m_layout; }

signals:
    void progress();
    void finished(bool ok);  // error() says why not

private:
    void onShown(const Snapshot& s);
    void capture();
    void request();
    void end();
    void applyLayout(const RecordedLayout& layout);
    void restoreLayout();
    // The layout of an area of that size (the 3D view and the plots) for the frame of `settings`.
    static RecordedLayout layoutIn(QSize area, const VideoSettings& settings, int plots);
    // The controls panel, docked beside the 3D view and the plots; null when hidden or floating.
    static QDockWidget* besideControls(MainWindow* window);
    void giveBackControls();  // the panel set aside for the recording, back at its width
    void giveBackArea();      // the area's own shape
    bool m_controlsSetAside = false;
    int m_controlsWidth = 0;

    // The window's own look, put back at the end.
    struct PlotLook {
        QFont title, xLabel, yLabel, xTicks, yTicks, legend, y2Label, y2Ticks;
        QString y2Text;  // the right axis's label ("friction use")
        QSize minimum;
        int xTickCount = 5, yTickCount = 5, y2TickCount = 5;
        int legendWrap = 3;  // legend entries a row
    };
    std::vector<PlotLook> m_looks;
    std::vector<std::pair<QWidget*, QFont>> m_texts;  // the bar above the plots, the timeline, the 3D view's key
    std::vector<QSize> m_fittedSizes;                 // each plot's size when its legend and ticks were last fitted
    QSize m_sideMaximum[2];                           // the 3D view's and the plots' own, while the area is shaped
    bool m_shaped = false;
    // At a chosen size, the area of the frame's shape within its room; its layout.
    RecordedLayout shapeArea();
    void fitPlots();     // each shown plot's legend to its width (where that changed) and ticks to its height
    QList<int> m_splitSizes;
    std::vector<std::size_t> m_only;
    int m_onlyColumns = 0;
    int m_scrollPolicy = 0;  // Qt::ScrollBarPolicy of the plots' scroll area
    RecordedLayout m_layout;

    MainWindow* m_window;
    VideoSettings m_settings;
    VideoEncoder m_encoder;
    double m_t0 = 0;
    long m_k = 0;              // the frame to take next
    long m_last = -1;          // the last frame's index; -1: until stopped
    int m_generation = -1;     // a reset or another run ends the recording
    bool m_active = false;
    bool m_ended = false;      // the window and the simulation are given back
    bool m_requested = false;  // the step to the next frame's time is posted
    bool m_capturing = false;  // a 3D frame is being rendered for the picture
    bool m_waitingForEncoder = false;
    bool m_running = false;    // the window's last snapshot said the run plays
};

}  // namespace gyro::ui
