// The simulation driver: pacing in frames takes the same steps as one run; parameter and
// integrator changes are logged boundaries; samples stay at exact multiples through them.
#include "support.h"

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
};

void TestSimulation::nonFiniteForcesAreAFailureNotLiftOff() {
    // Issue 9, defect 4. v_eps = 1e-300 squares to 0: at rest the rolling law divides 0 by 0 and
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
    // Issue 9, defect 3. Rolling friction mu_r = 1 m over v_eps = 1e-12 m/s damps on a time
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

QTEST_APPLESS_MAIN(TestSimulation)
#include "test_simulation.moc"
