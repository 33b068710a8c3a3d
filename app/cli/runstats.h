// The statistics of one run, gathered from its samples in constant memory: the headless run's
// summary and each sweep run's row of sweep.csv are read off the same meter.
#pragma once

#include "core/files/sweeptable.h"
#include "core/physics/precession.h"
#include "core/physics/simulation.h"

namespace gyro::app {

// A goal run (the goal controller holding a point): how it got there and held. Measured against
// the goal it starts with.
struct GoalStatistics {
    bool applies = false;         // the goal controller with a point goal
    double tolerance = 0.005;     // m: "at the goal"
    double errorFinal = NAN;      // m, |p - goal| at the last sample
    double timeToGoal = NAN;      // s: from here on within the tolerance; NaN if it never stays
    double holdSpeedMax = NAN;    // m/s, the largest speed from timeToGoal on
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
    double torquePeak = 0;             // N m, the largest case-frame motor torque component
    GoalStatistics goal;
};

class RunMeter {
public:
    // p: the run's parameters at its start (the precession estimate's masses and offsets).
    explicit RunMeter(const Parameters& p) : m_params(p) {}
    void add(const Sample& s);
    // With the run's end: its status, its events (the time slipping) and its end time.
    RunStatistics finish(const Simulation& sim) const;

private:
    bool m_first = true;
    RunStatistics m_s;
    double m_lastMoving = 0;  // s: the last sample at or above kRestSpeed
    bool m_everMoving = false;
    Parameters m_params;
    PrecessionFit m_precession;
    double m_lastAway = -1;       // s: the last sample outside the goal's tolerance
    double m_holdSpeedMax = 0;    // m/s since then
};

}  // namespace gyro::app
