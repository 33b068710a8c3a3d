// The window on the offscreen platform: it builds with the 3D fallback, the sliders reach the
// running simulation, the transport does what it says, presets reset, plots fill, closing
// while running stops the simulation thread cleanly; undo and redo, plot pictures, exports
// (refused, and beyond what memory keeps), parameter sets and the remembered settings.
#include "core/runsettings.h"
#include "core/sessionfile.h"
#include "ui/mainwindow.h"
#include "ui/parameterpanel.h"

#include <qcustomplot.h>

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QStatusBar>
#include <QPushButton>
#include <QSettings>
#include <QSlider>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>

#include <sstream>

using namespace gyro;
using namespace gyro::ui;

namespace {

WindowOptions options(const char* preset) {
    WindowOptions o;
    o.presetName = preset;
    o.parameters = presetParameters(*findPreset(preset));
    return o;
}

// Picks "manual drive" as a user would; the drive keys go to the active window only.
bool chooseManualDrive(MainWindow& w) {
    if (!QTest::qWaitForWindowActive(&w)) return false;
    auto* controller = w.findChild<QComboBox*>("controller");
    controller->setCurrentIndex(3);
    emit controller->activated(3);
    QElapsedTimer clock;
    clock.start();
    while (w.worker()->currentParameters().t_d != 1e6 && clock.elapsed() < 5000) QTest::qWait(5);
    return w.worker()->currentParameters().t_d == 1e6;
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
    void undoAndRedoParameterChanges();
    void plotsExportAsPngAndSvg();
    void refusedExportKeepsTheData();
    void parameterSetSavesAndLoads();
    void endlessFilesAreRefusedAtOnce();
    void settingsRememberTheLastParameters();
    void wholeRunBeyondMemoryIsReplayedForExport();
    void integratorRefusalSaysWhatTheCommandLineSays();
    void heldDriveKeyIsOneChange();
    void kickIsNotPartOfTheReset();
    void resetKeepsTheUndoHistory();
    void openedSessionClearsThePlots();
    void runPausesAtItsEnd();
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
    QVERIFY(chooseManualDrive(w));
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

void TestGui::undoAndRedoParameterChanges() {
    MainWindow w(options("case2"));
    w.show();
    QTRY_VERIFY(w.framesHandled() > 2);
    auto* spin = w.findChild<QDoubleSpinBox*>("param-K1");
    spin->setValue(2.0);
    QTRY_COMPARE(w.worker()->currentParameters().K1, 2.0);
    spin->setValue(2.2);  // soon after: the same step, as a slider drag would be
    QTRY_COMPARE(w.worker()->currentParameters().K1, 2.2);
    QTest::qWait(1700);
    spin->setValue(3.0);  // later: a step of its own
    QTRY_COMPARE(w.worker()->currentParameters().K1, 3.0);
    w.findChild<QDoubleSpinBox*>("param-mu_i")->setValue(0.5);
    QTRY_COMPARE(w.worker()->currentParameters().mu_i, 0.5);
    QCOMPARE(w.undoStack()->count(), 3);
    w.undoStack()->undo();
    QTRY_COMPARE(w.worker()->currentParameters().mu_i, 0.2);
    QCOMPARE(w.worker()->currentParameters().K1, 3.0);
    w.undoStack()->undo();
    QTRY_COMPARE(w.worker()->currentParameters().K1, 2.2);
    w.undoStack()->undo();
    QTRY_COMPARE(w.worker()->currentParameters().K1, 1.0);
    QTRY_COMPARE(spin->value(), 1.0);  // the widget follows the simulation
    w.undoStack()->redo();
    QTRY_COMPARE(w.worker()->currentParameters().K1, 2.2);
    // Ctrl+Z and Ctrl+Shift+Z reach the same stack.
    bool undoKey = false, redoKey = false;
    for (QAction* a : w.findChildren<QAction*>()) {
        undoKey = undoKey || a->shortcut() == QKeySequence(Qt::CTRL | Qt::Key_Z);
        redoKey = redoKey || a->shortcuts().contains(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z));
    }
    QVERIFY(undoKey && redoKey);
}

void TestGui::plotsExportAsPngAndSvg() {
    MainWindow w(options("case1"));
    w.resize(1400, 900);
    w.show();
    w.play();
    QTRY_VERIFY(w.plots()->historySize() > 100);
    QTemporaryDir dir;
    for (std::size_t i : {std::size_t(1), std::size_t(6)}) {
        const QString png = dir.filePath(QString("plot%1.png").arg(i)), svg = dir.filePath(QString("plot%1.svg").arg(i));
        QVERIFY(w.plots()->exportPlot(i, png, false));
        QVERIFY(w.plots()->exportPlot(i, svg, true));
        const QImage image(png);
        QVERIFY(image.width() >= 400 && image.height() >= 300);
        QFile f(svg);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QByteArray text = f.readAll();
        QVERIFY(text.contains("<svg") && text.size() > 5000);
    }
    QVERIFY(!w.plots()->exportPlot(1, "/proc/no-such-folder/plot.png", false));
}

void TestGui::refusedExportKeepsTheData() {
    MainWindow w(options("case2"));
    w.show();
    w.play();
    QTRY_VERIFY(w.exportRows().size() > 50);
    w.pause();
    QTRY_VERIFY(!w.lastSnapshot().running);
    const std::size_t rows = w.exportRows().size();
    QString error;
    QVERIFY(!w.exportData("/proc/no-such-folder/run.csv", true, &error));
    QVERIFY2(error.contains("/proc/no-such-folder/run.csv"), qPrintable(error));
    QCOMPARE(w.exportRows().size(), rows);  // nothing lost: try again elsewhere
    QTemporaryDir dir;
    QVERIFY2(w.exportData(dir.filePath("run.csv"), true, &error), qPrintable(error));
    QFile csv(dir.filePath("run.csv"));
    QVERIFY(csv.open(QIODevice::ReadOnly));
    QCOMPARE(static_cast<std::size_t>(csv.readAll().count('\n')), rows + 1);
    // The sidecar: the session, replayable, with the units of the columns.
    const Session s = sessionFromJson(readFile(dir.filePath("run.session.json")));
    QCOMPARE(s.presetName, std::string("case2"));
    QVERIFY(readFile(dir.filePath("run.session.json")).contains("\"unit\": \"rad/s\""));
}

void TestGui::parameterSetSavesAndLoads() {
    MainWindow w(options("case2"));
    w.show();
    QTRY_VERIFY(w.framesHandled() > 2);
    w.findChild<QDoubleSpinBox*>("param-K2")->setValue(2.75);
    QTRY_COMPARE(w.worker()->currentParameters().K2, 2.75);
    QTemporaryDir dir;
    QString error;
    QVERIFY2(w.saveParameterSet(dir.filePath("lab3.json"), &error), qPrintable(error));
    const Preset set = parameterSetFromJson(readFile(dir.filePath("lab3.json")));
    QCOMPARE(set.name, std::string("lab3"));
    QCOMPARE(presetParameters(set).K2, 2.75);
    MainWindow other(options("case1"));
    other.show();
    QTRY_VERIFY(other.framesHandled() > 2);
    QVERIFY2(other.loadParameterSet(dir.filePath("lab3.json"), &error), qPrintable(error));
    QTRY_COMPARE(other.worker()->currentParameters().K2, 2.75);
    QTRY_COMPARE(other.lastSnapshot().presetName, std::string("lab3"));
    QVERIFY(other.worker()->currentParameters().controller == ControllerKind::Feedback);
    // A broken set is refused, and the run stays.
    QFile broken(dir.filePath("broken.json"));
    QVERIFY(broken.open(QIODevice::WriteOnly));
    broken.write("{\"format\": \"gyrosphere-parameter-set\", \"version\": 1, \"name\": \"x\", \"parameters\": {\"mu\": \"lots\"}}");
    broken.close();
    QVERIFY(!other.loadParameterSet(dir.filePath("broken.json"), &error));
    QVERIFY2(error.contains("parameters.mu: expected a number"), qPrintable(error));
    QCOMPARE(other.lastSnapshot().presetName, std::string("lab3"));
}

void TestGui::endlessFilesAreRefusedAtOnce() {
    // Once the window aborted with bad_alloc on /dev/zero: the same reader as the command line.
    MainWindow w(options("case2"));
    w.show();
    QTRY_VERIFY(w.framesHandled() > 2);
    QElapsedTimer clock;
    clock.start();
    QString error;
    QVERIFY(!w.openSession("/dev/zero", &error));
    QVERIFY2(error.contains("cannot read '/dev/zero': it is a character device, not a regular file"), qPrintable(error));
    QVERIFY(!w.loadParameterSet("/dev/urandom", &error));
    QVERIFY2(error.contains("cannot read '/dev/urandom': it is a character device"), qPrintable(error));
    QVERIFY(clock.elapsed() < 2000);
    QCOMPARE(w.lastSnapshot().presetName, std::string("case2"));
    // A picture onto a device is refused, naming it; the device is not replaced.
    WriteError e;
    QVERIFY(!w.saveWindowPicture("/dev/full", &e));
    QVERIFY2(QString::fromStdString(e.message).contains("cannot write '/dev/full': it is a character device"), e.message.c_str());
}

void TestGui::settingsRememberTheLastParameters() {
    // A settings store of this test's own, not the user's.
    QCoreApplication::setOrganizationName("gyrosphere-test");
    QCoreApplication::setApplicationName(QString("settings-%1").arg(QCoreApplication::applicationPid()));
    QSettings().clear();
    WindowOptions none;
    QVERIFY(!MainWindow::restoreLastUsed(none, nullptr));  // nothing saved yet
    {
        WindowOptions o = options("case3");
        o.useSettings = true;
        MainWindow w(o);
        w.show();
        QTRY_VERIFY(w.framesHandled() > 2);
        w.findChild<QDoubleSpinBox*>("param-K1")->setValue(1.75);
        QTRY_COMPARE(w.lastSnapshot().resetParameters.K1, 1.75);
        w.close();
    }
    WindowOptions restored;
    QString note;
    QVERIFY(MainWindow::restoreLastUsed(restored, &note));
    QCOMPARE(restored.parameters.K1, 1.75);
    QCOMPARE(restored.parameters.R2, presetParameters(*findPreset("case3")).R2);
    QCOMPARE(restored.presetName, std::string("case3"));
    QVERIFY(QSettings().contains("window/geometry"));
    // A damaged entry is not used, and says why.
    QSettings().setValue("last/parameters", "{\"format\": \"gyrosphere-parameter-set\", \"version\": 1}");
    WindowOptions damaged;
    QVERIFY(!MainWindow::restoreLastUsed(damaged, &note));
    QVERIFY2(note.contains("name: missing"), qPrintable(note));
    QCOMPARE(damaged.parameters.K1, Parameters::defaults().K1);
    QSettings().clear();
    QFile::remove(QSettings().fileName());
}

void TestGui::wholeRunBeyondMemoryIsReplayedForExport() {
    WindowOptions o = options("case2");
    o.exportRows = 150;  // 1.5 s of samples in memory
    MainWindow w(o);
    w.show();
    w.setSpeedIndex(9);
    w.simulation()->post([wk = w.worker()] { wk->runUntil(4.0); });
    QTRY_VERIFY_WITH_TIMEOUT(w.lastSnapshot().t >= 4.0 - 1e-9 && !w.lastSnapshot().running, 30000);
    QTest::qWait(100);
    QCOMPARE(w.exportRows().size(), std::size_t(150));
    QVERIFY(w.exportRows().front()[0] > 2.0);
    QTemporaryDir dir;
    QString error;
    QVERIFY2(w.exportData(dir.filePath("all.csv"), true, &error), qPrintable(error));
    QFile f(dir.filePath("all.csv"));
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QList<QByteArray> lines = f.readAll().trimmed().split('\n');
    QCOMPARE(lines.size(), 1 + 401);  // the header, then t = 0, 0.01, ..., 4
    QVERIFY(lines[1].startsWith("0,"));
    // The replayed rows are the window's own: the last 150 equal what it kept, as written text.
    for (std::size_t i = 0; i < 150; ++i) {
        std::ostringstream kept;
        writeCsvRow(kept, w.exportRows()[i]);
        QCOMPARE(lines[static_cast<int>(401 - 150 + 1 + i)] + "\n", QByteArray::fromStdString(kept.str()));
    }
}

void TestGui::integratorRefusalSaysWhatTheCommandLineSays() {
    // Typed into the integrator panel, a value is held to the run-settings table: the refusal is
    // word for word what --rtol, --atol and --dt print (test_cli checks those against the same
    // function), and the run keeps the settings it had.
    MainWindow w(options("case1"));
    w.show();
    QTRY_VERIFY(w.framesHandled() > 0);
    const IntegratorSettings inUse = w.lastSnapshot().integrator;
    for (auto* box : w.findChildren<QGroupBox*>())
        if (box->title().startsWith("Integrator")) box->setChecked(true);  // the panel opens as a user opens it
    QVERIFY(w.findChild<QComboBox*>("dt")->isVisible());
    const std::pair<const char*, const char*> refused[] = {{"dt", "5"}, {"rtol", "1e300"}, {"atol", "2"}, {"dt", "0x10"}};
    for (const auto& [setting, text] : refused) {
        auto* combo = w.findChild<QComboBox*>(setting);
        QVERIFY(combo != nullptr && combo->isEditable());
        const int items = combo->count();
        combo->lineEdit()->setText(text);
        QTest::keyClick(combo->lineEdit(), Qt::Key_Return);
        std::string expected;
        try {
            parseRunSetting(*findRunSetting(setting), text);
        } catch (const InputError& e) {
            expected = e.what();
        }
        QVERIFY2(expected.find(setting) == 0, expected.c_str());
        QCOMPARE(w.statusBar()->currentMessage(), "Integrator not changed: " + QString::fromStdString(expected));
        QCOMPARE(combo->count(), items);  // the refused text is not kept as a choice
    }
    QCOMPARE(w.findChild<QComboBox*>("dt")->currentData().toDouble(), inUse.dt);
    QCOMPARE(w.findChild<QComboBox*>("rtol")->currentData().toDouble(), inUse.rtol);
    // An allowed value typed the same way reaches the simulation.
    auto* dt = w.findChild<QComboBox*>("dt");
    dt->lineEdit()->setText("0.0025");
    QTest::keyClick(dt->lineEdit(), Qt::Key_Return);
    QTRY_COMPARE(w.lastSnapshot().integrator.dt, 0.0025);
    QCOMPARE(w.lastSnapshot().integrator.rtol, inUse.rtol);
}

void TestGui::heldDriveKeyIsOneChange() {
    // X autorepeat, without a window manager, sends a release and a press about 30 times a
    // second while a key is held, none marked as autorepeat: the held key is still one change
    // at the press and one at the release in the run's timeline.
    MainWindow w(options("free"));
    w.show();
    QVERIFY(chooseManualDrive(w));
    w.play();
    QTest::keyPress(&w, Qt::Key_Up);
    for (int i = 0; i < 20; ++i) {
        QTest::qWait(33);
        QTest::keyRelease(&w, Qt::Key_Up);
        QTest::keyPress(&w, Qt::Key_Up);
        QCOMPARE(w.worker()->currentParameters().w_d.y(), 1.5);
    }
    QTest::keyRelease(&w, Qt::Key_Up);
    QTRY_COMPARE(w.worker()->currentParameters().w_d.y(), 0.0);
    int drives = 0;
    for (const auto& c : w.worker()->sessionRecord().timeline) drives += c.kind == ChangeKind::ManualDrive;
    QCOMPARE(drives, 2);
}

void TestGui::kickIsNotPartOfTheReset() {
    // Case 1: a kick at t > 0 is an event of that run; Reset starts the preset again, with
    // its own impulse at t = 0 (0.098 m/s along -x right after it, MODEL.md section 7).
    MainWindow w(options("case1"));
    w.show();
    w.play();
    QTRY_VERIFY(w.lastSnapshot().t > 0.5);
    w.findChild<QPushButton*>("kick")->click();
    QTRY_VERIFY(w.worker()->currentParameters().impulse_start > 0.5);
    const int generation = w.lastSnapshot().generation;
    w.findChild<QPushButton*>("reset")->click();
    QTRY_VERIFY(w.lastSnapshot().generation != generation);
    QCOMPARE(w.worker()->currentParameters().impulse_start, 0.0);
    QCOMPARE(w.lastSnapshot().resetParameters.impulse_start, 0.0);
    w.play();
    QTRY_VERIFY(w.lastSnapshot().t > 0.2);
    QVERIFY2(w.lastSnapshot().sample.x[idx::v] < -0.09, qPrintable(QString::number(w.lastSnapshot().sample.x[idx::v])));
    // A slider edit is the user's set: it stays after a reset.
    w.findChild<QDoubleSpinBox*>("param-mu_i")->setValue(0.5);
    QTRY_COMPARE(w.worker()->currentParameters().mu_i, 0.5);
    const int again = w.lastSnapshot().generation;
    w.findChild<QPushButton*>("reset")->click();
    QTRY_VERIFY(w.lastSnapshot().generation != again);
    QCOMPARE(w.worker()->currentParameters().mu_i, 0.5);
    QCOMPARE(w.worker()->currentParameters().impulse_start, 0.0);
}

void TestGui::resetKeepsTheUndoHistory() {
    MainWindow w(options("case2"));
    w.show();
    QTRY_VERIFY(w.framesHandled() > 2);
    auto* spin = w.findChild<QDoubleSpinBox*>("param-K1");
    spin->setValue(2.0);
    QTRY_COMPARE(w.worker()->currentParameters().K1, 2.0);
    QCOMPARE(w.undoStack()->count(), 1);
    const int generation = w.lastSnapshot().generation;
    w.findChild<QPushButton*>("reset")->click();
    QTRY_VERIFY(w.lastSnapshot().generation != generation);
    QTest::qWait(100);
    QCOMPARE(w.undoStack()->count(), 1);
    QVERIFY(w.undoStack()->canUndo());
    w.undoStack()->undo();
    QTRY_COMPARE(w.worker()->currentParameters().K1, 1.0);
    w.undoStack()->redo();
    QTRY_COMPARE(w.worker()->currentParameters().K1, 2.0);
    // Another preset is another run: its history starts empty.
    w.selectPreset("case1");
    QTRY_COMPARE(w.lastSnapshot().presetName, std::string("case1"));
    QTRY_COMPARE(w.undoStack()->count(), 0);
}

void TestGui::openedSessionClearsThePlots() {
    MainWindow w(options("case2"));
    w.show();
    w.setSpeedIndex(9);
    w.play();
    QTRY_VERIFY(w.lastSnapshot().t > 1.0);
    QTemporaryDir dir;
    Session s;
    s.presetName = "case1";
    s.start = presetParameters(*findPreset("case1"));
    s.duration = 2.0;
    const QString path = dir.filePath("s.json");
    QString error;
    QVERIFY(writeFileAtomically(path, sessionToJson(s, "test"), &error));
    const int generation = w.lastSnapshot().generation;
    QVERIFY2(w.openSession(path, &error), qPrintable(error));
    QTRY_VERIFY(w.lastSnapshot().generation != generation);
    QTest::qWait(200);
    QCOMPARE(w.lastSnapshot().t, 0.0);
    QVERIFY(!w.lastSnapshot().running);
    // Opened paused: no curve of the previous run is left on any plot.
    const auto plots = w.plots()->findChildren<QCustomPlot*>();
    QVERIFY(plots.size() >= 8);
    for (QCustomPlot* plot : plots) {
        for (int g = 0; g < plot->graphCount(); ++g) QCOMPARE(plot->graph(g)->dataCount(), 0);
        for (int i = 0; i < plot->plottableCount(); ++i)
            if (auto* curve = qobject_cast<QCPCurve*>(plot->plottable(i))) QCOMPARE(curve->dataCount(), 0);
    }
}

void TestGui::runPausesAtItsEnd() {
    // Case 1 runs 10 s: the run pauses there and says so; Play goes on; Reset pauses there again.
    MainWindow w(options("case1"));
    w.show();
    w.setSpeedIndex(0);
    auto labels = w.findChildren<QLabel*>();
    const auto status = [&] {
        QString all;
        for (QLabel* l : labels) all += l->text() + "\n";
        return all;
    };
    QTRY_VERIFY2(status().contains("paused (speed 1/16x)"), qPrintable(status()));
    w.setSpeedIndex(9);
    w.play();
    QTRY_VERIFY_WITH_TIMEOUT(!w.lastSnapshot().running && w.lastSnapshot().t > 0, 30000);
    QCOMPARE(w.lastSnapshot().t, 10.0);
    QTRY_VERIFY2(status().contains("end of Case 1 (10 s): Play continues"), qPrintable(status()));
    w.play();
    QTRY_VERIFY(w.lastSnapshot().t > 10.5);
    QVERIFY(w.lastSnapshot().running);
    const int generation = w.lastSnapshot().generation;
    w.findChild<QPushButton*>("reset")->click();
    QTRY_VERIFY(w.lastSnapshot().generation != generation);
    w.play();
    QTRY_VERIFY_WITH_TIMEOUT(!w.lastSnapshot().running && w.lastSnapshot().t > 0, 30000);
    QCOMPARE(w.lastSnapshot().t, 10.0);
}

QTEST_MAIN(TestGui)
#include "test_gui.moc"
