// Sessions for Python: read, written and replayed by the program's own code, so that a replay
// here gives the very samples `gyrosphere --headless --session FILE --csv` writes.
#include "bindings.h"

#include "app/cli/runsummary.h"
#include "core/files/sessionfile.h"

#include <pybind11/stl.h>

#include <QJsonDocument>

#include <chrono>

namespace gyro::python {

namespace {

py::list timelineList(const Session& s) {
    py::list out;
    for (const SessionChange& c : s.timeline) {
        py::dict d;
        d["t"] = c.t;
        d["kind"] = changeKindName(c.kind);
        py::dict set;
        for (const auto& [name, value] : c.assignments) set[py::str(name)] = value;
        d["set"] = set;
        out.append(d);
    }
    return out;
}

}  // namespace

void bindSessions(py::module_& m) {
    py::class_<Session>(m, "Session", R"(A session: where a run starts (preset, parameters, integrator, sample_dt), its duration and
the timeline of every change at its simulated time. The program's session files (docs/user:
sessions) hold exactly this; replay(session) reproduces the run to the bit.)")
        .def_property_readonly("preset", [](const Session& s) { return s.presetName; }, "The preset that names the run.")
        .def_property_readonly("parameters", [](const Session& s) { return ParameterSet{s.start, s.presetName}; },
                               "The parameter set at t = 0 (a copy).")
        .def_property_readonly("duration", [](const Session& s) { return s.duration; }, "s of simulated time the run covers.")
        .def_property_readonly("timeline", &timelineList,
                               "Every change: dicts of t (s), kind, and set (the rows changed, as text the parameter table reads).")
        .def("save",
             [](const Session& s, const std::string& path) {
                 WriteError error;
                 if (!writeFileAtomically(QString::fromStdString(path), sessionToJson(s, GYROSPHERE_VERSION), &error))
                     throw py::value_error(error.message);
             },
             py::arg("path"), "Writes the session file (replaced whole, or left as it was when writing fails).")
        .def("__repr__", [](const Session& s) {
            return "<gyrosphere.Session: preset '" + s.presetName + "', " + formatNumber(s.duration) + " s, " +
                   std::to_string(s.timeline.size()) + " changes>";
        });

    m.def("load_session",
          [](const std::string& path) {
              try {
                  return sessionFromJson(readFile(QString::fromStdString(path)));
              } catch (const InputError& e) {
                  throw InputError(path + ": " + e.what());
              }
          },
          py::arg("path"), "Reads a session file, checked as the command line checks it (ValueError naming the place in the file).");

    m.def("replay",
          [](const Session& session) {
              Record record;
              std::unique_ptr<Simulation> sim;
              const auto start = std::chrono::steady_clock::now();
              std::optional<py::error_already_set> interrupted;
              SignalWatch watch(interrupted);
              app::RunMeter meter(session);
              try {
                  py::gil_scoped_release released;
                  sim = replaySession(session, [&](const Sample& s) {
                      record.add(s);
                      meter.add(s);
                      watch();
                  });
              } catch (const PythonRaised&) {
                  throw std::move(*interrupted);
              }
              const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
              const app::RunDescription d{session, true, session.presetName, ""};
              const app::RunEnd end = app::runEndOf(*sim, session.duration, wall);
              record.summaryJson =
                  QJsonDocument(app::summaryJson(d, *sim, meter.finish(*sim), end)).toJson(QJsonDocument::Compact).toStdString();
              return wrapRecord(std::move(record));
          },
          py::arg("session"), R"(Replays the session as `gyrosphere --headless --session FILE` does: the same steps, every
change at its time; the Result's columns are, to the bit, those of the command line's --csv.)");
}

}  // namespace gyro::python
