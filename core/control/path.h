// The reference the goal controller tracks: a point, or a point moving along a path at a constant
// speed (docs/control.md, "Paths"). All of it horizontal, inertial, z = 0.
//   point:      the goal itself, at rest.
//   waypoints:  the polyline through the waypoints in their order, from the first to the last,
//               where the reference stops.
//   circle:     the circle of radius R centred at the goal, from its point goal - (0, R),
//               counter-clockwise (the reference starts moving along +x).
//   figure8:    two circles of radius R that touch at the goal, from the goal along +x: first the
//               one centred at goal + (0, R) counter-clockwise, then the one centred at
//               goal - (0, R) clockwise, and again. The velocity is continuous at the crossing.
// The distance travelled is speed * s, s the time since the path started (the controller's
// first sample); the speed is exact along every kind (arc length).
#pragma once

#include "controller.h"

#include <span>
#include <vector>

namespace gyro::control {

enum class PathKind { Point = 0, Waypoints = 1, Circle = 2, Figure8 = 3 };
// The kinds' names in files and on the command line, in the order of PathKind.
std::span<const char* const> pathKindNames();

struct PathSettings {
    PathKind kind = PathKind::Point;
    Vec3 goal = Vec3::Zero();         // m, inertial: the point, the circle's centre, the figure's crossing
    std::vector<Vec3> waypoints;      // m, inertial (z ignored): the polyline's corners
    double speed = 0;                 // m/s, along the path
    double radius = 0;                // m, the circle's radius, each loop of the figure eight
};

struct Reference {
    Vec3 position = Vec3::Zero();  // m, inertial, z = 0
    Vec3 velocity = Vec3::Zero();  // m/s, inertial, z = 0
};

// The reference at time s (s) after the path started.
Reference referenceAt(const PathSettings& path, double s);

// m: the horizontal distance from p to the nearest point of the path's curve (the cross-track
// error): to the goal, to the polyline, to the circle, to the nearer of the figure eight's loops.
double distanceToPath(const PathSettings& path, const Vec3& p);

}  // namespace gyro::control
