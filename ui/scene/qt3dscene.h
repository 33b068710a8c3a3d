// The Qt3D implementation of the 3D view: floor with a grid that goes where the sphere goes,
// translucent marked shell, gyro case and rotor, gyro-axis arrow, optional shell-rate and H
// arrows, the contact trail and a slip cue, seen through our own camera controller. Physics is z-up; the scene's
// root turns it into Qt3D's y-up world.
#pragma once

#include "sceneview.h"

#include <QVector3D>

#include <memory>
#include <optional>
#include <vector>

class QTimer;

namespace Qt3DCore {
class QEntity;
class QTransform;
class QBuffer;
}  // namespace Qt3DCore
namespace Qt3DRender {
class QRenderCapture;
class QGeometryRenderer;
class QCamera;
class QParameter;
}  // namespace Qt3DRender
namespace Qt3DExtras {
class Qt3DWindow;
class QSphereMesh;
}  // namespace Qt3DExtras

namespace gyro::ui {

class Arrow;
class CameraController;
class FloorRibbon;

class Qt3DSceneView final : public SceneView {
public:
    Qt3DSceneView();
    ~Qt3DSceneView() override;
    QWidget* widget() override { return m_container; }
    void showSnapshot(const Snapshot& s) override;
    void clearTrail() override;
    void setOptions(const SceneOptions& o) override;
    bool rendersPixels() const override { return true; }
    void captureFrame(std::function<void(const QImage&)> done) override;
    long framesDrawn() const override { return m_frames; }
    void setReferencePath(const std::vector<std::pair<double, double>>& path) override;
    void setLineScale(double scale) override;
    // m: the drawn paths' width on the floor (kPathPixels times the line scale at the contact
    // in the view the window opens with).
    double pathWidth() const;
    // px: the paths' width across the line of sight at the contact, seen from the home view, at
    // a line scale of 1 (the plots' curves are 1.2 to 2.5 px).
    static constexpr double kPathPixels = 2.0;
    // The points a path keeps at most: past it the older half of the trail goes.
    static constexpr std::size_t kPathCapacity = 20000;
    std::size_t trailPoints() const;
    void applyCameraPreset(CameraPreset preset) override;
    double cameraAzimuthDegrees() const override;
    Qt3DExtras::Qt3DWindow* window() const { return m_window; }
    CameraController* camera() const { return m_camera.get(); }
    // The shell's transform: where the view draws the shell now (for the timeline's tests).
    const Qt3DCore::QTransform* shellTransform() const { return m_shell; }
    // Draw every frame (Qt3D's "Always") instead of on demand: for measuring the draw rate
    // against another scene under the same policy.
    void setContinuousRendering(bool on);

    void setGoalDrawing(const GoalDrawing& d) override;
    void setFloorHandler(std::function<void(const FloorPointer&)> handler) override { m_floorHandler = std::move(handler); }
    // The floor point (m, inertial) under a point of the view (its logical pixels), if the line
    // of sight through it meets the floor in front of the camera.
    std::optional<Vec3> floorPointAt(const QPointF& pixel) const;
    // Where a floor point (m, inertial) is on the view, in its logical pixels.
    QPointF pixelOf(const Vec3& floorPoint) const;
    // The view's left-button presses, drags and releases for the goal tool; true where taken.
    bool takeFloorMouse(QEvent* event);

private:
    void buildScene(double radius);
    void buildFloor();
    Qt3DExtras::QSphereMesh* buildShell(float r);
    void buildRotor(float r);
    void buildArrowsAndSlipCue(float r);
    void buildTranslucentParts(float r, Qt3DExtras::QSphereMesh* sphere);
    void layOutPaths();  // the paths' width for the view's height and the line scale
    // Draws every frame for a moment: on demand, Qt3D does not draw a ribbon's new vertices
    // until something else changes, which a paused run never does.
    void drawForAMoment();

    Qt3DExtras::Qt3DWindow* m_window = nullptr;
    QWidget* m_container = nullptr;
    Qt3DCore::QEntity* m_root = nullptr;
    Qt3DCore::QEntity* m_world = nullptr;  // z-up physics frame
    Qt3DRender::QRenderCapture* m_capture = nullptr;
    Qt3DCore::QTransform* m_shell = nullptr;
    Qt3DCore::QTransform* m_glass = nullptr;  // the translucent sphere, drawn last, moves with the shell
    Qt3DCore::QTransform* m_case = nullptr;
    Qt3DCore::QTransform* m_rotor = nullptr;
    Qt3DCore::QTransform* m_slipCue = nullptr;
    Qt3DCore::QTransform* m_floor = nullptr;  // the grid, moved with the sphere in whole metres
    Qt3DCore::QEntity* m_slipCueEntity = nullptr;
    Qt3DRender::QParameter* m_shellColour = nullptr;
    bool m_shellShowsSlip = false;
    std::unique_ptr<Arrow> m_axisArrow, m_rateArrow, m_momentumArrow;
    std::unique_ptr<FloorRibbon> m_trail;
    std::unique_ptr<FloorRibbon> m_reference;  // a pinned run's path, violet
    std::unique_ptr<CameraController> m_camera;
    std::unique_ptr<FloorRibbon> m_goalPath, m_goalMark;        // the goal's path and its ring
    std::vector<std::unique_ptr<FloorRibbon>> m_waypointMarks;  // a small ring at each waypoint
    GoalDrawing m_goalDrawing;
    std::function<void(const FloorPointer&)> m_floorHandler;
    std::unique_ptr<QObject> m_floorInput;  // the window's event filter for takeFloorMouse
    int m_dragged = -1;                     // the waypoint a left drag moves
    SceneOptions m_options;
    int m_generation = -1;
    double m_radius = 0;
    long m_frames = 0;
    double m_lineScale = 1;
    bool m_captureBottomUp = false;  // the renderer reads its frames back bottom row first
    bool m_continuous = false;       // setContinuousRendering
    QTimer* m_backToOnDemand = nullptr;
};

}  // namespace gyro::ui
