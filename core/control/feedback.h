// Controller 2, velocity feedback (MODEL.md section 5):
//   tau2 = K1 A^(2,0) (omega_10 - omega_10d) - K2 [omega_20^(2)_x, omega_20^(2)_y, 0]
// the first term drives the shell's angular velocity to the desired one, the second damps the
// nutation of the inner subsystem. omega_10d steps to zero at setPointStep, a segment boundary.
#pragma once

#include "settings.h"

namespace gyro::control {

// Controller 2's law at o for the desired shell rate omega_10d (rad/s, inertial): tau2, case frame.
Vec3 shellRateLaw(const Observation& o, double K1, double K2, const Vec3& desiredShellRate);

class FeedbackController final : public Controller {
public:
    FeedbackController(double K1, double K2, const Vec3& desiredShellRate, double setPointStep)
        : m_K1(K1), m_K2(K2), m_desired(desiredShellRate), m_step(setPointStep) {}

    double nextSwitch(double after) const override { return m_step > after ? m_step : kNever; }
    void startSegment(double t) override { m_desiredNow = t < m_step ? m_desired : Vec3::Zero(); }
    Vec3 torque(const Observation& o) const override;

private:
    double m_K1, m_K2;         // N m s/rad
    Vec3 m_desired;            // rad/s, omega_10d before the step, inertial
    double m_step;             // s
    Vec3 m_desiredNow = Vec3::Zero();  // rad/s, omega_10d over the current segment
};

std::unique_ptr<Controller> makeFeedbackController(const ControllerSettings& settings);

}  // namespace gyro::control
