#include "runsettings.h"

#include <cctype>
#include <cmath>
#include <string>

namespace gyro {

namespace {

const SimulationSettings kDefaults{};

// name, option, unit, default, min, max, minExclusive, maxExclusive, description. The defaults are
// SimulationSettings{}'s, the one place they are set. The ranges are what the steppers integrate in
// bounded time (measured; docs/reference/parameter-table.md prints this table).
const std::vector<RunSettingSpec> kRunTable = {
    {"stepper", "--stepper", "", stepperName(kDefaults.integrator.stepper), 0, 0, false, false,
     "odeint stepper: dopri5, rkck54, rkf78 and bulirsch_stoer adapt their step to rtol and atol; rk4 takes the "
     "fixed step dt"},
    {"rtol", "--rtol", "", formatNumber(kDefaults.integrator.rtol), 1e-14, 1e-3, false, false,
     "relative tolerance of the adaptive steppers; above 1e-3 case1's tilt comes out wrong by a factor of 3, "
     "below 1e-14 the results no longer change while the cost grows (case3: 0.08 s of wall time at 1e-10, 0.5 s at 1e-14)"},
    {"atol", "--atol", "", formatNumber(kDefaults.integrator.atol), 1e-16, 1e-3, false, false,
     "absolute tolerance of the adaptive steppers (same bounds, one hundredth below rtol's)"},
    {"dt", "--dt", "s", formatNumber(kDefaults.integrator.dt), 1e-4, 0.02, false, false,
     "rk4's fixed step; the adaptive steppers' first trial step. Above 0.02 s rk4 loses the nutation at the "
     "default rotor rate; its period is about 25/theta_dot0 s, so take dt below a tenth of it"},
    {"sample_dt", "--sample-dt", "s", formatNumber(kDefaults.sampleInterval), 1e-4, 100, false, false,
     "interval of the samples the exports and plots get, at exact multiples of it"},
    {"duration", "--duration", "s", "preset's", 0, 1e6, false, false,
     "simulated time a headless run covers (default: the preset's: 10 s, 70 s for case3); case3 takes about "
     "0.12 s of wall time per 100 s simulated at the default tolerances"},
};

std::string rangeText(const RunSettingSpec& spec) {
    return std::string(spec.minExclusive ? "(" : "[") + formatNumber(spec.min) + ", " + formatNumber(spec.max) +
           (spec.maxExclusive ? ")" : "]");
}

std::string stepperList() {
    std::string s;
    for (const auto& [kind, name] : stepperNames()) s += std::string(s.empty() ? "" : ", ") + name;
    return s;
}

}  // namespace

const std::vector<RunSettingSpec>& runSettingTable() { return kRunTable; }

const RunSettingSpec* findRunSetting(const std::string& name) {
    for (const auto& spec : kRunTable)
        if (name == spec.name) return &spec;
    throw std::logic_error("no run setting named " + name);
}

std::string allowedText(const RunSettingSpec& spec) {
    if (std::string(spec.name) == "stepper") return stepperList();
    return std::string(*spec.unit ? "a time in s in " : "a number in ") + rangeText(spec);
}

void checkRunSetting(const RunSettingSpec& spec, double value) {
    const bool low = spec.minExclusive ? value <= spec.min : value < spec.min;
    const bool high = spec.maxExclusive ? value >= spec.max : value > spec.max;
    if (!std::isfinite(value) || low || high)
        throw InputError(std::string(spec.name) + " = " + formatNumber(value) + " is out of range (allowed: " +
                         allowedText(spec) + ")");
}

double parseRunSetting(const RunSettingSpec& spec, const std::string& text) {
    double x = 0;
    const NumberText read = parseDecimal(text, x);
    if (read != NumberText::Number)
        throw InputError(std::string(spec.name) + ": " + numberTextProblem(text, read) + " (allowed: " +
                         allowedText(spec) + ")");
    checkRunSetting(spec, x);
    return x;
}

StepperKind parseStepperSetting(const std::string& text) {
    StepperKind kind;
    if (!parseStepper(text, kind))
        throw InputError("stepper '" + text + "' is not known (allowed: " + stepperList() + ")");
    return kind;
}

void validate(const IntegratorSettings& s) {
    checkRunSetting(*findRunSetting("rtol"), s.rtol);
    checkRunSetting(*findRunSetting("atol"), s.atol);
    checkRunSetting(*findRunSetting("dt"), s.dt);
}

void validate(const SimulationSettings& s, double duration) {
    validate(s.integrator);
    checkRunSetting(*findRunSetting("sample_dt"), s.sampleInterval);
    checkRunSetting(*findRunSetting("duration"), duration);
    if (duration / s.sampleInterval > kMaxSamplesPerRun)
        throw InputError("sample_dt = " + formatNumber(s.sampleInterval) + " over duration = " +
                         formatNumber(duration) + " s makes " + formatNumber(std::floor(duration / s.sampleInterval)) +
                         " samples; a run holds at most " + formatNumber(kMaxSamplesPerRun) +
                         " (take a larger sample_dt or a shorter duration)");
}

bool parsePictureSize(const std::string& text, int& width, int& height, std::string* error) {
    const std::string allowed = "allowed: WIDTHxHEIGHT in pixels, each from " + std::to_string(kMinPictureSide) + " to " +
                                std::to_string(kMaxPictureSide) + ", e.g. 1200x800";
    // One to six digits, x or X, one to six digits; spaces around each part.
    std::size_t i = 0;
    const auto spaces = [&] {
        while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
    };
    const auto number = [&](int& v) {
        const std::size_t start = i;
        while (i < text.size() && std::isdigit(static_cast<unsigned char>(text[i])) && i - start < 7) ++i;
        if (i == start || i - start > 6) return false;
        v = std::stoi(text.substr(start, i - start));
        return true;
    };
    int w = 0, h = 0;
    spaces();
    bool ok = number(w);
    spaces();
    ok = ok && i < text.size() && (text[i] == 'x' || text[i] == 'X');
    ++i;
    spaces();
    ok = ok && number(h);
    spaces();
    if (!ok || i != text.size()) {
        if (error) *error = "'" + text + "' is not a picture size (" + allowed + ")";
        return false;
    }
    if (w < kMinPictureSide || w > kMaxPictureSide || h < kMinPictureSide || h > kMaxPictureSide) {
        if (error) *error = "'" + text + "' is out of range (" + allowed + ")";
        return false;
    }
    width = w;
    height = h;
    return true;
}

}  // namespace gyro
