// Properties of the core over many random runs: random valid parameter sets (from rest and
// rolling, sticking and slipping), each with random timed changes of every kind (parameters,
// controller, kick, manual drive, integrator), replayed as a session like the window's. For
// every run: no state is ever non-finite; every sample is at its exact time; a sticking
// contact holds its force inside the cone; and every stop says something true: a lift-off
// only where the model's own normal force has reached zero, an integrator failure only as the
// stiffness guard or chattering, never as a non-finite state.
//
// Seeded and reproducible: GYRO_PROPERTY_SEED=N runs only run N (its seed is printed on
// failure), GYRO_PROPERTY_RUNS=K sets the number of runs (default 1000).
#include "support.h"

#include "core/control/controllers.h"
#include "core/physics/session.h"

#include <QtTest>

#include <cstdio>
#include <cstdlib>
#include <random>
#include <sstream>

using namespace gyro;

namespace {

constexpr double kRunSeconds = 1.2;  // simulated, each run

struct Random {
    std::mt19937_64 engine;
    explicit Random(std::uint64_t seed) : engine(seed) {}
    double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(engine); }
    int below(int n) { return std::uniform_int_distribution<int>(0, n - 1)(engine); }
    bool chance(double p) { return uniform(0, 1) < p; }
};

// Any controller of the list: the paper's, the goal controller (with a random goal or path, since
// those rows are drawn too) and the baseline.
ControllerKind randomController(Random& rnd) {
    return static_cast<ControllerKind>(rnd.below(static_cast<int>(control::controllers().size())));
}

// A value for one row inside the slider's span (the range worth exploring); times inside the run.
std::string randomValue(Random& rnd, const ParamSpec& spec, double t0) {
    const std::string name = spec.name;
    double lo = spec.sliderMin, hi = spec.sliderMax;
    if (name == "t_d" || name == "impulse_start") lo = t0, hi = kRunSeconds;
    if (name == "impulse_t") hi = 0.5;
    if (name == "v_eps") lo = 1e-4;  // below it, rolling friction at rest is stiff enough to trip the guard
    const auto one = [&] { return formatNumber(rnd.uniform(lo, hi)); };
    switch (spec.kind) {
    case ParamKind::Scalar: return one();
    case ParamKind::Vector:
        if (spec.group == std::string("mass centres")) {
            // Most robots have their mass centres near the middle; some far off (lift-off).
            const double span = rnd.chance(0.8) ? 0.01 : hi;
            return formatNumber(rnd.uniform(-span, span)) + "," + formatNumber(rnd.uniform(-span, span)) + "," +
                   formatNumber(rnd.uniform(-span, span));
        }
        if (name == "goal") return one() + "," + one() + ",0";  // a point on the floor
        return one() + "," + one() + "," + one();
    case ParamKind::Diagonal: {
        // A body of revolution or close to one: the triangle inequalities then hold.
        const double base = rnd.uniform(lo, hi);
        return formatNumber(base * rnd.uniform(0.8, 1.2)) + "," + formatNumber(base * rnd.uniform(0.8, 1.2)) + "," +
               formatNumber(base * rnd.uniform(0.8, 1.6));
    }
    case ParamKind::Switch: return rnd.chance(0.7) ? "on" : "off";
    case ParamKind::Choice:
        if (name == "path") return control::pathKindNames()[static_cast<std::size_t>(rnd.below(4))];
        return controllerName(randomController(rnd));
    case ParamKind::List: {
        std::ostringstream points;
        points << one() << ',' << one();
        for (int i = rnd.below(4); i > 0; --i) points << ';' << one() << ',' << one();
        return points.str();
    }
    }
    return {};
}

// A valid set: each row drawn with probability p, the rest as the table has them.
Parameters randomSet(Random& rnd, bool live, const Parameters& from, double t0, double p) {
    for (int attempt = 0; attempt < 200; ++attempt) {
        Parameters q = from;
        for (const auto& spec : parameterTable()) {
            if (live && spec.applies != Applies::Live) continue;
            if (rnd.chance(p)) setParameter(q, spec.name, randomValue(rnd, spec, t0));
        }
        try {
            validate(q);
            return q;
        } catch (const InputError&) {
        }
    }
    return from;
}

SessionChange randomChange(Random& rnd, const Parameters& current, double t) {
    SessionChange c;
    c.t = t;
    Parameters next = current;
    switch (rnd.below(5)) {
    case 0:
        c.kind = ChangeKind::Parameters;
        next = randomSet(rnd, true, current, t, 0.2);
        break;
    case 1:
        c.kind = ChangeKind::Controller;
        next.controller = randomController(rnd);
        if (rnd.chance(0.5)) next.goal = Vec3(rnd.uniform(-2, 2), rnd.uniform(-2, 2), 0);
        try {
            validate(next);  // the goal controller's sample period may not suit the gains drawn before
        } catch (const InputError&) {
            next = current;
        }
        break;
    case 2:
        c.kind = ChangeKind::Kick;
        next.controller = ControllerKind::Impulse;
        next.impulse_start = t;
        if (rnd.chance(0.5))
            next.impulse = Vec3(rnd.uniform(-3, 3), rnd.uniform(-3, 3), rnd.uniform(-3, 3));
        break;
    case 3:
        c.kind = ChangeKind::ManualDrive;
        next.controller = ControllerKind::Feedback;
        next.w_d = Vec3(1.5 * (rnd.below(3) - 1), 1.5 * (rnd.below(3) - 1), 0);
        next.t_d = 1e6;
        break;
    default: {
        c.kind = ChangeKind::Integrator;
        const auto& names = stepperNames();
        c.integrator.stepper = names[static_cast<std::size_t>(rnd.below(static_cast<int>(names.size())))].first;
        const double tolerances[] = {1e-6, 1e-8, 1e-10};
        c.integrator.rtol = tolerances[rnd.below(3)];
        c.integrator.atol = c.integrator.rtol * 1e-2;
        c.integrator.dt = c.integrator.stepper == StepperKind::Rk4 ? (rnd.chance(0.5) ? 1e-3 : 5e-4) : 1e-3;
        return c;
    }
    }
    c.assignments = liveDifferences(current, next);
    return c;
}

std::string formatParameterSet(const Parameters& p) {
    std::string out;
    for (const auto& spec : parameterTable()) out += std::string(spec.name) + "=" + formatParameter(p, spec) + " ";
    return out;
}

struct Outcome {
    bool ok = true;
    std::string why;
    RunStatus status = RunStatus::Running;
    bool slipped = false;
    int goalSamples = 0;  // samples with the goal or the baseline controller in force
};

Outcome runOne(std::uint64_t seed) {
    Random rnd(seed);
    Session session;
    session.presetName = "free";
    session.start = randomSet(rnd, false, Parameters::defaults(), 0.0, 0.3);
    if (rnd.chance(0.3)) {  // a slippery floor: the drive and the kicks make it slip
        session.start.mu = rnd.uniform(0.02, 0.2);
        session.start.mu_k = rnd.uniform(0, session.start.mu);
    }
    if (rnd.chance(0.4)) {  // from motion: rolling at up to 5 rad/s
        session.start.w10_0 = Vec3(rnd.uniform(-5, 5), rnd.uniform(-5, 5), rnd.uniform(-1, 1));
        validate(session.start);
    }
    session.duration = kRunSeconds;
    Parameters current = session.start;
    const int changes = 1 + rnd.below(3);
    std::vector<double> times;
    for (int i = 0; i < changes; ++i) times.push_back(rnd.chance(0.15) ? 0.0 : rnd.uniform(0, kRunSeconds));
    std::sort(times.begin(), times.end());
    for (double t : times) {
        SessionChange c = randomChange(rnd, current, t);
        if (c.kind != ChangeKind::Integrator) {
            if (c.assignments.empty()) continue;
            for (const auto& [name, value] : c.assignments) setParameter(current, name, value);
        }
        session.timeline.push_back(c);
    }
    checkSession(session);
    if (std::getenv("GYRO_PROPERTY_VERBOSE")) {
        std::fprintf(stderr, "start: %s\n", formatParameterSet(session.start).c_str());
        for (const auto& c : session.timeline) {
            std::fprintf(stderr, "change at %.17g s, %s:", c.t, changeKindName(c.kind));
            for (const auto& [name, value] : c.assignments) std::fprintf(stderr, " %s=%s", name.c_str(), value.c_str());
            if (c.kind == ChangeKind::Integrator)
                std::fprintf(stderr, " %s rtol %g dt %g", stepperName(c.integrator.stepper), c.integrator.rtol, c.integrator.dt);
            std::fprintf(stderr, "\n");
        }
    }

    Outcome out;
    const auto fail = [&](const std::string& why) {
        if (out.ok) out.why = why;
        out.ok = false;
    };
    double expected = 0;
    double firstPull = -1, pull = 0;  // the first sample where the floor would pull
    Parameters inForce = session.start;
    std::size_t nextChange = 0;
    const auto sim = replaySession(session, [&](const Sample& s) {
        if (s.t != expected) fail("a sample at t = " + formatNumber(s.t) + " s instead of " + formatNumber(expected));
        expected = static_cast<double>(std::lround(s.t / 0.01) + 1) * 0.01;
        for (double v : s.x)
            if (!std::isfinite(v)) fail("a non-finite state at t = " + formatNumber(s.t) + " s");
        if (!std::isfinite(s.contact.normalForce) || !std::isfinite(s.contact.frictionForce.norm()))
            fail("a non-finite contact force at t = " + formatNumber(s.t) + " s");
        // The set in force at the sample (a change at t applies from t on).
        while (nextChange < session.timeline.size() && session.timeline[nextChange].t < s.t) {
            for (const auto& [name, value] : session.timeline[nextChange].assignments) setParameter(inForce, name, value);
            ++nextChange;
        }
        out.slipped = out.slipped || s.slipping;
        // The model clips every controller's torque to tau_max, per case-frame component.
        const double limit = inForce.tau_max >= kNoTorqueLimit ? INFINITY : inForce.tau_max;
        if (!(s.contact.motorTorque.cwiseAbs().maxCoeff() <= limit))
            fail("a motor torque of " + formatNumber(s.contact.motorTorque.cwiseAbs().maxCoeff()) + " N m past tau_max = " +
                 formatNumber(inForce.tau_max) + " N m at t = " + formatNumber(s.t) + " s");
        if (inForce.controller == ControllerKind::Goal || inForce.controller == ControllerKind::Baseline) ++out.goalSamples;
        if (!(s.contact.normalForce > -1e-9) && firstPull < 0) firstPull = s.t, pull = s.contact.normalForce;
        const double cone = inForce.mu * s.contact.normalForce;
        if (inForce.friction_sliding && !s.slipping && s.contact.frictionForce.norm() > cone * (1 + 1e-6) + 1e-9)
            fail("a sticking contact outside its cone at t = " + formatNumber(s.t) + " s: |lambda_Psi| = " +
                 formatNumber(s.contact.frictionForce.norm()) + " N > mu lambda_Phi = " + formatNumber(cone) + " N");
    });
    if (std::getenv("GYRO_PROPERTY_VERBOSE"))
        for (const Event& e : sim->events()) std::fprintf(stderr, "event at %.12f s: %s %s\n", e.t, eventName(e.kind), e.detail.c_str());
    out.status = sim->status();
    const std::string& reason = sim->stopReason();
    // The model covers the robot on the floor only: the floor pushes, never pulls, before the end.
    if (firstPull >= 0 && firstPull < sim->endTime())
        fail("a normal force of " + formatNumber(pull) + " N at t = " + formatNumber(firstPull) + " s while running");
    if (out.status == RunStatus::LiftOff) {
        // The model's own normal force at the stop and just before it.
        const double tStop = sim->endTime();
        const Parameters& p = sim->parameters();
        const double weight = (p.m1 + p.m2 + p.m3) * p.g;
        const Sample at = sim->sampleAt(tStop);
        // At a restart (t = 0 or a change) the force may be negative at once; inside a step
        // it is located where it reaches zero.
        const bool atRestart = reason.find("would be") != std::string::npos;
        if (!(atRestart ? at.contact.normalForce <= 0 : std::abs(at.contact.normalForce) <= 1e-6 * weight))
            fail("lift-off at t = " + formatNumber(tStop) + " s with the normal force still " +
                 formatNumber(at.contact.normalForce) + " N");
        const Sample before = sim->sampleAt(std::max(sim->previousStepTime(), tStop - 1e-6));
        if (!atRestart && !(before.contact.normalForce > at.contact.normalForce))
            fail("lift-off at t = " + formatNumber(tStop) + " s while the normal force was not falling to zero (" +
                 formatNumber(before.contact.normalForce) + " N just before)");
    } else if (out.status == RunStatus::IntegratorFailure) {
        const bool guard = reason.find("too stiff") != std::string::npos || reason.find("chattering") != std::string::npos;
        if (!guard) fail("an integrator failure: " + reason);
        out.why = reason;
    } else if (expected < kRunSeconds) {
        fail("the run ended at " + formatNumber(expected) + " s without a stop reason");
    }
    return out;
}

std::uint64_t envNumber(const char* name, std::uint64_t fallback) {
    const char* v = std::getenv(name);
    return v ? std::strtoull(v, nullptr, 10) : fallback;
}

}  // namespace

class TestProperties : public QObject {
    Q_OBJECT

private slots:
    void randomRunsKeepTheModelsPromises();
};

void TestProperties::randomRunsKeepTheModelsPromises() {
    const std::uint64_t runs = envNumber("GYRO_PROPERTY_RUNS", 1000);
    const std::uint64_t only = envNumber("GYRO_PROPERTY_SEED", 0);
    const std::uint64_t first = only ? only : 1, last = only ? only : runs;
    int liftOffs = 0, guards = 0, slipping = 0, failures = 0, goalRuns = 0;
    QElapsedTimer clock;
    clock.start();
    for (std::uint64_t seed = first; seed <= last; ++seed) {
        Outcome o;
        try {
            o = runOne(seed);
        } catch (const std::exception& e) {
            o.ok = false;
            o.why = std::string("an exception: ") + e.what();
        }
        liftOffs += o.status == RunStatus::LiftOff;
        guards += o.status == RunStatus::IntegratorFailure;
        if (o.ok && o.status == RunStatus::IntegratorFailure)
            qInfo("seed %llu stopped by a guard: %s", static_cast<unsigned long long>(seed), o.why.c_str());
        slipping += o.slipped;
        goalRuns += o.goalSamples > 0;
        if (!o.ok) {
            ++failures;
            qWarning("seed %llu (rerun with GYRO_PROPERTY_SEED=%llu): %s", static_cast<unsigned long long>(seed),
                     static_cast<unsigned long long>(seed), o.why.c_str());
        }
    }
    qInfo("%llu runs of %.1f s in %.1f s: %d slipped at some time, %d lifted off, %d stopped by the stiffness or "
          "chattering guard, %d ran the goal or the baseline controller, %d broke a property",
          static_cast<unsigned long long>(last - first + 1), kRunSeconds, clock.elapsed() * 1e-3, slipping, liftOffs,
          guards, goalRuns, failures);
    // The goal and baseline controllers are in the draw: a fair share of the runs has them.
    if (!only) QVERIFY2(goalRuns * 5 > static_cast<int>(last - first + 1), qPrintable(QString("%1 goal runs").arg(goalRuns)));
    QCOMPARE(failures, 0);
}

QTEST_APPLESS_MAIN(TestProperties)
#include "test_properties.moc"
