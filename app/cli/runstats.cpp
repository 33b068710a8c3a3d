#include "runstats.h"

#include "core/physics/events.h"
#include "core/physics/model.h"

#include <algorithm>
#include <cmath>

namespace gyro::app {

namespace {

bool holdsPoint(const Parameters& p) {
    return (p.controller == ControllerKind::Goal && p.path == PathKind::Point) || p.controller == ControllerKind::Baseline;
}
bool followsPath(const Parameters& p) { return p.controller == ControllerKind::Goal && p.path != PathKind::Point; }

Session sessionOf(const Parameters& p) {
    Session s;
    s.start = p;
    return s;
}

}  // namespace

RunMeter::RunMeter(const Parameters& p) : RunMeter(sessionOf(p)) {}

RunMeter::RunMeter(const Session& session) : m_params(session.start), m_session(session), m_inForce(session.start) {}

void RunMeter::add(const Sample& s) {
    if (m_first) {
        m_s.first = s;
        m_first = false;
    }
    m_s.last = s;
    const auto& timeline = m_session.timeline;
    if (m_changesApplied < timeline.size() && timeline[m_changesApplied].t < s.t) {
        while (m_changesApplied < timeline.size() && timeline[m_changesApplied].t < s.t) ++m_changesApplied;
        m_inForce = sessionStateAfter(m_session, m_changesApplied).parameters;
    }
    const Diagnostics& d = s.diagnostics;
    RunHeadline& h = m_s.headline;
    h.finalX = s.x[idx::r0];
    h.finalY = s.x[idx::r0 + 1];
    h.endTime = s.t;
    h.peakEta = std::max(h.peakEta, d.tilt);
    m_s.hDriftMax = std::max(m_s.hDriftMax, (d.angularMomentum - m_s.first.diagnostics.angularMomentum).norm());
    m_s.energyChangeMax = std::max(m_s.energyChangeMax, std::abs(d.energy - m_s.first.diagnostics.energy));
    m_s.ledgerResidualMax = std::max(m_s.ledgerResidualMax, std::abs(s.ledger.residual));
    m_s.ledgerLargestEntry = std::max(m_s.ledgerLargestEntry, s.ledger.largestEntry());
    m_precession.add(s.t, d.spinAxis, precessionRateEstimate(m_params, d));
    h.torquePeak = std::max(h.torquePeak, s.contact.motorTorque.cwiseAbs().maxCoeff());
    const double speed = vec3At(s.x, idx::v).norm();  // m/s, the centre's
    const Vec3 centre(s.x[idx::r0], s.x[idx::r0 + 1], 0);
    if (holdsPoint(m_inForce)) {
        m_s.goal.applies = true;
        const double error = std::hypot(centre.x() - m_inForce.goal.x(), centre.y() - m_inForce.goal.y());
        h.goalErrorFinal = error;
        if (error >= m_s.goal.tolerance) {
            m_lastAway = s.t;
            m_holdSpeedMax = 0;
        } else {
            m_holdSpeedMax = std::max(m_holdSpeedMax, speed);
        }
    } else if (followsPath(m_inForce)) {
        m_s.goal.pathApplies = true;
        const double distance = control::distanceToPath(pathSettings(m_inForce), centre);
        m_pathSquares += distance * distance;
        ++m_pathSamples;
    }
    if (speed >= kRestSpeed) {
        m_lastMoving = s.t;
        m_everMoving = true;
    }
}

RunStatistics RunMeter::finish(const Simulation& sim) const {
    RunStatistics s = m_s;
    RunHeadline& h = s.headline;
    // Each relative figure divides the largest change by a constant, so it is the largest of
    // the relative changes too, to the bit.
    const double h0 = s.first.diagnostics.angularMomentum.norm();
    h.hDriftRelative = h0 > 0 ? s.hDriftMax / h0 : s.hDriftMax;
    const double e0 = std::abs(s.first.diagnostics.energy);
    s.energyDriftRelative = e0 > 0 ? s.energyChangeMax / e0 : s.energyChangeMax;
    s.ledgerResidualRelative = s.ledgerLargestEntry > 0 ? s.ledgerResidualMax / s.ledgerLargestEntry : s.ledgerResidualMax;

    h.status = sim.status() == RunStatus::Running ? RunStatus::Finished : sim.status();
    if (h.status != RunStatus::Finished) h.endTime = sim.endTime();  // else the last sample's time
    // At rest at the end: it stopped after the last moving sample (or never moved).
    const bool restingAtEnd = m_lastMoving < m_s.headline.endTime || !m_everMoving;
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
    // Within the tolerance from the sample after the last one outside it, if it is inside at the end.
    if (s.goal.applies && h.goalErrorFinal < s.goal.tolerance) {
        h.timeToGoal = m_lastAway < 0 ? s.first.t : m_lastAway;
        h.holdSpeedMax = m_holdSpeedMax;
    }
    if (m_pathSamples > 0) h.pathRmsError = std::sqrt(m_pathSquares / static_cast<double>(m_pathSamples));
    if (const auto estimate = sim.controller().offsetMomentEstimate()) {
        h.offsetEstimate = estimate->norm();
        h.offsetMoment = innerOffsetMoment(sim.parameters()).norm();
    }
    h.precessionRate = m_precession.measuredRate();
    h.precessionRateEstimate = m_precession.estimatedRate();
    return s;
}

}  // namespace gyro::app
