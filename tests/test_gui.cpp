// The window on the offscreen platform: it builds with the 3D fallback, the sliders reach the
// running simulation, the transport does what it says, presets reset, plots fill, and closing
// while running stops the simulation thread cleanly.
#include "ui/mainwindow.h"
#include "ui/parameterpanel.h"

#include <qcustomplot.h>

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QPushButton>
#include <QSlider>
#include <QtTest>

using namespace gyro;
using namespace gyro::ui;

namespace {

WindowOptions options(const char* preset) {
    WindowOptions o;
    o.presetName = preset;
    o.parameters = presetParameters(*findPreset(preset));
    return o;
}

}  // namespace

class TestGui : public QObject {
    Q_OBJECT

private slots:
    void buildsWithFallbackView();
    void sliderChangesTheRunningSimulation();
    void invalidValueIsRefusedAtTheWidget();
    void playPauseStepReset();
    void presetSwitchResets();
    void plotsReceiveData();
    void closingWhileRunningStopsTheThread();
    void manualDriveFollowsTheKeys();
    void liftOffPausesAndSaysSo();
    void thousandsOfChangesWhileRunning();
};

void TestGui::buildsWithFallbackView() {
    MainWindow w(options("case1"));
    w.show();
    QVERIFY(!w.scene()->rendersPixels());  // no GL context offscreen: never a Qt3D window here
    auto* label = qobject_cast<QLabel*>(w.scene()->widget());
    QVERIFY(label != nullptr);
    QVERIFY(label->text().contains("No 3D view"));
    QTRY_VERIFY(w.framesHandled() > 0);
    QCOMPARE(w.lastSnapshot().presetName, std::string("case1"));
}

void TestGui::sliderChangesTheRunningSimulation() {
    MainWindow w(options("case2"));
    w.show();
    w.play();
    auto* slider = w.findChild<QSlider*>("slider-K1");
    QVERIFY(slider != nullptr);
    slider->setValue(600);  // the K1 slider spans [0, 5]: 600/1000 -> 3.0
    QTRY_COMPARE(w.worker()->currentParameters().K1, 3.0);
    auto* spin = w.findChild<QDoubleSpinBox*>("param-K1");
    QCOMPARE(spin->value(), 3.0);
    spin->setValue(0.25);
    QTRY_COMPARE(w.worker()->currentParameters().K1, 0.25);
    // The change is a logged boundary at a simulated time, with the old and new value.
    bool logged = false;
    for (const auto& e : w.worker()->eventLog())
        logged = logged || (e.kind == EventKind::ParameterChange && e.detail == "K1: 3 -> 0.25");
    QVERIFY(logged);
    // A vector component: R2 y.
    w.findChild<QDoubleSpinBox*>("param-R2-y")->setValue(-0.004);
    QTRY_COMPARE(w.worker()->currentParameters().R2.y(), -0.004);
}

void TestGui::invalidValueIsRefusedAtTheWidget() {
    MainWindow w(options("case2"));
    w.show();
    QTRY_VERIFY(w.framesHandled() > 0);
    auto* muK = w.findChild<QDoubleSpinBox*>("param-mu_k");
    muK->setValue(0.9);  // above mu = 0.8: not physical
    QCOMPARE(muK->value(), 0.3);  // back to the value in force
    auto* group = w.findChild<QWidget*>("group-friction");
    bool shown = false;
    for (auto* l : group->findChildren<QLabel*>())
        shown = shown || (l->isVisible() && l->text().contains("mu_k = 0.9") && l->text().contains("may not exceed"));
    QVERIFY(shown);
    QTest::qWait(100);
    QCOMPARE(w.worker()->currentParameters().mu_k, 0.3);  // never passed on
}

void TestGui::playPauseStepReset() {
    MainWindow w(options("case1"));
    w.show();
    QTRY_VERIFY(w.framesHandled() > 0);
    QCOMPARE(w.lastSnapshot().t, 0.0);
    w.findChild<QPushButton*>("play")->click();
    QTRY_VERIFY(w.lastSnapshot().t > 0.1);
    w.findChild<QPushButton*>("play")->click();  // pause
    QTRY_VERIFY(!w.lastSnapshot().running);
    QTest::qWait(100);
    const double paused = w.lastSnapshot().t;
    QTest::qWait(200);
    QCOMPARE(w.lastSnapshot().t, paused);
    w.findChild<QPushButton*>("step")->click();
    QTRY_COMPARE(w.lastSnapshot().t, paused + 0.01);
    const int generation = w.lastSnapshot().generation;
    w.findChild<QPushButton*>("reset")->click();
    QTRY_VERIFY(w.lastSnapshot().generation != generation);
    QCOMPARE(w.lastSnapshot().t, 0.0);
    QCOMPARE(w.worker()->currentTime(), 0.0);
}

void TestGui::presetSwitchResets() {
    MainWindow w(options("case2"));
    w.show();
    w.setSpeedIndex(9);
    w.play();
    QTRY_VERIFY(w.lastSnapshot().t > 1.0);
    w.pause();
    QTRY_VERIFY(!w.lastSnapshot().running);
    w.selectPreset("case3");
    QTRY_COMPARE(w.lastSnapshot().presetName, std::string("case3"));
    QCOMPARE(w.lastSnapshot().t, 0.0);  // started again from the preset's initial state
    QCOMPARE(w.worker()->currentParameters().R2, Vec3(0.004, -0.006, -0.007));
    QCOMPARE(w.findChild<QComboBox*>("preset")->currentData().toString(), QString("case3"));
}

void TestGui::plotsReceiveData() {
    MainWindow w(options("case1"));
    w.show();
    w.setSpeedIndex(9);
    w.play();
    QTRY_VERIFY(w.lastSnapshot().t > 2.0);
    QVERIFY(w.plots()->historySize() > 150);
    QTest::qWait(100);
    QCustomPlot* nutation = w.plots()->plots()[1];
    QVERIFY(nutation->graph(0)->dataCount() > 50);
    // What is plotted is the physics: w20x oscillates with the nutation (amplitude ~3 rad/s).
    double lo = INFINITY, hi = -INFINITY;
    for (auto it = nutation->graph(0)->data()->begin(); it != nutation->graph(0)->data()->end(); ++it)
        lo = std::min(lo, it->value), hi = std::max(hi, it->value);
    QVERIFY(hi - lo > 1.0);
}

void TestGui::closingWhileRunningStopsTheThread() {
    auto* w = new MainWindow(options("case3"));
    w->show();
    w->setSpeedIndex(9);
    w->play();
    QTRY_VERIFY(w->lastSnapshot().t > 0.5);
    QPointer<SimulationWorker> worker = w->worker();
    QElapsedTimer clock;
    clock.start();
    w->close();
    delete w;
    QVERIFY(clock.elapsed() < 2000);
    QTRY_VERIFY(worker.isNull());  // deleted with its finished thread
}

void TestGui::thousandsOfChangesWhileRunning() {
    // Parameter changes from the GUI thread race with the paced simulation thread; the last one
    // must win and nothing may tear (this test is also run under ThreadSanitizer).
    MainWindow w(options("case2"));
    w.show();
    w.setSpeedIndex(9);
    w.play();
    Parameters p = w.worker()->currentParameters();
    for (int i = 0; i < 3000; ++i) {
        p.K1 = 0.5 + (i % 100) * 0.01;
        p.mu_i = 0.1 + (i % 7) * 0.01;
        const Parameters q = p;
        w.simulation()->post([worker = w.worker(), q] { worker->setParameters(q); });
        if (i % 50 == 0) {
            QCoreApplication::processEvents();
            QVERIFY(w.worker()->currentParameters().K1 >= 0.5);
        }
    }
    // The loop's values repeat; the last change carries values it never used, so that seeing
    // them means every earlier change has been taken, in order.
    p.K1 = 2.0;
    p.mu_i = 0.5;
    w.simulation()->post([worker = w.worker(), q = p] { worker->setParameters(q); });
    QTRY_VERIFY_WITH_TIMEOUT(w.worker()->currentParameters().K1 == 2.0, 60000);
    QCOMPARE(w.worker()->currentParameters().mu_i, 0.5);
    QTest::qWait(200);
    QCOMPARE(w.worker()->currentParameters().K1, 2.0);
    QVERIFY(w.lastSnapshot().status == RunStatus::Running);
}

void TestGui::manualDriveFollowsTheKeys() {
    MainWindow w(options("free"));
    w.show();
    QVERIFY(QTest::qWaitForWindowActive(&w));
    auto* controller = w.findChild<QComboBox*>("controller");
    controller->setCurrentIndex(3);
    emit controller->activated(3);  // as a user's choice of "manual drive"
    QTRY_COMPARE(w.worker()->currentParameters().t_d, 1e6);
    // Up rolls the sphere along +x: the desired shell rate is +y (MODEL.md section 5).
    QTest::keyPress(&w, Qt::Key_Up);
    QTRY_COMPARE(w.worker()->currentParameters().w_d, Vec3(0, 1.5, 0));
    QTest::keyPress(&w, Qt::Key_A);  // and left, along +y: a negative x rate
    QTRY_COMPARE(w.worker()->currentParameters().w_d, Vec3(-1.5, 1.5, 0));
    QTest::keyRelease(&w, Qt::Key_Up);
    QTest::keyRelease(&w, Qt::Key_A);
    QTRY_COMPARE(w.worker()->currentParameters().w_d, Vec3(0, 0, 0));
    QVERIFY(w.worker()->currentParameters().controller == ControllerKind::Feedback);
}

void TestGui::liftOffPausesAndSaysSo() {
    WindowOptions o = options("case1");
    for (const char* a : {"theta_dot0=0", "R2=0,0,0.1", "impulse=20,0,0", "impulse_t=1"}) applyAssignment(o.parameters, a);
    MainWindow w(o);
    w.show();
    w.play();
    QTRY_VERIFY(w.lastSnapshot().status == RunStatus::LiftOff);
    QTRY_VERIFY(!w.lastSnapshot().running);
    auto* banner = w.findChild<QLabel*>("banner");
    QTRY_VERIFY(banner->isVisible());
    QVERIFY2(banner->text().contains("lift-off at t = 0.0166"), qPrintable(banner->text()));
    QVERIFY(!w.findChild<QPushButton*>("play")->isEnabled());
    QVERIFY(w.plots()->historySize() >= 2);  // the data so far is kept
}

QTEST_MAIN(TestGui)
#include "test_gui.moc"
