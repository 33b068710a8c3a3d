// The table of run settings: the integrator (stepper, rtol, atol, dt), the sample interval and
// the duration. Like the parameter table (parameters.h), one row per setting with its unit,
// default, allowed range and description, and one validator behind every path that carries a
// setting: the command line (--stepper, --rtol, ...), session files and parameter sets, the
// window's integrator panel, and --list-params.
#pragma once

#include "parameters.h"
#include "simulation.h"

#include <string>
#include <vector>

namespace gyro {

struct RunSettingSpec {
    const char* name;          // as in files and messages: "rtol", "sample_dt"
    const char* option;        // on the command line: "--rtol"
    const char* unit;          // SI unit ("" for none)
    std::string defaultValue;  // text, as the user would give it: SimulationSettings{}'s, or "preset's"
    double min;                // allowed range (a number row; the stepper row has none)
    double max;
    bool minExclusive;
    bool maxExclusive;
    const char* description;
};

const std::vector<RunSettingSpec>& runSettingTable();
const RunSettingSpec* findRunSetting(const std::string& name);  // "rtol", ...; throws if unknown

// What a row allows, in words ("a number in [1e-14, 0.01]", "dopri5, rkck54, ...").
std::string allowedText(const RunSettingSpec& spec);

// Reads a number row from text (strict decimal) and checks its range; throws InputError
// "dt = 5 is out of range (allowed: ...)": the same words on every path.
double parseRunSetting(const RunSettingSpec& spec, const std::string& text);
// The same check for a value that is already a number (a file's, the window's).
void checkRunSetting(const RunSettingSpec& spec, double value);
// Reads a stepper's name; throws InputError naming the allowed ones.
StepperKind parseStepperSetting(const std::string& text);

// Checks every integrator row; throws InputError naming the row.
void validate(const IntegratorSettings& settings);
// Checks every row and the rule across them for a run of the given duration: the number of
// samples stays within what a run can hold and write.
void validate(const SimulationSettings& settings, double duration);

// Most samples one run may produce (duration / sample_dt): measured, 1e6 samples of case2 take
// 36 s and 690 MB of CSV, so this is about 6 minutes and 7 GB.
constexpr double kMaxSamplesPerRun = 1e7;

// The size of an exported picture (--figure-size, a plot's picture at a chosen size), pixels a side.
constexpr int kMinPictureSide = 100, kMaxPictureSide = 8000;
// "WxH" (e.g. 1200x800) into width and height; false with what is wrong and what is allowed.
bool parsePictureSize(const std::string& text, int& width, int& height, std::string* error);

}  // namespace gyro
