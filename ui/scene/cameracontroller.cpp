#include "cameracontroller.h"

#include <Qt3DRender/QCamera>

#include <QMouseEvent>
#include <QWindow>
#include <QWheelEvent>
#include <QtMath>

#include <algorithm>
#include <cmath>

namespace gyro::ui {

namespace {

constexpr double kDegreesPerPixel = 0.4;  // orbit: a 900 px drag turns the view once around
constexpr double kZoomPerNotch = 0.88;    // the distance shrinks to 88% per wheel notch

struct View {
    double azimuth, elevation, distanceInRadii;
};

View presetView(CameraPreset preset) {
    switch (preset) {
    case CameraPreset::Top: return {0, CameraController::kMaxElevation, 11};
    case CameraPreset::Side: return {0, 4, 8};
    case CameraPreset::CloseUp: return {30, 28, 2.6};
    case CameraPreset::Follow: break;
    }
    return {36, 22, 7.5};  // the view the window opens with: three-quarter, from above, the floor around
}

}  // namespace

CameraController::CameraController(Qt3DRender::QCamera* camera, double radius, QObject* parent)
    : QObject(parent), m_camera(camera), m_radius(radius) {
    m_sphere = m_anchor = QVector3D(0, static_cast<float>(radius), 0);
    applyPreset(CameraPreset::Follow);
}

void CameraController::setSphereCentre(const QVector3D& centre, bool follow) {
    m_sphere = centre;
    if (!follow || centre == m_anchor) return;
    m_anchor = centre;
    update();
}

void CameraController::applyPreset(CameraPreset preset) {
    const View v = presetView(preset);
    m_azimuth = v.azimuth;
    m_elevation = v.elevation;
    m_distance = std::clamp(v.distanceInRadii * m_radius, minDistance(), maxDistance());
    m_anchor = m_sphere;
    m_pan = QVector3D();
    update();
}

void CameraController::recentre() {
    m_anchor = m_sphere;
    m_pan = QVector3D();
    update();
}

void CameraController::orbit(double dxPixels, double dyPixels) {
    m_azimuth = std::remainder(m_azimuth - kDegreesPerPixel * dxPixels, 360.0);
    m_elevation = std::clamp(m_elevation + kDegreesPerPixel * dyPixels, kMinElevation, kMaxElevation);
    update();
}

void CameraController::pan(double dxPixels, double dyPixels, double viewportHeight) {
    // Over the floor: the point under the cursor moves with it at the focus's depth.
    const double metresPerPixel =
        2 * m_distance * std::tan(qDegreesToRadians(m_camera->fieldOfView() / 2)) / std::max(1.0, viewportHeight);
    const double a = qDegreesToRadians(m_azimuth);
    const QVector3D right(static_cast<float>(std::cos(a)), 0, static_cast<float>(-std::sin(a)));
    const QVector3D away(static_cast<float>(-std::sin(a)), 0, static_cast<float>(-std::cos(a)));
    m_pan += static_cast<float>(metresPerPixel) * (static_cast<float>(-dxPixels) * right + static_cast<float>(dyPixels) * away);
    update();
}

void CameraController::zoom(double notches) {
    m_distance = std::clamp(m_distance * std::pow(kZoomPerNotch, notches), minDistance(), maxDistance());
    update();
}

double CameraController::maxPan() const {
    // The view's half-extent at the focus, across its narrower side.
    const double aspect = std::min(1.0, static_cast<double>(m_camera->aspectRatio()));
    return 0.6 * m_distance * std::tan(qDegreesToRadians(m_camera->fieldOfView() / 2)) * aspect;
}

double CameraController::floorMetresPerPixelAtHome(double viewportHeight) const {
    const View home = presetView(CameraPreset::Follow);
    const double distance = std::clamp(home.distanceInRadii * m_radius, minDistance(), maxDistance());
    const double elevation = qDegreesToRadians(home.elevation);
    // The camera over the contact point: the focus is the sphere's centre, a radius above it.
    const double along = distance * std::cos(elevation), up = m_radius + distance * std::sin(elevation);
    const double sight = std::hypot(along, up);
    const double pixelsPerRadian = std::max(1.0, viewportHeight) / (2 * std::tan(qDegreesToRadians(m_camera->fieldOfView() / 2)));
    // A floor length w across the sight line subtends w sin(g) / sight, g the sight line's angle
    // with the floor (sin g = up / sight).
    return sight * sight / (up * pixelsPerRadian);
}

void CameraController::update() {
    if (m_pan.length() > maxPan()) m_pan *= static_cast<float>(maxPan() / m_pan.length());
    const double a = qDegreesToRadians(m_azimuth), e = qDegreesToRadians(m_elevation);
    const QVector3D offset(static_cast<float>(std::cos(e) * std::sin(a)), static_cast<float>(std::sin(e)),
                           static_cast<float>(std::cos(e) * std::cos(a)));
    const QVector3D at = focus();
    m_camera->setUpVector(QVector3D(0, 1, 0));
    m_camera->setViewCenter(at);
    m_camera->setPosition(at + static_cast<float>(m_distance) * offset);
}

bool CameraController::eventFilter(QObject* watched, QEvent* event) {
    auto* window = qobject_cast<QWindow*>(watched);
    switch (event->type()) {
    case QEvent::MouseButtonPress: {
        auto* e = static_cast<QMouseEvent*>(event);
        if (e->button() == Qt::LeftButton) m_drag = Drag::Orbit;
        else if (e->button() == Qt::RightButton || e->button() == Qt::MiddleButton) m_drag = Drag::Pan;
        else break;
        m_last = e->position();
        return true;
    }
    case QEvent::MouseMove: {
        auto* e = static_cast<QMouseEvent*>(event);
        if (m_drag == Drag::None) break;
        const QPointF d = e->position() - m_last;
        m_last = e->position();
        if (m_drag == Drag::Orbit) orbit(d.x(), d.y());
        else pan(d.x(), d.y(), window ? window->height() : 600);
        return true;
    }
    case QEvent::MouseButtonRelease:
        if (m_drag == Drag::None) break;
        if (static_cast<QMouseEvent*>(event)->buttons() == Qt::NoButton) m_drag = Drag::None;
        return true;
    case QEvent::Wheel: {
        const double notches = static_cast<QWheelEvent*>(event)->angleDelta().y() / 120.0;
        if (notches != 0) zoom(notches);
        return true;
    }
    default: break;
    }
    return QObject::eventFilter(watched, event);
}

QPointF driveRateSeenFrom(double forward, double right, double azimuthDegrees, double rate) {
    // The camera sits at (sin a, -cos a) from its focus on the floor (the Qt3D world's (X, -Z)):
    // it looks along (-sin a, cos a); its right is that turned a quarter clockwise seen from above.
    const double a = qDegreesToRadians(azimuthDegrees);
    const double ahead[2] = {-std::sin(a), std::cos(a)}, side[2] = {std::cos(a), std::sin(a)};
    const double dx = forward * ahead[0] + right * side[0], dy = forward * ahead[1] + right * side[1];
    const double length = std::hypot(dx, dy);
    if (length == 0) return {0, 0};
    // A component that is zero but for the rounding of sin and cos at a quarter turn is zero:
    // the default camera's Up is exactly a rate about y, as the keys always gave.
    const auto exact = [rate](double w) { return std::abs(w) < 1e-12 * std::abs(rate) ? 0.0 : w; };
    return {exact(-dy / length * rate), exact(dx / length * rate)};  // v = r (wy, -wx) along (dx, dy)
}

}  // namespace gyro::ui
