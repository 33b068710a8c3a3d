// The summary of one run as the headless --summary writes it (JSON), read off the run's end and
// its meter: the command line and the Python module give the same document.
#pragma once

#include "headless.h"
#include "runstats.h"

#include <QJsonObject>

namespace gyro::app {

// How a run ended, as its summaries tell it.
struct RunEnd {
    RunStatus status = RunStatus::Finished;
    bool early = false;   // lift-off or an integrator failure
    double endTime = 0;   // s
    Sample final;         // the state at endTime
    double wall = 0;      // s
};

// The end of a run meant to cover `duration` s that took `wall` s. A replay ends on the step that
// crosses the session's duration (the window's own steps); the run it records ends at the
// duration, where its last sample is. sim is not const: the final state is its dense output.
RunEnd runEndOf(Simulation& sim, double duration, double wall);

// The --summary document: the run's description, the integrator, how it ended, its events up
// to the end, the final state and the meter's statistics.
QJsonObject summaryJson(const RunDescription& d, const Simulation& sim, const RunStatistics& st, const RunEnd& end);

}  // namespace gyro::app
