// The program against a machine that fails around it, each failure a clear error and never a
// crash, a hang or an exit 0: no display to open the window on (exit 2, one message), an ffmpeg
// that ends without error but writes no whole file (exit 4 with the system's reason, no file
// left), an ffmpeg that stops taking frames or never ends (stopped after the no-progress bound,
// GYRO_STALL_SECONDS, exit 4), and --figures of a long run, drawn from bounded memory. Run under
// xvfb-run: the video rows record the window.
#include "core/physics/figuresamples.h"
#include "core/files/presets.h"
#include "ui/plots/plotpanel.h"

#include <QDir>
#include <QFile>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

#include <chrono>
#include <map>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

using namespace gyro;

namespace {

struct Outcome {
    int code = -1;        // exit code; -1: killed by a signal or by the time limit
    int signal = 0;
    QString err;          // standard error
    long maxRssKb = 0;    // the program's peak resident memory
    double seconds = 0;
};

// Runs the program with these changes to the environment (nullopt: unset) and standard output
// and error in files of `dir`; killed after `limit` seconds.
Outcome runProgram(const QStringList& args, const std::map<std::string, std::optional<std::string>>& changes,
                   const QString& dir, double limit = 120) {
    std::map<std::string, std::string> env;
    for (char** e = environ; *e; ++e) {
        const std::string entry = *e;
        const std::size_t eq = entry.find('=');
        if (eq != std::string::npos) env[entry.substr(0, eq)] = entry.substr(eq + 1);
    }
    for (const auto& [name, value] : changes) {
        if (value) env[name] = *value;
        else env.erase(name);
    }
    std::vector<std::string> envText, argText{GYROSPHERE_EXE};
    for (const auto& [name, value] : env) envText.push_back(name + "=" + value);
    for (const QString& a : args) argText.push_back(a.toStdString());
    std::vector<char*> envp, argv;
    for (auto& s : envText) envp.push_back(s.data());
    for (auto& s : argText) argv.push_back(s.data());
    envp.push_back(nullptr);
    argv.push_back(nullptr);
    const std::string errPath = QDir(dir).filePath("stderr.txt").toStdString();
    posix_spawn_file_actions_t files;
    posix_spawn_file_actions_init(&files);
    posix_spawn_file_actions_addopen(&files, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&files, 2, errPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    Outcome out;
    pid_t pid = 0;
    const auto start = std::chrono::steady_clock::now();
    if (posix_spawn(&pid, GYROSPHERE_EXE, &files, nullptr, argv.data(), envp.data()) != 0) return out;
    posix_spawn_file_actions_destroy(&files);
    int status = 0;
    struct rusage usage {};
    for (;;) {
        const pid_t done = wait4(pid, &status, WNOHANG, &usage);
        out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (done == pid) break;
        if (out.seconds > limit) {
            kill(pid, SIGKILL);
            wait4(pid, &status, 0, &usage);
            status = -1;
            break;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    if (status != -1 && WIFEXITED(status)) out.code = WEXITSTATUS(status);
    if (status != -1 && WIFSIGNALED(status)) out.signal = WTERMSIG(status);
    out.maxRssKb = usage.ru_maxrss;
    QFile err(QString::fromStdString(errPath));
    if (err.open(QIODevice::ReadOnly)) out.err = QString::fromUtf8(err.readAll());
    return out;
}

QString describe(const Outcome& o) {
    return QString("exit %1, signal %2, %3 s, stderr: %4").arg(o.code).arg(o.signal).arg(o.seconds).arg(o.err);
}

// A stand-in for ffmpeg, first on PATH: a shell script of `body`, given REAL (the real ffmpeg).
QString standIn(const QTemporaryDir& dir, const QString& body) {
    const QString bin = dir.filePath("bin");
    QDir().mkpath(bin);
    QFile script(QDir(bin).filePath("ffmpeg"));
    script.open(QIODevice::WriteOnly);
    script.write(("#!/bin/sh\nREAL='" + QStandardPaths::findExecutable("ffmpeg") + "'\n" + body + "\n").toUtf8());
    script.close();
    script.setPermissions(QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner);
    return bin + ":" + qEnvironmentVariable("PATH");
}

// A display number no X server listens on.
std::string freeDisplay() {
    for (int n = 55; n < 200; ++n)
        if (!QFile::exists(QString("/tmp/.X11-unix/X%1").arg(n)) && !QFile::exists(QString("/tmp/.X%1-lock").arg(n)))
            return QString(":%1").arg(n).toStdString();
    return ":199";
}

}  // namespace

class TestFailures : public QObject {
    Q_OBJECT

private slots:
    // ---- no display: exit 2 and the one message, however the display is missing ----
    void windowWithoutDisplay_data() {
        QTest::addColumn<QString>("variable");
        QTest::addColumn<QString>("value");  // "(unset)": not in the environment
        QTest::addColumn<QString>("reason");  // what the message's parenthesis says
        QTest::newRow("DISPLAY unset") << "DISPLAY" << "(unset)" << "DISPLAY is not set";
        QTest::newRow("DISPLAY empty") << "DISPLAY" << "" << "DISPLAY is not set";
        QTest::newRow("DISPLAY unreachable") << "DISPLAY" << QString::fromStdString(freeDisplay())
                                             << "could not connect to display " + QString::fromStdString(freeDisplay());
        QTest::newRow("QT_QPA_PLATFORM bogus") << "QT_QPA_PLATFORM" << "bogus"
                                               << "Could not find the Qt platform plugin \"bogus\"";
    }
    void windowWithoutDisplay() {
        QFETCH(QString, variable);
        QFETCH(QString, value);
        QFETCH(QString, reason);
        QTemporaryDir dir;
        std::map<std::string, std::optional<std::string>> env{
            {"DISPLAY", std::nullopt}, {"WAYLAND_DISPLAY", std::nullopt}, {"QT_QPA_PLATFORM", std::nullopt}};
        env[variable.toStdString()] = value == "(unset)" ? std::nullopt : std::optional(value.toStdString());
        const Outcome o = runProgram({"--preset", "case1", "--run-for", "0.1"}, env, dir.path(), 60);
        QVERIFY2(o.code == 2 && o.signal == 0, qPrintable(describe(o)));
        QVERIFY2(o.err.contains("gyrosphere: error: no display to open the window on (" + reason), qPrintable(o.err));
        QVERIFY2(o.err.trimmed().endsWith("); run with --headless, under xvfb-run, or with QT_QPA_PLATFORM=offscreen"),
                 qPrintable(o.err));
        QVERIFY2(!o.err.contains("Available platform plugins"), qPrintable(o.err));  // Qt's abort message
    }
    // The figures of a headless run draw offscreen; a platform named that does not start is
    // the same kind of refusal, naming --figures.
    void figuresOnABogusPlatform() {
        QTemporaryDir dir;
        const Outcome o = runProgram({"--headless", "--preset", "case1", "--duration", "0.2", "--csv", dir.filePath("run.csv"),
                                      "--summary", dir.filePath("summary.json"), "--figures", dir.filePath("fig")},
                                     {{"QT_QPA_PLATFORM", "bogus"}}, dir.path(), 60);
        QVERIFY2(o.code == 2 && o.signal == 0, qPrintable(describe(o)));
        QVERIFY2(o.err.contains("gyrosphere: error: option --figures: the figures cannot be drawn: Qt's platform bogus "
                                "does not start (Could not find the Qt platform plugin \"bogus\""),
                 qPrintable(o.err));
        QCOMPARE(QDir(dir.filePath("fig")).entryList(QDir::Files | QDir::Hidden), QStringList());
        // The run's own files are kept: 21 samples and the header; the summary whole.
        QFile csv(dir.filePath("run.csv"));
        QVERIFY(csv.open(QIODevice::ReadOnly));
        QCOMPARE(csv.readAll().count('\n'), 22);
        QFile summary(dir.filePath("summary.json"));
        QVERIFY(summary.open(QIODevice::ReadOnly));
        QVERIFY(summary.readAll().trimmed().endsWith("}"));
    }

    // ---- ffmpeg ends without error but its file is not whole: exit 4, the reason, no file ----
    void videoJudgedByItsFile_data() {
        QTest::addColumn<QString>("name");
        QTest::addColumn<QString>("script");
        QTest::addColumn<QString>("said");
        // What ffmpeg does on a full disk at a GIF's second pass: it says so and exits 0.
        QTest::newRow("gif, empty, exit 0")
            << "f.gif"
            << "case \"$*\" in *paletteuse*) for a; do out=$a; done; : > \"$out\"\n"
               "  echo \"Error writing trailer of $out: No space left on device\" >&2; exit 0;; esac\nexec \"$REAL\" \"$@\""
            << "No space left on device";
        QTest::newRow("mp4, cut short, exit 0")
            << "f.mp4"
            << "for a; do out=$a; done\n\"$REAL\" \"$@\" || exit $?\ntruncate -s $(( $(stat -c %s \"$out\") / 2 )) \"$out\""
            << "it is cut short";
        QTest::newRow("gif, no trailer, exit 0")
            << "f.gif"
            << "for a; do out=$a; done\n\"$REAL\" \"$@\" || exit $?\ncase \"$*\" in *paletteuse*) truncate -s -1 \"$out\";; esac"
            << "it is cut short";
    }
    void videoJudgedByItsFile() {
        QFETCH(QString, name);
        QFETCH(QString, script);
        QFETCH(QString, said);
        QTemporaryDir dir;
        const QString out = dir.filePath("out");
        QDir().mkpath(out);
        const Outcome o = runProgram({"--preset", "case2", "--run-for", "0.5", "--video", QDir(out).filePath(name), "--video-size",
                                      "320x200"},
                                     {{"PATH", standIn(dir, script).toStdString()}}, dir.path(), 120);
        QVERIFY2(o.code == 4, qPrintable(describe(o)));
        QVERIFY2(o.err.contains("gyrosphere: error: option --video: cannot write '" + QDir(out).filePath(name) + "' (" ),
                 qPrintable(o.err));
        QVERIFY2(o.err.contains(said), qPrintable(o.err));
        QCOMPARE(QDir(out).entryList(QDir::Files | QDir::Hidden), QStringList());  // no video, no part file
    }

    // ---- an ffmpeg that makes no progress is stopped after the bound: exit 4, named ----
    void stalledFfmpegIsStopped_data() {
        QTest::addColumn<QString>("script");
        QTest::newRow("takes no frame") << "exec sleep 600";
        QTest::newRow("takes every frame, never ends") << "cat > /dev/null\nexec sleep 600";
    }
    void stalledFfmpegIsStopped() {
        QFETCH(QString, script);
        QTemporaryDir dir;
        const QString out = dir.filePath("out");
        QDir().mkpath(out);
        const Outcome o = runProgram({"--preset", "case2", "--run-for", "0.5", "--video", QDir(out).filePath("f.mp4"),
                                      "--video-size", "320x200"},
                                     {{"PATH", standIn(dir, script).toStdString()}, {"GYRO_STALL_SECONDS", "2"}}, dir.path(), 90);
        QVERIFY2(o.code == 4, qPrintable(describe(o)));
        QVERIFY2(o.err.contains("gyrosphere: error: option --video: ffmpeg made no progress for 2 s"), qPrintable(o.err));
        QVERIFY2(o.seconds < 60, qPrintable(describe(o)));
        QCOMPARE(QDir(out).entryList(QDir::Files | QDir::Hidden), QStringList());
    }
    // A working ffmpeg under a short bound: the recording waits on the window, not on ffmpeg,
    // and a GIF's two passes both progress.
    void workingFfmpegUnderAShortBound() {
        QTemporaryDir dir;
        const QString path = dir.filePath("f.gif");
        const Outcome o = runProgram({"--preset", "case2", "--run-for", "0.5", "--video", path, "--video-size", "320x200"},
                                     {{"GYRO_STALL_SECONDS", "3"}}, dir.path(), 120);
        QVERIFY2(o.code == 0, qPrintable(describe(o)));
        QFile gif(path);
        QVERIFY(gif.open(QIODevice::ReadOnly));
        const QByteArray bytes = gif.readAll();
        QVERIFY2(bytes.startsWith("GIF89a") && bytes.endsWith(";"), qPrintable(QString::number(bytes.size())));
    }

    // ---- the figures of a long run from bounded memory ----
    // Every sample while they fit: the figures of such a run are drawn from the run itself.
    void figureSamplesKeepAShortRunWhole() {
        const Parameters p = presetParameters(*findPreset("case1"));
        Simulation sim(p, SimulationSettings{});
        std::vector<Sample> all;
        FigureSamples kept(4096);
        sim.advanceTo(20, [&](const Sample& s) {
            all.push_back(s);
            kept.add(s);
        });
        QCOMPARE(all.size(), std::size_t(2001));
        const std::vector<Sample>& out = kept.samples();
        QCOMPARE(out.size(), all.size());
        for (std::size_t i = 0; i < all.size(); ++i) {
            QCOMPARE(out[i].t, all[i].t);
            QVERIFY(out[i].x == all[i].x);
            QCOMPARE(out[i].diagnostics.energy, all[i].diagnostics.energy);
            QCOMPARE(out[i].contact.frictionForce, all[i].contact.frictionForce);
        }
    }
    // Past the capacity: at most capacity entries, the run's first and last times, and over each
    // span (two entries) the least and greatest value of every plotted series are those of the
    // run's samples in it, so that every pixel column's envelope is the run's.
    void figureSamplesKeepEveryPlottedEnvelope() {
        const Parameters p = presetParameters(*findPreset("case2"));
        SimulationSettings settings;
        settings.sampleInterval = 0.001;  // s: 10,001 samples, ten times the capacity
        Simulation sim(p, settings);
        std::vector<Sample> all;
        FigureSamples kept(1000);
        sim.advanceTo(10, [&](const Sample& s) {
            all.push_back(s);
            kept.add(s);
        });
        const std::vector<Sample>& out = kept.samples();
        QVERIFY2(out.size() <= 1002 && out.size() >= 500, qPrintable(QString::number(out.size())));
        QCOMPARE(kept.samplesAdded(), all.size());
        QCOMPARE(out.front().t, all.front().t);
        QCOMPARE(out.back().t, all.back().t);
        std::size_t first = 0;  // of the span's samples in `all`
        for (std::size_t e = 0; e + 1 < out.size(); e += 2) {
            const Sample &a = out[e], &b = out[e + 1];
            QVERIFY(a.t < b.t);
            QCOMPARE(all[first].t, a.t);
            std::size_t last = first;
            while (all[last].t < b.t) ++last;
            QCOMPARE(all[last].t, b.t);
            for (const auto& spec : ui::PlotPanel::timePlotSpecs())
                for (const auto& series : spec.series) {
                    double lo = INFINITY, hi = -INFINITY;
                    for (std::size_t i = first; i <= last; ++i) {
                        lo = std::min(lo, series.value(all[i], p));
                        hi = std::max(hi, series.value(all[i], p));
                    }
                    const double va = series.value(a, p), vb = series.value(b, p);
                    QVERIFY2(std::min(va, vb) == lo && std::max(va, vb) == hi,
                             qPrintable(QString("%1 over [%2, %3] s").arg(series.name).arg(a.t).arg(b.t)));
                }
            first = last + 1;
        }
        QCOMPARE(first + (out.size() % 2), all.size());
    }
    // A run of 300,000 samples with --figures: its peak memory is bounded by the figures' kept
    // entries (65,536 of about 0.7 KB) and the plots, not by the run's length (the samples
    // themselves would take 0.3 GB). The 10^7 samples of the allowed maximum: bench target
    // bench_figures_memory.
    void figuresOfALongRunInBoundedMemory() {
        QTemporaryDir dir;
        const QString fig = dir.filePath("fig");
        const Outcome o = runProgram({"--headless", "--preset", "case1", "--duration", "30", "--sample-dt", "1e-4", "--figures", fig},
                                     {{"QT_QPA_PLATFORM", "offscreen"}}, dir.path(), 120);
        QVERIFY2(o.code == 0, qPrintable(describe(o)));
        QVERIFY2(o.maxRssKb < 160 * 1024, qPrintable(QString("peak memory %1 MB").arg(o.maxRssKb / 1024.0)));
        QStringList names = QDir(fig).entryList(QDir::Files | QDir::Hidden);
        QCOMPARE(names.size(), 10);
        for (const QString& n : names) QVERIFY2(!n.endsWith(".part") && QFileInfo(QDir(fig).filePath(n)).size() > 1000, qPrintable(n));
    }
};

QTEST_GUILESS_MAIN(TestFailures)
#include "test_failures.moc"
