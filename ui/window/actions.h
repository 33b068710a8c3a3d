// The main window's actions, declared once: each menu item with its keys and the words the help
// page (F1) gives it, and the mouse and key gestures that are not menu items. The menus, the run
// buttons (which trigger these actions) and their tooltips, and the help page's table of keys are
// made from this table; the help also lists the keys of every other action in the menus (those of
// presentation mode), so that every language's help lists every key.
#pragma once

#include <QKeySequence>
#include <QList>
#include <QString>

#include <string_view>
#include <vector>

class QAction;
class QMenuBar;
class QObject;

namespace gyro::ui {

enum class ActionMenu { File, Edit, Simulation, Controller, View, Camera, Help, Gesture };

struct ActionSpec {
    const char* id;    // the QAction's objectName
    ActionMenu menu;   // Gesture: not a menu item, listed on the help page only
    const char* text;  // the menu's words; a gesture's: how it is made ("left drag")
    const char* help = nullptr;  // what the help page says it does; nullptr: not on the help page
    QList<QKeySequence> keys = {};
    bool autoRepeat = false;
    bool checkable = false;
    bool separatorBefore = false;
};

// Every action of the window in menu order.
const std::vector<ActionSpec>& windowActions();
const ActionSpec& windowAction(std::string_view id);  // throws std::out_of_range for an unknown id

QString actionText(const ActionSpec& spec);  // translated
QString actionHelp(const ActionSpec& spec);  // translated; empty where the page leaves it out
// Gives `action` the spec's name, text (unless keepText), keys, auto-repeat and help.
void applyActionSpec(const ActionSpec& spec, QAction* action, bool keepText = false);
// "Reset to the preset's start (R)": a button's tooltip for the action it triggers.
QString buttonToolTip(const ActionSpec& spec);

// The help page's table of keys: every action in the menus (in menu order) and among `extra`
// (the window's own actions, such as Escape) that has keys or help, then the gestures.
QString keysTableHtml(const QMenuBar* menus, const QList<QAction*>& extra);

}  // namespace gyro::ui
