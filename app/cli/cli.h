// The command line of gyrosphere: parsing and checking, shared by the headless runner and the GUI.
#pragma once

#include "core/physics/parameters.h"
#include "core/files/presets.h"
#include "core/physics/session.h"
#include "core/physics/simulation.h"
#include "sweepplan.h"
#include "videooptions.h"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace gyro::app {

struct CommandLine {
    bool headless = false;
    bool help = false;
    bool version = false;
    bool listParams = false;
    std::string presetName = "case2";
    std::optional<double> duration;  // s; default: the preset's
    std::vector<std::string> assignments;
    SimulationSettings settings;
    std::string csvPath;
    std::string summaryPath;
    double runFor = 0;           // GUI: simulated seconds to run before --screenshot
    std::string screenshotPath;  // GUI: save a PNG of the whole window, then exit
    VideoOptions video;          // GUI: record --run-for S as a video, then exit
    std::string paramsPath;      // a parameter-set file instead of a preset
    std::string sessionPath;     // replay this session (headless) or open it (window)
    bool allowScript = false;    // headless: a session's controller script may run
    std::string scriptPath;      // --controller-script: a Python file that drives the motor
    std::string saveSessionPath; // headless: write the run's session (the script's source in it)
    std::string figuresDir;      // headless: PNG and SVG of the standard plots
    int figureWidth = 0, figureHeight = 0;  // pixels, --figure-size; 0: each figure's own size
    std::vector<std::string> sweepTexts;  // headless: NAME=A:B:N or NAME=V1,V2,...
    std::vector<std::string> sampleTexts; // headless: NAME=FROM:TO, NAME=sphere:FROM:TO, NAME=circle:FROM:TO
    long sampleRuns = 0;         // --runs: the seeded random plan's runs
    std::uint64_t seed = 1;      // --seed: its generator's seed
    int jobs = 0;                // sweep: parallel runs (0: one per core)
    std::string outDir;          // sweep: where run-NNN.csv, run-NNN.session.json and sweep.csv go
    bool resume = false;         // sweep: finish the interrupted sweep in outDir
    std::string emitJobsPath;    // sweep: write the plan and one command line a run, run nothing
    long shard = 0, shards = 0;  // sweep: run only slice `shard` (1-based) of `shards`; 0: every run
    std::string mergeDir;        // merge: the sweep folder whose run files make its sweep.csv
    // Every option given, as named in the option table, with its value ("" for a flag), in order.
    std::vector<std::pair<std::string, std::string>> options;

    // Filled by resolve() for a sweep: each axis's parameter and values, in the given order.
    std::vector<SweepAxis> sweep;
    std::vector<SampleSpec> samples;  // ... or what a seeded random plan draws
    bool sweeps() const { return !sweep.empty() || !samples.empty(); }
    std::optional<Session> session;  // read from sessionPath
    std::optional<control::ControllerScript> script;  // read from scriptPath
    std::shared_ptr<Preset> loadedSet;  // read from paramsPath
    bool runGiven = false;  // the command line chose the run (a preset, a file, a --set...)

    // Filled by resolve(): the preset's parameters with every --set applied and validated.
    Parameters parameters;
    const Preset* preset = nullptr;
    double runDuration = 0;
};

// Parses and checks everything (and reads --session and --params files); throws InputError
// naming the option or parameter (or the place in the file), the value and what is allowed.
CommandLine parseCommandLine(const std::vector<std::string>& args);

// The plan of the command line's sweep: gridPlan of its run and --sweep axes, or samplePlan of
// its --sample, --runs and --seed.
SweepPlan planOf(const CommandLine& cl);

std::string helpText();
std::string parameterListText();

}  // namespace gyro::app
