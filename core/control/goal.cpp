#include "goal.h"

#include <Eigen/Geometry>

#include <cmath>

namespace gyro::control {

namespace {

GoalSettings pointSettings(const Vec3& goal, double shellRadius, const GoalGains& gains, double samplePeriod) {
    GoalSettings s;
    s.path.goal = goal;
    s.shellRadius = shellRadius;
    s.gains = gains;
    s.samplePeriod = samplePeriod;
    return s;
}

}  // namespace

GoalController::GoalController(const GoalSettings& settings)
    : m_settings(settings), m_reference{Vec3(settings.path.goal.x(), settings.path.goal.y(), 0), Vec3::Zero()},
      m_estimator(settings.robot) {}

GoalController::GoalController(const Vec3& goal, double shellRadius, const GoalGains& gains, double samplePeriod)
    : GoalController(pointSettings(goal, shellRadius, gains, samplePeriod)) {}

Vec3 GoalController::torque(const Observation& o) const {
    const GoalGains& k = m_settings.gains;
    const Vec3 error = m_reference.position - Vec3(o.position.x(), o.position.y(), 0);
    Vec3 wantedSpeed = m_reference.velocity + k.kp * error + k.ki * m_integral;
    const double speed = wantedSpeed.norm();
    if (speed > k.vMax) wantedSpeed *= k.vMax / speed;
    const Vec3 wantedShellRate = kUp.cross(wantedSpeed) / m_settings.shellRadius;
    const Mat3& C2 = o.caseFrame;
    const Vec3 axis = C2.col(2);
    Vec3 onCase = k.K1 * (o.shellRate - wantedShellRate) - k.Kz * kUp.dot(o.caseRate) * kUp -
                  k.Kc * (o.caseRate - axis.dot(o.caseRate) * axis);
    if (m_settings.knownOffset) onCase -= m_settings.robot.g * kUp.cross(C2 * *m_settings.knownOffset);
    return clipTorque(C2.transpose() * onCase, m_settings.torqueLimit);
}

Vec3 GoalController::sample(const Observation& o) {
    if (!m_started) m_pathStart = o.t;
    m_started = true;
    m_estimator.update(o, m_held);
    m_reference = referenceAt(m_settings.path, o.t - m_pathStart);
    // The integral turns with the reference's heading: what it takes up (rolling friction, the
    // torque that turns the shell's momentum along a curve) is constant in the path's frame.
    if (m_reference.velocity.norm() > 0) {
        const double heading = std::atan2(m_reference.velocity.y(), m_reference.velocity.x());
        if (m_headingKnown) m_integral = Eigen::AngleAxisd(heading - m_heading, kUp) * m_integral;
        m_heading = heading;
        m_headingKnown = true;
    }
    const Vec3 error = m_reference.position - Vec3(o.position.x(), o.position.y(), 0);
    if (error.norm() < m_settings.gains.integralRadius) m_integral += m_settings.samplePeriod * error;
    m_held = torque(o);
    return m_held;
}

Vec3 GoalController::heldTorqueEstimate() const {
    return -m_settings.gains.K1 * m_settings.gains.ki * kUp.cross(m_integral) / m_settings.shellRadius;
}

std::unique_ptr<Controller> makeGoalController(const ControllerSettings& s) {
    return std::make_unique<GoalController>(s.goal);
}

}  // namespace gyro::control
