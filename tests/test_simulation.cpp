// The simulation driver: pacing in frames takes the same steps as one run; parameter and
// integrator changes are logged boundaries; samples stay at exact multiples through them.
#include "support.h"

#include "core/files/export.h"
#include "core/physics/session.h"

#include <QtTest>

using namespace gyro;
using namespace gyro::test;

class TestSimulation : public QObject {
    Q_OBJECT

private slots:
    void framePacedRunIsTheSameRun();
    void parameterChangeIsLoggedAndApplied();
    void samplesSurviveRestarts();
    void samplesHeldAcrossAChangeKeepTheOldSet();
    void nonFiniteForcesAreAFailureNotLiftOff();
    void stiffnessGuardSeesAcrossRestarts();
    void driveFromRestAfterARest_data();
    void driveFromRestAfterARest();
    void inadmissibleStickAtARestartSlips();
    void samplesInsideAStepEndingAtABoundaryKeepTheirSet();
    void changeNeedingAPullFromTheFloorStopsAtOnce();
};

void TestSimulation::nonFiniteForcesAreAFailureNotLiftOff() {
    // v_eps = 1e-300 squares to 0: at rest the rolling law divides 0 by 0 and
    // the normal force comes out NaN. The table refuses such a v_eps; a set that bypasses it
    // must still not be reported as the robot leaving the floor.
    Parameters p = presetWith("case2", {"mu_r=1"});
    p.v_eps = 1e-300;
    Simulation sim(p, SimulationSettings{});
    QVERIFY(sim.status() == RunStatus::IntegratorFailure);
    QVERIFY2(sim.stopReason().find("the model is not defined at this input") != std::string::npos, sim.stopReason().c_str());
    QVERIFY(sim.stopReason().find("lift-off") == std::string::npos);
    QCOMPARE(sim.events().back().kind, EventKind::Failure);
}

void TestSimulation::stiffnessGuardSeesAcrossRestarts() {
    // Rolling friction mu_r = 1 m over v_eps = 1e-12 m/s damps on a time
    // scale of ~1.7e-14 s; the stick/slip switches and drift corrections it causes restart the
    // stepper every few steps, which used to reset the guard's window so that it never judged
    // (the run went on for hours). The table now refuses such a v_eps; the guard must hold on
    // its own for a set that bypasses the table, stopping within its first window of 20000 steps.
    Parameters p = presetWith("case2", {"mu_r=1"});
    p.v_eps = 1e-12;
    const Run run = simulate(p, 2.0);
    QVERIFY(run.status == RunStatus::IntegratorFailure);
    QVERIFY2(run.stopReason.find("too stiff") != std::string::npos, run.stopReason.c_str());
    QVERIFY2(run.stopReason.find("rolling friction") != std::string::npos, run.stopReason.c_str());
    QVERIFY(run.steps <= 20000);
}

void TestSimulation::framePacedRunIsTheSameRun() {
    // A GUI advances frame by frame (here 1/60 s of simulated time) without clipping steps at
    // frame times: the trajectory must be the one of a single call, to the last bit.
    const Parameters p = presetWith("case2");
    // The single run goes on past 3 s, so that none of its samples up to 3 s comes from a step
    // clipped at its end.
    Run whole = simulate(p, 3.5);
    whole.samples.resize(301);
    Simulation sim(p, SimulationSettings{});
    std::vector<Sample> paced;
    for (int frame = 1; sim.time() < 3.0 - 1e-12; ++frame)
        sim.advanceTo(std::min(3.0, frame / 60.0), [&](const Sample& s) { paced.push_back(s); }, false);
    // The same steps, the same dense output: equal to the last bit.
    QCOMPARE(paced.size(), whole.samples.size());
    for (std::size_t i = 0; i < paced.size(); ++i) {
        QCOMPARE(paced[i].t, whole.samples[i].t);
        for (int k = 0; k < kStateSize; ++k)
            QVERIFY2(paced[i].x[k] == whole.samples[i].x[k], qPrintable(QString("sample %1 component %2").arg(i).arg(k)));
    }
}

void TestSimulation::parameterChangeIsLoggedAndApplied() {
    const Parameters p = presetWith("case2");
    Simulation sim(p, SimulationSettings{});
    sim.advanceTo(1.0, nullptr);
    Parameters q = sim.parameters();
    q.K1 = 2.5;
    q.m1 = 7.0;  // applies at reset only
    QVERIFY(sim.setParameters(q));
    QCOMPARE(sim.parameters().K1, 2.5);
    QCOMPARE(sim.parameters().m1, 1.0);
    QCOMPARE(sim.events().back().t, 1.0);
    QVERIFY(sim.events().back().kind == EventKind::ParameterChange);
    QCOMPARE(QString::fromStdString(sim.events().back().detail), QString("K1: 1 -> 2.5"));
    Parameters bad = sim.parameters();
    bad.mu_k = 2.0;  // above mu
    std::string error;
    QVERIFY(!sim.setParameters(bad, &error));
    QVERIFY(QString::fromStdString(error).contains("mu_k"));
    QCOMPARE(sim.parameters().mu_k, 0.3);
}

void TestSimulation::samplesSurviveRestarts() {
    // Changing the stepper mid-step keeps every sample at its exact time and in order.
    const Parameters p = presetWith("case1");
    Simulation sim(p, SimulationSettings{});
    std::vector<double> t;
    const auto sink = [&](const Sample& s) { t.push_back(s.t); };
    sim.advanceTo(0.503, sink, false);
    IntegratorSettings rk4;
    rk4.stepper = StepperKind::Rk4;
    rk4.dt = 1e-3;
    sim.setIntegratorSettings(rk4);
    sim.advanceTo(1.0, sink);
    QCOMPARE(t.size(), std::size_t(101));
    for (std::size_t i = 0; i < t.size(); ++i) QCOMPARE(t[i], static_cast<double>(i) * 0.01);
    QVERIFY(QString::fromStdString(sim.events().back().detail).startsWith("integrator: rk4"));
}

void TestSimulation::samplesHeldAcrossAChangeKeepTheOldSet() {
    // A change lands at the end of the last step, which can lie past a sample not yet
    // emitted; that sample is of the old set: state, forces and motor torque alike.
    const Parameters p = presetWith("case2");
    Simulation changed(p, SimulationSettings{}), plain(p, SimulationSettings{});
    // Shown times just before a sample (sample k is at k h), until a step ends past it.
    double held = 0;
    for (int k = 30; k < 1000 && held == 0; ++k) {
        changed.advanceTo(k * 0.01 - 1e-4, nullptr, false);
        if (changed.time() > k * 0.01) held = k * 0.01;
    }
    const double changeAt = changed.time();
    QVERIFY(held < changeAt);
    Parameters q = p;
    q.K1 = 4.0;
    QVERIFY(changed.setParameters(q));
    Sample fromChanged, fromPlain;
    changed.advanceTo(held, [&](const Sample& s) { if (s.t == held) fromChanged = s; }, false);
    plain.advanceTo(held, [&](const Sample& s) { if (s.t == held) fromPlain = s; }, false);
    QCOMPARE(fromChanged.t, held);
    QCOMPARE(fromPlain.t, held);
    QVERIFY(fromChanged.x == fromPlain.x);
    QCOMPARE(fromChanged.contact.motorTorque, fromPlain.contact.motorTorque);  // K1 = 1 still
    QCOMPARE(fromChanged.contact.frictionForce, fromPlain.contact.frictionForce);
    QCOMPARE(fromChanged.contact.normalForce, fromPlain.contact.normalForce);
}

void TestSimulation::driveFromRestAfterARest_data() {
    QTest::addColumn<double>("changeAt");
    QTest::newRow("after 0.2 s at rest") << 0.2;
    QTest::newRow("after 5 s at rest") << 5.0;
    QTest::newRow("after 30 s at rest") << 30.0;
}

void TestSimulation::driveFromRestAfterARest() {
    // Free play at rest: the error estimate is zero, so the adaptive steps grow. The set-point
    // change of the manual drive (omega_10d = [0, 1.5, 0] rad/s, K1 = 1) must then drive the
    // shell along +x towards r w = 0.225 m/s, as it does from t = 0.
    QFETCH(double, changeAt);
    Session session;
    session.presetName = "free";
    session.start = presetWith("free");
    session.duration = changeAt + 2.0;
    session.timeline.push_back({changeAt, ChangeKind::ManualDrive, {{"w_d", "0,1.5,0"}, {"t_d", "1e6"}}, {}});
    std::vector<Sample> samples;
    const auto sim = replaySession(session, [&](const Sample& s) { samples.push_back(s); });
    QVERIFY2(sim->status() == RunStatus::Running || sim->status() == RunStatus::Finished, sim->stopReason().c_str());
    QCOMPARE(samples.back().t, session.duration);
    for (const Sample& s : samples)
        for (double v : s.x) QVERIFY(std::isfinite(v));
    // The drive torque (about 1.5 N m at the start) needs a stick force of about 8.8 N, far
    // inside the cone mu lambda_Phi = 37.7 N: the contact sticks throughout.
    for (const Event& e : sim->events()) QVERIFY2(e.kind == EventKind::ParameterChange, e.detail.c_str());
    const double vx = samples.back().x[idx::v];
    QVERIFY2(vx > 0.1 && vx < 0.3, qPrintable(QString("v_x = %1 m/s").arg(vx)));
}

void TestSimulation::inadmissibleStickAtARestartSlips() {
    // At rest (Psi = 0) a change that puts the stick force outside the cone: the contact slips
    // from that instant with the kinetic force along the stick force that could not be held
    // (MODEL.md section 4), the slip velocity opposite it, and re-sticks once Psi = 0 again.
    Session session;
    session.presetName = "free";
    session.start = presetWith("free");
    session.duration = 3.0;
    // K1 = 50 asks a torque of 75 N m at once; mu = 0.05 holds at most 2.4 N.
    session.timeline.push_back({0.5, ChangeKind::Parameters, {{"w_d", "0,1.5,0"}, {"t_d", "0.6"}, {"K1", "50"},
                                                              {"mu", "0.05"}, {"mu_k", "0.03"}}, {}});
    std::vector<Sample> samples;
    const auto sim = replaySession(session, [&](const Sample& s) { samples.push_back(s); });
    QVERIFY2(sim->status() == RunStatus::Running || sim->status() == RunStatus::Finished, sim->stopReason().c_str());
    const auto& events = sim->events();
    QVERIFY(events.size() >= 3);
    QVERIFY(events[0].kind == EventKind::ParameterChange);
    QVERIFY(events[1].kind == EventKind::StickToSlip);
    QCOMPARE(events[1].t, 0.5);
    bool restuck = false;
    for (const Event& e : events) restuck = restuck || e.kind == EventKind::SlipToStick;
    QVERIFY(restuck);
    // Just after the change: slipping, the slip velocity against the friction force.
    const Sample& after = samples[51];  // t = 0.51 s
    QCOMPARE(after.t, 0.51);
    QVERIFY(after.slipping);
    QVERIFY(after.slipVelocity.norm() > 0);
    QVERIFY(after.slipVelocity.dot(after.contact.frictionForce) < 0);
    for (const Sample& s : samples)
        for (double v : s.x) QVERIFY(std::isfinite(v));
}

void TestSimulation::samplesInsideAStepEndingAtABoundaryKeepTheirSet() {
    // Case 1 waiting at rest for its impulse at 5 s, paced in frames of 8x (1/30 s each): the
    // step that ends on the boundary at 5 s lies past the shown time, and a kick made at the
    // end of that step must leave the samples before it as the replay has them: at rest, with
    // no motor torque and no friction force. Every column equal, to the bit.
    Parameters p = presetWith("case1");
    p.impulse_start = 5.0;
    Simulation sim(p, SimulationSettings{});
    std::vector<Sample> shown;
    const auto sink = [&](const Sample& s) { shown.push_back(s); };
    Session session{"case1", p, SimulationSettings{}, 0, {}, {}};
    double t = 0;
    for (; t < 4.0; t += 1.0 / 30.0) {
        sim.advanceTo(t, sink, false);
        if (t > 3.09 && session.timeline.empty()) {
            Parameters kicked = sim.parameters();
            kicked.impulse_start = sim.time();
            session.timeline.push_back({sim.time(), ChangeKind::Kick, liveDifferences(sim.parameters(), kicked), {}});
            QVERIFY(sim.setParameters(kicked));
        }
    }
    session.duration = t - 1.0 / 30.0;
    std::vector<Sample> replayed;
    replaySession(session, [&](const Sample& s) { replayed.push_back(s); });
    QCOMPARE(shown.size(), replayed.size());
    for (std::size_t i = 0; i < shown.size(); ++i) {
        const CsvRow a = csvRow(shown[i]), b = csvRow(replayed[i]);
        for (std::size_t k = 0; k < a.size(); ++k)
            QVERIFY2(a[k] == b[k], qPrintable(QString("t = %1 s, column %2: %3 against %4").arg(shown[i].t).arg(k).arg(a[k]).arg(b[k])));
    }
    const double kickAt = session.timeline.front().t;
    for (const Sample& s : shown)
        if (s.t < kickAt) QCOMPARE(s.contact.motorTorque.norm(), 0.0);
}

void TestSimulation::changeNeedingAPullFromTheFloorStopsAtOnce() {
    // The case's mass centre 0.1 m off the axis along x, weight 4.8 N (g = 1 m/s^2): a kick of
    // 20 N m about y swings it up at once, and the floor would have to pull (lambda_Phi = -108 N
    // by the model's own solution). The run stops there with lift-off; before, it ran on with a
    // negative normal force until that happened to cross zero again.
    Session session;
    session.presetName = "free";
    session.start = presetWith("free", {"g=1", "R2=0.1,0,0", "controller=none"});
    session.duration = 1.0;
    session.timeline.push_back({0.5, ChangeKind::Kick, {{"controller", "impulse"}, {"impulse_start", "0.5"}, {"impulse", "0,20,0"}}, {}});
    std::vector<Sample> samples;
    const auto sim = replaySession(session, [&](const Sample& s) { samples.push_back(s); });
    QVERIFY(sim->status() == RunStatus::LiftOff);
    QCOMPARE(sim->endTime(), 0.5);
    QVERIFY2(QString::fromStdString(sim->stopReason()).contains("the normal force would be -108"), sim->stopReason().c_str());
    QVERIFY(!samples.empty());
    for (const Sample& s : samples) {
        QVERIFY(s.t <= 0.5);
        if (s.t < 0.5) QVERIFY(s.contact.normalForce > 0);
    }
}

QTEST_APPLESS_MAIN(TestSimulation)
#include "test_simulation.moc"
