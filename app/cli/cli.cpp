#include "cli.h"

#include "core/physics/runsettings.h"
#include "core/files/sessionfile.h"
#include "core/files/scriptfile.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace gyro::app {

namespace {

// A whole number in [min, max], written in decimal digits only ("1.5", "0x10", "+2" are refused).
long parseCount(const std::string& where, const std::string& text, long min, long max, const char* allowed) {
    const bool digits = !text.empty() && text.size() <= 9 &&
                        std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; });
    const long n = digits ? std::stol(text) : -1;
    if (!digits || n < min || n > max) throw InputError(where + " '" + text + "' is not allowed (allowed: " + allowed + ")");
    return n;
}

double parseTimeOption(const std::string& option, const std::string& text, double max) {
    double x = 0;
    const NumberText read = parseDecimal(text, x);
    if (read != NumberText::Number || x < 0 || x > max)
        throw InputError("option " + option + ": '" + text + "' is not allowed (allowed: a time in s in [0, " +
                         formatNumber(max) + "])");
    return x;
}

std::string presetList() {
    std::string s;
    for (const auto& p : presets()) s += (s.empty() ? "" : ", ") + p.name;
    return s;
}

// "K1=0.5:2.0:7" (7 values from 0.5 to 2.0) or "mu_i=0.05,0.2".
SweepAxis parseSweep(const std::string& text) {
    const auto eq = text.find('=');
    const std::string name = text.substr(0, eq);
    const std::string where = "option --sweep '" + text + "'";
    if (eq == std::string::npos || name.empty())
        throw InputError(where + ": expected NAME=FROM:TO:COUNT or NAME=V1,V2,...");
    const ParamSpec* spec = &parameterNamed(where, name);
    if (spec->kind == ParamKind::List)
        throw InputError(where + ": " + name + " is a list of points, not a number; a sweep varies one scalar parameter");
    if (spec->kind != ParamKind::Scalar)
        throw InputError(where + ": " + name + " is not a single number; a sweep varies one scalar parameter");
    const std::string rest = text.substr(eq + 1);
    SweepAxis axis{name, {}};
    const auto number = [&](const std::string& t) {
        Parameters scratch = Parameters::defaults();
        try {
            setParameter(scratch, name, t);
        } catch (const InputError& e) {
            throw InputError(where + ": " + e.what());
        }
        return std::visit(
            [&](auto member) -> double {
                if constexpr (std::is_same_v<std::remove_cvref_t<decltype(scratch.*member)>, double>) return scratch.*member;
                return 0;
            },
            spec->field);
    };
    if (rest.find(':') != std::string::npos) {
        std::vector<std::string> parts;
        std::stringstream ss(rest);
        for (std::string part; std::getline(ss, part, ':');) parts.push_back(part);
        if (parts.size() != 3) throw InputError(where + ": a range is FROM:TO:COUNT");
        const double from = number(parts[0]), to = number(parts[1]);
        const long count = parseCount(where + ": the count", parts[2], 1, kMaxSweepRuns, "a whole number from 1 to 10000");
        for (long k = 0; k < count; ++k)
            axis.values.push_back(count == 1 ? from : from + (to - from) * static_cast<double>(k) / static_cast<double>(count - 1));
    } else {
        std::stringstream ss(rest);
        for (std::string part; std::getline(ss, part, ',');) {
            axis.values.push_back(number(part));
            if (axis.values.size() > static_cast<std::size_t>(kMaxSweepRuns))
                throw InputError(where + ": more than " + std::to_string(kMaxSweepRuns) + " values");
        }
        if (axis.values.empty()) throw InputError(where + ": no values");
    }
    return axis;
}

// What the program does with the options given; every option applies to some of these.
enum Mode : unsigned { Window = 1, Run = 2, Replay = 4, Sweep = 8, Info = 16, Merge = 32 };

const char* modeName(unsigned mode) {
    switch (mode) {
    case Window: return "the window";
    case Run: return "a headless run";
    case Replay: return "a headless replay of a session (--session)";
    case Sweep: return "a sweep (--sweep)";
    case Merge: return "a merge of a sweep's runs (--merge)";
    default: return "--list-params and --version";
    }
}

// What an option does with its value ("" for a flag); `option` as named in the table.
using OptionAction = void (*)(CommandLine& cl, const std::string& option, const std::string& value);

// A run setting's option: its value held to the run-settings table.
double runSettingOption(const std::string& option, const char* setting, const std::string& text) {
    try {
        return parseRunSetting(*findRunSetting(setting), text);
    } catch (const InputError& e) {
        throw InputError("option " + option + ": " + e.what());
    }
}

void parseShard(CommandLine& cl, const std::string& text) {
    const std::string where = "option --shard '" + text + "'";
    const auto slash = text.find('/');
    if (slash == std::string::npos) throw InputError(where + ": expected K/N, slice K of N (1 <= K <= N), for example 2/3");
    cl.shards = parseCount(where + ": N", text.substr(slash + 1), 1, kMaxSweepRuns,
                           "a whole number of slices from 1 to the sweep's number of runs");
    const std::string allowed = "a whole number from 1 to N = " + std::to_string(cl.shards);
    cl.shard = parseCount(where + ": K", text.substr(0, slash), 1, cl.shards, allowed.c_str());
}

std::uint64_t parseSeed(const std::string& text) {
    const bool digits = !text.empty() && text.size() <= 18 &&
                        std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; });
    if (!digits) throw InputError("option --seed '" + text + "' is not allowed (allowed: a whole number of up to 18 digits)");
    return std::stoull(text);
}

// Every option: the modes it applies to, whether it takes a value, whether it chooses the run
// (a session fixes those; a merge takes them only with the sweep they describe), what it does.
struct OptionRule {
    const char* name;
    unsigned modes;
    bool takesValue;
    bool choosesRun;
    OptionAction apply;
};

#define GYRO_OPTION(body) [](CommandLine & cl, const std::string& option, const std::string& value) { \
    (void)cl, (void)option, (void)value;                                                             \
    body;                                                                                              \
}
const OptionRule kOptions[] = {
    {"--headless", Run | Replay | Sweep | Merge | Info, false, false, GYRO_OPTION(cl.headless = true)},
    {"--help", Window | Run | Replay | Sweep | Merge | Info, false, false, GYRO_OPTION(cl.help = true)},
    {"--version", Info, false, false, GYRO_OPTION(cl.version = true)},
    {"--list-params", Info, false, false, GYRO_OPTION(cl.listParams = true)},
    {"--preset", Window | Run | Sweep | Merge, true, true, GYRO_OPTION(cl.presetName = value)},
    {"--params", Window | Run | Sweep | Merge, true, true, GYRO_OPTION(cl.paramsPath = value)},
    {"--set", Window | Run | Sweep | Merge, true, true, GYRO_OPTION(cl.assignments.push_back(value))},
    {"--duration", Run | Sweep | Merge, true, true, GYRO_OPTION(cl.duration = runSettingOption(option, "duration", value))},
    {"--stepper", Window | Run | Sweep | Merge, true, true, GYRO_OPTION(try {
         cl.settings.integrator.stepper = parseStepperSetting(value);
     } catch (const InputError& e) { throw InputError("option --stepper: " + std::string(e.what())); })},
    {"--rtol", Window | Run | Sweep | Merge, true, true, GYRO_OPTION(cl.settings.integrator.rtol = runSettingOption(option, "rtol", value))},
    {"--atol", Window | Run | Sweep | Merge, true, true, GYRO_OPTION(cl.settings.integrator.atol = runSettingOption(option, "atol", value))},
    {"--dt", Window | Run | Sweep | Merge, true, true, GYRO_OPTION(cl.settings.integrator.dt = runSettingOption(option, "dt", value))},
    {"--sample-dt", Window | Run | Sweep | Merge, true, true,
     GYRO_OPTION(cl.settings.sampleInterval = runSettingOption(option, "sample_dt", value))},
    {"--csv", Run | Replay, true, false, GYRO_OPTION(cl.csvPath = value)},
    {"--summary", Run | Replay, true, false, GYRO_OPTION(cl.summaryPath = value)},
    {"--figures", Run | Replay | Sweep | Merge, true, false, GYRO_OPTION(cl.figuresDir = value)},
    // WxH pixels, each side in [kMinPictureSide, kMaxPictureSide] (core/physics/runsettings.h)
    {"--figure-size", Run | Replay, true, false, GYRO_OPTION(std::string error;
     if (!parsePictureSize(value, cl.figureWidth, cl.figureHeight, &error)) throw InputError("option --figure-size: " + error))},
    {"--run-for", Window, true, false, GYRO_OPTION(cl.runFor = parseTimeOption("--run-for", value, 1e6))},
    {"--screenshot", Window, true, false, GYRO_OPTION(cl.screenshotPath = value)},
    {"--video", Window, true, false, GYRO_OPTION(parseVideoOption(option, value, cl.video))},
    {"--video-fps", Window, true, false, GYRO_OPTION(parseVideoOption(option, value, cl.video))},
    {"--video-speed", Window, true, false, GYRO_OPTION(parseVideoOption(option, value, cl.video))},
    {"--video-size", Window, true, false, GYRO_OPTION(parseVideoOption(option, value, cl.video))},
    {"--video-view", Window, true, false, GYRO_OPTION(parseVideoOption(option, value, cl.video))},
    {"--session", Window | Replay, true, true, GYRO_OPTION(cl.sessionPath = value)},
    {"--allow-script", Replay, false, false, GYRO_OPTION(cl.allowScript = true)},
    {"--controller-script", Window | Run, true, true, GYRO_OPTION(cl.scriptPath = value)},
    {"--save-session", Run | Replay, true, false, GYRO_OPTION(cl.saveSessionPath = value)},
    {"--sweep", Sweep | Merge, true, false, GYRO_OPTION(cl.sweepTexts.push_back(value))},
    {"--sample", Sweep | Merge, true, false, GYRO_OPTION(cl.sampleTexts.push_back(value))},
    {"--runs", Sweep | Merge, true, false,
     GYRO_OPTION(cl.sampleRuns = parseCount("option --runs:", value, 1, kMaxSweepRuns,
                                            "a whole number of runs from 1 to the most a sweep may have, 10000"))},
    {"--seed", Sweep | Merge, true, false, GYRO_OPTION(cl.seed = parseSeed(value))},
    {"--jobs", Sweep | Merge, true, false,
     GYRO_OPTION(cl.jobs = static_cast<int>(parseCount("option --jobs:", value, 1, 256, "a whole number of parallel runs, 1 to 256")))},
    {"--out-dir", Sweep, true, false, GYRO_OPTION(cl.outDir = value)},
    {"--resume", Sweep | Merge, false, false, GYRO_OPTION(cl.resume = true)},
    {"--emit-jobs", Sweep, true, false, GYRO_OPTION(cl.emitJobsPath = value)},
    {"--shard", Sweep, true, false, GYRO_OPTION(parseShard(cl, value))},
    {"--merge", Merge, true, false, GYRO_OPTION(cl.mergeDir = value)},
};
#undef GYRO_OPTION

const OptionRule* findOption(const std::string& name) {
    for (const auto& o : kOptions)
        if (name == o.name || (name == "-h" && std::string(o.name) == "--help")) return &o;
    return nullptr;
}

// Why an option does not apply in a mode, where a plain "does not apply" would leave the user guessing.
std::string hint(const std::string& option, unsigned mode) {
    if (mode == Merge && option == "--out-dir") return "--merge DIR names the sweep's folder";
    if (mode == Merge && (option == "--emit-jobs" || option == "--shard"))
        return "a merge gathers the runs that a sweep's shards or job list made; run those without --merge";
    if (option == "--allow-script") return "it lets a session's controller script run: give it with --headless --session FILE";
    if (option == "--runs" || option == "--seed") return "it belongs to a seeded random plan: add --sample NAME=FROM:TO";
    if (option == "--jobs" || option == "--out-dir" || option == "--resume" || option == "--emit-jobs" ||
        option == "--shard")
        return "it belongs to a sweep: add --sweep NAME=...";
    if ((option == "--run-for" || option == "--screenshot" || isVideoOption(option)) && (mode == Sweep || mode == Merge))
        return "it belongs to the window, and a sweep or a merge runs without one";
    if (option == "--run-for" || option == "--screenshot" || isVideoOption(option))
        return "it belongs to the window: leave out --headless (a headless run's length is --duration)";
    if (option == "--duration" && mode == Window) return "the window runs until paused: --run-for S runs it S seconds";
    if ((option == "--csv" || option == "--summary" || option == "--figures") && mode == Window)
        return "it belongs to --headless runs; the window exports from its File menu";
    if ((option == "--csv" || option == "--summary") && (mode == Sweep || mode == Merge))
        return "a sweep writes each run's CSV and session, and sweep.csv, into --out-dir";
    if (mode == Replay) return "the session fixes the preset, parameters, integrator and duration";
    if (mode == Info) return "it takes no other option";
    return "";
}

// Refuses every option given that does not apply to the mode, naming them all.
void checkOptionsApply(const std::vector<std::string>& given, unsigned mode) {
    std::vector<std::string> misplaced;
    for (const auto& option : given)
        if (!(findOption(option)->modes & mode) &&
            std::find(misplaced.begin(), misplaced.end(), option) == misplaced.end())
            misplaced.push_back(option);
    if (misplaced.empty()) return;
    std::string names, takes;
    for (const auto& o : misplaced) names += (names.empty() ? "" : ", ") + o;
    for (const auto& o : kOptions)
        if ((o.modes & mode) && std::string(o.name) != "--help" && std::string(o.name) != "--headless")
            takes += std::string(takes.empty() ? "" : ", ") + o.name;
    const std::string why = hint(misplaced.front(), mode);
    throw InputError((misplaced.size() == 1 ? "option " + names + " does not" : "options " + names + " do not") +
                     " apply to " + modeName(mode) + (why.empty() ? "" : ": " + why) + " (options of " + modeName(mode) +
                     ": " + takes + ")");
}

}  // namespace

namespace {

//---- parsing: each option through its row of the table ----

// Reads every option into cl; `given` gets each option's name as in the table, in order.
void readOptions(const std::vector<std::string>& args, CommandLine& cl, std::vector<std::string>& given) {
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
        const OptionRule* rule = findOption(arg);
        if (rule == nullptr) throw InputError("unknown option '" + args[i] + "' (see --help)");
        if (hasInlineValue && !rule->takesValue) throw InputError("option " + arg + " takes no value");
        given.push_back(rule->name);
        const std::size_t optionIndex = cl.options.size();
        cl.options.emplace_back(rule->name, "");
        if (rule->takesValue) {
            if (!hasInlineValue && i + 1 >= args.size()) throw InputError("option " + arg + " needs a value (see --help)");
            cl.options[optionIndex].second = hasInlineValue ? value : args[++i];
        }
        rule->apply(cl, rule->name, cl.options[optionIndex].second);
    }
}

//---- resolving: the run the options choose, read and checked ----

// --session FILE: the session is the run.
void resolveSession(CommandLine& cl, const std::vector<std::string>& given) {
    if (std::any_of(given.begin(), given.end(), [](const std::string& o) { return o != "--session" && findOption(o)->choosesRun; }))
        throw InputError("option --session: the session fixes the preset, parameters, integrator, duration and "
                         "controller script, so --preset, --params, --set, --duration, the integrator options and "
                         "--controller-script cannot be given with it");
    const QString path = QString::fromStdString(cl.sessionPath);
    try {
        cl.session = sessionFromJson(readFile(path));
    } catch (const InputError& e) {
        throw InputError("option --session: " + cl.sessionPath + ": " + e.what());
    } catch (const IoError& e) {
        throw IoError(std::string("option --session: ") + e.what());
    }
    if (cl.session->script && cl.headless && !cl.allowScript)
        throw InputError("option --session: " + cl.sessionPath + " carries a controller script (" + cl.session->script->file +
                         ", Python code, in the file's \"controller_script\"), which runs only with --allow-script: "
                         "read it first, then give --allow-script to replay the session");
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
}

// A preset or a parameter-set file, with every --set applied and checked.
void resolveRun(CommandLine& cl, unsigned mode, const std::vector<std::string>& given) {
    const auto wasGiven = [&](const char* o) { return std::find(given.begin(), given.end(), o) != given.end(); };
    if (!cl.paramsPath.empty()) {
        if (wasGiven("--preset"))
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
    if (!cl.scriptPath.empty()) {
        try {
            cl.script = readControllerScript(cl.scriptPath);
        } catch (const InputError& e) {
            throw InputError(std::string("option --controller-script: ") + e.what());
        } catch (const IoError& e) {
            throw IoError(std::string("option --controller-script: ") + e.what());
        }
    }
    if (mode != Window) {
        try {
            validate(cl.settings, cl.runDuration);
        } catch (const InputError& e) {
            throw InputError(std::string("run settings: ") + e.what());
        }
    }
}

// The sweep's axes, counted before anything is allocated, and what goes with them.
void resolveSweep(CommandLine& cl, unsigned mode, const std::vector<std::string>& given) {
    const auto wasGiven = [&](const char* o) { return std::find(given.begin(), given.end(), o) != given.end(); };
    if (!cl.sampleTexts.empty() && !cl.sweepTexts.empty())
        throw InputError("options --sample and --sweep: a plan is either every combination of swept values (--sweep) "
                         "or seeded random draws (--sample): give one of them");
    if (cl.sampleTexts.empty() && (wasGiven("--runs") || wasGiven("--seed")))
        throw InputError(std::string("option ") + (wasGiven("--runs") ? "--runs" : "--seed") +
                         ": it belongs to a seeded random plan: add --sample NAME=FROM:TO");
    if (!cl.sampleTexts.empty() && cl.sampleRuns == 0)
        throw InputError("option --sample needs --runs N, the number of random runs (and --seed S to draw another set; "
                         "default 1)");
    std::size_t sampledColumns = 0;
    for (const auto& text : cl.sampleTexts) {
        cl.samples.push_back(parseSample(text));
        for (const auto& other : cl.samples)
            if (&other != &cl.samples.back() && other.name == cl.samples.back().name)
                throw InputError("option --sample '" + text + "': " + other.name + " is drawn twice");
        sampledColumns += cl.samples.back().kind == SampleSpec::Kind::Uniform ? 1 : 3;
    }
    if (!cl.figuresDir.empty() && sampledColumns > 1)
        throw InputError("option --figures: a random plan drawing " + std::to_string(sampledColumns) +
                         " values a run has no figures (one drawn scalar: each result against it)");
    // The number of runs first: a sweep past the cap is refused before anything is allocated.
    double runs = cl.samples.empty() ? 1 : static_cast<double>(cl.sampleRuns);
    for (const auto& text : cl.sweepTexts) {
        cl.sweep.push_back(parseSweep(text));
        for (const auto& other : cl.sweep)
            if (&other != &cl.sweep.back() && other.name == cl.sweep.back().name)
                throw InputError("option --sweep '" + text + "': " + other.name + " is swept twice");
        runs *= static_cast<double>(cl.sweep.back().values.size());
        if (runs > kMaxSweepRuns) {
            std::string product;
            double total = 1;
            for (const auto& t : cl.sweepTexts) {
                const auto axis = parseSweep(t);
                total *= static_cast<double>(axis.values.size());
                product += (product.empty() ? "" : " x ") + std::to_string(axis.values.size());
            }
            throw InputError("option --sweep: " + product + " values make " + formatNumber(total) +
                             " runs; a sweep runs at most " + std::to_string(kMaxSweepRuns) +
                             " (use fewer values per axis, or split it into several sweeps over parts of a range, "
                             "each with its own --out-dir)");
        }
    }
    if (!cl.figuresDir.empty() && cl.sweep.size() > 2)
        throw InputError("option --figures: a sweep over " + std::to_string(cl.sweep.size()) +
                         " parameters has no figures (one swept parameter: each result against it; two: a heat map "
                         "of each result)");
    if (cl.sweeps() && cl.outDir.empty() && mode == Sweep)
        throw InputError(std::string("option ") + (cl.samples.empty() ? "--sweep" : "--sample") +
                         " needs --out-dir DIR for the runs' files");
    if (cl.shards > 0 && static_cast<double>(cl.shards) > runs)
        throw InputError("option --shard '" + std::to_string(cl.shard) + "/" + std::to_string(cl.shards) + "': N = " +
                         std::to_string(cl.shards) + " slices of a sweep of " + formatNumber(runs) +
                         " runs (allowed: N from 1 to " + formatNumber(runs) + ", at least one run a slice)");
}

}  // namespace

CommandLine parseCommandLine(const std::vector<std::string>& args) {
    CommandLine cl;
    std::vector<std::string> given;  // every option, as named in the table
    readOptions(args, cl, given);
    if (cl.help) return cl;
    // A merge and a sweep have no window: --merge and --sweep imply --headless.
    if (!cl.listParams && !cl.version && (!cl.mergeDir.empty() || !cl.sweepTexts.empty() || !cl.sampleTexts.empty()))
        cl.headless = true;
    const unsigned mode = cl.listParams || cl.version ? Info
                          : !cl.headless             ? Window
                          : !cl.sessionPath.empty()  ? Replay
                          : !cl.mergeDir.empty()     ? Merge
                          : !cl.sweepTexts.empty() || !cl.sampleTexts.empty() ? Sweep
                                                     : Run;
    checkOptionsApply(given, mode);
    if (mode == Info) return cl;
    checkVideoOptions(cl.video, cl.runFor, given);
    cl.runGiven = std::any_of(given.begin(), given.end(), [](const std::string& o) { return findOption(o)->choosesRun; });
    const auto wasGiven = [&](const char* o) { return std::find(given.begin(), given.end(), o) != given.end(); };
    if (!cl.emitJobsPath.empty())
        for (const char* other : {"--shard", "--resume", "--jobs", "--figures"})
            if (wasGiven(other))
                throw InputError(std::string("option --emit-jobs: ") + other +
                                 " cannot be given with it: it writes the plan and the runs' command lines and runs "
                                 "nothing (the engine that runs the lines decides how many at a time; --merge draws "
                                 "the figures)");
    if (mode == Merge && cl.runGiven && cl.sweepTexts.empty() && cl.sampleTexts.empty())
        throw InputError("option --merge: the options that choose the run (--preset, --params, --set, --duration, "
                         "the integrator options) describe a sweep: give its --sweep too, or leave them out (the "
                         "folder's plan.json holds the sweep)");
    if (cl.shards > 0 && wasGiven("--figures"))
        throw InputError("option --shard: --figures cannot be given with it: a slice has part of the results; "
                         "--merge DIR --figures FIG draws the whole sweep");
    if (wasGiven("--figure-size") && cl.figuresDir.empty())
        throw InputError("option --figure-size: it sizes the pictures of --figures DIR, which was not given");
    if (!cl.sessionPath.empty()) {
        resolveSession(cl, given);
        return cl;
    }
    resolveRun(cl, mode, given);
    resolveSweep(cl, mode, given);
    return cl;
}

SweepPlan planOf(const CommandLine& cl) {
    if (!cl.samples.empty())
        return samplePlan(cl.preset->name, cl.parameters, cl.settings, cl.runDuration, cl.samples,
                          static_cast<std::size_t>(cl.sampleRuns), cl.seed);
    return gridPlan(cl.preset->name, cl.parameters, cl.settings, cl.runDuration, cl.sweep);
}

namespace {
const std::string& runDefault(const char* name) { return findRunSetting(name)->defaultValue; }
}  // namespace

std::string helpText() {
    std::ostringstream o;
    o << "gyrosphere: real-time simulator of a spherical rolling robot driven by a gyro inside its shell\n\n"
         "usage:\n"
         "  gyrosphere [--preset NAME] [--set NAME=VALUE]... [--run-for S] [--screenshot FILE]\n"
         "  gyrosphere [--preset NAME] [--set NAME=VALUE]... --run-for S --video FILE [--video-fps N]\n"
         "             [--video-speed X] [--video-size WxH] [--video-view window|3d|3d+plots]\n"
         "  gyrosphere --headless [--preset NAME] [--duration S] [--set NAME=VALUE]...\n"
         "             [--stepper NAME] [--rtol X] [--atol X] [--dt S] [--sample-dt S]\n"
         "             [--csv FILE] [--summary FILE] [--figures DIR [--figure-size WxH]]\n"
         "             [--params FILE] [--controller-script FILE] [--save-session FILE]\n"
         "  gyrosphere --headless --session FILE [--allow-script] [--csv FILE] [--summary FILE]\n"
         "             [--figures DIR] [--figure-size WxH] [--save-session FILE]\n"
         "  gyrosphere --headless [--preset NAME] --sweep NAME=FROM:TO:COUNT|NAME=V1,V2,...\n"
         "             [--sweep ...]... [--jobs N] --out-dir DIR [--resume] [--figures DIR]\n"
         "             [--shard K/N | --emit-jobs FILE]\n"
         "  gyrosphere --headless [--preset NAME] --sample NAME=FROM:TO|NAME=sphere:FROM:TO|NAME=circle:FROM:TO\n"
         "             [--sample ...]... --runs N [--seed S] [--jobs N] --out-dir DIR [--resume]\n"
         "             [--shard K/N | --emit-jobs FILE]\n"
         "  gyrosphere --headless --merge DIR [--resume [--jobs N]] [--figures DIR] [sweep options]\n"
         "  gyrosphere --list-params | --help | --version\n\n"
         "options:\n"
         "  --headless         run without a window and write the results\n"
         "  --preset NAME      " << presetList() << " (default case2)\n"
         "  --duration S       simulated time in s (default: the preset's: 10 s, 70 s for case3)\n"
         "  --set NAME=VALUE   change one parameter; vectors and diagonals as x,y,z; repeatable\n"
         "  --stepper NAME     " << allowedText(*findRunSetting("stepper")) << " (default " << runDefault("stepper") << ")\n"
         "  --rtol X, --atol X tolerances of the adaptive steppers (default " << runDefault("rtol") << ", "
      << runDefault("atol") << ")\n"
         "  --dt S             rk4's fixed step; the adaptive steppers' first trial step (default " << runDefault("dt") << ")\n"
         "  --sample-dt S      sample interval of the exports (default " << runDefault("sample_dt") << ")\n"
         "  --csv FILE         one row per sample, SI units, vectors in inertial components\n"
         "  --summary FILE     JSON: parameters, stepper, counts, events, wall time, final state, drifts\n"
         "  --run-for S        window: run S simulated seconds at full speed, then pause\n"
         "  --screenshot FILE  window: after --run-for, save a PNG of the whole window and exit\n"
         << videoHelpText() <<
         "                     (frame k shows the state at exactly k * speed / fps; where there is no\n"
         "                     display run it under xvfb-run; .mp4 and .gif need ffmpeg)\n"
         "  --params FILE      start from a parameter-set file (JSON) instead of a preset\n"
         "  --session FILE     replay a saved session exactly (headless), or open it (window)\n"
         "  --allow-script     headless: let the session's controller script (Python code it carries) run\n"
         "  --controller-script FILE  drive the motor by the Python file's control(t, obs), called RATE\n"
         "                     times a second with the torque held between calls (docs/user/python.md)\n"
         "  --save-session FILE  headless: write the run's session (a script's source in it)\n"
         "  --figures DIR      PNG and SVG of the standard plots of the run; of a sweep or a merge, each\n"
         "                     result against the swept value, or its heat map over two swept values\n"
         "  --figure-size WxH  the pixel size of every --figures picture of a run, each side 100 to 8000\n"
         "                     (default 1000x560, the planar plots 800x800)\n"
         "  --sweep SPEC       run every combination of the swept values (one scalar parameter\n"
         "                     a --sweep); each run's CSV and session, and sweep.csv, go to --out-dir\n"
         "  --sample SPEC      a seeded random plan instead of --sweep: each run draws the parameter\n"
         "                     uniformly from FROM to TO (a scalar), or a vector's direction uniformly in\n"
         "                     space (sphere:FROM:TO) or in the floor's plane (circle:FROM:TO, z kept) with\n"
         "                     a length uniform from FROM to TO; repeatable\n"
         "  --runs N           the random plan's number of runs\n"
         "  --seed S           its generator's seed, a whole number (default 1): the same seed draws the\n"
         "                     same runs on every machine\n"
         "  --jobs N           parallel runs of a sweep (default: one per core)\n"
         "  --out-dir DIR      the folder of a sweep's files (made if missing; one holding another\n"
         "                     sweep's files is refused)\n"
         "  --resume           finish the interrupted sweep in --out-dir: runs already written are kept\n"
         "  --emit-jobs FILE   write the sweep's plan (--out-dir/plan.json) and into FILE one command\n"
         "                     line a run, for GNU parallel, HTCondor or a Slurm array; runs nothing\n"
         "  --shard K/N        run only slice K of N of the sweep (runs K, K+N, K+2N, ...; 1 <= K <= N,\n"
         "                     N at most the sweep's runs); runs finished before are kept\n"
         "  --merge DIR        write DIR/sweep.csv from the run files in DIR, checked against\n"
         "                     DIR/plan.json; missing or unfinished runs are listed (exit 3), and with\n"
         "                     --resume run again first\n"

         "  --list-params      the parameter table (name, symbol, unit, default, range, when it applies)\n"
         "                     and the run-settings table (stepper, rtol, atol, dt, sample_dt, duration)\n"
         "an option that does not apply to the mode (window, headless run, replay, sweep, merge) is refused;\n"
         "a sweep has at most " << kMaxSweepRuns << " runs\n\n"
         "presets:\n";
    for (const auto& p : presets()) o << "  " << p.name << "  " << p.title << ": " << p.lookFor << "\n";
    o << "\nfiles: FILE - is standard input (--session, --params) or standard output (--csv, --summary);\n"
         "       files read are regular files of at most 8 MiB\n"
         "\nexit codes: 0 success; 2 bad input (the message names the option or parameter);\n"
         "            3 the run stopped early (lift-off, integrator failure): the data so far is written,\n"
         "              or a sweep was interrupted, or a merge found runs missing (it lists them);\n"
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
    o << "\nrun settings (session files: \"integrator\": {stepper, rtol, atol, dt}, \"sample_dt\", \"duration\")\n";
    std::snprintf(line, sizeof line, "%-18s %-12s %-10s %-22s %-8s %s\n", "name", "option", "unit", "default", "",
                  "allowed / description");
    o << line;
    for (const auto& spec : runSettingTable()) {
        std::snprintf(line, sizeof line, "%-18s %-12s %-10s %-22s %-8s %s\n", spec.name, spec.option, spec.unit,
                      spec.defaultValue.c_str(), "", allowedText(spec).c_str());
        o << line;
        o << std::string(73, ' ') << spec.description << "\n";
    }
    o << "a run holds at most " << formatNumber(kMaxSamplesPerRun) << " samples (duration / sample_dt); a sweep at most "
      << kMaxSweepRuns << " runs\n";
    return o.str();
}

}  // namespace gyro::app
