#include "comparison.h"

#include "ui/plots/plotpanel.h"

#include "core/physics/model.h"

#include <QLocale>

#include <cmath>

namespace gyro::ui {

namespace {

// Thrown by the replay's sink when the computation is dropped: the replay ends at once.
struct Dropped {};

// The run covered when it has no length of its own, s.
constexpr double kRunWithoutLength = 60;

}  // namespace

struct BaselineComparison::Result {
    std::vector<Sample> samples;
    std::vector<std::pair<double, Parameters>> sets;  // the set in force from each time on
    QString failure;
};

BaselineComparison::BaselineComparison(PlotPanel* plots, Hooks hooks, QObject* parent)
    : QObject(parent), m_plots(plots), m_hooks(std::move(hooks)) {}

BaselineComparison::~BaselineComparison() { stopThread(); }

bool BaselineComparison::applies(const Parameters& inForce, bool scriptDrives) {
    return !scriptDrives && inForce.controller == ControllerKind::Goal && inForce.path == PathKind::Point;
}

Session BaselineComparison::baselineSession(Session run, double duration) {
    run.duration = duration;
    const ParamSpec& controller = *findParameter("controller");
    Parameters baseline = run.start;
    baseline.controller = ControllerKind::Baseline;
    const std::string baselineName = formatParameter(baseline, controller);
    if (run.start.controller == ControllerKind::Goal) run.start.controller = ControllerKind::Baseline;
    for (SessionChange& change : run.timeline)
        for (auto& [row, value] : change.assignments) {
            if (row != controller.name) continue;
            Parameters chosen = run.start;
            setParameter(chosen, row, value);
            if (chosen.controller == ControllerKind::Goal) value = baselineName;
        }
    return run;
}

QString BaselineComparison::referenceName() { return tr("reference: paper's controller 2 + position loop"); }

void BaselineComparison::start(const Session& run, double runLength, double shownTime) {
    cancel();
    const double duration = std::max(std::isfinite(runLength) && runLength > 0 ? runLength : kRunWithoutLength, shownTime);
    const Session session = baselineSession(run, duration);
    const long request = ++m_request;
    m_computing = true;
    m_stop = std::make_shared<std::atomic<bool>>(false);
    m_hooks.say(tr("Computing the same run with the paper's controller 2 and the position loop (%1 s)...")
                    .arg(QLocale().toString(duration, 'g', 4)));
    m_thread = std::thread([this, session, request, stop = m_stop] {
        auto result = std::make_shared<Result>();
        try {
            replaySession(session, [&](const Sample& s) {
                if (*stop) throw Dropped{};
                result->samples.push_back(s);
            });
        } catch (const Dropped&) {
            return;
        } catch (const std::exception& e) {  // InputError: a change the baseline's set refuses
            result->failure = QString::fromStdString(e.what());
        }
        // The set in force from each change on, as the replay applied them.
        Parameters set = session.start;
        result->sets.emplace_back(0.0, set);
        for (const SessionChange& change : session.timeline) {
            if (change.t > session.duration || change.assignments.empty()) continue;
            for (const auto& [row, value] : change.assignments) setParameter(set, row, value);
            result->sets.emplace_back(change.t, set);
        }
        QMetaObject::invokeMethod(this, [this, request, result] { finish(request, result); }, Qt::QueuedConnection);
    });
}

void BaselineComparison::cancel() {
    ++m_request;  // a result on its way is no longer awaited
    m_computing = false;
    stopThread();
}

void BaselineComparison::pin(const QString& runName) {
    cancel();
    m_plots->pinReference(runName);
    m_hooks.pinned();
}

void BaselineComparison::clear() {
    cancel();
    m_plots->clearReference();
    m_hooks.pinned();
}

void BaselineComparison::stopThread() {
    if (m_stop) *m_stop = true;
    if (m_thread.joinable()) m_thread.join();
}

void BaselineComparison::finish(long request, std::shared_ptr<Result> result) {
    if (request != m_request || !m_computing) return;  // dropped: another run, a reset, a newer request
    m_computing = false;
    stopThread();  // done: joins at once
    if (!result->failure.isEmpty() || result->samples.empty()) {
        m_hooks.say(tr("The comparison was not computed: %1").arg(result->failure));
        return;
    }
    m_plots->pinSamples(result->samples, result->sets, referenceName());
    m_hooks.pinned();
    const Sample& last = result->samples.back();
    const Vec3 goal = result->sets.back().second.goal;
    const double miss = std::hypot(last.x[idx::r0] - goal.x(), last.x[idx::r0 + 1] - goal.y());
    m_hooks.say(tr("Pinned: the paper's controller 2 to %1 s; it ends %2 mm from the goal")
                    .arg(QLocale().toString(last.t, 'g', 4), QLocale().toString(1000 * miss, 'f', 1)));
}

}  // namespace gyro::ui
