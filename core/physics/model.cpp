#include "model.h"

#include "core/control/controllers.h"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>

namespace gyro {

namespace {

const Vec3 kUp = Vec3::UnitZ();  // a3^(0)

// Everything about one state that the equations of motion and the diagnostics share.
struct Frames {
    Mat3 C1, C2, C3;     // A^(0,1), A^(0,2), A^(0,3)
    Vec3 rho1, rho2, rho3;  // mass-centre offsets, inertial, m
    Mat3 I1, I2, I3;     // inertias about the mass centres, inertial, kg m^2
    Vec3 v, w1, w2, w3, e;  // e = a3^(2), the spin axis
    double thd;
};

Frames framesOf(const State& x, const Parameters& p) {
    Frames f;
    Quat s = quatAt(x, idx::p);
    f.C1 = rotationMatrix(s);
    f.C2 = f.C1 * rotationMatrix(quatAt(x, idx::q));
    f.C3 = f.C2 * rotationAboutZ(x[idx::theta]);

    f.rho1 = f.C1 * p.R1;
    f.rho2 = f.C2 * p.R2;
    f.rho3 = f.C2 * p.R3;
    f.I1 = f.C1 * p.J1.asDiagonal() * f.C1.transpose();
    f.I2 = f.C2 * p.J2.asDiagonal() * f.C2.transpose();
    f.I3 = f.C3 * p.J3.asDiagonal() * f.C3.transpose();
    f.v = vec3At(x, idx::v);
    f.w1 = vec3At(x, idx::w1);
    f.w2 = vec3At(x, idx::w2);
    f.thd = x[idx::thd];
    f.e = f.C2.col(2);
    f.w3 = f.w2 + f.thd * f.e;
    return f;
}

}  // namespace

Vec3 Model::contactSlipVelocity(const State& x, const Parameters& p) {
    const Vec3 rs(0, 0, -p.r);
    return vec3At(x, idx::v) + vec3At(x, idx::w1).cross(rs);
}

namespace {

control::Observation observation(const State& x, const Mat3& C2, double t) {
    control::Observation o;
    o.t = t;
    o.shellAttitude = quatAt(x, idx::p);
    o.caseAttitude = quatAt(x, idx::q);
    o.caseFrame = C2;
    o.position = vec3At(x, idx::r0);
    o.velocity = vec3At(x, idx::v);
    o.shellRate = vec3At(x, idx::w1);
    o.caseRate = vec3At(x, idx::w2);
    o.gyroSpinRate = x[idx::thd];
    return o;
}

// tau2^(2) of the segment's controller in the state x, whose case frame is C2 = A^(0,2), clipped.
Vec3 motorTorqueIn(const State& x, const Mat3& C2, const SegmentContext& ctx) {
    if (ctx.controller == nullptr) return Vec3::Zero();
    const Vec3 tau = ctx.sampled ? ctx.heldTorque : ctx.controller->torque(observation(x, C2, ctx.segmentStart));
    return control::clipTorque(tau, ctx.torqueLimit);
}

}  // namespace

Vec3 Model::motorTorque(const State& x, const SegmentContext& ctx) {
    const Mat3 C2 = rotationMatrix(quatAt(x, idx::p)) * rotationMatrix(quatAt(x, idx::q));
    return motorTorqueIn(x, C2, ctx);
}

control::Observation Model::observe(const State& x, double t) {
    return observation(x, rotationMatrix(quatAt(x, idx::p)) * rotationMatrix(quatAt(x, idx::q)), t);
}

control::PathSettings pathSettings(const Parameters& p) {
    control::PathSettings path;
    path.kind = p.path;
    path.goal = p.goal;
    path.waypoints = p.waypoints.points;
    path.speed = p.path_speed;
    path.radius = p.path_radius;
    return path;
}

std::unique_ptr<control::Controller> makeController(const Parameters& p) {
    control::ControllerSettings s;
    s.impulse = p.impulse;
    s.impulseStart = p.impulse_start;
    s.impulseDuration = p.impulse_t;
    s.K1 = p.K1;
    s.K2 = p.K2;
    s.desiredShellRate = p.w_d;
    s.setPointStep = p.t_d;
    control::GoalSettings& goal = s.goal;
    goal.shellRadius = p.r;
    goal.robot.J2 = p.J2;
    goal.robot.J3 = p.J3;
    goal.robot.mu_i = p.friction_internal ? p.mu_i : 0.0;
    goal.robot.g = p.g;
    goal.path = pathSettings(p);
    goal.gains.K1 = p.K1;
    goal.gains.kp = p.goal_kp;
    goal.gains.ki = p.goal_ki;
    goal.gains.Kz = p.goal_Kz;
    goal.gains.Kc = p.goal_Kc;
    goal.samplePeriod = p.goal_dt;
    goal.torqueLimit = torqueLimit(p);
    if (p.offset_feedforward) goal.knownOffset = innerOffsetMoment(p);
    return control::controllers()[static_cast<std::size_t>(p.controller)].make(s);
}

namespace {

// The mass matrix of MODEL.md section 4 for the speeds z = [v, w1, w2, thd], by its blocks. It is
// symmetric positive definite:
//   [ Mt I      -m1 S1    -S23      0      ]
//   [ m1 S1      K1        0        0      ]
//   [ S23        0         K2       I3 e   ]
//   [ 0          0       (I3 e)^T   e.I3 e ]
struct MassBlocks {
    double Mt;    // kg, total mass
    Mat3 m1S1;    // m1 skew(rho1), kg m
    Mat3 S23;     // m2 skew(rho2) + m3 skew(rho3), kg m
    Mat3 K1;      // I1 - m1 S1 S1: the shell about the centre, kg m^2
    Mat3 K2;      // I2 + I3 - m2 S2 S2 - m3 S3 S3: case and rotor about the centre, kg m^2
    Vec3 I3e;     // I3 e, kg m^2
    double eI3e;  // e . I3 e, kg m^2
};

// The right-hand side Q - h split like z: forces (N), torques on the shell and on case and rotor
// (N m, inertial), and the torque on the rotor about its axis (N m).
struct RhsBlocks {
    Vec3 force, shellTorque, innerTorque;
    double rotorTorque;
};

struct Accelerations {
    Vec3 v, w1, w2;  // m/s^2, rad/s^2, inertial
    double thd;      // rad/s^2
};

// Both contact modes leave 7 rows in u = [w1, w2, thd] of the shape
//   [ A11  A12  0     ] [w1_dot ]   [b1]
//   [ A21  A22  I3 e  ] [w2_dot ] = [b2]
//   [ 0  (I3 e)^T e.I3e] [thd_dot]   [b3]
// solved by blocks: the rotor row first, then the Schur complement of the case block, with 3x3
// inverses in closed form (each block is a well-conditioned inertia; no square root, no long chain
// of divisions as in a 7x7 factorisation).
struct ReducedSystem {
    Mat3 A11, A12, A21, A22;
    Vec3 b1, b2;
    double b3;
};

Accelerations solveReduced(const ReducedSystem& s, const MassBlocks& m) {
    const double rotorInverse = 1.0 / m.eI3e;
    const Mat3 A22r = s.A22 - (rotorInverse * m.I3e) * m.I3e.transpose();
    const Vec3 b2r = s.b2 - (rotorInverse * s.b3) * m.I3e;
    const Mat3 X = A22r.inverse();
    const Mat3 A12X = s.A12 * X;
    const Mat3 S = s.A11 - A12X * s.A21;
    Accelerations a;
    a.w1 = S.inverse() * (s.b1 - A12X * b2r);
    a.w2 = X * (b2r - s.A21 * a.w1);
    a.thd = rotorInverse * (s.b3 - m.I3e.dot(a.w2));
    return a;
}

// Sticking: Psi_dot = v_dot + w1_dot x r_s = 0, so u = [w1, w2, thd] are the minimal speeds and
// v_dot = r_s x w1_dot. The translational rows give the contact force f = B w1_dot - S23 w2_dot
// - r0 with B = Mt Srs - m1 S1; eliminating it leaves N u_dot = b with N symmetric positive
// definite (N11 = K1 + m1 S1 Srs - Srs B, N12 = Srs S23), less the rolling and spin friction
// torques t_N f_z on the shell rows, which depend on u through f_z.
Accelerations solveSticking(const MassBlocks& m, const RhsBlocks& q, const Vec3& rs, const Vec3& torquePerNormal,
                            Vec3& contactForce) {
    const Mat3 Srs = skew(rs);
    const Mat3 B = m.Mt * Srs - m.m1S1;
    ReducedSystem s;
    // f_z = B.row(2) w1_dot - S23.row(2) w2_dot - r0_z.
    s.A11 = m.K1 + m.m1S1 * Srs - Srs * B - torquePerNormal * B.row(2);
    s.A12 = Srs * m.S23 + torquePerNormal * m.S23.row(2);
    s.A21 = (Srs * m.S23).transpose();
    s.A22 = m.K2;
    s.b1 = q.shellTorque - rs.cross(q.force) - q.force.z() * torquePerNormal;
    s.b2 = q.innerTorque;
    s.b3 = q.rotorTorque;
    Accelerations a = solveReduced(s, m);
    a.v = rs.cross(a.w1);
    contactForce = B * a.w1 - m.S23 * a.w2 - q.force;
    return a;
}

// Slipping or frictionless: the contact force is lambda_Phi F_N (F_N = a3^(0) plus the kinetic
// friction per newton; on the shell rows its torque r_s x F_N plus the rolling and spin friction
// t_N), and the one constraint is v_dot_z = 0. The translational rows
// Mt v_dot = r0 + s + F_N lambda_Phi, s = m1 S1 w1_dot + S23 w2_dot, give with v_dot_z = 0
//   lambda_Phi = -(r0 + s)_z / F_N,z,   v_dot = Pi (r0 + s) / Mt,   Pi = I - F_N a3^T / F_N,z,
// which leaves the 7 rows in u. Eliminating the large translational terms first keeps the
// shell's angular acceleration accurate (the unconstrained response and the contact's response
// to it would cancel).
Accelerations solveSlipping(const MassBlocks& m, const RhsBlocks& q, const Vec3& rs, const Vec3& forcePerNormal,
                            const Vec3& torquePerNormal, double& normalForce) {
    const double fz = forcePerNormal.z();
    const Vec3 perVertical = forcePerNormal / fz;
    // The shell and inner rows depend on r0 + s through G1 (r0 + s) and G2 (r0 + s). X Pi is X
    // with its third column less X F_N / F_N,z.
    Mat3 G1 = m.m1S1 / m.Mt, G2 = m.S23 / m.Mt;
    G1.col(2) -= G1 * perVertical;
    G2.col(2) -= G2 * perVertical;
    G1.col(2) += (rs.cross(forcePerNormal) + torquePerNormal) / fz;
    ReducedSystem s;
    s.A11 = m.K1 + G1 * m.m1S1;
    s.A12 = G1 * m.S23;
    s.A21 = G2 * m.m1S1;
    s.A22 = m.K2 + G2 * m.S23;
    s.b1 = q.shellTorque - G1 * q.force;
    s.b2 = q.innerTorque - G2 * q.force;
    s.b3 = q.rotorTorque;
    Accelerations a = solveReduced(s, m);
    const Vec3 total = q.force + m.m1S1 * a.w1 + m.S23 * a.w2;  // r0 + s
    normalForce = -total.z() / fz;
    a.v = (total - total.z() * perVertical) / m.Mt;
    a.v.z() = 0;
    return a;
}

}  // namespace

void Model::derivative(const State& x, State& dxdt, const SegmentContext& ctx, ContactSolution* out) {
    const Parameters& p = *ctx.params;
    const Frames f = framesOf(x, p);
    const Vec3 rs(0, 0, -p.r);  // contact point from the centre, inertial
    const double m1 = p.m1, m2 = p.m2, m3 = p.m3, Mt = m1 + m2 + m3;

    //---- the mass matrix (MODEL.md section 4), speeds [v, w1, w2, thd] ----
    MassBlocks mass;
    mass.Mt = Mt;
    mass.m1S1 = skew(m1 * f.rho1);
    mass.S23 = skew(m2 * f.rho2 + m3 * f.rho3);
    // skew(a)^2 = a a^T - |a|^2 I
    const auto skewSquared = [](const Vec3& a) -> Mat3 { return a * a.transpose() - a.squaredNorm() * Mat3::Identity(); };
    mass.K1 = f.I1 - m1 * skewSquared(f.rho1);
    mass.K2 = f.I2 + f.I3 - m2 * skewSquared(f.rho2) - m3 * skewSquared(f.rho3);
    mass.I3e = f.I3 * f.e;
    mass.eI3e = f.e.dot(mass.I3e);

    //---- the velocity terms h ----
    const Vec3 a1 = f.w1.cross(f.w1.cross(f.rho1));
    const Vec3 a2 = f.w2.cross(f.w2.cross(f.rho2));
    const Vec3 a3 = f.w2.cross(f.w2.cross(f.rho3));
    const Vec3 g3 = f.thd * (f.I3 * f.w2.cross(f.e)) + f.w3.cross(f.I3 * f.w3);

    //---- the applied generalized forces Q (gravity, the motor, the drive friction); rhs = Q - h ----
    const Vec3 tau2 = motorTorqueIn(x, f.C2, ctx);
    Vec3 internal = f.C2 * tau2;  // torque on the case from the shell, inertial
    if (p.friction_internal) internal -= p.mu_i * (f.w2 - f.w1);
    RhsBlocks rhs;
    rhs.force = -Mt * p.g * kUp - (m1 * a1 + m2 * a2 + m3 * a3);
    rhs.shellTorque = f.rho1.cross(-m1 * p.g * kUp) - internal - (m1 * f.rho1.cross(a1) + f.w1.cross(f.I1 * f.w1));
    rhs.innerTorque = (m2 * f.rho2 + m3 * f.rho3).cross(-p.g * kUp) + internal -
                      (m2 * f.rho2.cross(a2) + m3 * f.rho3.cross(a3) + f.w2.cross(f.I2 * f.w2) + g3);
    rhs.rotorTorque = -f.e.dot(g3);

    //---- the contact: torques on the shell per newton of normal force (rolling, spin friction; inertial) ----
    Vec3 rollingPerNormal = Vec3::Zero(), spinPerNormal = Vec3::Zero();
    if (p.friction_rolling)
        rollingPerNormal = p.mu_r / std::sqrt(f.v.squaredNorm() + p.v_eps * p.v_eps) * f.v.cross(kUp);
    if (p.friction_spin) spinPerNormal = -p.mu_z * f.w1.z() * kUp;
    const Vec3 torquePerNormal = rollingPerNormal + spinPerNormal;

    //---- the accelerations and the contact force, sticking or slipping (MODEL.md sections 3 and 4) ----
    Accelerations acc;
    double normalForce = 0;
    Vec3 friction = Vec3::Zero();
    if (ctx.mode == ContactMode::Stick) {
        Vec3 contactForce;
        acc = solveSticking(mass, rhs, rs, torquePerNormal, contactForce);
        friction = Vec3(contactForce.x(), contactForce.y(), 0);
        normalForce = contactForce.z();
    } else {
        // Every contact term is a multiple of lambda_Phi.
        Vec3 forcePerNormal = kUp;
        if (ctx.mode == ContactMode::Slip) {
            const Vec3 psi = f.v + f.w1.cross(rs);
            const double speed = std::hypot(psi.x(), psi.y());
            Vec3 frictionDirection;  // unit, horizontal: the direction of the kinetic force
            if (speed > kSlipSpeedFloor) {
                const double continued = psi.dot(ctx.slipReference) < 0 ? -1.0 : 1.0;
                frictionDirection = -continued * Vec3(psi.x(), psi.y(), 0) / speed;
            } else {
                frictionDirection = ctx.slipStartFrictionDirection;
            }
            forcePerNormal += p.mu_k * frictionDirection;
        }
        acc = solveSlipping(mass, rhs, rs, forcePerNormal, torquePerNormal, normalForce);
        friction = normalForce * Vec3(forcePerNormal.x(), forcePerNormal.y(), 0);
    }

    //---- the kinematics: the state's rates ----
    for (int i = 0; i < 3; ++i) dxdt[idx::r0 + i] = f.v[i];
    putQuat(dxdt, idx::p, eulerRate(quatAt(x, idx::p), f.C1.transpose() * f.w1));
    putQuat(dxdt, idx::q, eulerRate(quatAt(x, idx::q), f.C2.transpose() * (f.w2 - f.w1)));
    dxdt[idx::theta] = f.thd;
    putVec3(dxdt, idx::v, acc.v);
    putVec3(dxdt, idx::w1, acc.w1);
    putVec3(dxdt, idx::w2, acc.w2);
    dxdt[idx::thd] = acc.thd;
    // The ledger's rates are stateDerivative's (core/physics/ledger.h); here every row of dxdt is defined.
    for (int k = 0; k < kLedgerSize; ++k) dxdt[idx::ledger + k] = 0;

    //---- what the caller wants to see of the contact and the motor ----
    if (out != nullptr) {
        out->normalForce = normalForce;
        out->frictionForce = friction;
        out->motorTorque = tau2;
        out->motorTorqueInertial = f.C2 * tau2;
        out->internalFrictionTorque = internal - out->motorTorqueInertial;
        out->rollingTorque = normalForce * rollingPerNormal;
        out->spinTorque = normalForce * spinPerNormal;
    }
}

State Model::initialState(const Parameters& p) {
    State x{};
    const Vec3 rs(0, 0, -p.r);
    putVec3(x, idx::r0, Vec3(0, 0, p.r));
    putQuat(x, idx::p, Quat(1, 0, 0, 0));
    putQuat(x, idx::q, Quat(1, 0, 0, 0));
    x[idx::theta] = 0;
    putVec3(x, idx::v, -p.w10_0.cross(rs));  // rolling: Psi = 0
    putVec3(x, idx::w1, p.w10_0);
    putVec3(x, idx::w2, p.w10_0);  // the case turns with the shell: omega_21 = 0
    x[idx::thd] = p.theta_dot0;
    return x;
}

Diagnostics diagnose(const State& x, const Parameters& p) {
    const Frames f = framesOf(x, p);
    const Vec3 rs(0, 0, -p.r);
    const Vec3 v1 = f.v + f.w1.cross(f.rho1), v2 = f.v + f.w2.cross(f.rho2), v3 = f.v + f.w2.cross(f.rho3);
    Diagnostics d;
    // H about the contact point x_P = r0 + r_s: sum I_i w_i + m_i (c_i - x_P) x v_i.
    d.angularMomentum = f.I1 * f.w1 + f.I2 * f.w2 + f.I3 * f.w3 + p.m1 * (f.rho1 - rs).cross(v1) +
                        p.m2 * (f.rho2 - rs).cross(v2) + p.m3 * (f.rho3 - rs).cross(v3);
    d.kineticShell = 0.5 * (p.m1 * v1.squaredNorm() + f.w1.dot(f.I1 * f.w1));
    d.kineticCase = 0.5 * (p.m2 * v2.squaredNorm() + f.w2.dot(f.I2 * f.w2));
    d.kineticRotor = 0.5 * (p.m3 * v3.squaredNorm() + f.w3.dot(f.I3 * f.w3));
    const double z0 = x[idx::r0 + 2];
    d.potential = p.g * (p.m1 * (z0 + f.rho1.z()) + p.m2 * (z0 + f.rho2.z()) + p.m3 * (z0 + f.rho3.z()));
    d.energy = d.kineticShell + d.kineticCase + d.kineticRotor + d.potential;
    d.spinAxis = f.e;
    d.tilt = std::acos(std::clamp(f.e.z(), -1.0, 1.0));
    d.innerMomentum = f.I2 * f.w2 + f.I3 * f.w3 + p.m2 * f.rho2.cross(f.w2.cross(f.rho2)) +
                      p.m3 * f.rho3.cross(f.w2.cross(f.rho3));
    return d;
}

Vec3 innerOffsetMoment(const Parameters& p) { return p.m2 * p.R2 + p.m3 * p.R3; }

double nutationPeriodEstimate(const Parameters& p) {
    return nutationPeriodExact(p, p.J3.z() * std::abs(p.theta_dot0));
}

double nutationPeriodExact(const Parameters& p, double innerMomentumMagnitude) {
    const double A = p.J2.x() + p.J3.x(), B = p.J2.y() + p.J3.y();
    return 2.0 * M_PI * std::sqrt(A * B) / innerMomentumMagnitude;
}

}  // namespace gyro
