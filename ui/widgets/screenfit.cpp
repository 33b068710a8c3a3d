#include "screenfit.h"

#include <QScreen>
#include <QWidget>

#include <algorithm>

namespace gyro::ui {

void fitOnScreen(QWidget* window) {
    const QScreen* shownOn = window->screen();
    if (shownOn == nullptr || window->isMaximized() || window->isFullScreen()) return;
    const QRect available = shownOn->availableGeometry(), frame = window->frameGeometry();
    if (available.contains(frame)) return;
    const QSize margins = frame.size() - window->size();
    const QSize inside = window->size().boundedTo(available.size() - margins);
    window->resize(inside);
    const QSize outside = inside + margins;
    window->move(std::clamp(frame.x(), available.left(), available.right() + 1 - outside.width()),
                 std::clamp(frame.y(), available.top(), available.bottom() + 1 - outside.height()));  // a frame's position
}

}  // namespace gyro::ui
