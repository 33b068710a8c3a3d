// The baseline the goal controller is measured against: the paper's controller 2 (feedback.h)
// with a proportional position loop around it, continuous,
//   v_d = k (p* - p) (horizontal), at most vMax;   omega_10d = e_z x v_d / r
//   tau2 = K1 A^(2,0) (omega_10 - omega_10d) - K2 [omega_20^(2)_x, omega_20^(2)_y, 0]
// with k = 0.5 1/s and vMax = 0.15 m/s fixed: it is the comparison "controller 2 sent to a
// point", not a controller to tune. It knows nothing of the offsets and has no integral, so the
// offsets' gravity torque on the gyro is left to precess it (docs/control.md section 11).
#pragma once

#include "settings.h"

namespace gyro::control {

class BaselineController final : public Controller {
public:
    static constexpr double kGain = 0.5;    // 1/s, position error to wanted speed
    static constexpr double kMaxSpeed = 0.15;  // m/s

    // goal: m, inertial (its z is ignored); shellRadius: m.
    BaselineController(double K1, double K2, const Vec3& goal, double shellRadius)
        : m_K1(K1), m_K2(K2), m_goal(goal.x(), goal.y(), 0), m_radius(shellRadius) {}

    Vec3 torque(const Observation& o) const override;

private:
    double m_K1, m_K2;  // N m s/rad
    Vec3 m_goal;        // m, inertial, z = 0
    double m_radius;    // m
};

std::unique_ptr<Controller> makeBaselineController(const ControllerSettings& settings);

}  // namespace gyro::control
