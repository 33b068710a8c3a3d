// The kept history, branches and events of a run, without a window. A branch continues the
// run from a kept sample (Simulation::branchFrom); the session records it, and its replay
// must give the continued run to the last bit. The window-level checks are in test_scrub.
#include "support.h"

#include "core/physics/events.h"
#include "core/files/export.h"
#include "core/physics/session.h"
#include "core/files/sessionfile.h"
#include "core/physics/timeline.h"

#include <QtTest>

#include <cmath>
#include <deque>

using namespace gyro;
using namespace gyro::test;

namespace {

constexpr double kFrame = 1.0 / 30.0;  // s of simulated time a frame, as the window at 2x

// A run made as the window makes it: paced in frames, steps never clipped at frame times,
// each change at the end of the step the run is at. Its samples go to kept.
struct PacedRun {
    Session session;
    std::unique_ptr<Simulation> sim;
    std::vector<Sample> kept;
    double shown = 0;  // s

    explicit PacedRun(const Parameters& p) : session{"case1", p, SimulationSettings{}, 0, {}, {}} {
        sim = std::make_unique<Simulation>(p, session.settings);
    }
    void runTo(double t) {
        for (; shown + kFrame <= t + 1e-12; shown += kFrame)
            sim->advanceTo(shown + kFrame, [&](const Sample& s) { kept.push_back(s); }, false);
        session.duration = shown;
    }
    void change(ChangeKind kind, const Parameters& next) {
        session.timeline.push_back({sim->time(), kind, liveDifferences(sim->parameters(), next), {}});
        QVERIFY(sim->setParameters(next));
    }
    void kick() {
        Parameters p = sim->parameters();
        p.controller = ControllerKind::Impulse;
        p.impulse_start = sim->time();
        change(ChangeKind::Kick, p);
    }
    // Continue from the kept sample at index i, as the window's worker does.
    void branch(std::size_t i) {
        const Sample at = kept[i];
        branchSession(session, at.t);
        const SessionState state = sessionStateAfter(session, session.timeline.size());
        sim->branchFrom(at.t, at.x, state.parameters, state.integrator);
        kept.resize(i + 1);
        shown = at.t;
    }
};

std::size_t differingCells(const std::vector<Sample>& a, const std::vector<Sample>& b, QString* first) {
    std::size_t differing = 0;
    for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
        const CsvRow x = csvRow(a[i]), y = csvRow(b[i]);
        for (std::size_t k = 0; k < x.size(); ++k)
            if (x[k] != y[k] && differing++ == 0 && first)
                *first = QString("t = %1 s, column %2: %3 against %4").arg(x[0]).arg(csvColumns()[k].name).arg(x[k], 0, 'g', 17).arg(y[k], 0, 'g', 17);
    }
    return differing;
}

std::vector<Sample> replayed(const Session& s) {
    std::vector<Sample> out;
    replaySession(s, [&](const Sample& x) { out.push_back(x); });
    return out;
}

}  // namespace

class TestTimeline : public QObject {
    Q_OBJECT

private slots:
    void keptHistoryAnswersInstants();
    void branchedRunReplaysExactly_data();
    void branchedRunReplaysExactly();
    void branchRestartIsNotTheUninterruptedRun();
    void branchJustBeforeAScheduledChangeReplaysExactly();
    void branchBeforeALiftOffContinuesTheRun();
    void branchInTheFileIsChecked();
    void eventsOfARun();
};

void TestTimeline::keptHistoryAnswersInstants() {
    Timeline history(5);
    std::vector<Sample> samples(8);
    for (std::size_t i = 0; i < samples.size(); ++i) samples[i].t = 0.01 * static_cast<double>(i);
    history.append(samples);
    QCOMPARE(history.size(), std::size_t(5));  // the newest five: 0.03 .. 0.07 s
    QCOMPARE(history.firstTime(), 0.03);
    QVERIFY(history.startsLate());
    QCOMPARE(*history.nearest(0.051), std::size_t(2));
    QCOMPARE(*history.nearest(-1.0), std::size_t(0));
    QCOMPARE(*history.before(0.055), std::size_t(2));  // 0.05 s
    QVERIFY(!history.exactly(0.052));
    QVERIFY(history.outsideReason(0.05).empty());
    const QString why = QString::fromStdString(history.outsideReason(0.01));
    QVERIFY2(why.contains("0.01") && why.contains("0.03") && why.contains("older ones have left memory"), qPrintable(why));
    history.dropAfter(0.045);
    QCOMPARE(history.lastTime(), 0.04);
}

void TestTimeline::branchedRunReplaysExactly_data() {
    QTest::addColumn<QString>("stepper");
    QTest::addColumn<double>("branchAt");  // s: before the kick, which the branch drops
    for (const char* stepper : {"dopri5", "rkck54", "bulirsch_stoer", "rk4"})
        for (double tb : {0.5, 1.27})
            QTest::newRow(qPrintable(QString("%1 at %2 s").arg(stepper).arg(tb))) << QString(stepper) << tb;
}

void TestTimeline::branchedRunReplaysExactly() {
    // Case 1 rolling and nutating; a kick at 1.5 s and a gain change; then back to branchAt, a
    // stronger impulse there, on to 2.5 s. The continued run and the replay of its session (with
    // the branch in it, through the file) must agree in every column of every sample, exactly.
    QFETCH(QString, stepper);
    QFETCH(double, branchAt);
    Parameters p = presetWith("case1");
    PacedRun run(p);
    QVERIFY(parseStepper(stepper.toStdString(), run.session.settings.integrator.stepper));
    run.sim = std::make_unique<Simulation>(p, run.session.settings);
    run.runTo(1.5);
    run.kick();
    const double kickAt = run.session.timeline.back().t;
    run.runTo(2.0);
    const std::size_t index = static_cast<std::size_t>(std::lround(branchAt / 0.01));
    QCOMPARE(run.kept[index].t, branchAt);
    run.branch(index);
    QCOMPARE(run.session.timeline.size(), std::size_t(1));  // the kick after it was dropped
    QCOMPARE(run.session.timeline.back().kind, ChangeKind::Branch);
    QCOMPARE(run.session.timeline.back().land, kickAt);  // no step before the branch crossed the kick
    Parameters stronger = run.sim->parameters();
    stronger.impulse = Vec3(0, 2.0, 0);
    stronger.controller = ControllerKind::Impulse;
    stronger.impulse_start = run.sim->time();
    QCOMPARE(run.sim->time(), branchAt);  // a change now applies at the branch
    run.change(ChangeKind::Kick, stronger);
    run.runTo(2.5);

    const Session fromFile = sessionFromJson(sessionToJson(run.session, "test"));
    const std::vector<Sample> again = replayed(fromFile);
    QCOMPARE(again.size(), run.kept.size());
    QString first;
    QCOMPARE(differingCells(run.kept, again, &first), std::size_t(0));
    // And the branch made a difference: the stronger impulse rolls the shell faster.
    const double speed = vec3At(run.kept.back().x, idx::v).norm();
    QVERIFY2(speed > 0.15, qPrintable(QString::number(speed)));  // 0.098 m/s for one impulse of 0.08 N m s
}

void TestTimeline::branchRestartIsNotTheUninterruptedRun() {
    // Why a branch is recorded even without a change: the restart at the kept sample (a dense-
    // output state, a fresh stepper) takes other steps than a run passing through, so the two
    // agree to the integrator's tolerance, not to the bit. The replay must restart there too.
    const Parameters p = presetWith("case1");
    PacedRun through(p), branched(p);
    through.runTo(2.0);
    branched.runTo(1.0);
    branched.branch(50);
    branched.runTo(2.0);
    QCOMPARE(branched.kept.size(), through.kept.size());
    double largest = 0;
    for (std::size_t i = 0; i < through.kept.size(); ++i)
        for (int k = 0; k < kStateSize; ++k) largest = std::max(largest, std::abs(through.kept[i].x[k] - branched.kept[i].x[k]));
    qInfo("largest state difference between the branched and the uninterrupted run: %.3g", largest);
    QVERIFY(largest > 0);     // not the same floating-point trajectory
    QVERIFY(largest < 1e-7);  // but the same motion, to the tolerance (rtol 1e-10 over 1.5 s of nutation)
    QString first;
    QCOMPARE(differingCells(branched.kept, replayed(branched.session), &first), std::size_t(0));
}

void TestTimeline::branchJustBeforeAScheduledChangeReplaysExactly() {
    // An opened session's change at 0.5003 s (inside the step that holds 0.50 s), met as the
    // window meets it: no step crosses it. A branch at 0.50 s drops it; the step holding 0.50 s
    // was clipped to end at 0.5003 s, and the branch's `land` makes the replay take that very
    // step again, and 0.50 s's sample with it.
    const Parameters p = presetWith("case1");
    PacedRun run(p);
    std::deque<SessionChange> schedule{{0.5003, ChangeKind::Kick, {{"impulse_start", "0.5003"}, {"impulse", "0,-2,0"}}, {}}};
    const auto sink = [&](const Sample& s) { run.kept.push_back(s); };
    for (; run.shown + kFrame <= 1.0 + 1e-12; run.shown += kFrame) {
        const double t = run.shown + kFrame;
        while (!schedule.empty() && schedule.front().t <= t) {
            run.sim->advanceLanding(schedule.front().t, sink);
            applyChange(*run.sim, schedule.front());
            run.session.timeline.push_back(schedule.front());
            schedule.pop_front();
        }
        if (schedule.empty()) run.sim->advanceTo(t, sink, false);
        else run.sim->advanceNoCrossing(t, schedule.front().t, sink);
    }
    run.branch(50);
    QCOMPARE(run.session.timeline.back().land, 0.5003);
    run.runTo(1.0);
    QString first;
    const auto again = replayed(sessionFromJson(sessionToJson(run.session, "test")));
    QCOMPARE(again.size(), run.kept.size());
    QCOMPARE(differingCells(run.kept, again, &first), std::size_t(0));
    Session withoutLand = run.session;
    withoutLand.timeline.back().land = INFINITY;
    const std::size_t differing = differingCells(run.kept, replayed(withoutLand), &first);
    qInfo("without land the replay differs in %zu cells%s%s", differing, differing ? ", first at " : "", qPrintable(first));
    QVERIFY(differing > 0);  // the step holding 0.50 s was the clipped one: land is what makes it exact
}

void TestTimeline::branchBeforeALiftOffContinuesTheRun() {
    // A kick that pulls the shell off the floor stops the run at 0.5 s; a branch at 0.3 s with
    // the kick's torque lowered continues past it, and replays so.
    Parameters p = presetWith("free", {"g=1", "R2=0.1,0,0", "controller=none"});
    PacedRun run(p);
    run.session.presetName = "free";
    run.runTo(0.5);
    Parameters kick = run.sim->parameters();
    kick.controller = ControllerKind::Impulse;
    kick.impulse_start = run.sim->time();
    kick.impulse = Vec3(0, 20, 0);
    run.change(ChangeKind::Kick, kick);
    run.runTo(0.7);
    QVERIFY(run.sim->status() == RunStatus::LiftOff);
    run.branch(30);
    QVERIFY(run.sim->status() == RunStatus::Running);
    run.runTo(1.0);
    QVERIFY(run.sim->status() == RunStatus::Running);
    QVERIFY(run.kept.back().t > 0.9);
    QString first;
    const auto again = replayed(run.session);
    QCOMPARE(again.size(), run.kept.size());
    QCOMPARE(differingCells(run.kept, again, &first), std::size_t(0));
}

void TestTimeline::branchInTheFileIsChecked() {
    Session s{"case1", presetWith("case1"), SimulationSettings{}, 1.0, {}, {}};
    SessionChange b;
    b.t = 0.333;
    b.kind = ChangeKind::Branch;
    s.timeline.push_back(b);
    try {
        checkSession(s);
        QFAIL("a branch between sample instants was accepted");
    } catch (const InputError& e) {
        QVERIFY2(QString(e.what()).contains("timeline[0].t") && QString(e.what()).contains("sample instant"), e.what());
    }
    s.timeline[0].t = 0.33;
    s.timeline[0].land = 0.2;
    try {
        checkSession(s);
        QFAIL("a branch landing before itself was accepted");
    } catch (const InputError& e) {
        QVERIFY2(QString(e.what()).contains("timeline[0].land"), e.what());
    }
}

void TestTimeline::eventsOfARun() {
    // Case 1 (its impulse at 0 s), a kick at 1 s, a switch to the feedback with t_d = 1.6 s at
    // 1.2 s: kicks at 0 s and at the kick, t_d at 1.6 s, one change (the kick is a kick, not also
    // a change), and the simulation's stick/slip switches as it logged them.
    PacedRun run(presetWith("case1"));
    run.runTo(1.0);
    run.kick();
    const double kickAt = run.session.timeline.back().t;
    Parameters fb = run.sim->parameters();
    fb.controller = ControllerKind::Feedback;
    fb.w_d = Vec3(0, 1, 0);
    fb.t_d = 1.6;
    run.runTo(1.2);
    run.change(ChangeKind::Controller, fb);
    const double changeAt = run.session.timeline.back().t;
    run.runTo(2.0);
    const auto events = runEvents(run.session, run.sim->events(), run.shown);
    std::vector<double> kicks, steps, changes, switches;
    for (const RunEvent& e : events) {
        if (e.kind == RunEventKind::Kick) kicks.push_back(e.t);
        if (e.kind == RunEventKind::SetPointStep) steps.push_back(e.t);
        if (e.kind == RunEventKind::ParameterChange) changes.push_back(e.t);
        if (e.kind == RunEventKind::StickToSlip || e.kind == RunEventKind::SlipToStick) switches.push_back(e.t);
    }
    QCOMPARE(kicks, (std::vector<double>{0.0, kickAt}));  // the preset's impulse, the kick
    QCOMPARE(steps, (std::vector<double>{1.6}));
    QCOMPARE(changes, (std::vector<double>{changeAt}));
    std::vector<double> logged;
    for (const Event& e : run.sim->events())
        if (e.kind == EventKind::StickToSlip || e.kind == EventKind::SlipToStick) logged.push_back(e.t);
    QCOMPARE(switches, logged);
    for (std::size_t i = 1; i < events.size(); ++i) QVERIFY(events[i - 1].t <= events[i].t);
}

QTEST_APPLESS_MAIN(TestTimeline)
#include "test_timeline.moc"
