// An online estimate of the inner subsystem's offset mass moment c23^(2) = m2 R2 + m3 R3 (kg m,
// case frame a^(2)) from what the robot senses and the torque its motors apply, without the
// offsets (docs/control.md section 4, "The offset, estimated").
//
// The inner subsystem (case and rotor) turns about the shell's centre O under the motor and drive
// torque T from the shell and gravity on its offset mass centre. With O accelerating at a:
//   dh/dt = T + (g e_z + a) x c23,   c23 = C2 c23^(2)
// (h its angular momentum about O, nearly I2 w2 + I3 w3; the terms of order |c23|^2 are left
// out). Between two samples t_k, t_{k+1} this integrates to
//   h(t_{k+1}) - h(t_k) - int T dt = [ int S(g e_z + a) C2 dt ] c23^(2)
// each integral by the trapezoid rule, T = C2 tau2 - mu_i (w2 - w1) with tau2 the torque held
// over the interval. c23^(2) is constant in the case frame, so the estimate is the least-squares
// solution of all these rows. While the spin axis stays vertical the axial component is not
// seen (S(e_z) e_z = 0); the estimate takes each direction as it becomes seen.
#pragma once

#include "controller.h"

namespace gyro::control {

// What the robot's designer knows of it (no mass-centre offset).
struct NominalRobot {
    Vec3 J2 = Vec3::Zero();  // kg m^2, the case's principal inertia, a^(2)
    Vec3 J3 = Vec3::Zero();  // kg m^2, the rotor's, a^(3) (axisymmetric about a3)
    double mu_i = 0;         // kg m^2/s, drive friction (0: none)
    double g = 0;            // m/s^2
};

class OffsetEstimator {
public:
    explicit OffsetEstimator(const NominalRobot& robot) : m_robot(robot) {}

    // At a sample instant: o is sensed now, heldTorque the case-frame tau2 applied since the last
    // sample (N m, as clipped).
    void update(const Observation& o, const Vec3& heldTorque);

    // kg m, case frame a^(2): the estimate of c23^(2), zero in the directions not yet seen.
    Vec3 offsetMoment() const { return m_estimate; }
    // N m, inertial: the gravity torque g e_z x C2 c23^(2) the estimate gives in the attitude of o.
    Vec3 gravityTorque(const Observation& o) const;

private:
    Vec3 innerMomentum(const Observation& o) const;  // kg m^2/s, inertial, about the centre

    NominalRobot m_robot;
    bool m_started = false;
    Observation m_last;
    Vec3 m_lastMomentum = Vec3::Zero();
    Mat3 m_normal = Mat3::Zero();   // sum of A^T A
    Vec3 m_right = Vec3::Zero();    // sum of A^T y
    Vec3 m_estimate = Vec3::Zero();
};

}  // namespace gyro::control
