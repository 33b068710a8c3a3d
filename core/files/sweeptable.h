// sweep.csv's columns: one table of the headline results a sweep keeps of each run, read by the
// sweep's header and rows (app/cli) and by its figures' titles and axes (ui/plots). A row of the
// file is the run's name, its swept values, then these columns in this order.
#pragma once

#include "core/physics/simulation.h"

#include <cmath>
#include <span>
#include <string>

namespace gyro {

// The headline results of one run.
struct RunHeadline {
    RunStatus status = RunStatus::Finished;
    double endTime = 0;             // s
    double finalX = 0, finalY = 0;  // m, the centre at the last sample
    double peakEta = 0;             // rad, the largest tilt of the gyro axis
    double hDriftRelative = 0;      // max |H - H(0)| / |H(0)|
    double slipTime = 0;            // s spent slipping
    double stopTime = NAN;          // s: from here on the centre's speed stays below kRestSpeed; NaN if it never rests
    double precessionRate = NAN;          // rad/s, measured over the run (core/physics/precession.h); NaN: no azimuth
    double precessionRateEstimate = NAN;  // rad/s, the gravity-torque estimate over the same samples
    // A goal run (the goal or the baseline controller holding a point), measured against the goal
    // in force at each sample; NaN where none applies.
    double goalErrorFinal = NAN;    // m, |p - goal| at the last sample that had a goal
    double timeToGoal = NAN;        // s: from here on within the tolerance; NaN if it does not stay
    double holdSpeedMax = NAN;      // m/s, the centre's largest speed from timeToGoal on
    double pathRmsError = NAN;      // m, RMS distance to the path's curve over the samples that follow a path
    double torquePeak = 0;          // N m, the largest case-frame motor torque component
    double offsetEstimate = NAN;    // kg m, |estimate of m2 R2 + m3 R3| at the end (a controller that makes one)
    double offsetMoment = NAN;      // kg m, |m2 R2 + m3 R3| of the parameters, beside the estimate
    double wallTime = 0;            // s the run took
};

constexpr double kRestSpeed = 1e-3;  // m/s: the centre is at rest below it (stop_time)

struct SweepColumn {
    const char* name;   // in sweep.csv's header, and the figure's file name
    const char* label;  // the figure's title and axis (translated there, context "SweepFigures"); "": its name
    double shownScale;  // from the file's SI value to the unit a person reads (the tilt in degrees)
    std::string (*cell)(const RunHeadline& h);  // the value as written; "" for none
};

std::span<const SweepColumn> sweepColumns();
const SweepColumn* findSweepColumn(const std::string& name);  // nullptr: not one of this program's

}  // namespace gyro
