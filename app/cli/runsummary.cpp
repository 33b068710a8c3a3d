#include "runsummary.h"

#include "core/physics/model.h"
#include "core/physics/precession.h"

#include <QJsonArray>

#include <algorithm>
#include <cmath>

namespace gyro::app {

namespace {

QJsonArray toJson(const Vec3& v) { return {v.x(), v.y(), v.z()}; }

QJsonObject parametersJson(const Parameters& p) {
    QJsonObject o;
    for (const auto& spec : parameterTable())
        o[spec.name] = QString::fromStdString(formatParameter(p, spec));
    return o;
}

QJsonObject stateJson(const Sample& s) {
    QJsonObject o;
    o["t"] = s.t;
    o["position"] = toJson(vec3At(s.x, idx::r0));
    o["velocity"] = toJson(vec3At(s.x, idx::v));
    o["shell_angular_velocity"] = toJson(vec3At(s.x, idx::w1));
    o["case_angular_velocity"] = toJson(vec3At(s.x, idx::w2));
    o["theta_dot"] = s.x[idx::thd];
    o["tilt_eta"] = s.diagnostics.tilt;
    o["angular_momentum"] = toJson(s.diagnostics.angularMomentum);
    o["energy"] = s.diagnostics.energy;
    QJsonArray raw;
    for (int k = 0; k < kPhysicsStateSize; ++k) raw.append(s.x[k]);  // xi and eta (MODEL.md section 2)
    o["state"] = raw;
    return o;
}

}  // namespace

RunEnd runEndOf(Simulation& sim, double duration, double wall) {
    RunEnd end;
    end.status = sim.status() == RunStatus::Running ? RunStatus::Finished : sim.status();
    end.wall = wall;
    end.early = end.status == RunStatus::LiftOff || end.status == RunStatus::IntegratorFailure;
    end.endTime = end.early ? sim.endTime() : std::min(sim.endTime(), duration);
    end.final = sim.sampleAt(end.endTime);
    return end;
}

QJsonObject summaryJson(const RunDescription& d, const Simulation& sim, const RunStatistics& st, const RunEnd& end) {
    const Session& run = d.run;
    const auto& integ = run.settings.integrator;
    QJsonObject o;
    o["program"] = "gyrosphere";
    o["preset"] = QString::fromStdString(run.presetName);
    if (d.replay) {
        o["session"] = QString::fromStdString(d.sessionPath);
        o["session_changes"] = static_cast<int>(run.timeline.size());
    }
    o["parameters"] = parametersJson(run.start);
    o["stepper"] = stepperName(integ.stepper);
    o["rtol"] = integ.rtol;
    o["atol"] = integ.atol;
    o["dt"] = integ.dt;
    o["sample_dt"] = run.settings.sampleInterval;
    o["duration"] = run.duration;
    o["status"] = runStatusName(end.status);
    o["stop_reason"] = QString::fromStdString(sim.stopReason());
    o["steps"] = static_cast<double>(sim.steps());
    o["rhs_evaluations"] = static_cast<double>(sim.evaluations());
    o["wall_time_s"] = end.wall;
    QJsonArray events;
    for (const auto& e : sim.events())
        if (end.early || e.t <= end.endTime)  // none from the part of the last step past the duration
            events.append(QJsonObject{{"t", e.t}, {"kind", eventName(e.kind)}, {"detail", QString::fromStdString(e.detail)}});
    o["events"] = events;
    o["final_state"] = stateJson(end.final);
    o["H_drift_max"] = st.hDriftMax;
    o["H_drift_relative"] = st.headline.hDriftRelative;
    o["energy_change_max"] = st.energyChangeMax;
    o["energy_drift_relative"] = st.energyDriftRelative;
    // JSON has no infinity: a stopped gyro has no nutation period.
    const auto finiteOrNull = [](double v) { return std::isfinite(v) ? QJsonValue(v) : QJsonValue(); };
    o["nutation_period_estimate"] = finiteOrNull(nutationPeriodEstimate(run.start));
    o["nutation_period_exact_final"] = finiteOrNull(nutationPeriodExact(run.start, end.final.diagnostics.innerMomentum.norm()));
    o["ledger_residual_max"] = st.ledgerResidualMax;
    o["ledger_residual_relative"] = st.ledgerResidualRelative;
    o["precession_rate"] = finiteOrNull(st.headline.precessionRate);
    o["precession_rate_estimate"] = finiteOrNull(st.headline.precessionRateEstimate);
    o["tau_peak"] = st.headline.torquePeak;
    const auto vector = [](const Vec3& v) { return QJsonArray{v.x(), v.y(), v.z()}; };
    if (st.goal.applies) {
        o["goal_tolerance"] = st.goal.tolerance;
        o["goal_error_final"] = finiteOrNull(st.headline.goalErrorFinal);
        o["time_to_goal"] = finiteOrNull(st.headline.timeToGoal);
        o["hold_speed_max"] = finiteOrNull(st.headline.holdSpeedMax);
    }
    if (st.goal.pathApplies) o["path_rms_error"] = finiteOrNull(st.headline.pathRmsError);
    if (const auto estimate = sim.controller().offsetMomentEstimate()) {
        // kg m, case frame: the inner subsystem's offset mass moment m2 R2 + m3 R3, estimated and true.
        o["offset_moment_estimate"] = vector(*estimate);
        o["offset_moment_true"] = vector(innerOffsetMoment(sim.parameters()));
    }
    return o;
}

}  // namespace gyro::app
