// A top-level window with its frame onto its screen's available area.
#pragma once

class QWidget;

namespace gyro::ui {

// The size a window is given is its inside; a window manager adds its frame and places the frame
// where it likes. Once the frame is known (the window is shown), the window with its frame is
// brought onto the screen's available area, shrunk where it must be. Maximised and full-screen
// windows are left as they are.
void fitOnScreen(QWidget* window);

}  // namespace gyro::ui
