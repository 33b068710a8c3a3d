#include "baseline.h"

#include "feedback.h"

#include <Eigen/Geometry>

namespace gyro::control {

Vec3 BaselineController::torque(const Observation& o) const {
    Vec3 wantedSpeed = kGain * (m_goal - Vec3(o.position.x(), o.position.y(), 0));
    const double speed = wantedSpeed.norm();
    if (speed > kMaxSpeed) wantedSpeed *= kMaxSpeed / speed;
    return shellRateLaw(o, m_K1, m_K2, Vec3::UnitZ().cross(wantedSpeed) / m_radius);
}

std::unique_ptr<Controller> makeBaselineController(const ControllerSettings& s) {
    return std::make_unique<BaselineController>(s.K1, s.K2, s.goal.path.goal, s.goal.shellRadius);
}

}  // namespace gyro::control
