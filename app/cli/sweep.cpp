#include "sweep.h"

#include "headless.h"
#include "runstats.h"
#include "joblist.h"
#include "sweepfolder.h"
#include "windowlibrary.h"
#include "core/files/export.h"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <chrono>
#include <condition_variable>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <ostream>
#include <sstream>
#include <thread>
#include <unistd.h>

namespace gyro::app {

namespace {

// SIGINT or SIGTERM: the workers stop at their next slice and the sweep keeps what finished; a
// second one ends the program at once, its temporary files removed.
volatile std::sig_atomic_t g_interrupted = 0;
extern "C" void onInterrupt(int sig) {
    if (g_interrupted) {
        removeTemporaryFilesNow();
        std::signal(sig, SIG_DFL);
        std::raise(sig);
    }
    g_interrupted = 1;
}

struct Outcome {
    bool done = false;
    bool kept = false;   // finished by an earlier invocation (--resume, or another of a folder's slices)
    bool elsewhere = false;  // its lock is another live process's: left to it
    std::string row;     // its line of sweep.csv, without the newline
    WriteError error;    // message empty: none
};

std::string clock(double seconds) {
    char text[32];
    if (seconds >= 3600)
        std::snprintf(text, sizeof text, "%dh%02dm", static_cast<int>(seconds / 3600), static_cast<int>(seconds / 60) % 60);
    else if (seconds >= 60)
        std::snprintf(text, sizeof text, "%dm%02ds", static_cast<int>(seconds / 60), static_cast<int>(seconds) % 60);
    else
        std::snprintf(text, sizeof text, "%.0fs", seconds);
    return text;
}

}  // namespace

std::string sweepTableHeader(const std::vector<std::string>& columns) {
    std::string header = "run";
    for (const auto& column : columns) header += "," + column;
    for (const SweepColumn& column : sweepColumns()) header.append(",").append(column.name);
    return header;
}

int runSweep(const CommandLine& cl, std::ostream& out, std::ostream& err) {
    const SweepPlan plan = planOf(cl);  // every run checked before anything is written
    if (!cl.emitJobsPath.empty()) return emitJobList(cl, plan, out);
    return runPlan(plan, SweepOptions{cl.outDir, cl.jobs, cl.resume, cl.shard, cl.shards, cl.figuresDir}, out, err);
}

namespace {

//---- the folder: what it holds of this sweep, and the runs this invocation is for ----

struct FolderState {
    std::vector<std::size_t> mine;   // the runs of this invocation: a slice of the plan, or all of it
    std::vector<Outcome> outcomes;   // one per run of the plan
    std::size_t keptRuns = 0;        // finished before, kept
    std::vector<std::string> stale;  // .part files of this invocation's runs (or of sweep.csv)
};

// Makes the folder, refuses another sweep's files, and with --resume (and for a slice, whose
// folder the other slices share) keeps this sweep's finished runs; writes plan.json if missing.
FolderState surveyFolder(const SweepPlan& plan, const SweepOptions& options, const std::string& header) {
    namespace fs = std::filesystem;
    const auto& runs = plan.runs;
    const bool sliced = options.shards > 0;
    std::error_code ec;
    fs::create_directories(options.outDir, ec);
    if (ec || !fs::is_directory(options.outDir))
        throw InputError("option --out-dir: cannot make the folder '" + options.outDir + "'" + (ec ? " (" + ec.message() + ")" : ""));
    const fs::path dir(options.outDir);
    const std::string table = (dir / "sweep.csv").string();

    FolderState state;
    state.mine = sliced ? shardRuns(runs.size(), options.shard, options.shards) : shardRuns(runs.size(), 1, 1);
    std::vector<bool> isMine(runs.size(), false);
    for (std::size_t i : state.mine) isMine[i] = true;

    std::vector<std::string> found;
    for (const auto& entry : fs::directory_iterator(dir, ec)) {
        const std::string name = entry.path().filename().string();
        const auto partOf = name.size() > 5 && name.ends_with(".part") ? sweepFileIndex(name.substr(0, name.size() - 5)) : std::nullopt;
        if (partOf && (*partOf < 0 ? !sliced : *partOf < static_cast<long>(runs.size()) && isMine[static_cast<std::size_t>(*partOf)]))
            state.stale.push_back(entry.path().string());
        else if (sweepFileIndex(name))
            found.push_back(name);
    }
    std::sort(found.begin(), found.end());
    const std::string where = "option --out-dir: '" + options.outDir + "' ";
    if (!found.empty() && !options.resume && !sliced)
        throw InputError(where + "holds a sweep's files already (" + found.front() + (found.size() > 1 ? ", ..." : "") +
                         "): give --resume to finish that sweep, or another folder");
    const auto another = [&](const std::string& why) {
        throw InputError(where + "holds another sweep's files (" + why + "): give another folder");
    };
    state.outcomes.resize(runs.size());
    if (!found.empty()) {
        if (fs::exists(table)) {
            std::string line;
            readLines(QString::fromStdString(table), 1 << 20, [&](std::string_view first, bool) {
                line = first;
                return false;
            });
            if (line != header) another("its sweep.csv has the columns " + line);
        }
        for (const std::string& name : found)
            if (*sweepFileIndex(name) >= static_cast<long>(runs.size()))
                another(name + " is beyond this sweep's " + std::to_string(runs.size()) + " runs");
        // A slice reads only its own runs' files: a slice of a sweep of thousands of runs on a
        // network file system should not read them all; --merge checks every run.
        for (std::size_t i = 0; i < runs.size(); ++i) {
            if (!isMine[i]) continue;
            const RunCheck check = checkRun(dir, plan, i);
            if (check.state == RunCheck::Foreign) another(check.why);
            if (check.state != RunCheck::Complete) continue;
            if (check.header != header) another(runName(i) + ".row has the columns " + check.header);
            Outcome& o = state.outcomes[i];
            o.done = o.kept = true;
            o.row = check.row;
            ++state.keptRuns;
        }
    }
    const std::optional<bool> planned = folderHoldsPlan(dir, plan);
    if (planned && !*planned) another("plan.json is the plan of another sweep");
    if (!planned) writePlan(dir, plan);
    return state;
}

// Each run to do is this process's once it holds the run's lock; a run another live process
// holds (the same slice started twice, a task resubmitted) is left to it. Only then are the
// .part files of a killed run removed: never those of a live owner. Returns the runs left to
// others, with their owners.
std::vector<std::pair<std::size_t, std::string>> claimRuns(const SweepPlan& plan, const std::filesystem::path& dir,
                                                           const std::string& header, RunLocks& locks, FolderState& state) {
    namespace fs = std::filesystem;
    std::vector<std::pair<std::size_t, std::string>> leftToOthers;  // run, its owner
    for (const std::size_t i : state.mine) {
        if (state.outcomes[i].kept) continue;
        if (std::string owner = locks.take(i); !owner.empty()) {
            leftToOthers.emplace_back(i, std::move(owner));
            state.outcomes[i].elsewhere = true;
            continue;
        }
        // Finished by its owner between the survey and the lock: kept.
        if (const RunCheck again = checkRun(dir, plan, i); again.state == RunCheck::Complete && again.header == header) {
            Outcome& o = state.outcomes[i];
            o.done = o.kept = true;
            o.row = again.row;
            ++state.keptRuns;
            locks.release(i);
        }
    }
    for (const std::string& path : state.stale) {
        const std::string name = fs::path(path).filename().string();
        const auto index = sweepFileIndex(name.substr(0, name.size() - 5));
        const bool held = index && *index >= 0 && !state.outcomes[static_cast<std::size_t>(*index)].elsewhere;
        if (held || (index && *index < 0 && leftToOthers.empty())) removeAbandonedTemporary(path);  // left by a sweep that was killed
    }
    return leftToOthers;
}

//---- one run: its CSV, its session, its row ----

// Runs run i of the plan into dir (run-NNN.csv, .session.json, .row) and fills its outcome's
// row; false when it was interrupted (its unfinished CSV removed) or a file failed (o.error).
bool runOneOfPlan(const SweepPlan& plan, std::size_t i, const std::filesystem::path& dir, const std::string& header,
                  Outcome& o) {
    const auto runStart = std::chrono::steady_clock::now();
    const std::string base = (dir / runName(i)).string();
    const SweepRun& run = plan.runs[i];
    ReplacingFile csv;
    if (!csv.open(base + ".csv", &o.error)) return false;
    csv.stream() << csvHeader() << '\n';
    RunMeter meter(run.parameters);
    Simulation sim(run.parameters, plan.settings);
    const auto sink = [&](const Sample& s) {
        writeCsvRow(csv.stream(), s);
        meter.add(s);
    };
    // In slices, to answer Ctrl+C; the steps are those of one uninterrupted run.
    for (double t = 0; t < plan.duration && !g_interrupted && sim.status() == RunStatus::Running;) {
        t = std::min(plan.duration, t + 0.5);
        sim.advanceTo(t, sink, false);
    }
    if (g_interrupted) return false;  // the unfinished CSV goes with csv
    RunHeadline headline = meter.finish(sim).headline;
    headline.wallTime = std::chrono::duration<double>(std::chrono::steady_clock::now() - runStart).count();
    std::string row = runName(i);
    for (double v : run.values) row.append(",").append(formatNumber(v));
    for (const SweepColumn& column : sweepColumns()) row.append(",").append(column.cell(headline));
    // The CSV, then the session, then the row: a row always has both files whole.
    if (!csv.commit(&o.error) ||
        !writeFileAtomically(QString::fromStdString(base + ".session.json"), runSessionJson(plan, i), &o.error) ||
        !writeFileAtomically(QString::fromStdString(base + ".row"), QByteArray::fromStdString(header + "\n" + row + "\n"),
                             &o.error)) {
        o.error.message = "cannot write the files of " + runName(i) + ": " + o.error.message;
        return false;
    }
    o.row = std::move(row);
    return true;
}

// Runs work() on `workers` threads while a heartbeat renews the locks held; SIGINT and SIGTERM
// set g_interrupted meanwhile.
void runWorkers(std::size_t workers, RunLocks& locks, const std::function<void()>& work) {
    g_interrupted = 0;
    struct sigaction action {}, previousInt {}, previousTerm {};
    action.sa_handler = onInterrupt;
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, &previousInt);
    sigaction(SIGTERM, &action, &previousTerm);
    std::mutex beatMutex;
    std::condition_variable beatWake;
    bool allDone = false;
    std::thread heartbeat([&] {
        std::unique_lock lock(beatMutex);
        while (!beatWake.wait_for(lock, std::chrono::seconds(kLockHeartbeatSeconds), [&] { return allDone; }))
            locks.renewHeartbeats();
    });
    std::vector<std::thread> pool;
    for (std::size_t w = 0; w < workers; ++w) pool.emplace_back(work);
    for (auto& t : pool) t.join();
    {
        std::lock_guard lock(beatMutex);
        allDone = true;
    }
    beatWake.notify_all();
    heartbeat.join();
    sigaction(SIGINT, &previousInt, nullptr);
    sigaction(SIGTERM, &previousTerm, nullptr);
}

}  // namespace

//---- the plan's runs ----

bool sweepInterrupted() { return g_interrupted != 0; }

int runPlan(const SweepPlan& plan, const SweepOptions& options, std::ostream& out, std::ostream& err) {
    namespace fs = std::filesystem;
    const auto& runs = plan.runs;
    const std::string header = sweepTableHeader(plan.columns);
    const bool sliced = options.shards > 0;
    // Only now, with every run allowed, the folder.
    FolderState state = surveyFolder(plan, options, header);
    const fs::path dir(options.outDir);
    const std::string table = (dir / "sweep.csv").string();
    const std::vector<std::size_t>& mine = state.mine;
    std::vector<Outcome>& outcomes = state.outcomes;
    RunLocks locks(dir);
    const auto leftToOthers = claimRuns(plan, dir, header, locks, state);
    const std::size_t keptRuns = state.keptRuns;

    const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
    const std::size_t toRun = mine.size() - keptRuns - leftToOthers.size();
    const std::size_t workers =
        std::max<std::size_t>(1, std::min<std::size_t>(toRun, options.jobs > 0 ? static_cast<std::size_t>(options.jobs) : cores));
    out << "gyrosphere sweep: " << runs.size() << " runs of " << plan.duration << " s (" << plan.presetName << ")";
    if (sliced) out << "; slice " << options.shard << " of " << options.shards << ": " << mine.size() << (mine.size() == 1 ? " run" : " runs");
    out << ", " << workers << " at a time, into " << options.outDir;
    if (keptRuns > 0) out << "; " << keptRuns << " finished before are kept";
    out << "\n";
    out.flush();

    std::atomic<std::size_t> nextJob{0};
    std::mutex progressMutex;  // guards finished, the table and its error
    std::size_t finished = keptRuns;
    WriteError tableError;
    const bool terminal = isatty(fileno(stderr));
    const auto start = std::chrono::steady_clock::now();
    const auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };

    // sweep.csv: one row per finished run, in run order, replaced whole as each run finishes
    // (a slice leaves it to --merge: the slices of a folder run at the same time).
    const auto tableText = [&] {
        std::string text = header + "\n";
        for (const Outcome& o : outcomes)
            if (o.done) text += o.row + "\n";
        return text;
    };
    const auto writeTable = [&] {
        WriteError e;
        // The last write counts: one refused while another process wrote the table is redone.
        tableError = writeFileAtomically(QString::fromStdString(table), QByteArray::fromStdString(tableText()), &e) ? WriteError{} : e;
    };
    const auto report = [&](std::size_t index) {
        // Called with progressMutex held.
        const double t = elapsed();
        const std::size_t ranNow = finished - keptRuns;
        const double eta = ranNow > 0 ? t / static_cast<double>(ranNow) * static_cast<double>(mine.size() - finished) : 0;
        if (terminal) {
            const int width = 30, filled = static_cast<int>(width * finished / mine.size());
            std::fprintf(stderr, "\r[%s%s] %zu/%zu runs, %s elapsed, ETA %s   ", std::string(filled, '#').c_str(),
                         std::string(width - filled, '.').c_str(), finished, mine.size(), clock(t).c_str(),
                         clock(eta).c_str());
        } else {
            std::fprintf(stderr, "sweep: %s done (%s), %zu/%zu runs, %s elapsed, ETA %s\n", runName(index).c_str(),
                         runs[index].label.c_str(), finished, mine.size(), clock(t).c_str(), clock(eta).c_str());
        }
        std::fflush(stderr);
    };
    runWorkers(workers, locks, [&] {
        for (std::size_t n = nextJob++; n < mine.size() && !g_interrupted; n = nextJob++) {
            const std::size_t i = mine[n];
            Outcome& o = outcomes[i];
            if (o.kept || o.elsewhere) continue;
            if (!runOneOfPlan(plan, i, dir, header, o)) {
                if (g_interrupted) break;
                continue;
            }
            std::lock_guard lock(progressMutex);
            o.done = true;
            ++finished;
            if (!sliced && leftToOthers.empty()) writeTable();
            report(i);
            locks.release(i);
        }
    });
    if (terminal) std::fprintf(stderr, "\n");

    //---- the end: sweep.csv, the report, the figures ----
    ExitCode exit(err);
    for (const Outcome& o : outcomes)
        if (!o.error.message.empty()) exit.failed("", o.error);
    if (!leftToOthers.empty()) {
        // sweep.csv is left to the owner of the other runs, or to --merge once they are done.
        err << "gyrosphere: " << leftToOthers.size() << (leftToOthers.size() == 1 ? " run is" : " runs are")
            << " another process's, left to it:\n";
        for (std::size_t k = 0; k < leftToOthers.size() && k < 20; ++k)
            err << "  " << runName(leftToOthers[k].first) << ": held by " << leftToOthers[k].second << " ("
                << locks.lockName(leftToOthers[k].first) << ")\n";
        if (leftToOthers.size() > 20) err << "  ... and " << leftToOthers.size() - 20 << " more\n";
        out << "sweep: " << finished << " of " << mine.size() << " runs finished in " << clock(elapsed()) << ", "
            << leftToOthers.size() << " left to another process; once it is done, --merge " << options.outDir
            << " gathers them\n";
    } else if (!sliced) {
        writeTable();  // also when every run was kept, or none finished
        if (!tableError.message.empty()) exit.failed("option --out-dir", tableError);
        out << "sweep: " << finished << " of " << runs.size() << " runs finished in " << clock(elapsed()) << "; " << table << "\n";
    } else {
        out << "sweep: slice " << options.shard << " of " << options.shards << ": " << finished << " of " << mine.size()
            << " runs finished in " << clock(elapsed()) << "; --merge " << options.outDir << " gathers the slices\n";
    }
    if (exit.ok() && !leftToOthers.empty()) return kExitStoppedEarly;
    if (exit.ok() && !g_interrupted && !options.figuresDir.empty())
        for (const WriteError& e : drawSweepFigures(tableText(), plan, options.figuresDir)) exit.failed("", e);
    if (exit.ok() && g_interrupted) {
        err << "gyrosphere: the sweep was interrupted: the " << finished
            << " finished runs are kept, the others were not written; --resume finishes it\n";
        exit.stoppedEarly();
    }
    return exit.code();
}

std::vector<WriteError> drawSweepFigures(const std::string& table, const SweepPlan& plan, const std::string& dir) {
    std::string error;
    const WindowEntryPoints& window = windowLibrary();  // the figures are drawn by the window's plots
    if (!window.prepareFigureFolder(dir, error)) return {WriteError{"option --figures: " + error, false}};
    auto failures = window.writeSweepFigures(table, plan.columns, dir);
    for (auto& f : failures) f.message = "option --figures: " + f.message;
    return failures;
}

}  // namespace gyro::app
