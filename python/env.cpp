// gyrosphere.Env: the goal task, step by step, in the shape of the Gymnasium API (reset, step,
// observation_space, action_space) without depending on it. The action is the motor torque,
// held over a control period by the program's own sampled controller; the integration is the
// program's Simulation, so an episode is as exact as a headless run at the Env's tolerance.
#include "bindings.h"
#include "observation.h"

#include "app/cli/draws.h"
#include "core/physics/model.h"
#include "core/physics/simulation.h"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cmath>
#include <cstdint>
#include <optional>
#include <random>

namespace gyro::python {

namespace {

// The program's own generator (the random plans' draws), and the draws a Box samples from it.
class Draws : public app::Draws {
public:
    using app::Draws::Draws;
    double normal() {  // Box-Muller: one standard normal draw from two uniform ones
        const double u = 1.0 - uniform(), v = uniform();
        return std::sqrt(-2.0 * std::log(u)) * std::cos(2 * M_PI * v);
    }
    double exponential() { return -std::log(1.0 - uniform()); }
};

std::uint64_t seedOf(const py::object& seed) {
    if (seed.is_none()) return (static_cast<std::uint64_t>(std::random_device{}()) << 32) ^ std::random_device{}();
    const long long s = seed.cast<long long>();
    if (s < 0) throw py::value_error("seed = " + std::to_string(s) + " is not allowed (allowed: a whole number >= 0, or None)");
    return static_cast<std::uint64_t>(s);
}

py::array_t<double> arrayOf(const std::vector<double>& v) {
    py::array_t<double> a(static_cast<py::ssize_t>(v.size()));
    std::copy(v.begin(), v.end(), a.mutable_data());
    return a;
}

// A box of real vectors, low <= x <= high componentwise (Gymnasium's Box, float64): its bounds,
// shape and dtype, and seeded samples.
class Box {
public:
    Box(std::vector<double> low, std::vector<double> high) : m_low(std::move(low)), m_high(std::move(high)) {}

    py::array_t<double> low() const { return arrayOf(m_low); }
    py::array_t<double> high() const { return arrayOf(m_high); }
    py::tuple shape() const { return py::make_tuple(m_low.size()); }
    std::size_t size() const { return m_low.size(); }

    py::list seed(const py::object& seed) {
        const std::uint64_t s = seedOf(seed);
        m_draws = Draws(s);
        return py::cast(std::vector<std::uint64_t>{s});
    }

    // Uniform over a bounded component; a normal draw where unbounded both ways; a shifted
    // exponential where bounded on one side only (as Gymnasium's Box samples).
    py::array_t<double> sample() {
        py::array_t<double> a(static_cast<py::ssize_t>(m_low.size()));
        double* x = a.mutable_data();
        for (std::size_t i = 0; i < m_low.size(); ++i) {
            const bool lo = std::isfinite(m_low[i]), hi = std::isfinite(m_high[i]);
            if (lo && hi) x[i] = std::min(m_low[i] + (m_high[i] - m_low[i]) * m_draws.uniform(), m_high[i]);
            else if (lo) x[i] = m_low[i] + m_draws.exponential();
            else if (hi) x[i] = m_high[i] - m_draws.exponential();
            else x[i] = m_draws.normal();
        }
        return a;
    }

    bool contains(const py::object& value) const {
        const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(value);
        if (!a) {
            PyErr_Clear();
            return false;
        }
        if (a.ndim() != 1 || static_cast<std::size_t>(a.size()) != m_low.size()) return false;
        for (std::size_t i = 0; i < m_low.size(); ++i)
            if (!(a.data()[i] >= m_low[i] && a.data()[i] <= m_high[i])) return false;
        return true;
    }

    std::string repr() const {
        const auto text = [](const std::vector<double>& v) {
            std::string s = "[";
            for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + formatNumber(v[i]);
            return s + "]";
        };
        return "Box(low=" + text(m_low) + ", high=" + text(m_high) + ", shape=(" + std::to_string(m_low.size()) +
               ",), dtype=float64)";
    }

private:
    std::vector<double> m_low, m_high;
    Draws m_draws{0};
};

// The goal task's settings, each checked when the Env is made.
struct GoalTask {
    double controlPeriod = 0.01;  // s: one step, the action held over it
    double maxTime = 20;          // s: an episode is truncated here
    double goalMin = 0.5, goalMax = 2.0;  // m: the goal's distance from the start
    double goalRadius = 0.05;     // m: arrived within this distance ...
    double goalSpeed = 0.05;      // m/s: ... at under this speed
    double tauMax = 1.0;          // N m: each action component clipped to [-tau_max, tau_max]
    double actionCost = 0.01;     // 1/s: the effort's weight in the reward
    double arrivalReward = 1.0;
    double failurePenalty = 1.0;  // the run stopped: lift-off, or no integration any more
};

void checkRange(const char* name, double value, double lo, double hi, const char* unit) {
    if (!(std::isfinite(value) && value >= lo && value <= hi))
        throw py::value_error(std::string(name) + " = " + formatNumber(value) + " is out of range (allowed: a number in [" +
                              formatNumber(lo) + ", " + formatNumber(hi) + "]" + (*unit ? " " : "") + unit + ")");
}

class PythonEnv {
public:
    PythonEnv(const std::string& task, ParameterSet params, const GoalTask& goal, const SimulationSettings& settings,
              const py::object& tauMax)
        : m_task(goal) {
        if (task != "goal") throw py::value_error("task = '" + task + "' is not allowed (allowed: goal)");
        checkRange("control_period", goal.controlPeriod, 1e-4, 1, "s");
        checkRange("max_time", goal.maxTime, goal.controlPeriod, 1e5, "s");
        if (!(goal.goalMin > 0 && goal.goalMin <= goal.goalMax && goal.goalMax <= 100))
            throw py::value_error("goal_distance = (" + formatNumber(goal.goalMin) + ", " + formatNumber(goal.goalMax) +
                                  ") is not allowed (allowed: 0 < low <= high <= 100 m)");
        checkRange("goal_radius", goal.goalRadius, 1e-6, 10, "m");
        checkRange("goal_speed", goal.goalSpeed, 1e-6, 10, "m/s");
        checkRange("action_cost", goal.actionCost, 0, 1e6, "1/s");
        checkRange("arrival_reward", goal.arrivalReward, 0, 1e6, "");
        checkRange("failure_penalty", goal.failurePenalty, 0, 1e6, "");
        // The torque limit: the one given (the parameter table's rule for tau_max), else the set's
        // own when it has one, else 1 N m; the model clips to it too.
        if (!tauMax.is_none()) setParameter(params.values, "tau_max", parameterText(tauMax));
        else if (params.values.tau_max >= kNoTorqueLimit) params.values.tau_max = goal.tauMax;
        m_task.tauMax = params.values.tau_max;
        validate(params.values);
        m_preset = params.presetName;
        SimulationSettings s = settings;
        s.sampleInterval = goal.controlPeriod;
        s.energyLedger = false;  // the physics is the same to the bit without it (test_ledger)
        m_sim = std::make_unique<Simulation>(params.values, s);
        const double period = goal.controlPeriod;
        m_sim->useController([this, period] { return std::make_unique<HeldTorque>(m_action, period); });
        std::vector<double> low{-INFINITY, -INFINITY}, high{INFINITY, INFINITY};
        for (const ObservationField& f : observationFields())
            for (int i = 0; i < f.size; ++i) {
                low.push_back(-f.bound);
                high.push_back(f.bound);
            }
        m_observationSpace.emplace(low, high);
        m_actionSpace.emplace(std::vector<double>(3, -m_task.tauMax), std::vector<double>(3, m_task.tauMax));
    }

    py::tuple reset(const py::object& seed, const py::object& options) {
        if (!seed.is_none() || !m_seeded) {
            m_draws = Draws(seedOf(seed));
            m_seeded = true;
        }
        const double bearing = 2 * M_PI * m_draws.uniform();
        const double distance = m_task.goalMin + (m_task.goalMax - m_task.goalMin) * m_draws.uniform();
        m_action = Vec3::Zero();
        m_sim->reset();
        const Vec3 start = vec3At(m_sim->state(), idx::r0);
        m_goal = {start.x() + distance * std::cos(bearing), start.y() + distance * std::sin(bearing)};
        if (!options.is_none()) {
            const py::dict o = options.cast<py::dict>();
            for (const auto& [key, value] : o) {
                const std::string name = py::str(key);
                if (name != "goal") throw py::value_error("reset option '" + name + "' is not known (allowed: goal)");
                const auto g = value.cast<std::vector<double>>();
                if (g.size() != 2 || !std::isfinite(g[0]) || !std::isfinite(g[1]))
                    throw py::value_error("reset option goal = " + py::repr(value).cast<std::string>() +
                                          " is not allowed (allowed: two finite numbers, x and y in m)");
                m_goal = {g[0], g[1]};
            }
        }
        m_steps = 0;
        m_ended = false;
        m_distance = distanceToGoal(m_sim->state());
        py::dict info;
        info["t"] = 0.0;
        info["goal"] = py::make_tuple(m_goal[0], m_goal[1]);
        info["distance"] = m_distance;
        return py::make_tuple(observation(m_sim->state(), 0.0), info);
    }

    py::tuple step(const py::handle& action) {
        if (m_steps < 0) throw std::runtime_error("reset() starts an episode: call it before step()");
        if (m_ended) throw std::runtime_error("the episode has ended (terminated or truncated): call reset() to start another");
        Vec3 a;
        if (!readTorque(action.ptr(), a))
            throw py::type_error("the action is three motor torques (N m, case frame), not " + py::repr(action).cast<std::string>());
        if (!a.allFinite()) throw py::value_error("the action " + py::repr(action).cast<std::string>() + " is not finite");
        m_action = control::clipTorque(a, m_task.tauMax);
        const bool clipped = m_action != a;
        const double tNext = static_cast<double>(m_steps + 1) * m_task.controlPeriod;
        {
            py::gil_scoped_release released;
            m_sim->resampleController();
            m_sim->advanceLanding(tNext, nullptr);
        }
        ++m_steps;
        const bool stopped = m_sim->status() != RunStatus::Running;
        const double t = stopped ? m_sim->endTime() : tNext;
        const State x = stopped ? m_sim->sampleAt(t).x : m_sim->state();
        const double distance = distanceToGoal(x);
        const double speed = std::hypot(x[idx::v], x[idx::v + 1]);
        const bool arrived = distance < m_task.goalRadius && speed < m_task.goalSpeed;
        double reward = (m_distance - distance) - m_task.actionCost * m_task.controlPeriod * (m_action / m_task.tauMax).squaredNorm();
        if (arrived) reward += m_task.arrivalReward;
        if (stopped) reward -= m_task.failurePenalty;
        m_distance = distance;
        const bool terminated = arrived || stopped;
        const bool truncated = !terminated && tNext >= m_task.maxTime - 1e-12 * m_task.maxTime;
        m_ended = terminated || truncated;
        py::dict info;
        info["t"] = t;
        info["distance"] = distance;
        info["speed"] = speed;
        info["clipped"] = clipped;
        if (stopped) info["stop"] = m_sim->stopReason();
        return py::make_tuple(observation(x, t), reward, terminated, truncated, info);
    }

    const Box& observationSpace() const { return *m_observationSpace; }
    Box& observationSpaceMut() { return *m_observationSpace; }
    Box& actionSpaceMut() { return *m_actionSpace; }
    py::tuple goal() const { return py::make_tuple(m_goal[0], m_goal[1]); }
    double time() const { return std::max<long>(m_steps, 0) * m_task.controlPeriod; }
    ParameterSet parameters() const { return ParameterSet{m_sim->parameters(), m_preset}; }
    const GoalTask& task() const { return m_task; }

private:
    double distanceToGoal(const State& x) const { return std::hypot(m_goal[0] - x[idx::r0], m_goal[1] - x[idx::r0 + 1]); }

    py::array_t<double> observation(const State& x, double t) const {
        py::array_t<double> a(2 + kObservationValues);
        double* out = a.mutable_data();
        out[0] = m_goal[0] - x[idx::r0];
        out[1] = m_goal[1] - x[idx::r0 + 1];
        writeObservation(Model::observe(x, t), out + 2);
        return a;
    }

    GoalTask m_task;
    std::string m_preset;
    std::unique_ptr<Simulation> m_sim;
    Vec3 m_action = Vec3::Zero();  // N m, case frame, clipped: held over the step
    Draws m_draws;
    bool m_seeded = false;
    std::array<double, 2> m_goal{0, 0};  // m, on the floor
    double m_distance = 0;  // m, to the goal at the last step's end
    long m_steps = -1;      // steps of this episode; -1 before the first reset
    bool m_ended = false;
    std::optional<Box> m_observationSpace, m_actionSpace;
};

// name -> slice of the observation vector, in its order.
py::dict observationLayout() {
    py::dict layout;
    layout["goal_offset"] = py::slice(0, 2, 1);
    for (const ObservationField& f : observationFields()) layout[f.name] = py::slice(2 + f.offset, 2 + f.offset + f.size, 1);
    return layout;
}

}  // namespace

void bindEnv(py::module_& m) {
    py::class_<Box>(m, "Box", R"(A box of real vectors, low <= x <= high componentwise (the shape of Gymnasium's Box).

low and high are float64 arrays (inf where a component is unbounded), shape a tuple, dtype
numpy.float64. sample() draws one vector from the space's own generator, seeded by seed(n):
uniform where a component is bounded, a normal draw where it is unbounded both ways, a shifted
exponential where bounded on one side. contains(x) says whether x lies in the box.)")
        .def(py::init<std::vector<double>, std::vector<double>>(), py::arg("low"), py::arg("high"))
        .def_property_readonly("low", &Box::low)
        .def_property_readonly("high", &Box::high)
        .def_property_readonly("shape", &Box::shape)
        .def_property_readonly("dtype", [](const Box&) { return py::dtype::of<double>(); })
        .def("seed", &Box::seed, py::arg("seed") = py::none(), "Seeds the generator of sample(); returns [seed].")
        .def("sample", &Box::sample, "A vector drawn from the space (float64 array).")
        .def("contains", &Box::contains, py::arg("x"))
        .def("__contains__", &Box::contains)
        .def("__repr__", &Box::repr);

    const GoalTask d;
    const SimulationSettings s;
    py::class_<PythonEnv>(m, "Env", R"(The goal task as a step-by-step environment: reset() and step() in the Gymnasium API's shape.

    env = gyrosphere.Env(task="goal")            # Case 3's robot, rtol 1e-8, a step of 10 ms
    obs, info = env.reset(seed=1)                # the goal drawn from the seed: info["goal"]
    obs, reward, terminated, truncated, info = env.step((0.0, 0.1, 0.0))

An episode starts the parameter set's run from t = 0 with the goal at a random bearing (uniform
in [0, 2 pi)) and distance (uniform in goal_distance, m) from the start, drawn from the Env's
generator (reset(seed=n) seeds it; seed None on the first reset takes one from the system).
An action is the motor's three torques on the case (N m, case frame a^(2)), clipped to
[-tau_max, tau_max] each and held over one control period (s): the program's own sampled
controller holds it, so a step is an exact segment of the run, integrated by `stepper` at
rtol and atol. The same seed and actions give the same episode to the bit.

Observation: a float64 vector, env.observation_layout names its slices: goal_offset (m, goal
minus position, x and y), then the fields of a controller's gyrosphere.Observation but t:
shell_attitude, case_attitude, case_frame (row-major), position, velocity, shell_rate,
case_rate, gyro_spin_rate. observation_space bounds them: attitudes and the frame in [-1, 1],
speeds within 1e4 m/s and rates within 1e5 rad/s (the run stops beyond them), goal_offset and
position unbounded.

Reward of a step: the distance to the goal it made good (m; d_before - d_after), less
action_cost * control_period * sum((tau_i / tau_max)^2), plus arrival_reward on arriving
(within goal_radius m of the goal at under goal_speed m/s: terminated), less failure_penalty
when the run stops (lift-off, or an integration that cannot go on: terminated, info["stop"]
says why). An episode that reaches max_time (s) is truncated. info: t (s), distance (m),
speed (m/s) and clipped (the action was clipped). docs/user/python.md is the manual.)")
        .def(py::init([](const std::string& task, const std::optional<ParameterSet>& params, double controlPeriod,
                         double maxTime, std::pair<double, double> goalDistance, double goalRadius, double goalSpeed,
                         const py::object& tauMax, double actionCost, double arrivalReward, double failurePenalty,
                         const std::string& stepper, double rtol, double atol, double dt) {
                 GoalTask g;
                 g.controlPeriod = controlPeriod;
                 g.maxTime = maxTime;
                 g.goalMin = goalDistance.first;
                 g.goalMax = goalDistance.second;
                 g.goalRadius = goalRadius;
                 g.goalSpeed = goalSpeed;
                 g.actionCost = actionCost;
                 g.arrivalReward = arrivalReward;
                 g.failurePenalty = failurePenalty;
                 ParameterSet p = params ? *params : ParameterSet{presetParameters(presetNamed("case3")), "case3"};
                 const double sampleDt = std::clamp(controlPeriod, 1e-4, 1.0);
                 return std::make_unique<PythonEnv>(task, p, g, runSettings(stepper, rtol, atol, dt, sampleDt), tauMax);
             }),
             py::arg("task") = "goal", py::arg("params") = py::none(), py::kw_only(),
             py::arg("control_period") = d.controlPeriod, py::arg("max_time") = d.maxTime,
             py::arg("goal_distance") = std::make_pair(d.goalMin, d.goalMax), py::arg("goal_radius") = d.goalRadius,
             py::arg("goal_speed") = d.goalSpeed, py::arg("tau_max") = py::none(), py::arg("action_cost") = d.actionCost,
             py::arg("arrival_reward") = d.arrivalReward, py::arg("failure_penalty") = d.failurePenalty,
             py::arg("stepper") = stepperName(s.integrator.stepper), py::arg("rtol") = 1e-8, py::arg("atol") = 1e-10,
             py::arg("dt") = s.integrator.dt,
             R"(The task ("goal"), the robot's parameter set (a Parameters; default preset("case3")), and the
task's settings: control_period (s, one step), max_time (s), goal_distance ((low, high), m),
goal_radius (m), goal_speed (m/s), tau_max (N m; default: the set's own limit, or 1 N m when it
has none; the parameter table's rule checks it), action_cost, arrival_reward, failure_penalty,
and the integration's stepper, rtol (default 1e-8), atol (1e-10) and dt (s, first trial step).)")
        .def("reset", &PythonEnv::reset, py::arg("seed") = py::none(), py::arg("options") = py::none(),
             R"(Starts an episode: (obs, info). seed (a whole number) seeds the goal's generator; options
{"goal": (x, y)} puts the goal there (m) instead of drawing it. info: t, goal, distance.)")
        .def("step", &PythonEnv::step, py::arg("action"),
             "Holds the action (three torques, N m, case frame; clipped to tau_max) over one control period: "
             "(obs, reward, terminated, truncated, info).")
        .def("close", [](PythonEnv&) {}, "Nothing to release (the Gymnasium API's close).")
        .def_property_readonly("observation_space", &PythonEnv::observationSpaceMut, py::return_value_policy::reference_internal)
        .def_property_readonly("action_space", &PythonEnv::actionSpaceMut, py::return_value_policy::reference_internal)
        .def_property_readonly_static("observation_layout", [](const py::object&) { return observationLayout(); },
                                      "name -> slice of the observation vector")
        .def_property_readonly("goal", &PythonEnv::goal, "m: the episode's goal on the floor, (x, y).")
        .def_property_readonly("time", &PythonEnv::time, "s: the episode's simulated time.")
        .def_property_readonly("parameters", &PythonEnv::parameters, "A copy of the robot's parameter set (tau_max the Env's).")
        .def_property_readonly("control_period", [](const PythonEnv& e) { return e.task().controlPeriod; }, "s")
        .def_property_readonly("max_time", [](const PythonEnv& e) { return e.task().maxTime; }, "s")
        .def_property_readonly("tau_max", [](const PythonEnv& e) { return e.task().tauMax; }, "N m")
        .def_property_readonly("unwrapped", [](const py::object& self) { return self; })
        .def_property_readonly("render_mode", [](const PythonEnv&) { return py::none(); })
        .def_property_readonly_static("metadata", [](const py::object&) {
            py::dict d;
            d["render_modes"] = py::list();
            return d;
        });
}

}  // namespace gyro::python
