// The 3D view behind one small interface, so that the renderer (Qt3D today; Qt Quick 3D is its
// successor from Qt 6.8 on) can be swapped in one place.
#pragma once

#include "cameracontroller.h"
#include "ui/simulation/simulationworker.h"
#include "ui/widgets/goaldrawing.h"

#include <QImage>
#include <QLabel>
#include <QWidget>

#include <functional>

namespace gyro::ui {

struct SceneOptions {
    bool showShellRate = false;   // arrow along the shell's angular velocity
    bool showMomentum = false;    // arrow along H
    bool follow = true;           // the camera follows the sphere
};

class SceneView {
public:
    virtual ~SceneView() = default;
    virtual QWidget* widget() = 0;
    virtual void showSnapshot(const Snapshot& s) = 0;  // the state to draw, with its new samples
    virtual void clearTrail() = 0;
    virtual void setOptions(const SceneOptions& o) = 0;
    virtual bool rendersPixels() const = 0;
    // Asks for the next rendered frame; done gets it (a null image where nothing renders).
    virtual void captureFrame(std::function<void(const QImage&)> done) = 0;
    virtual long framesDrawn() const = 0;
    // A pinned reference run's contact path (x, y on the floor, m), drawn as a ghost; empty clears it.
    virtual void setReferencePath(const std::vector<std::pair<double, double>>& path) = 0;
    // Puts the camera at a preset view of the sphere (Home: CameraPreset::Follow).
    virtual void applyCameraPreset(CameraPreset preset) = 0;
    // deg: the camera's azimuth (CameraController::azimuthDegrees()); without a camera -90,
    // where the arrow keys' view is the world's axes (Up along +x).
    virtual double cameraAzimuthDegrees() const { return -90; }
    // The width of the drawn paths (the contact's, a pinned run's) as the plots' pens are
    // scaled: 1 in the normal window, more presenting and with Ctrl +.
    virtual void setLineScale(double) {}
    // The goal controller's goal, path and waypoints on the floor (not shown: nothing drawn).
    virtual void setGoalDrawing(const GoalDrawing&) {}
    // The goal tool's presses and waypoint drags on the floor go to handler (see FloorPointer).
    virtual void setFloorHandler(std::function<void(const FloorPointer&)>) {}
};

// Shown where no OpenGL context can be made (the offscreen platform): says so; never crashes.
class FallbackSceneView final : public SceneView {
public:
    explicit FallbackSceneView(const QString& reason);
    QWidget* widget() override { return m_label; }
    void showSnapshot(const Snapshot&) override {}
    void clearTrail() override {}
    void setOptions(const SceneOptions&) override {}
    bool rendersPixels() const override { return false; }
    void captureFrame(std::function<void(const QImage&)> done) override { done(QImage()); }
    long framesDrawn() const override { return 0; }
    void setReferencePath(const std::vector<std::pair<double, double>>&) override {}
    void applyCameraPreset(CameraPreset) override {}

private:
    QLabel* m_label;
};

// The Qt3D view when OpenGL is available, else the fallback with the reason.
std::unique_ptr<SceneView> makeSceneView();
// Empty where a GL context can be made here; otherwise why not.
QString openGlUnavailableReason();

}  // namespace gyro::ui
