// A sweep's plan: every combination of the swept values, numbered run-001, run-002, ... (the
// first axis varying slowest), each checked by the parameter table before anything runs. The
// plan lies in the sweep's folder as plan.json, so that shards, job lists and merges that work
// on the folder agree on what each run is.
#pragma once

#include "core/physics/parameters.h"
#include "core/physics/simulation.h"

#include <QByteArray>

#include <string>
#include <vector>

namespace gyro::app {

// Most runs one sweep may have (the product of its axes' value counts); counted before any run
// is planned, so that a sweep past it is refused at once.
constexpr long kMaxSweepRuns = 10000;

// One swept parameter and its values, in the given order.
struct SweepAxis {
    std::string name;
    std::vector<double> values;
};

struct SweepRun {
    std::string label;           // "K1=0.5 mu_i=0.05"
    Parameters parameters;       // the base set with this run's values
    std::vector<double> values;  // one per axis, in the axes' order
};

struct SweepPlan {
    std::string presetName;
    Parameters base;  // the preset (or --params) with every --set, before the swept values
    SimulationSettings settings;
    double duration = 0;  // s
    std::vector<SweepAxis> axes;
    std::vector<SweepRun> runs;
};

// The plan of every combination of the axes' values over a base run (the command line's --sweep,
// or a script's); throws InputError naming the first run the parameter table refuses (a
// combination may be unphysical where each value alone is allowed).
SweepPlan gridPlan(std::string presetName, const Parameters& base, const SimulationSettings& settings, double duration,
                   std::vector<SweepAxis> axes);

std::string runName(std::size_t index);  // "run-001" for index 0

// The session that replays run `index` (the run's session file holds the same run).
QByteArray runSessionJson(const SweepPlan& plan, std::size_t index);

// plan.json: the base run as a session, the axes and the numbered runs.
QByteArray planToJson(const SweepPlan& plan);
// Reads plan.json back, every value through the parameter table again; throws InputError
// naming `where` and the key that is wrong.
SweepPlan planFromJson(const QByteArray& bytes, const std::string& where);
// Whether plan.json's bytes describe this plan's runs (the program version that wrote it aside);
// cheaper than reading it back, for a slice of a sweep of thousands of runs.
bool planJsonIs(const QByteArray& bytes, const SweepPlan& plan);

// The runs of slice `shard` (1-based) of `shards`: run k (1-based) belongs to slice
// ((k - 1) mod shards) + 1, so that slices of a sweep whose runs grow longer along an axis
// take about equal time. Indices are 0-based.
std::vector<std::size_t> shardRuns(std::size_t runs, long shard, long shards);

}  // namespace gyro::app
