#include "sweepplan.h"

#include "core/files/sessionfile.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cstdio>

namespace gyro::app {

namespace {

constexpr const char* kPlanFormat = "gyrosphere sweep plan";
constexpr int kPlanFormatVersion = 1;

}  // namespace

SweepPlan gridPlan(std::string presetName, const Parameters& base, const SimulationSettings& settings, double duration,
                   std::vector<SweepAxis> axes) {
    SweepPlan plan{std::move(presetName), base, settings, duration, std::move(axes), {}};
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
    for (std::size_t i = 0; i < plan.runs.size(); ++i) {
        try {
            validate(plan.runs[i].parameters);
        } catch (const InputError& e) {
            throw InputError("option --sweep: " + runName(i) + " (" + plan.runs[i].label + "): " + e.what());
        }
    }
    return plan;
}

namespace {

// A session's object without the version of the program that wrote it.
QJsonObject withoutProgram(QJsonObject o) {
    o.remove("program");
    return o;
}

}  // namespace

std::string runName(std::size_t index) {
    char name[32];
    std::snprintf(name, sizeof name, "run-%03zu", index + 1);
    return name;
}

QByteArray runSessionJson(const SweepPlan& plan, std::size_t index) {
    return sessionToJson(Session{plan.presetName, plan.runs[index].parameters, plan.settings, plan.duration, {}},
                         GYROSPHERE_VERSION);
}

namespace {

QJsonObject baseJson(const SweepPlan& plan) {
    return QJsonDocument::fromJson(
               sessionToJson(Session{plan.presetName, plan.base, plan.settings, plan.duration, {}}, GYROSPHERE_VERSION))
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

}  // namespace

QByteArray planToJson(const SweepPlan& plan) {
    QJsonObject o;
    o["format"] = kPlanFormat;
    o["version"] = kPlanFormatVersion;
    o["program"] = "gyrosphere " GYROSPHERE_VERSION;
    o["base"] = baseJson(plan);
    o["axes"] = axesJson(plan);
    QJsonArray runs;
    for (std::size_t i = 0; i < plan.runs.size(); ++i) {
        QJsonObject run{{"run", QString::fromStdString(runName(i))}};
        for (std::size_t a = 0; a < plan.axes.size(); ++a) run[QString::fromStdString(plan.axes[a].name)] = plan.runs[i].values[a];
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
    SweepPlan plan;
    try {
        plan = gridPlan(base.presetName, base.start, base.settings, base.duration, std::move(axes));
    } catch (const InputError& e) {
        bad(e.what());
    }
    // The numbered list must be the product of the axes, as this program numbers it.
    const QJsonArray runs = o["runs"].toArray();
    if (runs.size() != static_cast<qsizetype>(plan.runs.size()))
        bad("\"runs\" lists " + std::to_string(runs.size()) + " runs; its axes make " + std::to_string(plan.runs.size()));
    for (std::size_t i = 0; i < plan.runs.size(); ++i) {
        const QJsonObject run = runs[static_cast<qsizetype>(i)].toObject();
        bool same = run["run"].toString().toStdString() == runName(i);
        for (std::size_t a = 0; a < plan.axes.size(); ++a)
            same = same && run[QString::fromStdString(plan.axes[a].name)].toDouble(NAN) == plan.runs[i].values[a];
        if (!same) bad("\"runs\"[" + std::to_string(i) + "] is not " + runName(i) + ": " + plan.runs[i].label);
    }
    return plan;
}

bool planJsonIs(const QByteArray& bytes, const SweepPlan& plan) {
    // The runs follow from the base and the axes; the file's runs were checked against them when
    // it was read, or are checked by planFromJson when it is read for a merge.
    const QJsonObject o = QJsonDocument::fromJson(bytes).object();
    return o["format"].toString() == kPlanFormat && o["version"].toInt(-1) == kPlanFormatVersion &&
           withoutProgram(o["base"].toObject()) == withoutProgram(baseJson(plan)) && o["axes"].toArray() == axesJson(plan);
}

std::vector<std::size_t> shardRuns(std::size_t runs, long shard, long shards) {
    std::vector<std::size_t> mine;
    for (std::size_t i = static_cast<std::size_t>(shard - 1); i < runs; i += static_cast<std::size_t>(shards)) mine.push_back(i);
    return mine;
}

}  // namespace gyro::app
