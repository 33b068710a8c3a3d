#include "sweepplan.h"

#include "draws.h"

#include "core/files/sessionfile.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cmath>
#include <cstdio>

namespace gyro::app {

namespace {

constexpr const char* kPlanFormat = "gyrosphere sweep plan";
constexpr int kPlanFormatVersion = 1;

// Every run held to the parameter table (a combination may be unphysical where each value alone
// is allowed).
void validateRuns(const SweepPlan& plan, const char* option) {
    for (std::size_t i = 0; i < plan.runs.size(); ++i) {
        try {
            validate(plan.runs[i].parameters);
        } catch (const InputError& e) {
            throw InputError(std::string("option ") + option + ": " + runName(i) + " (" + plan.runs[i].label + "): " + e.what());
        }
    }
}

Vec3 vectorParameter(const Parameters& p, const std::string& name) {
    return p.*std::get<Vec3 Parameters::*>(findParameter(name)->field);
}

}  // namespace

const ParamSpec& parameterNamed(const std::string& where, const std::string& name) {
    const ParamSpec* spec = findParameter(name);
    if (spec == nullptr) {
        std::string msg = where + ": unknown parameter '" + name + "'";
        if (const auto guess = suggestParameter(name)) msg += " (did you mean " + *guess + "?)";
        throw InputError(msg);
    }
    return *spec;
}

SampleSpec parseSample(const std::string& text) {
    const auto eq = text.find('=');
    const std::string name = text.substr(0, eq == std::string::npos ? 0 : eq);
    const std::string where = "option --sample '" + text + "'";
    if (eq == std::string::npos || name.empty())
        throw InputError(where + ": expected NAME=FROM:TO (a scalar), NAME=sphere:FROM:TO or NAME=circle:FROM:TO (a vector)");
    const ParamSpec* spec = &parameterNamed(where, name);
    std::vector<std::string> parts;
    std::string part;
    for (char c : text.substr(eq + 1) + ":") {
        if (c == ':') {
            parts.push_back(part);
            part.clear();
        } else {
            part += c;
        }
    }
    SampleSpec sample{name, SampleSpec::Kind::Uniform, 0, 0};
    if (parts.size() == 3 && (parts[0] == "sphere" || parts[0] == "circle" || parts[0] == "uniform")) {
        sample.kind = parts[0] == "sphere" ? SampleSpec::Kind::Sphere : parts[0] == "circle" ? SampleSpec::Kind::Circle
                                                                                             : SampleSpec::Kind::Uniform;
        parts.erase(parts.begin());
    }
    if (parts.size() != 2) throw InputError(where + ": expected FROM:TO, or sphere:FROM:TO or circle:FROM:TO for a vector");
    const bool vector = sample.kind != SampleSpec::Kind::Uniform;
    if (vector && spec->kind != ParamKind::Vector)
        throw InputError(where + ": " + name + " is not a vector; sphere and circle draw a vector's direction");
    if (!vector && spec->kind != ParamKind::Scalar)
        throw InputError(where + ": " + name + (spec->kind == ParamKind::Vector
                                                    ? " is a vector: give its direction's kind, NAME=sphere:FROM:TO or NAME=circle:FROM:TO"
                                                    : " is not a number that can be drawn (allowed: a scalar or a vector parameter)"));
    double ends[2];
    for (int k = 0; k < 2; ++k) {
        if (parseDecimal(parts[k], ends[k]) != NumberText::Number)
            throw InputError(where + ": " + numberTextProblem(parts[k], parseDecimal(parts[k], ends[k])) +
                             (vector ? " (allowed: lengths FROM <= TO, at least 0)" : " (allowed: " + allowedText(*spec) + ")"));
        if (!vector) {
            Parameters scratch = Parameters::defaults();
            try {
                setParameter(scratch, name, parts[k]);
            } catch (const InputError& e) {
                throw InputError(where + ": " + e.what());
            }
        }
    }
    sample.from = ends[0];
    sample.to = ends[1];
    if (sample.from > sample.to || (vector && sample.from < 0))
        throw InputError(where + ": the range " + parts[0] + ":" + parts[1] + " is not allowed (allowed: FROM <= TO" +
                         (vector ? ", lengths at least 0)" : ")"));
    return sample;
}

SweepPlan samplePlan(std::string presetName, const Parameters& base, const SimulationSettings& settings, double duration,
                     std::vector<SampleSpec> samples, std::size_t count, std::uint64_t seed) {
    SweepPlan plan{std::move(presetName), base, settings, duration, {}, std::move(samples), seed, {}, {}};
    for (const auto& sample : plan.samples) {
        if (sample.kind == SampleSpec::Kind::Uniform)
            plan.columns.push_back(sample.name);
        else
            for (const char* c : {"_x", "_y", "_z"}) plan.columns.push_back(sample.name + c);
    }
    Draws draws(seed);
    plan.runs.reserve(count);
    for (std::size_t i = 0; i < count; ++i) {
        SweepRun run{"", base, {}};
        for (const auto& sample : plan.samples) {
            const double length = sample.from + (sample.to - sample.from) * draws.uniform();
            std::string text;
            if (sample.kind == SampleSpec::Kind::Uniform) {
                run.values.push_back(length);
                text = formatNumber(length);
            } else {
                Vec3 v = vectorParameter(base, sample.name);
                if (sample.kind == SampleSpec::Kind::Sphere) {
                    const double z = 2 * draws.uniform() - 1, phi = 2 * M_PI * draws.uniform();
                    const double across = std::sqrt(std::max(0.0, 1 - z * z));
                    v = length * Vec3(across * std::cos(phi), across * std::sin(phi), z);
                } else {
                    const double phi = 2 * M_PI * draws.uniform();
                    v = Vec3(length * std::cos(phi), length * std::sin(phi), v.z());
                }
                // The text of each component reads back to it exactly.
                text = formatNumber(v.x()) + "," + formatNumber(v.y()) + "," + formatNumber(v.z());
                for (int k = 0; k < 3; ++k) run.values.push_back(v[k]);
            }
            setParameter(run.parameters, sample.name, text);
            run.label += (run.label.empty() ? "" : " ") + sample.name + "=" + text;
        }
        plan.runs.push_back(std::move(run));
    }
    validateRuns(plan, "--sample");
    return plan;
}

SweepPlan gridPlan(std::string presetName, const Parameters& base, const SimulationSettings& settings, double duration,
                   std::vector<SweepAxis> axes) {
    SweepPlan plan{std::move(presetName), base, settings, duration, std::move(axes), {}, 0, {}, {}};
    for (const auto& axis : plan.axes) plan.columns.push_back(axis.name);
    plan.runs.assign(1, SweepRun{"", base, {}});
    for (const auto& axis : plan.axes) {
        // Each value's text once (the shortest that reads back to it): a plan has up to 10000 runs.
        std::vector<std::string> texts;
        for (double v : axis.values) texts.push_back(formatNumber(v));
        std::vector<SweepRun> next;
        next.reserve(plan.runs.size() * axis.values.size());
        for (const SweepRun& r : plan.runs)
            for (std::size_t k = 0; k < axis.values.size(); ++k) {
                SweepRun run = r;
                setParameter(run.parameters, axis.name, texts[k]);
                run.values.push_back(axis.values[k]);
                run.label += (run.label.empty() ? "" : " ") + axis.name + "=" + texts[k];
                next.push_back(std::move(run));
            }
        plan.runs = std::move(next);
    }
    validateRuns(plan, "--sweep");
    return plan;
}

QJsonObject withoutProgram(QJsonObject o) {
    o.remove("program");
    return o;
}

std::string runName(std::size_t index) {
    char name[32];
    std::snprintf(name, sizeof name, "run-%03zu", index + 1);
    return name;
}

QByteArray runSessionJson(const SweepPlan& plan, std::size_t index) {
    return sessionToJson(Session{plan.presetName, plan.runs[index].parameters, plan.settings, plan.duration, {}, {}},
                         GYROSPHERE_VERSION);
}

namespace {

QJsonObject baseJson(const SweepPlan& plan) {
    return QJsonDocument::fromJson(
               sessionToJson(Session{plan.presetName, plan.base, plan.settings, plan.duration, {}, {}}, GYROSPHERE_VERSION))
        .object();
}

QJsonArray axesJson(const SweepPlan& plan) {
    QJsonArray axes;
    for (const auto& axis : plan.axes) {
        QJsonArray values;
        for (double v : axis.values) values.append(v);
        axes.append(QJsonObject{{"name", QString::fromStdString(axis.name)}, {"values", values}});
    }
    return axes;
}

const char* sampleKindName(SampleSpec::Kind kind) {
    switch (kind) {
    case SampleSpec::Kind::Sphere: return "sphere";
    case SampleSpec::Kind::Circle: return "circle";
    default: return "uniform";
    }
}

QJsonArray samplesJson(const SweepPlan& plan) {
    QJsonArray samples;
    for (const auto& sample : plan.samples)
        samples.append(QJsonObject{{"name", QString::fromStdString(sample.name)},
                                   {"kind", sampleKindName(sample.kind)},
                                   {"from", sample.from},
                                   {"to", sample.to}});
    return samples;
}

// The seed as text: JSON numbers are doubles, which hold 53 bits of a 64-bit seed.
QString seedText(const SweepPlan& plan) { return QString::number(plan.seed); }

}  // namespace

QByteArray planToJson(const SweepPlan& plan) {
    QJsonObject o;
    o["format"] = kPlanFormat;
    o["version"] = kPlanFormatVersion;
    o["program"] = "gyrosphere " GYROSPHERE_VERSION;
    o["base"] = baseJson(plan);
    if (plan.samples.empty()) {
        o["axes"] = axesJson(plan);
    } else {
        o["samples"] = samplesJson(plan);
        o["seed"] = seedText(plan);
    }
    QJsonArray runs;
    for (std::size_t i = 0; i < plan.runs.size(); ++i) {
        QJsonObject run{{"run", QString::fromStdString(runName(i))}};
        for (std::size_t a = 0; a < plan.columns.size(); ++a) run[QString::fromStdString(plan.columns[a])] = plan.runs[i].values[a];
        runs.append(run);
    }
    o["runs"] = runs;
    return QJsonDocument(o).toJson(QJsonDocument::Indented);
}

SweepPlan planFromJson(const QByteArray& bytes, const std::string& where) {
    QJsonParseError parse{};
    const QJsonDocument doc = QJsonDocument::fromJson(bytes, &parse);
    const auto bad = [&](const std::string& why) { throw InputError(where + ": " + why); };
    if (parse.error != QJsonParseError::NoError || !doc.isObject())
        bad("not a sweep plan (" + (parse.error != QJsonParseError::NoError ? parse.errorString().toStdString() : "not a JSON object") + ")");
    const QJsonObject o = doc.object();
    if (o["format"].toString() != kPlanFormat) bad("\"format\" is not \"" + std::string(kPlanFormat) + "\"");
    if (o["version"].toInt(-1) != kPlanFormatVersion)
        bad("\"version\" is not " + std::to_string(kPlanFormatVersion) + " (this program reads version " +
            std::to_string(kPlanFormatVersion) + ")");
    Session base;
    try {
        base = sessionFromJson(QJsonDocument(o["base"].toObject()).toJson());
    } catch (const InputError& e) {
        bad(std::string("\"base\": ") + e.what());
    }
    // A sweep runs the built-in controllers only: a script is code that no folder check runs.
    if (base.script) bad("\"base\".controller_script: a sweep's plan carries no controller script (a sweep runs the built-in controllers)");
    SweepPlan plan;
    const QJsonArray runs = o["runs"].toArray();
    if (o.contains("samples")) {
        std::vector<SampleSpec> samples;
        const QJsonArray list = o["samples"].toArray();
        for (int a = 0; a < list.size(); ++a) {
            const std::string key = "\"samples\"[" + std::to_string(a) + "]";
            const QJsonObject sample = list[a].toObject();
            const std::string text = sample["name"].toString().toStdString() + "=" + sample["kind"].toString().toStdString() +
                                     ":" + formatNumber(sample["from"].toDouble(NAN)) + ":" + formatNumber(sample["to"].toDouble(NAN));
            try {
                samples.push_back(parseSample(text));
            } catch (const InputError& e) {
                bad(key + ": " + e.what());
            }
        }
        if (samples.empty()) bad("\"samples\": nothing sampled");
        bool seedRead = false;
        const qulonglong seed = o["seed"].toString().toULongLong(&seedRead);
        if (!seedRead) bad("\"seed\" is not a whole number in quotes");
        if (runs.isEmpty() || runs.size() > kMaxSweepRuns) bad("\"runs\" lists " + std::to_string(runs.size()) + " runs (allowed: 1 to " +
                                                              std::to_string(kMaxSweepRuns) + ")");
        try {
            plan = samplePlan(base.presetName, base.start, base.settings, base.duration, std::move(samples),
                              static_cast<std::size_t>(runs.size()), seed);
        } catch (const InputError& e) {
            bad(e.what());
        }
    } else {
        std::vector<SweepAxis> axes;
        const QJsonArray axesJson = o["axes"].toArray();
        for (int a = 0; a < axesJson.size(); ++a) {
            const std::string key = "\"axes\"[" + std::to_string(a) + "]";
            const QJsonObject axis = axesJson[a].toObject();
            const std::string name = axis["name"].toString().toStdString();
            const ParamSpec* spec = findParameter(name);
            if (spec == nullptr || spec->kind != ParamKind::Scalar) bad(key + ": '" + name + "' is not a scalar parameter");
            SweepAxis read{name, {}};
            for (const QJsonValue& v : axis["values"].toArray()) {
                if (!v.isDouble()) bad(key + ".values: a value is not a number");
                read.values.push_back(v.toDouble());
            }
            if (read.values.empty()) bad(key + ".values: no values");
            axes.push_back(std::move(read));
        }
        if (axes.empty()) bad("\"axes\": no swept parameter");
        double count = 1;
        for (const auto& axis : axes) count *= static_cast<double>(axis.values.size());
        if (count > kMaxSweepRuns) bad("more than " + std::to_string(kMaxSweepRuns) + " runs");
        try {
            plan = gridPlan(base.presetName, base.start, base.settings, base.duration, std::move(axes));
        } catch (const InputError& e) {
            bad(e.what());
        }
    }
    // The numbered list must be the product of the axes (or the seed's draws), as this program numbers it.
    if (runs.size() != static_cast<qsizetype>(plan.runs.size()))
        bad("\"runs\" lists " + std::to_string(runs.size()) + " runs; its axes make " + std::to_string(plan.runs.size()));
    for (std::size_t i = 0; i < plan.runs.size(); ++i) {
        const QJsonObject run = runs[static_cast<qsizetype>(i)].toObject();
        bool same = run["run"].toString().toStdString() == runName(i);
        for (std::size_t a = 0; a < plan.columns.size(); ++a)
            same = same && run[QString::fromStdString(plan.columns[a])].toDouble(NAN) == plan.runs[i].values[a];
        if (!same) bad("\"runs\"[" + std::to_string(i) + "] is not " + runName(i) + ": " + plan.runs[i].label);
    }
    return plan;
}

bool planJsonIs(const QByteArray& bytes, const SweepPlan& plan) {
    // The runs follow from the base and the axes; the file's runs were checked against them when
    // it was read, or are checked by planFromJson when it is read for a merge.
    const QJsonObject o = QJsonDocument::fromJson(bytes).object();
    return o["format"].toString() == kPlanFormat && o["version"].toInt(-1) == kPlanFormatVersion &&
           withoutProgram(o["base"].toObject()) == withoutProgram(baseJson(plan)) &&
           (plan.samples.empty() ? o["axes"].toArray() == axesJson(plan) && !o.contains("samples")
                                 : o["samples"].toArray() == samplesJson(plan) && o["seed"].toString() == seedText(plan) &&
                                       o["runs"].toArray().size() == static_cast<qsizetype>(plan.runs.size()));
}

std::vector<std::size_t> shardRuns(std::size_t runs, long shard, long shards) {
    std::vector<std::size_t> mine;
    for (std::size_t i = static_cast<std::size_t>(shard - 1); i < runs; i += static_cast<std::size_t>(shards)) mine.push_back(i);
    return mine;
}

}  // namespace gyro::app
