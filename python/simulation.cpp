// Simulation for Python: the program's Simulation, run to times a script chooses, with live
// changes recorded as a session's timeline, and controllers written in Python.
#include "bindings.h"
#include "observation.h"

#include "app/cli/runsummary.h"
#include "core/files/presets.h"
#include "core/physics/runsettings.h"

#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <QJsonDocument>

#include <chrono>
#include <cmath>
#include <optional>
#include <stdexcept>

namespace gyro::python {

namespace {

class PythonSimulation;

// A sampled controller whose law is a Python function: fn(t, obs) -> three case-frame torques
// (N m), held until the next sample instant.
class PythonController final : public control::Controller {
public:
    PythonController(PythonSimulation& owner, double period) : m_owner(owner), m_period(period) {}
    double samplePeriod() const override { return m_period; }
    Vec3 torque(const control::Observation&) const override { return m_held; }
    Vec3 sample(const control::Observation& o) override;

private:
    PythonSimulation& m_owner;
    double m_period;  // s
    Vec3 m_held = Vec3::Zero();
};

class PythonSimulation {
public:
    PythonSimulation(const ParameterSet& params, const SimulationSettings& settings) {
        validate(params.values);
        m_run.presetName = params.presetName;
        m_run.start = params.values;
        m_run.settings = settings;
        m_sim = std::make_unique<Simulation>(params.values, settings);
        m_meter.emplace(params.values);
    }

    py::object advanceTo(double t) {
        usable();
        if (!(std::isfinite(t) && t >= m_time))
            throw py::value_error("t = " + formatNumber(t) + " s is not allowed: the run is at " + formatNumber(m_time) +
                                  " s, and goes on to a later time");
        validate(m_run.settings, t);
        Record record;
        // The samples to come (a run that stops early takes fewer); past a million the columns grow.
        record.reserve(static_cast<std::size_t>(std::min(1e6, (t - m_time) / m_run.settings.sampleInterval)) + 2);
        const auto start = std::chrono::steady_clock::now();
        run([&](const Simulation::SampleSink& sink) { m_sim->advanceLanding(t, sink); }, record);
        m_time = t;
        m_run.duration = t;
        // Every end of a part of the run is a step boundary; the session's replay lands there too
        // (a change with no assignment), so that it takes the very same steps.
        if (m_run.timeline.empty() || m_run.timeline.back().t != t)
            m_run.timeline.push_back(SessionChange{t, ChangeKind::Parameters, {}, {}});
        record.summaryJson = summary(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
        return wrapRecord(std::move(record));
    }

    void set(const std::string& name, const py::object& value) {
        usable();
        const ParamSpec& spec = rowNamed(name);
        if (spec.applies != Applies::Live)
            throw py::value_error("'" + name + "' applies only at a reset, so it cannot change while running");
        if (m_sim->status() != RunStatus::Running)
            throw py::value_error("the run has stopped (" + m_sim->stopReason() + "), so nothing can change in it");
        const Parameters before = m_sim->parameters();
        Parameters p = before;
        setParameter(p, spec.name, parameterText(value));
        std::string error;
        bool changed = false;
        callPython([&] { changed = m_sim->setParameters(p, &error); });
        if (!changed) throw InputError(error);
        std::vector<Assignment> differences = liveDifferences(before, p);
        if (differences.empty()) return;
        SessionChange change{m_time, ChangeKind::Parameters, std::move(differences), {}};
        // The landing recorded at the end of the last advance becomes this change.
        if (!m_run.timeline.empty() && m_run.timeline.back().t == m_time && m_run.timeline.back().assignments.empty())
            m_run.timeline.back() = std::move(change);
        else
            m_run.timeline.push_back(std::move(change));
    }

    void setController(const py::object& fn, double rate) {
        usable();
        if (!fn.is_none() && !(std::isfinite(rate) && rate > 0 && rate <= 1e6))
            throw py::value_error("rate = " + formatNumber(rate) + " is out of range (allowed: a number in (0, 1e6] Hz)");
        const double period = 1.0 / rate;
        if (fn.is_none()) {
            m_controller = py::none();
            callPython([&] { m_sim->useController({}); });
        } else if (PyCallable_Check(fn.ptr())) {
            m_controller = fn;
            m_observation.emplace();
            callPython([&] { m_sim->useController([this, period] { return std::make_unique<PythonController>(*this, period); }); });
        } else {
            // Three numbers: a constant torque, held by a controller of the program's own.
            if (!readTorque(fn.ptr(), m_constantTorque))
                throw py::type_error("the controller is a function fn(t, obs) -> three torques, or three torques (N m, case "
                                     "frame) held constant; not " + py::repr(fn).cast<std::string>());
            if (!m_constantTorque.allFinite())
                throw py::value_error("the constant torque " + py::repr(fn).cast<std::string>() + " is not finite");
            m_controller = fn;
            callPython([&] { m_sim->useController([this, period] { return std::make_unique<HeldTorque>(m_constantTorque, period); }); });
        }
        // The run starts again from t = 0 under the new law, with the set in force now.
        m_run.start = m_sim->parameters();
        m_time = 0;
        m_run.timeline.clear();
        m_run.duration = 0;
        m_meter.emplace(m_run.start);
    }

    Session session() const {
        if (!m_controller.is_none())
            throw std::runtime_error("a run with a Python controller has no session: a session records the parameters and their "
                                  "changes, and the controller's law is Python code that a session file cannot hold");
        return m_run;
    }

    py::dict state() {
        usable();
        const CsvRow row = csvRow(m_sim->sampleAt(m_time));
        py::dict d;
        for (std::size_t i = 0; i < kCsvColumns; ++i) d[csvColumns()[i].name] = row[i];
        return d;
    }

    double time() const { return m_time; }
    ParameterSet parameters() const { return ParameterSet{m_sim->parameters(), m_run.presetName}; }
    const char* status() const { return runStatusName(m_sim->status()); }

    // The Python error the run stopped on; the controller and the sink set it.
    void raisedInRun(py::error_already_set error) { m_pending.emplace(std::move(error)); }
    const py::object& controller() const { return m_controller; }
    ObservationObject& observation() { return *m_observation; }

private:
    void usable() const {
        if (!m_broken.empty()) throw std::runtime_error(m_broken);
        if (m_busy)
            throw std::runtime_error("the Simulation is running (called from another thread, or from its own controller), "
                                     "so it cannot be changed or asked now");
    }

    // Runs work with the GIL released; a Python error raised on the way (the controller's, or
    // Ctrl+C seen between samples) ends the run and is raised here.
    void run(const std::function<void(const Simulation::SampleSink&)>& work, Record& record) {
        SignalWatch watch(m_pending);
        const Simulation::SampleSink sink = [&](const Sample& s) {
            record.add(s);
            m_meter->add(s);
            watch();
        };
        callPython([&] {
            py::gil_scoped_release released;
            work(sink);
        });
    }

    // Runs work, which may call Python (the controller), and raises a Python error it ran into.
    void callPython(const std::function<void()>& work) {
        usable();
        m_busy = true;
        struct Done {
            bool& busy;
            ~Done() { busy = false; }
        } done{m_busy};
        try {
            work();
        } catch (const PythonRaised&) {
            m_broken = "the run stopped at t = " + formatNumber(m_sim->time()) +
                       " s on a Python error (raised then); make a new Simulation to run again";
            py::error_already_set error = std::move(*m_pending);
            m_pending.reset();
            throw error;
        }
    }

    std::string summary(double wall) {
        const app::RunDescription d{m_run, false, m_run.presetName, ""};
        const app::RunEnd end = app::runEndOf(*m_sim, m_time, wall);
        return QJsonDocument(app::summaryJson(d, *m_sim, m_meter->finish(*m_sim), end)).toJson(QJsonDocument::Compact).toStdString();
    }

    std::unique_ptr<Simulation> m_sim;
    Session m_run;                       // where the run started and every change since: session()
    std::optional<app::RunMeter> m_meter;  // the run's statistics since t = 0
    double m_time = 0;                   // s: the time the run was advanced to
    py::object m_controller = py::none();  // the function, the constant torque, or None
    std::optional<ObservationObject> m_observation;  // what a Python controller is called with
    Vec3 m_constantTorque = Vec3::Zero();  // N m, case frame: a constant controller's torque
    std::optional<py::error_already_set> m_pending;
    std::string m_broken;                // why the run cannot go on; "" while it can
    bool m_busy = false;                 // a call runs it (the GIL may be released meanwhile)
};

Vec3 PythonController::sample(const control::Observation& o) {
    py::gil_scoped_acquire gil;
    try {
        ObservationObject& obs = m_owner.observation();
        PyObject* args[] = {nullptr, nullptr, nullptr};
        args[2] = obs.update(o);
        args[1] = obs.time();
        // args[0] is scratch space the callee may use (PY_VECTORCALL_ARGUMENTS_OFFSET).
        const py::object out = py::reinterpret_steal<py::object>(
            PyObject_Vectorcall(m_owner.controller().ptr(), args + 1, 2 | PY_VECTORCALL_ARGUMENTS_OFFSET, nullptr));
        if (!out) throw py::error_already_set();
        m_held = returnedTorque(out.ptr(), o.t);
        return m_held;
    } catch (py::error_already_set& e) {
        m_owner.raisedInRun(std::move(e));
        throw PythonRaised{};
    }
}

}  // namespace

void bindSimulation(py::module_& m) {
    const SimulationSettings defaults;
    m.def("_cpp_run_seconds", [defaults](const ParameterSet& params, double duration, const std::string& stepper, double rtol,
                                 double atol, double sampleDt) {
              const SimulationSettings settings = runSettings(stepper, rtol, atol, defaults.integrator.dt, sampleDt);
              validate(params.values);
              py::gil_scoped_release released;
              const auto start = std::chrono::steady_clock::now();
              Simulation sim(params.values, settings);
              long samples = 0;
              sim.advanceTo(duration, [&](const Sample&) { ++samples; });
              return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
          },
          py::arg("params"), py::arg("duration"), py::arg("stepper") = stepperName(defaults.integrator.stepper),
          py::arg("rtol") = defaults.integrator.rtol, py::arg("atol") = defaults.integrator.atol,
          py::arg("sample_dt") = defaults.sampleInterval,
          "For the bench: wall seconds of the same run in C++ in this process (the samples counted, not kept), "
          "as bench/bench.cpp times the reference cases.");
    py::class_<PythonSimulation>(m, "Simulation", R"(One run of the robot, advanced to the times a script chooses.

    sim = gyrosphere.Simulation(gyrosphere.preset("case2"))
    res = sim.run(2.0)            # 2 s of simulated time: a Result
    sim.set("mu", 0.2)            # a live change at t = 2 s
    more = sim.advance_to(4.0)    # on to t = 4 s
    sim.session().save("run.json")  # replays this very run: gyrosphere --headless --session run.json

The run settings are checked by the program's run-settings table (run_settings_table()), a
refused one with its ValueError. Each call returns the samples it made (at the multiples of
sample_dt) as a Result; the run's integration steps are those of one uninterrupted run, except
that each call's end is a step boundary, which the session records (a change with no
assignment) so that its replay takes the very same steps. Runs release the GIL; Ctrl+C stops
one with KeyboardInterrupt (the Simulation cannot go on after it).)")
        .def(py::init([](const ParameterSet& params, const std::string& stepper, double rtol, double atol, double dt,
                         double sampleDt) {
                 return std::make_unique<PythonSimulation>(params, runSettings(stepper, rtol, atol, dt, sampleDt));
             }),
             py::arg("params"), py::arg("stepper") = stepperName(defaults.integrator.stepper),
             py::arg("rtol") = defaults.integrator.rtol, py::arg("atol") = defaults.integrator.atol,
             py::arg("dt") = defaults.integrator.dt, py::arg("sample_dt") = defaults.sampleInterval,
             R"(A run of the set params (a Parameters, checked whole) with the stepper ("dopri5", "rkck54",
"rkf78", "bulirsch_stoer", "rk4"), its tolerances rtol and atol, dt (s: rk4's step, the adaptive
steppers' first trial) and sample_dt (s between samples).)")
        .def("advance_to", &PythonSimulation::advanceTo, py::arg("t"),
             "Runs on to the simulated time t (s); returns the samples taken on the way (t itself included when it is a sample instant).")
        .def("run", [](PythonSimulation& s, double duration) { return s.advanceTo(s.time() + duration); }, py::arg("duration"),
             "Runs on for `duration` s of simulated time (from t = 0 on a new Simulation); returns the samples as a Result.")
        .def("set", &PythonSimulation::set, py::arg("name"), py::arg("value"),
             R"(Changes a live row now, at sim.time, as a slider in the window does: checked by the row's rule
and the whole set's (ValueError with the program's message), recorded in the session.)")
        .def("set_controller", &PythonSimulation::setController, py::arg("fn"), py::arg("rate") = 200.0,
             R"(Drives the motor by fn(t, obs) -> (tau_x, tau_y, tau_z), N m in the case frame a^(2), called
`rate` times a second (Hz) with the torque held in between: every sample instant is a boundary
of the integration's segments, so the run stays exact. obs is a gyrosphere.Observation, a dict
whose keys are also attributes (obs.position is obs["position"]), of what the robot senses
(core/control/controller.h's Observation): t (s), shell_attitude and case_attitude (Euler
parameters, scalar first), case_frame (3x3, case-frame components to inertial ones), position
(m), velocity (m/s), shell_rate and case_rate (rad/s, inertial), gyro_spin_rate (rad/s). It is
one object updated in place at every call, its arrays read-only: copy what you keep. fn may
also be three numbers: a constant torque held by the program's own sampled controller (what a
Python function returning them does, without the call). The model clips the torque like any
controller's. An exception in fn stops the run and is raised again with its traceback. The run
starts again from t = 0; fn None gives the motor back to the parameters' controller.)")
        .def("session", &PythonSimulation::session,
             "The session of the run so far: start, settings, duration (sim.time) and every change; replay() or the command line reproduces it to the bit.")
        .def_property_readonly("state", &PythonSimulation::state, "The state at sim.time: a dict of the CSV's columns.")
        .def_property_readonly("time", &PythonSimulation::time, "s, the simulated time the run was advanced to.")
        .def_property_readonly("parameters", &PythonSimulation::parameters, "A copy of the parameter set in force now.")
        .def_property_readonly("status", &PythonSimulation::status,
                               "How the run stands, as its summary says it: \"finished\" (so far), \"lift_off\" or \"integrator_failure\".");
}

}  // namespace gyro::python
