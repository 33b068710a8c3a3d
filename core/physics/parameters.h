// The one parameter table of gyrosphere (MODEL.md sections 1, 3, 5, 6).
//
// Every consumer reads this table: validation, the command line's --set and --list-params,
// presets and (later) the sliders and session files. Adding a parameter is one row in
// parameters.cpp plus its field here.
#pragma once

#include "core/control/path.h"

#include <Eigen/Core>

#include <optional>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

namespace gyro {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

enum class ControllerKind { None = 0, Impulse = 1, Feedback = 2, Goal = 3, Baseline = 4 };
using control::PathKind;

// Points on the floor, m, inertial (x, y; z = 0): a row of the List kind, written "x,y;x,y;...",
// at most kMaxListPoints of them.
struct PointList {
    std::vector<Vec3> points;
    bool operator==(const PointList& other) const { return points == other.points; }
};
constexpr std::size_t kMaxListPoints = 64;

// tau_max at this value (its largest) means no limit: the model gets an infinite one, which
// leaves every torque unchanged to the bit.
constexpr double kNoTorqueLimit = 1e6;  // N m

// The full parameter set. Units and frames are those of the table rows in parameters.cpp.
struct Parameters {
    double m1 = 0, m2 = 0, m3 = 0;  // kg: shell, gyro case, rotor
    Vec3 J1 = Vec3::Zero();         // kg m^2, principal inertia of the shell about its mass centre, a^(1)
    Vec3 J2 = Vec3::Zero();         // kg m^2, gyro case, a^(2)
    Vec3 J3 = Vec3::Zero();         // kg m^2, rotor, a^(3) (spin axis a3)
    double r = 0;                   // m, shell radius
    double g = 0;                   // m/s^2, gravity along -a3^(0)
    Vec3 R1 = Vec3::Zero();         // m, geometric centre -> shell mass centre, in a^(1)
    Vec3 R2 = Vec3::Zero();         // m, geometric centre -> case mass centre, in a^(2)
    Vec3 R3 = Vec3::Zero();         // m, geometric centre -> rotor mass centre, in a^(2)
    double mu = 0;                  // static friction coefficient
    double mu_k = 0;                // kinetic friction coefficient mu'
    double mu_r = 0;                // m, rolling friction
    double mu_z = 0;                // m s, spin friction about the vertical
    double mu_i = 0;                // kg m^2/s, internal (drive) friction
    double v_eps = 0;               // m/s, regularisation of |r0_dot| in the rolling friction law
    ControllerKind controller = ControllerKind::None;
    double K1 = 0, K2 = 0;          // N m s/rad, feedback gains of controller 2
    double theta_dot0 = 0;          // rad/s, initial rotor rate relative to the case
    Vec3 w_d = Vec3::Zero();        // rad/s, desired shell angular velocity omega_10d, inertial
    double t_d = 0;                 // s, time at which omega_10d steps to zero
    Vec3 impulse = Vec3::Zero();    // N m, impulse motor torque tau2, in a^(2)
    double impulse_t = 0;           // s, impulse duration
    double impulse_start = 0;       // s, impulse start time
    Vec3 w10_0 = Vec3::Zero();      // rad/s, initial shell angular velocity (rolling), inertial
    bool friction_sliding = false;
    bool friction_rolling = false;
    bool friction_spin = false;
    bool friction_internal = false;
    // The goal controller (docs/control.md); K1 is controller 2's.
    Vec3 goal = Vec3::Zero();       // m, inertial, z = 0: the goal, the circle's centre, the figure eight's crossing
    PathKind path = PathKind::Point;
    PointList waypoints;            // m, inertial, z = 0
    double path_speed = 0;          // m/s, the reference's speed along the path
    double path_radius = 0;         // m, the circle's radius, each loop of the figure eight
    double goal_kp = 0;             // 1/s, position error to wanted speed
    double goal_ki = 0;             // 1/s^2, integral of the position error to wanted speed
    double goal_Kz = 0;             // N m s/rad, damping of the case's rate about the vertical
    double goal_Kc = 0;             // N m s/rad, damping of the case's rate across its spin axis
    double goal_dt = 0;             // s, the goal controller's sample period
    bool offset_feedforward = false;  // the true offsets given to the goal controller (a comparison)
    double tau_max = 0;             // N m, limit of each case-frame motor torque component (kNoTorqueLimit: none)

    // The table's defaults: MODEL.md's values with parameter set 1 and controller 2.
    static Parameters defaults();
};

enum class ParamKind { Scalar, Vector, Diagonal, Switch, Choice, List };
enum class Applies { Live, AtReset };

using ParamField = std::variant<double Parameters::*, Vec3 Parameters::*, bool Parameters::*,
                                ControllerKind Parameters::*, PathKind Parameters::*, PointList Parameters::*>;

struct ParamSpec {
    const char* name;         // as on the command line and in files
    // For people: what the row is in a few words, with the frame of a vector ("kick torque,
    // case frame"), and its symbol in rich text ("&mu;<sub>i</sub>"); "" for none.
    const char* words = "";
    const char* notation = "";
    const char* symbol = "";  // as in MODEL.md
    const char* unit = "";    // SI unit ("" for none)
    ParamKind kind = ParamKind::Scalar;
    const char* defaultValue = "";  // text, parsed like user input: one source for the defaults
    double min = 0;           // allowed range of each component
    double max = 0;
    bool minExclusive = false;  // min itself is not allowed (masses, radius, inertias)
    Applies applies = Applies::Live;
    ParamField field;
    const char* group = "";   // where the GUI shows it: "controller", "mass centres", "friction", "bodies"
    double sliderMin = 0;     // the slider's span: the range worth exploring, inside [min, max]
    double sliderMax = 0;
    const char* description = "";
};

// Bad input: names the field, the value and what is allowed.
class InputError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

const std::vector<ParamSpec>& parameterTable();
const ParamSpec* findParameter(const std::string& name);

// The closest table name to a mistyped one, if any is close enough to be a likely typo.
std::optional<std::string> suggestParameter(const std::string& name);

// Parses "NAME=VALUE" text for one row and stores it; throws InputError naming the row.
void setParameter(Parameters& p, const std::string& name, const std::string& value);
void applyAssignment(Parameters& p, const std::string& assignment);

// Copies one row's value from src to dst; tells whether one row differs between two sets.
void copyParameter(Parameters& dst, const Parameters& src, const ParamSpec& spec);
bool sameParameter(const Parameters& a, const Parameters& b, const ParamSpec& spec);

// Reads a decimal number as a person writes one: [+-]digits[.digits][(e|E)[+-]digits] (a point
// with digits on at least one side), nothing before or after it. Hexadecimal, "inf", "nan" and
// values a double cannot hold (beyond 1.8e308 or below 2.2e-308 in magnitude) are refused.
enum class NumberText { Number, NotANumber, NotFinite, BeyondDouble };
NumberText parseDecimal(const std::string& text, double& out);
// The problem a refused text has, in words: "'0x10' is not a decimal number", ...
std::string numberTextProblem(const std::string& text, NumberText why);

// The shortest text that reads back to the same double (whole numbers without a point).
std::string formatNumber(double x);

// The value of one row as text that setParameter reads back exactly.
std::string formatParameter(const Parameters& p, const ParamSpec& spec);

// What a row allows, in words ("a number in (0, 1000]", "on or off", ...).
std::string allowedText(const ParamSpec& spec);

// Checks the physical rules across the whole set (ranges, triangle inequalities, offsets
// inside the shell, mu_k <= mu); throws InputError naming the parameter, value and rule.
void validate(const Parameters& p);

const char* controllerName(ControllerKind c);

// N m per case-frame component, what the model clips every controller's torque to: tau_max, or
// infinite at kNoTorqueLimit.
double torqueLimit(const Parameters& p);

}  // namespace gyro
