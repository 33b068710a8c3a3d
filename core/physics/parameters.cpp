#include "parameters.h"

#include "core/control/controllers.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace gyro {

namespace {

// Marks a text that the window shows translated (QCoreApplication::translate with this context);
// the physics stays free of Qt, and lupdate finds the texts through an alias of QT_TRANSLATE_NOOP.
#define GYRO_TRANSLATE_NOOP(context, text) text

using P = Parameters;
constexpr double kBig = 1e6;

// One row a parameter: its name, how people read it (a few words with the frame of a vector, and
// its symbol in rich text), its symbol in MODEL.md, unit, kind, default (text, parsed like user
// input), allowed range, when a change applies, the field it sets, and the window's group and
// slider span.
const std::vector<ParamSpec> kTable = {
    {.name = "m1", .words = GYRO_TRANSLATE_NOOP("Parameters", "shell mass"), .notation = "m<sub>1</sub>",
     .symbol = "m1", .unit = "kg", .kind = ParamKind::Scalar, .defaultValue = "1.0",
     .min = 0, .max = 1000, .minExclusive = true, .applies = Applies::AtReset, .field = &P::m1,
     .group = "bodies", .sliderMin = 0.1, .sliderMax = 10,
     .description = GYRO_TRANSLATE_NOOP("Parameters", "mass of the outer shell")},
    {.name = "m2", .words = GYRO_TRANSLATE_NOOP("Parameters", "gyro case mass"), .notation = "m<sub>2</sub>",
     .symbol = "m2", .unit = "kg", .kind = ParamKind::Scalar, .defaultValue = "2.8",
     .min = 0, .max = 1000, .minExclusive = true, .applies = Applies::AtReset, .field = &P::m2,
     .group = "bodies", .sliderMin = 0.1, .sliderMax = 10,
     .description = GYRO_TRANSLATE_NOOP("Parameters", "mass of the gyro case (gimbal merged in)")},
    {.name = "m3", .words = GYRO_TRANSLATE_NOOP("Parameters", "rotor mass"), .notation = "m<sub>3</sub>",
     .symbol = "m3", .unit = "kg", .kind = ParamKind::Scalar, .defaultValue = "1.0",
     .min = 0, .max = 1000, .minExclusive = true, .applies = Applies::AtReset, .field = &P::m3,
     .group = "bodies", .sliderMin = 0.1, .sliderMax = 10,
     .description = GYRO_TRANSLATE_NOOP("Parameters", "mass of the gyro rotor")},
    {.name = "J1", .words = GYRO_TRANSLATE_NOOP("Parameters", "shell principal inertia, shell frame"), .notation = "J<sub>1</sub>",
     .symbol = "J1", .unit = "kg m^2", .kind = ParamKind::Diagonal, .defaultValue = "0.015,0.015,0.015",
     .min = 0, .max = 100, .minExclusive = true, .applies = Applies::AtReset, .field = &P::J1,
     .group = "bodies", .sliderMin = 0.001, .sliderMax = 0.1,
     .description = GYRO_TRANSLATE_NOOP("Parameters", "principal inertia of the shell about its mass centre, shell frame a^(1)")},
    {.name = "J2", .words = GYRO_TRANSLATE_NOOP("Parameters", "gyro case principal inertia, case frame"), .notation = "J<sub>2</sub>",
     .symbol = "J2", .unit = "kg m^2", .kind = ParamKind::Diagonal, .defaultValue = "0.018,0.018,0.020",
     .min = 0, .max = 100, .minExclusive = true, .applies = Applies::AtReset, .field = &P::J2,
     .group = "bodies", .sliderMin = 0.001, .sliderMax = 0.1,
     .description = GYRO_TRANSLATE_NOOP("Parameters", "principal inertia of the gyro case about its mass centre, case frame a^(2)")},
    {.name = "J3", .words = GYRO_TRANSLATE_NOOP("Parameters", "rotor principal inertia, rotor frame"), .notation = "J<sub>3</sub>",
     .symbol = "J3", .unit = "kg m^2", .kind = ParamKind::Diagonal, .defaultValue = "0.0026,0.0026,0.0052",
     .min = 0, .max = 100, .minExclusive = true, .applies = Applies::AtReset, .field = &P::J3,
     .group = "bodies", .sliderMin = 0.0005, .sliderMax = 0.05,
     .description = GYRO_TRANSLATE_NOOP("Parameters", "principal inertia of the rotor about its mass centre, rotor frame a^(3); z is the spin axis")},
    {.name = "r", .words = GYRO_TRANSLATE_NOOP("Parameters", "shell radius"), .notation = "r",
     .symbol = "r", .unit = "m", .kind = ParamKind::Scalar, .defaultValue = "0.15",
     .min = 0, .max = 10, .minExclusive = true, .applies = Applies::AtReset, .field = &P::r,
     .group = "bodies", .sliderMin = 0.05, .sliderMax = 0.5,
     .description = GYRO_TRANSLATE_NOOP("Parameters", "shell radius")},
    {.name = "g", .words = GYRO_TRANSLATE_NOOP("Parameters", "gravity"), .notation = "g",
     .symbol = "g", .unit = "m/s^2", .kind = ParamKind::Scalar, .defaultValue = "9.81",
     .min = 0, .max = 100, .minExclusive = true, .applies = Applies::AtReset, .field = &P::g,
     .group = "bodies", .sliderMin = 1, .sliderMax = 20,
     .description = GYRO_TRANSLATE_NOOP("Parameters", "gravity, along -a3^(0)")},
    {.name = "R1", .words = GYRO_TRANSLATE_NOOP("Parameters", "shell mass-centre offset, shell frame"), .notation = "R<sub>1</sub>",
     .symbol = "R1", .unit = "m", .kind = ParamKind::Vector, .defaultValue = "0,0,0",
     .min = -10, .max = 10, .minExclusive = false, .applies = Applies::Live, .field = &P::R1,
     .group = "mass centres", .sliderMin = -0.1, .sliderMax = 0.1,
     .description = GYRO_TRANSLATE_NOOP("Parameters", "offset from the geometric centre to the shell's mass centre, shell frame a^(1)")},
    {.name = "R2", .words = GYRO_TRANSLATE_NOOP("Parameters", "gyro case mass-centre offset, case frame"), .notation = "R<sub>2</sub>",
     .symbol = "R2", .unit = "m", .kind = ParamKind::Vector, .defaultValue = "0,0,0",
     .min = -10, .max = 10, .minExclusive = false, .applies = Applies::Live, .field = &P::R2,
     .group = "mass centres", .sliderMin = -0.1, .sliderMax = 0.1,
     .description = GYRO_TRANSLATE_NOOP("Parameters", "offset from the geometric centre to the gyro case's mass centre, case frame a^(2)")},
    {.name = "R3", .words = GYRO_TRANSLATE_NOOP("Parameters", "rotor mass-centre offset, case frame"), .notation = "R<sub>3</sub>",
     .symbol = "R3", .unit = "m", .kind = ParamKind::Vector, .defaultValue = "0,0,0",
     .min = -10, .max = 10, .minExclusive = false, .applies = Applies::Live, .field = &P::R3,
     .group = "mass centres", .sliderMin = -0.1, .sliderMax = 0.1,
     .description = GYRO_TRANSLATE_NOOP("Parameters", "offset from the geometric centre to the rotor's mass centre, case frame a^(2)")},
    {.name = "mu", .words = GYRO_TRANSLATE_NOOP("Parameters", "static friction coefficient"), .notation = "&mu;",
     .symbol = "mu", .unit = "", .kind = ParamKind::Scalar, .defaultValue = "0.8",
     .min = 0, .max = 10, .minExclusive = false, .applies = Applies::Live, .field = &P::mu,
     .group = "friction", .sliderMin = 0, .sliderMax = 1.5,
     .description = GYRO_TRANSLATE_NOOP("Parameters", "static friction coefficient of the contact")},
    {.name = "mu_k", .words = GYRO_TRANSLATE_NOOP("Parameters", "kinetic friction coefficient"), .notation = "&mu;&prime;",
     .symbol = "mu'", .unit = "", .kind = ParamKind::Scalar, .defaultValue = "0.3",
     .min = 0, .max = 10, .minExclusive = false, .applies = Applies::Live, .field = &P::mu_k,
     .group = "friction", .sliderMin = 0, .sliderMax = 1.5,
     .description = GYRO_TRANSLATE_NOOP("Parameters", "kinetic friction coefficient of the contact (at most mu)")},
    {.name = "mu_r", .words = GYRO_TRANSLATE_NOOP("Parameters", "rolling friction length"), .notation = "&mu;<sub>r</sub>",
     .symbol = "mu_r", .unit = "m", .kind = ParamKind::Scalar, .defaultValue = "3.0e-4",
     .min = 0, .max = 1, .minExclusive = false, .applies = Applies::Live, .field = &P::mu_r,
     .group = "friction", .sliderMin = 0, .sliderMax = 0.002,
     .description = GYRO_TRANSLATE_NOOP("Parameters", "rolling friction: torque (mu_r/|r0_dot|) r0_dot x [0,0,lambda_Phi] on the shell; a large mu_r needs a larger " "v_eps (see v_eps)")},
    {.name = "mu_z", .words = GYRO_TRANSLATE_NOOP("Parameters", "spin friction coefficient"), .notation = "&mu;<sub>z</sub>",
     .symbol = "mu_z", .unit = "m s", .kind = ParamKind::Scalar, .defaultValue = "3.0e-4",
     .min = 0, .max = 1, .minExclusive = false, .applies = Applies::Live, .field = &P::mu_z,
     .group = "friction", .sliderMin = 0, .sliderMax = 0.002,
     .description = GYRO_TRANSLATE_NOOP("Parameters", "spin friction: torque -mu_z lambda_Phi (vertical shell rate) about the vertical")},
    {.name = "mu_i", .words = GYRO_TRANSLATE_NOOP("Parameters", "internal drive friction"), .notation = "&mu;<sub>i</sub>",
     .symbol = "mu_i", .unit = "kg m^2/s", .kind = ParamKind::Scalar, .defaultValue = "0.2",
     .min = 0, .max = 100, .minExclusive = false, .applies = Applies::Live, .field = &P::mu_i,
     .group = "friction", .sliderMin = 0, .sliderMax = 1,
     .description = GYRO_TRANSLATE_NOOP("Parameters", "internal drive friction: torque -mu_i omega_21 on the gyro case, opposite on the shell")},
    {.name = "v_eps", .words = GYRO_TRANSLATE_NOOP("Parameters", "rolling friction's speed at rest"), .notation = "v<sub>&epsilon;</sub>",
     .symbol = "v_eps", .unit = "m/s", .kind = ParamKind::Scalar, .defaultValue = "1e-4",
     .min = 1e-6, .max = 1, .minExclusive = false, .applies = Applies::Live, .field = &P::v_eps,
     .group = "friction", .sliderMin = 1e-05, .sliderMax = 0.01,
     .description = GYRO_TRANSLATE_NOOP("Parameters", "regularisation of the rolling friction at rest: |r0_dot| is taken as sqrt(|r0_dot|^2 + v_eps^2). Near rest the " "law damps on a time scale of about 0.017 v_eps/mu_r s; below about 1e-6 s (v_eps under about 6e-5 mu_r per s, " "so 6e-5 m/s at mu_r = 1) explicit steppers cannot follow it and the run stops as too stiff")},
    {.name = "controller", .words = GYRO_TRANSLATE_NOOP("Parameters", "motor controller"), .notation = "",
     .symbol = "", .unit = "", .kind = ParamKind::Choice, .defaultValue = "feedback",
     .min = 0, .max = static_cast<double>(control::controllers().size() - 1), .minExclusive = false, .applies = Applies::Live, .field = &P::controller,
     .group = "controller", .sliderMin = 0, .sliderMax = static_cast<double>(control::controllers().size() - 1),
     .description = GYRO_TRANSLATE_NOOP("Parameters", "motor controller, by its name in the list of controllers (allowed lists them)")},
    {.name = "K1", .words = GYRO_TRANSLATE_NOOP("Parameters", "velocity-error gain"), .notation = "K<sub>1</sub>",
     .symbol = "K1", .unit = "N m s/rad", .kind = ParamKind::Scalar, .defaultValue = "1.0",
     .min = 0, .max = 1000, .minExclusive = false, .applies = Applies::Live, .field = &P::K1,
     .group = "controller", .sliderMin = 0, .sliderMax = 5,
     .description = GYRO_TRANSLATE_NOOP("Parameters", "controller 2's and the goal controller's gain on the shell's angular velocity error; gains act on a time scale of about 0.02/K s, and " "near 1000 that is too fast for the steppers (the run stops with that reason)")},
    {.name = "K2", .words = GYRO_TRANSLATE_NOOP("Parameters", "nutation damping gain"), .notation = "K<sub>2</sub>",
     .symbol = "K2", .unit = "N m s/rad", .kind = ParamKind::Scalar, .defaultValue = "1.0",
     .min = 0, .max = 1000, .minExclusive = false, .applies = Applies::Live, .field = &P::K2,
     .group = "controller", .sliderMin = 0, .sliderMax = 5,
     .description = GYRO_TRANSLATE_NOOP("Parameters", "controller 2 gain damping the nutation of the inner subsystem")},
    {.name = "theta_dot0", .words = GYRO_TRANSLATE_NOOP("Parameters", "initial rotor rate, relative to the case"), .notation = "&theta;&#775;(0)",
     .symbol = "theta_dot(0)", .unit = "rad/s", .kind = ParamKind::Scalar, .defaultValue = "100",
     .min = -1e4, .max = 1e4, .minExclusive = false, .applies = Applies::AtReset, .field = &P::theta_dot0,
     .group = "bodies", .sliderMin = -300, .sliderMax = 300,
     .description = GYRO_TRANSLATE_NOOP("Parameters", "initial rotor rate relative to the gyro case; the nutation period is about 25/|theta_dot0| s, so near 1e4 " "rad/s a tight rtol (1e-14) needs more steps than a run may take and it stops as too fast")},
    {.name = "w_d", .words = GYRO_TRANSLATE_NOOP("Parameters", "desired shell angular velocity, floor frame"), .notation = "&omega;<sub>10d</sub>",
     .symbol = "omega_10d", .unit = "rad/s", .kind = ParamKind::Vector, .defaultValue = "0,1.0,0",
     .min = -100, .max = 100, .minExclusive = false, .applies = Applies::Live, .field = &P::w_d,
     .group = "controller", .sliderMin = -3, .sliderMax = 3,
     .description = GYRO_TRANSLATE_NOOP("Parameters", "desired shell angular velocity of controller 2 for t < t_d, inertial a^(0); [0,w,0] rolls along +x at r w")},
    {.name = "t_d", .words = GYRO_TRANSLATE_NOOP("Parameters", "desired velocity ends at"), .notation = "t<sub>d</sub>",
     .symbol = "t_d", .unit = "s", .kind = ParamKind::Scalar, .defaultValue = "5",
     .min = 0, .max = kBig, .minExclusive = false, .applies = Applies::Live, .field = &P::t_d,
     .group = "controller", .sliderMin = 0, .sliderMax = 60,
     .description = GYRO_TRANSLATE_NOOP("Parameters", "time at which controller 2's desired velocity steps to zero")},
    {.name = "impulse", .words = GYRO_TRANSLATE_NOOP("Parameters", "kick torque, case frame"), .notation = "&tau;<sub>2</sub>",
     .symbol = "tau2", .unit = "N m", .kind = ParamKind::Vector, .defaultValue = "0,1.0,0",
     .min = -1000, .max = 1000, .minExclusive = false, .applies = Applies::Live, .field = &P::impulse,
     .group = "controller", .sliderMin = -3, .sliderMax = 3,
     .description = GYRO_TRANSLATE_NOOP("Parameters", "motor torque of controller 1 while the impulse lasts, case frame a^(2); over the default 0.08 s, 100 N m " "still runs, 300 N m spins the bodies faster than the steppers follow and the run stops")},
    {.name = "impulse_t", .words = GYRO_TRANSLATE_NOOP("Parameters", "kick duration"), .notation = "",
     .symbol = "", .unit = "s", .kind = ParamKind::Scalar, .defaultValue = "0.08",
     .min = 0, .max = kBig, .minExclusive = false, .applies = Applies::Live, .field = &P::impulse_t,
     .group = "controller", .sliderMin = 0, .sliderMax = 1,
     .description = GYRO_TRANSLATE_NOOP("Parameters", "duration of controller 1's impulse")},
    {.name = "impulse_start", .words = GYRO_TRANSLATE_NOOP("Parameters", "kick start time"), .notation = "",
     .symbol = "", .unit = "s", .kind = ParamKind::Scalar, .defaultValue = "0",
     .min = 0, .max = kBig, .minExclusive = false, .applies = Applies::Live, .field = &P::impulse_start,
     .group = "controller", .sliderMin = 0, .sliderMax = 60,
     .description = GYRO_TRANSLATE_NOOP("Parameters", "start time of controller 1's impulse")},
    {.name = "w10_0", .words = GYRO_TRANSLATE_NOOP("Parameters", "initial shell angular velocity, floor frame"), .notation = "&omega;<sub>10</sub>(0)",
     .symbol = "omega_10(0)", .unit = "rad/s", .kind = ParamKind::Vector, .defaultValue = "0,0,0",
     .min = -100, .max = 100, .minExclusive = false, .applies = Applies::AtReset, .field = &P::w10_0,
     .group = "bodies", .sliderMin = -5, .sliderMax = 5,
     .description = GYRO_TRANSLATE_NOOP("Parameters", "initial shell angular velocity, inertial; the centre starts with the matching rolling velocity")},
    {.name = "friction_sliding", .words = GYRO_TRANSLATE_NOOP("Parameters", "stick/slip friction at the contact"), .notation = "",
     .symbol = "", .unit = "", .kind = ParamKind::Switch, .defaultValue = "on",
     .min = 0, .max = 1, .minExclusive = false, .applies = Applies::Live, .field = &P::friction_sliding,
     .group = "friction", .sliderMin = 0, .sliderMax = 1,
     .description = GYRO_TRANSLATE_NOOP("Parameters", "stick/slip friction at the contact (off: frictionless contact)")},
    {.name = "friction_rolling", .words = GYRO_TRANSLATE_NOOP("Parameters", "rolling friction torque"), .notation = "",
     .symbol = "", .unit = "", .kind = ParamKind::Switch, .defaultValue = "on",
     .min = 0, .max = 1, .minExclusive = false, .applies = Applies::Live, .field = &P::friction_rolling,
     .group = "friction", .sliderMin = 0, .sliderMax = 1,
     .description = GYRO_TRANSLATE_NOOP("Parameters", "rolling friction torque")},
    {.name = "friction_spin", .words = GYRO_TRANSLATE_NOOP("Parameters", "spin friction about the vertical"), .notation = "",
     .symbol = "", .unit = "", .kind = ParamKind::Switch, .defaultValue = "on",
     .min = 0, .max = 1, .minExclusive = false, .applies = Applies::Live, .field = &P::friction_spin,
     .group = "friction", .sliderMin = 0, .sliderMax = 1,
     .description = GYRO_TRANSLATE_NOOP("Parameters", "spin friction about the vertical")},
    {.name = "friction_internal", .words = GYRO_TRANSLATE_NOOP("Parameters", "internal friction in the drive"), .notation = "",
     .symbol = "", .unit = "", .kind = ParamKind::Switch, .defaultValue = "on",
     .min = 0, .max = 1, .minExclusive = false, .applies = Applies::Live, .field = &P::friction_internal,
     .group = "friction", .sliderMin = 0, .sliderMax = 1,
     .description = GYRO_TRANSLATE_NOOP("Parameters", "internal friction in the drive")},
    {.name = "goal", .words = GYRO_TRANSLATE_NOOP("Parameters", "goal point, floor frame"), .notation = "p<sup>*</sup>",
     .symbol = "p*", .unit = "m", .kind = ParamKind::Vector, .defaultValue = "0,0,0",
     .min = -1000, .max = 1000, .minExclusive = false, .applies = Applies::Live, .field = &P::goal,
     .group = "controller", .sliderMin = -2, .sliderMax = 2,
     .description = GYRO_TRANSLATE_NOOP("Parameters", "the goal of the goal and baseline controllers, inertial a^(0), a point on the floor (z must be 0); the centre of "
     "the circle and the crossing of the figure eight")},
    {.name = "path", .words = GYRO_TRANSLATE_NOOP("Parameters", "path to follow"), .notation = "",
     .symbol = "", .unit = "", .kind = ParamKind::Choice, .defaultValue = "point",
     .min = 0, .max = 3, .minExclusive = false, .applies = Applies::Live, .field = &P::path,
     .group = "controller", .sliderMin = 0, .sliderMax = 3,
     .description = GYRO_TRANSLATE_NOOP("Parameters", "what the goal controller's reference does: point holds the goal; waypoints runs along the "
     "waypoints in order and stops at the last; circle goes round the goal at path_radius from its point south of it, "
     "anticlockwise; figure8 loops anticlockwise round goal + (0, path_radius), then clockwise round goal - (0, "
     "path_radius), from the goal along +x; each at path_speed from the controller's start")},
    {.name = "waypoints", .words = GYRO_TRANSLATE_NOOP("Parameters", "waypoints, floor frame"), .notation = "",
     .symbol = "", .unit = "m", .kind = ParamKind::List, .defaultValue = "0.5,0;0.5,0.5;0,0.5;0,0",
     .min = -1000, .max = 1000, .minExclusive = false, .applies = Applies::Live, .field = &P::waypoints,
     .group = "path", .sliderMin = -2, .sliderMax = 2,
     .description = GYRO_TRANSLATE_NOOP("Parameters", "the corners of the path of path = waypoints, inertial a^(0), in order: the reference starts at "
     "the first and stops at the last")},
    {.name = "path_speed", .words = GYRO_TRANSLATE_NOOP("Parameters", "speed along the path"), .notation = "v<sub>ref</sub>",
     .symbol = "v_ref", .unit = "m/s", .kind = ParamKind::Scalar, .defaultValue = "0.1",
     .min = 0, .max = 0.12, .minExclusive = false, .applies = Applies::Live, .field = &P::path_speed,
     .group = "controller", .sliderMin = 0, .sliderMax = 0.12,
     .description = GYRO_TRANSLATE_NOOP("Parameters", "the speed of the goal controller's reference along its path; at most 0.12 m/s, so that the "
     "wanted speed's limit of 0.15 m/s leaves the position loop room to correct")},
    {.name = "path_radius", .words = GYRO_TRANSLATE_NOOP("Parameters", "radius of the circle or of each loop of the figure eight"), .notation = "R<sub>path</sub>",
     .symbol = "R_path", .unit = "m", .kind = ParamKind::Scalar, .defaultValue = "0.5",
     .min = 0, .max = 100, .minExclusive = true, .applies = Applies::Live, .field = &P::path_radius,
     .group = "controller", .sliderMin = 0.05, .sliderMax = 2,
     .description = GYRO_TRANSLATE_NOOP("Parameters", "the radius of path = circle, and of each of the two loops of path = figure8")},
    {.name = "goal_kp", .words = GYRO_TRANSLATE_NOOP("Parameters", "goal position gain"), .notation = "k<sub>p</sub>",
     .symbol = "kp", .unit = "1/s", .kind = ParamKind::Scalar, .defaultValue = "1.0",
     .min = 0, .max = 100, .minExclusive = false, .applies = Applies::Live, .field = &P::goal_kp,
     .group = "controller", .sliderMin = 0, .sliderMax = 2,
     .description = GYRO_TRANSLATE_NOOP("Parameters", "the goal controller's wanted speed per metre of position error")},
    {.name = "goal_ki", .words = GYRO_TRANSLATE_NOOP("Parameters", "goal integral gain"), .notation = "k<sub>i</sub>",
     .symbol = "ki", .unit = "1/s^2", .kind = ParamKind::Scalar, .defaultValue = "0.1",
     .min = 0, .max = 100, .minExclusive = false, .applies = Applies::Live, .field = &P::goal_ki,
     .group = "controller", .sliderMin = 0, .sliderMax = 0.5,
     .description = GYRO_TRANSLATE_NOOP("Parameters", "the goal controller's wanted speed per metre second of the position error's integral, which runs "
     "within 0.1 m of the reference and turns with its heading")},
    {.name = "goal_Kz", .words = GYRO_TRANSLATE_NOOP("Parameters", "precession damping gain"), .notation = "K<sub>z</sub>",
     .symbol = "Kz", .unit = "N m s/rad", .kind = ParamKind::Scalar, .defaultValue = "10",
     .min = 0, .max = 1000, .minExclusive = false, .applies = Applies::Live, .field = &P::goal_Kz,
     .group = "controller", .sliderMin = 0, .sliderMax = 20,
     .description = GYRO_TRANSLATE_NOOP("Parameters", "the goal controller's damping of the gyro case's rate about the vertical (the precession); held "
     "over goal_dt, it diverges when goal_dt is too long (see goal_dt)")},
    {.name = "goal_Kc", .words = GYRO_TRANSLATE_NOOP("Parameters", "goal nutation damping gain"), .notation = "K<sub>c</sub>",
     .symbol = "Kc", .unit = "N m s/rad", .kind = ParamKind::Scalar, .defaultValue = "1",
     .min = 0, .max = 1000, .minExclusive = false, .applies = Applies::Live, .field = &P::goal_Kc,
     .group = "controller", .sliderMin = 0, .sliderMax = 5,
     .description = GYRO_TRANSLATE_NOOP("Parameters", "the goal controller's damping of the gyro case's rate across its spin axis (the nutation)")},
    {.name = "goal_dt", .words = GYRO_TRANSLATE_NOOP("Parameters", "goal controller's sample period"), .notation = "T<sub>s</sub>",
     .symbol = "T_s", .unit = "s", .kind = ParamKind::Scalar, .defaultValue = "0.002",
     .min = 0.0001, .max = 1, .minExclusive = false, .applies = Applies::Live, .field = &P::goal_dt,
     .group = "controller", .sliderMin = 0.0005, .sliderMax = 0.003,
     .description = GYRO_TRANSLATE_NOOP("Parameters", "the goal controller's sample period: its torque is held in between. Held, its fastest mode, of "
     "about (goal_Kz + goal_Kc + 2 K1) / (J2x + J3x) 1/s, diverges beyond 2/goal_dt, which is refused (3 ms at the "
     "default gains; Case 3's robot lifts off at 3.4 ms)")},
    {.name = "offset_feedforward", .words = GYRO_TRANSLATE_NOOP("Parameters", "give the goal controller the true offsets"), .notation = "",
     .symbol = "", .unit = "", .kind = ParamKind::Switch, .defaultValue = "off",
     .min = 0, .max = 1, .minExclusive = false, .applies = Applies::Live, .field = &P::offset_feedforward,
     .group = "controller", .sliderMin = 0, .sliderMax = 1,
     .description = GYRO_TRANSLATE_NOOP("Parameters", "for comparison: the goal controller is told the true m2 R2 + m3 R3 and cancels its gravity torque "
     "on the gyro case (off: it knows no offset and estimates it)")},
    {.name = "tau_max", .words = GYRO_TRANSLATE_NOOP("Parameters", "motor torque limit, per case-frame component"), .notation = "&tau;<sub>max</sub>",
     .symbol = "tau_max", .unit = "N m", .kind = ParamKind::Scalar, .defaultValue = "1e6",
     .min = 0, .max = kNoTorqueLimit, .minExclusive = true, .applies = Applies::Live, .field = &P::tau_max,
     .group = "controller", .sliderMin = 0.01, .sliderMax = 2,
     .description = GYRO_TRANSLATE_NOOP("Parameters", "each case-frame component of every controller's motor torque tau2 (the impulse's too) is clipped "
     "to [-tau_max, tau_max]; 1e6, the largest, means no limit")},
};


std::string quoted(const std::string& s) { return "'" + s + "'"; }

std::string trim(const std::string& s) {
    const auto b = s.find_first_not_of(" \t");
    if (b == std::string::npos) return "";
    const auto e = s.find_last_not_of(" \t");
    return s.substr(b, e - b + 1);
}

std::string rangeText(const ParamSpec& spec) {
    std::ostringstream out;
    out << (spec.minExclusive ? "(" : "[") << formatNumber(spec.min) << ", " << formatNumber(spec.max) << "]";
    return out.str();
}

double parseComponent(const ParamSpec& spec, const std::string& text, const std::string& whole) {
    double x = 0;
    const NumberText read = parseDecimal(trim(text), x);
    if (read != NumberText::Number)
        throw InputError("parameter " + std::string(spec.name) + ": " + numberTextProblem(whole, read) +
                         " (allowed: " + allowedText(spec) + ")");
    const bool low = spec.minExclusive ? x <= spec.min : x < spec.min;
    if (low || x > spec.max)
        throw InputError("parameter " + std::string(spec.name) + " = " + whole + " is out of range (allowed: " +
                         allowedText(spec) + ")");
    return x;
}

std::vector<std::string> splitList(const std::string& s) {
    std::vector<std::string> parts;
    std::string cur;
    for (char c : s) {
        if (c == ',') {
            parts.push_back(cur);
            cur.clear();
        } else {
            cur += c;
        }
    }
    parts.push_back(cur);
    return parts;
}

std::size_t editDistance(const std::string& a, const std::string& b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diag = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t up = row[j];
            const bool same = std::tolower(static_cast<unsigned char>(a[i - 1])) ==
                              std::tolower(static_cast<unsigned char>(b[j - 1]));
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (same ? 0 : 1)});
            diag = up;
        }
    }
    return row[b.size()];
}

}  // namespace

NumberText parseDecimal(const std::string& text, double& out) {
    std::string lower;
    for (char c : text) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    const std::size_t signEnd = !lower.empty() && (lower[0] == '+' || lower[0] == '-') ? 1 : 0;
    const std::string body = lower.substr(signEnd);
    if (body == "nan" || body == "inf" || body == "infinity") return NumberText::NotFinite;
    // The grammar by hand: strtod alone also takes hexadecimal, leading spaces and "nan(...)".
    std::size_t i = signEnd, digits = 0;
    while (i < lower.size() && std::isdigit(static_cast<unsigned char>(lower[i]))) ++i, ++digits;
    if (i < lower.size() && lower[i] == '.') {
        ++i;
        while (i < lower.size() && std::isdigit(static_cast<unsigned char>(lower[i]))) ++i, ++digits;
    }
    if (digits == 0) return NumberText::NotANumber;
    if (i < lower.size() && lower[i] == 'e') {
        ++i;
        if (i < lower.size() && (lower[i] == '+' || lower[i] == '-')) ++i;
        std::size_t exponentDigits = 0;
        while (i < lower.size() && std::isdigit(static_cast<unsigned char>(lower[i]))) ++i, ++exponentDigits;
        if (exponentDigits == 0) return NumberText::NotANumber;
    }
    if (i != lower.size()) return NumberText::NotANumber;
    errno = 0;
    const double x = std::strtod(text.c_str(), nullptr);
    // ERANGE: overflow to infinity, or underflow to a subnormal or zero that differs from the text.
    if (errno == ERANGE || !std::isfinite(x)) return NumberText::BeyondDouble;
    out = x;
    return NumberText::Number;
}

std::string numberTextProblem(const std::string& text, NumberText why) {
    const std::string q = quoted(text);
    switch (why) {
    case NumberText::Number: return q + " is a number";
    case NumberText::NotANumber: return q + " is not a number";
    case NumberText::NotFinite: return q + " is not finite";
    case NumberText::BeyondDouble: return q + " is beyond what a double holds (magnitudes from 2.2e-308 to 1.8e308, or 0)";
    }
    return q;
}

std::string formatNumber(double x) {
    char buf[40];
    if (std::isfinite(x) && x == std::floor(x) && std::abs(x) < 1e15) {
        std::snprintf(buf, sizeof buf, "%.0f", x);
        return buf;
    }
    std::snprintf(buf, sizeof buf, "%.17g", x);
    // Shortest text that reads back to the same double.
    for (int prec = 1; prec <= 17; ++prec) {
        char shortBuf[40];
        std::snprintf(shortBuf, sizeof shortBuf, "%.*g", prec, x);
        if (std::strtod(shortBuf, nullptr) == x) return shortBuf;
    }
    return buf;
}

const std::vector<ParamSpec>& parameterTable() { return kTable; }

const ParamSpec* findParameter(const std::string& name) {
    for (const auto& spec : kTable)
        if (name == spec.name) return &spec;
    return nullptr;
}

std::optional<std::string> suggestParameter(const std::string& name) {
    std::optional<std::string> best;
    std::size_t bestDistance = 3;  // at most two edits count as a likely typo
    for (const auto& spec : kTable) {
        const std::size_t d = editDistance(name, spec.name);
        if (d < bestDistance) {
            bestDistance = d;
            best = spec.name;
        }
    }
    return best;
}

namespace {

// The names a Choice row takes, in the order of its enum.
std::vector<std::string> choiceNames(const ParamSpec& spec) {
    std::vector<std::string> names;
    if (std::holds_alternative<PathKind Parameters::*>(spec.field)) {
        for (const char* name : control::pathKindNames()) names.emplace_back(name);
    } else {
        for (const auto& row : control::controllers()) names.emplace_back(row.name);
    }
    return names;
}

// The choices' names, then their numbers: "none, impulse or feedback (or 0, 1, 2)".
std::string choicesText(const ParamSpec& spec) {
    const auto list = choiceNames(spec);
    std::string names, numbers;
    for (std::size_t i = 0; i < list.size(); ++i) {
        const char* joint = i == 0 ? "" : (i + 1 == list.size() ? " or " : ", ");
        names += joint + list[i];
        numbers += (i == 0 ? "" : ", ") + std::to_string(i);
    }
    return names + " (or " + numbers + ")";
}

// A list of x,y points separated by ';'.
PointList parsePoints(const ParamSpec& spec, const std::string& value) {
    PointList list;
    if (value.empty())
        throw InputError("parameter " + std::string(spec.name) + ": '' has no point (allowed: " + allowedText(spec) + ")");
    std::vector<std::string> points{""};
    for (char c : value) {
        if (c == ';') points.emplace_back();
        else points.back() += c;
    }
    if (points.size() > kMaxListPoints)
        throw InputError("parameter " + std::string(spec.name) + ": " + quoted(value) + " has " +
                         std::to_string(points.size()) + " points (allowed: " + allowedText(spec) + ")");
    for (std::size_t i = 0; i < points.size(); ++i) {
        const auto parts = splitList(points[i]);
        if (parts.size() != 2)
            throw InputError("parameter " + std::string(spec.name) + ": point " + std::to_string(i + 1) + " " +
                             quoted(trim(points[i])) + " has " + std::to_string(parts.size()) +
                             " component(s) (allowed: " + allowedText(spec) + ")");
        list.points.emplace_back(parseComponent(spec, parts[0], value), parseComponent(spec, parts[1], value), 0);
    }
    return list;
}

template <class Kind>
Kind parseChoice(const ParamSpec& spec, const std::string& value, const char* what) {
    const auto names = choiceNames(spec);
    for (std::size_t i = 0; i < names.size(); ++i)
        if (value == names[i] || value == std::to_string(i)) return static_cast<Kind>(i);
    throw InputError("parameter " + std::string(spec.name) + ": " + quoted(value) + " is not " + what + " (allowed: " +
                     allowedText(spec) + ")");
}

}  // namespace

std::string allowedText(const ParamSpec& spec) {
    switch (spec.kind) {
    case ParamKind::Scalar: return "a number in " + rangeText(spec);
    case ParamKind::Vector: return "three numbers x,y,z, each in " + rangeText(spec);
    case ParamKind::Diagonal: return "three principal values x,y,z, each in " + rangeText(spec);
    case ParamKind::Switch: return "on or off";
    case ParamKind::Choice: return choicesText(spec);
    case ParamKind::List:
        return "1 to " + std::to_string(kMaxListPoints) + " points x,y separated by ';', each number in " + rangeText(spec);
    }
    return "";
}

void setParameter(Parameters& p, const std::string& name, const std::string& rawValue) {
    const ParamSpec* spec = findParameter(name);
    if (spec == nullptr) {
        std::string msg = "unknown parameter " + quoted(name);
        if (const auto s = suggestParameter(name)) msg += " (did you mean " + *s + "?)";
        msg += "; --list-params lists them all";
        throw InputError(msg);
    }
    const std::string value = trim(rawValue);
    std::visit(
        [&](auto member) {
            using Field = std::remove_reference_t<decltype(p.*member)>;
            if constexpr (std::is_same_v<Field, double>) {
                p.*member = parseComponent(*spec, value, value);
            } else if constexpr (std::is_same_v<Field, Vec3>) {
                const auto parts = splitList(value);
                if (parts.size() != 3)
                    throw InputError("parameter " + std::string(spec->name) + ": " + quoted(value) + " has " +
                                     std::to_string(parts.size()) + " component(s) (allowed: " +
                                     allowedText(*spec) + ")");
                Vec3 v;
                for (int i = 0; i < 3; ++i) v[i] = parseComponent(*spec, parts[i], value);
                p.*member = v;
            } else if constexpr (std::is_same_v<Field, bool>) {
                std::string lower;
                for (char c : value) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
                if (lower == "on" || lower == "true" || lower == "1" || lower == "yes")
                    p.*member = true;
                else if (lower == "off" || lower == "false" || lower == "0" || lower == "no")
                    p.*member = false;
                else
                    throw InputError("parameter " + std::string(spec->name) + ": " + quoted(value) +
                                     " is not a switch value (allowed: " + allowedText(*spec) + ")");
            } else if constexpr (std::is_same_v<Field, ControllerKind>) {
                p.*member = parseChoice<ControllerKind>(*spec, value, "a controller");
            } else if constexpr (std::is_same_v<Field, PathKind>) {
                p.*member = parseChoice<PathKind>(*spec, value, "a path");
            } else {
                p.*member = parsePoints(*spec, value);
            }
        },
        spec->field);
}

void applyAssignment(Parameters& p, const std::string& assignment) {
    const auto eq = assignment.find('=');
    if (eq == std::string::npos || eq == 0)
        throw InputError("--set " + quoted(assignment) + " is not of the form NAME=VALUE");
    setParameter(p, trim(assignment.substr(0, eq)), assignment.substr(eq + 1));
}

std::string formatParameter(const Parameters& p, const ParamSpec& spec) {
    return std::visit(
        [&](auto member) -> std::string {
            const auto& v = p.*member;
            using Field = std::decay_t<decltype(v)>;
            if constexpr (std::is_same_v<Field, double>) {
                return formatNumber(v);
            } else if constexpr (std::is_same_v<Field, Vec3>) {
                return formatNumber(v[0]) + "," + formatNumber(v[1]) + "," + formatNumber(v[2]);
            } else if constexpr (std::is_same_v<Field, bool>) {
                return v ? "on" : "off";
            } else if constexpr (std::is_same_v<Field, PointList>) {
                std::ostringstream text;
                for (std::size_t i = 0; i < v.points.size(); ++i)
                    text << (i == 0 ? "" : ";") << formatNumber(v.points[i].x()) << ',' << formatNumber(v.points[i].y());
                return text.str();
            } else {
                return choiceNames(spec)[static_cast<std::size_t>(v)];
            }
        },
        spec.field);
}

void copyParameter(Parameters& dst, const Parameters& src, const ParamSpec& spec) {
    std::visit([&](auto member) { dst.*member = src.*member; }, spec.field);
}

bool sameParameter(const Parameters& a, const Parameters& b, const ParamSpec& spec) {
    return std::visit([&](auto member) { return a.*member == b.*member; }, spec.field);
}

const char* controllerName(ControllerKind c) { return control::controllers()[static_cast<std::size_t>(c)].name; }

double torqueLimit(const Parameters& p) { return p.tau_max >= kNoTorqueLimit ? INFINITY : p.tau_max; }

Parameters Parameters::defaults() {
    Parameters p;
    for (const auto& spec : kTable) setParameter(p, spec.name, spec.defaultValue);
    return p;
}

namespace {

void fail(const Parameters& p, const char* name, const std::string& rule) {
    const ParamSpec* spec = findParameter(name);
    throw InputError("parameter " + std::string(name) + " = " + formatParameter(p, *spec) + " is not physical: " +
                     rule);
}

void checkTriangle(const Parameters& p, const char* name, const Vec3& J) {
    // A rigid body's principal inertias satisfy Ja + Jb >= Jc for every ordering.
    const double slack = 1e-12 * J.sum();
    for (int c = 0; c < 3; ++c) {
        const int a = (c + 1) % 3, b = (c + 2) % 3;
        if (J[a] + J[b] < J[c] - slack) {
            const char axis[] = {'x', 'y', 'z'};
            fail(p, name,
                 std::string("principal inertias must satisfy the triangle inequality (J") + axis[a] + " + J" +
                     axis[b] + " >= J" + axis[c] + ")");
        }
    }
}

}  // namespace

void validate(const Parameters& p) {
    // Ranges and finiteness of every row: re-parse each formatted value through the table.
    for (const auto& spec : kTable) {
        Parameters scratch = p;
        setParameter(scratch, spec.name, formatParameter(p, spec));  // rejects nan and inf too
    }
    checkTriangle(p, "J1", p.J1);
    checkTriangle(p, "J2", p.J2);
    checkTriangle(p, "J3", p.J3);
    const auto inside = [&](const char* name, const Vec3& R) {
        if (R.norm() >= p.r)
            fail(p, name,
                 "the mass centre must lie inside the shell (|" + std::string(name) + "| = " +
                     formatNumber(R.norm()) + " m, shell radius r = " + formatNumber(p.r) + " m)");
    };
    inside("R1", p.R1);
    inside("R2", p.R2);
    inside("R3", p.R3);
    if (p.goal.z() != 0) fail(p, "goal", "the goal is a point on the floor: its z must be 0 (give x,y,0)");
    if (p.controller == ControllerKind::Goal) {
        // The goal controller's fastest mode is its damping on the gyro case's small inertia
        // about the vertical: -614 1/s for Case 3's robot at the default gains (docs/control.md
        // sections 6 and 8), estimated from above, within 16 % over Kz 5-20, K1 and Kc 1-5, by
        // (Kz + Kc + 2 K1) / (J2x + J3x). Held over a sample period T_s, a mode of rate lambda
        // diverges once lambda T_s > 2 (Case 3: 3.3 ms runs, 3.4 ms lifts off).
        // While the contact slips the shell turns on its own inertia J1, and the shell-rate loop
        // acts between it and the inner subsystem at about K1 (1 / J1 + 1 / (J2x + J3x)).
        const double inertia = std::min(p.J2.x() + p.J3.x(), p.J2.y() + p.J3.y());
        const double onCase = (p.goal_Kz + p.goal_Kc + 2 * p.K1) / inertia;  // 1/s
        const double slipping = p.K1 * (1 / p.J1.minCoeff() + 1 / inertia);  // 1/s
        const double fastest = std::max(onCase, slipping);
        const std::string mode = onCase >= slipping
                                     ? "its fastest mode, about (goal_Kz + goal_Kc + 2 K1) / (J2x + J3x) = "
                                     : "its fastest mode, the shell-rate loop on a slipping shell, about K1 (1 / J1 + 1 / (J2x + J3x)) = ";
        if (fastest * p.goal_dt > 2)
            fail(p, "goal_dt",
                 "the goal controller's held torque would diverge: " + mode + formatNumber(std::round(fastest)) +
                     " 1/s, times goal_dt must stay below 2; at these gains goal_dt may be at most " +
                     formatNumber(std::floor(2e5 / fastest) / 1e5) + " s");
    }
    if (p.mu_k > p.mu)
        fail(p, "mu_k", "the kinetic coefficient may not exceed the static one (mu = " + formatNumber(p.mu) +
                            "): lower mu_k to at most mu, or raise mu to at least " + formatNumber(p.mu_k));
}

}  // namespace gyro
