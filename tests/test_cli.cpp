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

class TestCli : public QObject {
    Q_OBJECT

private slots:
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
    Result run(const QStringList& args) {
        QProcess p;
        p.start(GYROSPHERE_EXE, args);
        if (!p.waitForFinished(60000)) {
            p.kill();
            return {-1, "", "timed out"};
        }
        return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1, p.readAllStandardOutput(),
                p.readAllStandardError()};
    }
};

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
