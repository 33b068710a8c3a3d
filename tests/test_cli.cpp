// The headless runner's command line: refusals (exit 2, named culprit), early stops (exit 3,
// data kept), and the CSV and JSON it writes.
#include <QtTest>

#include <QJsonArray>
#include <cmath>
#include <QJsonDocument>
#include <QJsonObject>
#include <QElapsedTimer>
#include <QProcess>
#include <QDir>
#include <QTemporaryDir>

#include "core/physics/parameters.h"
#include "core/physics/runsettings.h"
#include "core/files/fileio.h"
#include "core/files/presets.h"
#include "core/files/sessionfile.h"

#include <algorithm>
#include <csignal>
#include <sys/stat.h>
#include <unistd.h>

class TestCli : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void cleanupTestCase();
    void goalSummary();
    void goalFigures();
    void refusesBadFiles_data();
    void refusesBadFiles();
    void fullDiskFailsWithExit4_data();
    void fullDiskFailsWithExit4();
    void writesThroughLinksAndToStandardOutput();
    void signalRemovesPartialFiles();
    void sweepRefusesAnotherSweepsFolder();
    void interruptedSweepResumes();
    void refusesBadInput_data();
    void refusesBadInput();
    void unwritableCsvIsRefused();
    void filesOnTheCommandLineAreChecked();
    void liftOffStopsWithExit3AndKeepsData();
    void csvAndSummary();
    void unboundedRunsStop_data();
    void unboundedRunsStop();
    void optionsOutsideTheWindowAreRefused_data();
    void optionsOutsideTheWindowAreRefused();
    void runSettingRefusalsSayWhatTheWindowSays_data();
    void runSettingRefusalsSayWhatTheWindowSays();
    void listsEveryParameter();
    void sweepAndMergeImplyHeadless();
    void changesTooCloseTogetherAreNamed();

private:
    struct Result {
        int code;
        QString out, err;
    };
    QTemporaryDir m_dir;
    QString m_full;  // a 16 KiB file system, full after the first few files
    bool m_mounted = false;
    // "@/x" in an argument or a redirection is m_dir's x; "@full/x" the small file system's.
    QString place(QString a) const { return a.replace("@full/", m_full + "/").replace("@/", m_dir.path() + "/"); }
    // The default time limit allows minutes under the sanitizers on a busy machine.
    Result run(const QStringList& args, const QString& stdinFile = {}, const QString& stdoutFile = {},
               int timeoutMs = 180000) {
        QProcess p;
        QStringList placed;
        for (const QString& a : args) placed << place(a);
        if (!stdinFile.isEmpty()) p.setStandardInputFile(place(stdinFile));
        if (!stdoutFile.isEmpty()) p.setStandardOutputFile(place(stdoutFile));
        p.start(GYROSPHERE_EXE, placed);
        if (!p.waitForFinished(timeoutMs)) {
            p.kill();
            p.waitForFinished(5000);
            return {-1, "", "timed out"};
        }
        return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1, p.readAllStandardOutput(),
                p.readAllStandardError()};
    }
};

void TestCli::goalSummary() {
    // Case 3's robot sent to (1, 0.5) m: the summary says when it arrived to stay within 5 mm,
    // how fast it moved from then on, and the offset mass moment the controller estimated
    // beside the true one m2 R2 + m3 R3 = 2.8 [0.004, -0.006, -0.007] + 1 [0, 0, 0.01] kg m.
    const Result r = run({"--headless", "--preset", "case3-goal", "--summary", "-"});
    QCOMPARE(r.code, 0);
    const QJsonObject o = QJsonDocument::fromJson(r.out.toUtf8()).object();
    QCOMPARE(o["goal_tolerance"].toDouble(), 0.005);
    QVERIFY(o["goal_error_final"].toDouble() < 0.005);
    const double arrived = o["time_to_goal"].toDouble(-1);
    QVERIFY2(arrived > 2.1 && arrived <= 30, qPrintable(QString::number(arrived)));  // no sooner than the tilt allows (docs/control.md section 7)
    QVERIFY(o["hold_speed_max"].toDouble() < 2e-3);
    QVERIFY(o["tau_peak"].toDouble() > 0 && o["tau_peak"].toDouble() < 1.0);
    const QJsonArray estimate = o["offset_moment_estimate"].toArray(), truth = o["offset_moment_true"].toArray();
    const double expected[3] = {2.8 * 0.004, 2.8 * -0.006, 2.8 * -0.007 + 0.01};
    for (int k = 0; k < 3; ++k) {
        QVERIFY(std::abs(truth[k].toDouble() - expected[k]) < 1e-12);
        // Within 1 %: the estimate's momentum balance leaves out the offsets' own inertia (test_goal).
        QVERIFY2(std::abs(estimate[k].toDouble() - expected[k]) < 0.01 * 0.0224, qPrintable(QString::number(estimate[k].toDouble())));
    }
    // A run of another controller has no goal figures and no estimate.
    const QJsonObject other = QJsonDocument::fromJson(run({"--headless", "--preset", "case2", "--duration", "1", "--summary", "-"}).out.toUtf8()).object();
    QVERIFY(!other.contains("time_to_goal") && !other.contains("offset_moment_estimate"));
}

void TestCli::goalFigures() {
    // --figures of a goal run adds the centre's track against the goal and its distance over time;
    // of a path run, against the path. Other runs have neither.
    QTemporaryDir dir;
    const QString point = dir.filePath("point"), circle = dir.filePath("circle"), other = dir.filePath("other");
    QCOMPARE(run({"--headless", "--preset", "case3-goal", "--duration", "2", "--figures", point}).code, 0);
    QCOMPARE(run({"--headless", "--preset", "case3-goal", "--duration", "2", "--set", "goal=0,0.5,0", "--set", "path=circle",
                  "--set", "path_radius=0.5", "--figures", circle})
                 .code,
             0);
    QCOMPARE(run({"--headless", "--preset", "case2", "--duration", "0.5", "--figures", other}).code, 0);
    const auto svg = [](const QString& file) {
        QFile f(file);
        return f.open(QIODevice::ReadOnly) ? QString::fromUtf8(f.readAll()) : QString();
    };
    for (const QString& folder : {point, circle}) {
        for (const char* name : {"goal-track.png", "goal-distance.png"}) {
            QFile f(QDir(folder).filePath(name));
            QVERIFY2(f.open(QIODevice::ReadOnly), qPrintable(f.fileName()));
            const QByteArray bytes = f.readAll();
            QVERIFY(bytes.startsWith("\x89PNG") && bytes.right(8).startsWith("IEND") && bytes.size() > 5000);
        }
    }
    QVERIFY(svg(QDir(point).filePath("goal-track.svg")).contains("Track of the centre against the goal"));
    QVERIFY(svg(QDir(point).filePath("goal-distance.svg")).contains("Distance to the goal"));
    QVERIFY(svg(QDir(circle).filePath("goal-track.svg")).contains("Track of the centre against the path"));
    QVERIFY(svg(QDir(circle).filePath("goal-distance.svg")).contains("Distance to the path"));
    QVERIFY(QFile::exists(QDir(other).filePath("eta.png")) && !QFile::exists(QDir(other).filePath("goal-track.png")));
}

void TestCli::initTestCase() {
    QVERIFY(m_dir.isValid());
    QCOMPARE(mkfifo(m_dir.filePath("fifo").toLocal8Bit().constData(), 0600), 0);
    const auto write = [&](const char* name, const QByteArray& bytes) {
        QFile f(m_dir.filePath(name));
        QVERIFY(f.open(QIODevice::WriteOnly) && f.write(bytes) == bytes.size());
    };
    write("large.json", QByteArray(9 << 20, ' '));
    // Sessions with what Qt's parser accepts and JSON does not, or a key the format does not know.
    QByteArray session = "{\"format\": \"gyrosphere-session\", \"version\": 1, \"preset\": \"case2\", \"parameters\": " +
                         QJsonDocument(gyro::parametersToJson(gyro::Parameters::defaults())).toJson(QJsonDocument::Compact) + ","
                         " \"integrator\": {\"stepper\": \"dopri5\", \"rtol\": 1e-10, \"atol\": 1e-12, \"dt\": 0.001},"
                         " \"sample_dt\": 0.01, \"duration\": 0.2, \"timeline\": []}";
    write("good.session.json", session);
    write("nul.session.json", QByteArray(session).replace("\"case2\"", QByteArray("\"ca\0se2\"", 8)));
    write("control.session.json", QByteArray(session).replace("\"case2\"", "\"ca\x1bse2\""));
    write("unknown-key.session.json", QByteArray(session).replace("\"timeline\"", "\"comment\": \"mine\", \"timeline\""));
    write("unknown-key.set.json", "{\"format\": \"gyrosphere-parameter-set\", \"version\": 1, \"name\": \"lab\", "
                                  "\"parameters\": {}, \"gains\": {}}");
    // A full disk: a tmpfs of 16 KiB (needs root, which CI has).
    m_full = m_dir.filePath("full");
    QVERIFY(QDir().mkpath(m_full));
    QProcess mount;
    mount.start("mount", {"-t", "tmpfs", "-o", "size=16k", "tmpfs", m_full});
    m_mounted = mount.waitForFinished(10000) && mount.exitStatus() == QProcess::NormalExit && mount.exitCode() == 0;
    QVERIFY2(m_mounted, "mounting a small tmpfs needs root: run the tests as root (CI does)");
}

void TestCli::cleanupTestCase() {
    if (m_mounted) QProcess::execute("umount", {m_full});
}

void TestCli::refusesBadFiles_data() {
    QTest::addColumn<QStringList>("args");
    QTest::addColumn<QString>("stdinFile");
    QTest::addColumn<int>("code");
    QTest::addColumn<QStringList>("mustSay");
    const auto row = [](const char* name, QStringList args, QString in, int code, QStringList say) {
        QTest::newRow(name) << (QStringList{"--headless"} + args) << in << code << say;
    };
    // Endless or blocking input: once 7 GB of memory, or waiting for ever.
    row("session-dev-zero", {"--session", "/dev/zero"}, {}, 2,
        {"option --session: /dev/zero: cannot read '/dev/zero': it is a character device, not a regular file",
         "give a file, or - for standard input"});
    row("session-dev-urandom", {"--session", "/dev/urandom"}, {}, 2, {"cannot read '/dev/urandom': it is a character device"});
    row("session-fifo-without-writer", {"--session", "@/fifo"}, {}, 2, {"it is a FIFO (named pipe), not a regular file"});
    row("params-dev-zero", {"--params", "/dev/zero"}, {}, 2, {"option --params: /dev/zero: cannot read '/dev/zero': it is a character device"});
    row("session-folder", {"--session", "/tmp"}, {}, 2, {"cannot read '/tmp': it is a folder"});
    row("session-over-the-cap", {"--session", "@/large.json"}, {}, 2,
        {"it holds more than 8.0 MiB, the most a session or parameter set may hold (9.0 MiB)"});
    row("session-stdin-endless", {"--session", "-"}, "/dev/zero", 2,
        {"option --session: -: cannot read standard input: it holds more than 8.0 MiB"});
    // Lax parsing.
    row("session-nul-in-string", {"--session", "@/nul.session.json"}, {}, 2,
        {"nul.session.json: line 1, column 61: a control character (U+0000) inside a string"});
    row("session-control-in-string", {"--session", "@/control.session.json"}, {}, 2,
        {"line 1, column 61: a control character (U+001B) inside a string"});
    row("session-unknown-key", {"--session", "@/unknown-key.session.json"}, {}, 2,
        {"unknown-key.session.json: comment: unknown key (allowed: format, version, program, preset"});
    row("params-unknown-key", {"--params", "@/unknown-key.set.json"}, {}, 2, {"unknown-key.set.json: gains: unknown key"});
    // Writes where no regular file is.
    row("csv-dev-full", {"--duration", "0.1", "--csv", "/dev/full"}, {}, 2,
        {"option --csv: cannot write '/dev/full': it is a character device, not a regular file (give a file's path, or - for standard output)"});
    row("csv-fifo", {"--duration", "0.1", "--csv", "@/fifo"}, {}, 2, {"option --csv:", "it is a FIFO (named pipe)"});
    row("summary-folder", {"--duration", "0.1", "--summary", "/tmp"}, {}, 2, {"option --summary: cannot write '/tmp': it is a folder"});
    row("csv-and-summary-both-stdout", {"--duration", "0.1", "--csv", "-", "--summary", "-"}, {}, 2,
        {"only one of them can be - (standard output)"});
    row("resume-without-sweep", {"--duration", "0.1", "--resume"}, {}, 2, {"option --resume does not apply to a headless run: it belongs to a sweep"});
}

void TestCli::refusesBadFiles() {
    QFETCH(QStringList, args);
    QFETCH(QString, stdinFile);
    QFETCH(int, code);
    QFETCH(QStringList, mustSay);
    QElapsedTimer clock;
    clock.start();
    const Result r = run(args, stdinFile);
    QCOMPARE(r.code, code);
    for (const QString& say : mustSay) QVERIFY2(r.err.contains(place(say)), qPrintable(r.err));
    QVERIFY2(clock.elapsed() < 10000, "refused at once, not after reading without end");
    struct stat st;
    QVERIFY(stat("/dev/full", &st) == 0 && S_ISCHR(st.st_mode));  // the device is still a device
    QVERIFY(stat(m_dir.filePath("fifo").toLocal8Bit().constData(), &st) == 0 && S_ISFIFO(st.st_mode));
}

void TestCli::fullDiskFailsWithExit4_data() {
    QTest::addColumn<QStringList>("args");
    QTest::addColumn<QString>("stdoutFile");
    QTest::addColumn<QStringList>("mustSay");
    QTest::newRow("csv") << QStringList{"--duration", "1", "--csv", "@full/run.csv"} << QString()
                         << QStringList{"option --csv: cannot write '@full/run.csv' (No space left on device)"};
    QTest::newRow("csv-and-summary") << QStringList{"--duration", "0.1", "--csv", "@full/a.csv", "--summary", "@full/run.json"} << QString()
                             << QStringList{"option --csv: cannot write '@full/a.csv' (No space left on device)",
                                            "option --summary: cannot write '@full/run.json' (No space left on device)"};
    QTest::newRow("figures") << QStringList{"--duration", "2", "--figures", "@full/figures"} << QString()
                             << QStringList{"option --figures: cannot write '@full/figures/eta.svg' (No space left on device)"};
    QTest::newRow("standard-output") << QStringList{"--duration", "0.1"} << "/dev/full"
                                     << QStringList{"cannot write standard output (No space left on device)"};
    QTest::newRow("csv-to-standard-output") << QStringList{"--duration", "0.1", "--csv", "-"} << "/dev/full"
                                            << QStringList{"option --csv: cannot write standard output (No space left on device)"};
}

void TestCli::fullDiskFailsWithExit4() {
    QFETCH(QStringList, args);
    QFETCH(QString, stdoutFile);
    QFETCH(QStringList, mustSay);
    // Filled to the last byte first.
    QProcess::execute("sh", {"-c", "cat /dev/zero > '" + m_full + "/filler' 2>/dev/null"});
    const Result r = run(QStringList{"--headless"} + args, {}, stdoutFile);
    QCOMPARE(r.code, 4);
    for (const QString& say : mustSay) QVERIFY2(r.err.contains(place(say)), qPrintable(r.err));
    // Nothing said in vain: every error line names its file and the reason.
    for (const QString& line : r.err.split('\n', Qt::SkipEmptyParts))
        if (line.startsWith("gyrosphere: error:")) QVERIFY2(line.contains("cannot write"), qPrintable(r.err));
    // Every file is there whole, or not at all and named; no temporary file is left.
    const QDir dir(m_full + "/figures");
    int named = 0;
    for (const char* name : {"w20.png", "w20.svg", "position.png", "position.svg", "path.png", "path.svg", "axis-trace.png",
                             "axis-trace.svg", "eta.png", "eta.svg"}) {
        QFile f(dir.filePath(name));
        if (!f.open(QIODevice::ReadOnly)) {
            named += r.err.contains("cannot write '" + dir.filePath(name) + "' (No space left on device)");
            continue;
        }
        const QByteArray bytes = f.readAll();
        QVERIFY2(QString(name).endsWith(".png") ? bytes.right(8).startsWith("IEND") : bytes.trimmed().endsWith("</svg>"), name);
    }
    if (QTest::currentDataTag() == QString("figures")) QCOMPARE(named, 10);
    QProcess find;
    find.start("find", {m_full, "-name", "*.part"});
    QVERIFY(find.waitForFinished());
    QCOMPARE(find.readAllStandardOutput(), QByteArray());
    QProcess::execute("sh", {"-c", "rm -rf '" + m_full + "'/*"});
}

void TestCli::writesThroughLinksAndToStandardOutput() {
    QTemporaryDir dir;
    QVERIFY(QFile::link("target.csv", dir.filePath("link.csv")));
    Result r = run({"--headless", "--duration", "0.1", "--csv", dir.filePath("link.csv")});
    QCOMPARE(r.code, 0);
    QVERIFY(QFileInfo(dir.filePath("link.csv")).isSymLink());
    QFile target(dir.filePath("target.csv"));
    QVERIFY(target.open(QIODevice::ReadOnly));
    QCOMPARE(QString(target.readAll()).split('\n', Qt::SkipEmptyParts).size(), 1 + 11);
    // "-": the CSV alone on standard output, the human summary on standard error.
    r = run({"--headless", "--duration", "0.1", "--csv", "-"});
    QCOMPARE(r.code, 0);
    const QStringList lines = r.out.split('\n', Qt::SkipEmptyParts);
    QCOMPARE(lines.size(), 1 + 11);
    QVERIFY(lines[0].startsWith("t,x,y,z,") && lines[11].startsWith("0.1,"));
    QVERIFY2(r.err.contains("finished at t = 0.1 s"), qPrintable(r.err));
    r = run({"--headless", "--duration", "0.1", "--summary", "-"});
    QCOMPARE(r.code, 0);
    QCOMPARE(QJsonDocument::fromJson(r.out.toUtf8()).object()["status"].toString(), QString("finished"));
    // And a session from standard input.
    r = run({"--headless", "--session", "-"}, "@/good.session.json");
    QCOMPARE(r.code, 0);
    QVERIFY2(r.out.contains("gyrosphere case2:") && r.out.contains("0.2 s simulated"), qPrintable(r.out));
}

void TestCli::signalRemovesPartialFiles() {
    // A long run (rk4 at its smallest step, 0.1 ms: seconds of wall time), stopped while its CSV is being written.
    for (const int sig : {SIGINT, SIGTERM}) {
        QTemporaryDir dir;
        const QString csv = dir.filePath("run.csv");
        QProcess p;
        p.start(GYROSPHERE_EXE, {"--headless", "--preset", "case3", "--duration", "60", "--stepper", "rk4", "--dt", "1e-4",
                                 "--csv", csv});
        QVERIFY(p.waitForStarted());
        QTRY_VERIFY_WITH_TIMEOUT(QFileInfo::exists(csv + ".part"), 20000);
        ::kill(static_cast<pid_t>(p.processId()), sig);
        QVERIFY(p.waitForFinished(20000));
        QCOMPARE(p.exitStatus(), QProcess::CrashExit);  // ended by the signal, as the shell expects
        QVERIFY(!QFileInfo::exists(csv + ".part"));
        QVERIFY(!QFileInfo::exists(csv));
    }
}

void TestCli::sweepRefusesAnotherSweepsFolder() {
    QTemporaryDir dir;
    const QStringList sweep = {"--headless", "--duration", "0.2", "--sweep", "K1=1,2", "--out-dir", dir.path()};
    // Files of the user's own, even with names like a run's, are no sweep's.
    for (const char* name : {"notes.txt", "run-99999999999999999999.csv", "run-1.csv"}) QFile(dir.filePath(name)).open(QIODevice::WriteOnly);
    QCOMPARE(run(sweep).code, 0);
    Result r = run(sweep);
    QCOMPARE(r.code, 2);
    QVERIFY2(r.err.contains("option --out-dir: '" + dir.path() + "' holds a sweep's files already (run-001.csv, ...): give --resume"),
             qPrintable(r.err));
    r = run({"--headless", "--duration", "0.2", "--sweep", "K1=1,3", "--out-dir", dir.path(), "--resume"});
    QCOMPARE(r.code, 2);
    QVERIFY2(r.err.contains("holds another sweep's files (run-002.session.json is not this sweep's run-002: K1=3)"), qPrintable(r.err));
    r = run({"--headless", "--duration", "0.2", "--sweep", "mu_i=0.1,0.2", "--out-dir", dir.path(), "--resume"});
    QCOMPARE(r.code, 2);
    QVERIFY2(r.err.contains("holds another sweep's files (its sweep.csv has the columns run,K1,"), qPrintable(r.err));
    r = run({"--headless", "--duration", "0.2", "--sweep", "K1=1", "--out-dir", dir.path(), "--resume"});
    QCOMPARE(r.code, 2);
    QVERIFY2(r.err.contains("run-002.csv is beyond this sweep's 1 runs"), qPrintable(r.err));
    r = run(sweep + QStringList{"--resume"});
    QCOMPARE(r.code, 0);
    QVERIFY2(r.out.contains("2 finished before are kept"), qPrintable(r.out));
}

void TestCli::interruptedSweepResumes() {
    // Twelve runs of 20,000 rk4 steps each, two at a time.
    QTemporaryDir dir, whole;
    const auto sweep = [](const QString& out) {
        return QStringList{"--headless", "--preset", "case3", "--duration", "2", "--stepper", "rk4", "--dt", "1e-4",
                           "--sweep", "K1=0.5:2:12", "--jobs", "2", "--out-dir", out};
    };
    const auto rows = [](const QString& folder) {
        QFile f(QDir(folder).filePath("sweep.csv"));
        QStringList out;
        if (!f.open(QIODevice::ReadOnly)) return out;
        for (const QString& line : QString(f.readAll()).split('\n', Qt::SkipEmptyParts))
            out << line.section(',', 0, -2);  // wall time aside
        return out;
    };
    const auto parts = [](const QString& folder) { return QDir(folder).entryList({"*.part"}); };
    QCOMPARE(run(sweep(whole.path())).code, 0);
    QCOMPARE(rows(whole.path()).size(), 1 + 12);

    // SIGTERM once two runs are done: sweep.csv holds exactly the finished runs, no .part is left.
    QProcess p;
    p.start(GYROSPHERE_EXE, sweep(dir.path()));
    QTRY_VERIFY_WITH_TIMEOUT(rows(dir.path()).size() >= 3, 120000);
    p.terminate();
    QVERIFY(p.waitForFinished(60000));
    QCOMPARE(p.exitCode(), 3);
    QVERIFY2(p.readAllStandardError().contains("--resume finishes it"), "the interruption is reported");
    QVERIFY(parts(dir.path()).isEmpty());
    const QStringList kept = rows(dir.path());
    QVERIFY(kept.size() < 1 + 12);
    // Two runs at a time: the runs that finished need not be the first ones (run-002 may finish
    // before run-001); each kept row is its run's row of the uninterrupted sweep.
    const QStringList all = rows(whole.path());
    for (int i = 1; i < kept.size(); ++i) {
        const QString name = kept[i].section(',', 0, 0);
        const auto same = std::find_if(all.begin(), all.end(), [&](const QString& r) { return r.section(',', 0, 0) == name; });
        QVERIFY2(same != all.end(), qPrintable(name));
        QCOMPARE(kept[i], *same);
        QVERIFY(QFileInfo::exists(dir.filePath(name + ".session.json")));
    }
    QCOMPARE(QDir(dir.path()).entryList({"run-*.csv"}).size(), kept.size() - 1);

    // kill -9 while it resumes: the .part files stay behind, until the next run in that folder.
    p.start(GYROSPHERE_EXE, sweep(dir.path()) + QStringList{"--resume"});
    QTRY_VERIFY_WITH_TIMEOUT(!parts(dir.path()).isEmpty(), 30000);
    p.kill();
    QVERIFY(p.waitForFinished(30000));
    QVERIFY(!parts(dir.path()).isEmpty());
    const Result r = run(sweep(dir.path()) + QStringList{"--resume"});
    QCOMPARE(r.code, 0);
    QVERIFY(parts(dir.path()).isEmpty());
    QCOMPARE(rows(dir.path()), rows(whole.path()));
    for (const QString& name : QDir(whole.path()).entryList({"run-*.csv"})) {
        QFile a(whole.filePath(name)), b(dir.filePath(name));
        QVERIFY(a.open(QIODevice::ReadOnly) && b.open(QIODevice::ReadOnly));
        QCOMPARE(b.readAll(), a.readAll());
    }
}

void TestCli::refusesBadInput_data() {
    QTest::addColumn<QStringList>("args");
    QTest::addColumn<QStringList>("mustSay");
    const auto row = [](const char* name, QStringList args, QStringList say) { QTest::newRow(name) << args << say; };
    row("unknown-parameter-with-suggestion", {"--set", "mu_kk=0.2"}, {"unknown parameter 'mu_kk'", "did you mean mu_k?"});
    row("unknown-parameter", {"--set", "nosuch=1"}, {"nosuch", "--list-params"});
    row("wrong-vector-length", {"--set", "R2=0.1,0.2"}, {"R2", "2 component(s)", "three numbers"});
    row("nan", {"--set", "mu=nan"}, {"mu", "not finite"});
    row("negative-mass", {"--set", "m1=-1"}, {"m1 = -1", "out of range", "(0, 1000]"});
    row("text-for-number", {"--set", "K2=fast"}, {"K2", "'fast' is not a number"});
    row("triangle-inequality", {"--set", "J2=0.001,0.001,0.02"}, {"J2", "triangle inequality"});
    row("offset-outside-shell", {"--set", "R3=0,0.2,0"}, {"R3", "inside the shell", "r = 0.15 m"});
    row("kinetic-above-static", {"--set", "mu_k=0.9"}, {"mu_k = 0.9", "mu = 0.8"});
    row("not-an-assignment", {"--set", "mu"}, {"NAME=VALUE"});
    row("negative-duration", {"--duration", "-1"}, {"option --duration: duration = -1 is out of range", "[0, 1000000]"});
    row("zero-rtol", {"--rtol", "0"}, {"option --rtol: rtol = 0 is out of range", "[1e-14, 0.001]"});
    row("text-atol", {"--atol", "small"}, {"--atol", "'small'"});
    row("bad-stepper", {"--stepper", "euler"}, {"--stepper", "'euler'", "dopri5, rkck54, rkf78, bulirsch_stoer, rk4"});
    row("bad-preset", {"--preset", "case9"}, {"--preset", "'case9'", "case1, case2, case3, case3-goal, free"});
    row("missing-value", {"--duration"}, {"--duration needs a value"});
    row("unknown-option", {"--speed", "2"}, {"unknown option '--speed'"});
    row("bad-sample-dt", {"--sample-dt", "0"}, {"--sample-dt"});
    const QString out = QDir::temp().filePath("gyrosphere-test-cli-sweep");
    row("sweep-without-out-dir", {"--sweep", "K1=1,2"}, {"--sweep needs --out-dir"});
    row("sweep-unknown-parameter", {"--sweep", "K3=1,2", "--out-dir", out}, {"--sweep 'K3=1,2'", "unknown parameter 'K3'"});
    row("sweep-of-a-vector", {"--sweep", "R2=0:1:2", "--out-dir", out}, {"R2 is not a single number"});
    row("sweep-count-zero", {"--sweep", "K1=0:1:0", "--out-dir", out}, {"the count '0' is not allowed"});
    row("sweep-value-out-of-range", {"--sweep", "K1=-1,2", "--out-dir", out}, {"K1 = -1 is out of range"});
    row("sweep-twice", {"--sweep", "K1=1,2", "--sweep", "K1=3", "--out-dir", out}, {"K1 is swept twice"});
    row("sweep-unphysical-combination", {"--sweep", "mu_k=0.5,0.9", "--out-dir", out},
        {"run-002 (mu_k=0.9)", "mu_k = 0.9"});
    row("sweep-out-dir-through-a-file", {"--sweep", "K1=1,2", "--out-dir", "/proc/self/status/runs"},
        {"--out-dir", "cannot make the folder '/proc/self/status/runs'"});
    row("jobs-zero", {"--jobs", "0"}, {"--jobs", "'0'", "1 to 256"});
    row("jobs-without-sweep", {"--jobs", "2"}, {"option --jobs does not apply to a headless run", "belongs to a sweep"});
    row("session-with-preset", {"--session", "x.json"},
        {"options --preset, --duration do not apply to a headless replay of a session", "the session fixes"});
    row("params-with-preset", {"--params", "x.json"}, {"--params", "not both"});
    // The run-settings table's ranges.
    row("rk4-step-of-5-s", {"--stepper", "rk4", "--dt", "5"}, {"option --dt: dt = 5 is out of range (allowed: a time in s in [0.0001, 0.02])"});
    row("rtol-1e300", {"--rtol", "1e300"}, {"option --rtol: rtol = 1e+300 is out of range"});
    row("atol-2", {"--atol", "2"}, {"option --atol: atol = 2 is out of range (allowed: a number in [1e-16, 0.001])"});
    row("sample-dt-1e-300", {"--sample-dt", "1e-300"}, {"option --sample-dt: sample_dt = 1e-300 is out of range"});
    row("more-samples-than-a-run-holds", {"--sample-dt", "0.0001", "--duration", "10000"},
        {"run settings: sample_dt = 0.0001 over duration = 10000 s makes 100000000 samples; a run holds at most 10000000"});
    // v_eps below what any stepper integrates (and, at 1e-300, below
    // what its square holds: the forces came out NaN and were reported as lift-off).
    row("v_eps-1e-12-case2", {"--set", "mu_r=1", "--set", "v_eps=1e-12"},
        {"parameter v_eps = 1e-12 is out of range (allowed: a number in [1e-06, 1])"});
    row("v_eps-1e-12-case3", {"--preset", "case3", "--set", "mu_r=1", "--set", "v_eps=1e-12"}, {"parameter v_eps = 1e-12 is out of range"});
    row("v_eps-1e-300-free", {"--preset", "free", "--set", "w10_0=-100,100,-100", "--set", "theta_dot0=10000", "--set", "mu_r=1",
                              "--set", "v_eps=1e-300"},
        {"parameter v_eps = 1e-300 is out of range"});
    row("v_eps-1e-300-not-lift-off", {"--set", "mu_r=1", "--set", "v_eps=1e-300"}, {"parameter v_eps = 1e-300 is out of range"});
    // Sweeps counted before anything is allocated, options held to their mode,
    // numbers read strictly.
    row("sweep-of-a-million-runs", {"--sweep", "K1=0:1:1000", "--sweep", "K2=0:1:1000", "--out-dir", out},
        {"option --sweep: 1000 x 1000 values make 1000000 runs; a sweep runs at most 10000", "use fewer values"});
    row("csv-with-sweep", {"--sweep", "K1=1,2", "--out-dir", out, "--csv", "x.csv"},
        {"option --csv does not apply to a sweep", "into --out-dir"});
    row("summary-with-sweep", {"--sweep", "K1=1,2", "--out-dir", out, "--summary", "s.json", "--figures", "f"},
        {"option --summary does not apply to a sweep"});
    row("jobs-and-out-dir-with-session", {"--session", "x.json", "--jobs", "2", "--out-dir", out},
        {"options --preset, --duration, --jobs, --out-dir do not apply to a headless replay of a session"});
    row("out-dir-without-sweep", {"--out-dir", out}, {"option --out-dir does not apply to a headless run", "add --sweep"});
    row("run-for-headless", {"--run-for", "2"}, {"option --run-for does not apply to a headless run", "belongs to the window"});
    row("screenshot-headless", {"--screenshot", "x.png"}, {"option --screenshot does not apply to a headless run"});
    row("list-params-with-csv", {"--list-params", "--csv", "x.csv"},
        {"options --preset, --duration, --csv do not apply to --list-params and --version"});
    row("flag-with-a-value", {"--headless=yes"}, {"option --headless takes no value"});
    row("jobs-fraction", {"--sweep", "K1=1,2", "--out-dir", out, "--jobs", "1.5"},
        {"option --jobs: '1.5' is not allowed (allowed: a whole number of parallel runs, 1 to 256)"});
    row("jobs-hex", {"--jobs", "0x2"}, {"option --jobs: '0x2' is not allowed"});
    row("hex-number", {"--set", "K1=0x10"}, {"parameter K1: '0x10' is not a number"});
    row("hex-component", {"--set", "R2=0,0x1,0"}, {"parameter R2: '0,0x1,0' is not a number"});
    row("trailing-garbage", {"--set", "K1=1.5x"}, {"parameter K1: '1.5x' is not a number"});
    row("exponent-without-digits", {"--set", "K1=1e"}, {"parameter K1: '1e' is not a number"});
    row("lone-point", {"--set", "K1=."}, {"parameter K1: '.' is not a number"});
    row("inf-text", {"--set", "K1=-infinity"}, {"parameter K1: '-infinity' is not finite"});
    row("beyond-a-double", {"--set", "K1=1e400"}, {"parameter K1: '1e400' is beyond what a double holds"});
    row("below-a-double", {"--set", "mu_r=1e-400"}, {"parameter mu_r: '1e-400' is beyond what a double holds"});
    row("switch-as-number", {"--set", "friction_spin=2"}, {"parameter friction_spin: '2' is not a switch value"});
    row("empty-list-component", {"--set", "w_d=1,,0"}, {"parameter w_d: '1,,0' is not a number"});
    row("hex-dt", {"--dt", "0x1p-10"}, {"option --dt: dt: '0x1p-10' is not a number"});
    row("hex-duration", {"--duration", "0x10"}, {"option --duration: duration: '0x10' is not a number"});
    row("hex-run-for", {"--run-for", "0x10"}, {"option --run-for: '0x10' is not allowed"});
    row("sweep-hex-value", {"--sweep", "K1=0x10,1", "--out-dir", out}, {"option --sweep 'K1=0x10,1'", "'0x10' is not a number"});
    row("sweep-count-fraction", {"--sweep", "K1=0:1:2.5", "--out-dir", out}, {"the count '2.5' is not allowed"});
    row("sweep-count-plus", {"--sweep", "K1=0:1:+3", "--out-dir", out}, {"the count '+3' is not allowed"});
    row("figures-where-no-folder-can-be", {"--figures", "/proc/gyrosphere-figures"}, {"--figures", "cannot make the folder"});
}

void TestCli::filesOnTheCommandLineAreChecked() {
    QTemporaryDir dir;
    Result r = run({"--headless", "--session", dir.filePath("missing.json")});
    QCOMPARE(r.code, 2);
    QVERIFY2(r.err.contains("--session") && r.err.contains("missing.json") && r.err.contains("cannot read"), qPrintable(r.err));
    QFile bad(dir.filePath("set.json"));
    QVERIFY(bad.open(QIODevice::WriteOnly));
    bad.write("{\"format\": \"gyrosphere-parameter-set\", \"version\": 1, \"name\": \"lab\", \"parameters\": {\"R2\": [0, 0]}}");
    bad.close();
    r = run({"--headless", "--params", dir.filePath("set.json")});
    QCOMPARE(r.code, 2);
    QVERIFY2(r.err.contains("set.json: parameters.R2: expected a list of 3 numbers"), qPrintable(r.err));
    // A good set runs, under its own name.
    QVERIFY(bad.open(QIODevice::WriteOnly | QIODevice::Truncate));
    bad.write("{\"format\": \"gyrosphere-parameter-set\", \"version\": 1, \"name\": \"lab\", \"duration\": 0.5, "
              "\"parameters\": {\"K1\": 2.5}}");
    bad.close();
    r = run({"--headless", "--params", dir.filePath("set.json")});
    QCOMPARE(r.code, 0);
    QVERIFY2(r.out.contains("gyrosphere lab:") && r.out.contains("0.5 s simulated"), qPrintable(r.out));
}

void TestCli::refusesBadInput() {
    QFETCH(QStringList, args);
    QFETCH(QStringList, mustSay);
    QElapsedTimer clock;
    clock.start();
    const Result r = run(QStringList{"--headless", "--preset", "case2", "--duration", "0.2"} + args);
    QVERIFY2(clock.elapsed() < 10000, "a refusal comes at once, before any run or allocation");
    QCOMPARE(r.code, 2);
    for (const QString& s : mustSay) QVERIFY2(r.err.contains(s), qPrintable(r.err));
    QVERIFY(r.out.isEmpty());  // refused before any run
    QVERIFY(!QFileInfo::exists(QDir::temp().filePath("gyrosphere-test-cli-sweep")));  // and before any folder is made
}

void TestCli::unwritableCsvIsRefused() {
    const Result r = run({"--headless", "--duration", "0.1", "--csv", "/nonexistent-folder/out.csv"});
    QCOMPARE(r.code, 2);
    QVERIFY2(r.err.contains("--csv") && r.err.contains("/nonexistent-folder/out.csv"), qPrintable(r.err));
}

void TestCli::liftOffStopsWithExit3AndKeepsData() {
    QTemporaryDir dir;
    const QString csv = dir.filePath("lift.csv"), summary = dir.filePath("lift.json");
    const Result r = run({"--headless", "--preset", "case1", "--duration", "3", "--set", "theta_dot0=0", "--set",
                          "R2=0,0,0.1", "--set", "impulse=20,0,0", "--set", "impulse_t=1", "--csv", csv, "--summary",
                          summary});
    QCOMPARE(r.code, 3);
    QVERIFY2(r.err.contains("lift-off at t = 0.0166"), qPrintable(r.err));
    QFile f(csv);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QStringList lines = QString(f.readAll()).split('\n', Qt::SkipEmptyParts);
    QCOMPARE(lines.size(), 3);  // header, t = 0 and t = 0.01: everything before the lift-off
    QFile s(summary);
    QVERIFY(s.open(QIODevice::ReadOnly));
    const QJsonObject o = QJsonDocument::fromJson(s.readAll()).object();
    QCOMPARE(o["status"].toString(), QString("lift_off"));
    QVERIFY(o["final_state"].toObject()["t"].toDouble() > 0.0166);
}

void TestCli::unboundedRunsStop_data() {
    // Allowed values, absurd together. Each run must end with exit 3 and a
    // reason a user can act on, within seconds, not after minutes or hours (the first three
    // took over 60 s each before the guard spanned restarts; the gains and the fast rotor over
    // 100 s).
    QTest::addColumn<QStringList>("args");
    QTest::addColumn<QStringList>("reason");
    const auto row = [](const char* name, QStringList args, QStringList reason) { QTest::newRow(name) << args << reason; };
    row("impulse-of-1000-N-m-for-1e6-s", {"--preset", "case1", "--set", "impulse=1000,1000,1000", "--set", "impulse_t=1000000"},
        {"too stiff or too fast for dopri5", "a run may take at most 50000 steps per simulated second", "the fastest body turns at"});
    row("rolling-friction-mu_r-1-v_eps-1e-6-case2", {"--preset", "case2", "--set", "mu_r=1", "--set", "v_eps=1e-6"},
        {"too stiff", "the rolling friction acts on a time scale of", "raise v_eps or lower mu_r"});
    row("rolling-friction-mu_r-1-v_eps-1e-6-case3", {"--preset", "case3", "--set", "mu_r=1", "--set", "v_eps=1e-6"},
        {"too stiff", "the rolling friction acts on a time scale of"});
    row("free-fast-rotor-and-rolling-friction", {"--preset", "free", "--set", "w10_0=-100,100,-100", "--set",
                                                 "theta_dot0=10000", "--set", "mu_r=1", "--set", "v_eps=1e-6"},
        {"too stiff or too fast for dopri5"});
    row("feedback-gains-of-1000", {"--preset", "case3", "--set", "K1=1000", "--set", "K2=1000"},
        {"too stiff or too fast", "the feedback gains (K1 = 1000, K2 = 1000 N m s/rad)", "lower them"});
    row("rotor-at-1e4-rad-s-under-rtol-1e-14", {"--preset", "case2", "--set", "theta_dot0=10000", "--rtol", "1e-14", "--atol", "1e-16"},
        {"too stiff or too fast for dopri5", "loosen rtol (1e-14)"});
    row("rk4-too-coarse-for-a-fast-rotor", {"--preset", "case1", "--set", "theta_dot0=10000", "--stepper", "rk4", "--dt", "0.02"},
        {"the run diverged at t = ", "rk4's fixed step dt = 0.02 s is too coarse here", "about 0.0025 s"});
}

void TestCli::unboundedRunsStop() {
    QFETCH(QStringList, args);
    QFETCH(QStringList, reason);
    QElapsedTimer clock;
    clock.start();
    const Result r = run(QStringList{"--headless"} + args, {}, {}, 30000);
    qInfo("ended after %.1f s wall time", clock.elapsed() / 1000.0);
    QVERIFY2(r.code != -1, "the run did not end within 30 s");
    QCOMPARE(r.code, 3);
    QVERIFY2(r.err.contains("the run stopped early"), qPrintable(r.err));
    for (const QString& s : reason) QVERIFY2(r.err.contains(s), qPrintable(r.err));
    QVERIFY2(!r.err.contains("lift-off"), qPrintable(r.err));
}

void TestCli::optionsOutsideTheWindowAreRefused_data() {
    QTest::addColumn<QStringList>("args");
    QTest::addColumn<QString>("mustSay");
    QTest::newRow("csv") << QStringList{"--csv", "x.csv"} << "option --csv does not apply to the window: it belongs to --headless runs";
    QTest::newRow("duration") << QStringList{"--duration", "5"} << "option --duration does not apply to the window: the window runs until paused";
    QTest::newRow("sweep-folder") << QStringList{"--out-dir", "d", "--resume"} << "options --out-dir, --resume do not apply to the window";
    QTest::newRow("jobs") << QStringList{"--jobs", "2"} << "option --jobs does not apply to the window";
    // --sweep implies --headless: a window's option beside it is refused without a word of --headless.
    QTest::newRow("video-with-a-sweep") << QStringList{"--sweep", "K1=1,2", "--out-dir", "d", "--video", "x.mp4"}
                                        << "option --video does not apply to a sweep (--sweep): it belongs to the window, "
                                           "and a sweep or a merge runs without one (options of a sweep";
    QTest::newRow("figures-and-summary") << QStringList{"--figures", "d", "--summary", "s.json"}
                                         << "options --figures, --summary do not apply to the window";
}

void TestCli::optionsOutsideTheWindowAreRefused() {
    QFETCH(QStringList, args);
    QFETCH(QString, mustSay);
    const Result r = run(args, {}, {}, 30000);
    QCOMPARE(r.code, 2);
    QVERIFY2(r.err.contains(mustSay), qPrintable(r.err));
}

void TestCli::runSettingRefusalsSayWhatTheWindowSays_data() {
    // The window's integrator panel shows "Integrator not changed: " + the same function's text
    // (test_gui's integratorRefusalSaysWhatTheCommandLineSays).
    QTest::addColumn<QString>("setting");
    QTest::addColumn<QString>("text");
    QTest::newRow("dt-5") << "dt" << "5";
    QTest::newRow("rtol-1e300") << "rtol" << "1e300";
    QTest::newRow("atol-2") << "atol" << "2";
    QTest::newRow("dt-hex") << "dt" << "0x10";
    QTest::newRow("sample_dt-1e-300") << "sample_dt" << "1e-300";
}

void TestCli::runSettingRefusalsSayWhatTheWindowSays() {
    QFETCH(QString, setting);
    QFETCH(QString, text);
    const gyro::RunSettingSpec& spec = *gyro::findRunSetting(setting.toStdString());
    QString expected;
    try {
        gyro::parseRunSetting(spec, text.toStdString());
    } catch (const gyro::InputError& e) {
        expected = e.what();
    }
    QVERIFY(!expected.isEmpty());
    const Result r = run({"--headless", "--preset", "case2", "--duration", "0.2", spec.option, text});
    QCOMPARE(r.code, 2);
    QCOMPARE(r.err.trimmed(), "gyrosphere: error: option " + QString(spec.option) + ": " + expected);
}

void TestCli::csvAndSummary() {
    QTemporaryDir dir;
    const QString csv = dir.filePath("c1.csv"), summary = dir.filePath("c1.json");
    const Result r = run({"--headless", "--preset", "case1", "--duration", "1", "--sample-dt", "0.02", "--csv", csv,
                          "--summary", summary});
    QCOMPARE(r.code, 0);
    QFile f(csv);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QStringList lines = QString(f.readAll()).split('\n', Qt::SkipEmptyParts);
    QCOMPARE(lines.size(), 1 + 51);
    QVERIFY(lines[0].startsWith("t,x,y,z,vx,vy,vz,w10x,w10y,w10z,w20x,w20y,w20z,theta_dot,p0,"));
    QCOMPARE(lines[50].section(',', 0, 0), QString("0.98"));
    QVERIFY(!QFile::exists(csv + ".part"));
    QFile s(summary);
    QVERIFY(s.open(QIODevice::ReadOnly));
    const QJsonObject o = QJsonDocument::fromJson(s.readAll()).object();
    QCOMPARE(o["stepper"].toString(), QString("dopri5"));
    QCOMPARE(o["rtol"].toDouble(), 1e-10);
    QCOMPARE(o["parameters"].toObject()["controller"].toString(), QString("impulse"));
    QCOMPARE(o["parameters"].toObject().size(), int(gyro::parameterTable().size()));
    QVERIFY(o["steps"].toDouble() > 10);
    QVERIFY(o["rhs_evaluations"].toDouble() > 6 * o["steps"].toDouble());
    QVERIFY(o["H_drift_relative"].toDouble() < 1e-9);
    QCOMPARE(o["final_state"].toObject()["t"].toDouble(), 1.0);
    QVERIFY(o.contains("wall_time_s") && o.contains("events") && o.contains("energy_drift_relative"));
}

void TestCli::listsEveryParameter() {
    const Result r = run({"--list-params"});
    QCOMPARE(r.code, 0);
    for (const auto& spec : gyro::parameterTable())
        QVERIFY2(r.out.contains(QRegularExpression(QString("^") + spec.name + " ", QRegularExpression::MultilineOption)),
                 spec.name);
    // The run settings too, each with its option and allowed range.
    for (const auto& spec : gyro::runSettingTable()) {
        const QString line = QString("^") + spec.name + " +" + QRegularExpression::escape(spec.option) + " .*" +
                             QRegularExpression::escape(QString::fromStdString(gyro::allowedText(spec))) + "$";
        QVERIFY2(r.out.contains(QRegularExpression(line, QRegularExpression::MultilineOption)), spec.name);
    }
    QVERIFY(r.out.contains("a sweep at most 10000 runs"));
    const Result h = run({"--help"});
    QCOMPARE(h.code, 0);
    QVERIFY(h.out.contains("--headless") && h.out.contains("exit codes"));
}

void TestCli::sweepAndMergeImplyHeadless() {
    // --sweep and --merge mean nothing in a window: without --headless they run headless.
    Result r = run({"--duration", "0.2", "--sweep", "K1=1,2", "--out-dir", "@/implied"}, {}, {}, 60000);
    QVERIFY2(r.code == 0, qPrintable(r.err));
    QVERIFY2(r.out.contains("sweep: 2 of 2 runs finished"), qPrintable(r.out));
    r = run({"--merge", "@/implied"}, {}, {}, 60000);
    QVERIFY2(r.code == 0, qPrintable(r.err));
    QVERIFY2(r.out.contains("gyrosphere merge: 2 of 2 runs complete"), qPrintable(r.out));
    // A window's option beside them is still refused, naming it.
    r = run({"--merge", "@/implied", "--screenshot", "@/s.png"}, {}, {}, 60000);
    QCOMPARE(r.code, 2);
    QVERIFY2(r.err.contains("option --screenshot does not apply to a merge"), qPrintable(r.err));
}

void TestCli::changesTooCloseTogetherAreNamed() {
    // 30,000 changes of K1, 1e-9 s apart: each restarts the stepper, so the steps cannot be
    // longer than that. The stop names the changes, not the tolerances.
    using namespace gyro;
    Session s;
    s.presetName = "case2";
    s.start = presetParameters(*findPreset("case2"));
    s.duration = 1;
    for (int k = 0; k < 30000; ++k)
        s.timeline.push_back({0.1 + k * 1e-9, ChangeKind::Parameters, {{"K1", k % 2 ? "2" : "1"}}, {}});
    const QString path = m_dir.filePath("close-changes.json");
    QString error;
    QVERIFY2(writeFileAtomically(path, sessionToJson(s, "test"), &error), qPrintable(error));
    const Result r = run({"--headless", "--session", path, "--csv", "@/close-changes.csv"}, {}, {}, 60000);
    QCOMPARE(r.code, 3);
    QVERIFY2(r.err.contains("too many parameter changes at t = 0.1000"), qPrintable(r.err));
    QVERIFY2(r.err.contains("space the changes further apart"), qPrintable(r.err));
    QVERIFY2(!r.err.contains("loosen rtol"), qPrintable(r.err));
}

QTEST_GUILESS_MAIN(TestCli)
#include "test_cli.moc"
