// The goal tool: Ctrl+click on the floor (the 3D view, the top view) sets the goal controller's
// goal, Ctrl+Shift+click appends a waypoint (the first after a goal held starts the path at that
// goal), a waypoint is dragged, Clear Goal clears them. Each is a parameter edit (undoable, a
// change of the session's timeline, kept on Reset). It draws the goal and path on both views, at
// once whether the run goes or not, and shows, in a small panel and on the status line, the distance to
// the goal, the cross-track error, the motor torque against tau_max and the offset estimate. Its
// chooser picks the path the goal controller's reference follows: the goal itself, the
// waypoints, a circle round the goal or a figure eight through it (an edit like the others).
#pragma once

#include "ui/simulation/simulationworker.h"
#include "ui/widgets/goaldrawing.h"

#include <QObject>

#include <functional>

class QComboBox;
class QGroupBox;
class QLabel;

namespace gyro::ui {

class PlotPanel;
class SceneView;

class GoalTool final : public QObject {
    Q_OBJECT

public:
    struct Hooks {
        std::function<Parameters()> shown;             // the set the next edit starts from
        std::function<void(const Parameters&)> edit;   // an undoable edit
        std::function<void(const QString&)> say;       // a message on the status line
        std::function<Parameters()> presetStart;       // the preset's, set's or session's start
    };
    GoalTool(SceneView* scene, PlotPanel* plots, Hooks hooks, QObject* parent);

    QGroupBox* panel() const { return m_panel; }
    // A press or drag on the floor (from either view).
    void pointer(const FloorPointer& pointer);
    void clearGoal();
    // The chooser's path for the goal controller (the goal controller drives from then on).
    void choosePath(PathKind kind);
    QComboBox* pathChooser() const { return m_path; }
    // Per frame: draws the goal for the set in force and measures the shown sample against it.
    void showFrame(const Snapshot& s, const Sample& shown);
    // The status line's goal words ("" without the goal controller).
    QString statusText() const { return m_status; }
    const GoalDrawing& drawing() const { return m_drawing; }

private:
    void draw(const GoalDrawing& d);

    SceneView* m_scene;
    PlotPanel* m_plots;
    Hooks m_hooks;
    QGroupBox* m_panel;
    QComboBox* m_path;
    QLabel* m_distance;
    QLabel* m_torque;
    QLabel* m_offset;
    GoalDrawing m_drawing;
    GoalDrawing m_dragDrawing;  // the drawing while a waypoint is dragged
    bool m_dragging = false;
    QString m_status;
};

}  // namespace gyro::ui
