#include "model.h"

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

using Mat10 = Eigen::Matrix<double, 10, 10>;
using Vec10 = Eigen::Matrix<double, 10, 1>;

}  // namespace

Vec3 Model::contactSlipVelocity(const State& x, const Parameters& p) {
    const Vec3 rs(0, 0, -p.r);
    return vec3At(x, idx::v) + vec3At(x, idx::w1).cross(rs);
}

namespace {

// tau2^(2) from the case frame C2 = A^(0,2) and the inertial rates w1, w2.
Vec3 motorTorqueIn(const Mat3& C2, const Vec3& w1, const Vec3& w2, const SegmentContext& ctx) {
    const Parameters& p = *ctx.params;
    switch (p.controller) {
    case ControllerKind::None: return Vec3::Zero();
    case ControllerKind::Impulse: return ctx.impulseActive ? p.impulse : Vec3::Zero();
    case ControllerKind::Feedback: {
        Vec3 caseRate = C2.transpose() * w2;  // omega_20^(2)
        caseRate.z() = 0;
        return p.K1 * (C2.transpose() * (w1 - ctx.desiredShellRate)) - p.K2 * caseRate;
    }
    }
    return Vec3::Zero();
}

}  // namespace

Vec3 Model::motorTorque(const State& x, const SegmentContext& ctx) {
    const Mat3 C2 = rotationMatrix(quatAt(x, idx::p)) * rotationMatrix(quatAt(x, idx::q));
    return motorTorqueIn(C2, vec3At(x, idx::w1), vec3At(x, idx::w2), ctx);
}

void Model::derivative(const State& x, State& dxdt, const SegmentContext& ctx, ContactSolution* out) {
    const Parameters& p = *ctx.params;
    const Frames f = framesOf(x, p);
    const Vec3 rs(0, 0, -p.r);  // contact point from the centre, inertial
    const Mat3 Srs = skew(rs);
    const double m1 = p.m1, m2 = p.m2, m3 = p.m3, Mt = m1 + m2 + m3;

    // Mass matrix (MODEL.md section 4), speeds [v, w1, w2, thd].
    const Mat3 S1 = skew(f.rho1), S2 = skew(f.rho2), S3 = skew(f.rho3);
    const Mat3 S23 = m2 * S2 + m3 * S3;
    const Vec3 I3e = f.I3 * f.e;
    Mat10 M = Mat10::Zero();
    M.block<3, 3>(0, 0) = Mt * Mat3::Identity();
    M.block<3, 3>(0, 3) = -m1 * S1;
    M.block<3, 3>(3, 0) = m1 * S1;
    M.block<3, 3>(0, 6) = -S23;
    M.block<3, 3>(6, 0) = S23;
    M.block<3, 3>(3, 3) = f.I1 - m1 * S1 * S1;
    M.block<3, 3>(6, 6) = f.I2 + f.I3 - m2 * S2 * S2 - m3 * S3 * S3;
    M.block<3, 1>(6, 9) = I3e;
    M.block<1, 3>(9, 6) = I3e.transpose();
    M(9, 9) = f.e.dot(I3e);

    // Velocity terms h.
    const Vec3 a1 = f.w1.cross(f.w1.cross(f.rho1));
    const Vec3 a2 = f.w2.cross(f.w2.cross(f.rho2));
    const Vec3 a3 = f.w2.cross(f.w2.cross(f.rho3));
    const Vec3 g3 = f.thd * (f.I3 * f.w2.cross(f.e)) + f.w3.cross(f.I3 * f.w3);

    // Applied generalized forces Q, then rhs = Q - h.
    const Vec3 tau2 = motorTorqueIn(f.C2, f.w1, f.w2, ctx);
    Vec3 internal = f.C2 * tau2;  // torque on the case from the shell, inertial
    if (p.friction_internal) internal -= p.mu_i * (f.w2 - f.w1);
    Vec10 rhs;
    rhs.segment<3>(0) = -Mt * p.g * kUp - (m1 * a1 + m2 * a2 + m3 * a3);
    rhs.segment<3>(3) = f.rho1.cross(-m1 * p.g * kUp) - internal - (m1 * f.rho1.cross(a1) + f.w1.cross(f.I1 * f.w1));
    rhs.segment<3>(6) = (m2 * f.rho2 + m3 * f.rho3).cross(-p.g * kUp) + internal -
                        (m2 * f.rho2.cross(a2) + m3 * f.rho3.cross(a3) + f.w2.cross(f.I2 * f.w2) + g3);
    rhs[9] = -f.e.dot(g3);

    // Torques on the shell per newton of normal force: rolling and spin friction (inertial).
    Vec3 rollingPerNormal = Vec3::Zero(), spinPerNormal = Vec3::Zero();
    if (p.friction_rolling)
        rollingPerNormal = p.mu_r / std::sqrt(f.v.squaredNorm() + p.v_eps * p.v_eps) * f.v.cross(kUp);
    if (p.friction_spin) spinPerNormal = -p.mu_z * f.w1.z() * kUp;
    const Vec3 torquePerNormal = rollingPerNormal + spinPerNormal;

    Eigen::Matrix<double, 10, 1> acc;
    double normalForce = 0;
    Vec3 friction = Vec3::Zero();
    if (ctx.mode == ContactMode::Stick) {
        // Unknowns [z_dot, f]; rows: M z_dot - G^T f - (friction torques) f_z = rhs, Psi_dot = 0.
        Eigen::Matrix<double, 13, 13> A = Eigen::Matrix<double, 13, 13>::Zero();
        Eigen::Matrix<double, 13, 1> b = Eigen::Matrix<double, 13, 1>::Zero();
        A.topLeftCorner<10, 10>() = M;
        A.block<3, 3>(0, 10) = -Mat3::Identity();
        A.block<3, 3>(3, 10) = -Srs;
        A.block<3, 1>(3, 12) -= torquePerNormal;
        A.block<3, 3>(10, 0) = Mat3::Identity();
        A.block<3, 3>(10, 3) = -Srs;  // v_dot + w1_dot x r_s = 0
        b.head<10>() = rhs;
        const Eigen::Matrix<double, 13, 1> sol = A.partialPivLu().solve(b);
        acc = sol.head<10>();
        friction = Vec3(sol[10], sol[11], 0);
        normalForce = sol[12];
    } else {
        // Unknowns [z_dot, lambda_Phi]: every contact term is a multiple of lambda_Phi.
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
        Eigen::Matrix<double, 11, 11> A = Eigen::Matrix<double, 11, 11>::Zero();
        Eigen::Matrix<double, 11, 1> b = Eigen::Matrix<double, 11, 1>::Zero();
        A.topLeftCorner<10, 10>() = M;
        A.block<3, 1>(0, 10) = -forcePerNormal;
        A.block<3, 1>(3, 10) = -(rs.cross(forcePerNormal) + torquePerNormal);
        A(10, 2) = 1.0;  // holonomic: z_ddot = 0
        b.head<10>() = rhs;
        const Eigen::Matrix<double, 11, 1> sol = A.partialPivLu().solve(b);
        acc = sol.head<10>();
        normalForce = sol[10];
        friction = normalForce * Vec3(forcePerNormal.x(), forcePerNormal.y(), 0);
    }

    // Kinematics.
    for (int i = 0; i < 3; ++i) dxdt[idx::r0 + i] = f.v[i];
    putQuat(dxdt, idx::p, eulerRate(quatAt(x, idx::p), f.C1.transpose() * f.w1));
    putQuat(dxdt, idx::q, eulerRate(quatAt(x, idx::q), f.C2.transpose() * (f.w2 - f.w1)));
    dxdt[idx::theta] = f.thd;
    for (int i = 0; i < 10; ++i) dxdt[idx::v + i] = acc[i];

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

double nutationPeriodEstimate(const Parameters& p) {
    return nutationPeriodExact(p, p.J3.z() * std::abs(p.theta_dot0));
}

double nutationPeriodExact(const Parameters& p, double innerMomentumMagnitude) {
    const double A = p.J2.x() + p.J3.x(), B = p.J2.y() + p.J3.y();
    return 2.0 * M_PI * std::sqrt(A * B) / innerMomentumMagnitude;
}

}  // namespace gyro
