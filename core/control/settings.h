// The settings the controllers are made with: the parameter table's controller rows, handed
// over as numbers (core/physics fills them from the parameters), so that a controller never
// holds the parameters themselves.
#pragma once

#include "controller.h"
#include "offsetestimate.h"
#include "path.h"

#include <optional>

namespace gyro::control {

// The goal controller's gains (docs/control.md section 4).
struct GoalGains {
    double K1 = 1.0;    // N m s/rad, shell-rate error
    double kp = 1.0;    // 1/s, position error to wanted speed
    double ki = 0.1;    // 1/s^2, integral of the position error to wanted speed
    double Kz = 10.0;   // N m s/rad, the case's rate about the vertical
    double Kc = 1.0;    // N m s/rad, the case's rate across its spin axis
    double vMax = 0.15;           // m/s, the wanted speed's limit
    double integralRadius = 0.1;  // m: the integral runs only this close to the reference
};

struct GoalSettings {
    PathSettings path;            // the reference: the goal point or a path
    GoalGains gains;
    double samplePeriod = 0.002;  // s
    double shellRadius = 0;       // m
    NominalRobot robot;           // for the offset estimate: inertias, drive friction, gravity
    double torqueLimit = INFINITY;  // N m per case-frame component, as the model clips
    // kg m, case frame: the true c23^(2) = m2 R2 + m3 R3, given only for the comparison of a
    // controller that knows the offset (offset_feedforward); empty: the controller does not know it.
    std::optional<Vec3> knownOffset;
};

struct ControllerSettings {
    // The impulse controller.
    Vec3 impulse = Vec3::Zero();    // N m, tau2 while the impulse lasts, case frame a^(2)
    double impulseStart = 0;        // s
    double impulseDuration = 0;     // s
    // The feedback controller.
    double K1 = 0, K2 = 0;          // N m s/rad: shell-rate error gain, case-rate damping gain
    Vec3 desiredShellRate = Vec3::Zero();  // rad/s, omega_10d, inertial, before setPointStep
    double setPointStep = 0;        // s: from then on the desired shell rate is zero
    // The goal controller.
    GoalSettings goal;
};

}  // namespace gyro::control
