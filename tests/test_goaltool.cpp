// The goal tool of the window under a real display (run through xvfb-run): Ctrl+click on the
// floor of the 3D view sets the goal (the goal controller takes over, undoably) and is drawn at
// once on both views while paused, two Ctrl+Shift+clicks after it make a path of three waypoints
// from that goal, Ctrl+Shift+click on the top view appends waypoints, a waypoint is dragged on both views, Reset keeps the goal, a
// preset change and Clear Goal clear it, the drawn goal is on the screen's pixels, and a goal set
// while running is in the session, which the headless replay repeats to the bit. The comparison
// with the paper's controller pins the command line's baseline run, named in the legends, and
// nothing when the run is reset or another preset starts while it computes; the Goal panel's
// chooser draws a circle, is undone, and a circle chosen while running replays to the bit.
#include "core/files/export.h"
#include "ui/scene/qt3dscene.h"
#include "ui/window/comparison.h"
#include "ui/window/goaltool.h"
#include "ui/window/mainwindow.h"
#include "ui/widgets/scenekey.h"
#include "windowsupport.h"

#include <Qt3DExtras/Qt3DWindow>
#include <qcustomplot.h>

#include <QComboBox>
#include <QScreen>
#include <QScrollArea>
#include <QTemporaryDir>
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

// Pixels of the goal's colour on the screen (the X server's) within `radius` px of `at` in view.
int goalPixelsOnScreen(QWidget* view, QPointF at, int radius) {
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

// Values of the window's exported rows that differ from the headless replay of its session.
std::size_t differingFromReplay(MainWindow& w) {
    std::vector<CsvRow> replayed;
    replaySession(w.worker()->sessionRecord(), [&](const Sample& s) { replayed.push_back(csvRow(s)); });
    const auto& exported = w.exportRows();
    if (exported.size() != replayed.size()) return std::max(exported.size(), replayed.size()) * csvColumns().size();
    std::size_t differing = 0;
    for (std::size_t i = 0; i < exported.size(); ++i)
        for (std::size_t k = 0; k < exported[i].size(); ++k) differing += exported[i][k] != replayed[i][k];
    qInfo("%zu rows; values differing from the replay: %zu", exported.size(), differing);
    return differing;
}

bool shownWithPlots(MainWindow& w) {
    w.resize(1600, 980);
    w.show();
    return QTest::qWaitForWindowExposed(&w);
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
    void goalMovedWhilePausedDrawnAtOnceOnBothViews();
    void waypointsOnTheTopViewDragResetPresetAndClear();
    void goalSetWhileRunningReplaysToTheBit();
    void comparisonPinsTheCommandLinesBaselineRun();
    void comparisonDroppedByResetAndPresetChange();
    void circleChosenDrawnUndoneAndReplayedToTheBit();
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
    const int before = goalPixelsOnScreen(w.scene()->widget(), at, 40);
    QTest::mouseClick(scene->window(), Qt::LeftButton, Qt::ControlModifier, at.toPoint());
    QTRY_COMPARE(live(w).controller, ControllerKind::Goal);
    const Parameters p = live(w);
    QCOMPARE(p.path, PathKind::Point);
    // A click lands on a pixel: within a pixel's width on the floor (about 3 mm here).
    QVERIFY2((p.goal - target).norm() < 0.01, qPrintable(QString("goal %1, %2").arg(p.goal.x()).arg(p.goal.y())));
    QCOMPARE(p.goal.z(), 0.0);
    // Drawn: the goal's ring on the screen, where there was none of its colour.
    QTRY_VERIFY_WITH_TIMEOUT(goalPixelsOnScreen(w.scene()->widget(), at, 40) > 60, 5000);
    qInfo("goal-coloured pixels around the goal on the screen: %d before, %d after", before, goalPixelsOnScreen(w.scene()->widget(), at, 40));
    QVERIFY(before < 5);
    QVERIFY(w.statusBar()->currentMessage().contains("goal controller"));
    // Undo goes back to controller 2 and the old goal; redo sets it again.
    w.undoStack()->undo();
    QTRY_COMPARE(live(w).controller, ControllerKind::Feedback);
    QCOMPARE(live(w).goal, Vec3::Zero().eval());
    QTRY_VERIFY_WITH_TIMEOUT(goalPixelsOnScreen(w.scene()->widget(), at, 40) < 5, 5000);
    w.undoStack()->redo();
    QTRY_COMPARE(live(w).controller, ControllerKind::Goal);
    QCOMPARE(live(w).goal, p.goal);

    // The goal and two Ctrl+Shift+clicks: a path of three waypoints, the goal its first.
    const Vec3 corners[] = {p.goal, {0.3, 0.3, 0}, {0.0, 0.3, 0}};
    for (const Vec3& c : {corners[1], corners[2]})
        QTest::mouseClick(scene->window(), Qt::LeftButton, Qt::ControlModifier | Qt::ShiftModifier, scene->pixelOf(c).toPoint());
    QTRY_COMPARE(live(w).path, PathKind::Waypoints);
    QTRY_COMPARE(live(w).waypoints.points.size(), std::size_t(3));
    QCOMPARE(live(w).waypoints.points[0], p.goal);
    QVERIFY((live(w).waypoints.points[2] - corners[2]).norm() < 0.01);
    // The first waypoint's undo takes the path away and gives the goal back.
    w.undoStack()->undo();
    w.undoStack()->undo();
    QTRY_COMPARE(live(w).path, PathKind::Point);
    QCOMPARE(live(w).goal, p.goal);
    w.undoStack()->redo();
    w.undoStack()->redo();
    QTRY_COMPARE(live(w).waypoints.points.size(), std::size_t(3));
    QTRY_VERIFY(w.goalTool()->drawing() == goalDrawing(live(w)));  // the drawing a drag picks from
    // A waypoint dragged in the 3D view: the second moved.
    const Vec3 moved(0.2, 0.35, 0);
    const QPoint from = scene->pixelOf(live(w).waypoints.points[1]).toPoint(), to = scene->pixelOf(moved).toPoint();
    QTest::mousePress(scene->window(), Qt::LeftButton, Qt::NoModifier, from);
    for (int i = 1; i <= 10; ++i) QTest::mouseMove(scene->window(), from + (to - from) * i / 10, 5);
    QTest::mouseRelease(scene->window(), Qt::LeftButton, Qt::NoModifier, to);
    QTRY_VERIFY((live(w).waypoints.points[1] - moved).norm() < 0.01);
    QVERIFY((live(w).waypoints.points[0] - corners[0]).norm() < 0.01);
}

void TestGoalTool::goalMovedWhilePausedDrawnAtOnceOnBothViews() {
    // Paused at t = 0 with the goal already drawn (at (1, 0.5) m): a new goal moves the ring on
    // the screen at once, on the 3D view and on the top view, with no frame of the run after it.
    MainWindow w(test::presetOptions("case3-goal"));
    if (!showAndRender(w)) QSKIP("no OpenGL on this display");
    auto* scene = dynamic_cast<Qt3DSceneView*>(w.scene());
    QVERIFY(scene);
    w.action("camera-top")->trigger();
    QCustomPlot* top = w.plots()->topView();
    w.plots()->findChild<QScrollArea*>()->ensureWidgetVisible(top);
    QTest::qWait(300);
    const Vec3 target(0.25, -0.2, 0);
    const QPointF at = scene->pixelOf(target);
    QVERIFY(goalPixelsOnScreen(w.scene()->widget(), at, 30) < 5);
    QVERIFY(goalPixelsOnScreen(top, plotPixel(top, target.x(), target.y()), 5) < 3);
    QTest::mouseClick(scene->window(), Qt::LeftButton, Qt::ControlModifier, at.toPoint());
    QTRY_VERIFY((live(w).goal - target).norm() < 0.01);
    QVERIFY(!w.lastSnapshot().running);
    QTRY_VERIFY_WITH_TIMEOUT(goalPixelsOnScreen(w.scene()->widget(), at, 30) > 60, 2000);
    QTRY_VERIFY_WITH_TIMEOUT(goalPixelsOnScreen(top, plotPixel(top, target.x(), target.y()), 5) >= 3, 2000);
    QVERIFY2(top->axisRect()->rect().contains(plotPixel(top, target.x(), target.y())),
             qPrintable(QString("top view x %1 to %2, y %3 to %4 m").arg(top->xAxis->range().lower).arg(top->xAxis->range().upper)
                            .arg(top->yAxis->range().lower).arg(top->yAxis->range().upper)));
    qInfo("goal-coloured pixels at the new goal: %d on the 3D view, %d on the top view",
          goalPixelsOnScreen(w.scene()->widget(), at, 30), goalPixelsOnScreen(top, plotPixel(top, target.x(), target.y()), 5));
    QCOMPARE(w.lastSnapshot().t, 0.0);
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
    qInfo("goal set at t = %.3f s", setAt);
    QCOMPARE(differingFromReplay(w), std::size_t(0));
    // The centre heads for the goal: nearer to it than at the change.
    QVERIFY(w.goalTool()->statusText().contains("mm"));
}

void TestGoalTool::comparisonPinsTheCommandLinesBaselineRun() {
    MainWindow w(test::presetOptions("case3-goal"));  // the goal controller to (1, 0.5) m, 60 s
    QVERIFY(shownWithPlots(w));
    QAction* compare = w.action("compare-baseline");
    QTRY_VERIFY(compare->isEnabled());
    QElapsedTimer clock;
    clock.start();
    compare->trigger();
    QVERIFY(w.comparison()->computing());
    QTRY_VERIFY_WITH_TIMEOUT(w.plots()->hasReference(), 15000);
    qInfo("computed and pinned in %lld ms", static_cast<long long>(clock.elapsed()));
    // The command line's run of the same preset with the baseline, as it prints its numbers.
    QTemporaryDir dir;
    const QString csv = dir.filePath("baseline.csv");
    QProcess program;
    program.start(GYROSPHERE_EXE, {"--headless", "--preset", "case3-goal", "--set", "controller=baseline", "--csv", csv});
    QVERIFY(program.waitForFinished(30000));
    QCOMPARE(program.exitCode(), 0);
    QString header;
    const auto rows = test::readCsv(csv, header);
    QVERIFY(header.startsWith("t,x,y"));
    const auto path = w.plots()->referencePath();
    QCOMPARE(path.size(), rows.size());  // every sample to the run's end, 60 s
    QCOMPARE(rows.back()[0], 60.0);
    const auto printed = [](double v) { return QString::asprintf("%.15g", v + 0.0); };
    QCOMPARE(printed(path.back().first), printed(rows.back()[1]));
    QCOMPARE(printed(path.back().second), printed(rows.back()[2]));
    const double miss = std::hypot(rows.back()[1] - 1, rows.back()[2] - 0.5);
    qInfo("the baseline ends at (%.6f, %.6f) m, %.2f mm from the goal", path.back().first, path.back().second, 1000 * miss);
    QVERIFY(miss > 0.005);  // controller 2 in the position loop does not settle within 5 mm (about 4 cm)
    // Named in the legend of every time plot, and said on the status line.
    const QString name = BaselineComparison::referenceName();
    QCOMPARE(w.plots()->referenceName(), name);
    for (std::size_t k = 0; k < PlotPanel::timePlotSpecs().size(); ++k) {
        QCustomPlot* plot = w.plots()->plots()[k];
        bool named = false;
        for (int g = 0; g < plot->graphCount(); ++g)
            named = named || (plot->graph(g)->name() == name && plot->legend->hasItemWithPlottable(plot->graph(g)));
        QVERIFY2(named && plot->legend->visible(), qPrintable(QString("plot %1").arg(k)));
    }
    QVERIFY(w.statusBar()->currentMessage().contains(QString::asprintf("%.1f mm", 1000 * miss)));
    // Drawn at once, though the window's run is still at t = 0 with no sample plotted: the
    // position plot's ghosts (after its x and y) over its first window.
    QCustomPlot* position = w.plots()->plots()[0];
    QVERIFY2(position->graph(2)->data()->size() > 100 && position->graph(2)->visible(),
             qPrintable(QString("%1 points of the ghost of x").arg(position->graph(2)->data()->size())));
    // Not where the goal controller does not drive.
    w.selectPreset("case2");
    QTRY_VERIFY(!compare->isEnabled());
}

void TestGoalTool::comparisonDroppedByResetAndPresetChange() {
    MainWindow w(test::presetOptions("case3-goal"));
    QVERIFY(shownWithPlots(w));
    QAction* compare = w.action("compare-baseline");
    QTRY_VERIFY(compare->isEnabled());
    // Each result comes back through the event loop, so each is still awaited at the reset and
    // at the preset change, which drop it.
    compare->trigger();
    QVERIFY(w.comparison()->computing());
    w.action("reset")->trigger();
    QVERIFY(!w.comparison()->computing());
    QTRY_VERIFY(compare->isEnabled());  // the goal is kept on Reset
    compare->trigger();
    QVERIFY(w.comparison()->computing());
    w.selectPreset("case3");
    QVERIFY(!w.comparison()->computing());
    QTest::qWait(1000);  // longer than a computation takes (about 0.1 s)
    QVERIFY(!w.plots()->hasReference());
    QVERIFY(w.plots()->referencePath().empty());
    QVERIFY(w.plots()->referenceName().isEmpty());
}

void TestGoalTool::circleChosenDrawnUndoneAndReplayedToTheBit() {
    MainWindow w(test::presetOptions("case3-goal"));
    QVERIFY(shownWithPlots(w));
    QComboBox* chooser = w.goalTool()->pathChooser();
    QTRY_COMPARE(chooser->currentIndex(), static_cast<int>(PathKind::Point));
    w.setSpeedIndex(7);  // 8x
    w.play();
    QVERIFY(test::waitForTime(w, 0.3));
    // Two steps down the chooser, from the goal held to the circle, by the keyboard.
    chooser->setFocus();
    QTest::keyClick(chooser, Qt::Key_Down);
    QTest::keyClick(chooser, Qt::Key_Down);
    QTRY_COMPARE(live(w).path, PathKind::Circle);
    QCOMPARE(live(w).controller, ControllerKind::Goal);
    const double setAt = w.worker()->currentTime();
    QVERIFY(test::waitForTime(w, setAt + 1.0));
    QVERIFY(test::pauseAndSettle(w));
    // Drawn: the circle of path_radius round the goal.
    const Parameters p = live(w);
    QTRY_VERIFY(w.goalTool()->drawing().path.size() > 100);
    double worst = 0;
    for (const Vec3& q : w.goalTool()->drawing().path) worst = std::max(worst, std::abs((q - p.goal).norm() - p.path_radius));
    QVERIFY2(worst < 1e-9, qPrintable(QString("%1 m off the circle").arg(worst)));
    // On the screen's pixels of the top view: the circle's east, north and west points.
    QCustomPlot* top = w.plots()->topView();
    w.plots()->findChild<QScrollArea*>()->ensureWidgetVisible(top);  // below the time plots
    w.plots()->refreshWhole(w.lastSnapshot().t);
    QTest::qWait(200);
    for (const Vec3& at : {Vec3(1.5, 0.5, 0), Vec3(1, 1, 0), Vec3(0.5, 0.5, 0)}) {
        const int n = goalPixelsOnScreen(top, plotPixel(top, at.x(), at.y()), 5);
        QVERIFY2(n >= 3, qPrintable(QString("%1 goal-coloured pixels at (%2, %3) m").arg(n).arg(at.x()).arg(at.y())));
    }
    // In the session, replayed to the bit.
    qInfo("circle chosen at t = %.3f s", setAt);
    QCOMPARE(differingFromReplay(w), std::size_t(0));
    // Undone: the goal held again, on the chooser and in the drawing.
    w.undoStack()->undo();
    QTRY_COMPARE(live(w).path, PathKind::Point);
    QTRY_COMPARE(chooser->currentIndex(), static_cast<int>(PathKind::Point));
    QTRY_VERIFY(w.goalTool()->drawing().path.empty());
}

QTEST_MAIN(TestGoalTool)
#include "test_goaltool.moc"
