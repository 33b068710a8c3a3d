// The 3D view's paths on the floor (the contact's trail, a pinned run's path) under Xvfb, on a
// 1920x1080 screen: a known straight path across the line of sight through the contact point,
// seen from the view the window opens with, measured in a captured frame. Presenting (F11) it is
// at least 3 px wide, as a plot's line is, and in the normal window at least 2 px; in its own
// colour. The trail keeps at most its capacity of points however long the run.
#include "ui/scene/qt3dscene.h"
#include "ui/widgets/scenekey.h"
#include "ui/window/presentation.h"
#include "windowsupport.h"

#include <QDir>
#include <QScreen>
#include <QtTest>

#include <algorithm>
#include <cmath>

using namespace gyro;
using namespace gyro::ui;

namespace {

// Within a few levels of colour in every channel: the path's own pixels, not the edges blended
// with the floor (multisampling) nor the path seen through the translucent shell.
bool near(QRgb pixel, const QColor& colour) {
    return std::abs(qRed(pixel) - colour.red()) <= 24 && std::abs(qGreen(pixel) - colour.green()) <= 24 &&
           std::abs(qBlue(pixel) - colour.blue()) <= 24;
}

struct Width {
    int columns = 0;   // image columns the path crosses
    int least = 0;     // px: its thinnest crossing
    int median = 0;    // px
};

// A path running across the image (left to right): in every column, its pixels' vertical run.
Width measure(const QImage& image, const QColor& colour) {
    std::vector<int> runs;
    for (int x = 0; x < image.width(); ++x) {
        int run = 0, longest = 0;
        for (int y = 0; y < image.height(); ++y) {
            run = near(image.pixel(x, y), colour) ? run + 1 : 0;
            longest = std::max(longest, run);
        }
        if (longest > 0) runs.push_back(longest);
    }
    Width w;
    if (runs.empty()) return w;
    // The columns at the sphere's edge see the path partly behind the shell: the thinnest tenth
    // of the columns is left to that, the least of the rest is the path's width.
    std::sort(runs.begin(), runs.end());
    w.columns = static_cast<int>(runs.size());
    w.least = runs[runs.size() / 10];
    w.median = runs[runs.size() / 2];
    return w;
}

// A straight path through the contact point (the origin), 1.6 m long, square to the line of
// sight of a camera at azimuth deg: on the picture it runs from left to right.
std::vector<std::pair<double, double>> pathAcrossTheView(double azimuthDegrees) {
    const double a = qDegreesToRadians(azimuthDegrees);
    const double side[2] = {std::cos(a), std::sin(a)};  // the camera's right on the floor (cameracontroller.cpp)
    std::vector<std::pair<double, double>> path;
    for (int i = -800; i <= 800; ++i) path.emplace_back(1e-3 * i * side[0], 1e-3 * i * side[1]);
    return path;
}

}  // namespace

class TestScenePaths : public QObject {
    Q_OBJECT

private slots:
    void pathsAreWideEnoughToSee_data();
    void pathsAreWideEnoughToSee();
    void trailStaysWithinItsCapacity();
};

void TestScenePaths::pathsAreWideEnoughToSee_data() {
    QTest::addColumn<bool>("trail");
    QTest::addColumn<bool>("presenting");
    QTest::addColumn<int>("leastPixels");
    QTest::newRow("trail, normal window") << true << false << 2;
    QTest::newRow("trail, presenting") << true << true << 3;
    QTest::newRow("pinned path, normal window") << false << false << 2;
    QTest::newRow("pinned path, presenting") << false << true << 3;
}

void TestScenePaths::pathsAreWideEnoughToSee() {
    QFETCH(bool, trail);
    QFETCH(bool, presenting);
    QFETCH(int, leastPixels);
    QCOMPARE(QGuiApplication::primaryScreen()->geometry().size(), QSize(1920, 1080));
    MainWindow w(test::presetOptions("case2"));  // paused at t = 0, the sphere over the origin
    w.resize(1600, 980);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    auto* view = dynamic_cast<Qt3DSceneView*>(w.scene());
    QVERIFY2(view, "no GL here: run this test under xvfb-run");
    QTRY_VERIFY_WITH_TIMEOUT(view->framesDrawn() > 3, 15000);
    if (presenting) {
        w.presentation()->setPresenting(true);
        QTRY_COMPARE(w.geometry().size(), QSize(1920, 1080));
        QTest::qWait(600);  // the split between the 3D view and the plots
    }
    view->applyCameraPreset(CameraPreset::Follow);
    const auto path = pathAcrossTheView(view->cameraAzimuthDegrees());
    view->clearTrail();
    view->setReferencePath({});
    if (trail) {
        Snapshot s = w.lastSnapshot();
        s.newSamples.clear();
        for (const auto& [x, y] : path) {
            Sample sample = s.sample;
            sample.x[idx::r0] = x;
            sample.x[idx::r0 + 1] = y;
            s.newSamples.push_back(sample);
        }
        view->showSnapshot(s);
    } else {
        view->setReferencePath(path);
    }
    QTest::qWait(300);
    const QImage frame = test::captureFrame(view);
    QVERIFY(!frame.isNull());
    const QColor colour = trail ? sceneColours().trail : sceneColours().reference;
    const Width width = measure(frame, colour);
    const QString figures = QString("%1 px wide at the least, %2 px in the middle, over %3 of %4 columns; %5 mm on the "
                                    "floor; a %6x%7 view")
                                .arg(width.least)
                                .arg(width.median)
                                .arg(width.columns)
                                .arg(frame.width())
                                .arg(view->pathWidth() * 1e3, 0, 'f', 1)
                                .arg(frame.width())
                                .arg(frame.height());
    qInfo("%s: %s", QTest::currentDataTag(), qPrintable(figures));
    const QString picture = qEnvironmentVariable("GYRO_TEST_PICTURES", QDir::tempPath()) + "/scene-path-" +
                            QString(QTest::currentDataTag()).replace(QRegularExpression("[^a-z]+"), "-") + ".png";
    frame.save(picture);
    // The path crosses the whole picture but for the sphere.
    QVERIFY2(width.columns > frame.width() * 3 / 4, qPrintable(figures));
    QVERIFY2(width.least >= leastPixels, qPrintable(figures));
}

void TestScenePaths::trailStaysWithinItsCapacity() {
    MainWindow w(test::presetOptions("case2"));
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    auto* view = dynamic_cast<Qt3DSceneView*>(w.scene());
    QVERIFY2(view, "no GL here: run this test under xvfb-run");
    view->clearTrail();
    // Three and a half capacities of distinct points, as a long run gives them frame by frame.
    Snapshot s = w.lastSnapshot();
    const std::size_t total = 7 * Qt3DSceneView::kPathCapacity / 2, perFrame = 500;
    std::size_t most = 0;
    for (std::size_t k = 0; k < total; k += perFrame) {
        s.newSamples.clear();
        for (std::size_t i = k; i < k + perFrame; ++i) {
            Sample sample = s.sample;
            sample.x[idx::r0] = 1e-3 * static_cast<double>(i);
            s.newSamples.push_back(sample);
        }
        view->showSnapshot(s);
        most = std::max(most, view->trailPoints());
    }
    QVERIFY2(most <= Qt3DSceneView::kPathCapacity, qPrintable(QString::number(most)));
    QVERIFY(view->trailPoints() >= Qt3DSceneView::kPathCapacity / 2);  // the newest half at least stays
}

QTEST_MAIN(TestScenePaths)
#include "test_scenepaths.moc"
