#include "goaltool.h"

#include "ui/plots/plotpanel.h"
#include "ui/scene/sceneview.h"

#include "core/control/controllers.h"
#include "core/physics/model.h"

#include <QAbstractItemView>
#include <QComboBox>
#include <QCoreApplication>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QVBoxLayout>

#include <cmath>

namespace gyro::ui {

namespace {

QString number(double v, int decimals) { return QLocale().toString(v, 'f', decimals); }
QString millimetres(double metres) { return GoalTool::tr("%1 mm").arg(number(1000 * metres, 1)); }
QString point(double x, double y) { return GoalTool::tr("(%1, %2) m").arg(number(x, 3), number(y, 3)); }
// The chooser's words for each path, in the order of PathKind.
const char* const kPathWords[] = {QT_TRANSLATE_NOOP("gyro::ui::GoalTool", "hold the goal"),
                                  QT_TRANSLATE_NOOP("gyro::ui::GoalTool", "along the waypoints"),
                                  QT_TRANSLATE_NOOP("gyro::ui::GoalTool", "circle round the goal"),
                                  QT_TRANSLATE_NOOP("gyro::ui::GoalTool", "figure eight through the goal")};
QString controllerLabel(ControllerKind c) {
    return QCoreApplication::translate("Controllers", control::controllers()[static_cast<std::size_t>(c)].label);
}
// g m, three components as the panel writes them.
QString gramMetres(const Vec3& v) {
    return GoalTool::tr("(%1, %2, %3) g m").arg(number(1000 * v.x(), 2), number(1000 * v.y(), 2), number(1000 * v.z(), 2));
}

}  // namespace

GoalTool::GoalTool(SceneView* scene, PlotPanel* plots, Hooks hooks, QObject* parent)
    : QObject(parent), m_scene(scene), m_plots(plots), m_hooks(std::move(hooks)) {
    m_panel = new QGroupBox(tr("Goal"));
    m_panel->setObjectName("goal-panel");
    auto* layout = new QVBoxLayout(m_panel);
    auto* hint = new QLabel(tr("Ctrl+click on the floor (3D view or top view): the goal; Ctrl+Shift+click: "
                               "a waypoint more; drag a waypoint to move it"));
    hint->setWordWrap(true);
    auto* pathRow = new QHBoxLayout;
    auto* pathLabel = new QLabel(tr("Path"));
    m_path = new QComboBox;
    m_path->setObjectName("goal-path");
    for (const char* words : kPathWords) m_path->addItem(tr(words));
    m_path->setToolTip(tr("What the goal controller's reference does: holds the goal, runs along the waypoints, "
                          "or goes round a circle or a figure eight at path_speed, of radius path_radius "
                          "(both under Controller); choosing one sets the goal controller driving (undoable)"));
    pathLabel->setBuddy(m_path);
    pathRow->addWidget(pathLabel);
    pathRow->addWidget(m_path, 1);
    connect(m_path, &QComboBox::activated, this, [this](int i) { choosePath(static_cast<PathKind>(i)); });
    m_distance = new QLabel;
    m_torque = new QLabel;
    m_offset = new QLabel;
    for (QLabel* l : {m_distance, m_torque, m_offset}) {
        l->setWordWrap(true);
        l->setTextFormat(Qt::RichText);
    }
    m_distance->setObjectName("goal-distance");
    m_torque->setObjectName("goal-torque");
    m_offset->setObjectName("goal-offset");
    layout->addWidget(hint);
    layout->addLayout(pathRow);
    for (QWidget* w : std::initializer_list<QWidget*>{m_distance, m_torque, m_offset}) layout->addWidget(w);
    if (m_scene) m_scene->setFloorHandler([this](const FloorPointer& p) { pointer(p); });
    connect(m_plots, &PlotPanel::floorPointer, this, &GoalTool::pointer);
}

void GoalTool::pointer(const FloorPointer& pointer) {
    using Phase = FloorPointer::Phase;
    if (pointer.waypoint >= 0) {  // a drag: drawn as it goes, one edit when released
        if (pointer.phase != Phase::Release) {
            if (!m_dragging) m_dragDrawing = m_drawing;
            m_dragging = true;
            m_dragDrawing = withWaypointAt(m_dragDrawing, pointer.waypoint, pointer.x, pointer.y);
            draw(m_dragDrawing);
            return;
        }
        m_dragging = false;
        Parameters q = m_hooks.shown();
        const auto i = static_cast<std::size_t>(pointer.waypoint);
        if (i < q.waypoints.points.size()) {
            q.waypoints.points[i] = Vec3(pointer.x, pointer.y, 0);
            m_hooks.edit(q);
            m_hooks.say(tr("Waypoint %1 moved to %2").arg(pointer.waypoint + 1).arg(point(pointer.x, pointer.y)));
        }
        return;
    }
    if (pointer.phase != Phase::Press) return;
    Parameters q = m_hooks.shown();
    const ControllerKind before = q.controller;
    q.controller = ControllerKind::Goal;
    QString what;
    if (pointer.modifiers & Qt::ShiftModifier) {
        if (before != ControllerKind::Goal || q.path != PathKind::Waypoints) {  // a new path
            q.waypoints.points.clear();
            // From the goal held, if there is one: the goal and two clicks make three waypoints.
            if (before == ControllerKind::Goal && q.path == PathKind::Point) q.waypoints.points.emplace_back(q.goal.x(), q.goal.y(), 0);
        }
        if (q.waypoints.points.size() >= kMaxListPoints) {
            m_hooks.say(tr("A path has at most %1 waypoints: this one was not added").arg(kMaxListPoints));
            return;
        }
        q.path = PathKind::Waypoints;
        q.waypoints.points.emplace_back(pointer.x, pointer.y, 0);
        what = tr("Waypoint %1 at %2").arg(q.waypoints.points.size()).arg(point(pointer.x, pointer.y));
    } else {
        q.path = PathKind::Point;
        q.goal = Vec3(pointer.x, pointer.y, 0);
        what = tr("Goal at %1").arg(point(pointer.x, pointer.y));
    }
    if (before != ControllerKind::Goal)
        what += tr("; the goal controller drives now (it was %1; Undo goes back)").arg(controllerLabel(before));
    m_hooks.edit(q);
    m_hooks.say(what);
}

void GoalTool::clearGoal() {
    Parameters q = m_hooks.shown();
    if (q.controller != ControllerKind::Goal) {
        m_hooks.say(tr("No goal to clear: the goal controller does not drive"));
        return;
    }
    // Back to the start's goal and path, and to its controller (none where that was the goal's).
    const Parameters start = m_hooks.presetStart();
    for (const char* row : {"goal", "path", "waypoints"}) copyParameter(q, start, *findParameter(row));
    q.controller = start.controller == ControllerKind::Goal ? ControllerKind::None : start.controller;
    m_hooks.edit(q);
    m_hooks.say(tr("Goal cleared; the controller is %1 (Undo brings the goal back)").arg(controllerLabel(q.controller)));
}

void GoalTool::choosePath(PathKind kind) {
    Parameters q = m_hooks.shown();
    const ControllerKind before = q.controller;
    if (q.path == kind && before == ControllerKind::Goal) return;
    q.path = kind;
    q.controller = ControllerKind::Goal;
    const QString speed = QLocale().toString(q.path_speed, 'g', 3), radius = QLocale().toString(q.path_radius, 'g', 3);
    QString what = tr("Path: %1").arg(tr(kPathWords[static_cast<int>(kind)]));
    if (kind == PathKind::Waypoints) what += tr(" (waypoints: %1, at %2 m/s)").arg(q.waypoints.points.size()).arg(speed);
    if (kind == PathKind::Circle || kind == PathKind::Figure8) what += tr(" (radius %1 m, at %2 m/s)").arg(radius, speed);
    if (before != ControllerKind::Goal)
        what += tr("; the goal controller drives now (it was %1; Undo goes back)").arg(controllerLabel(before));
    m_hooks.edit(q);
    m_hooks.say(what);
}

void GoalTool::draw(const GoalDrawing& d) {
    if (m_scene) m_scene->setGoalDrawing(d);
    m_plots->setGoalDrawing(d);
}

void GoalTool::showFrame(const Snapshot& s, const Sample& shown) {
    const Parameters& p = s.parameters;
    // The path of the set the next edit starts from: an edit on its way is not undone on the screen.
    const int path = static_cast<int>(m_hooks.shown().path);
    if (m_path->currentIndex() != path && !m_path->view()->isVisible()) m_path->setCurrentIndex(path);
    m_drawing = goalDrawing(p);
    draw(m_dragging ? m_dragDrawing : m_drawing);
    const GoalMeasures m = goalMeasures(p, shown.x[idx::r0], shown.x[idx::r0 + 1]);
    QStringList status;
    if (!m_drawing.shown) {
        m_distance->setText(tr("No goal: Ctrl+click on the floor to set one."));
    } else {
        QStringList lines;
        if (m.distance) {
            lines << tr("distance to the goal: %1").arg(millimetres(*m.distance));
            status << tr("goal %1").arg(millimetres(*m.distance));
        }
        if (m.crossTrack) {
            lines << tr("cross-track error: %1").arg(millimetres(*m.crossTrack));
            status << tr("cross-track %1").arg(millimetres(*m.crossTrack));
        }
        m_distance->setText(lines.join("<br>"));
    }
    // The torque the model applied (clipped), each case-frame component against the limit.
    const Vec3 tau = shown.contact.motorTorque;
    const double limit = torqueLimit(p);
    const bool clips = std::isfinite(limit) && tau.cwiseAbs().maxCoeff() >= limit * (1 - 1e-12);
    const QString components = tr("(%1, %2, %3) N m").arg(number(tau.x(), 4), number(tau.y(), 4), number(tau.z(), 4));
    m_torque->setText(std::isfinite(limit)
                          ? tr("motor torque %1, limit &plusmn;%2 N m%3")
                                .arg(components, number(limit, 3),
                                     clips ? tr(": <b style='color:#c00'>CLIPS</b>") : QString())
                          : tr("motor torque %1, no limit").arg(components));
    if (clips) status << tr("<b style='color:#c00'>torque clips</b>");
    const Vec3 truth = innerOffsetMoment(p);
    m_offset->setText(s.offsetEstimate
                          ? tr("offset m<sub>2</sub>R<sub>2</sub> + m<sub>3</sub>R<sub>3</sub>: estimate %1, true %2")
                                .arg(gramMetres(*s.offsetEstimate), gramMetres(truth))
                          : tr("offset m<sub>2</sub>R<sub>2</sub> + m<sub>3</sub>R<sub>3</sub>: true %1 (this controller keeps no estimate)")
                                .arg(gramMetres(truth)));
    m_status = m_drawing.shown || clips ? status.join(", ") : QString();
}

}  // namespace gyro::ui
