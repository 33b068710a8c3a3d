// The goal controller (docs/control.md): drives the shell's centre to a goal point, or along a
// path (path.h), and holds it there, with the offset mass centres' gravity torque left to settle
// the inner subsystem where it has none (the case hanging, its mass centre below the centre).
// Sampled with a zero-order hold: its state is the integral of the position error, the path's
// start time and the offset estimate.
//   p_ref, v_ref: the reference at the sample (path.h), e = p_ref - p (horizontal)
//   xi  += T_s e at each sample while |e| < integralRadius; xi turns with the reference's heading
//          (it holds what is constant in the path's frame: rolling friction, the turning torque)
//   v_d  = v_ref + kp e + ki xi, at most vMax;  w_d = e_z x v_d / r
//   T    = K1 (w1 - w_d) - Kz (e_z . w2) e_z - Kc (I - e e^T) w2   (torque on the case, inertial)
//   tau2 = C2^T T, each component within the torque limit
// The first term is controller 2's shell-rate loop, the second damps the case's turning about the
// vertical (the precession; its reaction turns the shell on the spot but does not roll it), the
// third the nutation. It reads no offset; it estimates the inner subsystem's (offsetestimate.h).
// Given the true offset (a comparison only), it cancels the offset's gravity torque on the case:
// T gains -g e_z x C2 c23^(2).
#pragma once

#include "offsetestimate.h"
#include "settings.h"

namespace gyro::control {

class GoalController final : public Controller {
public:
    explicit GoalController(const GoalSettings& settings);
    // goal: m, inertial (its z is ignored); shellRadius: m; samplePeriod: s, > 0.
    GoalController(const Vec3& goal, double shellRadius, const GoalGains& gains, double samplePeriod);

    double samplePeriod() const override { return m_settings.samplePeriod; }
    // The law with the integral and reference as they stand (no update).
    Vec3 torque(const Observation& o) const override;
    // The reference and the integral updated by this sample, the estimate by the last interval,
    // then the law.
    Vec3 sample(const Observation& o) override;

    Vec3 integral() const { return m_integral; }  // m s, horizontal
    void setIntegral(const Vec3& xi) { m_integral = Vec3(xi.x(), xi.y(), 0); }
    // N m, inertial: the torque on the shell the integral stands for, -K1 ki (e_z x xi) / r (the
    // rolling friction's Coulomb torque and a shell offset's gravity torque, once settled).
    Vec3 heldTorqueEstimate() const;
    // kg m, case frame a^(2): the estimate of the inner subsystem's offset mass moment
    // c23^(2) = m2 R2 + m3 R3 (offsetestimate.h), from the samples so far.
    Vec3 offsetEstimate() const { return m_estimator.offsetMoment(); }
    std::optional<Vec3> offsetMomentEstimate() const override { return offsetEstimate(); }
    // The reference at the last sample (m, m/s, inertial).
    const Reference& reference() const { return m_reference; }

private:
    GoalSettings m_settings;
    Vec3 m_integral = Vec3::Zero();  // m s
    bool m_started = false;
    double m_pathStart = 0;          // s: the first sample's time
    Reference m_reference;
    double m_heading = 0;            // rad: the reference velocity's direction at the last sample
    bool m_headingKnown = false;     // the reference has moved
    Vec3 m_held = Vec3::Zero();      // N m, case frame: the torque held since the last sample
    OffsetEstimator m_estimator;
};

std::unique_ptr<Controller> makeGoalController(const ControllerSettings& settings);

}  // namespace gyro::control
