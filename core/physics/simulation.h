// The hybrid simulation: integration segments between discontinuities, stick/slip and lift-off
// events located on the stepper's dense output, and samples at exact multiples of the sample
// interval (MODEL.md sections 4 and 5).
#pragma once

#include "ledger.h"
#include "model.h"
#include "steppers.h"

#include <deque>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace gyro {

// One sampled instant with everything the exports and the views show.
struct Sample {
    double t = 0;              // s
    State x{};                 // the integrated state
    ContactSolution contact;   // normal and tangential force, motor torque
    Diagnostics diagnostics;   // H, energy, gyro axis, tilt
    Vec3 slipVelocity = Vec3::Zero();  // m/s, Psi, inertial
    bool slipping = false;
    EnergyLedger ledger;       // where the energy is and where it went
};

enum class EventKind { StickToSlip, SlipToStick, LiftOff, ParameterChange, Failure };

struct Event {
    double t;          // s
    EventKind kind;
    std::string detail;
};

const char* eventName(EventKind kind);

enum class RunStatus { Running, Finished, LiftOff, IntegratorFailure };

// How a run ended, as the summary and sweep.csv say it ("finished", "lift_off",
// "integrator_failure"); a run still going counts as finished so far.
const char* runStatusName(RunStatus status);

struct SimulationSettings {
    IntegratorSettings integrator;
    double sampleInterval = 0.01;  // s
    // Integrate the energy ledger's quadratures (core/physics/ledger.h). Off, they stay zero and the
    // physics is the same bit for bit (test_ledger checks it).
    bool energyLedger = true;
};

class Simulation {
public:
    using SampleSink = std::function<void(const Sample&)>;

    // The parameters must have passed validate(); the settings must be positive and finite.
    Simulation(const Parameters& params, const SimulationSettings& settings);
    ~Simulation();

    // Back to the initial state of the current parameter set.
    void reset();

    // From now on the motor's controller is make()'s instead of the one the parameters choose
    // (a controller written elsewhere: a goal, a script); the run starts again from t = 0.
    // make() is called again wherever the run starts its controller afresh: a reset, a branch,
    // a change of a controller parameter.
    using ControllerMaker = std::function<std::unique_ptr<control::Controller>()>;
    void useController(ControllerMaker make);

    // Integrates until time() reaches tEnd or the run stops. Every sample with t <= tEnd not
    // emitted before goes to sink, in order. With stopExactly, tEnd is a segment boundary (the
    // last step is clipped there and the stepper restarts); without, the steps are those of
    // an uninterrupted run and the last one ends at or after tEnd, so that the state at tEnd
    // comes from the dense output (sampleAt) and a run paced frame by frame takes the very
    // same steps as one made in a single call.
    RunStatus advanceTo(double tEnd, const SampleSink& sink, bool stopExactly = true);

    // Integrates to exactly tEnd with the steps of an uninterrupted run: only a step that would
    // end past tEnd is taken again, clipped to end there; no restart. A change recorded at a step
    // end of a run (every change the window makes) is thus met by the very same steps on replay,
    // and a change at any other time exactly.
    RunStatus advanceLanding(double tEnd, const SampleSink& sink);

    // Like advanceTo(tEnd, sink, false), but no step crosses landAt: one that would is taken
    // again, clipped to end there. The window runs so while a scheduled change is pending.
    RunStatus advanceNoCrossing(double tEnd, double landAt, const SampleSink& sink);

    // Continues the run from the state x at the sample instant t (a multiple of the sample
    // interval whose sample was emitted) under the set p and the integrator in force there, as a
    // fresh start: a new stepper, the contact mode chosen from x, no sample or event after t kept.
    // The window branches so from a kept sample, and replaySession does the very same at a
    // session's branch, so that the continued run is reproduced bit for bit.
    void branchFrom(double t, const State& x, const Parameters& p, const IntegratorSettings& integrator);

    // Changes the stepper or its tolerances now, at the current step boundary.
    void setIntegratorSettings(const IntegratorSettings& settings);

    // Applies a new (validated) parameter set now, at the current step boundary; the stepper
    // restarts. Returns false and leaves everything as it was when p fails validation.
    bool setParameters(const Parameters& p, std::string* error = nullptr);

    // The sample at time t of the last step (previousStepTime() <= t <= time()).
    Sample sampleAt(double t);
    // The integrated state at time() (at a segment boundary: after its projection).
    const State& state() const;

    // A sampled controller samples again at the sample instant the run stands at (time() is one,
    // and its sample was taken on reaching it), and the stepper restarts there: its law has learnt
    // something from outside since (an environment's next action, decided after seeing this
    // instant's state). Nothing happens between sample instants or for a continuous controller.
    void resampleController();

    double time() const;
    double previousStepTime() const;
    const Parameters& parameters() const { return m_params; }
    const SimulationSettings& settings() const { return m_settings; }
    ContactMode contactMode() const { return m_context.mode; }
    RunStatus status() const { return m_status; }
    const std::string& stopReason() const { return m_stopReason; }
    // Where the run ended: the event time of a stop, else the current time.
    double endTime() const { return m_status == RunStatus::Running ? time() : m_stopTime; }
    const std::vector<Event>& events() const { return m_events; }
    // The controller running now (its own state: the goal controller's integral, its offset estimate).
    const control::Controller& controller() const { return *m_controller; }
    long steps() const { return m_stepper->steps(); }
    long evaluations() const { return m_evaluations; }

private:
    enum class Stop { AtStepEnd, Exactly };
    RunStatus advance(double tEnd, const SampleSink& sink, Stop mode, double land);
    void restart(State x, double t);
    // Stick where the stick force is admissible, else slip; previousWasStick logs a switch.
    void chooseContactMode(const State& x, double t, bool previousWasStick);
    double slipSpeedFloor(const State& x) const;
    void startController(double t);
    void updateControllerContext(const State& x, double t);
    double nextBoundary(double t, double tEnd) const;
    void emitSamples(double upTo, const SampleSink& sink);
    // The event functions, by their index in the values eventValues gives.
    enum EventFunction : int {
        kContactSwitch = 0,  // stick: the friction force leaves the cone; slip: Psi reaches zero
        kLiftOff = 1,        // the normal force reaches zero
        kSlipFloor = 2,      // slip: |Psi| falls to the slip speed's floor
    };
    static constexpr int kEventCount = 3;
    // keep: also the whole derivative at x, for the stepper's first evaluation of a segment.
    void eventValues(const State& x, double (&g)[kEventCount], StartDerivative* keep = nullptr) const;
    // After a step: finds the first event in it and switches there (true), or keeps the event
    // functions' values for the next step (false).
    bool handleEvents(const SampleSink& sink);
    struct EventCrossing {
        double t;   // s
        int which;  // the event function's index; -1: none in the step
    };
    EventCrossing firstCrossing(const double (&g1)[kEventCount]);  // g1: the values at the step's end
    void keepEventValues(double (&g1)[kEventCount]);
    bool switchAt(EventCrossing event, const SampleSink& sink);  // the contact switch or the run's end there
    // True when event i cannot reach zero inside the step [t0, t1] from the values at its start,
    // middle and end (and the previous step's start): see handleEvents.
    bool staysNegative(int i, double t0, double t1, const double (&gMid)[kEventCount],
                       const double (&gEnd)[kEventCount]) const;
    void stop(RunStatus status, const std::string& reason, double t);
    void project(State& x) const;
    void holdPendingSamples(double upTo);

    Parameters m_params;
    SimulationSettings m_settings;
    SegmentContext m_context;
    ControllerMaker m_makeController;  // empty: the parameters' controller
    std::unique_ptr<control::Controller> m_controller;
    long long m_nextControlSample = 0;  // a sampled controller's next sample instant, in periods
    std::unique_ptr<StepperDriver> m_stepper;
    long m_evaluations = 0;
    StartDerivative m_startDerivative;  // of the current segment, until its first step takes it
    long m_nextSample = 0;
    std::deque<Sample> m_pendingSamples;  // taken before an external restart, not yet emitted
    bool m_firstStepOfSegment = true;
    double m_eventStart[kEventCount] = {0, 0, 0};  // event functions at the current step's start
    // The event functions at the previous step's start (for the curvature across two steps), and
    // whether they belong to this segment: a restart forgets them.
    double m_eventPrevious[kEventCount] = {0, 0, 0};
    double m_eventPreviousTime = 0;
    bool m_eventPreviousValid = false;
    RunStatus m_status = RunStatus::Running;
    std::string m_stopReason;
    double m_stopTime = 0;
    std::vector<Event> m_events;
    int m_eventsAtOneInstant = 0;
    // Stiffness guard: steps taken since the window's start, and its simulated time.
    long m_windowSteps = 0;
    double m_windowStart = 0;
    long m_windowChanges = 0;  // parameter changes within the window, the first and last at these times
    double m_windowFirstChange = 0, m_windowLastChange = 0;
    std::string tooStiffReason(double meanStep) const;
    // Empty while every rate and speed of x has a physical meaning, else why it has none.
    std::string beyondPhysicalMeaning(const State& x) const;
};

// Sample from a bare state (used for the first sample and by sampleAt).
Sample makeSample(double t, const State& x, const SegmentContext& ctx);

}  // namespace gyro
