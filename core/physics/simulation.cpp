#include "simulation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace gyro {

namespace {

constexpr double kEventTimeTolerance = 1e-12;  // s: bracket width at which an event is located
constexpr int kMaxEventsAtOneInstant = 50;     // more switches than this within 1e-9 s: chattering
constexpr double kNormDriftLimit = 1e-9;       // |p|, |q| drift that triggers a correction
// A run whose steps average below kMinMeanStep over kStiffWindow steps is stopped: the
// equations have become too stiff or too fast for explicit steppers (a tiny v_eps with a large
// mu_r, gains of 1000, a rotor at 1e4 rad/s under a tight rtol), and going on would take many
// minutes or hours. The window spans restarts (events, drift corrections, segment boundaries):
// a run that restarts every few steps is judged too. At the limit a run takes 5e4 steps per
// simulated second; a hard case's dopri5 step costs 30-40 us here, so up to 2 s of wall time per
// simulated second (case1 with a 100 N m impulse averages 7.7e-5 s and runs; with 300 N m,
// 1.6e-5 s and stops). rk4's smallest step (1e-4 s, the run-settings table) is above it.
constexpr long kStiffWindow = 20000;
constexpr double kMinMeanStep = 2e-5;  // s
// Rates and speeds beyond which the run has left any physical meaning (a rotor at 1e5 rad/s
// turns at a million rpm): the run stops there instead of integrating ever faster motion.
constexpr double kMaxAngularRate = 1e5;  // rad/s, any body
constexpr double kMaxSpeed = 1e4;        // m/s, the shell's centre
// s: the longest extrapolation from the slip-speed floor to |Psi| = 0 (see eventValues).
constexpr double kMaxStickExtrapolation = 1e-6;
// s: inside a step the event functions are looked at this often (a sign change that comes and
// goes between two looks is not seen), in at most kMaxScans pieces a step, unless the step's
// middle shows that they stay clear of zero (Simulation::staysNegative).
constexpr double kEventScan = 1e-3;
constexpr int kMaxScans = 16;
// The factor on the curvature bound of staysNegative: the parabola through three looks at an
// event function is trusted to within ten times its own bend.
constexpr double kCurvatureSafety = 10;

double timeSlack(double t) { return 1e-12 * std::max(1.0, std::abs(t)); }

std::string fmt(const char* format, double a, double b = 0, double c = 0) {
    char buf[200];
    std::snprintf(buf, sizeof buf, format, a, b, c);
    return buf;
}

bool finite(const State& x) {
    return std::all_of(x.begin(), x.end(), [](double v) { return std::isfinite(v); });
}

}  // namespace

const char* eventName(EventKind kind) {
    switch (kind) {
    case EventKind::StickToSlip: return "stick_to_slip";
    case EventKind::SlipToStick: return "slip_to_stick";
    case EventKind::LiftOff: return "lift_off";
    case EventKind::ParameterChange: return "parameter_change";
    case EventKind::Failure: return "integrator_failure";
    }
    return "?";
}

const char* runStatusName(RunStatus status) {
    switch (status) {
    case RunStatus::Running:
    case RunStatus::Finished: return "finished";
    case RunStatus::LiftOff: return "lift_off";
    case RunStatus::IntegratorFailure: return "integrator_failure";
    }
    return "?";
}

Sample makeSample(double t, const State& x, const SegmentContext& ctx) {
    Sample s;
    s.t = t;
    s.x = x;
    State dxdt;
    Model::derivative(x, dxdt, ctx, &s.contact);
    s.diagnostics = diagnose(x, *ctx.params);
    s.slipVelocity = Model::contactSlipVelocity(x, *ctx.params);
    s.slipping = ctx.mode == ContactMode::Slip;
    s.ledger = energyLedger(x, s.diagnostics);
    return s;
}

Simulation::Simulation(const Parameters& params, const SimulationSettings& settings)
    : m_params(params), m_settings(settings) {
    m_context.params = &m_params;
    m_stepper = makeStepper(m_settings.integrator, m_settings.sampleInterval);
    reset();
}

Simulation::~Simulation() = default;

double Simulation::time() const { return m_stepper->time(); }
double Simulation::previousStepTime() const { return m_stepper->previousTime(); }
const State& Simulation::state() const { return m_stepper->state(); }

void Simulation::resampleController() {
    if (!m_context.sampled || m_status != RunStatus::Running) return;
    const double t = time(), period = m_controller->samplePeriod();
    const long long taken = m_nextControlSample - 1;
    if (std::abs(static_cast<double>(taken) * period - t) > timeSlack(t)) return;
    m_nextControlSample = taken;
    restart(m_stepper->state(), t);
}

void Simulation::reset() {
    m_stepper = makeStepper(m_settings.integrator, m_settings.sampleInterval);
    m_status = RunStatus::Running;
    m_stopReason.clear();
    m_events.clear();
    m_nextSample = 0;
    m_pendingSamples.clear();
    m_eventsAtOneInstant = 0;
    m_windowSteps = 0;
    m_windowStart = 0;
    m_windowChanges = 0;
    State x0 = Model::initialState(m_params);
    startLedger(x0, diagnose(x0, m_params).energy);
    startController(0.0);
    updateControllerContext(x0, 0.0);
    chooseContactMode(x0, 0.0, true);
    restart(x0, 0.0);
    // restart() stops a set that needs a pull from the floor; a non-finite start is no lift-off.
    ContactSolution c;
    State dxdt;
    Model::derivative(x0, dxdt, m_context, &c);
    if (m_status == RunStatus::Running && (!std::isfinite(c.normalForce) || !finite(dxdt)))
        stop(RunStatus::IntegratorFailure,
             "the model is not defined at this input: at t = 0 s the contact forces and accelerations come out "
             "non-finite (a regularisation or coefficient at the edge of what a double holds)",
             0.0);
}

void Simulation::useController(ControllerMaker make) {
    m_makeController = std::move(make);
    reset();
}

void Simulation::startController(double t) {
    // Afresh: its own state is that of a new controller, and a sampled one samples at t first.
    m_controller = m_makeController ? m_makeController() : makeController(m_params);
    m_context.controller = m_controller.get();
    const double period = m_controller->samplePeriod();
    m_context.sampled = period > 0;
    m_context.heldTorque = Vec3::Zero();
    m_nextControlSample = m_context.sampled ? static_cast<long long>(std::floor((t + timeSlack(t)) / period)) : 0;
}

void Simulation::updateControllerContext(const State& x, double t) {
    // The controller's inputs are constant over a segment; t is the segment's start. A sampled
    // controller samples at its sample instants, each a segment boundary (nextBoundary).
    m_context.segmentStart = t;
    m_context.torqueLimit = torqueLimit(m_params);
    m_controller->startSegment(t);
    if (!m_context.sampled) return;
    const double period = m_controller->samplePeriod();
    if (static_cast<double>(m_nextControlSample) * period <= t + timeSlack(t)) {
        m_context.heldTorque = m_controller->sample(Model::observe(x, t));
        m_nextControlSample = static_cast<long long>(std::floor((t + timeSlack(t)) / period)) + 1;
    }
}

void Simulation::chooseContactMode(const State& x, double t, bool previousWasStick) {
    if (!m_params.friction_sliding) {
        m_context.mode = ContactMode::Frictionless;
        return;
    }
    const Vec3 psi = Model::contactSlipVelocity(x, m_params);
    const double speed = std::hypot(psi.x(), psi.y());
    if (speed > 1e-9) {
        // Sliding: keep slipping along Psi.
        m_context.mode = ContactMode::Slip;
        m_context.slipReference = Vec3(psi.x(), psi.y(), 0) / speed;
        m_context.slipStartFrictionDirection = -m_context.slipReference;
        return;
    }
    SegmentContext stick = m_context;
    stick.mode = ContactMode::Stick;
    ContactSolution c;
    State dxdt;
    Model::derivative(x, dxdt, stick, &c);
    const double tangential = c.frictionForce.norm();
    if (tangential <= m_params.mu * c.normalForce) {
        m_context.mode = ContactMode::Stick;
    } else {
        if (previousWasStick)
            m_events.push_back({t, EventKind::StickToSlip,
                                fmt("the stick force |lambda_Psi| = %.9g N would exceed mu lambda_Phi = %.9g N",
                                    tangential, m_params.mu * c.normalForce)});
        // Kinetic friction starts along the stick force that could not be held.
        const Vec3 d = tangential > 0 ? Vec3(c.frictionForce / tangential) : Vec3(-Vec3::UnitX());
        m_context.mode = ContactMode::Slip;
        m_context.slipStartFrictionDirection = d;
        m_context.slipReference = -d;
    }
}

void Simulation::project(State& x) const {
    // Constraint drift is corrected only at segment boundaries, never inside the right-hand side.
    Quat p = quatAt(x, idx::p), q = quatAt(x, idx::q);
    putQuat(x, idx::p, p.normalized());
    putQuat(x, idx::q, q.normalized());
    x[idx::r0 + 2] = m_params.r;
    x[idx::v + 2] = 0.0;
    if (m_context.mode == ContactMode::Stick) {
        const Vec3 rolling = -vec3At(x, idx::w1).cross(Vec3(0, 0, -m_params.r));
        x[idx::v] = rolling.x();
        x[idx::v + 1] = rolling.y();
    }
}

void Simulation::restart(State x, double t) {
    updateControllerContext(x, t);
    // A step in the controller input can make the stick force inadmissible at once.
    if (m_context.mode == ContactMode::Stick) chooseContactMode(x, t, true);
    project(x);
    m_stepper->start(x, t);
    m_firstStepOfSegment = true;
    m_eventPreviousValid = false;
    eventValues(x, m_eventStart, &m_startDerivative);
    // A set that needs a pull from the floor at once (an offset mass centre, a strong motor
    // torque) lifts off here: the lift-off event only sees lambda_Phi cross zero inside a step.
    if (m_eventStart[1] >= 0 && m_status == RunStatus::Running)
        stop(RunStatus::LiftOff,
             fmt("lift-off at t = %.9f s: the normal force would be %.6g N; the model needs the shell on the floor", t,
                 -m_eventStart[1]),
             t);
}

double Simulation::slipSpeedFloor(const State& x) const {
    // Close to Psi = 0 the slip direction turns ever faster (its rate grows like 1/|Psi|), and
    // the adaptive steppers crawl once |Psi| nears their own error level. Below this floor, a
    // safe margin above that error level, the remaining approach to Psi = 0 is extrapolated.
    const auto& s = m_settings.integrator;
    return 1e-8 + 1e3 * (s.atol + s.rtol * vec3At(x, idx::v).norm());
}

void Simulation::eventValues(const State& x, double (&g)[kEventCount], StartDerivative* keep) const {
    // Convention: an event happens where its value goes from negative to >= 0. One contact
    // solution serves all three.
    ContactSolution c;
    State dxdt;
    if (keep != nullptr) {
        stateDerivative(x, dxdt, m_context, m_settings.energyLedger, &c);  // the model's part is Model::derivative's
        *keep = StartDerivative{true, x, dxdt};
    } else {
        Model::derivative(x, dxdt, m_context, &c);
    }
    const Vec3 psi = Model::contactSlipVelocity(x, m_params);
    switch (m_context.mode) {
    case ContactMode::Stick: g[kContactSwitch] = c.frictionForce.norm() - m_params.mu * c.normalForce; break;
    case ContactMode::Slip: g[kContactSwitch] = -psi.dot(m_context.slipReference); break;
    case ContactMode::Frictionless: g[kContactSwitch] = -1.0; break;
    }
    g[kLiftOff] = -c.normalForce;
    g[kSlipFloor] = m_context.mode == ContactMode::Slip ? slipSpeedFloor(x) - psi.norm() : -1.0;
}

double Simulation::nextBoundary(double t, double tEnd) const {
    double next = tEnd;
    const auto consider = [&](double b) {
        if (b > t + timeSlack(t) && b < next) next = b;
    };
    consider(m_controller->nextSwitch(t + timeSlack(t)));
    if (m_context.sampled) consider(static_cast<double>(m_nextControlSample) * m_controller->samplePeriod());
    return next;
}

Sample Simulation::sampleAt(double t) {
    State x;
    const double lo = m_stepper->previousTime(), hi = m_stepper->time();
    const Rhs rhs{&m_context, &m_evaluations, m_settings.energyLedger, &m_startDerivative};
    m_stepper->stateAt(rhs, std::clamp(t, lo, hi), x);
    return makeSample(t, x, m_context);
}

void Simulation::emitSamples(double upTo, const SampleSink& sink) {
    const double h = m_settings.sampleInterval;
    while (!m_pendingSamples.empty() && m_pendingSamples.front().t <= upTo + timeSlack(upTo)) {
        if (sink) sink(m_pendingSamples.front());
        m_pendingSamples.pop_front();
    }
    if (!m_pendingSamples.empty()) return;
    while (true) {
        const double ts = static_cast<double>(m_nextSample) * h;  // exact multiples, never accumulated
        if (ts > upTo + timeSlack(upTo)) break;
        if (sink) sink(sampleAt(ts));
        ++m_nextSample;
    }
}

void Simulation::stop(RunStatus status, const std::string& reason, double t) {
    m_status = status;
    m_stopReason = reason;
    m_stopTime = t;
    m_events.push_back({t, status == RunStatus::LiftOff ? EventKind::LiftOff : EventKind::Failure, reason});
}

bool Simulation::staysNegative(int i, double t0, double t1, const double (&gMid)[kEventCount],
                               const double (&gEnd)[kEventCount]) const {
    // g at the step's start, middle and end, all below zero. The parabola through them bends by
    // its leading coefficient a = 2 (g0 - 2 gm + g1) / h^2 (and the one through the previous
    // step's start and this step's ends by its second divided difference); a function with that
    // bend rises at most a h^2 / 4 above its values at the ends. With the bend taken
    // kCurvatureSafety times, g stays below zero over the step if even that rise leaves it there.
    const double g0 = m_eventStart[i], gm = gMid[i], g1 = gEnd[i], h = t1 - t0;
    if (!(g0 < 0 && gm < 0 && g1 < 0)) return false;
    double bend = std::abs(2.0 * (g0 - 2.0 * gm + g1)) / (h * h);
    // The slip event's value changes its reference at each step end (handleEvents): the previous
    // step's value is of another function.
    if (m_eventPreviousValid && !(i == 0 && m_context.mode == ContactMode::Slip)) {
        const double tp = m_eventPreviousTime, gp = m_eventPrevious[i];
        bend = std::max(bend, std::abs(((g1 - g0) / h - (g0 - gp) / (t0 - tp)) / (t1 - tp)));
    }
    return std::max({g0, gm, g1}) + kCurvatureSafety * bend * h * h / 4 < 0;
}

bool Simulation::handleEvents(const SampleSink& sink) {
    const double t1 = m_stepper->time();
    double g1[kEventCount];
    eventValues(m_stepper->state(), g1);
    if (!std::all_of(g1, g1 + kEventCount, [](double g) { return std::isfinite(g); })) {
        // A non-finite force is no lift-off and no switch: the model has failed at this state.
        stop(RunStatus::IntegratorFailure,
             fmt("the model is not defined at t = %.9f s: the contact forces come out non-finite", t1), t1);
        return true;
    }
    const EventCrossing first = firstCrossing(g1);
    m_firstStepOfSegment = false;
    if (first.which < 0) {
        keepEventValues(g1);
        return false;
    }
    return switchAt(first, sink);
}

Simulation::EventCrossing Simulation::firstCrossing(const double (&g1)[kEventCount]) {
    const double t0 = m_stepper->previousTime(), t1 = m_stepper->time();
    const Rhs rhs{&m_context, &m_evaluations, m_settings.energyLedger, &m_startDerivative};
    double g[kEventCount];
    EventCrossing first{INFINITY, -1};
    State x;
    // The event functions inside the step too, every kEventScan at most: a long step (Bulirsch-
    // Stoer's, say) can carry the stick force out of the cone and back in between its ends. A
    // step longer than kEventScan is first looked at in its middle; where every event function
    // that could fire stays clear of zero by the curvature bound, the middle is the only look.
    int scans = std::clamp(static_cast<int>(std::ceil((t1 - t0) / kEventScan)), 1, kMaxScans);
    double scanned[kMaxScans + 1][kEventCount];
    double scanTime[kMaxScans + 1];
    const auto watched = [&](int i) {
        // Right after a stick->slip switch Psi = 0: the slip event starts from "before".
        return m_eventStart[i] < 0 || (i == kContactSwitch && m_firstStepOfSegment && m_context.mode == ContactMode::Slip);
    };
    if (scans > 1) {
        scanTime[1] = 0.5 * (t0 + t1);
        m_stepper->stateAt(rhs, scanTime[1], x);
        eventValues(x, scanned[1]);
        bool clear = true;
        for (int i = 0; i < kEventCount && clear; ++i) clear = !watched(i) || staysNegative(i, t0, t1, scanned[1], g1);
        if (clear) scans = 2;
    }
    for (int k = scans == 2 ? 2 : 1; k < scans; ++k) {
        scanTime[k] = t0 + (t1 - t0) * k / scans;
        m_stepper->stateAt(rhs, scanTime[k], x);
        eventValues(x, scanned[k]);
    }
    scanTime[scans] = t1;
    std::copy(g1, g1 + kEventCount, scanned[scans]);
    // Each watched function's first sign change, bisected on the dense output.
    for (int i = 0; i < kEventCount; ++i) {
        if (!watched(i)) continue;
        int k = 1;
        while (k <= scans && scanned[k][i] < 0) ++k;
        if (k > scans) continue;
        double lo = k == 1 ? t0 : scanTime[k - 1], hi = scanTime[k];  // g(lo) < 0 <= g(hi)
        while (hi - lo > kEventTimeTolerance) {
            const double mid = 0.5 * (lo + hi);
            if (mid <= lo || mid >= hi) break;
            m_stepper->stateAt(rhs, mid, x);
            eventValues(x, g);
            (g[i] >= 0 ? hi : lo) = mid;
        }
        if (hi < first.t) first = EventCrossing{hi, i};
    }
    return first;
}

void Simulation::keepEventValues(double (&g1)[kEventCount]) {
    if (m_context.mode == ContactMode::Slip) {
        // The next step continues the friction direction from here.
        const Vec3 psi = Model::contactSlipVelocity(m_stepper->state(), m_params);
        const double speed = std::hypot(psi.x(), psi.y());
        if (speed > kSlipSpeedFloor) {
            m_context.slipReference = Vec3(psi.x(), psi.y(), 0) / speed;
            g1[kContactSwitch] = -psi.dot(m_context.slipReference);  // its value with the new reference
        }
    }
    std::copy(m_eventStart, m_eventStart + kEventCount, m_eventPrevious);
    m_eventPreviousTime = m_stepper->previousTime();
    m_eventPreviousValid = true;
    std::copy(g1, g1 + kEventCount, m_eventStart);
    m_eventsAtOneInstant = 0;
}

bool Simulation::switchAt(EventCrossing event, const SampleSink& sink) {
    const Rhs rhs{&m_context, &m_evaluations, m_settings.energyLedger, &m_startDerivative};
    double tEvent = event.t;
    int which = event.which;
    State x;
    holdPendingSamples(tEvent);  // the restart at the event forgets this step
    m_stepper->stateAt(rhs, tEvent, x);
    ContactSolution c;
    State dxdt;
    stateDerivative(x, dxdt, m_context, m_settings.energyLedger, &c);  // the ledger is extrapolated too
    if (which == kSlipFloor) {
        // |Psi| reached the floor: extrapolate linearly to |Psi| = 0 (second-order accurate in
        // the remaining time, which is below 1e-6 s), then treat it as the Psi = 0 event.
        const Vec3 psi = Model::contactSlipVelocity(x, m_params);
        const Vec3 psiRate = vec3At(dxdt, idx::v) + vec3At(dxdt, idx::w1).cross(Vec3(0, 0, -m_params.r));
        const double closing = -psi.dot(psiRate) / std::max(psi.norm(), kSlipSpeedFloor);
        const double remaining = closing > 0 ? std::min(psi.norm() / closing, kMaxStickExtrapolation) : 0.0;
        for (int k = 0; k < kStateSize; ++k) x[k] += remaining * dxdt[k];
        tEvent += remaining;
        which = kContactSwitch;
    }
    if (which == kLiftOff) {
        emitSamples(tEvent, sink);  // the run ends here: every sample up to the end goes out
        stop(RunStatus::LiftOff,
             fmt("lift-off at t = %.9f s: the normal force fell to zero (the robot would leave the floor, which "
                 "the model does not cover)",
                 tEvent),
             tEvent);
        return true;
    }
    if (++m_eventsAtOneInstant > kMaxEventsAtOneInstant) {
        emitSamples(tEvent, sink);
        stop(RunStatus::IntegratorFailure,
             fmt("stick/slip chattering at t = %.9f s: more than 50 switches without progress", tEvent), tEvent);
        return true;
    }
    if (m_context.mode == ContactMode::Stick) {
        const double tangential = c.frictionForce.norm();
        m_events.push_back({tEvent, EventKind::StickToSlip,
                            fmt("|lambda_Psi| = %.9g N reached mu lambda_Phi = %.9g N", tangential,
                                m_params.mu * c.normalForce)});
        const Vec3 d = c.frictionForce / tangential;
        m_context.mode = ContactMode::Slip;
        m_context.slipStartFrictionDirection = d;
        m_context.slipReference = -d;
    } else {
        // |Psi| reached zero: stick if the stick solution is admissible there.
        m_context.mode = ContactMode::Stick;
        project(x);
        chooseContactMode(x, tEvent, false);
        if (m_context.mode == ContactMode::Stick) {
            m_events.push_back({tEvent, EventKind::SlipToStick, "|Psi| reached zero; the stick force is admissible"});
        }
    }
    restart(x, tEvent);
    return true;
}

std::string Simulation::tooStiffReason(double meanStep) const {
    const auto& integ = m_settings.integrator;
    std::string why = "too stiff or too fast for " + std::string(stepperName(integ.stepper)) +
                      fmt(" at t = %.9f s: its steps average %.2g s over the last %g", time(), meanStep,
                          static_cast<double>(kStiffWindow)) +
                      fmt(" (a run may take at most %g steps per simulated second)", 1.0 / kMinMeanStep);
    // Each parameter change restarts the stepper, and no step crosses one: changes closer than
    // the steps the equations allow are the cause, whatever the tolerances.
    if (4 * m_windowChanges >= kStiffWindow) {
        char text[480];
        std::snprintf(text, sizeof text,
                      "too many parameter changes at t = %.9f s: %ld changes within the last %ld steps, one every %.2g s "
                      "on average, and each restarts the stepper and ends its step there (a run may take at most %g "
                      "steps per simulated second): space the changes further apart",
                      time(), m_windowChanges, kStiffWindow,
                      (m_windowLastChange - m_windowFirstChange) / static_cast<double>(std::max(1L, m_windowChanges - 1)),
                      1.0 / kMinMeanStep);
        return text;
    }
    // The rolling friction law (mu_r/|v|_eps) v x lambda_Phi acts near rest like a damper of
    // rate mu_r lambda_Phi / (|v|_eps r m_eff): with a large mu_r over a tiny v_eps it is the cause.
    const Parameters& p = m_params;
    const double massTotal = p.m1 + p.m2 + p.m3;
    const double rolling = massTotal + p.J1.x() / (p.r * p.r);  // kg, the shell's rolling mass
    const State& x = m_stepper->state();
    const double speed = std::hypot(vec3At(x, idx::v).norm(), p.v_eps);  // m/s, the law's regularised |r0_dot|
    const double rate = p.mu_r * massTotal * p.g / (speed * p.r * rolling);  // 1/s
    if (p.friction_rolling && rate * meanStep > 0.1)
        return why + fmt("; the rolling friction acts on a time scale of %.2g s here (mu_r = %g m, v_eps = %g m/s "
                         "near rest), too stiff for an explicit stepper: raise v_eps or lower mu_r",
                         1.0 / rate, p.mu_r, p.v_eps);
    // Controller 2's gains drive the inner subsystem at a rate of about K / (J2x + J3x).
    const double gain = std::max(p.K1, p.K2) / (p.J2.x() + p.J3.x());  // 1/s
    if ((p.controller == ControllerKind::Feedback || p.controller == ControllerKind::Baseline) && gain * meanStep > 0.1)
        return why + fmt("; the feedback gains (K1 = %g, K2 = %g N m s/rad) act on a time scale of %.2g s, too fast "
                         "to follow: lower them",
                         p.K1, p.K2, 1.0 / gain);
    const double fastest = std::max({vec3At(x, idx::w1).norm(), vec3At(x, idx::w2).norm(), std::abs(x[idx::thd])});
    if (integ.stepper == StepperKind::Rk4) return why;
    return why + fmt("; the fastest body turns at %.3g rad/s: loosen rtol (%g) and atol (%g), or lower the torques "
                     "and rates that drive it",
                     fastest, integ.rtol, integ.atol);
}

std::string Simulation::beyondPhysicalMeaning(const State& x) const {
    const Vec3 w1 = vec3At(x, idx::w1), w2 = vec3At(x, idx::w2);
    const double rotor = std::abs(x[idx::thd]);
    const double rate = std::max({w1.norm(), w2.norm(), rotor});
    const double speed = vec3At(x, idx::v).norm();
    if (!(rate > kMaxAngularRate || speed > kMaxSpeed)) return {};
    const auto& integ = m_settings.integrator;
    const double nutation = nutationPeriodEstimate(m_params);  // s
    if (integ.stepper == StepperKind::Rk4 && integ.dt > 0.1 * nutation)
        return fmt("the run diverged at t = %.9f s (speeds beyond any physical meaning): rk4's fixed step dt = %g s is "
                   "too coarse here; keep it below a tenth of the nutation period, about %.2g s",
                   time(), integ.dt, nutation);
    const char* body = rate == w1.norm() ? "the shell turns" : rate == w2.norm() ? "the gyro case turns" : "the rotor spins";
    if (speed > kMaxSpeed)
        return fmt("speeds beyond any physical meaning at t = %.9f s: the centre moves at %.3g m/s (the model stops "
                   "at %g m/s); the torques or initial rates given drive the robot far past what it can take",
                   time(), speed, kMaxSpeed);
    return fmt("speeds beyond any physical meaning at t = %.9f s: ", time()) + body +
           fmt(" at %.3g rad/s (the model stops at %g rad/s, about a million rpm); the torques or initial rates "
               "given drive the robot far past what it can take",
               rate, kMaxAngularRate);
}

RunStatus Simulation::advanceTo(double tEnd, const SampleSink& sink, bool stopExactly) {
    return advance(tEnd, sink, stopExactly ? Stop::Exactly : Stop::AtStepEnd, INFINITY);
}

RunStatus Simulation::advanceLanding(double tEnd, const SampleSink& sink) {
    return advance(tEnd, sink, Stop::AtStepEnd, tEnd);
}

RunStatus Simulation::advanceNoCrossing(double tEnd, double landAt, const SampleSink& sink) {
    return advance(std::min(tEnd, landAt), sink, Stop::AtStepEnd, landAt);
}

RunStatus Simulation::advance(double tEnd, const SampleSink& sink, Stop mode, double land) {
    if (m_status != RunStatus::Running) {
        emitSamples(m_stopTime, sink);  // a stop at a change or restart: the samples up to it
        return m_status;
    }
    emitSamples(std::min(time(), tEnd), sink);
    const Rhs rhs{&m_context, &m_evaluations, m_settings.energyLedger, &m_startDerivative};
    const double limit = mode == Stop::Exactly ? tEnd : INFINITY;
    while (time() < tEnd - timeSlack(tEnd)) {
        const double boundary = nextBoundary(time(), limit);
        try {
            m_stepper->step(rhs, boundary, land);
        } catch (const std::exception& e) {
            stop(RunStatus::IntegratorFailure,
                 fmt("integrator failure at t = %.9f s: ", time()) + e.what(), time());
            return m_status;
        }
        if (++m_windowSteps >= kStiffWindow) {
            const double mean = (time() - m_windowStart) / static_cast<double>(m_windowSteps);
            if (mean < kMinMeanStep) {
                stop(RunStatus::IntegratorFailure, tooStiffReason(mean), time());
                return m_status;
            }
            m_windowSteps = 0;
            m_windowStart = time();
            m_windowChanges = 0;
        }
        if (const std::string beyond = beyondPhysicalMeaning(m_stepper->state()); !beyond.empty()) {
            stop(RunStatus::IntegratorFailure, beyond, time());
            return m_status;
        }
        if (!finite(m_stepper->state())) {
            stop(RunStatus::IntegratorFailure,
                 fmt("integrator failure at t = %.9f s: the state became non-finite", m_stepper->previousTime()),
                 m_stepper->previousTime());
            return m_status;
        }
        if (handleEvents(sink)) {
            if (m_status != RunStatus::Running) return m_status;
            continue;
        }
        emitSamples(std::min(time(), tEnd), sink);
        const State& x = m_stepper->state();
        const double drift = std::max(std::abs(quatAt(x, idx::p).norm() - 1), std::abs(quatAt(x, idx::q).norm() - 1));
        const bool atBoundary = time() >= boundary - timeSlack(boundary);
        if (atBoundary || drift > kNormDriftLimit) {
            // A restart forgets the step; the samples inside it past tEnd are taken first.
            holdPendingSamples(time());
            restart(x, atBoundary ? boundary : time());  // at a discontinuity, or to correct the drift
            if (m_status != RunStatus::Running) {
                emitSamples(m_stopTime, sink);
                return m_status;
            }
        }
    }
    emitSamples(std::min(time(), tEnd), sink);
    return RunStatus::Finished;
}

void Simulation::holdPendingSamples(double upTo) {
    // A restart forgets the last step; samples inside it up to the restart, not yet emitted, are
    // taken from it now, with the state, set and contact mode they belong to.
    const double h = m_settings.sampleInterval;
    while (static_cast<double>(m_nextSample) * h <= upTo + timeSlack(upTo)) {
        m_pendingSamples.push_back(sampleAt(static_cast<double>(m_nextSample) * h));
        ++m_nextSample;
    }
}

void Simulation::branchFrom(double t, const State& x, const Parameters& p, const IntegratorSettings& integrator) {
    m_params = p;
    m_settings.integrator = integrator;
    m_stepper = makeStepper(integrator, m_settings.sampleInterval);
    m_status = RunStatus::Running;
    m_stopReason.clear();
    m_stopTime = 0;
    std::erase_if(m_events, [t](const Event& e) { return e.t > t; });
    m_pendingSamples.clear();
    m_nextSample = std::llround(t / m_settings.sampleInterval) + 1;  // the sample at t is the branch's
    m_eventsAtOneInstant = 0;
    m_windowSteps = 0;
    m_windowStart = t;
    m_windowChanges = 0;
    startController(t);
    updateControllerContext(x, t);
    chooseContactMode(x, t, true);
    restart(x, t);
}

void Simulation::setIntegratorSettings(const IntegratorSettings& settings) {
    holdPendingSamples(time());
    m_windowSteps = 0;  // a new stepper is judged on its own steps
    m_windowStart = time();
    m_windowChanges = 0;
    const State x = m_stepper->state();
    const double t = time();
    m_settings.integrator = settings;
    m_stepper = makeStepper(settings, m_settings.sampleInterval);
    char detail[160];
    std::snprintf(detail, sizeof detail, "integrator: %s, rtol %g, atol %g, dt %g", stepperName(settings.stepper),
                  settings.rtol, settings.atol, settings.dt);
    m_events.push_back({t, EventKind::ParameterChange, detail});
    restart(x, t);
}

bool Simulation::setParameters(const Parameters& p, std::string* error) {
    try {
        validate(p);
    } catch (const InputError& e) {
        if (error) *error = e.what();
        return false;
    }
    std::string changes;
    bool controllerChanged = false;
    Parameters next = m_params;
    for (const auto& spec : parameterTable()) {
        if (spec.applies != Applies::Live || sameParameter(m_params, p, spec)) continue;
        changes += std::string(changes.empty() ? "" : "; ") + spec.name + ": " + formatParameter(m_params, spec) +
                   " -> " + formatParameter(p, spec);
        copyParameter(next, p, spec);
        // The goal controller's path rows are the controller's too (its waypoints are in a group of
        // their own), and so are the offsets when it is told them.
        const std::string_view group = spec.group;
        controllerChanged = controllerChanged || group == "controller" || group == "path" ||
                            (group == "mass centres" && p.offset_feedforward);
    }
    if (changes.empty()) return true;
    const double t = time();
    // The samples inside the last step belong to the old set: their forces and torques too.
    holdPendingSamples(t);
    State x = m_stepper->state();
    // A live change of the mass centres changes the energy of the same state: the ledger's zero
    // moves with it, so that the ledger keeps closing.
    const double energyBefore = diagnose(x, m_params).energy;
    m_params = next;
    m_events.push_back({t, EventKind::ParameterChange, changes});
    if (m_windowChanges++ == 0) m_windowFirstChange = t;
    m_windowLastChange = t;
    x[idx::ledger + ledger::origin] += diagnose(x, m_params).energy - energyBefore;
    if (controllerChanged) startController(t);  // made with the new settings
    updateControllerContext(x, t);
    chooseContactMode(x, t, m_context.mode == ContactMode::Stick);
    restart(x, t);
    return true;
}

}  // namespace gyro
