// Batch sweeps: every combination of the swept values, run in parallel on all cores; for each
// run its CSV, a session file that replays it and its row of headline results, and sweep.csv
// of all rows. A sweep may run as slices (--shard) in several processes on several machines.
#pragma once

#include "cli.h"
#include "sweepplan.h"
#include "core/files/fileio.h"

#include <iosfwd>
#include <string>
#include <vector>

namespace gyro::app {

// sweep.csv's header line: the run, the swept (or drawn) values' columns, then the headline results.
std::string sweepTableHeader(const std::vector<std::string>& columns);  // core/files/sweeptable.h's columns

int runSweep(const CommandLine& cl, std::ostream& out, std::ostream& err);

struct SweepOptions {
    std::string outDir;
    int jobs = 0;         // parallel runs (0: one per core)
    bool resume = false;  // keep this sweep's finished runs in outDir
    long shard = 0, shards = 0;  // only slice `shard` of `shards` (1-based); 0: every run
    std::string figuresDir;      // empty: no figures
};

// Runs the plan's runs (or a slice of them) into options.outDir; see docs/user/sweeps.md.
int runPlan(const SweepPlan& plan, const SweepOptions& options, std::ostream& out, std::ostream& err);
// Whether the last runPlan was stopped by SIGINT or SIGTERM (it kept its finished runs).
bool sweepInterrupted();

// The sweep figures of sweep.csv's text (see ui/plots/sweepfigures.h); every failure named.
std::vector<WriteError> drawSweepFigures(const std::string& table, const SweepPlan& plan, const std::string& dir);

}  // namespace gyro::app
