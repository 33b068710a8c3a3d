// The motor's controllers behind one small interface that the model calls.
//
// A controller sees what the robot's sensors would give (Observation): the rates, attitudes,
// position and velocity of the bodies, the gyro's speed and the time; never the parameters, so
// it cannot read the true mass-centre offsets. It may keep its own state. It is either
//   continuous: torque() is the law, evaluated wherever the equations are, or
//   sampled:    sample() is called at every multiple of samplePeriod(), and the torque it returns
//               is held until the next sample instant (every sample instant is a boundary of the
//               integration's segments).
// The instants at which a law changes on its own (an impulse's start and end, a set-point step)
// are segment boundaries too (nextSwitch). The model clips the torque per case-frame component
// to a limit it is given, so that no controller can ask the motor for more than it has.
#pragma once

#include <Eigen/Core>

#include <cmath>
#include <memory>
#include <optional>

namespace gyro::control {

using Vec3 = Eigen::Vector3d;
using Vec4 = Eigen::Vector4d;
using Mat3 = Eigen::Matrix3d;

constexpr double kNever = INFINITY;
inline const Vec3 kUp = Vec3::UnitZ();  // a3^(0): the floor's normal, up

// What a controller senses. Rates are inertial components; attitudes Euler parameters
// [s0, s1, s2, s3], scalar first.
struct Observation {
    double t = 0;                    // s: a sample instant (sampled), the segment's start (continuous)
    Vec4 shellAttitude = Vec4(1, 0, 0, 0);  // a^(1) relative to a^(0)
    Vec4 caseAttitude = Vec4(1, 0, 0, 0);   // a^(2) relative to a^(1)
    Mat3 caseFrame = Mat3::Identity();      // A^(0,2): case-frame components to inertial ones
    Vec3 position = Vec3::Zero();    // m, the shell's centre, inertial
    Vec3 velocity = Vec3::Zero();    // m/s, the shell's centre, inertial
    Vec3 shellRate = Vec3::Zero();   // rad/s, omega_10, inertial
    Vec3 caseRate = Vec3::Zero();    // rad/s, omega_20, inertial
    double gyroSpinRate = 0;         // rad/s, theta_dot: the rotor relative to the case
};

class Controller {
public:
    virtual ~Controller() = default;

    // s between two samples; 0 for a continuous controller.
    virtual double samplePeriod() const { return 0; }
    // The first instant after `after` at which the law changes on its own; kNever for none.
    virtual double nextSwitch(double after) const {
        (void)after;
        return kNever;
    }
    // At the start of every segment of the integration (t: its start): what is constant over it.
    virtual void startSegment(double t) { (void)t; }
    // Continuous: the motor torque tau2 on the case, N m, case frame a^(2), at o. Called for
    // every evaluation of the equations, rejected trial steps included: it changes nothing.
    virtual Vec3 torque(const Observation& o) const = 0;
    // Sampled: at a sample instant, the torque to hold until the next; it may update the
    // controller's own state. By default the continuous law at that instant.
    virtual Vec3 sample(const Observation& o) { return torque(o); }
    // kg m, case frame a^(2): the controller's estimate of the inner subsystem's offset mass
    // moment m2 R2 + m3 R3, for those that make one (the goal controller); none by default.
    virtual std::optional<Vec3> offsetMomentEstimate() const { return std::nullopt; }
};

// Each component of a case-frame torque within [-limit, limit] (N m); an infinite limit returns
// the torque unchanged to the bit.
inline Vec3 clipTorque(const Vec3& tau, double limit) {
    Vec3 out;
    for (int i = 0; i < 3; ++i) out[i] = tau[i] < -limit ? -limit : (limit < tau[i] ? limit : tau[i]);
    return out;
}

}  // namespace gyro::control
