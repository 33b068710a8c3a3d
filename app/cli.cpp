#include "cli.h"

#include <cmath>
#include <cstdlib>
#include <sstream>

namespace gyro::app {

namespace {

struct NumberRule {
    double min, max;
    bool minExclusive, maxExclusive;
    const char* allowed;
};

double parseNumberOption(const std::string& option, const std::string& text, const NumberRule& rule) {
    char* end = nullptr;
    const double x = text.empty() ? NAN : std::strtod(text.c_str(), &end);
    const bool isNumber = !text.empty() && end != nullptr && *end == '\0';
    const bool low = rule.minExclusive ? x <= rule.min : x < rule.min;
    const bool high = rule.maxExclusive ? x >= rule.max : x > rule.max;
    if (!isNumber || !std::isfinite(x) || low || high)
        throw InputError("option " + option + ": '" + text + "' is not allowed (allowed: " + rule.allowed + ")");
    return x;
}

std::string stepperList() {
    std::string s;
    for (const auto& [kind, name] : stepperNames()) s += std::string(s.empty() ? "" : ", ") + name;
    return s;
}

std::string presetList() {
    std::string s;
    for (const auto& p : presets()) s += (s.empty() ? "" : ", ") + p.name;
    return s;
}

}  // namespace

CommandLine parseCommandLine(const std::vector<std::string>& args) {
    CommandLine cl;
    for (std::size_t i = 0; i < args.size(); ++i) {
        std::string arg = args[i];
        std::string value;
        bool hasInlineValue = false;
        if (arg.rfind("--", 0) == 0) {
            const auto eq = arg.find('=');
            if (eq != std::string::npos) {
                value = arg.substr(eq + 1);
                arg = arg.substr(0, eq);
                hasInlineValue = true;
            }
        }
        const auto next = [&]() -> std::string {
            if (hasInlineValue) return value;
            if (i + 1 >= args.size()) throw InputError("option " + arg + " needs a value (see --help)");
            return args[++i];
        };
        if (arg == "--headless") cl.headless = true;
        else if (arg == "--help" || arg == "-h") cl.help = true;
        else if (arg == "--version") cl.version = true;
        else if (arg == "--list-params") cl.listParams = true;
        else if (arg == "--preset") cl.presetName = next();
        else if (arg == "--duration")
            cl.duration = parseNumberOption("--duration", next(), {0, 1e6, true, false, "a time in s, 0 < duration <= 1e6"});
        else if (arg == "--set") cl.assignments.push_back(next());
        else if (arg == "--stepper") {
            const std::string name = next();
            if (!parseStepper(name, cl.settings.integrator.stepper))
                throw InputError("option --stepper: '" + name + "' is not a stepper (allowed: " + stepperList() + ")");
        } else if (arg == "--rtol")
            cl.settings.integrator.rtol = parseNumberOption("--rtol", next(), {0, 1, true, true, "0 < rtol < 1"});
        else if (arg == "--atol")
            cl.settings.integrator.atol = parseNumberOption("--atol", next(), {0, 1, true, false, "0 < atol <= 1"});
        else if (arg == "--dt")
            cl.settings.integrator.dt = parseNumberOption("--dt", next(), {0, 1, true, false, "a step in s, 0 < dt <= 1"});
        else if (arg == "--sample-dt")
            cl.settings.sampleInterval =
                parseNumberOption("--sample-dt", next(), {1e-6, 100, false, false, "a time in s, 1e-6 <= sample-dt <= 100"});
        else if (arg == "--csv") cl.csvPath = next();
        else if (arg == "--run-for")
            cl.runFor = parseNumberOption("--run-for", next(), {0, 1e6, false, false, "a time in s, 0 <= run-for <= 1e6"});
        else if (arg == "--screenshot") cl.screenshotPath = next();
        else if (arg == "--summary") cl.summaryPath = next();
        else
            throw InputError("unknown option '" + args[i] + "' (see --help)");
    }
    cl.preset = findPreset(cl.presetName);
    if (cl.preset == nullptr)
        throw InputError("option --preset: '" + cl.presetName + "' is not a preset (allowed: " + presetList() + ")");
    cl.parameters = presetParameters(*cl.preset);
    for (const auto& a : cl.assignments) applyAssignment(cl.parameters, a);
    validate(cl.parameters);
    cl.runDuration = cl.duration.value_or(cl.preset->duration);
    return cl;
}

std::string helpText() {
    std::ostringstream o;
    o << "gyrosphere: real-time simulator of a spherical rolling robot driven by a gyro inside its shell\n\n"
         "usage:\n"
         "  gyrosphere [--preset NAME] [--set NAME=VALUE]... [--run-for S] [--screenshot FILE]\n"
         "  gyrosphere --headless [--preset NAME] [--duration S] [--set NAME=VALUE]...\n"
         "             [--stepper NAME] [--rtol X] [--atol X] [--dt S] [--sample-dt S]\n"
         "             [--csv FILE] [--summary FILE]\n"
         "  gyrosphere --list-params | --help | --version\n\n"
         "options:\n"
         "  --headless         run without a window and write the results\n"
         "  --preset NAME      " << presetList() << " (default case2)\n"
         "  --duration S       simulated time in s (default: the preset's: 10 s, 70 s for case3)\n"
         "  --set NAME=VALUE   change one parameter; vectors and diagonals as x,y,z; repeatable\n"
         "  --stepper NAME     " << stepperList() << " (default dopri5)\n"
         "  --rtol X, --atol X tolerances of the adaptive steppers (default 1e-10, 1e-12)\n"
         "  --dt S             rk4's fixed step; the adaptive steppers' first trial step (default 1e-3)\n"
         "  --sample-dt S      sample interval of the exports (default 0.01)\n"
         "  --csv FILE         one row per sample, SI units, vectors in inertial components\n"
         "  --summary FILE     JSON: parameters, stepper, counts, events, wall time, final state, drifts\n"
         "  --run-for S        window: run S simulated seconds at full speed, then pause\n"
         "  --screenshot FILE  window: after --run-for, save a PNG of the whole window and exit\n"
         "  --list-params      the parameter table (name, symbol, unit, default, range, when it applies)\n\n"
         "presets:\n";
    for (const auto& p : presets()) o << "  " << p.name << "  " << p.title << ": " << p.lookFor << "\n";
    o << "\nexit codes: 0 success; 2 bad input (the message names the option or parameter);\n"
         "            3 the run stopped early (lift-off, integrator failure): the data so far is written\n";
    return o.str();
}

std::string parameterListText() {
    std::ostringstream o;
    const Parameters d = Parameters::defaults();
    char line[512];
    std::snprintf(line, sizeof line, "%-18s %-12s %-10s %-22s %-8s %s\n", "name", "symbol", "unit", "default",
                  "applies", "allowed / description");
    o << line;
    for (const auto& spec : parameterTable()) {
        std::snprintf(line, sizeof line, "%-18s %-12s %-10s %-22s %-8s %s\n", spec.name, spec.symbol, spec.unit,
                      formatParameter(d, spec).c_str(), spec.applies == Applies::Live ? "live" : "reset",
                      allowedText(spec).c_str());
        o << line;
        o << std::string(73, ' ') << spec.description << "\n";
    }
    return o.str();
}

}  // namespace gyro::app
