// A sweep that leaves one process: run as three slices (--shard) and merged, or as a job list
// run by GNU parallel and merged, it gives the sweep.csv of the single-command sweep (wall times
// aside) and byte-identical run CSVs. A merge lists missing and unfinished runs and refuses
// another sweep's files; bad slices are refused; the sweep figures are pictures with content.
#include <QtTest>

#include <QImage>
#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>

#include <set>

class TestSweep : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void shardsMergeToTheSingleSweep();
    void jobListThroughGnuParallelMergesToTheSingleSweep();
    void slurmArrayScriptRunsTheSlices();
    void emitJobsChecksEveryRunFirst();
    void mergeListsMissingRunsAndResumeRunsThem();
    void mergeRefusesAnotherSweepsFiles();
    void refusesBadShards_data();
    void refusesBadShards();
    void sweepFiguresHaveContent();

private:
    struct Result {
        int code;
        QString out, err;
    };
    Result run(const QStringList& args) {
        QProcess p;
        p.start(GYROSPHERE_EXE, args);
        if (!p.waitForFinished(240000)) {
            p.kill();
            p.waitForFinished(5000);
            return {-1, "", "timed out"};
        }
        return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1, p.readAllStandardOutput(),
                p.readAllStandardError()};
    }
    // Eight runs of 2 s of Case 3 over a grid of gain and rotor spin coupling (about 0.05 s each).
    static QStringList sweep(const QString& outDir) {
        return {"--headless", "--preset", "case3", "--duration", "2", "--sweep", "K1=0.5:2:4", "--sweep", "mu_i=0.05,0.2",
                "--out-dir", outDir};
    }
    static constexpr int kRuns = 8;
    // sweep.csv without the wall-time column, found by its name in the header.
    static QStringList tableWithoutWallTime(const QString& dir) {
        QFile f(QDir(dir).filePath("sweep.csv"));
        if (!f.open(QIODevice::ReadOnly)) return {};
        const QStringList lines = QString(f.readAll()).split('\n', Qt::SkipEmptyParts);
        const int wall = lines.value(0).split(',').indexOf("wall_time_s");
        QStringList out;
        for (const QString& line : lines) {
            QStringList cells = line.split(',');
            if (wall >= 0 && wall < cells.size()) cells.removeAt(wall);
            out << cells.join(',');
        }
        return out;
    }
    static QByteArray bytes(const QString& path) {
        QFile f(path);
        return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
    }
    void compareWithWhole(const QString& dir) {
        QCOMPARE(tableWithoutWallTime(dir), tableWithoutWallTime(m_whole.path()));
        const QStringList csvs = QDir(m_whole.path()).entryList({"run-*.csv"});
        QCOMPARE(csvs.size(), kRuns);
        for (const QString& name : csvs) {
            const QByteArray a = bytes(m_whole.filePath(name)), b = bytes(QDir(dir).filePath(name));
            QVERIFY2(!a.isEmpty() && a == b, qPrintable(name + " differs from the single sweep's"));
        }
    }
    QTemporaryDir m_whole;  // the single-command sweep
};

void TestSweep::initTestCase() {
    const Result r = run(sweep(m_whole.path()) + QStringList{"--jobs", "2"});
    QCOMPARE(r.code, 0);
    QCOMPARE(tableWithoutWallTime(m_whole.path()).size(), 1 + kRuns);
    QVERIFY(QFileInfo::exists(m_whole.filePath("plan.json")));
}

void TestSweep::shardsMergeToTheSingleSweep() {
    QTemporaryDir dir;
    // Slice k holds runs k, k + 3, k + 6: numbering stays that of the whole plan.
    const std::vector<std::set<QString>> slices = {{"run-001", "run-004", "run-007"}, {"run-002", "run-005", "run-008"},
                                                   {"run-003", "run-006"}};
    std::set<QString> seen;
    for (int k = 1; k <= 3; ++k) {
        const Result r = run(sweep(dir.path()) + QStringList{"--shard", QString("%1/3").arg(k)});
        QCOMPARE(r.code, 0);
        for (const QString& name : QDir(dir.path()).entryList({"run-*.row"})) seen.insert(name.left(7));
        std::set<QString> expected;
        for (int j = 0; j < k; ++j) expected.insert(slices[j].begin(), slices[j].end());
        QVERIFY2(seen == expected, qPrintable(QString("after slice %1").arg(k)));
        QVERIFY2(!QFileInfo::exists(dir.filePath("sweep.csv")), "a slice leaves sweep.csv to the merge");
    }
    const Result merged = run({"--headless", "--merge", dir.path()});
    QCOMPARE(merged.code, 0);
    QVERIFY2(merged.out.contains("8 of 8 runs complete"), qPrintable(merged.out));
    compareWithWhole(dir.path());
    // A slice run again keeps what it finished.
    const Result again = run(sweep(dir.path()) + QStringList{"--shard", "2/3"});
    QCOMPARE(again.code, 0);
    QVERIFY2(again.out.contains("3 finished before are kept"), qPrintable(again.out));
}

void TestSweep::jobListThroughGnuParallelMergesToTheSingleSweep() {
    const QString parallel = QStandardPaths::findExecutable("parallel");
    QVERIFY2(!parallel.isEmpty(), "GNU parallel is not installed (scripts/setup.sh installs Debian's parallel)");
    QTemporaryDir dir, work;
    const QString jobs = work.filePath("jobs");
    const Result emitted = run(sweep(dir.path()) + QStringList{"--emit-jobs", jobs});
    QCOMPARE(emitted.code, 0);
    QVERIFY(QFileInfo::exists(dir.filePath("plan.json")));
    QVERIFY2(QDir(dir.path()).entryList({"run-*"}).isEmpty(), "--emit-jobs runs nothing");
    const QStringList lines = QString(bytes(jobs)).split('\n', Qt::SkipEmptyParts);
    QCOMPARE(lines.size(), kRuns);
    for (int i = 0; i < kRuns; ++i) {
        QVERIFY2(lines[i].startsWith(QFileInfo(GYROSPHERE_EXE).canonicalFilePath() + " --headless "), qPrintable(lines[i]));
        QVERIFY2(lines[i].endsWith(QString(" --out-dir %1 --shard %2/8").arg(QFileInfo(dir.path()).absoluteFilePath()).arg(i + 1)),
                 qPrintable(lines[i]));
    }
    // As a user would: parallel --jobs 2 < jobs, from another folder.
    QProcess p;
    p.setWorkingDirectory(work.path());
    p.setStandardInputFile(jobs);
    p.start(parallel, {"--jobs", "2"});
    QVERIFY(p.waitForFinished(240000));
    QCOMPARE(p.exitCode(), 0);
    const Result merged = run({"--headless", "--merge", dir.path()});
    QCOMPARE(merged.code, 0);
    compareWithWhole(dir.path());
}

void TestSweep::slurmArrayScriptRunsTheSlices() {
    // The shipped job script as Slurm would start it for tasks 1, 2 and 3 of --array=1-3.
    QTemporaryDir dir;
    for (int k = 1; k <= 3; ++k) {
        QProcess p;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert("GYRO_SWEEP", sweep("").mid(1, sweep("").size() - 3).join(' '));  // without --headless and --out-dir
        env.insert("GYRO_OUT", dir.path());
        env.insert("GYRO_BIN", GYROSPHERE_EXE);
        env.insert("SLURM_ARRAY_TASK_ID", QString::number(k));
        env.insert("SLURM_ARRAY_TASK_COUNT", "3");
        p.setProcessEnvironment(env);
        p.start("bash", {GYRO_SLURM_SCRIPT});
        QVERIFY(p.waitForFinished(240000));
        QVERIFY2(p.exitCode() == 0, p.readAllStandardError().constData());
        QVERIFY2(p.readAllStandardOutput().contains(QString("slice %1 of 3").arg(k).toUtf8()), "the task runs its slice");
    }
    QCOMPARE(run({"--headless", "--merge", dir.path()}).code, 0);
    compareWithWhole(dir.path());
}

void TestSweep::emitJobsChecksEveryRunFirst() {
    QTemporaryDir parent;
    const QString dir = parent.filePath("runs"), jobs = parent.filePath("jobs");
    // mu_k = 0.9 exceeds Case 2's static coefficient mu = 0.8: run-002 is unphysical, so
    // neither the plan nor the list is written.
    Result r = run({"--headless", "--sweep", "mu_k=0.5,0.9", "--out-dir", dir, "--emit-jobs", jobs});
    QCOMPARE(r.code, 2);
    QVERIFY2(r.err.contains("option --sweep: run-002 (mu_k=0.9)"), qPrintable(r.err));
    QVERIFY(!QFileInfo::exists(dir) && !QFileInfo::exists(jobs));
    // A folder planned for another sweep is refused, by a list, a slice and a whole sweep alike.
    QCOMPARE(run(sweep(dir) + QStringList{"--emit-jobs", jobs}).code, 0);
    const QStringList other = {"--headless", "--preset", "case3", "--duration", "2", "--sweep", "K1=0.5:2:5", "--out-dir", dir};
    for (const QStringList& extra : {QStringList{"--emit-jobs", jobs}, QStringList{"--shard", "1/2"}, QStringList{}}) {
        r = run(other + extra);
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.contains("holds another sweep's files (plan.json is the plan of another sweep)"), qPrintable(r.err));
    }
    QCOMPARE(QString(bytes(jobs)).count('\n'), kRuns);  // the first list stays
    QVERIFY(QDir(dir).entryList({"run-*"}).isEmpty());
}

void TestSweep::mergeListsMissingRunsAndResumeRunsThem() {
    QTemporaryDir dir;
    for (int k = 1; k <= 3; ++k) QCOMPARE(run(sweep(dir.path()) + QStringList{"--shard", QString("%1/3").arg(k)}).code, 0);
    // run-002 never ran; run-005 was killed after its CSV: no row, and a CSV cut short.
    for (const char* name : {"run-002.csv", "run-002.session.json", "run-002.row", "run-005.row"})
        QVERIFY(QFile::remove(dir.filePath(name)));
    QFile cut(dir.filePath("run-006.csv"));
    QByteArray csv = bytes(cut.fileName());
    QVERIFY(cut.open(QIODevice::WriteOnly) && cut.write(csv.left(csv.size() / 2)) > 0);
    cut.close();
    Result r = run({"--headless", "--merge", dir.path()});
    QCOMPARE(r.code, 3);
    QVERIFY2(r.err.contains("3 of 8 runs are not complete"), qPrintable(r.err));
    QVERIFY2(r.err.contains("run-002 (no files)"), qPrintable(r.err));
    QVERIFY2(r.err.contains("run-005 (no run-005.row: the run did not finish)"), qPrintable(r.err));
    QVERIFY2(r.err.contains("run-006 (run-006.csv is cut short"), qPrintable(r.err));
    QVERIFY2(r.err.contains("--merge " + dir.path() + " --resume"), qPrintable(r.err));
    // sweep.csv holds exactly the complete runs, in plan order.
    QStringList expected = tableWithoutWallTime(m_whole.path());
    for (int i : {6, 5, 2}) expected.removeAt(i);
    QCOMPARE(tableWithoutWallTime(dir.path()), expected);
    r = run({"--headless", "--merge", dir.path(), "--resume", "--jobs", "2"});
    QCOMPARE(r.code, 0);
    QVERIFY2(r.out.contains("5 finished before are kept"), qPrintable(r.out));
    compareWithWhole(dir.path());
}

void TestSweep::mergeRefusesAnotherSweepsFiles() {
    QTemporaryDir dir, other;
    for (int k = 1; k <= 3; ++k) QCOMPARE(run(sweep(dir.path()) + QStringList{"--shard", QString("%1/3").arg(k)}).code, 0);
    QCOMPARE(run({"--headless", "--preset", "case3", "--duration", "2", "--sweep", "K1=0.1:0.4:9", "--out-dir",
                  other.path(), "--shard", "9/9"}).code, 0);
    // A run of another sweep under this sweep's name: its session is not the plan's run-003.
    QVERIFY(QFile::remove(dir.filePath("run-003.session.json")));
    QVERIFY(QFile::copy(other.filePath("run-009.session.json"), dir.filePath("run-003.session.json")));
    Result r = run({"--headless", "--merge", dir.path()});
    QCOMPARE(r.code, 2);
    QVERIFY2(r.err.contains("holds another sweep's files (run-003.session.json is not this sweep's run-003: K1=1 mu_i=0.05)"),
             qPrintable(r.err));
    QVERIFY2(!QFileInfo::exists(dir.filePath("sweep.csv")), "nothing is merged");
    // A run beyond the plan.
    QVERIFY(QFile::remove(dir.filePath("run-003.session.json")));
    QVERIFY(QFile::copy(m_whole.filePath("run-003.session.json"), dir.filePath("run-003.session.json")));
    QVERIFY(QFile::copy(other.filePath("run-009.csv"), dir.filePath("run-009.csv")));
    r = run({"--headless", "--merge", dir.path()});
    QCOMPARE(r.code, 2);
    QVERIFY2(r.err.contains("run-009.csv is beyond this sweep's 8 runs"), qPrintable(r.err));
    QVERIFY(QFile::remove(dir.filePath("run-009.csv")));
    // The folder against a sweep given on the command line that is not its plan.
    r = run({"--headless", "--preset", "case3", "--duration", "3", "--sweep", "K1=0.5:2:4", "--sweep", "mu_i=0.05,0.2",
             "--merge", dir.path()});
    QCOMPARE(r.code, 2);
    QVERIFY2(r.err.contains("its plan.json is not the sweep of the options given"), qPrintable(r.err));
    QCOMPARE(run({"--headless", "--merge", dir.path()}).code, 0);
}

void TestSweep::refusesBadShards_data() {
    QTest::addColumn<QString>("shard");
    QTest::addColumn<QString>("mustSay");
    QTest::newRow("zero") << "0/3" << "option --shard '0/3': K '0' is not allowed (allowed: a whole number from 1 to N = 3)";
    QTest::newRow("beyond") << "4/3" << "option --shard '4/3': K '4' is not allowed (allowed: a whole number from 1 to N = 3)";
    QTest::newRow("no-slash") << "2" << "option --shard '2': expected K/N";
    QTest::newRow("no-slices") << "1/0" << "option --shard '1/0': N '0' is not allowed";
    QTest::newRow("fraction") << "1/2.5" << "N '2.5' is not allowed";
    QTest::newRow("negative") << "-1/3" << "K '-1' is not allowed";
    QTest::newRow("more-slices-than-runs") << "1/9"
                                           << "option --shard '1/9': N = 9 slices of a sweep of 8 runs (allowed: N from 1 to 8";
}

void TestSweep::refusesBadShards() {
    QFETCH(QString, shard);
    QFETCH(QString, mustSay);
    QTemporaryDir parent;
    const QString dir = parent.filePath("never-made");
    const Result r = run(sweep(dir) + QStringList{"--shard", shard});
    QCOMPARE(r.code, 2);
    QVERIFY2(r.err.contains(mustSay), qPrintable(r.err));
    QVERIFY2(!QFileInfo::exists(dir), "refused before the folder is made");
}

void TestSweep::sweepFiguresHaveContent() {
    QTemporaryDir figures;
    // Two swept parameters: a heat map of each quantity.
    Result r = run({"--headless", "--merge", m_whole.path(), "--figures", figures.filePath("grid")});
    QCOMPARE(r.code, 0);
    for (const char* name : {"peak_eta", "final_x", "final_y", "H_drift_relative", "slip_time", "end_time"}) {
        const QString base = figures.filePath(QString("grid/") + name);
        QImage png(base + ".png");
        QVERIFY2(!png.isNull(), qPrintable(base + ".png"));
        QCOMPARE(png.size(), QSize(900, 760));
        QVERIFY2(bytes(base + ".svg").contains("<svg"), qPrintable(base + ".svg"));
    }
    // The peak tilt differs over the grid (the gain sets how far the gyro axis leans): the map's
    // cells take several colours, none of them the white of the page.
    const QImage map(figures.filePath("grid/peak_eta.png"));
    std::set<QRgb> colours;
    for (int x = 100; x < 760; x += 20)
        for (int y = 80; y < 680; y += 20) colours.insert(map.pixel(x, y));
    QVERIFY2(colours.size() >= 6, qPrintable(QString("%1 colours in the heat map").arg(colours.size())));
    // Every run ends at its 2 s: one value over the grid sits in the middle of its own scale,
    // the gradient's middle colour (33, 145, 140), not at an end of a scale it is not on.
    const QImage constant(figures.filePath("grid/end_time.png"));
    for (const QPoint at : {QPoint(200, 200), QPoint(430, 380), QPoint(650, 600)}) {
        const QColor c = constant.pixelColor(at);
        QVERIFY2(std::abs(c.red() - 33) <= 3 && std::abs(c.green() - 145) <= 3 && std::abs(c.blue() - 140) <= 3,
                 qPrintable(QString("end_time cell at (%1, %2) is %3").arg(at.x()).arg(at.y()).arg(c.name())));
    }
    // One swept parameter: each quantity against it, a line through its four points.
    QTemporaryDir one;
    r = run({"--headless", "--preset", "case3", "--duration", "2", "--sweep", "K1=0.5:2:4", "--out-dir", one.path(),
             "--figures", figures.filePath("line")});
    QCOMPARE(r.code, 0);
    const QImage line(figures.filePath("line/final_x.png"));
    QCOMPARE(line.size(), QSize(1000, 600));
    int blue = 0;  // the curve's pen, QColor(30, 80, 200)
    for (int x = 0; x < line.width(); ++x)
        for (int y = 0; y < line.height(); ++y) {
            const QColor c = line.pixelColor(x, y);
            blue += c.blue() > 150 && c.red() < 90 && c.green() < 130;
        }
    QVERIFY2(blue > 500, qPrintable(QString("%1 pixels of the curve").arg(blue)));
    // Three swept parameters have no figures, refused before any run.
    r = run({"--headless", "--sweep", "K1=1,2", "--sweep", "K2=1,2", "--sweep", "mu_i=0.1,0.2", "--out-dir",
             one.filePath("three"), "--figures", figures.filePath("three")});
    QCOMPARE(r.code, 2);
    QVERIFY2(r.err.contains("option --figures: a sweep over 3 parameters has no figures"), qPrintable(r.err));
}

QTEST_GUILESS_MAIN(TestSweep)
#include "test_sweep.moc"
