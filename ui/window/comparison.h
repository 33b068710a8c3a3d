// "Compare with the paper's controller": the window's run again, its start and every change of
// its session's timeline, with the baseline (the paper's controller 2 inside the proportional
// position loop, core/control/baseline.h) wherever the goal controller drove, run off the GUI
// thread by the headless runner's replay and pinned as the reference ghost on every plot and as
// the violet path. A computation under way when the run is reset or another starts is dropped, and
// so is one when the window pins its own run or clears the reference (pin, clear).
#pragma once

#include "core/physics/session.h"

#include <QObject>
#include <QString>

#include <atomic>
#include <functional>
#include <memory>
#include <thread>
#include <vector>

namespace gyro::ui {

class PlotPanel;

class BaselineComparison final : public QObject {
    Q_OBJECT

public:
    struct Hooks {
        std::function<void()> pinned;                // the plots hold a new reference, or none: the 3D view and key follow
        std::function<void(const QString&)> say;     // a message on the status line
    };
    BaselineComparison(PlotPanel* plots, Hooks hooks, QObject* parent);
    ~BaselineComparison() override;

    // The comparison applies to a run whose goal controller drives to a point (the baseline goes
    // to a point and follows no path) and no script drives the motor.
    static bool applies(const Parameters& inForce, bool scriptDrives);
    // The run's session with the baseline for the goal controller, in its start and every
    // change, over `duration` s.
    static Session baselineSession(Session run, double duration);
    // The reference's name in the legends.
    static QString referenceName();

    // Computes the baseline's run of `run` (a computation under way is dropped) and pins it when
    // done: over the run's length (60 s where it has none; s), or up to the time shown (s) where
    // that is later.
    void start(const Session& run, double runLength, double shownTime);
    // Drops the computation under way, if any: nothing is pinned from it.
    void cancel();
    // The window's own run as the reference instead (PlotPanel::pinReference; runName names it),
    // or none: either drops the computation under way.
    void pin(const QString& runName = QString());
    void clear();
    bool computing() const { return m_computing; }

private:
    struct Result;
    void finish(long request, std::shared_ptr<Result> result);
    void stopThread();

    PlotPanel* m_plots;
    Hooks m_hooks;
    std::thread m_thread;
    std::shared_ptr<std::atomic<bool>> m_stop;  // the thread's: set, it ends at its next sample
    long m_request = 0;                          // the computation whose result is awaited
    bool m_computing = false;
};

}  // namespace gyro::ui
