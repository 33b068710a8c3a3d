#include "headless.h"

#include "atomicfile.h"

#include "runstats.h"
#include "core/physics/model.h"
#include "runsummary.h"
#include "sweep.h"
#include "windowlibrary.h"
#include "scriptlibrary.h"
#include "core/files/sessionfile.h"
#include "sweepmerge.h"
#include "core/physics/precession.h"
#include "core/physics/events.h"
#include "core/physics/figuresamples.h"
#include "core/physics/session.h"

#include <QJsonDocument>
#include <QJsonObject>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ostream>

namespace gyro::app {

void ExitCode::failed(const std::string& what, const WriteError& e) {
    m_err << "gyrosphere: error: " << (what.empty() ? "" : what + ": ") << e.message << "\n";
    m_code = std::max(m_code, e.machine ? kExitIoFailure : kExitBadInput);
}

RunDescription runOf(const CommandLine& cl) {
    if (cl.session) return RunDescription{*cl.session, true, cl.preset->title, cl.sessionPath};
    return RunDescription{Session{cl.preset->name, cl.parameters, cl.settings, cl.runDuration, {}, cl.script}, false,
                          cl.preset->title, ""};
}

RunOutputs outputsOf(const CommandLine& cl) {
    return RunOutputs{cl.csvPath, cl.summaryPath, cl.figuresDir, cl.figureWidth, cl.figureHeight, cl.saveSessionPath};
}

int runHeadless(const CommandLine& cl, std::ostream& stdOut, std::ostream& err) {
    if (!cl.mergeDir.empty()) return runMerge(cl, stdOut, err);
    if (cl.sweeps()) return runSweep(cl, stdOut, err);
    return runSingle(runOf(cl), outputsOf(cl), stdOut, err);
}

namespace {

void writeHumanSummary(std::ostream& out, const RunDescription& d, const Simulation& sim, const RunStatistics& st,
                       const RunEnd& end) {
    const Session& run = d.run;
    const Parameters& p = run.start;
    const auto& integ = run.settings.integrator;
    const Diagnostics& endDiag = end.final.diagnostics;
    char line[400];
    std::snprintf(line, sizeof line, "gyrosphere %s: %s, %g s simulated with %s (rtol %g, atol %g)\n", run.presetName.c_str(),
                  d.title.c_str(), run.duration, stepperName(integ.stepper), integ.rtol, integ.atol);
    out << line;
    if (run.script) out << "controller: the script " << run.script->file << " (called " << formatNumber(1 / sim.controller().samplePeriod()) << " times a second, torque held)\n";
    std::snprintf(line, sizeof line, "%s at t = %.6g s: %ld steps, %ld right-hand-side evaluations, %.3f s wall time\n",
                  end.early ? "stopped" : "finished", end.endTime, sim.steps(), sim.evaluations(), end.wall);
    out << line;
    const Vec3 pos = vec3At(end.final.x, idx::r0), vel = vec3At(end.final.x, idx::v);
    std::snprintf(line, sizeof line,
                  "final: position (%.6f, %.6f) m, speed %.6f m/s, shell spin about the vertical %.6f rad/s, "
                  "gyro tilt eta %.4f deg\n",
                  pos.x(), pos.y(), vel.norm(), end.final.x[idx::w1 + 2], endDiag.tilt * 180.0 / M_PI);
    out << line;
    std::snprintf(line, sizeof line, "H about the contact point: max change %.3e kg m^2/s (relative %.3e); energy: max change %.6g J\n",
                  st.hDriftMax, st.headline.hDriftRelative, st.energyChangeMax);
    out << line;
    if (std::isfinite(nutationPeriodEstimate(p))) {
        std::snprintf(line, sizeof line, "nutation period: estimate %.6f s, free dual-spin with |h| at the end %.6f s\n",
                      nutationPeriodEstimate(p), nutationPeriodExact(p, endDiag.innerMomentum.norm()));
        out << line;
    } else {
        out << "nutation period: none (theta_dot0 = 0: the rotor does not spin)\n";
    }
    std::snprintf(line, sizeof line,
                  "energy ledger: largest residual %.3e J (%.3e of the largest entry, %.6g J); motor work %.6g J, "
                  "dissipated %.6g J\n",
                  st.ledgerResidualMax, st.ledgerResidualRelative, st.ledgerLargestEntry, st.last.ledger.workMotor,
                  st.last.ledger.dissipated());
    out << line;
    if (std::isfinite(st.headline.precessionRate))
        std::snprintf(line, sizeof line, "precession of the gyro axis: measured %.6g rad/s, estimate %.6g rad/s\n",
                      st.headline.precessionRate, st.headline.precessionRateEstimate);
    else
        std::snprintf(line, sizeof line, "precession of the gyro axis: none measured (the axis stayed vertical)\n");
    out << line;
    if (st.goal.applies) {
        const RunHeadline& h = st.headline;
        if (std::isfinite(h.timeToGoal))
            std::snprintf(line, sizeof line,
                          "goal (%.6g, %.6g) m: final error %.3f mm; within %.0f mm for good from t = %.3f s, largest speed "
                          "since %.3f mm/s\n",
                          sim.parameters().goal.x(), sim.parameters().goal.y(), h.goalErrorFinal * 1e3, st.goal.tolerance * 1e3, h.timeToGoal,
                          h.holdSpeedMax * 1e3);
        else
            std::snprintf(line, sizeof line, "goal (%.6g, %.6g) m: final error %.3f mm, not within %.0f mm at the end\n",
                          sim.parameters().goal.x(), sim.parameters().goal.y(), h.goalErrorFinal * 1e3, st.goal.tolerance * 1e3);
        out << line;
    }
    if (st.goal.pathApplies) {
        std::snprintf(line, sizeof line, "path: RMS distance to it %.3f mm\n", st.headline.pathRmsError * 1e3);
        out << line;
    }
    if (const auto estimate = sim.controller().offsetMomentEstimate()) {
        const Vec3 truth = innerOffsetMoment(sim.parameters());
        std::snprintf(line, sizeof line,
                      "offset mass moment m2 R2 + m3 R3 (case frame): estimate (%.5f, %.5f, %.5f) kg m, true (%.5f, %.5f, %.5f) kg m\n",
                      estimate->x(), estimate->y(), estimate->z(), truth.x(), truth.y(), truth.z());
        out << line;
    }
    int contactEvents = 0;
    for (const auto& e : sim.events()) {
        if (contactEvents++ < 20) {
            std::snprintf(line, sizeof line, "event at t = %.9f s: %s (%s)\n", e.t, eventName(e.kind), e.detail.c_str());
            out << line;
        }
    }
    if (contactEvents == 0)
        out << (p.friction_sliding ? "events: none (the contact stuck throughout)\n" : "events: none (frictionless contact)\n");
    else if (contactEvents > 20) out << "... " << contactEvents - 20 << " more events\n";
}

}  // namespace

int runSingle(const RunDescription& d, const RunOutputs& outputs, std::ostream& stdOut, std::ostream& err) {
    if (outputs.csvPath == "-" && outputs.summaryPath == "-")
        throw InputError("options --csv and --summary: only one of them can be - (standard output)");
    // A file on standard output gets it alone; the human summary goes to standard error.
    std::ostream& out = outputs.csvPath == "-" || outputs.summaryPath == "-" ? err : stdOut;
    AtomicFile csv("--csv", outputs.csvPath);
    AtomicFile summary("--summary", outputs.summaryPath);
    AtomicFile session("--save-session", outputs.sessionPath);
    if (csv.active()) csv.stream() << csvHeader() << '\n';
    const bool figures = !outputs.figuresDir.empty();
    if (figures) {
        std::string error;
        // Loaded before the run: a missing window library stops it before any work is done.
        if (!windowLibrary().prepareFigureFolder(outputs.figuresDir, error)) throw InputError("option --figures: " + error);
    }

    FigureSamples kept;  // for the figures, in bounded memory
    RunMeter meter(d.run);
    const auto sink = [&](const Sample& s) {
        meter.add(s);
        if (csv.active()) writeCsvRow(csv.stream(), s);
        if (figures) kept.add(s);
    };
    std::unique_ptr<Simulation> ran;
    auto start = std::chrono::steady_clock::now();
    try {
        // A script is loaded (and refused when it does not load) before the run starts.
        const Simulation::ControllerMaker script = d.run.script ? scriptControllerMaker(*d.run.script) : nullptr;
        start = std::chrono::steady_clock::now();
        if (d.replay) {
            ran = replaySession(d.run, sink, script);
        } else {
            ran = std::make_unique<Simulation>(d.run.start, d.run.settings);
            if (script) ran->useController(script);
            ran->advanceTo(d.run.duration, sink);
        }
    } catch (const control::ControllerScriptError& e) {
        // The run cannot go on from a failed call: no file is written (each .part is removed).
        err << "gyrosphere: error: " << scriptFailureText(e);
        return kExitBadInput;
    }
    Simulation& sim = *ran;
    const RunEnd end = runEndOf(sim, d.run.duration, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    const RunStatistics stats = meter.finish(sim);

    if (summary.active())
        summary.stream() << QJsonDocument(summaryJson(d, sim, stats, end)).toJson(QJsonDocument::Indented).toStdString();
    else
        writeHumanSummary(out, d, sim, stats, end);

    // Every file that failed is named; the summary before the figures, which may end the program.
    ExitCode exit(err);
    WriteError error;
    if (!csv.commit(error)) exit.failed("option --csv", error);
    if (!summary.commit(error)) exit.failed("option --summary", error);
    if (session.active()) {
        session.stream() << sessionToJson(d.run, GYROSPHERE_VERSION).toStdString();
        if (!session.commit(error)) exit.failed("option --save-session", error);
    }
    out.flush();
    if (figures) {
        // The run's events marked on the figures: those of its session, or of its one set.
        const auto events = runEvents(d.run, sim.events(), end.endTime);
        for (const WriteError& e : windowLibrary().writeFigures(kept.samples(), sim.parameters(), outputs.figuresDir, events,
                                                                outputs.figureWidth, outputs.figureHeight))
            exit.failed("option --figures", e);
    }
    if (end.early) {
        err << "gyrosphere: the run stopped early: " << sim.stopReason() << "\n";
        exit.stoppedEarly();
    }
    return exit.code();
}

}  // namespace gyro::app
