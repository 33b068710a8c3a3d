// The odeint steppers behind one small interface: one accepted step at a time, never past a
// given time (segment boundaries are never stepped across), and the state anywhere inside the
// last step (dense output) for sampling at exact times and for locating events.
#pragma once

#include "ledger.h"
#include "model.h"

#include <cstring>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

namespace gyro {

enum class StepperKind { Dopri5, Rkck54, Rkf78, BulirschStoer, Rk4 };

struct IntegratorSettings {
    StepperKind stepper = StepperKind::Dopri5;
    double rtol = 1e-10;  // relative tolerance of the adaptive steppers
    double atol = 1e-12;  // absolute tolerance of the adaptive steppers
    double dt = 1e-3;     // s: rk4's fixed step; the adaptive steppers' first trial step
};

const std::vector<std::pair<StepperKind, const char*>>& stepperNames();
const char* stepperName(StepperKind kind);
bool parseStepper(const std::string& name, StepperKind& out);

// The derivative at a segment's start, computed with its event functions when the segment starts
// (Simulation::restart): the stepper's first evaluation there is the same one, taken from here
// once, to the bit. A segment of a sampled controller is often one step long, of seven.
struct StartDerivative {
    bool valid = false;
    State x{};
    State dxdt{};
};

// The right-hand side as odeint sees it: the model in one segment's context, counted, with the
// energy ledger's quadratures (core/physics/ledger.h; zero rates when integrateLedger is false).
struct Rhs {
    const SegmentContext* context;
    long* evaluations;
    bool integrateLedger = true;
    StartDerivative* start = nullptr;  // the segment's start, kept for its first evaluation
    void operator()(const State& x, State& dxdt, double /*t*/) const {
        ++*evaluations;
        if (start != nullptr && start->valid && std::memcmp(x.data(), start->x.data(), sizeof(State)) == 0) {
            dxdt = start->dxdt;
            start->valid = false;
            return;
        }
        stateDerivative(x, dxdt, *context, integrateLedger);
    }
};

class StepperDriver {
public:
    virtual ~StepperDriver() = default;
    // (Re)starts at a segment boundary; a restart discards the stepper's history.
    virtual void start(const State& x, double t) = 0;
    // One accepted step, ending at or before tMax. A step that would end past tLand is taken
    // again from its start, clipped to end on tLand: a time that is already a step end of the
    // run is met by the very same steps, and any other time exactly (see Simulation::advanceLanding).
    virtual void step(const Rhs& rhs, double tMax, double tLand) = 0;
    // The state at t in [previousTime(), time()].
    virtual void stateAt(const Rhs& rhs, double t, State& out) = 0;
    virtual double time() const = 0;
    virtual double previousTime() const = 0;
    virtual const State& state() const = 0;
    long steps() const { return m_steps; }

protected:
    long m_steps = 0;
};

// No step of an adaptive stepper is longer than maxStep (s): at rest the error estimate is zero
// and the steps would otherwise grow without bound, so that a change made in the window would
// wait for a step of many seconds to end. A trial step that ends non-finite is taken again from
// its start, ten times shorter (odeint itself accepts it: its error test NaN > 1 is false).
std::unique_ptr<StepperDriver> makeStepper(const IntegratorSettings& settings, double maxStep);

}  // namespace gyro
