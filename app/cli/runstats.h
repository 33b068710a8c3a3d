// The statistics of one run, gathered from its samples in constant memory: the headless run's
// summary and each sweep run's row of sweep.csv are read off the same meter.
#pragma once

#include "core/files/sweeptable.h"
#include "core/physics/precession.h"
#include "core/physics/simulation.h"

namespace gyro::app {

struct RunStatistics {
    RunHeadline headline;              // sweep.csv's columns (wall time left to the caller)
    Sample first, last;                // the first and last samples given
    double hDriftMax = 0;              // kg m^2/s: max |H - H(0)| about the contact point
    double energyChangeMax = 0;        // J: max |E - E(0)|
    double energyDriftRelative = 0;    // energyChangeMax / |E(0)|
    double ledgerResidualMax = 0;      // J: the energy ledger's largest residual
    double ledgerLargestEntry = 0;     // J: its largest entry
    double ledgerResidualRelative = 0; // ledgerResidualMax / ledgerLargestEntry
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
};

}  // namespace gyro::app
