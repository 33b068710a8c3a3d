#include "feedback.h"

namespace gyro::control {

Vec3 shellRateLaw(const Observation& o, double K1, double K2, const Vec3& desiredShellRate) {
    const Mat3& C2 = o.caseFrame;
    Vec3 caseRate = C2.transpose() * o.caseRate;  // omega_20^(2)
    caseRate.z() = 0;
    return K1 * (C2.transpose() * (o.shellRate - desiredShellRate)) - K2 * caseRate;
}

Vec3 FeedbackController::torque(const Observation& o) const { return shellRateLaw(o, m_K1, m_K2, m_desiredNow); }

std::unique_ptr<Controller> makeFeedbackController(const ControllerSettings& s) {
    return std::make_unique<FeedbackController>(s.K1, s.K2, s.desiredShellRate, s.setPointStep);
}

}  // namespace gyro::control
