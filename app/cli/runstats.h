// The statistics of one run, gathered from its samples in constant memory: the headless run's
// summary and each sweep run's row of sweep.csv are read off the same meter.
#pragma once

#include "core/files/sweeptable.h"
#include "core/physics/precession.h"
#include "core/physics/session.h"
#include "core/physics/simulation.h"

namespace gyro::app {

// Whether a run had a goal or a path (their figures are in the headline), each measured against
// the goal and path in force at the sample, as a session's timeline changes them.
struct GoalStatistics {
    bool applies = false;         // some sample had the goal or the baseline controller holding a point
    bool pathApplies = false;     // some sample had the goal controller following a path
    double tolerance = 0.005;     // m: "at the goal"
};

struct RunStatistics {
    RunHeadline headline;              // sweep.csv's columns (wall time left to the caller)
    Sample first, last;                // the first and last samples given
    double hDriftMax = 0;              // kg m^2/s: max |H - H(0)| about the contact point
    double energyChangeMax = 0;        // J: max |E - E(0)|
    double energyDriftRelative = 0;    // energyChangeMax / |E(0)|
    double ledgerResidualMax = 0;      // J: the energy ledger's largest residual
    double ledgerLargestEntry = 0;     // J: its largest entry
    double ledgerResidualRelative = 0; // ledgerResidualMax / ledgerLargestEntry
    GoalStatistics goal;
};

class RunMeter {
public:
    // p: the run's parameters at its start (the precession estimate's masses and offsets).
    explicit RunMeter(const Parameters& p);
    // A session's run: the goal and path followed through its timeline (a change at t applies to
    // the samples after t, as a replay lands on t first).
    explicit RunMeter(const Session& session);
    void add(const Sample& s);
    // With the run's end: its status, its events (the time slipping) and its end time.
    RunStatistics finish(const Simulation& sim) const;

private:
    bool m_first = true;
    RunStatistics m_s;
    double m_lastMoving = 0;  // s: the last sample at or above kRestSpeed
    bool m_everMoving = false;
    Parameters m_params;
    Session m_session;
    std::size_t m_changesApplied = 0;  // of m_session's timeline, in m_inForce
    Parameters m_inForce;              // at the current sample
    PrecessionFit m_precession;
    double m_lastAway = -1;       // s: the last sample outside the goal's tolerance
    double m_holdSpeedMax = 0;    // m/s since then
    double m_pathSquares = 0;     // m^2, sum over the samples that follow a path
    std::size_t m_pathSamples = 0;
};

}  // namespace gyro::app
