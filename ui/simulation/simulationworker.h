// The simulation thread: owns the model, paces it against wall time, and hands the GUI
// immutable snapshots through a guarded mailbox. The GUI never touches the integrator's state;
// it sends commands, which run on the simulation thread between steps.
#pragma once

#include "core/files/presets.h"
#include "core/physics/session.h"
#include "core/physics/simulation.h"
#include "core/control/script.h"

#include <QElapsedTimer>
#include <QMutex>
#include <QObject>
#include <QString>
#include <QThread>

#include <atomic>
#include <cmath>
#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <vector>

class QTimer;

namespace gyro::ui {

// What the GUI draws for one frame. Copied out of the mailbox whole.
struct Snapshot {
    int generation = 0;                // bumps on every reset: views clear their history
    double t = 0;                      // s, the simulated time shown
    Sample sample;                     // dense-output state at t
    std::vector<Sample> newSamples;    // every sample since the previous snapshot, in order
    std::vector<Event> newEvents;      // events since the previous snapshot
    Parameters parameters;             // the set in force
    Parameters resetParameters;        // the set a reset starts from (at-reset rows included)
    IntegratorSettings integrator;
    std::string presetName;
    bool running = false;
    double targetSpeed = 1;            // 0: as fast as possible
    double actualSpeed = 0;            // simulated seconds per wall second, last ~1 s
    double stepsPerSecond = 0, evaluationsPerSecond = 0;  // per wall second
    RunStatus status = RunStatus::Running;
    QString message;                   // why the run stopped or a command was refused
    double hDriftRelative = 0;         // |H - H(0)| / |H(0)|, max so far
    double sampleInterval = 0.01;
    long editsApplied = 0;             // GUI edits taken so far (see SimulationWorker::applyEdit)
    int origin = 0;                    // bumps when another preset, parameter set or session starts (not on reset)
    double runLength = INFINITY;       // s: the run pauses here once (the preset's, set's or session's duration)
    QString endNote;                   // while paused at runLength: "end of Case 2 (10 s)"
    int branches = 0;                  // bumps on every branch (see SimulationWorker::branchAt)
    double branchTime = 0;             // s: the latest branch's instant; views drop what came after it
    QString scriptFile;                // the controller script driving the motor; "" for none
    // kg m, case frame: the running controller's estimate of the offset mass moment m2 R2 + m3 R3
    // (the goal controller's); none for a controller that keeps none.
    std::optional<Vec3> offsetEstimate;
};

// Makes the maker of a controller script's controller (the program's embedded interpreter);
// throws ControllerScriptError when the script does not load, IoError when the interpreter's
// library cannot be loaded. Empty: this window runs no script.
using ScriptController = Simulation::ControllerMaker (*)(const control::ControllerScript& script);

class SimulationWorker : public QObject {
    Q_OBJECT

public:
    SimulationWorker(const Parameters& params, const std::string& presetName, const SimulationSettings& settings);
    ~SimulationWorker() override;

    // GUI side: the newest snapshot, with every sample since the last take merged in.
    bool takeSnapshot(Snapshot& out);

    // Thread-safe reads of the simulation's own state (for tests and the session log).
    Parameters currentParameters() const;
    double currentTime() const;
    bool isRunning() const;
    std::vector<Event> eventLog() const;
    // The session of the run since the last reset: its start, every change so far and the
    // simulated time shown (the duration), ready to save or replay.
    Session sessionRecord() const;
    // Changes of an opened session still to come.
    std::size_t scheduledChanges() const;

    static constexpr double kFrameSeconds = 1.0 / 60.0;
    static constexpr double kPhysicsShare = 0.7;   // of a frame, at most
    // Lag after which the clocks re-anchor: the run's behind its wall-clock time, or the window
    // took no snapshot for that long (then the run waits for it, as a stalled thread would).
    static constexpr double kResyncSeconds = 0.1;

public slots:
    void start();  // on the simulation thread: starts pacing
    void stop();
    void play();
    void pause();
    void togglePlay();  // paused at the run's end: stays there (play() goes on past it)
    void stepOnce();  // one sample interval
    void reset();
    void setPreset(const QString& name);
    void setParameters(const gyro::Parameters& p);
    // A GUI edit: like setParameters, and counted, so that the window shows the simulation's
    // parameters again only once every edit it sent has been taken (no slider jumps back).
    void applyEdit(const gyro::Parameters& p);
    void setSpeed(double factor);  // 0: as fast as possible
    void setIntegrator(const gyro::IntegratorSettings& s);
    void kick();                          // controller 1's impulse, starting now
    void setManualDrive(double wx, double wy);  // desired shell rate, inertial rad/s
    void runUntil(double t);              // plays, then pauses exactly at simulated time t
    // Lockstep (a video recording): the wall clock no longer advances the run, only stepTo
    // does; Play and Pause still say whether the recorder may go on (Snapshot::running).
    void setLockstep(bool on);
    // Lockstep: advances to exactly simulated time t (not back) and publishes that state.
    void stepTo(double t);
    // Starts the session's run (paused): its preset, start set and integrator; its timeline is
    // applied as the run passes each change's time, again after every reset.
    // title names the run in the end note ("Case 2"); empty: "the session". A session of
    // duration 0 has no end of its own.
    // A session with a script needs its controller's maker (the window asked the user first).
    void openSession(const gyro::Session& session, const QString& title = {},
                     const gyro::Simulation::ControllerMaker& scriptController = {});
    // From now on the script drives the motor (its controller made by make), or, with none, the
    // parameters' controller again; the run starts again from t = 0, paused, and the session
    // records the script. A preset or a session without a script drops it.
    void useScript(const std::optional<gyro::control::ControllerScript>& script,
                   const gyro::Simulation::ControllerMaker& make);
    // Continue from here: the run goes on from x, the window's kept sample at the sample instant
    // t, and what came after t is dropped (its session's changes too; the branch is recorded).
    // Paused there: a change made now applies at t. Refused (the message says why) when a reset
    // or another run came since the window took the sample (generation).
    void branchAt(int generation, double t, const gyro::State& x);
    // Where the run pauses once (again after every reset), and what the note calls it.
    void setRunLength(double seconds, const QString& title);

signals:
    void parameterRejected(const QString& reason);
    // A call of the controller script raised or took too long (at simulated time t; NaN: while
    // it loaded): the run is stopped until a reset. text: the message with Python's traceback.
    void scriptFailed(const QString& file, double t, const QString& text);

private:
    void tick();
    void advanceDisplayTo(double t);
    void advanceUnguarded(double t);  // m_stateMutex held
    void publish();
    void rebuild();
    // Applies p's live rows now, logged in the session as a change of the given kind.
    void change(const Parameters& p, ChangeKind kind);
    void applyScheduled(const SessionChange& c);
    void anchorClocks();
    // Runs f, which may call the controller script; a failure of the script stops the run.
    template <class F>
    void guarded(F f);
    void scriptFailure(const control::ControllerScriptError& e);

    mutable QMutex m_stateMutex;  // guards m_sim for the thread-safe reads
    std::unique_ptr<Simulation> m_sim;
    Parameters m_resetParams;
    std::string m_presetName;
    SimulationSettings m_settings;
    QTimer* m_timer = nullptr;
    QElapsedTimer m_wall;
    std::atomic<std::int64_t> m_lastTaken{-1};  // ns, steady clock: the window's last takeSnapshot; -1: none yet
    double m_wallAnchor = 0, m_simAnchor = 0;
    double m_displayTime = 0;
    double m_stopAt = INFINITY;
    double m_runLength = INFINITY;  // s, see Snapshot::runLength
    QString m_runTitle;
    bool m_endReached = false;      // passed m_runLength since the last reset: Play goes on
    bool m_pausedAtEnd = false;     // paused there, showing the end note
    int m_origin = 0;
    std::atomic<bool> m_running{false};
    bool m_lockstep = false;
    double m_speed = 1;
    int m_generation = 0;
    int m_branches = 0;
    double m_branchTime = 0;
    long m_editsApplied = 0;
    std::vector<Sample> m_pendingSamples;
    std::size_t m_eventsPublished = 0;
    std::deque<std::pair<double, double>> m_rateWindow;  // (wall, sim) over the last second
    std::deque<std::pair<double, long>> m_stepWindow, m_evalWindow;
    double m_h0 = 0, m_hDrift = 0;
    Vec3 m_H0 = Vec3::Zero();
    QString m_message;
    Session m_session;                     // the run since the last reset (guarded by m_stateMutex)
    std::vector<SessionChange> m_opened;   // the timeline of an opened session, replayed after each reset
    std::deque<SessionChange> m_schedule;  // its changes still to come
    std::optional<control::ControllerScript> m_script;  // the script driving the motor, if any
    Simulation::ControllerMaker m_scriptController;       // its controller's maker
    bool m_scriptStopped = false;          // the script failed: the run goes on only after a reset

    QMutex m_mailboxMutex;
    Snapshot m_mailbox;
    bool m_mailboxFresh = false;
};

// Owns the thread and the worker; stops both cleanly on destruction.
class SimulationThread {
public:
    SimulationThread(const Parameters& params, const std::string& presetName, const SimulationSettings& settings);
    ~SimulationThread();
    SimulationWorker* worker() const { return m_worker; }
    // Runs f on the simulation thread, between steps.
    template <class F>
    void post(F&& f) {
        QMetaObject::invokeMethod(m_worker, std::forward<F>(f), Qt::QueuedConnection);
    }

private:
    QThread m_thread;
    SimulationWorker* m_worker;
};

}  // namespace gyro::ui

Q_DECLARE_METATYPE(gyro::Parameters)
Q_DECLARE_METATYPE(gyro::IntegratorSettings)
Q_DECLARE_METATYPE(gyro::Session)
