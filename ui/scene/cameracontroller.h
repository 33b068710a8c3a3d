// The 3D view's camera: it orbits a focus point at the sphere (left drag), pans over the floor
// (right or middle drag), zooms with the wheel between a close-up and a distance at which the
// sphere is still a body, not a dot, and never goes under the floor. Home and the presets put
// it back on the sphere, wherever a drag, a pan or a zoom left it.
//
// Angles are in the Qt3D world (y up): azimuth about the vertical from +z towards +x, elevation
// above the floor plane. Lengths are in metres.
#pragma once

#include <QObject>
#include <QPointF>
#include <QVector3D>

namespace Qt3DRender {
class QCamera;
}

namespace gyro::ui {

enum class CameraPreset {
    Follow,   // the default three-quarter view, following the sphere (Home, View > Reset View)
    Top,      // looking straight down at the sphere
    Side,     // level with the floor, looking along the floor's y axis
    CloseUp,  // near the shell, the gyro case and rotor filling the view
};

// Manual drive as seen from the camera: the shell rate (wx, wy) on the floor (rad/s, inertial
// a^(0), z up) that rolls the sphere `forward` (Up or W: away from the camera, along its view
// projected on the floor) and `right` (Right or D: to the camera's right), each -1, 0 or 1, at
// `rate`. Rolling along +x needs +wy and along +y needs -wx (MODEL.md section 5). azimuth is
// azimuthDegrees() of the camera; at -90 deg it looks along +x and Up is +x, as world axes give.
QPointF driveRateSeenFrom(double forward, double right, double azimuthDegrees, double rate);

class CameraController final : public QObject {
public:
    // radius: the drawn shell's radius (m); the limits of the zoom follow from it.
    CameraController(Qt3DRender::QCamera* camera, double radius, QObject* parent = nullptr);

    // Install on the window that shows the view: it takes that window's mouse and wheel.
    bool eventFilter(QObject* watched, QEvent* event) override;

    // The sphere's centre in the Qt3D world; the focus moves with it when following.
    void setSphereCentre(const QVector3D& centre, bool follow);
    // Back to a preset's angles and distance, the focus on the sphere's centre.
    void applyPreset(CameraPreset preset);
    // The focus back on the sphere's centre, angles and distance kept.
    void recentre();

    double distance() const { return m_distance; }
    double elevationDegrees() const { return m_elevation; }
    double azimuthDegrees() const { return m_azimuth; }
    QVector3D focus() const { return m_anchor + m_pan; }
    double minDistance() const { return 1.8 * m_radius; }   // outside the shell, the near plane clear of it
    double maxDistance() const { return 22.0 * m_radius; }  // the sphere still about 1/7 of the view's height
    static constexpr double kMinElevation = 3.0;   // deg: the camera stays above the floor
    static constexpr double kMaxElevation = 89.5;  // deg: short of the pole, where "up" is undefined
    // m: the focus stays this close to the anchor, which keeps the sphere inside the frame
    // (0.6 of the view's half-extent at the focus's depth, across its narrower side).
    double maxPan() const;
    // m per px: a short length on the floor across the line of sight at the contact point, seen
    // from the view the window opens with (CameraPreset::Follow) on a view viewportHeight px high.
    double floorMetresPerPixelAtHome(double viewportHeight) const;

    // The same moves as the mouse makes, in pixels and wheel notches (tests, the keyboard).
    void orbit(double dxPixels, double dyPixels);
    void pan(double dxPixels, double dyPixels, double viewportHeight);
    void zoom(double notches);

private:
    void update();  // limits the pan, then places the camera

    Qt3DRender::QCamera* m_camera;
    double m_radius;
    double m_azimuth = 0, m_elevation = 0, m_distance = 1;
    QVector3D m_sphere;  // the sphere's centre as last told
    QVector3D m_anchor;  // what the camera is about: the sphere's centre while following, else where it was
    QVector3D m_pan;     // focus minus anchor, in the floor plane
    enum class Drag { None, Orbit, Pan } m_drag = Drag::None;
    QPointF m_last;
};

}  // namespace gyro::ui
