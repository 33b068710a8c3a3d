// What the goal tool draws on the floor (the 3D view, the top-view plot, videos) and measures:
// the goal controller's goal and the path its reference follows, from the parameters alone.
#pragma once

#include "core/physics/parameters.h"

#include <Qt>

#include <optional>
#include <vector>

namespace gyro::ui {

struct GoalDrawing {
    bool shown = false;             // the goal controller runs
    Vec3 goal = Vec3::Zero();       // m, inertial, z = 0: where the reference comes to rest (a path's end)
    bool goalMarked = false;        // a point to mark: the goal held or a polyline's end (not a circle's centre)
    std::vector<Vec3> path;         // m: the reference's path, a polyline (empty for a point)
    std::vector<Vec3> waypoints;    // m: the corners one may drag (path = waypoints)
    bool operator==(const GoalDrawing& other) const = default;
};

GoalDrawing goalDrawing(const Parameters& p);
// The same drawing with waypoint `index` at (x, y): a drag on its way.
GoalDrawing withWaypointAt(GoalDrawing d, int index, double x, double y);

// The left button on the floor, as the 3D view and the top view report it to the goal tool: a
// Ctrl (Ctrl+Shift) press, or the press, moves and release of a drag of waypoint `waypoint`.
struct FloorPointer {
    enum class Phase { Press, Move, Release } phase = Phase::Press;
    double x = 0, y = 0;  // m, inertial floor point
    Qt::KeyboardModifiers modifiers;
    int waypoint = -1;    // the waypoint dragged; -1: a press to set a goal or append a waypoint
};

struct GoalMeasures {
    std::optional<double> distance;    // m: centre to the goal held or the path's end
    std::optional<double> crossTrack;  // m: centre to the nearest point of the path
};
// The measures of the centre's floor point (x, y) against what p asks for.
GoalMeasures goalMeasures(const Parameters& p, double x, double y);

}  // namespace gyro::ui
