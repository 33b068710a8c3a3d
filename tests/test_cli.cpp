// The headless runner's command line: refusals (exit 2, named culprit), early stops (exit 3,
// data kept), and the CSV and JSON it writes.
#include <QtTest>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QElapsedTimer>
#include <QProcess>
#include <QTemporaryDir>

#include "core/parameters.h"

#include <csignal>
#include <sys/stat.h>
#include <unistd.h>

class TestCli : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void cleanupTestCase();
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
    void tooStiffStopsInsteadOfHanging();
    void listsEveryParameter();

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
    Result run(const QStringList& args, const QString& stdinFile = {}, const QString& stdoutFile = {}) {
        QProcess p;
        QStringList placed;
        for (const QString& a : args) placed << place(a);
        if (!stdinFile.isEmpty()) p.setStandardInputFile(place(stdinFile));
        if (!stdoutFile.isEmpty()) p.setStandardOutputFile(place(stdoutFile));
        p.start(GYROSPHERE_EXE, placed);
        if (!p.waitForFinished(180000)) {  // minutes under the sanitizers on a busy machine
            p.kill();
            return {-1, "", "timed out"};
        }
        return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1, p.readAllStandardOutput(),
                p.readAllStandardError()};
    }
};

void TestCli::initTestCase() {
    QVERIFY(m_dir.isValid());
    QCOMPARE(mkfifo(m_dir.filePath("fifo").toLocal8Bit().constData(), 0600), 0);
    const auto write = [&](const char* name, const QByteArray& bytes) {
        QFile f(m_dir.filePath(name));
        QVERIFY(f.open(QIODevice::WriteOnly) && f.write(bytes) == bytes.size());
    };
    write("large.json", QByteArray(9 << 20, ' '));
    // Sessions with what Qt's parser accepts and JSON does not, or a key the format does not know.
    QByteArray session = "{\"format\": \"gyrosphere-session\", \"version\": 1, \"preset\": \"case2\", \"parameters\": {},"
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
    row("resume-without-sweep", {"--duration", "0.1", "--resume"}, {}, 2, {"option --resume belongs to a sweep"});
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
    // A long run (rk4 at 10 us steps: seconds of wall time), stopped while its CSV is being written.
    for (const int sig : {SIGINT, SIGTERM}) {
        QTemporaryDir dir;
        const QString csv = dir.filePath("run.csv");
        QProcess p;
        p.start(GYROSPHERE_EXE, {"--headless", "--preset", "case3", "--duration", "60", "--stepper", "rk4", "--dt", "1e-5",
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
        return QStringList{"--headless", "--preset", "case3", "--duration", "1", "--stepper", "rk4", "--dt", "5e-5",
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
    for (int i = 1; i < kept.size(); ++i) {
        QCOMPARE(kept[i], rows(whole.path())[i]);
        QVERIFY(QFileInfo::exists(dir.filePath(kept[i].section(',', 0, 0) + ".session.json")));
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
    row("negative-duration", {"--duration", "-1"}, {"--duration", "'-1'", "0 < duration"});
    row("zero-rtol", {"--rtol", "0"}, {"--rtol", "0 < rtol < 1"});
    row("text-atol", {"--atol", "small"}, {"--atol", "'small'"});
    row("bad-stepper", {"--stepper", "euler"}, {"--stepper", "'euler'", "dopri5, rkck54, rkf78, bulirsch_stoer, rk4"});
    row("bad-preset", {"--preset", "case9"}, {"--preset", "'case9'", "case1, case2, case3, free"});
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
    row("jobs-without-sweep", {"--jobs", "2"}, {"--jobs belongs to a sweep"});
    row("session-with-preset", {"--session", "x.json"}, {"--session", "--preset cannot be given with it"});
    row("params-with-preset", {"--params", "x.json"}, {"--params", "not both"});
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
    const Result r = run(QStringList{"--headless", "--preset", "case2", "--duration", "0.2"} + args);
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

void TestCli::tooStiffStopsInsteadOfHanging() {
    // Allowed values, absurd together: rolling friction 1 m regularised over 1e-6 m/s has a
    // time scale of ~1e-8 s. The run must stop with the reason, not take hours.
    QElapsedTimer clock;
    clock.start();
    const Result r = run({"--headless", "--preset", "case2", "--duration", "2", "--set", "mu_r=1", "--set", "v_eps=1e-6"});
    QCOMPARE(r.code, 3);
    QVERIFY2(r.err.contains("too stiff"), qPrintable(r.err));
    QVERIFY(clock.elapsed() < 20000);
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
    const Result h = run({"--help"});
    QCOMPARE(h.code, 0);
    QVERIFY(h.out.contains("--headless") && h.out.contains("exit codes"));
}

QTEST_GUILESS_MAIN(TestCli)
#include "test_cli.moc"
