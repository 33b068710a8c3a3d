#include "simulationworker.h"

#include <QCoreApplication>
#include <QLocale>
#include <QMutexLocker>
#include <QTimer>

#include <algorithm>
#include <chrono>
#include <cmath>

namespace gyro::ui {

namespace {

// "Case 2" from "Case 2: velocity feedback, ideal robot", in the window's language ("Fall 2").
QString shortTitle(const std::string& title) {
    return QCoreApplication::translate("Presets", title.c_str()).section(':', 0, 0).trimmed();
}

// The monotonic clock, read by both threads (a QElapsedTimer is one thread's).
std::int64_t steadyNanoseconds() {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

SimulationWorker::SimulationWorker(const Parameters& params, const std::string& presetName,
                                   const SimulationSettings& settings)
    : m_resetParams(params), m_presetName(presetName), m_settings(settings) {
    if (const Preset* preset = findPreset(presetName)) {
        m_runLength = preset->duration;
        m_runTitle = shortTitle(preset->title);
    }
    rebuild();
}

SimulationWorker::~SimulationWorker() = default;

template <class F>
void SimulationWorker::guarded(F f) {
    if (m_scriptStopped) return;
    try {
        f();
    } catch (const control::ControllerScriptError& e) {
        scriptFailure(e);
    }
}

void SimulationWorker::scriptFailure(const control::ControllerScriptError& e) {
    // The simulation stays at the call that failed; nothing runs it on until a reset.
    m_scriptStopped = true;
    m_running = false;
    const QString text = QString::fromStdString(e.message).trimmed();
    const QString last = text.section('\n', -1).trimmed();
    const QString file = m_script ? QString::fromStdString(m_script->file) : QString();
    m_message = std::isnan(e.t) ? tr("the controller script %1 could not be loaded: %2").arg(file, last)
                                : tr("the controller script %1 stopped the run at t = %2 s: %3")
                                      .arg(file, QString::fromStdString(formatNumber(e.t)), last);
    emit scriptFailed(file, e.t, text);
}

void SimulationWorker::rebuild() {
    QMutexLocker lock(&m_stateMutex);
    m_sim = std::make_unique<Simulation>(m_resetParams, m_settings);
    m_scriptStopped = false;
    m_displayTime = 0;
    m_pendingSamples.clear();
    m_eventsPublished = 0;
    m_rateWindow.clear();
    m_stepWindow.clear();
    m_evalWindow.clear();
    m_H0 = diagnose(Model::initialState(m_resetParams), m_resetParams).angularMomentum;
    m_h0 = m_H0.norm();
    m_hDrift = 0;
    m_message = m_sim->status() == RunStatus::Running ? QString() : QString::fromStdString(m_sim->stopReason());
    m_session = Session{m_presetName, m_resetParams, m_settings, 0, {}, m_script};
    if (m_scriptController) guarded([&] { m_sim->useController(m_scriptController); });
    m_schedule.assign(m_opened.begin(), m_opened.end());
    m_endReached = false;
    m_pausedAtEnd = false;
    ++m_generation;
}

void SimulationWorker::anchorClocks() {
    m_wallAnchor = m_wall.isValid() ? m_wall.nsecsElapsed() * 1e-9 : 0.0;
    m_simAnchor = m_displayTime;
}

void SimulationWorker::start() {
    m_wall.start();
    anchorClocks();
    m_timer = new QTimer(this);
    m_timer->setTimerType(Qt::PreciseTimer);
    m_timer->setInterval(static_cast<int>(std::lround(kFrameSeconds * 1000)));
    connect(m_timer, &QTimer::timeout, this, &SimulationWorker::tick);
    m_timer->start();
    publish();
}

void SimulationWorker::stop() {
    if (m_timer != nullptr) m_timer->stop();
    m_running = false;
}

void SimulationWorker::play() {
    if (m_sim->status() != RunStatus::Running) return;
    if (m_scriptStopped) {
        emit parameterRejected(tr("the controller script stopped the run: Reset to run it again from the start"));
        return;
    }
    if (m_displayTime >= m_runLength) m_endReached = true;  // play() goes on past the end
    m_pausedAtEnd = false;
    m_running = true;
    anchorClocks();
    publish();
}

void SimulationWorker::pause() {
    m_running = false;
    publish();
}

void SimulationWorker::togglePlay() {
    // Paused at the run's end, a toggle (Space, pressed to pause just as the end came) leaves it
    // there: only play() goes on past the end.
    if (!m_running && m_pausedAtEnd) return publish();
    m_running ? pause() : play();
}

void SimulationWorker::stepOnce() {
    if (m_lockstep) return;  // the recorder owns the clock
    m_running = false;
    advanceDisplayTo(m_displayTime + m_settings.sampleInterval);
    publish();
}

void SimulationWorker::reset() {
    const bool pastEnd = m_endReached;  // a run continued past its end starts again paused
    rebuild();
    if (pastEnd) m_running = false;
    anchorClocks();
    publish();
}

void SimulationWorker::setPreset(const QString& name) {
    const Preset* preset = findPreset(name.toStdString());
    if (preset == nullptr) {
        emit parameterRejected("no preset named '" + name + "'");
        return;
    }
    m_resetParams = presetParameters(*preset);
    m_presetName = preset->name;
    m_opened.clear();
    m_script.reset();
    m_scriptController = {};
    m_runLength = preset->duration;
    m_runTitle = shortTitle(preset->title);
    ++m_origin;
    reset();
}

void SimulationWorker::openSession(const Session& session, const QString& title,
                                   const Simulation::ControllerMaker& scriptController) {
    if (session.script && !scriptController) {
        emit parameterRejected(tr("the session was not opened: its controller script %1 was not allowed to run")
                                   .arg(QString::fromStdString(session.script->file)));
        return;
    }
    m_running = false;
    m_script = scriptController ? session.script : std::nullopt;
    m_scriptController = m_script ? scriptController : Simulation::ControllerMaker{};
    m_resetParams = session.start;
    m_presetName = session.presetName;
    m_settings = session.settings;
    m_opened = session.timeline;
    m_runLength = session.duration > 0 ? session.duration : INFINITY;
    m_runTitle = title.isEmpty() ? tr("the session") : title;
    ++m_origin;
    reset();
}

void SimulationWorker::useScript(const std::optional<control::ControllerScript>& script,
                                 const Simulation::ControllerMaker& make) {
    m_running = false;
    m_script = make ? script : std::nullopt;
    m_scriptController = m_script ? make : Simulation::ControllerMaker{};
    m_opened.clear();
    ++m_origin;
    reset();
}

void SimulationWorker::branchAt(int generation, double t, const State& x) {
    if (generation != m_generation) {
        emit parameterRejected(tr("Continue from here was refused: the run was reset or replaced before it arrived"));
        return;
    }
    m_running = false;
    {
        QMutexLocker lock(&m_stateMutex);
        branchSession(m_session, t);
        // A change of an opened session still to come is dropped too; the steps so far did not
        // cross it either, so the replay lands on the earliest of them all.
        if (!m_schedule.empty())
            m_session.timeline.back().land = std::min(m_session.timeline.back().land, m_schedule.front().t);
        const SessionState state = sessionStateAfter(m_session, m_session.timeline.size());
        const auto& events = m_sim->events();
        const auto kept = static_cast<std::size_t>(
            std::count_if(events.begin(), events.end(), [t](const Event& e) { return e.t <= t; }));
        guarded([&] { m_sim->branchFrom(t, x, state.parameters, state.integrator); });
        m_eventsPublished = kept;  // the window has these; an event at t from the restart is new
        m_schedule.clear();        // an opened session's changes after t belong to the dropped run
        m_pendingSamples.clear();
        m_displayTime = t;
        m_message = m_sim->status() == RunStatus::Running ? QString() : QString::fromStdString(m_sim->stopReason());
        ++m_branches;
        m_branchTime = t;
    }
    m_endReached = t >= m_runLength;
    m_pausedAtEnd = false;
    anchorClocks();
    publish();
}

void SimulationWorker::setRunLength(double seconds, const QString& title) {
    m_runLength = seconds > 0 ? seconds : INFINITY;
    m_runTitle = title;
    m_endReached = m_displayTime >= m_runLength;
    m_pausedAtEnd = false;
    publish();
}

void SimulationWorker::change(const Parameters& p, ChangeKind kind) {
    try {
        validate(p);
    } catch (const InputError& e) {
        emit parameterRejected(QString::fromStdString(e.what()));
        return;
    }
    {
        QMutexLocker lock(&m_stateMutex);
        // A reset starts from the preset, set or session with the user's edits (their live rows
        // and every at-reset row); a kick or the drive keys are events of this run only.
        if (kind == ChangeKind::Parameters || kind == ChangeKind::Controller)
            for (const auto& spec : parameterTable())
                if (spec.applies != Applies::Live || !sameParameter(m_sim->parameters(), p, spec))
                    copyParameter(m_resetParams, p, spec);
        auto assignments = liveDifferences(m_sim->parameters(), p);
        const bool running = m_sim->status() == RunStatus::Running;
        guarded([&] {
            if (m_sim->setParameters(p) && !assignments.empty() && running)  // logged even if it stops the run
                m_session.timeline.push_back(SessionChange{m_sim->time(), kind, std::move(assignments), {}});
        });
    }
    if (m_sim->status() != RunStatus::Running) advanceDisplayTo(m_displayTime);  // says why it stopped
    publish();
}

void SimulationWorker::setParameters(const Parameters& p) { change(p, ChangeKind::Parameters); }

void SimulationWorker::applyEdit(const Parameters& p) {
    ++m_editsApplied;
    // A switch of the controller alone is logged as such; anything else as a parameter change.
    const auto d = liveDifferences(currentParameters(), p);
    change(p, d.size() == 1 && d.front().first == "controller" ? ChangeKind::Controller : ChangeKind::Parameters);
}

void SimulationWorker::applyScheduled(const SessionChange& c) {
    // Called with m_stateMutex held, at the change's time.
    try {
        applyChange(*m_sim, c);
        m_session.timeline.push_back(c);
        m_session.timeline.back().t = m_sim->time();
        // m_settings stays the start's: after a reset the schedule applies the change again.
    } catch (const InputError& e) {
        m_message = tr("a change of the opened session at t = %1 s was refused: %2").arg(c.t).arg(e.what());
    }
}

void SimulationWorker::setSpeed(double factor) {
    m_speed = factor;
    anchorClocks();
    m_rateWindow.clear();
}

void SimulationWorker::setIntegrator(const IntegratorSettings& s) {
    m_settings.integrator = s;
    {
        QMutexLocker lock(&m_stateMutex);
        guarded([&] { m_sim->setIntegratorSettings(s); });
        if (m_sim->status() == RunStatus::Running && !m_scriptStopped)
            m_session.timeline.push_back(SessionChange{m_sim->time(), ChangeKind::Integrator, {}, s});
    }
    publish();
}

void SimulationWorker::kick() {
    Parameters p = currentParameters();
    p.controller = ControllerKind::Impulse;
    p.impulse_start = currentTime();
    change(p, ChangeKind::Kick);
}

void SimulationWorker::setManualDrive(double wx, double wy) {
    Parameters p = currentParameters();
    p.controller = ControllerKind::Feedback;
    p.w_d = Vec3(wx, wy, 0);
    p.t_d = 1e6;  // hold the set-point: the driver steers
    change(p, ChangeKind::ManualDrive);
}

void SimulationWorker::runUntil(double t) {
    m_stopAt = t;
    m_endReached = true;  // an explicit target goes past the run's own end
    play();
}

void SimulationWorker::setLockstep(bool on) {
    m_lockstep = on;
    anchorClocks();
    m_rateWindow.clear();
    publish();
}

void SimulationWorker::stepTo(double t) {
    if (!m_lockstep) return;
    if (t > m_displayTime && m_sim->status() == RunStatus::Running) advanceDisplayTo(t);
    if (!m_endReached && m_displayTime >= m_runLength) {  // the run's end pauses a recording too
        m_running = false;
        m_endReached = m_pausedAtEnd = true;
    }
    publish();
}

void SimulationWorker::advanceDisplayTo(double t) {
    QMutexLocker lock(&m_stateMutex);
    if (m_scriptStopped) return;
    try {
        advanceUnguarded(t);
    } catch (const control::ControllerScriptError& e) {
        scriptFailure(e);
    }
}

void SimulationWorker::advanceUnguarded(double t) {
    const auto sink = [&](const Sample& s) {
        m_hDrift = std::max(m_hDrift, m_h0 > 0 ? (s.diagnostics.angularMomentum - m_H0).norm() / m_h0 : 0.0);
        m_pendingSamples.push_back(s);
    };
    // An opened session's changes: the steps land on each change's time (as on replay).
    while (!m_schedule.empty() && m_schedule.front().t <= t && m_sim->status() == RunStatus::Running) {
        if (m_sim->time() < m_schedule.front().t) m_sim->advanceLanding(m_schedule.front().t, sink);
        if (m_sim->status() == RunStatus::Running) applyScheduled(m_schedule.front());
        m_schedule.pop_front();
    }
    const RunStatus status = m_schedule.empty() ? m_sim->advanceTo(t, sink, false)
                                                : m_sim->advanceNoCrossing(t, m_schedule.front().t, sink);
    if (status == RunStatus::LiftOff || status == RunStatus::IntegratorFailure) {
        m_displayTime = m_sim->endTime();
        m_running = false;
        m_message = QString::fromStdString(m_sim->stopReason());
    } else {
        m_displayTime = t;
    }
}

void SimulationWorker::tick() {
    const double now = m_wall.nsecsElapsed() * 1e-9;
    if (m_running && !m_lockstep) {
        const double budget = kPhysicsShare * kFrameSeconds;
        double target;
        if (m_speed > 0) {
            target = m_simAnchor + (now - m_wallAnchor) * m_speed;
            // Behind by more than kResyncSeconds of wall time (this thread was held), or the window
            // has taken no frame for that long (its thread was held: what it shows next would jump
            // ahead): re-anchor, never race to catch up.
            const std::int64_t taken = m_lastTaken;  // an atomic read
            const bool windowHeld = taken >= 0 && (steadyNanoseconds() - taken) * 1e-9 > kResyncSeconds;
            if (windowHeld || (target - m_displayTime) / m_speed > kResyncSeconds) {
                m_wallAnchor = now;
                m_simAnchor = m_displayTime;
                target = m_displayTime;
            }
        } else {
            target = INFINITY;
        }
        target = std::min(target, m_stopAt);
        if (!m_endReached) target = std::min(target, m_runLength);
        // Small chunks so that the wall-time budget is checked often.
        const double chunk = m_speed > 0 ? std::max(m_settings.sampleInterval, kFrameSeconds * m_speed / 4) : 0.02;
        while (m_running && m_displayTime < target && (m_wall.nsecsElapsed() * 1e-9 - now) < budget)
            advanceDisplayTo(std::min(target, m_displayTime + chunk));
        if (m_displayTime >= m_stopAt) {
            m_running = false;
            m_stopAt = INFINITY;
        }
        if (!m_endReached && m_displayTime >= m_runLength) {
            m_running = false;
            m_endReached = m_pausedAtEnd = true;
        }
    }
    m_rateWindow.emplace_back(now, m_displayTime);
    {
        QMutexLocker lock(&m_stateMutex);
        m_stepWindow.emplace_back(now, m_sim->steps());
        m_evalWindow.emplace_back(now, m_sim->evaluations());
    }
    while (m_rateWindow.size() > 2 && now - m_rateWindow.front().first > 1.0) m_rateWindow.pop_front();
    while (m_stepWindow.size() > 2 && now - m_stepWindow.front().first > 1.0) m_stepWindow.pop_front();
    while (m_evalWindow.size() > 2 && now - m_evalWindow.front().first > 1.0) m_evalWindow.pop_front();
    publish();
}

void SimulationWorker::publish() {
    Snapshot s;
    {
        QMutexLocker lock(&m_stateMutex);
        s.sample = m_sim->sampleAt(m_displayTime);
        s.parameters = m_sim->parameters();
        s.integrator = m_sim->settings().integrator;  // an opened session may have changed it
        s.status = m_sim->status();
        s.offsetEstimate = m_sim->controller().offsetMomentEstimate();
        const auto& events = m_sim->events();
        if (m_eventsPublished > events.size()) m_eventsPublished = 0;
        s.newEvents.assign(events.begin() + static_cast<std::ptrdiff_t>(m_eventsPublished), events.end());
        m_eventsPublished = events.size();
    }
    s.generation = m_generation;
    s.t = m_displayTime;
    s.sample.t = m_displayTime;
    s.newSamples = std::move(m_pendingSamples);
    m_pendingSamples.clear();
    s.resetParameters = m_resetParams;
    s.presetName = m_presetName;
    s.running = m_running;
    s.targetSpeed = m_speed;
    s.sampleInterval = m_settings.sampleInterval;
    const auto rate = [](const auto& window) {
        if (window.size() < 2 || window.back().first <= window.front().first) return 0.0;
        return static_cast<double>(window.back().second - window.front().second) /
               (window.back().first - window.front().first);
    };
    s.actualSpeed = m_running ? rate(m_rateWindow) : 0.0;
    s.stepsPerSecond = m_running ? rate(m_stepWindow) : 0.0;
    s.evaluationsPerSecond = m_running ? rate(m_evalWindow) : 0.0;
    s.message = m_message;
    s.hDriftRelative = m_hDrift;
    s.editsApplied = m_editsApplied;
    s.origin = m_origin;
    s.runLength = m_runLength;
    s.branches = m_branches;
    s.branchTime = m_branchTime;
    if (m_script) s.scriptFile = QString::fromStdString(m_script->file);
    if (m_pausedAtEnd && !m_running && s.status == RunStatus::Running)
        s.endNote = tr("end of %1 (%2 s)").arg(m_runTitle, QLocale().toString(m_runLength, 'g', 12));

    QMutexLocker lock(&m_mailboxMutex);
    if (m_mailboxFresh && m_mailbox.generation == s.generation && m_mailbox.branches != s.branches) {
        // A branch since: of what was not taken yet, only what lies up to the branch stays.
        std::erase_if(m_mailbox.newSamples, [&](const Sample& x) { return x.t > s.branchTime; });
        std::erase_if(m_mailbox.newEvents, [&](const Event& e) { return e.t > s.branchTime; });
    }
    if (m_mailboxFresh && m_mailbox.generation == s.generation) {
        // Not taken yet: keep its samples and events in front of the new ones.
        m_mailbox.newSamples.insert(m_mailbox.newSamples.end(), s.newSamples.begin(), s.newSamples.end());
        m_mailbox.newEvents.insert(m_mailbox.newEvents.end(), s.newEvents.begin(), s.newEvents.end());
        s.newSamples = std::move(m_mailbox.newSamples);
        s.newEvents = std::move(m_mailbox.newEvents);
    }
    m_mailbox = std::move(s);
    m_mailboxFresh = true;
}

bool SimulationWorker::takeSnapshot(Snapshot& out) {
    QMutexLocker lock(&m_mailboxMutex);
    if (!m_mailboxFresh) return false;
    out = std::move(m_mailbox);
    m_mailbox = Snapshot();
    m_mailboxFresh = false;
    m_lastTaken = steadyNanoseconds();
    return true;
}

Parameters SimulationWorker::currentParameters() const {
    QMutexLocker lock(&m_stateMutex);
    return m_sim->parameters();
}

double SimulationWorker::currentTime() const {
    QMutexLocker lock(&m_stateMutex);
    return m_sim->time();
}

bool SimulationWorker::isRunning() const { return m_running; }

std::vector<Event> SimulationWorker::eventLog() const {
    QMutexLocker lock(&m_stateMutex);
    return m_sim->events();
}

Session SimulationWorker::sessionRecord() const {
    QMutexLocker lock(&m_stateMutex);
    Session s = m_session;
    s.duration = m_displayTime;
    return s;
}

std::size_t SimulationWorker::scheduledChanges() const {
    QMutexLocker lock(&m_stateMutex);
    return m_schedule.size();
}

SimulationThread::SimulationThread(const Parameters& params, const std::string& presetName,
                                   const SimulationSettings& settings)
    : m_worker(new SimulationWorker(params, presetName, settings)) {
    m_thread.setObjectName("gyrosphere-simulation");
    m_worker->moveToThread(&m_thread);
    QObject::connect(&m_thread, &QThread::started, m_worker, &SimulationWorker::start);
    QObject::connect(&m_thread, &QThread::finished, m_worker, &QObject::deleteLater);
    m_thread.start();
}

SimulationThread::~SimulationThread() {
    QMetaObject::invokeMethod(m_worker, &SimulationWorker::stop, Qt::BlockingQueuedConnection);
    m_thread.quit();
    m_thread.wait();
}

}  // namespace gyro::ui
