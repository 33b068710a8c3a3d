// Parameters, presets and the two tables (parameters, run settings) for Python.
#include "bindings.h"

#include "core/files/presets.h"
#include "core/physics/runsettings.h"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <sstream>

namespace gyro::python {

namespace {

std::string presetNames() {
    std::string list;
    for (const Preset& p : presets()) list += (list.empty() ? "" : ", ") + p.name;
    return list;
}

void rowDict(const ParamSpec& spec, py::dict& d) {
    Parameters scratch = Parameters::defaults();
    setParameter(scratch, spec.name, spec.defaultValue);
    d["name"] = spec.name;
    d["symbol"] = spec.symbol;
    d["unit"] = spec.unit;
    d["default"] = parameterValue(scratch, spec);
    d["min"] = spec.min;
    d["max"] = spec.max;
    d["min_exclusive"] = spec.minExclusive;
    d["allowed"] = allowedText(spec);
    d["description"] = spec.description;
    d["words"] = spec.words;
    d["group"] = spec.group;
    d["applies"] = spec.applies == Applies::Live ? "live" : "reset";
}

std::string parametersRepr(const ParameterSet& s) {
    std::ostringstream out;
    out << "Parameters(preset '" << s.presetName << "'):";
    for (const ParamSpec& spec : parameterTable()) {
        out << "\n  " << spec.name << " = " << formatParameter(s.values, spec);
        if (*spec.unit) out << " " << spec.unit;
        if (*spec.words) out << "  (" << spec.words << ")";
    }
    return out.str();
}

}  // namespace

const Preset& presetNamed(const std::string& name) {
    const Preset* p = findPreset(name);
    if (p == nullptr) throw py::key_error("'" + name + "' is not a preset (allowed: " + presetNames() + ")");
    return *p;
}

const ParamSpec& rowNamed(const std::string& name) {
    if (const ParamSpec* spec = findParameter(name)) return *spec;
    Parameters scratch = Parameters::defaults();
    try {
        setParameter(scratch, name, "0");  // the one message for an unknown name, with its suggestion
    } catch (const InputError& e) {
        throw py::key_error(e.what());
    }
    throw py::key_error(name);
}

py::object parameterValue(const Parameters& p, const ParamSpec& spec) {
    return std::visit(
        [&](auto member) -> py::object {
            const auto& v = p.*member;
            using Field = std::remove_cvref_t<decltype(v)>;
            if constexpr (std::is_same_v<Field, double>) return py::float_(v);
            else if constexpr (std::is_same_v<Field, Vec3>) return py::make_tuple(v.x(), v.y(), v.z());
            else if constexpr (std::is_same_v<Field, bool>) return py::bool_(v);
            else return py::str(formatParameter(p, spec));  // a choice by its name, a list as its text
        },
        spec.field);
}

std::string parameterText(const py::handle& value) {
    if (py::isinstance<py::str>(value)) return value.cast<std::string>();
    if (py::isinstance<py::bool_>(value)) return value.cast<bool>() ? "on" : "off";
    if (py::isinstance<py::int_>(value) || py::isinstance<py::float_>(value) || py::hasattr(value, "__float__")) {
        if (!py::hasattr(value, "__len__")) return formatNumber(value.cast<double>());
    }
    if (py::hasattr(value, "__iter__")) {
        std::string text;
        bool first = true;
        for (const py::handle item : value) {
            text += (first ? "" : ",") + parameterText(item);
            first = false;
        }
        return text;
    }
    throw py::type_error("a parameter's value is a number, three numbers, True/False or a controller's name, not " +
                         py::str(py::type::handle_of(value)).cast<std::string>());
}

SimulationSettings runSettings(const std::string& stepper, double rtol, double atol, double dt, double sampleDt) {
    SimulationSettings s;
    s.integrator.stepper = parseStepperSetting(stepper);
    checkRunSetting(*findRunSetting("rtol"), rtol);
    checkRunSetting(*findRunSetting("atol"), atol);
    checkRunSetting(*findRunSetting("dt"), dt);
    checkRunSetting(*findRunSetting("sample_dt"), sampleDt);
    s.integrator.rtol = rtol;
    s.integrator.atol = atol;
    s.integrator.dt = dt;
    s.sampleInterval = sampleDt;
    return s;
}

void bindParameters(py::module_& m) {
    py::class_<ParameterSet>(m, "Parameters", R"(A full parameter set of the robot, read and written like a dict.

Each key is a row of the program's one parameter table (gyrosphere.parameter_table(),
gyrosphere --list-params): p["mu"] is a float, p["R2"] a tuple (x, y, z) in the row's frame,
p["friction_sliding"] a bool, p["controller"] a controller's name. An assignment is checked by
the same rule as --set on the command line and refused with its message:

    >>> p = gyrosphere.preset("case2")
    >>> p["mu"] = 0.2
    >>> p["mu"] = -1
    ValueError: parameter mu = -1 is out of range (allowed: ...)
    >>> p["mux"]
    KeyError: "unknown parameter 'mux' (did you mean mu?); --list-params lists them all"

Rules across rows (mu_k <= mu, mass centres inside the shell) are checked by check() and when a
Simulation is made from the set.)")
        .def(py::init([] { return ParameterSet{}; }), "The table's defaults (MODEL.md's parameter set 1 with controller 2).")
        .def("__getitem__", [](const ParameterSet& s, const std::string& name) { return parameterValue(s.values, rowNamed(name)); },
             py::arg("name"), "The value of the row `name` (its unit: parameter_table()).")
        .def("__setitem__",
             [](ParameterSet& s, const std::string& name, const py::object& value) {
                 setParameter(s.values, rowNamed(name).name, parameterText(value));
             },
             py::arg("name"), py::arg("value"),
             "Sets a row; ValueError with the command line's message when the row's rule refuses the value.")
        .def("__contains__", [](const ParameterSet&, const std::string& name) { return findParameter(name) != nullptr; })
        .def("__len__", [](const ParameterSet&) { return parameterTable().size(); })
        .def("__iter__", [](const ParameterSet& s) { return py::iter(py::cast(s).attr("keys")()); })
        .def("keys",
             [](const ParameterSet&) {
                 py::list names;
                 for (const ParamSpec& spec : parameterTable()) names.append(spec.name);
                 return names;
             },
             "The rows' names, in the table's order.")
        .def("items",
             [](const ParameterSet& s) {
                 py::list items;
                 for (const ParamSpec& spec : parameterTable())
                     items.append(py::make_tuple(spec.name, parameterValue(s.values, spec)));
                 return items;
             },
             "(name, value) of every row, in the table's order.")
        .def("to_dict",
             [](const ParameterSet& s) {
                 py::dict d;
                 for (const ParamSpec& spec : parameterTable()) d[spec.name] = parameterValue(s.values, spec);
                 return d;
             },
             "Every row as a plain dict.")
        .def("copy", [](const ParameterSet& s) { return s; }, "An independent copy of the set.")
        .def("check", [](const ParameterSet& s) { validate(s.values); },
             "Checks the rules across rows (ranges, mu_k <= mu, offsets inside the shell); ValueError naming the rule.")
        .def_property_readonly("preset", [](const ParameterSet& s) { return s.presetName; },
                               "The preset the set came from (a session and a sweep record it).")
        .def("__repr__", &parametersRepr);

    m.def("preset", [](const std::string& name) { return ParameterSet{presetParameters(presetNamed(name)), name}; },
          py::arg("name"), R"(The parameter set of a preset ("case1", "case2", "case3", "free", or a lab's own
installed in share/gyrosphere/presets); KeyError naming the allowed ones otherwise.)");
    m.def("presets",
          [] {
              return dictsOf(presets(), [](const Preset& p, py::dict& d) {
                  d["name"] = p.name;
                  d["title"] = p.title;
                  d["look_for"] = p.lookFor;
                  d["duration"] = p.duration;
              });
          },
          "Every preset: a dict of name, title, look_for (what it shows) and duration (s, its suggested run length).");
    m.def("parameter_table",
          [] { return dictsOf(parameterTable(), &rowDict); },
          R"(The parameter table, one dict per row: name, symbol, unit, default, min, max, min_exclusive,
allowed (in words), description, words, group, and applies ("live": it may change while a run
goes, Simulation.set; "reset": only at the start).)");
    m.def("run_settings_table",
          [] {
              return dictsOf(runSettingTable(), [](const RunSettingSpec& spec, py::dict& d) {
                  d["name"] = spec.name;
                  d["option"] = spec.option;
                  d["unit"] = spec.unit;
                  d["default"] = spec.defaultValue;
                  d["allowed"] = allowedText(spec);
                  d["description"] = spec.description;
              });
          },
          "The run settings' table (stepper, rtol, atol, dt, sample_dt, duration): name, option, unit, default, allowed, description.");
}

}  // namespace gyro::python
