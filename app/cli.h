// The command line of gyrosphere: parsing and checking, shared by the headless runner and the GUI.
#pragma once

#include "core/parameters.h"
#include "core/presets.h"
#include "core/simulation.h"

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

    // Filled by resolve(): the preset's parameters with every --set applied and validated.
    Parameters parameters;
    const Preset* preset = nullptr;
    double runDuration = 0;
};

// Parses and checks everything; throws InputError naming the option or parameter, the value
// and what is allowed.
CommandLine parseCommandLine(const std::vector<std::string>& args);

std::string helpText();
std::string parameterListText();

}  // namespace gyro::app
