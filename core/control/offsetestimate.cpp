#include "offsetestimate.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

namespace gyro::control {

namespace {

Mat3 skew(const Vec3& a) {
    Mat3 s;
    s << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
    return s;
}

// Eigenvalues of the normal matrix below this fraction of its largest are directions not seen.
constexpr double kSeen = 1e-6;

}  // namespace

Vec3 OffsetEstimator::innerMomentum(const Observation& o) const {
    const Mat3& C2 = o.caseFrame;
    const Vec3 e = C2.col(2);
    const Vec3 w3 = o.caseRate + o.gyroSpinRate * e;
    return C2 * (m_robot.J2.asDiagonal() * (C2.transpose() * o.caseRate)) +
           C2 * (m_robot.J3.asDiagonal() * (C2.transpose() * w3));
}

void OffsetEstimator::update(const Observation& o, const Vec3& heldTorque) {
    const Vec3 h = innerMomentum(o);
    if (m_started) {
        const double dt = o.t - m_last.t;
        const Mat3 C2mean = 0.5 * (m_last.caseFrame + o.caseFrame);
        const Vec3 relativeMean = 0.5 * ((m_last.caseRate - m_last.shellRate) + (o.caseRate - o.shellRate));
        const Vec3 applied = dt * (C2mean * heldTorque - m_robot.mu_i * relativeMean);
        // int S(g e_z + a) C2 dt with int a dt = the change of the centre's velocity.
        const Mat3 A = skew(m_robot.g * dt * kUp + (o.velocity - m_last.velocity)) * C2mean;
        const Vec3 y = h - m_lastMomentum - applied;
        m_normal += A.transpose() * A;
        m_right += A.transpose() * y;
        // The least-squares solution in the directions seen so far.
        const Eigen::SelfAdjointEigenSolver<Mat3> es(m_normal);
        const Vec3 values = es.eigenvalues();
        Vec3 solution = Vec3::Zero();
        for (int i = 0; i < 3; ++i)
            if (values[i] > kSeen * values.maxCoeff() && values[i] > 0)
                solution += es.eigenvectors().col(i) * (es.eigenvectors().col(i).dot(m_right) / values[i]);
        m_estimate = solution;
    }
    m_started = true;
    m_last = o;
    m_lastMomentum = h;
}

Vec3 OffsetEstimator::gravityTorque(const Observation& o) const {
    return m_robot.g * kUp.cross(o.caseFrame * m_estimate);
}

}  // namespace gyro::control
