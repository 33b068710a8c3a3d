// Sweeps for Python: the program's own plan and runner (gridPlan, runPlan: every run in parallel
// threads, its files in the sweep's folder), and sweep.csv read back as NumPy columns.
#include "bindings.h"

#include "app/cli/headless.h"
#include "app/cli/sweep.h"
#include "core/physics/runsettings.h"
#include "core/files/fileio.h"
#include "core/files/presets.h"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <filesystem>
#include <sstream>

namespace gyro::python {

namespace {

py::dict readSweep(const std::string& dir) {
    namespace fs = std::filesystem;
    const std::string table = (fs::path(dir) / "sweep.csv").string();
    std::vector<std::string> header;
    std::vector<std::vector<std::string>> cells;
    readLines(QString::fromStdString(table), 1 << 20, [&](std::string_view line, bool) {
        std::vector<std::string> row = csvCells(std::string(line));
        if (header.empty()) {
            header = std::move(row);
            cells.resize(header.size());
            return true;
        }
        if (row.size() != header.size())
            throw InputError(table + ": a row has " + std::to_string(row.size()) + " cells, the header " +
                             std::to_string(header.size()));
        for (std::size_t i = 0; i < row.size(); ++i) cells[i].push_back(std::move(row[i]));
        return true;
    });
    py::dict columns;
    for (std::size_t i = 0; i < header.size(); ++i) {
        // A column of numbers (an empty cell is none: NaN) is a float array, any other a list of texts.
        std::vector<double> numbers;
        bool numeric = true;
        for (const std::string& c : cells[i]) {
            double v = NAN;
            if (!c.empty() && parseDecimal(c, v) != NumberText::Number) {
                numeric = false;
                break;
            }
            numbers.push_back(v);
        }
        if (numeric)
            columns[py::str(header[i])] = py::array_t<double>(numbers.size(), numbers.data());
        else
            columns[py::str(header[i])] = py::array(py::cast(cells[i]));
    }
    py::list runs;
    if (!header.empty() && header[0] == "run")
        for (const std::string& name : cells[0]) {
            py::dict files;
            files["run"] = name;
            files["csv"] = (fs::path(dir) / (name + ".csv")).string();
            files["session"] = (fs::path(dir) / (name + ".session.json")).string();
            runs.append(files);
        }
    py::dict out;
    out["columns"] = columns;
    out["runs"] = runs;
    out["table"] = table;
    out["plan"] = (fs::path(dir) / "plan.json").string();
    return out;
}

}  // namespace

void bindSweeps(py::module_& m) {
    const SimulationSettings defaults;
    m.def(
        "sweep",
        [](const std::optional<py::dict>& axes, const std::optional<py::dict>& samples, long runs, std::uint64_t seed,
           const std::string& preset, const std::optional<ParameterSet>& parameters, std::optional<double> duration, int jobs,
           const std::string& outDir, bool resume, const std::string& stepper, double rtol, double atol, double dt,
           double sampleDt) {
            if (outDir.empty()) throw py::value_error("out_dir: the sweep's folder must be given");
            if (axes.has_value() == samples.has_value())
                throw py::value_error("give the axes of a grid or the samples of a seeded random plan, one of them");
            // A set of the user's own keeps its preset's name, which need not be a preset's.
            const Preset* named = parameters ? findPreset(parameters->presetName) : &presetNamed(preset);
            const std::string presetName = parameters ? parameters->presetName : preset;
            const Parameters base = parameters ? parameters->values : presetParameters(*named);
            const double runDuration = duration ? *duration : (named ? named->duration : 10.0);
            const SimulationSettings settings = runSettings(stepper, rtol, atol, dt, sampleDt);
            validate(settings, runDuration);
            app::SweepPlan plan;
            if (axes) {
                std::vector<app::SweepAxis> list;
                for (const auto& [name, values] : *axes) {
                    app::SweepAxis axis{name.cast<std::string>(), {}};
                    for (const py::handle v : values) axis.values.push_back(v.cast<double>());
                    list.push_back(std::move(axis));
                }
                plan = app::gridPlan(presetName, base, settings, runDuration, std::move(list));
            } else {
                if (runs < 1 || runs > app::kMaxSweepRuns) {
                    std::string message = "runs = ";
                    message += std::to_string(runs);
                    message += " is not allowed: a whole number of runs from 1 to the most a sweep may have, ";
                    message += std::to_string(app::kMaxSweepRuns);
                    throw py::value_error(message);
                }
                // Each sample as --sample's text: "mu=0.3:0.8", "R2=sphere:0:0.007".
                std::vector<app::SampleSpec> specs;
                for (const auto& [name, spec] : *samples) {
                    std::string text = name.cast<std::string>() + "=";
                    if (py::isinstance<py::str>(spec)) {
                        text += spec.cast<std::string>();
                    } else {
                        bool first = true;
                        for (const py::handle part : spec) {
                            text += (first ? "" : ":") + parameterText(part);
                            first = false;
                        }
                    }
                    specs.push_back(app::parseSample(text));
                }
                plan = app::samplePlan(presetName, base, settings, runDuration, std::move(specs), static_cast<std::size_t>(runs), seed);
            }
            app::SweepOptions options;
            options.outDir = outDir;
            options.jobs = jobs;
            options.resume = resume;
            std::ostringstream out, err;
            int code = 0;
            {
                py::gil_scoped_release released;
                code = app::runPlan(plan, options, out, err);
            }
            if (app::sweepInterrupted()) {
                PyErr_SetNone(PyExc_KeyboardInterrupt);
                throw py::error_already_set();
            }
            if (code == app::kExitBadInput) throw InputError(err.str());
            if (code == app::kExitIoFailure) throw IoError(err.str());
            return readSweep(outDir);
        },
        py::arg("axes") = py::none(), py::kw_only(), py::arg("samples") = py::none(), py::arg("runs") = 0,
        py::arg("seed") = 1,
        py::arg("preset") = "case2", py::arg("parameters") = py::none(),
        py::arg("duration") = py::none(), py::arg("jobs") = 0, py::arg("out_dir") = "", py::arg("resume") = false,
        py::arg("stepper") = stepperName(defaults.integrator.stepper), py::arg("rtol") = defaults.integrator.rtol,
        py::arg("atol") = defaults.integrator.atol, py::arg("dt") = defaults.integrator.dt,
        py::arg("sample_dt") = defaults.sampleInterval,
        R"(Runs a sweep as `gyrosphere --headless --sweep` (or --sample) does, with the program's own runner:
`jobs` runs at a time in threads (0: one per core), the GIL released meanwhile.

    gyrosphere.sweep({"K1": [0.5, 1, 2], "mu": [0.2, 0.8]}, preset="case2", duration=2, jobs=2,
                     out_dir="k1-mu")
    gyrosphere.sweep(samples={"mu": (0.3, 0.8), "R2": ("sphere", 0, 0.007)}, runs=50, seed=7,
                     preset="case3", duration=20, out_dir="offsets")

axes maps a row's name to its values, every combination a run (the first axis varies slowest);
or samples maps a row's name to what a seeded random plan draws for each of `runs` runs, as
--sample reads it: (FROM, TO) uniform, ("sphere", FROM, TO) a vector of random direction in
space with a length uniform in [FROM, TO], ("circle", FROM, TO) in the floor's plane (or the
text "sphere:0:0.007"); the same seed gives the same runs on every machine. The base set is the
preset's, or `parameters` (a Parameters); duration defaults to the preset's. Every run is checked
before any starts (ValueError naming the first refused). out_dir gets, for each run, run-NNN.csv
and run-NNN.session.json, then sweep.csv and plan.json (docs/user/sweeps.md); resume=True keeps
the finished runs of an interrupted sweep. Returns read_sweep(out_dir). A run that stops early (a
lift-off) is a row with its status; Ctrl+C keeps the finished runs and raises KeyboardInterrupt.)");
    m.def("read_sweep", &readSweep, py::arg("dir"),
          R"(Reads a sweep's folder: a dict with "columns" (sweep.csv's columns by name: numbers as NumPy
float arrays, an empty cell NaN; texts such as run and status as arrays of str), "runs" (for each
row its run name and the paths of its CSV and session file), "table" and "plan" (the paths of
sweep.csv and plan.json).)");
}

}  // namespace gyro::python
