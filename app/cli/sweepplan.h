// A sweep's plan: every combination of the swept values, numbered run-001, run-002, ... (the
// first axis varying slowest), each checked by the parameter table before anything runs. The
// plan lies in the sweep's folder as plan.json, so that shards, job lists and merges that work
// on the folder agree on what each run is.
#pragma once

#include "core/physics/parameters.h"
#include "core/physics/simulation.h"

#include <QByteArray>
#include <QJsonObject>

#include <cstdint>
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

// One sampled parameter of a seeded random plan: a scalar uniform in [from, to]; a vector of
// uniformly random direction in space (Sphere) or in the floor's plane (Circle, its z kept) with
// a length uniform in [from, to].
struct SampleSpec {
    enum class Kind { Uniform, Sphere, Circle };
    std::string name;
    Kind kind = Kind::Uniform;
    double from = 0, to = 0;
};

struct SweepRun {
    std::string label;           // "K1=0.5 mu_i=0.05"
    Parameters parameters;       // the base set with this run's values
    std::vector<double> values;  // one per column of the plan, in its order
};

struct SweepPlan {
    std::string presetName;
    Parameters base;  // the preset (or --params) with every --set, before the swept values
    SimulationSettings settings;
    double duration = 0;  // s
    std::vector<SweepAxis> axes;       // a grid: its axes (every combination of their values)
    std::vector<SampleSpec> samples;   // a seeded random plan: what is drawn for each run
    std::uint64_t seed = 0;            // the random plan's seed
    std::vector<std::string> columns;  // sweep.csv's columns of the run's values: the axes, or each sampled component
    std::vector<SweepRun> runs;
};

// The plan of every combination of the axes' values over a base run (the command line's --sweep,
// or a script's); throws InputError naming the first run the parameter table refuses (a
// combination may be unphysical where each value alone is allowed).
SweepPlan gridPlan(std::string presetName, const Parameters& base, const SimulationSettings& settings, double duration,
                   std::vector<SweepAxis> axes);

// `count` runs of the base run, each with the samples drawn from a generator seeded with `seed`
// (the same seed gives the same plan on every machine: the draws are the program's own, not the
// standard library's distributions). A vector's sample makes three columns NAME_x, NAME_y, NAME_z.
// Throws InputError naming the first run the parameter table refuses.
SweepPlan samplePlan(std::string presetName, const Parameters& base, const SimulationSettings& settings, double duration,
                     std::vector<SampleSpec> samples, std::size_t count, std::uint64_t seed);

// The row named by a sweep's or sample's text; throws InputError naming `where`, with the likely
// name of a mistyped one.
const ParamSpec& parameterNamed(const std::string& where, const std::string& name);

// "mu=0.3:0.8" (uniform), "R2=sphere:0:0.007" (a direction in space, a length uniform in [0, 7 mm]),
// "goal=circle:0.5:1.5" (a direction in the floor's plane); throws InputError naming the option,
// the text and what is allowed.
SampleSpec parseSample(const std::string& text);

std::string runName(std::size_t index);  // "run-001" for index 0
// A session's object without the version of the program that wrote it: what two sessions of one
// run share whichever program wrote them.
QJsonObject withoutProgram(QJsonObject o);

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
