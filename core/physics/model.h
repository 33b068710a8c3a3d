// The three-body model of the gyro-driven sphere (MODEL.md sections 2-4 and 7).
//
// Glossary (MODEL.md symbols -> names here):
//   a^(0) inertial frame (a3^(0) up), a^(1) shell, a^(2) gyro case, a^(3) rotor.
//   r0          shell centre, inertial                        State::position
//   p, q        Euler parameters of a^(1)/a^(0), a^(2)/a^(1)  State::shellAttitude, caseAttitude
//   theta       rotor angle about a3^(2)                      State::rotorAngle
//   v = r0_dot  centre velocity, inertial                     State::velocity
//   w1 = omega_10, w2 = omega_20, inertial components        shellAngularVelocity, caseAngularVelocity
//   thd = theta_dot                                           gyroSpinRate
//   C1 = A^(0,1), C2 = A^(0,2), rho_i = R_i in inertial components
//   lambda_Phi  normal contact force                          ContactSolution::normalForce
//   lambda_Psi  tangential stick force                        ContactSolution::frictionForce
//   Psi         contact-point slip velocity v - r_s x w1      contactSlipVelocity()
//   tau2        motor torque on the case, a^(2)               ContactSolution::motorTorque
//
// Formulation: Kane's equations with the speeds z = [v, w1, w2, thd] in inertial components
// (MODEL.md section 4). Integrating inertial speeds makes the stick constraint Psi = v + w1 x r_s
// linear in the state, so Runge-Kutta steps keep it to round-off. The rotor's inertia is
// I3 = C3 J3 C3^T with C3 = C2 A^(2,3)(theta): a non-axisymmetric rotor is handled exactly too.
#pragma once

#include "kinematics.h"
#include "parameters.h"
#include "core/control/controller.h"

#include <array>
#include <cmath>
#include <memory>

namespace gyro {

// The state: the physics (xi, eta: 22 numbers), then the energy ledger's quadratures
// (core/physics/ledger.h), which the physics never reads.
constexpr int kPhysicsStateSize = 22;
constexpr int kLedgerSize = 6;
constexpr int kStateSize = kPhysicsStateSize + kLedgerSize;
using State = std::array<double, kStateSize>;

// Offsets of each block inside State.
namespace idx {
constexpr int r0 = 0, p = 3, q = 7, theta = 11, v = 12, w1 = 15, w2 = 18, thd = 21, ledger = 22;
}

inline Vec3 vec3At(const State& x, int i) { return {x[i], x[i + 1], x[i + 2]}; }
inline Quat quatAt(const State& x, int i) { return {x[i], x[i + 1], x[i + 2], x[i + 3]}; }
inline void putVec3(State& x, int i, const Vec3& a) { x[i] = a.x(), x[i + 1] = a.y(), x[i + 2] = a.z(); }
inline void putQuat(State& x, int i, const Quat& a) {
    for (int k = 0; k < 4; ++k) x[i + k] = a[k];
}

enum class ContactMode {
    Stick,         // Psi = 0 enforced; the tangential force is a constraint force
    Slip,          // kinetic friction -mu_k lambda_Phi Psi/|Psi|
    Frictionless,  // sliding friction switched off: no tangential force at all
};

// What the right-hand side needs besides the state; constant over one integration segment.
struct SegmentContext {
    const Parameters* params = nullptr;
    ContactMode mode = ContactMode::Stick;
    // Slip only. The unit slip direction expected in this step (Psi/|Psi| at the step's start, or
    // -(last stick force direction) just after a stick->slip switch). The kinetic friction is
    // continued smoothly through Psi = 0 (the direction is not allowed to flip inside a step), so
    // that the slip->stick event Psi . slipReference = 0 is a plain sign change on dense output.
    Vec3 slipReference = Vec3::UnitX();
    // Slip only: the friction direction used while |Psi| is below kSlipSpeedFloor, i.e. at the
    // switching instant ("along the last stick friction force", MODEL.md section 4).
    Vec3 slipStartFrictionDirection = -Vec3::UnitX();
    // The motor's controller (core/control/controller.h); null: no torque. Its torque is clipped
    // per case-frame component to torqueLimit (N m; infinite: as the controller gives it).
    const control::Controller* controller = nullptr;
    bool sampled = false;               // the controller is sampled: heldTorque is its torque
    Vec3 heldTorque = Vec3::Zero();     // N m, case frame: a sampled controller's last sample
    double segmentStart = 0;            // s: the observation's time for a continuous controller
    double torqueLimit = INFINITY;      // N m, per case-frame component
};

// The contact, friction and motor quantities solved with the accelerations.
struct ContactSolution {
    double normalForce = 0;             // N, lambda_Phi
    Vec3 frictionForce = Vec3::Zero();  // N, tangential contact force on the shell, inertial
    Vec3 motorTorque = Vec3::Zero();    // N m, tau2 in the case frame a^(2)
    // The torques behind the accelerations, inertial, N m (for the energy ledger, core/physics/ledger.h).
    Vec3 motorTorqueInertial = Vec3::Zero();     // C2 tau2, on the case (the shell gets the opposite)
    Vec3 internalFrictionTorque = Vec3::Zero();  // -mu_i omega_21, on the case (the shell: opposite)
    Vec3 rollingTorque = Vec3::Zero();           // M_r, on the shell
    Vec3 spinTorque = Vec3::Zero();              // M_z, on the shell
};

constexpr double kSlipSpeedFloor = 1e-13;  // m/s: below it the slip direction is undefined

class Model {
public:
    // State derivative at time t (MODEL.md sections 2-4). Solves lambda_Phi, the tangential force
    // and the accelerations together (the contact rows eliminated, then 3x3 blocks: model.cpp).
    // Every row of dxdt is written; the ledger's rows are zero (stateDerivative fills them).
    static void derivative(const State& x, State& dxdt, const SegmentContext& ctx, ContactSolution* out = nullptr);

    // The motor torque tau2^(2) of the segment's controller (MODEL.md section 5), clipped.
    static Vec3 motorTorque(const State& x, const SegmentContext& ctx);
    // What the controller senses in the state x at time t.
    static control::Observation observe(const State& x, double t);

    // The initial state of MODEL.md section 6 for this parameter set.
    static State initialState(const Parameters& p);

    static Vec3 contactSlipVelocity(const State& x, const Parameters& p);  // Psi, m/s, inertial
};

// Diagnostics of one state (MODEL.md section 7).
struct Diagnostics {
    Vec3 angularMomentum;  // kg m^2/s, H about the contact point, inertial
    double energy;         // J, kinetic + gravitational (zero level: floor): the sum of the four below
    double kineticShell;   // J, shell translation and rotation
    double kineticCase;    // J, gyro case
    double kineticRotor;   // J, rotor
    double potential;      // J, gravity, zero level the floor
    Vec3 spinAxis;         // gyro axis a3^(3), inertial unit vector
    double tilt;           // rad, eta = arccos(a3^(0) . a3^(3))
    Vec3 innerMomentum;    // kg m^2/s, case + rotor about the geometric centre, relative to it
};

Diagnostics diagnose(const State& x, const Parameters& p);

// kg m, case frame a^(2): the inner subsystem's offset mass moment c23^(2) = m2 R2 + m3 R3, what
// the goal controller estimates (docs/control.md section 4).
Vec3 innerOffsetMoment(const Parameters& p);
// The goal controller's reference as the parameters give it (goal, path, waypoints, path_speed, path_radius).
control::PathSettings pathSettings(const Parameters& p);

// The controller p chooses (core/control/controllers.h), made from the controller rows of p.
std::unique_ptr<control::Controller> makeController(const Parameters& p);

// The estimate T = 2 pi sqrt((J2x + J3x)(J2y + J3y)) / (J3z |theta_dot|) of MODEL.md section 7.
double nutationPeriodEstimate(const Parameters& p);
// The free dual-spin period with |h| (the inner subsystem's own angular momentum) in place of
// J3z |theta_dot|: exact for the free, axisymmetric inner subsystem.
double nutationPeriodExact(const Parameters& p, double innerMomentumMagnitude);

}  // namespace gyro
