#include "sweep.h"

#include "atomicfile.h"
#include "headless.h"
#include "core/export.h"
#include "core/sessionfile.h"

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <optional>
#include <ostream>
#include <sstream>
#include <thread>
#include <unistd.h>

namespace gyro::app {

namespace {

volatile std::sig_atomic_t g_interrupted = 0;
extern "C" void onInterrupt(int) { g_interrupted = 1; }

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
    RunHeadline headline;
    double wall = 0;
    std::string error;
};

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
    // Only now, with every run allowed, the folder.
    std::error_code ec;
    fs::create_directories(cl.outDir, ec);
    if (ec || !fs::is_directory(cl.outDir))
        throw InputError("option --out-dir: cannot make the folder '" + cl.outDir + "'" + (ec ? " (" + ec.message() + ")" : ""));
    const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
    const std::size_t workers = std::min<std::size_t>(jobs.size(), cl.jobs > 0 ? static_cast<std::size_t>(cl.jobs) : cores);
    out << "gyrosphere sweep: " << jobs.size() << " runs of " << cl.runDuration << " s (" << cl.preset->name << "), "
        << workers << " at a time, into " << cl.outDir << "\n";
    out.flush();

    g_interrupted = 0;
    const auto previousHandler = std::signal(SIGINT, onInterrupt);
    std::vector<Outcome> outcomes(jobs.size());
    std::atomic<std::size_t> nextJob{0};
    std::mutex progressMutex;
    std::size_t finished = 0;
    const bool terminal = isatty(fileno(stderr));
    const auto start = std::chrono::steady_clock::now();
    const auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };

    const auto report = [&](std::size_t index) {
        // Called with progressMutex held.
        const double t = elapsed();
        const double eta = finished > 0 ? t / static_cast<double>(finished) * static_cast<double>(jobs.size() - finished) : 0;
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

    const auto work = [&] {
        for (std::size_t i = nextJob++; i < jobs.size() && !g_interrupted; i = nextJob++) {
            const auto runStart = std::chrono::steady_clock::now();
            Outcome& o = outcomes[i];
            const std::string base = (fs::path(cl.outDir) / runName(i)).string();
            std::optional<AtomicFile> csv;
            try {
                csv.emplace("--out-dir", base + ".csv");
            } catch (const InputError& e) {
                o.error = e.what();
                continue;
            }
            csv->stream() << csvHeader() << '\n';
            HeadlineMeter meter;
            Simulation sim(jobs[i].parameters, cl.settings);
            const auto sink = [&](const Sample& s) {
                writeCsvRow(csv->stream(), s);
                meter.add(s);
            };
            // In slices, to answer Ctrl+C; the steps are those of one uninterrupted run.
            for (double t = 0; t < cl.runDuration && !g_interrupted && sim.status() == RunStatus::Running;) {
                t = std::min(cl.runDuration, t + 0.5);
                sim.advanceTo(t, sink, false);
            }
            if (g_interrupted) break;  // the unfinished CSV goes with csv
            const Session session{cl.preset->name, jobs[i].parameters, cl.settings, cl.runDuration, {}};
            std::string csvError;
            QString sessionError;
            if (!csv->commit(csvError) ||
                !writeFileAtomically(QString::fromStdString(base + ".session.json"),
                                     sessionToJson(session, GYROSPHERE_VERSION), &sessionError)) {
                o.error = "cannot write the files of " + runName(i) + ": " +
                          (csvError.empty() ? sessionError.toStdString() : csvError);
                continue;
            }
            o.headline = meter.finish(sim);
            o.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - runStart).count();
            o.done = true;
            std::lock_guard lock(progressMutex);
            ++finished;
            report(i);
        }
    };
    std::vector<std::thread> pool;
    for (std::size_t w = 0; w < workers; ++w) pool.emplace_back(work);
    for (auto& t : pool) t.join();
    std::signal(SIGINT, previousHandler);
    if (terminal) std::fprintf(stderr, "\n");

    // One row per finished run: the swept values, then the headline results.
    std::ostringstream table;
    table << "run";
    for (const auto& axis : cl.sweep) table << "," << axis.name;
    table << ",status,end_time,final_x,final_y,peak_eta,H_drift_relative,slip_time,stop_time,wall_time_s\n";
    std::size_t failed = 0;
    for (std::size_t i = 0; i < jobs.size(); ++i) {
        const Outcome& o = outcomes[i];
        if (!o.error.empty()) {
            err << "gyrosphere: error: " << o.error << "\n";
            ++failed;
        }
        if (!o.done) continue;
        const RunHeadline& h = o.headline;
        char line[512];
        std::snprintf(line, sizeof line, ",%s,%.15g,%.15g,%.15g,%.15g,%.6g,%.15g,", runStatusName(h.status), h.endTime,
                      h.finalX + 0.0, h.finalY + 0.0, h.peakEta, h.hDriftRelative, h.slipTime);
        table << runName(i);
        for (double v : jobs[i].values) table << "," << formatNumber(v);
        char stop[32] = "";
        if (std::isfinite(h.stopTime)) std::snprintf(stop, sizeof stop, "%.12g", h.stopTime);
        table << line << stop << "," << formatNumber(o.wall) << "\n";
    }
    QString error;
    if (!writeFileAtomically(QString::fromStdString((fs::path(cl.outDir) / "sweep.csv").string()),
                             QByteArray::fromStdString(table.str()), &error)) {
        err << "gyrosphere: error: option --out-dir: " << error.toStdString() << "\n";
        return kExitBadInput;
    }
    out << "sweep: " << finished << " of " << jobs.size() << " runs finished in " << clock(elapsed()) << "; "
        << (fs::path(cl.outDir) / "sweep.csv").string() << "\n";
    if (g_interrupted) {
        err << "gyrosphere: the sweep was interrupted: the " << finished << " finished runs are kept, the others were not written\n";
        return kExitStoppedEarly;
    }
    return failed > 0 ? kExitBadInput : kExitOk;
}

}  // namespace gyro::app
