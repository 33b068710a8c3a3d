#include "sessionfile.h"

#include "core/physics/runsettings.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonParseError>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <map>
#include <string>
#include <vector>

namespace gyro {

namespace {

constexpr char kSessionFormat[] = "gyrosphere-session";
constexpr char kParameterSetFormat[] = "gyrosphere-parameter-set";

// Session format versions (docs/dev/session-format.md): a session of an older version opens and
// replays as it did. A parameter added to the table after version 1 gets a row here, with the
// version that added it and the value that reproduces what runs did before it existed; a session
// of an older version that lacks it takes that value. Version 2 added the goal controller's rows
// and the torque limit; no run before it used them, and tau_max = 1e6 is no limit.
struct AddedParameter {
    int version;         // the first format version whose sessions give it
    const char* name;    // as in the parameter table
    const char* before;  // the value that reproduces the older versions' runs
};
constexpr AddedParameter kAddedParameters[] = {
    {.version = 2, .name = "goal", .before = "0,0,0"},
    {.version = 2, .name = "path", .before = "point"},
    {.version = 2, .name = "waypoints", .before = "0.5,0;0.5,0.5;0,0.5;0,0"},
    {.version = 2, .name = "path_speed", .before = "0.1"},
    {.version = 2, .name = "path_radius", .before = "0.5"},
    {.version = 2, .name = "goal_kp", .before = "0.5"},
    {.version = 2, .name = "goal_ki", .before = "0.1"},
    {.version = 2, .name = "goal_Kz", .before = "10"},
    {.version = 2, .name = "goal_Kc", .before = "1"},
    {.version = 2, .name = "goal_dt", .before = "0.002"},
    {.version = 2, .name = "offset_feedforward", .before = "off"},
    {.version = 2, .name = "tau_max", .before = "1e6"},
};

// The value an older session that lacks the parameter takes, or null where it must give it.
const char* valueBeforeAdded(const std::string& name, int version) {
    for (const AddedParameter& a : kAddedParameters)
        if (name == a.name && version < a.version) return a.before;
    return nullptr;
}

std::string str(const QString& s) { return s.toStdString(); }

std::string typeName(const QJsonValue& v) {
    switch (v.type()) {
    case QJsonValue::Null: return "null";
    case QJsonValue::Bool: return "true/false";
    case QJsonValue::Double: return "a number";
    case QJsonValue::String: return "a string";
    case QJsonValue::Array: {
        const qsizetype n = v.toArray().size();
        return n == 0 ? "an empty list" : "a list of " + std::to_string(n) + (n == 1 ? " value" : " values");
    }
    case QJsonValue::Object: return "an object";
    case QJsonValue::Undefined: return "nothing";
    }
    return "?";
}

[[noreturn]] void fail(const std::string& path, const std::string& problem) { throw InputError(path + ": " + problem); }

// The line and column of a byte offset, for syntax errors.
std::string position(const QByteArray& bytes, int offset) {
    int line = 1, column = 1;
    for (int i = 0; i < offset && i < bytes.size(); ++i) {
        if (bytes[i] == '\n') {
            ++line;
            column = 1;
        } else {
            ++column;
        }
    }
    return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

// JSON allows no raw control character (below U+0020) inside a string, and only whitespace
// outside one; Qt's parser lets them through, NUL included.
void refuseControlCharacters(const QByteArray& bytes) {
    bool inString = false, escaped = false;
    for (int i = 0; i < bytes.size(); ++i) {
        const auto c = static_cast<unsigned char>(bytes[i]);
        if (c < 0x20 && (inString || (c != '\t' && c != '\n' && c != '\r'))) {
            char code[8];
            std::snprintf(code, sizeof code, "U+%04X", c);
            throw InputError(position(bytes, i) + ": a control character (" + code + ") " +
                             (inString ? "inside a string (write it as an escape such as \\n)" : "outside a string"));
        }
        if (escaped) escaped = false;
        else if (inString && c == '\\') escaped = true;
        else if (c == '"') inString = !inString;
    }
}

// JSON leaves a key given twice in one object to the reader; Qt keeps the last, so that
// {"mu": 0.5, ..., "mu": 5} would run with 5 unseen. Refused here, naming the key and both places.
// Keys are compared as the reader sees them, escapes decoded ("m\u0075" is "mu").
void refuseDuplicateKeys(const QByteArray& bytes) {
    struct Level {
        bool object;
        std::map<std::string, int> keys;  // key -> offset of its first appearance
    };
    std::vector<Level> levels;
    for (int i = 0; i < bytes.size(); ++i) {
        const char c = bytes[i];
        if (c == '{' || c == '[') {
            levels.push_back({c == '{', {}});
        } else if (c == '}' || c == ']') {
            if (!levels.empty()) levels.pop_back();
        } else if (c == '"') {
            const int start = i;
            std::string text;
            for (++i; i < bytes.size() && bytes[i] != '"'; ++i) {
                if (bytes[i] == '\\' && i + 1 < bytes.size()) text += bytes[i++];
                text += bytes[i];
            }
            int next = i + 1;
            while (next < bytes.size() && std::isspace(static_cast<unsigned char>(bytes[next]))) ++next;
            if (levels.empty() || !levels.back().object || next >= bytes.size() || bytes[next] != ':') continue;
            // The text is well-formed JSON here: the key decoded by the parser itself.
            const std::string key = text.find('\\') == std::string::npos
                                        ? text
                                        : str(QJsonDocument::fromJson("[\"" + QByteArray::fromStdString(text) + "\"]")
                                                  .array()
                                                  .at(0)
                                                  .toString());
            const auto [first, isNew] = levels.back().keys.emplace(key, start);
            if (!isNew)
                throw InputError(position(bytes, start) + ": the key '" + key + "'" +
                                 (key != text ? " (written '" + text + "')" : std::string()) +
                                 " is given twice in one object (first at " + position(bytes, first->second) +
                                 "); give each key once");
        }
    }
}

QJsonObject parseObject(const QByteArray& bytes) {
    refuseControlCharacters(bytes);
    QJsonParseError error;
    const QJsonDocument doc = QJsonDocument::fromJson(bytes, &error);
    if (error.error != QJsonParseError::NoError)
        throw InputError(position(bytes, error.offset) + ": " + str(error.errorString()) +
                         (error.offset >= bytes.size() - 1 ? " (is the file cut short?)" : ""));
    if (!doc.isObject()) throw InputError("line 1: the file must hold one JSON object { ... }");
    refuseDuplicateKeys(bytes);  // after the parse: the text is well-formed JSON here
    return doc.object();
}

QJsonValue require(const QJsonObject& o, const QString& key, const std::string& path) {
    if (!o.contains(key)) fail(path.empty() ? str(key) : path + "." + str(key), "missing");
    return o.value(key);
}

double requireNumber(const QJsonObject& o, const QString& key, const std::string& path) {
    const QJsonValue v = require(o, key, path);
    const std::string where = path.empty() ? str(key) : path + "." + str(key);
    if (!v.isDouble()) {
        // A run setting (sample_dt, duration, rtol, ...) names its rule from the run-settings table.
        std::string allowed;
        for (const RunSettingSpec& spec : runSettingTable())
            if (str(key) == spec.name) allowed = " (allowed: " + allowedText(spec) + ")";
        fail(where, "expected a number, found " + typeName(v) + allowed);
    }
    return v.toDouble();
}

std::string requireString(const QJsonObject& o, const QString& key, const std::string& path) {
    const QJsonValue v = require(o, key, path);
    const std::string where = path.empty() ? str(key) : path + "." + str(key);
    if (!v.isString()) fail(where, std::string("expected a string, found ") + typeName(v));
    for (const QChar c : v.toString())
        if (c.unicode() < 0x20 && c != '\n' && c != '\t')
            fail(where, "a control character (an escaped one, such as \\u0000) is not allowed in this text");
    return str(v.toString());
}

// Every key of an object is one the format knows: a misspelt key is refused, not ignored.
void checkKeys(const QJsonObject& o, std::initializer_list<const char*> known, const std::string& path) {
    for (auto it = o.begin(); it != o.end(); ++it) {
        bool found = false;
        std::string list;
        for (const char* k : known) {
            found = found || it.key() == QLatin1String(k);
            list += std::string(list.empty() ? "" : ", ") + k;
        }
        if (!found) fail(path.empty() ? str(it.key()) : path + "." + str(it.key()), "unknown key (allowed: " + list + ")");
    }
}

// Checks the format and version keys every file starts with.
void checkFormat(const QJsonObject& o, const char* format, int supported, const char* what) {
    const std::string found = requireString(o, "format", "");
    if (found != format)
        fail("format", "'" + found + "' is not a " + what + " (expected '" + format + "')");
    const double version = requireNumber(o, "version", "");
    if (version != std::floor(version) || version < 1)
        fail("version", formatNumber(version) + " is not a format version (a whole number from 1)");
    if (version > supported)
        fail("version", "format version " + formatNumber(version) + " is newer than this gyrosphere reads (up to " +
                            std::to_string(supported) + "); open it with a newer gyrosphere");
}

QJsonValue valueJson(const Parameters& p, const ParamSpec& spec) {
    return std::visit(
        [&](auto member) -> QJsonValue {
            using Field = std::remove_cvref_t<decltype(p.*member)>;
            const auto& v = p.*member;
            if constexpr (std::is_same_v<Field, double>) {
                return v;
            } else if constexpr (std::is_same_v<Field, Vec3>) {
                return QJsonArray{v.x(), v.y(), v.z()};
            } else if constexpr (std::is_same_v<Field, bool>) {
                return v;
            } else {
                return QString::fromStdString(formatParameter(p, spec));  // a choice's name, a list's "x,y;x,y"
            }
        },
        spec.field);
}

// The text setParameter reads for a JSON value of a row; throws naming path when its type is wrong.
std::string valueText(const ParamSpec& spec, const QJsonValue& v, const std::string& path) {
    const auto expected = [&](const char* what) {
        fail(path, std::string("expected ") + what + ", found " + typeName(v) + " (allowed: " + allowedText(spec) + ")");
    };
    switch (spec.kind) {
    case ParamKind::Scalar:
        if (!v.isDouble()) expected("a number");
        return formatNumber(v.toDouble());
    case ParamKind::Vector:
    case ParamKind::Diagonal: {
        if (!v.isArray() || v.toArray().size() != 3) expected("a list of 3 numbers");
        std::string text;
        for (int i = 0; i < 3; ++i) {
            const QJsonValue c = v.toArray().at(i);
            if (!c.isDouble()) fail(path + "[" + std::to_string(i) + "]", std::string("expected a number, found ") + typeName(c));
            if (i > 0) text += ',';
            text += formatNumber(c.toDouble());
        }
        return text;
    }
    case ParamKind::Switch:
        if (!v.isBool()) expected("true or false");
        return v.toBool() ? "on" : "off";
    case ParamKind::Choice:
        if (!v.isString()) expected("a string");
        return str(v.toString());
    case ParamKind::List:
        if (!v.isString()) expected("a string of points \"x,y;x,y\"");
        return str(v.toString());
    }
    return {};
}

// An object of rows into assignments, each checked on its own (range, type, known name).
std::vector<Assignment> readAssignments(const QJsonValue& value, const std::string& path) {
    if (!value.isObject()) fail(path, std::string("expected an object of parameters, found ") + typeName(value));
    std::vector<Assignment> out;
    const QJsonObject o = value.toObject();
    for (auto it = o.begin(); it != o.end(); ++it) {
        const std::string name = str(it.key()), where = path + "." + name;
        const ParamSpec* spec = findParameter(name);
        if (spec == nullptr) {
            std::string msg = "unknown parameter '" + name + "'";
            if (const auto s = suggestParameter(name)) msg += " (did you mean " + *s + "?)";
            fail(where, msg);
        }
        const std::string text = valueText(*spec, it.value(), where);
        Parameters scratch = Parameters::defaults();
        try {
            setParameter(scratch, name, text);
        } catch (const InputError& e) {
            fail(where, e.what());
        }
        out.emplace_back(name, text);
    }
    return out;
}

QJsonObject assignmentsJson(const std::vector<Assignment>& assignments) {
    Parameters p = Parameters::defaults();
    QJsonObject o;
    for (const auto& [name, value] : assignments) {
        setParameter(p, name, value);
        o[QString::fromStdString(name)] = valueJson(p, *findParameter(name));
    }
    return o;
}

QJsonObject integratorJson(const IntegratorSettings& s) {
    return {{"stepper", stepperName(s.stepper)}, {"rtol", s.rtol}, {"atol", s.atol}, {"dt", s.dt}};
}

IntegratorSettings readIntegrator(const QJsonValue& value, const std::string& path) {
    if (!value.isObject()) fail(path, std::string("expected an object, found ") + typeName(value));
    const QJsonObject o = value.toObject();
    checkKeys(o, {"stepper", "rtol", "atol", "dt"}, path);
    IntegratorSettings s;
    try {
        s.stepper = parseStepperSetting(requireString(o, "stepper", path));
    } catch (const InputError& e) {
        fail(path + ".stepper", e.what());
    }
    s.rtol = requireNumber(o, "rtol", path);
    s.atol = requireNumber(o, "atol", path);
    s.dt = requireNumber(o, "dt", path);
    return s;
}

}  // namespace

QJsonObject parametersToJson(const Parameters& p) {
    QJsonObject o;
    for (const auto& spec : parameterTable()) o[spec.name] = valueJson(p, spec);
    return o;
}

QByteArray sessionToJson(const Session& s, const std::string& programVersion) {
    QJsonObject o;
    o["format"] = kSessionFormat;
    o["version"] = kSessionFormatVersion;
    o["program"] = QString::fromStdString("gyrosphere " + programVersion);
    o["preset"] = QString::fromStdString(s.presetName);
    o["parameters"] = parametersToJson(s.start);
    o["integrator"] = integratorJson(s.settings.integrator);
    o["sample_dt"] = s.settings.sampleInterval;
    o["duration"] = s.duration;
    QJsonArray timeline;
    for (const auto& c : s.timeline) {
        QJsonObject e{{"t", c.t}, {"kind", changeKindName(c.kind)}};
        if (c.kind == ChangeKind::Integrator)
            e["integrator"] = integratorJson(c.integrator);
        else if (c.kind == ChangeKind::Branch) {
            if (std::isfinite(c.land)) e["land"] = c.land;
        } else
            e["set"] = assignmentsJson(c.assignments);
        timeline.append(e);
    }
    o["timeline"] = timeline;
    if (s.script)
        o["controller_script"] = QJsonObject{{"file", QString::fromStdString(s.script->file)},
                                             {"source", QString::fromStdString(s.script->source)}};
    return QJsonDocument(o).toJson(QJsonDocument::Indented);
}

Session sessionFromJson(const QByteArray& bytes) {
    const QJsonObject o = parseObject(bytes);
    checkFormat(o, kSessionFormat, kSessionFormatVersion, "gyrosphere session");
    // "columns" and "export" describe the data of a window export, whose sidecar is a session.
    checkKeys(o, {"format", "version", "program", "preset", "parameters", "integrator", "sample_dt", "duration", "timeline",
                  "columns", "export", "controller_script"},
              "");
    Session s;
    s.presetName = requireString(o, "preset", "");
    Parameters p = Parameters::defaults();
    const std::vector<Assignment> start = readAssignments(require(o, "parameters", ""), "parameters");
    for (const auto& [name, value] : start) setParameter(p, name, value);
    // A session records the whole state at its start: a parameter left out (a hand edit) would
    // replay with its default in silence.
    const int version = static_cast<int>(o["version"].toDouble());  // checked by checkFormat
    for (const ParamSpec& spec : parameterTable()) {
        if (std::any_of(start.begin(), start.end(), [&](const Assignment& a) { return a.first == spec.name; }))
            continue;
        if (const char* before = valueBeforeAdded(spec.name, version)) {
            setParameter(p, spec.name, before);
            continue;
        }
        fail(std::string("parameters.") + spec.name,
             "missing (a session gives every parameter; " + std::string(spec.name) + " is " + allowedText(spec) +
                 ", default " + spec.defaultValue + ")");
    }
    s.start = p;
    s.settings.integrator = readIntegrator(require(o, "integrator", ""), "integrator");
    s.settings.sampleInterval = requireNumber(o, "sample_dt", "");
    s.duration = requireNumber(o, "duration", "");
    const QJsonValue timeline = require(o, "timeline", "");
    if (!timeline.isArray()) fail("timeline", std::string("expected a list of changes, found ") + typeName(timeline));
    const QJsonArray list = timeline.toArray();
    for (int i = 0; i < list.size(); ++i) {
        const std::string path = "timeline[" + std::to_string(i) + "]";
        if (!list[i].isObject()) fail(path, std::string("expected an object, found ") + typeName(list[i]));
        const QJsonObject e = list[i].toObject();
        checkKeys(e, {"t", "kind", "set", "integrator", "land"}, path);
        SessionChange c;
        c.t = requireNumber(e, "t", path);
        const std::string kind = requireString(e, "kind", path);
        const auto parsed = parseChangeKind(kind);
        if (!parsed) fail(path + ".kind", "'" + kind + "' is not a change (allowed: parameters, controller, kick, manual-drive, integrator, branch)");
        c.kind = *parsed;
        if (c.kind == ChangeKind::Branch)
            c.land = e.contains("land") ? requireNumber(e, "land", path) : INFINITY;
        else if (c.kind == ChangeKind::Integrator)
            c.integrator = readIntegrator(require(e, "integrator", path), path + ".integrator");
        else
            c.assignments = readAssignments(require(e, "set", path), path + ".set");
        s.timeline.push_back(std::move(c));
    }
    if (o.contains("controller_script")) {
        const QJsonValue v = o["controller_script"];
        if (!v.isObject()) fail("controller_script", std::string("expected an object {\"file\", \"source\"}, found ") + typeName(v));
        const QJsonObject script = v.toObject();
        checkKeys(script, {"file", "source"}, "controller_script");
        s.script = control::ControllerScript{requireString(script, "file", "controller_script"),
                                             requireString(script, "source", "controller_script")};
        if (s.script->source.empty()) fail("controller_script.source", "empty (a script defines RATE and control(t, obs))");
    }
    checkSession(s);
    return s;
}

QByteArray parameterSetToJson(const Preset& meta, const Parameters& p) {
    QJsonObject o;
    o["format"] = kParameterSetFormat;
    o["version"] = kParameterSetFormatVersion;
    o["name"] = QString::fromStdString(meta.name);
    o["title"] = QString::fromStdString(meta.title);
    o["look_for"] = QString::fromStdString(meta.lookFor);
    o["duration"] = meta.duration;
    o["parameters"] = parametersToJson(p);
    return QJsonDocument(o).toJson(QJsonDocument::Indented);
}

Preset parameterSetFromJson(const QByteArray& bytes) {
    const QJsonObject o = parseObject(bytes);
    checkFormat(o, kParameterSetFormat, kParameterSetFormatVersion, "gyrosphere parameter set");
    checkKeys(o, {"format", "version", "name", "title", "look_for", "duration", "parameters"}, "");
    Preset preset;
    preset.name = requireString(o, "name", "");
    if (preset.name.empty()) fail("name", "must not be empty");
    preset.title = o.contains("title") ? requireString(o, "title", "") : preset.name;
    preset.lookFor = o.contains("look_for") ? requireString(o, "look_for", "") : "";
    preset.duration = o.contains("duration") ? requireNumber(o, "duration", "") : 10.0;
    try {
        checkRunSetting(*findRunSetting("duration"), preset.duration);
    } catch (const InputError& e) {
        fail("duration", e.what());
    }
    for (const auto& [name, value] : readAssignments(require(o, "parameters", ""), "parameters"))
        preset.assignments.push_back(name + "=" + value);
    try {
        validate(presetParameters(preset));
    } catch (const InputError& e) {
        fail("parameters", std::string("the set is not allowed: ") + e.what());
    }
    return preset;
}

}  // namespace gyro
