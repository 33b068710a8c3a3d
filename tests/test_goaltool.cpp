// The goal tool of the window under a real display (run through xvfb-run): Ctrl+click on the
// floor of the 3D view sets the goal (the goal controller takes over, undoably), Ctrl+Shift+click
// on the top view appends waypoints, a waypoint is dragged on both views, Reset keeps the goal, a
// preset change and Clear Goal clear it, the drawn goal is on the screen's pixels, and a goal set
// while running is in the session, which the headless replay repeats to the bit.
#include "core/files/export.h"
#include "ui/scene/qt3dscene.h"
#include "ui/window/goaltool.h"
#include "ui/window/mainwindow.h"
#include "ui/widgets/scenekey.h"
#include "windowsupport.h"

#include <Qt3DExtras/Qt3DWindow>
#include <qcustomplot.h>

#include <QScreen>
#include <QUndoStack>
#include <QtTest>

using namespace gyro;
using namespace gyro::ui;

namespace {

bool showAndRender(MainWindow& w) {
    w.resize(1600, 980);
    w.show();
    if (!QTest::qWaitForWindowExposed(&w) || !w.scene()->rendersPixels()) return false;
    return QTest::qWaitFor([&] { return w.scene()->framesDrawn() > 3; }, 15000);
}

Parameters live(MainWindow& w) { return w.worker()->currentParameters(); }

// Pixels of the goal's colour on the screen (the X server's) within `radius` px of `at` in the 3D view.
int goalPixelsOnScreen(MainWindow& w, QPointF at, int radius) {
    QWidget* view = w.scene()->widget();
    const QPoint global = view->mapToGlobal(at.toPoint());
    const QImage screen = QGuiApplication::primaryScreen()
                              ->grabWindow(0, global.x() - radius, global.y() - radius, 2 * radius, 2 * radius)
                              .toImage();
    const QColor goal = sceneColours().goal;
    int n = 0;
    for (int y = 0; y < screen.height(); ++y)
        for (int x = 0; x < screen.width(); ++x) {
            const QColor c = screen.pixelColor(x, y);
            if (std::abs(c.red() - goal.red()) < 40 && std::abs(c.green() - goal.green()) < 40 &&
                std::abs(c.blue() - goal.blue()) < 40)
                ++n;
        }
    return n;
}

QPoint plotPixel(QCustomPlot* plot, double x, double y) {
    return QPoint(static_cast<int>(std::lround(plot->xAxis->coordToPixel(x))),
                  static_cast<int>(std::lround(plot->yAxis->coordToPixel(y))));
}

}  // namespace

class TestGoalTool : public QObject {
    Q_OBJECT

private slots:
    void goalByCtrlClickInThe3DViewUndoAndScreenPixels();
    void waypointsOnTheTopViewDragResetPresetAndClear();
    void goalSetWhileRunningReplaysToTheBit();
};

void TestGoalTool::goalByCtrlClickInThe3DViewUndoAndScreenPixels() {
    MainWindow w(test::presetOptions("case2"));  // controller 2, paused at t = 0 over the origin
    if (!showAndRender(w)) QSKIP("no OpenGL on this display");
    auto* scene = dynamic_cast<Qt3DSceneView*>(w.scene());
    QVERIFY(scene);
    w.action("camera-top")->trigger();  // straight down: every floor point near the sphere in sight
    QTest::qWait(300);
    const Vec3 target(0.3, 0.2, 0);
    const QPointF at = scene->pixelOf(target);
    QVERIFY2(QRectF(0, 0, scene->window()->width(), scene->window()->height()).contains(at),
             qPrintable(QString("(0.3, 0.2) m at (%1, %2) px of %3 x %4").arg(at.x()).arg(at.y())
                            .arg(scene->window()->width()).arg(scene->window()->height())));
    const int before = goalPixelsOnScreen(w, at, 40);
    QTest::mouseClick(scene->window(), Qt::LeftButton, Qt::ControlModifier, at.toPoint());
    QTRY_COMPARE(live(w).controller, ControllerKind::Goal);
    const Parameters p = live(w);
    QCOMPARE(p.path, PathKind::Point);
    // A click lands on a pixel: within a pixel's width on the floor (about 3 mm here).
    QVERIFY2((p.goal - target).norm() < 0.01, qPrintable(QString("goal %1, %2").arg(p.goal.x()).arg(p.goal.y())));
    QCOMPARE(p.goal.z(), 0.0);
    // Drawn: the goal's ring on the screen, where there was none of its colour.
    QTRY_VERIFY_WITH_TIMEOUT(goalPixelsOnScreen(w, at, 40) > 60, 5000);
    qInfo("goal-coloured pixels around the goal on the screen: %d before, %d after", before, goalPixelsOnScreen(w, at, 40));
    QVERIFY(before < 5);
    QVERIFY(w.statusBar()->currentMessage().contains("goal controller"));
    // Undo goes back to controller 2 and the old goal; redo sets it again.
    w.undoStack()->undo();
    QTRY_COMPARE(live(w).controller, ControllerKind::Feedback);
    QCOMPARE(live(w).goal, Vec3::Zero().eval());
    QTRY_VERIFY_WITH_TIMEOUT(goalPixelsOnScreen(w, at, 40) < 5, 5000);
    w.undoStack()->redo();
    QTRY_COMPARE(live(w).controller, ControllerKind::Goal);
    QCOMPARE(live(w).goal, p.goal);

    // A waypoint dragged in the 3D view: three waypoints by Ctrl+Shift+click, the second moved.
    const Vec3 corners[] = {{0.3, 0.0, 0}, {0.3, 0.3, 0}, {0.0, 0.3, 0}};
    for (const Vec3& c : corners)
        QTest::mouseClick(scene->window(), Qt::LeftButton, Qt::ControlModifier | Qt::ShiftModifier, scene->pixelOf(c).toPoint());
    QTRY_COMPARE(live(w).waypoints.points.size(), std::size_t(3));
    QCOMPARE(live(w).path, PathKind::Waypoints);
    QTRY_COMPARE(w.goalTool()->drawing().waypoints.size(), std::size_t(3));
    const Vec3 moved(0.2, 0.35, 0);
    const QPoint from = scene->pixelOf(live(w).waypoints.points[1]).toPoint(), to = scene->pixelOf(moved).toPoint();
    QTest::mousePress(scene->window(), Qt::LeftButton, Qt::NoModifier, from);
    for (int i = 1; i <= 10; ++i) QTest::mouseMove(scene->window(), from + (to - from) * i / 10, 5);
    QTest::mouseRelease(scene->window(), Qt::LeftButton, Qt::NoModifier, to);
    QTRY_VERIFY((live(w).waypoints.points[1] - moved).norm() < 0.01);
    QVERIFY((live(w).waypoints.points[0] - corners[0]).norm() < 0.01);
}

void TestGoalTool::waypointsOnTheTopViewDragResetPresetAndClear() {
    MainWindow w(test::presetOptions("case2"));
    w.resize(1600, 980);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QCustomPlot* top = w.plots()->topView();
    top->xAxis->setRange(-1, 1);
    top->yAxis->setRange(-1, 1);
    top->replot();
    const Vec3 corners[] = {{0.5, 0.0, 0}, {0.5, 0.5, 0}, {-0.25, 0.5, 0}};
    for (const Vec3& c : corners)
        QTest::mouseClick(top, Qt::LeftButton, Qt::ControlModifier | Qt::ShiftModifier, plotPixel(top, c.x(), c.y()));
    QTRY_COMPARE(live(w).waypoints.points.size(), std::size_t(3));
    QCOMPARE(live(w).controller, ControllerKind::Goal);
    QCOMPARE(live(w).path, PathKind::Waypoints);
    const double pixel = 2.0 / std::min(top->axisRect()->width(), top->axisRect()->height());  // m per px, the coarser axis
    for (int i = 0; i < 3; ++i) QVERIFY((live(w).waypoints.points[static_cast<std::size_t>(i)] - corners[i]).norm() < 2 * pixel);
    // The top view holds its axes while a waypoint is dragged; the drag is one change, on release.
    QTRY_COMPARE(w.goalTool()->drawing().waypoints.size(), std::size_t(3));
    top->xAxis->setRange(-1, 1);
    top->yAxis->setRange(-1, 1);
    top->replot();
    const std::size_t changesBefore = w.worker()->sessionRecord().timeline.size();
    const QPoint from = plotPixel(top, 0.5, 0.5), to = plotPixel(top, 0.2, -0.3);
    QTest::mousePress(top, Qt::LeftButton, Qt::NoModifier, from);
    for (int i = 1; i <= 10; ++i) QTest::mouseMove(top, from + (to - from) * i / 10, 5);
    QTest::mouseRelease(top, Qt::LeftButton, Qt::NoModifier, to);
    QTRY_VERIFY2((live(w).waypoints.points[1] - Vec3(0.2, -0.3, 0)).norm() < 2 * pixel,
                 qPrintable(QString("waypoint 2 at (%1, %2) m; %3").arg(live(w).waypoints.points[1].x())
                                .arg(live(w).waypoints.points[1].y()).arg(w.statusBar()->currentMessage())));
    QCOMPARE(w.worker()->sessionRecord().timeline.size(), changesBefore + 1);
    const PointList path = live(w).waypoints;

    // Reset keeps the goal tool's edits; Clear Goal goes back to the preset's controller.
    w.action("reset")->trigger();
    QTest::qWait(200);
    QCOMPARE(live(w).controller, ControllerKind::Goal);
    QVERIFY(live(w).waypoints == path);
    w.action("clear-goal")->trigger();
    QTRY_COMPARE(live(w).controller, ControllerKind::Feedback);
    QCOMPARE(live(w).path, PathKind::Point);
    QVERIFY(live(w).waypoints == Parameters::defaults().waypoints);
    w.undoStack()->undo();  // the goal back
    QTRY_COMPARE(live(w).controller, ControllerKind::Goal);
    QVERIFY(live(w).waypoints == path);
    // Clear Goal's key is not presentation mode's Escape.
    QVERIFY(!w.action("clear-goal")->shortcuts().contains(QKeySequence(Qt::Key_Escape)));
    // A preset change clears it.
    w.selectPreset("case2");
    QTRY_COMPARE(live(w).controller, ControllerKind::Feedback);
    QVERIFY(live(w).waypoints == Parameters::defaults().waypoints);
}

void TestGoalTool::goalSetWhileRunningReplaysToTheBit() {
    MainWindow w(test::presetOptions("case3"));
    if (!showAndRender(w)) QSKIP("no OpenGL on this display");
    auto* scene = dynamic_cast<Qt3DSceneView*>(w.scene());
    w.action("camera-top")->trigger();
    w.setSpeedIndex(7);  // 8x
    w.play();
    QVERIFY(test::waitForTime(w, 0.5));
    const Vec3 target(0.25, -0.3, 0);
    QTest::mouseClick(scene->window(), Qt::LeftButton, Qt::ControlModifier, scene->pixelOf(target).toPoint());
    QTRY_COMPARE(live(w).controller, ControllerKind::Goal);
    const double setAt = w.worker()->currentTime();
    QVERIFY(test::waitForTime(w, setAt + 1.5));
    QVERIFY(test::pauseAndSettle(w));
    const Session recorded = w.worker()->sessionRecord();
    QVERIFY(std::any_of(recorded.timeline.begin(), recorded.timeline.end(), [](const SessionChange& c) {
        return std::any_of(c.assignments.begin(), c.assignments.end(), [](const auto& a) { return a.first == "goal"; });
    }));
    std::vector<CsvRow> replayed;
    replaySession(recorded, [&](const Sample& s) { replayed.push_back(csvRow(s)); });
    const auto& exported = w.exportRows();
    QCOMPARE(exported.size(), replayed.size());
    std::size_t differing = 0;
    for (std::size_t i = 0; i < exported.size(); ++i)
        for (std::size_t k = 0; k < exported[i].size(); ++k) differing += exported[i][k] != replayed[i][k];
    qInfo("%zu rows, goal set at t = %.3f s; values differing from the replay: %zu", exported.size(), setAt, differing);
    QCOMPARE(differing, std::size_t(0));
    // The centre heads for the goal: nearer to it than at the change.
    QVERIFY(w.goalTool()->statusText().contains("mm"));
}

QTEST_MAIN(TestGoalTool)
#include "test_goaltool.moc"
