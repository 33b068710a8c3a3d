#include "scenekey.h"

namespace gyro::ui {

const SceneColours& sceneColours() {
    static const SceneColours colours{
        QColor(235, 120, 0),   // orange
        QColor(0, 160, 140),   // teal: apart from the shell's green great circle and the blue trail
        QColor(45, 45, 55),    // near black: apart from every other arrow and path
        QColor(20, 90, 200),   // blue
        QColor(165, 95, 200),  // violet: only the pinned path has it
        QColor(220, 20, 20),   // red
        QColor(205, 0, 130),   // magenta: apart from the red slip ring and the violet pinned path
    };
    return colours;
}

namespace {

QString mark(const QColor& colour, const QString& glyph) {
    return QString("<span style='color:%1; font-weight:bold'>%2</span>").arg(colour.name(), glyph);
}

// An entry of the key kept on one line: a narrow view (or presentation's large text) breaks the
// key between its entries, never inside one.
QString unbroken(QString words) { return words.replace(QChar(' '), QStringLiteral("&nbsp;")); }

}  // namespace

SceneKey::SceneKey(QWidget* parent) : QLabel(parent) {
    setObjectName("scene-key");
    setWordWrap(true);
    setTextFormat(Qt::RichText);
    // Its longest entry does not set the 3D view's narrowest width (the window fits 1024 px).
    setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
    setStyleSheet("QLabel { background: #f4f5f7; color: #202020; padding: 2px 6px; }");
    showItems(false, false, false);
}

void SceneKey::showItems(bool shellRate, bool momentum, bool reference, bool goal) {
    const SceneColours& c = sceneColours();
    const QString arrow = QStringLiteral("\u2501\u25B6"), line = QStringLiteral("\u2501\u2501");
    QStringList items;
    items << mark(c.gyroAxis, arrow) + unbroken(tr(" gyro axis"));
    if (shellRate) items << mark(c.shellRate, arrow) + unbroken(tr(" shell's angular velocity \u03C9<sub>10</sub> (from its surface)"));
    if (momentum) items << mark(c.momentum, arrow) + unbroken(tr(" angular momentum H about the contact (beside the sphere)"));
    items << mark(c.trail, line) + unbroken(tr(" path of the contact"));
    if (reference) items << mark(c.reference, line) + unbroken(tr(" pinned run's path"));
    if (goal) items << mark(c.goal, QStringLiteral("\u2295")) + unbroken(tr(" goal and path (Ctrl+click on the floor)"));
    items << mark(c.slip, QStringLiteral("\u25EF")) + unbroken(tr(" the contact slips"));
    setText(items.join(QStringLiteral("&nbsp;&nbsp; ")));
}

}  // namespace gyro::ui
