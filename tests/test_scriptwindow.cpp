// Controller scripts in the window, under a virtual X display: a script that raises stops the run
// with its traceback in a dialog and in the status line while the window goes on answering; a
// call over the time limit is stopped the same way; a session's script runs only once the user,
// shown its source, agrees, and the saved session carries it.
#include "app/cli/scriptlibrary.h"
#include "core/files/sessionfile.h"
#include "ui/window/mainwindow.h"
#include "ui/window/scriptcontrol.h"
#include "windowsupport.h"

#include <QAbstractButton>
#include <QApplication>
#include <QComboBox>
#include <QDialog>
#include <QElapsedTimer>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QtTest>

#include <algorithm>

using namespace gyro;
using namespace gyro::ui;

namespace {

// with3D false: the 3D view's fallback, for the checks that do not look at it (faster).
WindowOptions scriptOptions(bool with3D) {
    WindowOptions o = test::presetOptions("case2");
    o.allow3D = with3D;
    o.scriptController = &app::scriptControllerMaker;
    return o;
}

control::ControllerScript law(const char* source) { return control::ControllerScript{"law.py", source}; }

// A window on the screen whose motor the script law.py drives, playing.
bool playScript(MainWindow& w, const char* source) {
    w.show();
    if (!QTest::qWaitForWindowExposed(&w)) return false;
    QString error;
    if (!w.scripts()->drive(law(source), &error)) {
        qWarning("%s", qPrintable(error));
        return false;
    }
    QElapsedTimer clock;
    clock.start();
    while (w.lastSnapshot().scriptFile != "law.py" && clock.elapsed() < 5000) QTest::qWait(10);
    if (w.lastSnapshot().scriptFile != "law.py") return false;
    w.play();
    return true;
}

// The longest time the window's event loop went without running a 10 ms timer while `until` was
// false, s: how long the window could not answer.
double longestStall(const std::function<bool()>& until, int timeoutMs) {
    QElapsedTimer clock;
    clock.start();
    qint64 last = 0, longest = 0;
    QTimer tick;
    tick.setInterval(10);
    QObject::connect(&tick, &QTimer::timeout, [&] {
        longest = std::max(longest, clock.elapsed() - last);
        last = clock.elapsed();
    });
    tick.start();
    while (!until() && clock.elapsed() < timeoutMs) QTest::qWait(10);
    return static_cast<double>(std::max(longest, clock.elapsed() - last)) / 1000.0;
}

}  // namespace

class TestScriptWindow : public QObject {
    Q_OBJECT

private slots:
    void anExceptionStopsTheRunWithItsTraceback();
    void aCallOverTheLimitIsStopped();
    void aSessionsScriptRunsOnlyOnceAgreed();
};

void TestScriptWindow::anExceptionStopsTheRunWithItsTraceback() {
    MainWindow w(scriptOptions(true));
    QVERIFY(playScript(w, "RATE = 100\n\ndef control(t, obs):\n    if t >= 0.3:\n        return 1 / 0\n"
                          "    return (0.0, 0.0, 0.0)\n"));
    QVERIFY(w.findChild<QLabel*>("script")->isVisible());
    QTRY_VERIFY_WITH_TIMEOUT(w.scripts()->failureDialog() != nullptr, 10000);
    QMessageBox* box = w.scripts()->failureDialog();
    QVERIFY(box->isVisible());
    QCOMPARE(box->text(), QString("The controller script law.py stopped the run at t = 0.3 s."));
    QVERIFY(box->informativeText().contains("Traceback (most recent call last)"));
    QVERIFY(box->informativeText().contains("File &quot;law.py&quot;, line 5, in control"));
    QVERIFY(box->informativeText().contains("ZeroDivisionError: division by zero"));
    QVERIFY(w.statusBar()->currentMessage().contains("stopped the run at t = 0.3 s. ZeroDivisionError: division by zero"));
    QCOMPARE(QApplication::activeModalWidget(), nullptr);  // the dialog holds nothing up
    QTRY_VERIFY(!w.lastSnapshot().running);
    QVERIFY(std::abs(w.lastSnapshot().t - 0.3) < 0.02);
    // The window answers: Play says why not, Reset starts the script's run again from t = 0.
    const long frames = w.framesHandled();
    QTRY_VERIFY(w.framesHandled() > frames + 5);
    w.play();
    QTRY_VERIFY(w.statusBar()->currentMessage().contains("Reset"));
    w.action("reset")->trigger();
    QTRY_COMPARE(w.lastSnapshot().t, 0.0);
    QCOMPARE(w.lastSnapshot().scriptFile, QString("law.py"));
    // A built-in controller in place of the script.
    auto* controller = w.findChild<QComboBox*>("controller");
    controller->setCurrentIndex(2);
    emit controller->activated(2);
    QTRY_COMPARE(w.lastSnapshot().scriptFile, QString());
    w.play();
    QTRY_VERIFY(w.lastSnapshot().t > 0.5);
    QVERIFY(w.lastSnapshot().running);
}

void TestScriptWindow::aCallOverTheLimitIsStopped() {
    MainWindow w(scriptOptions(false));
    QVERIFY(playScript(w, "RATE = 100\n\ndef control(t, obs):\n    while t >= 0.2:\n        pass\n"
                          "    return (0.0, 0.0, 0.0)\n"));
    QElapsedTimer clock;
    clock.start();
    const double gap = longestStall([&] { return w.scripts()->failureDialog() != nullptr; }, 10000);
    QMessageBox* box = w.scripts()->failureDialog();
    QVERIFY(box != nullptr);
    QVERIFY(clock.elapsed() < 3000);
    QVERIFY(box->informativeText().contains("took longer than 0.5 s"));
    QVERIFY(box->informativeText().contains("TimeoutError"));
    QVERIFY(w.statusBar()->currentMessage().contains("stopped the run at t = 0.2 s"));
    // The simulation thread is held for the limit (no new frame meanwhile); the window's thread is not.
    QVERIFY2(gap < 0.4, qPrintable(QString("the event loop stalled for %1 s").arg(gap)));
}

void TestScriptWindow::aSessionsScriptRunsOnlyOnceAgreed() {
    QTemporaryDir dir;
    const char* source = "RATE = 50\n\ndef control(t, obs):\n    return (0.0, 0.02, 0.0)\n";
    Session session{"case2", presetParameters(*findPreset("case2")), SimulationSettings{}, 1.0, {}, law(source)};
    const QString path = dir.filePath("scripted.session.json");
    QString error;
    QVERIFY(writeFileAtomically(path, sessionToJson(session, "test"), &error));
    MainWindow w(scriptOptions(false));
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    // The question shows the script; Cancel leaves the window's run as it was.
    QString shown;
    const auto answer = [&](const char* button) {
        QTimer::singleShot(100, [&, button] {
            auto* ask = qobject_cast<QDialog*>(QApplication::activeModalWidget());
            if (ask == nullptr || ask->objectName() != "script-consent") return;
            shown = ask->findChild<QPlainTextEdit*>("script-source")->toPlainText();
            if (QString(button) == "cancel") ask->reject();
            else ask->findChild<QAbstractButton*>(button)->click();
        });
    };
    answer("cancel");
    QVERIFY(!w.openSession(path, &error));
    QCOMPARE(shown, QString(source));
    QVERIFY(error.contains("controller script was not run"));
    QTest::qWait(100);
    QVERIFY(!w.worker()->sessionRecord().script);
    shown.clear();
    answer("run-script");
    QVERIFY2(w.openSession(path, &error), qPrintable(error));
    QCOMPARE(shown, QString(source));
    QTRY_COMPARE(w.lastSnapshot().scriptFile, QString("law.py"));
    w.play();
    QTRY_VERIFY(w.lastSnapshot().t >= 1.0);
    QTRY_VERIFY(w.lastSnapshot().sample.contact.motorTorque.norm() > 0.019);
    const QString saved = dir.filePath("saved.session.json");
    QVERIFY(w.saveSession(saved, &error));
    const Session back = sessionFromJson(readFile(saved));
    QVERIFY(back.script.has_value());
    QCOMPARE(QString::fromStdString(back.script->source), QString(source));
}

QTEST_MAIN(TestScriptWindow)
#include "test_scriptwindow.moc"
