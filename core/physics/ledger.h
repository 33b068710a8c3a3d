// The energy ledger: where the mechanical energy is and where it went.
//
// The motor work and the energy each friction takes are integrated as quadratures in the state
// (slots idx::ledger + ledger::*), on the integrator's own steps, so that they are exact to its
// tolerance. They never feed back: the physics right-hand side does not read them, and the
// steppers' error control ignores them (steppers.cpp), so the trajectory is bit-identical with
// and without them.
//
// Powers (docs/model.md, "Energy ledger"), each the power of a generalized force on the speeds
// z = [v, w1, w2, thd], all vectors inertial:
//   motor      P_m = T_m . (w2 - w1),  T_m = C2 tau2^(2)   (on the case; the shell gets -T_m)
//   internal   D_i = mu_i |w2 - w1|^2                      (torque -mu_i (w2 - w1) on the case)
//   sliding    D_s = -f . Psi  while slipping (f the kinetic force at the contact point, whose
//              material velocity is Psi); 0 while sticking (Psi = 0) or frictionless
//   rolling    D_r = -M_r . w1                             (M_r the rolling torque on the shell)
//   spin       D_z = -M_z . w1 = mu_z lambda_Phi w1z^2
// Gravity is in the potential energy; the normal force does no work (z_dot = 0); the rotor spins
// freely on its axis. So dE/dt = P_m - (D_s + D_r + D_z + D_i) and
//   energy(t) - energy(0) = work_motor(t) - (dissipated_sliding + rolling + spin + internal)(t).
#pragma once

#include "model.h"

namespace gyro {

// Offsets of the ledger slots from idx::ledger.
namespace ledger {
constexpr int workMotor = 0;   // J, work of the motor torque pair on case and shell
constexpr int sliding = 1;     // J, taken by kinetic slip friction
constexpr int rolling = 2;     // J, taken by rolling friction
constexpr int spin = 3;        // J, taken by spin friction
constexpr int internal = 4;    // J, taken by the internal drive friction
constexpr int origin = 5;      // J, energy at t = 0 plus every jump a live change of the mass
                               // centres made (the ledger's zero); constant between changes
static_assert(origin + 1 == kLedgerSize);
}  // namespace ledger

// The rates of the ledger's quadratures at one state, W.
struct LedgerPowers {
    double motor = 0;     // power of the motor into the mechanical energy
    double sliding = 0;   // dissipation rates: energy taken per second by each friction
    double rolling = 0;
    double spin = 0;
    double internal = 0;
};

// The powers from the contact solution the right-hand side computed for x in ctx.
LedgerPowers ledgerPowers(const State& x, const ContactSolution& c, const SegmentContext& ctx);

// The whole state derivative: the physics from Model::derivative and the ledger quadratures
// from ledgerPowers (zero when integrateLedger is false). The physics part is the same either way.
void stateDerivative(const State& x, State& dxdt, const SegmentContext& ctx, bool integrateLedger,
                     ContactSolution* out = nullptr);

// Starts the ledger of a run at x: every quadrature zero, the origin at energy (J).
void startLedger(State& x, double energy);

// The ledger of one sampled state: the energies from its diagnostics, the quadratures from x.
struct EnergyLedger {
    double keShell = 0, keCase = 0, keRotor = 0, pe = 0;  // J, where the energy is
    double workMotor = 0;                                  // J, what the motor put in
    double dissipatedSliding = 0, dissipatedRolling = 0, dissipatedSpin = 0, dissipatedInternal = 0;  // J
    double origin = 0;  // J, the ledger's zero (see ledger::origin)
    // J: energy - origin - (workMotor - every dissipation); zero to the integrator's tolerance.
    double residual = 0;
    double dissipated() const { return dissipatedSliding + dissipatedRolling + dissipatedSpin + dissipatedInternal; }
    // J: the largest magnitude of the nine named entries (the scale the residual is judged by).
    double largestEntry() const;
};

EnergyLedger energyLedger(const State& x, const Diagnostics& d);

}  // namespace gyro
