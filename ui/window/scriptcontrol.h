// Controller scripts in the window: Controller > Load Script..., the question asked before a
// session's script runs (the script is shown), and the report of a script that failed (its
// traceback in a dialog of its own, which leaves the window usable, and in the status line).
#pragma once

#include "core/control/script.h"
#include "core/physics/session.h"
#include "ui/simulation/simulationworker.h"

#include <QObject>
#include <QString>

#include <optional>

class QLabel;
class QMessageBox;

namespace gyro::ui {

class MainWindow;

class ScriptControl final : public QObject {
    Q_OBJECT

public:
    // maker: the program's interpreter; null in a window that runs no script (tests may give one).
    ScriptControl(MainWindow* window, ScriptController maker);

    // Asks for a .py file and runs it: the run starts again from t = 0 with the script driving the motor.
    void loadFromFile();
    // Drives the motor by the script (the user chose it); false with the reason in error when it does not load.
    bool drive(const control::ControllerScript& script, QString* error);
    // The maker of a session's script's controller once the user agreed to run it (the script is
    // shown); empty when the session has none. False when the user declined or it does not load
    // (error says why; empty when declined).
    bool agreeToRun(const Session& session, const QString& from, Simulation::ControllerMaker& maker, QString* error);
    // The maker of a script's controller without asking (a replay of the window's own run).
    Simulation::ControllerMaker makerFor(const control::ControllerScript& script, QString* error) const;

    // What the window was started with, once it is up: a session whose script runs once the user,
    // shown it, agrees; or a script (--controller-script) that drives the motor.
    void openSessionOnceAgreed(const Session& session);
    void driveOnceShown(const control::ControllerScript& script);
    // The controls panel's line that names the script driving the motor (hidden when none does).
    QLabel* label() const { return m_label; }
    void showFrame(const Snapshot& s);

    // The dialog of the last failure, while it is open (for tests).
    QMessageBox* failureDialog() const { return m_failure; }

private:
    void showFailure(const QString& file, double t, const QString& text);

    MainWindow* m_window;
    ScriptController m_maker;
    QMessageBox* m_failure = nullptr;
    QLabel* m_label;
};

}  // namespace gyro::ui
