// Every stepper converges to the same Case 2 trajectory; rk4 is fourth order.
#include "support.h"

#include <QtTest>

using namespace gyro;
using namespace gyro::test;

Q_DECLARE_METATYPE(gyro::StepperKind)

namespace {

constexpr double kHorizon = 6.0;  // s: past the set-point step at t_d = 5 s

State finalState(StepperKind kind, double rtol, double dt = 1e-3, const Parameters& p = presetWith("case2")) {
    SimulationSettings s;
    s.integrator.stepper = kind;
    s.integrator.rtol = rtol;
    s.integrator.atol = rtol * 1e-2;
    s.integrator.dt = dt;
    s.sampleInterval = kHorizon;  // only the end matters
    const Run run = simulate(p, kHorizon, s);
    return run.samples.back().x;
}

double distance(const State& a, const State& b) {
    double d = 0;
    for (int i = 0; i < kStateSize; ++i) {
        if (i == idx::theta) continue;  // the rotor angle grows to 600 rad; its error is not the trajectory's
        d = std::max(d, std::abs(a[i] - b[i]));
    }
    return d;
}

const State& reference() {
    static const State ref = finalState(StepperKind::Dopri5, 1e-13);
    return ref;
}

}  // namespace

class TestSteppers : public QObject {
    Q_OBJECT

private slots:
    void adaptiveConverge_data();
    void adaptiveConverge();
    void rk4IsFourthOrder_data();
    void rk4IsFourthOrder();
};

void TestSteppers::adaptiveConverge_data() {
    QTest::addColumn<StepperKind>("kind");
    QTest::newRow("dopri5") << StepperKind::Dopri5;
    QTest::newRow("rkck54") << StepperKind::Rkck54;
    QTest::newRow("rkf78") << StepperKind::Rkf78;
    QTest::newRow("bulirsch_stoer") << StepperKind::BulirschStoer;
}

void TestSteppers::adaptiveConverge() {
    // Tightening the tolerance by 100 shrinks the distance to the reference (dopri5 at 1e-13);
    // at rtol 1e-10 every stepper lies within 1e-6 of it (the state is O(1)).
    QFETCH(StepperKind, kind);
    const double e6 = distance(finalState(kind, 1e-6), reference());
    const double e8 = distance(finalState(kind, 1e-8), reference());
    const double e10 = distance(finalState(kind, 1e-10), reference());
    qInfo("%s: errors %.3e %.3e %.3e at rtol 1e-6 1e-8 1e-10", stepperName(kind), e6, e8, e10);
    QVERIFY(e8 < e6);
    QVERIFY(e10 < e8);
    QVERIFY(e10 < 1e-6);
}

void TestSteppers::rk4IsFourthOrder_data() {
    QTest::addColumn<QString>("preset");
    QTest::addColumn<QString>("assignment");
    // Case 1 has no regularised term. Case 2's rolling friction is regularised over
    // |r0_dot| ~ v_eps; the robot starts at rest, so it crosses that band in ~v_eps / (1 m/s^2)
    // = 1e-4 s at the default v_eps, a feature no step of 1e-3 s resolves, and rk4 only shows
    // its asymptotic order for dt well below it. With v_eps = 1e-2 m/s the band lasts ~1e-2 s.
    QTest::newRow("case1") << "case1" << "v_eps=1e-4";
    QTest::newRow("case2-v_eps-1e-2") << "case2" << "v_eps=1e-2";
}

void TestSteppers::rk4IsFourthOrder() {
    // Global error ~ C dt^4: halving dt divides it by 16 (12 to 20 allows the higher-order terms).
    QFETCH(QString, preset);
    QFETCH(QString, assignment);
    const QByteArray a = assignment.toUtf8();
    const Parameters p = presetWith(preset.toStdString(), {a.constData()});
    const State ref = finalState(StepperKind::Dopri5, 1e-13, 1e-3, p);
    const double e1 = distance(finalState(StepperKind::Rk4, 0, 4e-3, p), ref);
    const double e2 = distance(finalState(StepperKind::Rk4, 0, 2e-3, p), ref);
    const double e3 = distance(finalState(StepperKind::Rk4, 0, 1e-3, p), ref);
    qInfo("rk4: errors %.3e %.3e %.3e at dt 4e-3 2e-3 1e-3: ratios %.2f %.2f", e1, e2, e3, e1 / e2, e2 / e3);
    QVERIFY(e1 / e2 > 12 && e1 / e2 < 20);
    QVERIFY(e2 / e3 > 12 && e2 / e3 < 20);
}

QTEST_APPLESS_MAIN(TestSteppers)
#include "test_steppers.moc"
