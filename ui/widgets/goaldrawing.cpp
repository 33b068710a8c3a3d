#include "goaldrawing.h"

#include "core/control/path.h"

#include <cmath>

namespace gyro::ui {

namespace {

// Chords of a circle's path every 2 degrees: the drawn circle of 0.5 m lies within 0.08 mm of
// the true one, below what a cross-track error worth reading is.
constexpr int kChordsPerLoop = 180;

Vec3 flat(const Vec3& v) { return Vec3(v.x(), v.y(), 0); }

double distanceToSegment(const Vec3& p, const Vec3& a, const Vec3& b) {
    const Vec3 ab = b - a;
    const double length2 = ab.squaredNorm();
    const double f = length2 > 0 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
    return (p - (a + f * ab)).norm();
}

}  // namespace

GoalDrawing goalDrawing(const Parameters& p) {
    GoalDrawing d;
    if (p.controller != ControllerKind::Goal) return d;
    d.shown = true;
    d.goal = flat(p.goal);
    switch (p.path) {
    case PathKind::Point: d.goalMarked = true; break;
    case PathKind::Waypoints:
        for (const Vec3& w : p.waypoints.points) d.waypoints.push_back(flat(w));
        d.path = d.waypoints;
        if (!d.waypoints.empty()) d.goal = d.waypoints.back();
        d.goalMarked = true;
        break;
    case PathKind::Circle:
    case PathKind::Figure8: {
        // The reference's own positions (path.h), one loop or both.
        const int loops = p.path == PathKind::Circle ? 1 : 2;
        const control::PathSettings settings{p.path, d.goal, {}, 1.0, p.path_radius};
        const double loop = 2 * M_PI * p.path_radius;
        for (int i = 0; i <= loops * kChordsPerLoop; ++i)
            d.path.push_back(control::referenceAt(settings, loop * i / kChordsPerLoop).position);
        break;
    }
    }
    return d;
}

GoalDrawing withWaypointAt(GoalDrawing d, int index, double x, double y) {
    if (index < 0 || index >= static_cast<int>(d.waypoints.size())) return d;
    const auto i = static_cast<std::size_t>(index);
    d.waypoints[i] = d.path[i] = Vec3(x, y, 0);
    if (i + 1 == d.waypoints.size()) d.goal = d.waypoints[i];
    return d;
}

GoalMeasures goalMeasures(const Parameters& p, double x, double y) {
    GoalMeasures m;
    const GoalDrawing d = goalDrawing(p);
    if (!d.shown) return m;
    const Vec3 at(x, y, 0);
    if (d.goalMarked) m.distance = (at - d.goal).norm();
    if (d.path.size() >= 2) {
        double nearest = INFINITY;
        for (std::size_t i = 0; i + 1 < d.path.size(); ++i) nearest = std::min(nearest, distanceToSegment(at, d.path[i], d.path[i + 1]));
        m.crossTrack = nearest;
    }
    return m;
}

}  // namespace gyro::ui
