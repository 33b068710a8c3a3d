#include "path.h"

#include <algorithm>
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

double toPolyline(const std::vector<Vec3>& corners, const Vec3& p) {
    if (corners.empty()) return p.norm();
    double nearest = (p - flat(corners.front())).norm();
    for (std::size_t i = 0; i + 1 < corners.size(); ++i) {
        const Vec3 a = flat(corners[i]), b = flat(corners[i + 1]);
        const double length2 = (b - a).squaredNorm();
        const double along = length2 > 0 ? std::clamp((p - a).dot(b - a) / length2, 0.0, 1.0) : 0.0;
        nearest = std::min(nearest, (p - (a + along * (b - a))).norm());
    }
    return nearest;
}

double toCircle(const Vec3& centre, double radius, const Vec3& p) { return std::abs((p - centre).norm() - radius); }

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

double distanceToPath(const PathSettings& path, const Vec3& p) {
    const Vec3 at = flat(p), goal = flat(path.goal);
    switch (path.kind) {
    case PathKind::Point: return (at - goal).norm();
    case PathKind::Waypoints: return toPolyline(path.waypoints, at);
    case PathKind::Circle: return toCircle(goal, path.radius, at);
    case PathKind::Figure8: {
        const Vec3 up(0, path.radius, 0);
        return std::min(toCircle(goal + up, path.radius, at), toCircle(goal - up, path.radius, at));
    }
    }
    return (at - goal).norm();
}

}  // namespace gyro::control
