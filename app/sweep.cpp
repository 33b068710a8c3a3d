#include "sweep.h"

#include "headless.h"
#include "core/export.h"
#include "core/sessionfile.h"

#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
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

std::string runName(std::size_t index) {
    char name[32];
    std::snprintf(name, sizeof name, "run-%03zu", index + 1);
    return name;
}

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

struct Job {
    std::string label;  // "K1=0.5 mu_i=0.05"
    Parameters parameters;
    std::vector<double> values;
};

struct Outcome {
    bool done = false;
    bool kept = false;   // finished by an earlier, interrupted invocation (--resume)
    std::string row;     // its line of sweep.csv, without the newline
    WriteError error;    // message empty: none
};

// The names a sweep writes into its folder: sweep.csv, run-NNN.csv, run-NNN.session.json;
// index is NNN - 1, or -1 for sweep.csv.
std::optional<long> sweepFileIndex(const std::string& name) {
    if (name == "sweep.csv") return -1;
    if (name.rfind("run-", 0) != 0) return std::nullopt;
    std::size_t digits = 4;
    while (digits < name.size() && std::isdigit(static_cast<unsigned char>(name[digits]))) ++digits;
    const std::string rest = name.substr(digits);
    if (digits < 7 || digits > 13 || (rest != ".csv" && rest != ".session.json")) return std::nullopt;
    return std::stol(name.substr(4, digits - 4)) - 1;
}

// A session file's run, without the version of the program that wrote it.
QJsonObject comparableSession(const QByteArray& bytes) {
    QJsonObject o = QJsonDocument::fromJson(bytes).object();
    o.remove("program");
    return o;
}

// The time of the last row of a run's CSV, NaN when it has no data row.
double lastCsvTime(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    in.seekg(0, std::ios::end);
    const std::streamoff size = in.tellg();
    if (!in || size <= 0) return NAN;
    const std::streamoff from = std::max<std::streamoff>(0, size - 8192);
    in.seekg(from);
    std::string tail(static_cast<std::size_t>(size - from), '\0');
    in.read(tail.data(), static_cast<std::streamsize>(tail.size()));
    if (tail.empty() || tail.back() != '\n') return NAN;
    tail.pop_back();
    const std::string last = tail.substr(tail.rfind('\n') == std::string::npos ? 0 : tail.rfind('\n') + 1);
    if (last.rfind("t,", 0) == 0) return NAN;  // the header only
    char* end = nullptr;
    const double t = std::strtod(last.c_str(), &end);
    return end != last.c_str() && *end == ',' ? t : NAN;
}

}  // namespace

void HeadlineMeter::add(const Sample& s) {
    if (m_first) {
        m_H0 = s.diagnostics.angularMomentum;
        m_first = false;
    }
    m_h.finalX = s.x[idx::r0];
    m_h.finalY = s.x[idx::r0 + 1];
    m_h.endTime = s.t;
    m_h.peakEta = std::max(m_h.peakEta, s.diagnostics.tilt);
    m_precession.add(s.t, s.diagnostics.spinAxis, precessionRateEstimate(m_params, s.diagnostics));
    const double h0 = m_H0.norm();
    const double drift = (s.diagnostics.angularMomentum - m_H0).norm();
    m_h.hDriftRelative = std::max(m_h.hDriftRelative, h0 > 0 ? drift / h0 : drift);
    if (vec3At(s.x, idx::v).norm() >= kRestSpeed) {
        m_lastMoving = s.t;
        m_everMoving = true;
    }
}

RunHeadline HeadlineMeter::finish(const Simulation& sim) const {
    RunHeadline h = m_h;
    h.status = sim.status() == RunStatus::Running ? RunStatus::Finished : sim.status();
    if (h.status != RunStatus::Finished) h.endTime = sim.endTime();  // else the last sample's time
    // At rest at the end: it stopped after the last moving sample (or never moved).
    const bool restingAtEnd = m_lastMoving < m_h.endTime || !m_everMoving;
    h.stopTime = restingAtEnd ? (m_everMoving ? m_lastMoving : 0.0) : NAN;
    double slipStart = NAN;
    h.slipTime = 0;
    for (const Event& e : sim.events()) {
        if (e.kind == EventKind::StickToSlip) slipStart = e.t;
        if (e.kind == EventKind::SlipToStick && std::isfinite(slipStart)) {
            h.slipTime += e.t - slipStart;
            slipStart = NAN;
        }
    }
    if (std::isfinite(slipStart)) h.slipTime += h.endTime - slipStart;
    h.precessionRate = m_precession.measuredRate();
    h.precessionRateEstimate = m_precession.estimatedRate();
    return h;
}

int runSweep(const CommandLine& cl, std::ostream& out, std::ostream& err) {
    namespace fs = std::filesystem;

    // Every combination, the first axis varying slowest; each checked before any runs.
    std::vector<Job> jobs(1, Job{"", cl.parameters, {}});
    for (const auto& axis : cl.sweep) {
        std::vector<Job> next;
        for (const Job& j : jobs)
            for (double v : axis.values) {
                Job k = j;
                setParameter(k.parameters, axis.name, formatNumber(v));
                k.values.push_back(v);
                k.label += (k.label.empty() ? "" : " ") + axis.name + "=" + formatNumber(v);
                next.push_back(std::move(k));
            }
        jobs = std::move(next);
    }
    for (std::size_t i = 0; i < jobs.size(); ++i) {
        try {
            validate(jobs[i].parameters);
        } catch (const InputError& e) {
            throw InputError("option --sweep: " + runName(i) + " (" + jobs[i].label + "): " + e.what());
        }
    }
    const auto sessionOf = [&](std::size_t i) {
        return sessionToJson(Session{cl.preset->name, jobs[i].parameters, cl.settings, cl.runDuration, {}}, GYROSPHERE_VERSION);
    };
    std::string header = "run";
    for (const auto& axis : cl.sweep) header += "," + axis.name;
    header += ",status,end_time,final_x,final_y,peak_eta,H_drift_relative,slip_time,stop_time,precession_rate,precession_rate_estimate,wall_time_s";

    // Only now, with every run allowed, the folder.
    std::error_code ec;
    fs::create_directories(cl.outDir, ec);
    if (ec || !fs::is_directory(cl.outDir))
        throw InputError("option --out-dir: cannot make the folder '" + cl.outDir + "'" + (ec ? " (" + ec.message() + ")" : ""));
    const fs::path dir(cl.outDir);
    const std::string table = (dir / "sweep.csv").string();

    // What the folder holds already: another sweep's files are refused; with --resume, this
    // sweep's finished runs are kept (CSV and session written whole, and a row in sweep.csv).
    std::vector<Outcome> outcomes(jobs.size());
    std::vector<std::string> found, stale;
    for (const auto& entry : fs::directory_iterator(dir, ec)) {
        const std::string name = entry.path().filename().string();
        if (name.size() > 5 && name.ends_with(".part") && sweepFileIndex(name.substr(0, name.size() - 5)))
            stale.push_back(entry.path().string());
        else if (sweepFileIndex(name))
            found.push_back(name);
    }
    std::sort(found.begin(), found.end());
    const std::string where = "option --out-dir: '" + cl.outDir + "' ";
    if (!found.empty() && !cl.resume)
        throw InputError(where + "holds a sweep's files already (" + found.front() + (found.size() > 1 ? ", ..." : "") +
                         "): give --resume to finish that sweep, or another folder");
    std::size_t keptRuns = 0;
    if (cl.resume && !found.empty()) {
        const auto another = [&](const std::string& why) {
            throw InputError(where + "holds another sweep's files (" + why + "): give another folder");
        };
        std::map<long, std::string> oldRows;
        if (fs::exists(table)) {
            std::ifstream in(table);
            std::string line;
            std::getline(in, line);
            if (line != header) another("its sweep.csv has the columns " + line);
            while (std::getline(in, line)) {
                const auto index = sweepFileIndex(line.substr(0, line.find(',')) + ".csv");
                if (index && *index >= 0) oldRows[*index] = line;
            }
        }
        for (const std::string& name : found) {
            const long index = *sweepFileIndex(name);
            if (index >= static_cast<long>(jobs.size()))
                another(name + " is beyond this sweep's " + std::to_string(jobs.size()) + " runs");
            if (index >= 0 && name.ends_with(".session.json") &&
                comparableSession(readFile(QString::fromStdString((dir / name).string()))) !=
                    comparableSession(sessionOf(static_cast<std::size_t>(index))))
                another(name + " is not this sweep's " + runName(static_cast<std::size_t>(index)) + ": " +
                        jobs[static_cast<std::size_t>(index)].label);
        }
        // A run is kept when its row, its session and a CSV reaching the row's end time are all there.
        const std::size_t endColumn = 2 + cl.sweep.size();
        for (const auto& [index, row] : oldRows) {
            const std::string base = (dir / runName(static_cast<std::size_t>(index))).string();
            std::stringstream cells(row);
            std::string cell;
            for (std::size_t c = 0; c <= endColumn && std::getline(cells, cell, ','); ++c) {}
            const double end = std::strtod(cell.c_str(), nullptr);
            if (!fs::exists(base + ".session.json") || !(std::abs(lastCsvTime(base + ".csv") - end) <= 1e-9 * std::max(1.0, end)))
                continue;
            Outcome& o = outcomes[static_cast<std::size_t>(index)];
            o.done = o.kept = true;
            o.row = row;
            ++keptRuns;
        }
    }
    for (const std::string& path : stale) fs::remove(path, ec);  // left by a sweep that was killed

    const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
    const std::size_t toRun = jobs.size() - keptRuns;
    const std::size_t workers =
        std::max<std::size_t>(1, std::min<std::size_t>(toRun, cl.jobs > 0 ? static_cast<std::size_t>(cl.jobs) : cores));
    out << "gyrosphere sweep: " << jobs.size() << " runs of " << cl.runDuration << " s (" << cl.preset->name << "), "
        << workers << " at a time, into " << cl.outDir;
    if (keptRuns > 0) out << "; " << keptRuns << " finished before are kept";
    out << "\n";
    out.flush();

    g_interrupted = 0;
    struct sigaction action {}, previousInt {}, previousTerm {};
    action.sa_handler = onInterrupt;
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, &previousInt);
    sigaction(SIGTERM, &action, &previousTerm);
    std::atomic<std::size_t> nextJob{0};
    std::mutex progressMutex;  // guards finished, the table and its error
    std::size_t finished = keptRuns;
    WriteError tableError;
    const bool terminal = isatty(fileno(stderr));
    const auto start = std::chrono::steady_clock::now();
    const auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };

    // sweep.csv: one row per finished run, in run order, replaced whole as each run finishes.
    const auto writeTable = [&] {
        std::string text = header + "\n";
        for (const Outcome& o : outcomes)
            if (o.done) text += o.row + "\n";
        WriteError e;
        if (!writeFileAtomically(QString::fromStdString(table), QByteArray::fromStdString(text), &e)) tableError = e;
    };
    const auto report = [&](std::size_t index) {
        // Called with progressMutex held.
        const double t = elapsed();
        const std::size_t ranNow = finished - keptRuns;
        const double eta = ranNow > 0 ? t / static_cast<double>(ranNow) * static_cast<double>(jobs.size() - finished) : 0;
        if (terminal) {
            const int width = 30, filled = static_cast<int>(width * finished / jobs.size());
            std::fprintf(stderr, "\r[%s%s] %zu/%zu runs, %s elapsed, ETA %s   ", std::string(filled, '#').c_str(),
                         std::string(width - filled, '.').c_str(), finished, jobs.size(), clock(t).c_str(),
                         clock(eta).c_str());
        } else {
            std::fprintf(stderr, "sweep: %s done (%s), %zu/%zu runs, %s elapsed, ETA %s\n", runName(index).c_str(),
                         jobs[index].label.c_str(), finished, jobs.size(), clock(t).c_str(), clock(eta).c_str());
        }
        std::fflush(stderr);
    };
    const auto headlineRow = [&](std::size_t i, const RunHeadline& h, double wall) {
        std::string row = runName(i);
        for (double v : jobs[i].values) row.append(",").append(formatNumber(v));
        char line[512];
        std::snprintf(line, sizeof line, ",%s,%.15g,%.15g,%.15g,%.15g,%.6g,%.15g,", runStatusName(h.status), h.endTime,
                      h.finalX + 0.0, h.finalY + 0.0, h.peakEta, h.hDriftRelative, h.slipTime);
        char stop[32] = "";
        if (std::isfinite(h.stopTime)) std::snprintf(stop, sizeof stop, "%.12g", h.stopTime);
        const auto orEmpty = [](double v) { return std::isfinite(v) ? formatNumber(v) : std::string(); };
        return row + line + stop + "," + orEmpty(h.precessionRate) + "," + orEmpty(h.precessionRateEstimate) + "," +
               formatNumber(wall);
    };

    const auto work = [&] {
        for (std::size_t i = nextJob++; i < jobs.size() && !g_interrupted; i = nextJob++) {
            Outcome& o = outcomes[i];
            if (o.kept) continue;
            const auto runStart = std::chrono::steady_clock::now();
            const std::string base = (dir / runName(i)).string();
            ReplacingFile csv;
            if (!csv.open(base + ".csv", &o.error)) continue;
            csv.stream() << csvHeader() << '\n';
            HeadlineMeter meter(jobs[i].parameters);
            Simulation sim(jobs[i].parameters, cl.settings);
            const auto sink = [&](const Sample& s) {
                writeCsvRow(csv.stream(), s);
                meter.add(s);
            };
            // In slices, to answer Ctrl+C; the steps are those of one uninterrupted run.
            for (double t = 0; t < cl.runDuration && !g_interrupted && sim.status() == RunStatus::Running;) {
                t = std::min(cl.runDuration, t + 0.5);
                sim.advanceTo(t, sink, false);
            }
            if (g_interrupted) break;  // the unfinished CSV goes with csv
            // The CSV, then the session, then the row: a row always has both files whole.
            if (!csv.commit(&o.error) ||
                !writeFileAtomically(QString::fromStdString(base + ".session.json"), sessionOf(i), &o.error)) {
                o.error.message = "cannot write the files of " + runName(i) + ": " + o.error.message;
                continue;
            }
            const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - runStart).count();
            std::lock_guard lock(progressMutex);
            o.row = headlineRow(i, meter.finish(sim), wall);
            o.done = true;
            ++finished;
            writeTable();
            report(i);
        }
    };
    std::vector<std::thread> pool;
    for (std::size_t w = 0; w < workers; ++w) pool.emplace_back(work);
    for (auto& t : pool) t.join();
    sigaction(SIGINT, &previousInt, nullptr);
    sigaction(SIGTERM, &previousTerm, nullptr);
    if (terminal) std::fprintf(stderr, "\n");

    int failure = kExitOk;
    const auto failed = [&](const WriteError& e) {
        err << "gyrosphere: error: " << e.message << "\n";
        failure = e.machine ? kExitIoFailure : std::max(failure, kExitBadInput);
    };
    for (const Outcome& o : outcomes)
        if (!o.error.message.empty()) failed(o.error);
    writeTable();  // also when every run was kept, or none finished
    if (!tableError.message.empty()) failed(WriteError{"option --out-dir: " + tableError.message, tableError.machine});
    out << "sweep: " << finished << " of " << jobs.size() << " runs finished in " << clock(elapsed()) << "; " << table << "\n";
    if (failure != kExitOk) return failure;
    if (g_interrupted) {
        err << "gyrosphere: the sweep was interrupted: the " << finished
            << " finished runs are kept, the others were not written; --resume finishes it\n";
        return kExitStoppedEarly;
    }
    return kExitOk;
}

}  // namespace gyro::app
