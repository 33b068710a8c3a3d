// Seeded random plans (--sample, --runs, --seed): every draw lies in its range, a vector's
// direction is uniform (on the sphere, or in the floor's plane with z kept), the same seed gives
// the same runs and plan.json, and plan.json reads back to the same plan. Through the program:
// a random plan runs, runs as slices and merges to the same sweep.csv, and bad samples are refused.
#include "app/cli/cli.h"
#include "app/cli/sweepplan.h"
#include "core/files/presets.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>

using namespace gyro;
using namespace gyro::app;

class TestSamplePlan : public QObject {
    Q_OBJECT

private slots:
    void drawsLieInTheirRanges();
    void sphereDirectionsAreUniform();
    void circleDirectionsStayInThePlane();
    void theSeedFixesThePlan();
    void planJsonReadsBack();
    void refusals_data();
    void refusals();
    void slicesMergeToTheWholeRandomPlan();

private:
    static SweepPlan plan(const std::vector<std::string>& samples, std::size_t runs, std::uint64_t seed) {
        std::vector<SampleSpec> specs;
        for (const auto& s : samples) specs.push_back(parseSample(s));
        const Preset& preset = *findPreset("case3");
        return samplePlan("case3", presetParameters(preset), SimulationSettings{}, 1.0, specs, runs, seed);
    }
};

void TestSamplePlan::drawsLieInTheirRanges() {
    const SweepPlan p = plan({"mu=0.3:0.8", "mu_k=0.1:0.3", "R2=sphere:0:0.007"}, 500, 42);
    QCOMPARE(p.runs.size(), std::size_t(500));
    QCOMPARE(p.columns, (std::vector<std::string>{"mu", "mu_k", "R2_x", "R2_y", "R2_z"}));
    double muMin = 1, muMax = 0, lengthMax = 0;
    for (const SweepRun& run : p.runs) {
        QCOMPARE(run.values.size(), std::size_t(5));
        // The values in the row are the run's parameters, to the bit.
        QCOMPARE(run.parameters.mu, run.values[0]);
        QCOMPARE(run.parameters.mu_k, run.values[1]);
        QCOMPARE(run.parameters.R2, Vec3(run.values[2], run.values[3], run.values[4]));
        QVERIFY(run.values[0] >= 0.3 && run.values[0] <= 0.8);
        QVERIFY(run.values[1] >= 0.1 && run.values[1] <= 0.3);
        const double length = run.parameters.R2.norm();
        QVERIFY2(length <= 0.007 * (1 + 1e-15), qPrintable(QString::number(length)));
        muMin = std::min(muMin, run.values[0]);
        muMax = std::max(muMax, run.values[0]);
        lengthMax = std::max(lengthMax, length);
        // What is not drawn is the base's.
        QCOMPARE(run.parameters.R3, p.base.R3);
        QCOMPARE(run.parameters.m2, p.base.m2);
    }
    // 500 uniform draws leave a gap at an end of less than 2 % of the range but with a
    // probability of (0.98)^500 = 4e-5.
    QVERIFY(muMin < 0.3 + 0.01 && muMax > 0.8 - 0.01);
    QVERIFY(lengthMax > 0.007 * 0.98);
}

void TestSamplePlan::sphereDirectionsAreUniform() {
    // A uniform direction on the sphere has E[u] = 0 and E[u_i^2] = 1/3 for each component: with
    // N = 4000 draws the means' standard deviations are sqrt(1/3 / N) = 0.0091 and, for the
    // squares, sqrt((1/5 - 1/9) / N) = 0.0047; the bounds are about 4 of them.
    const std::size_t n = 4000;
    const SweepPlan p = plan({"R2=sphere:0.005:0.005"}, n, 3);
    Vec3 mean = Vec3::Zero(), meanSquare = Vec3::Zero();
    for (const SweepRun& run : p.runs) {
        const Vec3 u = run.parameters.R2 / 0.005;
        QVERIFY(std::abs(u.norm() - 1) < 1e-12);
        mean += u / n;
        meanSquare += u.cwiseProduct(u) / n;
    }
    for (int k = 0; k < 3; ++k) {
        QVERIFY2(std::abs(mean[k]) < 0.036, qPrintable(QString("mean %1: %2").arg(k).arg(mean[k])));
        QVERIFY2(std::abs(meanSquare[k] - 1.0 / 3) < 0.019, qPrintable(QString("square %1: %2").arg(k).arg(meanSquare[k])));
    }
}

void TestSamplePlan::circleDirectionsStayInThePlane() {
    // R2's z is the base's (Case 3: -0.007 m); the horizontal part has the drawn length and a
    // bearing uniform in the circle: E[cos] = E[sin] = 0, E[cos^2] = 1/2.
    const std::size_t n = 4000;
    const SweepPlan p = plan({"R2=circle:0.002:0.004"}, n, 11);
    double c = 0, s = 0, c2 = 0;
    for (const SweepRun& run : p.runs) {
        const Vec3 v = run.parameters.R2;
        QCOMPARE(v.z(), p.base.R2.z());
        const double length = std::hypot(v.x(), v.y());
        QVERIFY(length >= 0.002 * (1 - 1e-15) && length <= 0.004 * (1 + 1e-15));
        c += v.x() / length / n;
        s += v.y() / length / n;
        c2 += v.x() * v.x() / (length * length) / n;
    }
    // Standard deviations sqrt(1/2 / N) = 0.011 for the means, sqrt(1/8 / N) = 0.0056 for cos^2.
    QVERIFY2(std::abs(c) < 0.045 && std::abs(s) < 0.045, qPrintable(QString("%1 %2").arg(c).arg(s)));
    QVERIFY2(std::abs(c2 - 0.5) < 0.023, qPrintable(QString::number(c2)));
}

void TestSamplePlan::theSeedFixesThePlan() {
    const auto specs = std::vector<std::string>{"mu=0.3:0.8", "R3=sphere:0:0.007"};
    const SweepPlan a = plan(specs, 50, 7), b = plan(specs, 50, 7), c = plan(specs, 50, 8);
    QCOMPARE(planToJson(a), planToJson(b));
    int same = 0;
    for (std::size_t i = 0; i < a.runs.size(); ++i) {
        QCOMPARE(a.runs[i].values, b.runs[i].values);
        same += a.runs[i].values == c.runs[i].values;
    }
    QCOMPARE(same, 0);  // another seed, other draws
    // A longer plan of the same seed begins with the shorter one's runs.
    const SweepPlan longer = plan(specs, 80, 7);
    for (std::size_t i = 0; i < a.runs.size(); ++i) QCOMPARE(longer.runs[i].values, a.runs[i].values);
}

void TestSamplePlan::planJsonReadsBack() {
    const SweepPlan p = plan({"mu=0.3:0.8", "R2=sphere:0:0.007"}, 20, 123456789012345678ULL);
    const QByteArray json = planToJson(p);
    const SweepPlan read = planFromJson(json, "plan.json");
    QCOMPARE(read.seed, p.seed);
    QCOMPARE(read.columns, p.columns);
    QCOMPARE(read.runs.size(), p.runs.size());
    for (std::size_t i = 0; i < p.runs.size(); ++i) QCOMPARE(read.runs[i].values, p.runs[i].values);
    QVERIFY(planJsonIs(json, p));
    QVERIFY(!planJsonIs(json, plan({"mu=0.3:0.8", "R2=sphere:0:0.007"}, 20, 5)));
    // A run changed by hand is not this plan's.
    QJsonObject o = QJsonDocument::fromJson(json).object();
    QJsonArray runs = o["runs"].toArray();
    QJsonObject first = runs[0].toObject();
    QVERIFY(first["mu"].toDouble() != 0.5);
    first["mu"] = 0.5;
    runs[0] = first;
    o["runs"] = runs;
    const QByteArray edited = QJsonDocument(o).toJson();
    QVERIFY_THROWS_EXCEPTION(InputError, planFromJson(edited, "plan.json"));
}

void TestSamplePlan::refusals_data() {
    QTest::addColumn<QStringList>("args");
    QTest::addColumn<QString>("message");
    const QStringList base{"--headless", "--preset", "case3", "--out-dir", "x"};
    QTest::newRow("no runs") << (base + QStringList{"--sample", "mu=0.3:0.8"}) << "option --sample needs --runs N";
    QTest::newRow("reversed") << (base + QStringList{"--sample", "mu=0.9:0.3", "--runs", "2"})
                              << "option --sample 'mu=0.9:0.3': the range 0.9:0.3 is not allowed (allowed: FROM <= TO)";
    QTest::newRow("out of range") << (base + QStringList{"--sample", "mu=0.3:20", "--runs", "2"})
                                  << "option --sample 'mu=0.3:20': parameter mu = 20 is out of range (allowed: a number in [0, 10])";
    QTest::newRow("vector without kind") << (base + QStringList{"--sample", "R2=0:1", "--runs", "2"})
                                         << "R2 is a vector: give its direction's kind";
    QTest::newRow("scalar with kind") << (base + QStringList{"--sample", "mu=circle:0:1", "--runs", "2"})
                                      << "mu is not a vector; sphere and circle draw a vector's direction";
    QTest::newRow("negative length") << (base + QStringList{"--sample", "R2=sphere:-1:0.001", "--runs", "2"})
                                     << "lengths at least 0";
    QTest::newRow("unknown") << (base + QStringList{"--sample", "muu=0:1", "--runs", "2"}) << "unknown parameter 'muu' (did you mean mu?)";
    QTest::newRow("twice") << (base + QStringList{"--sample", "mu=0.3:0.4", "--sample", "mu=0.5:0.6", "--runs", "2"})
                           << "mu is drawn twice";
    QTest::newRow("with sweep") << (base + QStringList{"--sample", "mu=0.3:0.8", "--sweep", "K1=1,2", "--runs", "2"})
                                << "options --sample and --sweep";
    QTest::newRow("runs alone") << QStringList{"--headless", "--runs", "4"} << "it belongs to a seeded random plan";
    QTest::newRow("too many runs") << (base + QStringList{"--sample", "mu=0.3:0.8", "--runs", "10001"}) << "option --runs: '10001' is not allowed";
    QTest::newRow("bad seed") << (base + QStringList{"--sample", "mu=0.3:0.8", "--runs", "2", "--seed", "-1"})
                              << "option --seed '-1' is not allowed (allowed: a whole number of up to 18 digits)";
    QTest::newRow("unphysical draw") << (base + QStringList{"--sample", "R2=sphere:0:20", "--runs", "2"})
                                     << "the mass centre must lie inside the shell";
}

void TestSamplePlan::refusals() {
    QFETCH(QStringList, args);
    QFETCH(QString, message);
    std::vector<std::string> a;
    for (const QString& s : args) a.push_back(s.toStdString());
    try {
        const CommandLine cl = parseCommandLine(a);
        if (cl.sweeps()) (void)planOf(cl);
        QFAIL("accepted");
    } catch (const InputError& e) {
        QVERIFY2(QString(e.what()).contains(message), e.what());
    }
}

void TestSamplePlan::slicesMergeToTheWholeRandomPlan() {
    QTemporaryDir tmp;
    const QStringList plan{"--headless", "--preset", "case3", "--duration", "1", "--sample", "R2=sphere:0:0.007",
                           "--sample", "mu=0.3:0.8", "--runs", "4", "--seed", "5"};
    const auto run = [](const QStringList& args) {
        QProcess p;
        p.start(GYROSPHERE_EXE, args);
        p.waitForFinished(120000);
        return p.exitCode();
    };
    QCOMPARE(run(plan + QStringList{"--jobs", "2", "--out-dir", tmp.filePath("whole")}), 0);
    QCOMPARE(run(plan + QStringList{"--out-dir", tmp.filePath("sliced"), "--shard", "1/2"}), 0);
    QCOMPARE(run(plan + QStringList{"--out-dir", tmp.filePath("sliced"), "--shard", "2/2"}), 0);
    QCOMPARE(run({"--headless", "--merge", tmp.filePath("sliced")}), 0);
    const auto withoutWallTime = [](const QString& path) {
        QFile f(path);
        f.open(QIODevice::ReadOnly);
        QStringList lines;
        for (const QByteArray& line : f.readAll().split('\n')) lines << QString(line).section(',', 0, -2);
        return lines;
    };
    const QStringList whole = withoutWallTime(tmp.filePath("whole/sweep.csv"));
    QCOMPARE(whole.size(), 6);  // the header, 4 runs, the last newline
    QVERIFY(whole[0].startsWith("run,R2_x,R2_y,R2_z,mu,status,"));
    QCOMPARE(withoutWallTime(tmp.filePath("sliced/sweep.csv")), whole);
    for (const char* name : {"run-001.csv", "run-004.csv"}) {
        QFile a(tmp.filePath(QString("whole/") + name)), b(tmp.filePath(QString("sliced/") + name));
        QVERIFY(a.open(QIODevice::ReadOnly) && b.open(QIODevice::ReadOnly));
        QCOMPARE(a.readAll(), b.readAll());
    }
}

QTEST_GUILESS_MAIN(TestSamplePlan)
#include "test_sampleplan.moc"
