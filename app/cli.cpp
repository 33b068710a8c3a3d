#include "cli.h"

#include "core/sessionfile.h"

#include <algorithm>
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

// "K1=0.5:2.0:7" (7 values from 0.5 to 2.0) or "mu_i=0.05,0.2".
CommandLine::SweepAxis parseSweep(const std::string& text) {
    const auto eq = text.find('=');
    const std::string name = text.substr(0, eq);
    const std::string where = "option --sweep '" + text + "'";
    if (eq == std::string::npos || name.empty())
        throw InputError(where + ": expected NAME=FROM:TO:COUNT or NAME=V1,V2,...");
    const ParamSpec* spec = findParameter(name);
    if (spec == nullptr) {
        std::string msg = where + ": unknown parameter '" + name + "'";
        if (const auto s = suggestParameter(name)) msg += " (did you mean " + *s + "?)";
        throw InputError(msg);
    }
    if (spec->kind != ParamKind::Scalar)
        throw InputError(where + ": " + name + " is not a single number; a sweep varies one scalar parameter");
    const std::string rest = text.substr(eq + 1);
    CommandLine::SweepAxis axis{name, {}};
    const auto number = [&](const std::string& t) {
        Parameters scratch = Parameters::defaults();
        try {
            setParameter(scratch, name, t);
        } catch (const InputError& e) {
            throw InputError(where + ": " + e.what());
        }
        return std::strtod(t.c_str(), nullptr);
    };
    if (rest.find(':') != std::string::npos) {
        std::vector<std::string> parts;
        std::stringstream ss(rest);
        for (std::string part; std::getline(ss, part, ':');) parts.push_back(part);
        if (parts.size() != 3) throw InputError(where + ": a range is FROM:TO:COUNT");
        const double from = number(parts[0]), to = number(parts[1]);
        char* end = nullptr;
        const long count = std::strtol(parts[2].c_str(), &end, 10);
        if (end == parts[2].c_str() || *end != '\0' || count < 1 || count > 1000)
            throw InputError(where + ": the count '" + parts[2] + "' is not allowed (a whole number from 1 to 1000)");
        for (long k = 0; k < count; ++k)
            axis.values.push_back(count == 1 ? from : from + (to - from) * static_cast<double>(k) / static_cast<double>(count - 1));
    } else {
        std::stringstream ss(rest);
        for (std::string part; std::getline(ss, part, ',');) axis.values.push_back(number(part));
        if (axis.values.empty()) throw InputError(where + ": no values");
    }
    return axis;
}

}  // namespace

CommandLine parseCommandLine(const std::vector<std::string>& args) {
    CommandLine cl;
    std::vector<std::string> setsRun;  // options a session fixes itself, as given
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
        static const char* const fixedBySession[] = {"--preset", "--params", "--set",   "--duration", "--stepper",
                                                     "--rtol",   "--atol",   "--dt",    "--sample-dt", "--sweep"};
        for (const char* o : fixedBySession)
            if (arg == o) setsRun.push_back(arg);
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
        else if (arg == "--params") cl.paramsPath = next();
        else if (arg == "--session") cl.sessionPath = next();
        else if (arg == "--figures") cl.figuresDir = next();
        else if (arg == "--sweep") cl.sweepTexts.push_back(next());
        else if (arg == "--jobs")
            cl.jobs = static_cast<int>(parseNumberOption("--jobs", next(), {1, 256, false, false, "a whole number of parallel runs, 1 to 256"}));
        else if (arg == "--out-dir") cl.outDir = next();
        else if (arg == "--resume") cl.resume = true;
        else
            throw InputError("unknown option '" + args[i] + "' (see --help)");
    }
    cl.runGiven = !setsRun.empty() || !cl.sessionPath.empty();
    if (!cl.sessionPath.empty()) {
        if (!setsRun.empty())
            throw InputError("option --session: the session fixes the preset, parameters, integrator and duration, so " +
                             setsRun.front() + " cannot be given with it");
        const QString path = QString::fromStdString(cl.sessionPath);
        try {
            cl.session = sessionFromJson(readFile(path));
        } catch (const InputError& e) {
            throw InputError("option --session: " + cl.sessionPath + ": " + e.what());
        } catch (const IoError& e) {
            throw IoError(std::string("option --session: ") + e.what());
        }
        cl.presetName = cl.session->presetName;
        cl.parameters = cl.session->start;
        cl.settings = cl.session->settings;
        cl.runDuration = cl.session->duration;
        // The preset only names the run; a session from a user's own set still replays.
        cl.preset = findPreset(cl.presetName);
        if (cl.preset == nullptr) {
            cl.loadedSet = std::make_shared<Preset>(Preset{cl.presetName, cl.presetName, "", cl.runDuration, {}});
            cl.preset = cl.loadedSet.get();
        }
        return cl;
    }
    if (!cl.paramsPath.empty()) {
        if (std::find(setsRun.begin(), setsRun.end(), "--preset") != setsRun.end())
            throw InputError("option --params: give a preset or a parameter-set file, not both (--preset was given too)");
        try {
            cl.loadedSet = std::make_shared<Preset>(parameterSetFromJson(readFile(QString::fromStdString(cl.paramsPath))));
        } catch (const InputError& e) {
            throw InputError("option --params: " + cl.paramsPath + ": " + e.what());
        } catch (const IoError& e) {
            throw IoError(std::string("option --params: ") + e.what());
        }
        cl.preset = cl.loadedSet.get();
        cl.presetName = cl.preset->name;
    } else {
        cl.preset = findPreset(cl.presetName);
        if (cl.preset == nullptr)
            throw InputError("option --preset: '" + cl.presetName + "' is not a preset (allowed: " + presetList() + ")");
    }
    cl.parameters = presetParameters(*cl.preset);
    for (const auto& a : cl.assignments) applyAssignment(cl.parameters, a);
    validate(cl.parameters);
    cl.runDuration = cl.duration.value_or(cl.preset->duration);
    for (const auto& text : cl.sweepTexts) {
        cl.sweep.push_back(parseSweep(text));
        for (const auto& other : cl.sweep)
            if (&other != &cl.sweep.back() && other.name == cl.sweep.back().name)
                throw InputError("option --sweep '" + text + "': " + other.name + " is swept twice");
    }
    if (!cl.sweep.empty() && cl.outDir.empty()) throw InputError("option --sweep needs --out-dir DIR for the runs' files");
    if (cl.sweep.empty() && (!cl.outDir.empty() || cl.jobs != 0))
        throw InputError(std::string("option ") + (cl.outDir.empty() ? "--jobs" : "--out-dir") + " belongs to a sweep: add --sweep");
    if (cl.sweep.empty() && cl.resume) throw InputError("option --resume belongs to a sweep: add --sweep and --out-dir");
    if ((!cl.sweep.empty() || !cl.figuresDir.empty()) && !cl.headless)
        throw InputError(std::string("option ") + (cl.sweep.empty() ? "--figures" : "--sweep") + " needs --headless");
    return cl;
}

std::string helpText() {
    std::ostringstream o;
    o << "gyrosphere: real-time simulator of a spherical rolling robot driven by a gyro inside its shell\n\n"
         "usage:\n"
         "  gyrosphere [--preset NAME] [--set NAME=VALUE]... [--run-for S] [--screenshot FILE]\n"
         "  gyrosphere --headless [--preset NAME] [--duration S] [--set NAME=VALUE]...\n"
         "             [--stepper NAME] [--rtol X] [--atol X] [--dt S] [--sample-dt S]\n"
         "             [--csv FILE] [--summary FILE] [--figures DIR] [--params FILE]\n"
         "  gyrosphere --headless --session FILE [--csv FILE] [--summary FILE] [--figures DIR]\n"
         "  gyrosphere --headless [--preset NAME] --sweep NAME=FROM:TO:COUNT|NAME=V1,V2,...\n"
         "             [--sweep ...]... [--jobs N] --out-dir DIR [--resume]\n"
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
         "  --params FILE      start from a parameter-set file (JSON) instead of a preset\n"
         "  --session FILE     replay a saved session exactly (headless), or open it (window)\n"
         "  --figures DIR      PNG and SVG of the standard plots of the run\n"
         "  --sweep SPEC       run every combination of the swept values (one scalar parameter\n"
         "                     a --sweep); each run's CSV and session, and sweep.csv, go to --out-dir\n"
         "  --jobs N           parallel runs of a sweep (default: one per core)\n"
         "  --out-dir DIR      the folder of a sweep's files (made if missing; one holding another\n"
         "                     sweep's files is refused)\n"
         "  --resume           finish the interrupted sweep in --out-dir: runs already written are kept\n"
         "  --list-params      the parameter table (name, symbol, unit, default, range, when it applies)\n\n"
         "presets:\n";
    for (const auto& p : presets()) o << "  " << p.name << "  " << p.title << ": " << p.lookFor << "\n";
    o << "\nfiles: FILE - is standard input (--session, --params) or standard output (--csv, --summary);\n"
         "       files read are regular files of at most 8 MiB\n"
         "\nexit codes: 0 success; 2 bad input (the message names the option or parameter);\n"
         "            3 the run stopped early (lift-off, integrator failure): the data so far is written;\n"
         "            4 the machine failed: a file could not be written or read (disk full, I/O error)\n";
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
