#include "path.h"

#include <cmath>

namespace gyro::control {

namespace {

Vec3 flat(const Vec3& v) { return Vec3(v.x(), v.y(), 0); }

// On a circle of radius R about centre, at arc length d from the start point start = centre -
// (0, R) rotated by startAngle, turning with sense +1 (counter-clockwise) or -1.
Reference onCircle(const Vec3& centre, double radius, double startAngle, double sense, double d, double speed) {
    const double angle = startAngle + sense * d / radius;
    const Vec3 radial(std::sin(angle), -std::cos(angle), 0);  // from the centre, at angle 0 along -y
    const Vec3 along(std::cos(angle), std::sin(angle), 0);    // d radial / d angle
    return {centre + radius * radial, sense * speed * along};
}

Reference alongPolyline(const std::vector<Vec3>& corners, double d, double speed) {
    for (std::size_t i = 0; i + 1 < corners.size(); ++i) {
        const Vec3 a = flat(corners[i]), b = flat(corners[i + 1]);
        const double length = (b - a).norm();
        if (d < length) {
            const Vec3 u = (b - a) / length;
            return {a + d * u, speed * u};
        }
        d -= length;
    }
    return {corners.empty() ? Vec3::Zero() : flat(corners.back()), Vec3::Zero()};
}

}  // namespace

std::span<const char* const> pathKindNames() {
    static const char* const names[] = {"point", "waypoints", "circle", "figure8"};
    return names;
}

Reference referenceAt(const PathSettings& path, double s) {
    const Vec3 goal = flat(path.goal);
    const double d = path.speed * std::max(0.0, s);  // m travelled
    switch (path.kind) {
    case PathKind::Point: return {goal, Vec3::Zero()};
    case PathKind::Waypoints: return alongPolyline(path.waypoints, d, path.speed);
    case PathKind::Circle: return onCircle(goal, path.radius, 0, 1, d, path.speed);
    case PathKind::Figure8: {
        const double loop = 2 * M_PI * path.radius;
        const double within = std::fmod(d, 2 * loop);
        // The upper loop starts at its lowest point (the goal), the lower at its highest.
        if (within < loop) return onCircle(goal + Vec3(0, path.radius, 0), path.radius, 0, 1, within, path.speed);
        return onCircle(goal - Vec3(0, path.radius, 0), path.radius, M_PI, -1, within - loop, path.speed);
    }
    }
    return {goal, Vec3::Zero()};
}

}  // namespace gyro::control
