// Recording a video (run through xvfb-run: the 3D view needs GL). A recorded MP4 is what ffprobe
// says it should be (H.264, yuv420p, one frame per 1/fps of simulated time, the duration the
// run's), consecutive frames differ while the sphere rolls, the 3D view's pixels are in them, and
// each frame is the exact state at its time: the last frame equals a fresh picture of the state
// the recording stopped at. Bad options exit 2, a full disk 4, and no part file is left behind.
#include "ui/timeline/timeline.h"
#include "ui/window/framegrabber.h"
#include "ui/window/mainwindow.h"
#include "ui/plots/plotpanel.h"
#include "ui/recording/recorddialog.h"
#include "core/files/recordedlayout.h"
#include "ui/widgets/scenekey.h"
#include "windowsupport.h"

#include <qcustomplot.h>

#include <QAction>
#include <QComboBox>
#include <QDialog>
#include <QDockWidget>
#include <QDialogButtonBox>
#include <QDir>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QProcess>
#include <QPushButton>
#include <QScrollArea>
#include <QRegularExpression>
#include <QSplitter>
#include <QScrollBar>
#include <QTemporaryDir>
#include <QTimer>
#include <QtTest>

using namespace gyro;
using namespace gyro::ui;

namespace {

struct Result {
    int code = -1;
    QString out, err;
};

Result run(const QStringList& args, const QProcessEnvironment& env = QProcessEnvironment::systemEnvironment()) {
    QProcess p;
    p.setProcessEnvironment(env);
    p.start(GYROSPHERE_EXE, args);
    if (!p.waitForFinished(240000)) {
        p.kill();
        p.waitForFinished(5000);
        return {};
    }
    return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1, QString::fromUtf8(p.readAllStandardOutput()),
            QString::fromUtf8(p.readAllStandardError())};
}

// ffprobe's view of the video stream and the container.
QJsonObject probe(const QString& path) {
    QProcess p;
    p.start("ffprobe", {"-v", "error", "-count_frames", "-select_streams", "v:0", "-show_entries",
                        "stream=codec_name,pix_fmt,width,height,nb_read_frames,r_frame_rate:format=duration,format_name",
                        "-of", "json", path});
    if (!p.waitForFinished(120000)) return {};
    const QJsonObject all = QJsonDocument::fromJson(p.readAllStandardOutput()).object();
    QJsonObject out = all["streams"].toArray().first().toObject();
    out["duration"] = all["format"].toObject()["duration"].toString().toDouble();
    out["format_name"] = all["format"].toObject()["format_name"];
    return out;
}

// Pixels whose colour differs by more than 30 (sum over the channels) between a and b.
long changedPixels(const QImage& a, const QImage& b) {
    long n = 0;
    for (int y = 0; y < std::min(a.height(), b.height()); ++y)
        for (int x = 0; x < std::min(a.width(), b.width()); ++x) {
            const QRgb p = a.pixel(x, y), q = b.pixel(x, y);
            if (std::abs(qRed(p) - qRed(q)) + std::abs(qGreen(p) - qGreen(q)) + std::abs(qBlue(p) - qBlue(q)) > 30) ++n;
        }
    return n;
}

// Pixels near a colour (each channel within tolerance) in an area.
long pixelsNear(const QImage& image, const QColor& c, int tolerance, QRect area = {}) {
    if (area.isNull()) area = image.rect();
    long n = 0;
    for (int y = area.top(); y <= area.bottom(); ++y)
        for (int x = area.left(); x <= area.right(); ++x) {
            const QRgb p = image.pixel(x, y);
            if (std::abs(qRed(p) - c.red()) < tolerance && std::abs(qGreen(p) - c.green()) < tolerance &&
                std::abs(qBlue(p) - c.blue()) < tolerance)
                ++n;
        }
    return n;
}

QStringList partFiles(const QString& dir) {
    QStringList parts;
    for (const QString& f : QDir(dir).entryList(QDir::Files))
        if (f.contains(".part")) parts << f;
    return parts;
}

}  // namespace

class TestVideo : public QObject {
    Q_OBJECT

private slots:
    void commandLineVideoPassesFfprobe();
    void windowVideoHoldsThe3DView();
    void tenSecondsAtThirtyFramesIsThreeHundred();
    void framesAreTheExactStateAtTheirTimes();
    void gifForSlides();
    void badOptionsAreRefused_data();
    void badOptionsAreRefused();
    void unwritableFolderIsRefusedAndFullDiskExits4();
    void withoutFfmpegTheMenuSaysHowToInstallIt();
    void closingMidRecordingLeavesNoFile();
    void recordedLayoutRule();
    void recordedLayoutHoldsEveryPlot_data();
    void recordedLayoutHoldsEveryPlot();
    void recordDialogRefusesASizeTooSmall();
};

// 2 s of Case 2 at 30 frames/s: the robot rolls off along +x from the first instant.
void TestVideo::commandLineVideoPassesFfprobe() {
    QTemporaryDir dir;
    const QString mp4 = dir.filePath("case2.mp4");
    const Result r = run({"--preset", "case2", "--run-for", "2", "--video", mp4, "--video-fps", "30", "--video-size",
                          "640x360", "--video-view", "3d"});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    QVERIFY(partFiles(dir.path()).isEmpty());
    const QJsonObject info = probe(mp4);
    QCOMPARE(info["codec_name"].toString(), QString("h264"));
    QCOMPARE(info["pix_fmt"].toString(), QString("yuv420p"));
    QCOMPARE(info["width"].toInt(), 640);
    QCOMPARE(info["height"].toInt(), 360);
    QCOMPARE(info["r_frame_rate"].toString(), QString("30/1"));
    QCOMPARE(info["nb_read_frames"].toString().toInt(), 60);  // 2 s x 30 frames/s
    QVERIFY2(std::abs(info["duration"].toDouble() - 2.0) < 1e-3, qPrintable(QString::number(info["duration"].toDouble())));
    QVERIFY(info["format_name"].toString().contains("mp4"));

    const std::vector<QImage> frames = test::decodeVideo(mp4, QSize(640, 360));
    QCOMPARE(frames.size(), std::size_t(60));
    // Every frame is a new state: a repeated frame (one the recorder did not wait for) would be
    // the same picture as the one before.
    long fewest = 1L << 40;
    for (std::size_t k = 1; k < frames.size(); ++k) fewest = std::min(fewest, changedPixels(frames[k - 1], frames[k]));
    qInfo("fewest pixels changed between consecutive frames: %ld of %d", fewest, 640 * 360);
    QVERIFY2(fewest > 30, qPrintable(QString("two consecutive frames differ in only %1 pixels").arg(fewest)));
    // The 3D view's own pixels: the orange gyro-axis arrow is in every frame.
    for (std::size_t k : {std::size_t(0), std::size_t(30), std::size_t(59)})
        QVERIFY2(pixelsNear(frames[k], sceneColours().gyroAxis, 40) > 40, qPrintable(QString("frame %1 has no gyro axis").arg(k)));
}

// The whole window: its 3D area holds the rendered view (a widget grab alone leaves it flat).
void TestVideo::windowVideoHoldsThe3DView() {
    QTemporaryDir dir;
    const QString mp4 = dir.filePath("window.mp4");
    const Result r = run({"--preset", "case2", "--run-for", "0.5", "--video", mp4, "--video-fps", "10", "--video-size",
                          "1280x720", "--video-view", "window"});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    const QJsonObject info = probe(mp4);
    QCOMPARE(info["width"].toInt(), 1280);
    QCOMPARE(info["height"].toInt(), 720);
    QCOMPARE(info["nb_read_frames"].toString().toInt(), 5);
    const std::vector<QImage> frames = test::decodeVideo(mp4, QSize(1280, 720));
    QCOMPARE(frames.size(), std::size_t(5));
    // Beside the controls (about 330 px wide), left of the plots: the 3D view.
    const QRect view(340, 100, 300, 500);
    QVERIFY2(pixelsNear(frames.back(), sceneColours().gyroAxis, 40, view) > 40, "no gyro axis where the 3D view is");
}

// The numbers: a 10 s run at 30 frames/s is 300 frames and 10.0 s long (a small frame
// size keeps it quick: the frame count does not depend on it).
void TestVideo::tenSecondsAtThirtyFramesIsThreeHundred() {
    QCOMPARE(videoFrameCount(10, 30, 1), 300L);
    QCOMPARE(videoFrameCount(10, 30, 2), 150L);   // twice as fast: half the frames
    QCOMPARE(videoFrameCount(0.1, 30, 1), 3L);
    QCOMPARE(videoFrameCount(0.11, 30, 1), 4L);   // 0, 1/30, 2/30, 3/30 < 0.11
    QTemporaryDir dir;
    const QString mp4 = dir.filePath("ten.mp4");
    const Result r = run({"--preset", "case2", "--run-for", "10", "--video", mp4, "--video-size", "320x180", "--video-view", "3d"});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    const QJsonObject info = probe(mp4);
    QCOMPARE(info["nb_read_frames"].toString().toInt(), 300);
    QVERIFY2(std::abs(info["duration"].toDouble() - 10.0) < 1e-3, qPrintable(QString::number(info["duration"].toDouble())));
}

// In the window: each frame is taken at exactly t0 + k * speed / fps, and is the picture of that
// state. Recorded as PNG pictures (no encoder in between), the last one equals a picture of the
// state the recording stopped at, taken afresh.
void TestVideo::framesAreTheExactStateAtTheirTimes() {
    QTemporaryDir dir;
    MainWindow w(test::presetOptions("case2"));
    w.resize(1280, 800);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY2(w.scene()->rendersPixels(), "no GL here: run this test under xvfb-run");
    QTRY_VERIFY_WITH_TIMEOUT(w.scene()->framesDrawn() > 3, 15000);
    w.setSpeedIndex(9);
    w.simulation()->post([worker = w.worker()] { worker->runUntil(0.5); });
    QTRY_VERIFY_WITH_TIMEOUT(w.lastSnapshot().t >= 0.5 - 1e-12 && !w.lastSnapshot().running, 15000);
    const double t0 = w.lastSnapshot().t;

    VideoSettings s;
    s.path = dir.filePath("frames");
    s.format = VideoFormat::PngSequence;
    s.view = VideoView::Scene;
    s.fps = 25;
    s.speed = 0.5;  // half speed: 0.02 s of simulated time a frame
    s.duration = 0.4;
    WriteError error;
    QVERIFY(w.startRecording(s, &error));
    std::vector<double> shownAt;  // simulated time the window showed as each frame was taken
    connect(w.recording(), &FrameGrabber::progress, this, [&] { shownAt.push_back(w.lastSnapshot().t); });
    bool finished = false, ok = false;
    connect(&w, &MainWindow::recordingFinished, this, [&](bool good) {
        finished = true;
        ok = good;
    });
    QTRY_VERIFY_WITH_TIMEOUT(finished, 120000);
    QVERIFY(ok);
    QCOMPARE(shownAt.size(), std::size_t(20));  // 0.4 s at 0.02 s a frame
    for (std::size_t k = 0; k < shownAt.size(); ++k)
        QVERIFY2(std::abs(shownAt[k] - (t0 + static_cast<double>(k) * 0.02)) < 1e-12,
                 qPrintable(QString("frame %1 at t = %2").arg(k).arg(shownAt[k], 0, 'g', 17)));
    QTest::qWait(300);
    QVERIFY(!w.lastSnapshot().running);  // paused where it stopped, off lockstep
    QCOMPARE(w.lastSnapshot().t, shownAt.back());
    const QImage last(QDir(s.path).filePath("frame-00019.png"));
    QVERIFY(!last.isNull());
    test::captureFrame(w.scene());
    const QImage fresh = test::captureFrame(w.scene());
    // The picture less an odd column or row (4:2:0 video has even sides), pixel for pixel.
    QCOMPARE(last.size(), QSize(fresh.width() & ~1, fresh.height() & ~1));
    QCOMPARE(changedPixels(last, fresh.copy(last.rect()).convertToFormat(QImage::Format_RGB888)), 0L);
    // The clock is the window's again: Play runs on in real time.
    w.play();
    QTRY_VERIFY_WITH_TIMEOUT(w.lastSnapshot().t > shownAt.back() + 0.1, 10000);
}

void TestVideo::gifForSlides() {
    QTemporaryDir dir;
    const QString gif = dir.filePath("slide.gif");
    const Result r = run({"--preset", "case1", "--run-for", "1", "--video", gif, "--video-fps", "20", "--video-size",
                          "480x270", "--video-view", "3d"});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    QVERIFY2(partFiles(dir.path()).isEmpty(), qPrintable(partFiles(dir.path()).join(", ")));
    QCOMPARE(QDir(dir.path()).entryList(QDir::Files), QStringList{"slide.gif"});  // the first pass's files are gone
    const QJsonObject info = probe(gif);
    QCOMPARE(info["codec_name"].toString(), QString("gif"));
    QCOMPARE(info["nb_read_frames"].toString().toInt(), 20);
    QVERIFY2(std::abs(info["duration"].toDouble() - 1.0) < 0.011, qPrintable(QString::number(info["duration"].toDouble())));
}

void TestVideo::badOptionsAreRefused_data() {
    QTest::addColumn<QStringList>("args");
    QTest::addColumn<QString>("mustSay");
    const QStringList base{"--run-for", "1"};
    QTest::newRow("extension") << base + QStringList{"--video", "x.avi"} << "option --video: 'x.avi' is not allowed (allowed: a file ending in .mp4";
    QTest::newRow("fps-zero") << base + QStringList{"--video", "x.mp4", "--video-fps", "0"} << "option --video-fps: '0' is not allowed (allowed: a whole number of frames per second from 1 to 120";
    QTest::newRow("fps-fraction") << base + QStringList{"--video", "x.mp4", "--video-fps", "29.97"} << "option --video-fps: '29.97' is not allowed";
    QTest::newRow("speed-zero") << base + QStringList{"--video", "x.mp4", "--video-speed", "0"} << "option --video-speed: '0' is not allowed (allowed: simulated seconds per second of video, from 0.01 to 100";
    QTest::newRow("speed-word") << base + QStringList{"--video", "x.mp4", "--video-speed", "fast"} << "option --video-speed: 'fast' is not allowed";
    QTest::newRow("size-odd") << base + QStringList{"--video", "x.mp4", "--video-size", "1281x720"} << "option --video-size: '1281x720' is not allowed (allowed: WIDTHxHEIGHT in pixels, both even";
    QTest::newRow("size-small") << base + QStringList{"--video", "x.mp4", "--video-size", "8x8"} << "option --video-size: '8x8' is not allowed";
    QTest::newRow("size-shape") << base + QStringList{"--video", "x.mp4", "--video-size", "720p"} << "option --video-size: '720p' is not allowed";
    QTest::newRow("view") << base + QStringList{"--video", "x.mp4", "--video-view", "side"} << "option --video-view: 'side' is not allowed (allowed: window, 3d or 3d+plots";
    QTest::newRow("no-run-for") << QStringList{"--video", "x.mp4"} << "option --video needs --run-for S";
    QTest::newRow("fps-without-video") << base + QStringList{"--video-fps", "25"} << "option --video-fps needs --video FILE";
    QTest::newRow("with-screenshot") << base + QStringList{"--video", "x.mp4", "--screenshot", "x.png"} << "give --video or --screenshot, not both";
    QTest::newRow("plots-too-small") << base + QStringList{"--video", "x.mp4", "--video-size", "640x360", "--video-view", "3d+plots"}
                                     << "option --video-size: '640x360' is too small for --video-view 3d+plots (allowed: at least 808x454 for this shape";
    QTest::newRow("plots-too-narrow") << base + QStringList{"--video", "x.mp4", "--video-size", "720x720", "--video-view", "3d+plots"}
                                      << "option --video-size: '720x720' is too small for --video-view 3d+plots (allowed: at least 1046x720 for this height";
    QTest::newRow("headless") << QStringList{"--headless", "--video", "x.mp4"} << "option --video does not apply to a headless run: it belongs to the window";
}

void TestVideo::badOptionsAreRefused() {
    QFETCH(QStringList, args);
    QFETCH(QString, mustSay);
    QTemporaryDir dir;
    QDir::setCurrent(dir.path());
    const Result r = run(args);
    QCOMPARE(r.code, 2);
    QVERIFY2(r.err.contains(mustSay), qPrintable(r.err));
    QVERIFY(QDir(dir.path()).entryList(QDir::Files).isEmpty());
}

// A folder that does not exist is the path's fault (2, as for --csv); a disk that fills up
// while ffmpeg writes is the machine's (4), and the part file goes.
void TestVideo::unwritableFolderIsRefusedAndFullDiskExits4() {
    QTemporaryDir dir;
    Result r = run({"--run-for", "0.2", "--video", dir.filePath("missing/x.mp4")});
    QCOMPARE(r.code, 2);
    QVERIFY2(r.err.contains("option --video: cannot write '" + dir.filePath("missing/x.mp4") + "'"), qPrintable(r.err));

    const QString full = dir.filePath("full");
    QDir().mkpath(full);
    QProcess mount;
    mount.start("mount", {"-t", "tmpfs", "-o", "size=16k", "tmpfs", full});
    const bool mounted = mount.waitForFinished(10000) && mount.exitStatus() == QProcess::NormalExit && mount.exitCode() == 0;
    QVERIFY2(mounted, "mounting a small tmpfs needs root: run the tests as root (CI does)");
    r = run({"--preset", "case2", "--run-for", "2", "--video", full + "/x.mp4", "--video-size", "1280x720"});
    const QStringList left = QDir(full).entryList(QDir::Files);
    QProcess::execute("umount", {full});
    QCOMPARE(r.code, 4);
    QVERIFY2(r.err.contains("option --video: ffmpeg"), qPrintable(r.err));
    QVERIFY2(left.isEmpty(), qPrintable(left.join(", ")));
}

// Without ffmpeg on PATH: the menu item says how to install it; the command line refuses MP4
// with exit 4 and the same advice, and still records PNG pictures.
void TestVideo::withoutFfmpegTheMenuSaysHowToInstallIt() {
    const QByteArray path = qgetenv("PATH");
    qputenv("PATH", "/nonexistent");
    QVERIFY(ffmpegProgram().isEmpty());
    {
        MainWindow w(test::presetOptions("case2"));
        auto* action = w.findChild<QAction*>("record-video");
        QVERIFY(action);
        QVERIFY2(action->text().contains("apt-get install ffmpeg"), qPrintable(action->text()));
        QVERIFY(action->text().contains("PNG"));
    }
    qputenv("PATH", path);
    QVERIFY(!ffmpegProgram().isEmpty());

    QTemporaryDir dir;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert("PATH", "/nonexistent");
    Result r = run({"--run-for", "0.2", "--video", dir.filePath("x.mp4")}, env);
    QCOMPARE(r.code, 4);
    QVERIFY2(r.err.contains("ffmpeg is not installed") && r.err.contains("apt-get install ffmpeg"), qPrintable(r.err));
    QVERIFY(QDir(dir.path()).entryList(QDir::Files).isEmpty());
    r = run({"--run-for", "0.2", "--video", dir.filePath("frames") + "/", "--video-fps", "10", "--video-size", "320x180"}, env);
    QVERIFY2(r.code == 0, qPrintable(r.err));
    QCOMPARE(QDir(dir.filePath("frames")).entryList(QDir::Files),
             (QStringList{"frame-00000.png", "frame-00001.png"}));
    QCOMPARE(QImage(dir.filePath("frames/frame-00001.png")).size(), QSize(320, 180));
}

// A recording the window closes on is not a file: its part file goes.
void TestVideo::closingMidRecordingLeavesNoFile() {
    QTemporaryDir dir;
    {
        MainWindow w(test::presetOptions("case2"));
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QTRY_VERIFY_WITH_TIMEOUT(w.scene()->framesDrawn() > 3, 15000);
        VideoSettings s;
        s.path = dir.filePath("cut.mp4");
        WriteError error;
        QVERIFY(w.startRecording(s, &error));
        QTRY_VERIFY_WITH_TIMEOUT(w.recording()->frames() >= 3, 30000);
        QCOMPARE(partFiles(dir.path()), QStringList{"cut.mp4.part"});
        // Its progress gives no size while ffmpeg holds the file at 48 bytes.
        QVERIFY2(QRegularExpression("^cut\\.mp4: \\d+ frames, t = [0-9.]+ s$").match(w.recording()->progressText()).hasMatch(),
                 qPrintable(w.recording()->progressText()));
    }
    QVERIFY(QDir(dir.path()).entryList(QDir::Files).isEmpty());
}

// The rule by numbers: the plots' text is 2 % of the frame's height (10 px at least), and a
// plot's cell holds 24 text heights across and 10.5 down.
void TestVideo::recordedLayoutRule() {
    for (const auto& [w, h] : std::vector<std::pair<int, int>>{{1920, 1080}, {1280, 720}, {1366, 768}, {854, 480}}) {
        const RecordedLayout l = recordedLayout(w, h, kWindowPlots);
        QVERIFY2(l.fits(), qPrintable(QString("%1x%2").arg(w).arg(h)));
        QVERIFY(l.textPixels >= 0.02 * h && l.textPixels >= 10);
        QVERIFY(l.columns * l.rows >= kWindowPlots);
        QVERIFY((w - kSplitterHandle - l.sceneWidth) / l.columns >= kPlotWidthInText * l.textPixels);
        QVERIFY((h - plotBarHeight(l.textPixels)) / l.rows >= kPlotHeightInText * l.textPixels);
        QVERIFY(l.sceneWidth >= 320 && l.sceneWidth >= 0.25 * w);
    }
    const RecordedLayout hd = recordedLayout(1280, 720, kWindowPlots);
    QCOMPARE(hd.textPixels, 15);  // 14.4 px, rounded up
    QCOMPARE(hd.columns, 2);
    QCOMPARE(hd.rows, 4);
    // Four rows of 10.5 lines of 10 px under the bar need 454 px: the smallest 16:9 frame.
    QVERIFY(!recordedLayout(640, 360, kWindowPlots).fits());
    QCOMPARE(smallestRecordedSize(16, 9, kWindowPlots), (std::pair<int, int>(808, 454)));
    QVERIFY(recordedLayout(808, 454, kWindowPlots).fits());
    QVERIFY(!recordedLayout(806, 452, kWindowPlots).fits());
    QVERIFY(recordedSizeRefusal(1280, 720, kWindowPlots).empty());
    MainWindow w(test::presetOptions("case2"));
    QCOMPARE(static_cast<int>(w.plots()->plots().size()), kWindowPlots);  // the command line's count
}

void TestVideo::recordedLayoutHoldsEveryPlot_data() {
    QTest::addColumn<QSize>("window");  // empty: the area is sized to the frame, as the command line does
    QTest::addColumn<QSize>("frame");
    QTest::newRow("area 1280x720") << QSize() << QSize(1280, 720);
    QTest::newRow("area 854x480") << QSize() << QSize(854, 480);
    QTest::newRow("window 1900x1000, 1280x720") << QSize(1900, 1000) << QSize(1280, 720);
    QTest::newRow("window 1900x1000, 1920x1080") << QSize(1900, 1000) << QSize(1920, 1080);
    // As on the screen (no size): the 3D view and the plots of a laptop's window, which hold
    // every plot only with the controls panel's width (it steps aside while recording).
    QTest::newRow("window 1280x800, as on the screen") << QSize(1280, 800) << QSize();
    QTest::newRow("window 1600x1000, as on the screen") << QSize(1600, 1000) << QSize();
}

// A 3d+plots recording: while it runs every plot is whole inside the recorded area (no scroll
// bar, the titles' text inside each plot) and the plots' text is at least 2 % of the frame's
// height once scaled to it. At the end the window's own layout is back.
void TestVideo::recordedLayoutHoldsEveryPlot() {
    QFETCH(QSize, window);
    QFETCH(QSize, frame);
    const bool asOnScreen = !frame.isValid();
    QTemporaryDir dir;
    MainWindow w(test::presetOptions("case2"));
    w.resize(window.isValid() ? window : QSize(1600, 1000));
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QWidget* area = w.centralWidget();
    if (!window.isValid()) {
        for (int pass = 0; pass < 5 && area->size() != frame; ++pass) {
            w.resize(w.size() + frame - area->size());
            QTest::qWait(200);
        }
        QCOMPARE(area->size(), frame);
    }
    QTRY_VERIFY_WITH_TIMEOUT(w.scene()->framesDrawn() > 3 || !w.scene()->rendersPixels(), 15000);
    auto* scroll = w.plots()->findChild<QScrollArea*>();
    QVERIFY(scroll);
    const QFont before = w.plots()->plots()[0]->xAxis->tickLabelFont();

    VideoSettings s;
    s.path = dir.filePath("frames");
    s.format = VideoFormat::PngSequence;
    s.view = VideoView::SceneAndPlots;
    s.fps = 10;
    s.size = frame;
    s.duration = 0.5;  // five frames: paused after the first, it holds at the second
    WriteError error;
    auto* controls = w.findChild<QDockWidget*>("controls");
    const int controlsWidth = controls->width();
    auto* split = qobject_cast<QSplitter*>(area);
    QVERIFY(split);
    const QList<int> splitBefore = split->sizes();
    QVERIFY2(w.startRecording(s, &error),
             qPrintable(QString("%1x%2 area: %3").arg(area->width()).arg(area->height()).arg(error.message.c_str())));
    if (asOnScreen) frame = QSize(area->width() & ~1, area->height() & ~1);  // the area, as recorded
    QTRY_VERIFY_WITH_TIMEOUT(w.recording()->frames() >= 1, 60000);
    w.pause();
    QTRY_VERIFY_WITH_TIMEOUT(!w.lastSnapshot().running, 10000);
    QTest::qWait(300);
    QVERIFY(w.recording()->active());

    // The encoder scales the area to fit the frame (recorded pixel for pixel where they agree).
    const double scale = std::min(static_cast<double>(frame.width()) / area->width(),
                                  static_cast<double>(frame.height()) / area->height());
    const double least = 0.02 * frame.height();
    QVERIFY2(!scroll->verticalScrollBar()->isVisible() && scroll->verticalScrollBar()->maximum() == 0,
             qPrintable(QString("the plots scroll by %1 px").arg(scroll->verticalScrollBar()->maximum())));
    const QRect viewport(scroll->viewport()->mapTo(area, QPoint(0, 0)), scroll->viewport()->size());
    int shown = 0;
    for (QCustomPlot* plot : w.plots()->plots()) {
        if (!plot->isVisible()) continue;
        ++shown;
        auto* title = qobject_cast<QCPTextElement*>(plot->plotLayout()->element(0, 0));
        QVERIFY(title);
        const QRect at(plot->mapTo(area, QPoint(0, 0)), plot->size());
        QVERIFY2(area->rect().contains(at) && viewport.contains(at),
                 qPrintable(QString("'%1' at %2,%3 %4x%5 is cut (area %6x%7, viewport %8,%9 %10x%11)")
                                .arg(title->text())
                                .arg(at.x()).arg(at.y()).arg(at.width()).arg(at.height())
                                .arg(area->width()).arg(area->height())
                                .arg(viewport.x()).arg(viewport.y()).arg(viewport.width()).arg(viewport.height())));
        QVERIFY2(QFontMetrics(title->font()).horizontalAdvance(title->text()) <= plot->width(), qPrintable(title->text()));
        for (int i = 0; i < plot->legend->itemCount(); ++i) {
            if (!plot->legend->item(i)) continue;  // an empty cell of the legend's grid
            const QRect item = plot->legend->item(i)->outerRect();
            QVERIFY2(item.left() >= 0 && item.right() <= plot->width(),
                     qPrintable(QString("legend entry %1 of '%2' at %3..%4 in %5 px").arg(i).arg(title->text()).arg(item.left()).arg(item.right()).arg(plot->width())));
        }
        QVERIFY2(plot->axisRect()->height() >= 2 * title->font().pixelSize(),
                 qPrintable(QString("'%1' has %2 px for its data").arg(title->text()).arg(plot->axisRect()->height())));
        // The right side's label no longer than the side ("friction use" had run up into the legend).
        if (plot->yAxis2->visible() && !plot->yAxis2->label().isEmpty())
            QVERIFY2(QFontMetrics(plot->yAxis2->labelFont()).horizontalAdvance(plot->yAxis2->label()) <= plot->axisRect()->height(),
                     qPrintable(QString("'%1': its label '%2' is longer than its side, %3 px").arg(title->text(), plot->yAxis2->label()).arg(plot->axisRect()->height())));
        // The tick labels up each side apart (the friction use's eleven ran into one another).
        for (QCPAxis* axis : {plot->yAxis, plot->yAxis2}) {
            if (!axis->visible()) continue;
            int ticks = 0;
            for (double v : axis->tickVector()) ticks += axis->range().contains(v);
            const int needs = (ticks - 1) * QFontMetrics(axis->tickLabelFont()).height();
            QVERIFY2(needs <= plot->axisRect()->height(),
                     qPrintable(QString("'%1': %2 tick labels %3 px apart in all up a side %4 px high").arg(title->text()).arg(ticks).arg(needs).arg(plot->axisRect()->height())));
        }
        std::vector<QFont> fonts{title->font(), plot->xAxis->tickLabelFont(), plot->yAxis->tickLabelFont(),
                                 plot->xAxis->labelFont(), plot->yAxis->labelFont(), plot->legend->font()};
        if (plot->yAxis2->visible()) fonts.insert(fonts.end(), {plot->yAxis2->tickLabelFont(), plot->yAxis2->labelFont()});
        for (const QFont& f : fonts) {
            const double px = (f.pixelSize() > 0 ? f.pixelSize() : f.pointSizeF() * plot->logicalDpiY() / 72.0) * scale;
            QVERIFY2(px >= least - 1e-9, qPrintable(QString("'%1': text %2 px in the frame, under %3 px (%4 px in an area %5x%6)")
                                                        .arg(title->text()).arg(px).arg(least).arg(px / scale).arg(area->width()).arg(area->height())));
        }
    }
    QCOMPARE(shown, static_cast<int>(w.plots()->plots().size()));
    // The recording's progress on the status line before the run's read-outs, every label on the bar.
    auto* progress = w.statusBar()->findChild<QLabel*>("recording");
    auto* time = w.statusBar()->findChild<QLabel*>("statusTime");
    QVERIFY(progress && time && progress->isVisible());
    // A folder of pictures grows with each: its size is part of the progress (an MP4's is not
    // until ffmpeg has finished it).
    QVERIFY2(w.recording()->progressText().contains(QRegularExpression("frames, [0-9.]+ (KiB|MiB), t = ")), qPrintable(w.recording()->progressText()));
    QVERIFY2(progress->x() + progress->width() <= time->x(), qPrintable(QString("progress at %1, time at %2").arg(progress->x()).arg(time->x())));
    for (QLabel* l : w.statusBar()->findChildren<QLabel*>())
        QVERIFY2(!l->isVisible() || l->mapTo(w.statusBar(), QPoint(l->width(), 0)).x() <= w.statusBar()->width(), qPrintable(l->text()));
    // The bar above the plots, the timeline and the 3D view's key too (they were 10 px at 1080).
    for (QWidget* around : {w.plots()->toolbar(), static_cast<QWidget*>(w.timeline())}) {
        const double px = QFontInfo(around->font()).pixelSize() * scale;
        QVERIFY2(px >= least - 1e-9, qPrintable(QString("%1: text %2 px in the frame, under %3 px").arg(around->metaObject()->className()).arg(px).arg(least)));
    }
    qInfo("%dx%d area for a %dx%d frame: %d plots in %d columns, text %d px in the area, %.1f px in the frame",
          area->width(), area->height(), frame.width(), frame.height(), shown, w.plots()->columns(),
          w.plots()->plots()[0]->xAxis->tickLabelFont().pixelSize(),
          w.plots()->plots()[0]->xAxis->tickLabelFont().pixelSize() * scale);
    const QString pictures = qEnvironmentVariable("GYRO_TEST_PICTURES");
    if (!pictures.isEmpty()) {
        const QString tag = QString(QTest::currentDataTag()).replace(' ', '-').replace(',', "");
        FrameGrabber::compose(&w, VideoView::SceneAndPlots, test::captureFrame(w.scene()))
            .save(QDir(pictures).filePath("recorded-layout-" + tag + ".png"));
    }

    bool finished = false;
    connect(&w, &MainWindow::recordingFinished, this, [&] { finished = true; });
    w.play();
    QTRY_VERIFY_WITH_TIMEOUT(finished, 60000);
    const QImage first(QDir(s.path).filePath("frame-00000.png"));
    QCOMPARE(first.size(), frame);
    // The frame filled: no dark border along any edge (the area had been scaled into it with
    // its own shape, 142 px of border each side at 1920x1080 beside the controls panel).
    const auto border = [&](int x0, int y0, int dx, int dy, int n) {
        int dark = 0;
        for (int i = 0; i < n; ++i) dark += qGray(first.pixel(x0 + i * dx, y0 + i * dy)) < 48;
        return static_cast<double>(dark) / n;
    };
    for (const auto& [edge, share] : std::vector<std::pair<const char*, double>>{
             {"left", border(0, 0, 0, 1, first.height())}, {"right", border(first.width() - 1, 0, 0, 1, first.height())},
             {"top", border(0, 0, 1, 0, first.width())}, {"bottom", border(0, first.height() - 1, 1, 0, first.width())}})
        QVERIFY2(share < 0.05, qPrintable(QString("the %1 edge %2 % dark").arg(edge).arg(100 * share, 0, 'f', 1)));
    QCOMPARE(w.plots()->plots()[0]->xAxis->tickLabelFont(), before);  // the window's own look again
    QVERIFY(controls->isVisible());  // and its controls, as wide as before
    QTRY_VERIFY2(std::abs(controls->width() - controlsWidth) <= 2, qPrintable(QString("%1 px, %2 before").arg(controls->width()).arg(controlsWidth)));
    // The 3D view and the plots side by side as before (the frame's shape had kept the 3D view wider).
    QTRY_VERIFY2(split->sizes().size() == 2 && std::abs(split->sizes()[0] - splitBefore[0]) <= 2 && std::abs(split->sizes()[1] - splitBefore[1]) <= 2,
                 qPrintable(QString("%1 + %2 px, %3 + %4 before").arg(split->sizes().value(0)).arg(split->sizes().value(1)).arg(splitBefore[0]).arg(splitBefore[1])));
}

// File > Record Video: the 3D view with the plots at 640x360 is refused in the dialog, which
// stays open and names the smallest size that works; 1280x720 is taken.
void TestVideo::recordDialogRefusesASizeTooSmall() {
    MainWindow w(test::presetOptions("case2"));
    w.resize(1900, 1000);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QString said;
    bool stayedOpen = false;
    QTimer::singleShot(300, this, [&] {
        auto* dialog = qobject_cast<QDialog*>(QApplication::activeModalWidget());
        if (!dialog) return;
        auto* view = dialog->findChild<QComboBox*>("video-view");
        auto* size = dialog->findChild<QComboBox*>("video-size");
        auto* record = dialog->findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok);
        view->setCurrentIndex(view->findData(static_cast<int>(VideoView::SceneAndPlots)));
        size->setCurrentIndex(size->findText("640x360"));
        record->click();
        said = dialog->findChild<QLabel*>("video-refusal")->text();
        stayedOpen = dialog->isVisible();
        size->setCurrentIndex(size->findText("1280x720"));
        record->click();
        if (dialog->isVisible()) dialog->reject();  // refused again: the test fails, it does not hang
    });
    VideoSettings s;
    QVERIFY(askVideoSettings(&w, QDir::tempPath(), s,
                             [&w](const VideoSettings& asked) { return FrameGrabber::layoutRefusal(&w, asked); }));
    QVERIFY(stayedOpen);
    QVERIFY2(said.contains("640x360") && said.contains("808x454"), qPrintable(said));
    QCOMPARE(s.view, VideoView::SceneAndPlots);
    QCOMPARE(s.size, QSize(1280, 720));
}

QTEST_MAIN(TestVideo)
#include "test_video.moc"
