// The colours of the 3D view's arrows and traces, and the small key under the view that says
// what each one is. The scene and the key read the same colours, so they cannot disagree.
#pragma once

#include <QColor>
#include <QLabel>

namespace gyro::ui {

struct SceneColours {
    QColor gyroAxis;   // the gyro's spin axis a3 of the rotor frame
    QColor shellRate;  // omega_10, the shell's angular velocity
    QColor momentum;   // H, the angular momentum about the contact point
    QColor trail;      // the path of the contact point
    QColor reference;  // a pinned run's path
    QColor slip;       // the ring at the contact while it slips
    QColor goal;       // the goal controller's goal, its path and waypoints
};
const SceneColours& sceneColours();

// One line of coloured marks and words for what the view shows now.
class SceneKey final : public QLabel {
    Q_OBJECT

public:
    explicit SceneKey(QWidget* parent = nullptr);
    void showItems(bool shellRate, bool momentum, bool reference, bool goal = false);
};

}  // namespace gyro::ui
