// Batch sweeps: every combination of the swept values, run in parallel on all cores; for each
// run its CSV and a session file that replays it, and one sweep.csv row of headline results.
#pragma once

#include "cli.h"
#include "core/precession.h"

#include <iosfwd>

namespace gyro::app {

// The headline results of one run, as in sweep.csv.
struct RunHeadline {
    double finalX = 0, finalY = 0;  // m
    double peakEta = 0;             // rad
    double hDriftRelative = 0;      // max |H - H(0)| / |H(0)|
    double slipTime = 0;            // s spent slipping
    double stopTime = NAN;          // s: from here on the centre's speed stays below kRestSpeed; NaN if it never rests
    double endTime = 0;             // s
    RunStatus status = RunStatus::Finished;
    double precessionRate = NAN;          // rad/s, measured over the run (core/precession.h); NaN: no azimuth
    double precessionRateEstimate = NAN;  // rad/s, the gravity-torque estimate over the same samples
};

constexpr double kRestSpeed = 1e-3;  // m/s

// Accumulates the headline of a run from its samples and, at the end, its events.
class HeadlineMeter {
public:
    explicit HeadlineMeter(const Parameters& p) : m_params(p) {}
    void add(const Sample& s);
    RunHeadline finish(const Simulation& sim) const;

private:
    bool m_first = true;
    Vec3 m_H0 = Vec3::Zero();
    RunHeadline m_h;
    double m_lastMoving = 0;  // time of the last sample at or above kRestSpeed
    bool m_everMoving = false;
    Parameters m_params;
    PrecessionMeter m_precession;
};

int runSweep(const CommandLine& cl, std::ostream& out, std::ostream& err);

}  // namespace gyro::app
