// A run made in the window (offscreen), driven through a scripted session of every kind of
// change, saved and exported, then replayed by the headless runner: the two trajectories must
// agree to 1e-9 in every column. Also: an opened session replays its changes in the window.
#include "core/control/controllers.h"
#include "core/files/export.h"
#include "core/files/sessionfile.h"
#include "ui/window/mainwindow.h"
#include "windowsupport.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QKeyEvent>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QPushButton>
#include <QSlider>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>

using namespace gyro;
using namespace gyro::ui;
using gyro::test::readCsv;
using gyro::test::waitForTime;

class TestReplay : public QObject {
    Q_OBJECT

private slots:
    void windowRunReplaysHeadlessExactly();
    void openedSessionReplaysInTheWindow();
    void badSessionLeavesTheWindowAlone();
    void exportEqualsReplay_data();
    void exportEqualsReplay();
};

void TestReplay::windowRunReplaysHeadlessExactly() {
    QTemporaryDir dir;
    WindowOptions o;
    o.presetName = "case2";
    o.parameters = presetParameters(*findPreset("case2"));
    MainWindow w(o);
    w.show();
    w.setSpeedIndex(6);  // 4x
    w.play();

    // 1. a slider (K1), 2. a kick, 3. a controller switch, 4. manual drive keys, 5. the integrator.
    QVERIFY(waitForTime(w, 0.4));
    w.findChild<QSlider*>("slider-K1")->setValue(500);  // K1 = 2.5
    QTRY_COMPARE(w.worker()->currentParameters().K1, 2.5);
    QVERIFY(waitForTime(w, 0.9));
    w.findChild<QPushButton*>("kick")->click();
    QTRY_VERIFY(w.worker()->currentParameters().controller == ControllerKind::Impulse);
    QVERIFY(waitForTime(w, 1.4));
    auto* controller = w.findChild<QComboBox*>("controller");
    emit controller->activated(2);  // velocity feedback
    QTRY_VERIFY(w.worker()->currentParameters().controller == ControllerKind::Feedback);
    QVERIFY(waitForTime(w, 1.8));
    const int manualDrive = static_cast<int>(control::controllers().size());  // after the controllers
    controller->setCurrentIndex(manualDrive);
    emit controller->activated(manualDrive);
    QTRY_COMPARE(w.worker()->currentParameters().t_d, 1e6);
    QTest::qWait(100);
    QCOMPARE(controller->currentIndex(), manualDrive);  // frames of the old state do not flip it back
    w.activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(&w));  // the drive keys go to the active window only
    QTest::keyPress(w.plots(), Qt::Key_Up);
    QTRY_COMPARE(w.worker()->currentParameters().w_d.y(), 1.5);
    QVERIFY(waitForTime(w, 2.3));
    QTest::keyRelease(w.plots(), Qt::Key_Up);
    QTRY_COMPARE(w.worker()->currentParameters().w_d.y(), 0.0);
    QVERIFY(waitForTime(w, 2.5));
    auto* rtol = w.findChild<QComboBox*>("rtol");
    rtol->setCurrentIndex(2);  // 1e-8
    emit rtol->activated(2);
    QVERIFY(waitForTime(w, 3.0));
    QVERIFY(gyro::test::pauseAndSettle(w));

    const Session recorded = w.worker()->sessionRecord();
    QStringList kinds;
    for (const auto& c : recorded.timeline) kinds << changeKindName(c.kind);
    qInfo("recorded timeline: %s", qPrintable(kinds.join(", ")));
    for (const char* k : {"parameters", "kick", "controller", "manual-drive", "integrator"})
        QVERIFY2(kinds.contains(k), k);

    const QString session = dir.filePath("run.session.json"), exported = dir.filePath("window.csv"),
                  replayed = dir.filePath("replay.csv");
    QString error;
    QVERIFY2(w.saveSession(session, &error), qPrintable(error));
    QVERIFY2(w.exportData(exported, true, &error), qPrintable(error));
    QVERIFY(QFileInfo::exists(dir.filePath("window.session.json")));

    QProcess headless;
    const QString summaryPath = dir.filePath("replay.json");
    headless.start(GYROSPHERE_EXE, {"--headless", "--session", session, "--csv", replayed, "--summary", summaryPath});
    QVERIFY(headless.waitForFinished(60000));
    QCOMPARE(headless.exitCode(), 0);

    QString h1, h2;
    const auto a = readCsv(exported, h1), b = readCsv(replayed, h2);
    QCOMPARE(h1, h2);
    QVERIFY(a.size() > 290);  // 3 s at 0.01 s
    QCOMPARE(a.size(), b.size());
    double worst = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        QCOMPARE(a[i].size(), b[i].size());
        for (std::size_t k = 0; k < a[i].size(); ++k)
            worst = std::max(worst, std::abs(a[i][k] - b[i][k]) / std::max(1.0, std::abs(a[i][k])));
    }
    qInfo("%zu rows, %zu changes; largest difference between the window's export and the headless replay: %.3g",
          a.size(), recorded.timeline.size(), worst);
    QVERIFY(worst <= 1e-9);
    // The summary's final state is the run's end, the session's duration (the window's shown
    // time, here between two sample instants), although the replay, like the window, ends on the
    // step that crosses it: at most one sample interval after the CSV's last row.
    QFile summaryFile(summaryPath);
    QVERIFY(summaryFile.open(QIODevice::ReadOnly));
    const QJsonObject summaryJson = QJsonDocument::fromJson(summaryFile.readAll()).object();
    const double finalTime = summaryJson["final_state"].toObject()["t"].toDouble();
    QCOMPARE(finalTime, recorded.duration);
    QVERIFY(finalTime >= b.back()[0] && finalTime < b.back()[0] + recorded.settings.sampleInterval);
    for (const auto& e : summaryJson["events"].toArray()) QVERIFY(e.toObject()["t"].toDouble() <= finalTime);
    // The changes really changed the run: without them the trajectory is another one.
    QProcess plain;
    const QString plainCsv = dir.filePath("plain.csv");
    plain.start(GYROSPHERE_EXE, {"--headless", "--preset", "case2", "--duration", QString::number(recorded.duration),
                                 "--csv", plainCsv});
    QVERIFY(plain.waitForFinished(60000));
    QString h3;
    const auto c = readCsv(plainCsv, h3);
    QVERIFY(c.size() >= a.size());
    QVERIFY(std::abs(c[a.size() - 1][1] - a.back()[1]) > 1e-3);  // x at the end differs by more than 1 mm
}

void TestReplay::openedSessionReplaysInTheWindow() {
    // A prepared demo: Case 2 with K1 raised at 0.5 s and a kick at 1 s.
    Session s;
    s.presetName = "case2";
    s.start = presetParameters(*findPreset("case2"));
    s.duration = 1.5;
    s.timeline.push_back({0.5, ChangeKind::Parameters, {{"K1", "3"}}, {}});
    s.timeline.push_back({1.0, ChangeKind::Kick, {{"controller", "impulse"}, {"impulse_start", "1"}}, {}});
    IntegratorSettings looser;
    looser.rtol = 1e-8;
    s.timeline.push_back({1.2, ChangeKind::Integrator, {}, looser});
    QTemporaryDir dir;
    const QString path = dir.filePath("demo.json");
    QString error;
    QVERIFY(writeFileAtomically(path, sessionToJson(s, "test"), &error));

    WindowOptions o;
    MainWindow w(o);
    w.show();
    QVERIFY2(w.openSession(path, &error), qPrintable(error));
    QTRY_COMPARE(w.worker()->scheduledChanges(), std::size_t(3));
    w.setSpeedIndex(9);
    w.simulation()->post([wk = w.worker()] { wk->runUntil(1.5); });
    QTRY_VERIFY_WITH_TIMEOUT(w.lastSnapshot().t >= 1.5 - 1e-9 && !w.lastSnapshot().running, 30000);
    QCOMPARE(w.worker()->currentParameters().K1, 3.0);
    QVERIFY(w.worker()->currentParameters().controller == ControllerKind::Impulse);
    QTRY_COMPARE(w.findChild<QDoubleSpinBox*>("param-K1")->value(), 3.0);  // the panel shows the live set
    const Session again = w.worker()->sessionRecord();
    QCOMPARE(again.timeline.size(), std::size_t(3));
    QCOMPARE(again.timeline[0].t, 0.5);  // landed exactly on the scheduled times
    QCOMPARE(again.timeline[1].t, 1.0);
    QCOMPARE(again.timeline[2].t, 1.2);
    QCOMPARE(again.settings.integrator.rtol, 1e-10);  // the start's, the change in the timeline
    QTRY_COMPARE(w.lastSnapshot().integrator.rtol, 1e-8);
    // And the window's run equals the headless replay of the file.
    QVERIFY(w.exportData(dir.filePath("w.csv"), true, &error));
    QProcess headless;
    headless.start(GYROSPHERE_EXE, {"--headless", "--session", path, "--csv", dir.filePath("h.csv")});
    QVERIFY(headless.waitForFinished(60000));
    QCOMPARE(headless.exitCode(), 0);
    QString h1, h2;
    const auto a = readCsv(dir.filePath("w.csv"), h1), b = readCsv(dir.filePath("h.csv"), h2);
    QCOMPARE(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i)
        for (std::size_t k = 0; k < a[i].size(); ++k) QVERIFY(std::abs(a[i][k] - b[i][k]) <= 1e-9 * std::max(1.0, std::abs(a[i][k])));
    // A reset starts the session again from its own start, integrator included.
    const int generation = w.lastSnapshot().generation;
    w.simulation()->post([wk = w.worker()] { wk->reset(); });
    QTRY_VERIFY(w.lastSnapshot().generation != generation);
    QCOMPARE(w.worker()->scheduledChanges(), std::size_t(3));
    QCOMPARE(w.worker()->sessionRecord().settings.integrator.rtol, 1e-10);
    QCOMPARE(w.lastSnapshot().integrator.rtol, 1e-10);
}

void TestReplay::badSessionLeavesTheWindowAlone() {
    QTemporaryDir dir;
    const QString path = dir.filePath("bad.json");
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("{\"format\": \"gyrosphere-session\", \"version\": 1, \"preset\": \"case1\", \"parameters\": {\"K1\": -4}}");
    f.close();
    WindowOptions o;
    o.presetName = "case2";
    o.parameters = presetParameters(*findPreset("case2"));
    MainWindow w(o);
    w.show();
    w.play();
    QTRY_VERIFY(w.lastSnapshot().t > 0.2);
    const int generation = w.lastSnapshot().generation;
    QString error;
    QVERIFY(!w.openSession(path, &error));
    QVERIFY2(error.contains("parameters.K1") && error.contains("-4"), qPrintable(error));
    QTest::qWait(200);
    QCOMPARE(w.lastSnapshot().generation, generation);  // no reset: the run goes on
    QCOMPARE(w.lastSnapshot().presetName, std::string("case2"));
    QVERIFY(w.lastSnapshot().running);
}

void TestReplay::exportEqualsReplay_data() {
    QTest::addColumn<int>("speedIndex");
    QTest::addColumn<QString>("kind");
    QTest::addColumn<QString>("preset");
    QTest::addColumn<double>("changeAt");  // s, simulated; the run is shown to twice that
    const struct {
        int index;
        const char* name;
        double changeAt;
    } speeds[] = {{0, "1/16x", 0.05}, {4, "1x", 0.3}, {7, "8x", 1.5}, {8, "16x", 2.5}, {9, "as fast as possible", 3.0}};
    // Free play sits at rest (the longest steps); Case 1 rolls and nutates.
    const struct {
        const char* preset;
        const char* name;
    } starts[] = {{"free", "from rest"}, {"case1", "in motion"}};
    for (const auto& speed : speeds)
        for (const char* kind : {"parameters", "controller", "kick", "manual-drive", "integrator"})
            for (const auto& start : starts)
                QTest::newRow(qPrintable(QString("%1 %2 %3").arg(speed.name, kind, start.name)))
                    << speed.index << QString(kind) << QString(start.preset) << speed.changeAt;
}

void TestReplay::exportEqualsReplay() {
    // The window runs ahead of the shown time by up to one step and takes its samples from
    // steps it may restart later; every change kind, at every speed, from rest and in motion:
    // its export is the replay of its own session, with a difference of 0 in every cell.
    QFETCH(int, speedIndex);
    QFETCH(QString, kind);
    QFETCH(QString, preset);
    QFETCH(double, changeAt);
    WindowOptions o;
    o.presetName = preset.toStdString();
    o.parameters = presetParameters(*findPreset(o.presetName));
    MainWindow w(o);
    w.show();
    w.setSpeedIndex(speedIndex);
    auto* controller = w.findChild<QComboBox*>("controller");
    if (kind == "manual-drive") {
        QVERIFY(QTest::qWaitForWindowActive(&w));
        const int manualDrive = static_cast<int>(control::controllers().size());
        controller->setCurrentIndex(manualDrive);
        emit controller->activated(manualDrive);
        QTRY_COMPARE(w.worker()->currentParameters().t_d, 1e6);
    }
    w.play();
    QVERIFY(waitForTime(w, changeAt));
    if (kind == "parameters") {
        w.findChild<QSlider*>("slider-K1")->setValue(500);  // K1 = 2.5
        QTRY_COMPARE(w.worker()->currentParameters().K1, 2.5);
    } else if (kind == "controller") {
        const int index = preset == "free" ? 1 : 2;  // to the impulse from the feedback, or back
        controller->setCurrentIndex(index);
        emit controller->activated(index);
        QTRY_VERIFY(static_cast<int>(w.worker()->currentParameters().controller) == index);
    } else if (kind == "kick") {
        w.findChild<QPushButton*>("kick")->click();
        QTRY_VERIFY(w.worker()->currentParameters().impulse_start > 0);
    } else if (kind == "manual-drive") {
        QTest::keyPress(w.plots(), Qt::Key_Up);
        QTRY_COMPARE(w.worker()->currentParameters().w_d.y(), 1.5);
    } else {
        auto* rtol = w.findChild<QComboBox*>("rtol");
        rtol->setCurrentIndex(2);  // 1e-8
        emit rtol->activated(2);
        QTRY_COMPARE(w.worker()->sessionRecord().timeline.empty(), false);
    }
    QVERIFY(waitForTime(w, 2 * changeAt));
    if (kind == "manual-drive") {
        QTest::keyRelease(w.plots(), Qt::Key_Up);
        QTRY_COMPARE(w.worker()->currentParameters().w_d.y(), 0.0);
    }
    QVERIFY(gyro::test::pauseAndSettle(w));
    QVERIFY(w.lastSnapshot().status == RunStatus::Running);

    QTemporaryDir dir;
    const QString path = dir.filePath("run.session.json");
    QString error;
    QVERIFY2(w.saveSession(path, &error), qPrintable(error));
    const Session saved = sessionFromJson(readFile(path));
    QVERIFY(!saved.timeline.empty());
    std::vector<CsvRow> replayed;
    replaySession(saved, [&](const Sample& s) { replayed.push_back(csvRow(s)); });
    const auto& exported = w.exportRows();
    QCOMPARE(exported.size(), replayed.size());
    QVERIFY(exported.size() >= static_cast<std::size_t>(2 * changeAt / 0.01));
    std::size_t differing = 0;
    for (std::size_t i = 0; i < exported.size(); ++i)
        for (std::size_t k = 0; k < exported[i].size(); ++k)
            if (exported[i][k] != replayed[i][k]) {
                if (differing++ == 0)
                    qWarning("first difference at t = %.2f s, column %s: %.17g against %.17g", exported[i][0],
                             csvColumns()[k].name, exported[i][k], replayed[i][k]);
            }
    QCOMPARE(differing, std::size_t(0));
}

QTEST_MAIN(TestReplay)
#include "test_replay.moc"
