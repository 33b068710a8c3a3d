#include "actions.h"

#include <QAction>
#include <QCoreApplication>
#include <QMenu>
#include <QMenuBar>
#include <stdexcept>
#include <string>

namespace gyro::ui {

namespace {

constexpr const char* kContext = "gyro::ui::Actions";

QList<QKeySequence> keys(QKeySequence::StandardKey standard) { return QKeySequence::keyBindings(standard); }
QList<QKeySequence> keys(QKeyCombination key) { return {QKeySequence(key)}; }

// Ctrl+Shift+Z and the platform's Redo keys, each once: a key given twice is ambiguous to Qt
// and then does nothing.
QList<QKeySequence> redoKeys() {
    QList<QKeySequence> redo = QKeySequence::keyBindings(QKeySequence::Redo);
    const QKeySequence ctrlShiftZ(Qt::CTRL | Qt::SHIFT | Qt::Key_Z);
    if (!redo.contains(ctrlShiftZ)) redo.prepend(ctrlShiftZ);
    return redo;
}

std::vector<ActionSpec> makeTable() {
    using M = ActionMenu;
    return {
        {.id = "open-session",
         .menu = M::File,
         .text = QT_TRANSLATE_NOOP("gyro::ui::Actions", "Open Session..."),
         .help =
             QT_TRANSLATE_NOOP("gyro::ui::Actions", "open a session (the run's start and every change, replayable)"),
         .keys = keys(QKeySequence::Open)},
        {.id = "save-session",
         .menu = M::File,
         .text = QT_TRANSLATE_NOOP("gyro::ui::Actions", "Save Session..."),
         .help = QT_TRANSLATE_NOOP("gyro::ui::Actions", "save the session: the run so far, replayable"),
         .keys = keys(QKeySequence::Save)},
        {.id = "export-whole-run",
         .menu = M::File,
         .text = QT_TRANSLATE_NOOP("gyro::ui::Actions", "Export Data: Whole Run..."),
         .help = QT_TRANSLATE_NOOP("gyro::ui::Actions", "export the whole run as CSV with a JSON sidecar"),
         .keys = keys(Qt::CTRL | Qt::Key_E),
         .separatorBefore = true},
        {.id = "export-plotted-window",
         .menu = M::File,
         .text = QT_TRANSLATE_NOOP("gyro::ui::Actions", "Export Data: Plotted Window..."),
         .help = QT_TRANSLATE_NOOP("gyro::ui::Actions", "export the plotted window as CSV with a JSON sidecar"),
         .keys = keys(Qt::CTRL | Qt::SHIFT | Qt::Key_E)},
        {.id = "load-parameter-set",
         .menu = M::File,
         .text = QT_TRANSLATE_NOOP("gyro::ui::Actions", "Load Parameter Set..."),
         .separatorBefore = true},
        {.id = "save-parameter-set",
         .menu = M::File,
         .text = QT_TRANSLATE_NOOP("gyro::ui::Actions", "Save Parameter Set...")},
        {.id = "save-window-picture",
         .menu = M::File,
         .text = QT_TRANSLATE_NOOP("gyro::ui::Actions", "Save Window Picture..."),
         .separatorBefore = true},
        {.id = "save-3d-picture",
         .menu = M::File,
         .text = QT_TRANSLATE_NOOP("gyro::ui::Actions", "Save 3D View Picture...")},
        {.id = "quit",
         .menu = M::File,
         .text = QT_TRANSLATE_NOOP("gyro::ui::Actions", "Quit"),
         .keys = keys(QKeySequence::Quit),
         .separatorBefore = true},

        {.id = "undo",
         .menu = M::Edit,
         .text = QT_TRANSLATE_NOOP("gyro::ui::Actions", "Undo"),
         .help = QT_TRANSLATE_NOOP("gyro::ui::Actions", "undo a parameter change"),
         .keys = keys(QKeySequence::Undo)},
        {.id = "redo",
         .menu = M::Edit,
         .text = QT_TRANSLATE_NOOP("gyro::ui::Actions", "Redo"),
         .help = QT_TRANSLATE_NOOP("gyro::ui::Actions", "redo a parameter change"),
         .keys = redoKeys()},

        {.id = "play-pause",
         .menu = M::Simulation,
         .text = QT_TRANSLATE_NOOP("gyro::ui::Actions", "Play / pause"),
         .help = QT_TRANSLATE_NOOP(
             "gyro::ui::Actions",
             "play / pause (from a scrubbed instant: on from the live end); at the run's end the run stays paused"),
         .keys = keys(Qt::Key_Space)},
        {.id = "continue-past-end",
         .menu = M::Simulation,
         .text = QT_TRANSLATE_NOOP("gyro::ui::Actions", "Continue Past the End"),
         .help = QT_TRANSLATE_NOOP("gyro::ui::Actions", "the run goes on past its end (Play and Space stop there)"),
         .keys = keys(Qt::CTRL | Qt::Key_Space)},
        {.id = "step",
         .menu = M::Simulation,
         .text = QT_TRANSLATE_NOOP("gyro::ui::Actions", "Step one sample"),
         .help = QT_TRANSLATE_NOOP("gyro::ui::Actions",
                                   "one sample step (hold to repeat); while scrubbing, one kept sample on"),
         .keys = keys(Qt::Key_Period),
         .autoRepeat = true},
        {.id = "reset",
         .menu = M::Simulation,
         .text = QT_TRANSLATE_NOOP("gyro::ui::Actions", "Reset to the preset's start"),
         .help = QT_TRANSLATE_NOOP("gyro::ui::Actions", "reset to the preset's start"),
         .keys = keys(Qt::Key_R)},
        {.id = "kick",
         .menu = M::Simulation,
         .text = QT_TRANSLATE_NOOP("gyro::ui::Actions", "Kick (impulse now)"),
         .help = QT_TRANSLATE_NOOP("gyro::ui::Actions", "kick: the impulse now"),
         .keys = keys(Qt::Key_K)},
        {.id = "back-one-sample",
         .menu = M::Simulation,
         .text = QT_TRANSLATE_NOOP("gyro::ui::Actions", "Back One Sample"),
         .help =
             QT_TRANSLATE_NOOP("gyro::ui::Actions",
                               "one kept sample back (hold to repeat): the run pauses and the view shows that instant"),
         .keys = keys(Qt::Key_Comma),
         .autoRepeat = true,
         .separatorBefore = true},
        // One sequence each: X reports Shift+, as '<' with Shift, and Qt matches that to Shift+, (a
        // second sequence for '<' would make the key ambiguous, and it would do nothing).
        {.id = "back-one-second",
         .menu = M::Simulation,
         .text = QT_TRANSLATE_NOOP("gyro::ui::Actions", "Back One Second"),
         .help = QT_TRANSLATE_NOOP("gyro::ui::Actions", "one second back through the kept history"),
         .keys = keys(Qt::SHIFT | Qt::Key_Comma),
         .autoRepeat = true},
        {.id = "forward-one-second",
         .menu = M::Simulation,
         .text = QT_TRANSLATE_NOOP("gyro::ui::Actions", "Forward One Second"),
         .help = QT_TRANSLATE_NOOP("gyro::ui::Actions", "one second on through the kept history"),
         .keys = keys(Qt::SHIFT | Qt::Key_Period),
         .autoRepeat = true},
        {.id = "continue-from-here",
         .menu = M::Simulation,
         .text = QT_TRANSLATE_NOOP("gyro::ui::Actions", "Continue from Here"),
         .help = QT_TRANSLATE_NOOP(
             "gyro::ui::Actions",
             "branch the run at the scrubbed instant (the rest stays as the pinned reference); a change made "
             "while scrubbing applies there"),
         .keys = keys(Qt::CTRL | Qt::Key_B)},
        {.id = "live-end",
         .menu = M::Simulation,
         .text = QT_TRANSLATE_NOOP("gyro::ui::Actions", "Back to the Live End")},
        {.id = "clear-goal",
         .menu = M::Simulation,
         .text = QT_TRANSLATE_NOOP("gyro::ui::Actions", "Clear Goal"),
         .help = QT_TRANSLATE_NOOP("gyro::ui::Actions",
                                   "clear the goal and the waypoints: back to the start's controller (undoable)"),
         .keys = keys(Qt::CTRL | Qt::Key_G),
         .separatorBefore = true},

        {.id = "load-script",
         .menu = M::Controller,
         .text = QT_TRANSLATE_NOOP("gyro::ui::Actions", "Load Script..."),
         .help = QT_TRANSLATE_NOOP("gyro::ui::Actions",
                                   "drive the motor by a Python controller script (RATE and control(t, obs)); the run starts again")},
        {.id = "compare-baseline",
         .menu = M::Controller,
         .text = QT_TRANSLATE_NOOP("gyro::ui::Actions", "Compare with the Paper's Controller"),
         .help = QT_TRANSLATE_NOOP("gyro::ui::Actions",
                                   "with the goal controller driving to a point: the same run (its start and every change) "
                                   "with the paper's controller 2 inside a position loop, pinned as the reference"),
         .separatorBefore = true},

        {.id = "reset-view",
         .menu = M::View,
         .text = QT_TRANSLATE_NOOP("gyro::ui::Actions", "Reset View"),
         .help = QT_TRANSLATE_NOOP(
             "gyro::ui::Actions",
             "reset the view: the default camera on the sphere; View > Camera has top, side and close-up views"),
         .keys = keys(Qt::Key_Home)},
        {.id = "new-user-plot",
         .menu = M::View,
         .text =
             QT_TRANSLATE_NOOP("gyro::ui::Actions", "New user plot (any column against any other, or its spectrum)")},
        {.id = "camera-follow",
         .menu = M::Camera,
         .text = QT_TRANSLATE_NOOP("gyro::ui::Actions", "Follow the sphere (the default view)")},
        {.id = "camera-top", .menu = M::Camera, .text = QT_TRANSLATE_NOOP("gyro::ui::Actions", "Top: straight down")},
        {.id = "camera-side",
         .menu = M::Camera,
         .text = QT_TRANSLATE_NOOP("gyro::ui::Actions", "Side: level with the floor")},
        {.id = "camera-close-up",
         .menu = M::Camera,
         .text = QT_TRANSLATE_NOOP("gyro::ui::Actions", "Close-up on the gyro")},
        {.id = "follow",
         .menu = M::View,
         .text = QT_TRANSLATE_NOOP("gyro::ui::Actions", "Camera follows the sphere"),
         .checkable = true},
        {.id = "show-shell-rate",
         .menu = M::View,
         .text = QT_TRANSLATE_NOOP("gyro::ui::Actions", "Arrow: shell angular velocity"),
         .checkable = true},
        {.id = "show-momentum",
         .menu = M::View,
         .text = QT_TRANSLATE_NOOP("gyro::ui::Actions", "Arrow: angular momentum H"),
         .checkable = true},
        {.id = "clear-trail", .menu = M::View, .text = QT_TRANSLATE_NOOP("gyro::ui::Actions", "Clear the trail")},
        {.id = "pin-reference",
         .menu = M::View,
         .text = QT_TRANSLATE_NOOP("gyro::ui::Actions", "Pin This Run as Reference"),
         .help = QT_TRANSLATE_NOOP("gyro::ui::Actions", "pin this run as a reference (ghost curves, violet path)"),
         .keys = keys(Qt::CTRL | Qt::Key_P),
         .separatorBefore = true},
        {.id = "clear-reference",
         .menu = M::View,
         .text = QT_TRANSLATE_NOOP("gyro::ui::Actions", "Clear the Reference")},
        {.id = "events",
         .menu = M::View,
         .text = QT_TRANSLATE_NOOP("gyro::ui::Actions", "Events..."),
         .help = QT_TRANSLATE_NOOP(
             "gyro::ui::Actions",
             "the run's kicks, stick/slip switches, t_d, changes and branches; a click shows that instant"),
         .separatorBefore = true},

        {.id = "help",
         .menu = M::Help,
         .text = QT_TRANSLATE_NOOP("gyro::ui::Actions", "Help"),
         .help = QT_TRANSLATE_NOOP("gyro::ui::Actions", "this help"),
         .keys = keys(Qt::Key_F1)},
        {.id = "about", .menu = M::Help, .text = QT_TRANSLATE_NOOP("gyro::ui::Actions", "About gyrosphere")},

        {.id = "manual-drive",
         .menu = M::Gesture,
         .text = QT_TRANSLATE_NOOP("gyro::ui::Actions", "arrows / WASD"),
         .help = QT_TRANSLATE_NOOP("gyro::ui::Actions", "manual drive (choose it under Drive)")},
        {.id = "plot-menu",
         .menu = M::Gesture,
         .text = QT_TRANSLATE_NOOP("gyro::ui::Actions", "right click on a plot"),
         .help = QT_TRANSLATE_NOOP("gyro::ui::Actions", "save it as PNG or SVG, or its data as CSV")},
        {.id = "set-goal",
         .menu = M::Gesture,
         .text = QT_TRANSLATE_NOOP("gyro::ui::Actions", "Ctrl+click on the floor"),
         .help = QT_TRANSLATE_NOOP("gyro::ui::Actions",
                                   "3D view or top view: the goal (the goal controller takes over); with Shift, one waypoint more")},
        {.id = "drag-waypoint",
         .menu = M::Gesture,
         .text = QT_TRANSLATE_NOOP("gyro::ui::Actions", "left drag on a waypoint"),
         .help = QT_TRANSLATE_NOOP("gyro::ui::Actions", "3D view or top view: move the waypoint")},
        {.id = "orbit",
         .menu = M::Gesture,
         .text = QT_TRANSLATE_NOOP("gyro::ui::Actions", "left drag"),
         .help = QT_TRANSLATE_NOOP("gyro::ui::Actions", "3D view: orbit about the sphere (never below the floor)")},
        {.id = "pan",
         .menu = M::Gesture,
         .text = QT_TRANSLATE_NOOP("gyro::ui::Actions", "right or middle drag"),
         .help = QT_TRANSLATE_NOOP("gyro::ui::Actions", "3D view: pan over the floor")},
        {.id = "zoom",
         .menu = M::Gesture,
         .text = QT_TRANSLATE_NOOP("gyro::ui::Actions", "wheel"),
         .help = QT_TRANSLATE_NOOP("gyro::ui::Actions", "3D view: zoom, from a close-up to a few metres away")},
    };
}

QString keysText(const QList<QKeySequence>& keys) {
    QStringList shown;
    for (const QKeySequence& k : keys) shown << k.toString(QKeySequence::NativeText);
    return shown.join(" / ");
}

QString plain(const QString& text) { return QString(text).remove('&'); }

// An action's help: its own words where it has them (whatsThis, or a tooltip that says more than
// its text), else its text.
QString helpOf(const QAction* a) {
    if (!a->whatsThis().isEmpty()) return a->whatsThis();
    const QString tip = a->toolTip();
    return tip.isEmpty() || tip == plain(a->text()) ? plain(a->text()) : tip;
}

void addRows(const QMenu* menu, const QString& path, QString& rows) {
    for (const QAction* a : menu->actions()) {
        if (a->isSeparator()) continue;
        if (const QMenu* sub = a->menu()) {
            addRows(sub, path + " > " + plain(sub->title()), rows);
            continue;
        }
        if (a->shortcuts().isEmpty() && a->whatsThis().isEmpty()) continue;
        const QString key = a->shortcuts().isEmpty() ? path + " > " + plain(a->text()) : keysText(a->shortcuts());
        rows += QString("<tr><td>%1</td><td>%2</td></tr>").arg(key.toHtmlEscaped(), helpOf(a).toHtmlEscaped());
    }
}

}  // namespace

const std::vector<ActionSpec>& windowActions() {
    static const std::vector<ActionSpec> table = makeTable();
    return table;
}

const ActionSpec& windowAction(std::string_view id) {
    for (const ActionSpec& spec : windowActions())
        if (id == spec.id) return spec;
    throw std::out_of_range("no window action named " + std::string(id));
}

QString actionText(const ActionSpec& spec) { return QCoreApplication::translate(kContext, spec.text); }

QString actionHelp(const ActionSpec& spec) {
    return spec.help ? QCoreApplication::translate(kContext, spec.help) : QString();
}

void applyActionSpec(const ActionSpec& spec, QAction* action, bool keepText) {
    action->setObjectName(QString::fromLatin1(spec.id));
    if (!keepText) action->setText(actionText(spec));
    if (!spec.keys.isEmpty()) action->setShortcuts(spec.keys);
    action->setAutoRepeat(spec.autoRepeat);
    action->setCheckable(spec.checkable);
    action->setWhatsThis(actionHelp(spec));
}

QString buttonToolTip(const ActionSpec& spec) {
    const QString text = plain(actionText(spec));
    return spec.keys.isEmpty() ? text : QString("%1 (%2)").arg(text, keysText(spec.keys));
}

QString keysTableHtml(const QMenuBar* menus, const QList<QAction*>& extra) {
    QString rows;
    for (const QAction* a : menus->actions())
        if (const QMenu* menu = a->menu()) addRows(menu, plain(menu->title()), rows);
    for (const QAction* a : extra)
        if (!a->shortcuts().isEmpty())
            rows += QString("<tr><td>%1</td><td>%2</td></tr>")
                        .arg(keysText(a->shortcuts()).toHtmlEscaped(), helpOf(a).toHtmlEscaped());
    for (const ActionSpec& spec : windowActions())
        if (spec.menu == ActionMenu::Gesture)
            rows += QString("<tr><td>%1</td><td>%2</td></tr>")
                        .arg(actionText(spec).toHtmlEscaped(), actionHelp(spec).toHtmlEscaped());
    return "<table>" + rows + "</table>";
}

}  // namespace gyro::ui
