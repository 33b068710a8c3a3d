// Case 1 (impulse, ideal robot, sliding friction only): the facts of MODEL.md section 7.
#include "support.h"

#include <QtTest>

using namespace gyro;
using namespace gyro::test;

class TestCase1 : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void angularMomentumIsConserved();
    void energyIsConstantAfterImpulse();
    void rollsAlongMinusXAtHandEstimate();
    void nutationPeriodMatchesTheory();
    void internalFrictionDampsNutation();

private:
    Parameters m_params;
    Run m_run;
};

void TestCase1::initTestCase() {
    m_params = presetWith("case1");
    m_run = simulate(m_params, 10.0);  // dopri5, rtol 1e-10, atol 1e-12 (the defaults)
    QVERIFY(m_run.status == RunStatus::Finished);
    QCOMPARE(m_run.samples.size(), std::size_t(1001));
}

void TestCase1::angularMomentumIsConserved() {
    // R = 0, only sliding friction: no external torque about the moving contact point, so H is
    // constant; 1e-9 relative allows the integrator's error at rtol 1e-10 over 10 s.
    const Vec3 H0 = m_run.samples.front().diagnostics.angularMomentum;
    QVERIFY(std::abs(H0.z() - 0.52) < 1e-12);  // J3z theta_dot0 = 0.0052 * 100
    double drift = 0;
    for (const auto& s : m_run.samples) drift = std::max(drift, (s.diagnostics.angularMomentum - H0).norm());
    qInfo("H drift %.2e relative over 10 s", drift / H0.norm());
    QVERIFY2(drift / H0.norm() < 1e-9, qPrintable(QString("relative drift %1").arg(drift / H0.norm())));
}

void TestCase1::energyIsConstantAfterImpulse() {
    // Sticking contact, no dissipation and no motor after 0.08 s: mechanical energy is constant
    // (1e-9 relative: integrator tolerance). The impulse itself must have put energy in.
    double e0 = NAN, lo = INFINITY, hi = -INFINITY;
    for (const auto& s : m_run.samples) {
        if (s.t < 0.08 + 1e-9) continue;
        if (std::isnan(e0)) e0 = s.diagnostics.energy;
        lo = std::min(lo, s.diagnostics.energy);
        hi = std::max(hi, s.diagnostics.energy);
    }
    QVERIFY((hi - lo) / e0 < 1e-9);
    QVERIFY(e0 - m_run.samples.front().diagnostics.energy > 1e-3);
}

void TestCase1::rollsAlongMinusXAtHandEstimate() {
    // The impulse 0.08 N m s about y leaves the shell with angular momentum -0.08 about its
    // contact point: |r0_dot| ~ r 0.08 / (J1x + (m1+m2+m3) r^2) (MODEL.md section 7), within 1%.
    const Parameters& p = m_params;
    const double estimate = p.r * p.impulse.y() * p.impulse_t / (p.J1.x() + (p.m1 + p.m2 + p.m3) * p.r * p.r);
    QVERIFY(std::abs(estimate - 0.0976) < 1e-4);
    for (double t : {0.5, 1.0, 5.0, 10.0}) {
        const Sample& s = m_run.samples[static_cast<std::size_t>(std::lround(t / 0.01))];
        const Vec3 v = vec3At(s.x, idx::v);
        QVERIFY2(std::abs(v.norm() - estimate) < 0.01 * estimate, qPrintable(QString("|v| = %1").arg(v.norm())));
        QVERIFY(v.x() < 0);
        QVERIFY(std::abs(v.y()) < 0.02 * std::abs(v.x()));  // the small y part of MODEL.md section 6
        QVERIFY(std::abs(s.x[idx::r0 + 2] - p.r) < 1e-15);  // z stays r
    }
}

void TestCase1::nutationPeriodMatchesTheory() {
    // The inner subsystem is a free dual-spin body after the impulse. The estimate with
    // J3z theta_dot holds within 2%; with |h| (its own angular momentum) the free period is exact
    // and the measurement must agree within 0.1%.
    const auto t = times(m_run);
    const auto w20x = column(m_run, [](const Sample& s) { return s.x[idx::w2]; });
    const double measured = periodFromCrossings(t, w20x, 0.1);
    const double estimate = nutationPeriodEstimate(m_params);
    QVERIFY(std::abs(estimate - 0.249) < 0.0005);
    QVERIFY2(std::abs(measured - estimate) < 0.02 * estimate, qPrintable(QString("measured %1").arg(measured)));
    const double h = m_run.samples.back().diagnostics.innerMomentum.norm();
    const double exact = nutationPeriodExact(m_params, h);
    qInfo("nutation: measured %.6f s, estimate %.6f s, exact |h| form %.6f s", measured, estimate, exact);
    QVERIFY2(std::abs(measured - exact) < 1e-3 * exact,
             qPrintable(QString("measured %1 exact %2").arg(measured, 0, 'g', 8).arg(exact, 0, 'g', 8)));
}

void TestCase1::internalFrictionDampsNutation() {
    // MODEL.md section 6: with internal friction the nutation dies quickly. The amplitude of
    // w20x in the first nutation period after the impulse against one period ending at 2 s.
    const Run damped = simulate(presetWith("case1", {"friction_internal=on"}), 2.0);
    const auto t = times(damped);
    const auto w20x = column(damped, [](const Sample& s) { return s.x[idx::w2]; });
    const double first = amplitude(t, w20x, 0.08, 0.08 + 0.25);
    const double late = amplitude(t, w20x, 2.0 - 0.25, 2.0);
    qInfo("w20x amplitude %.4f rad/s after the impulse, %.5f rad/s at 2 s", first, late);
    QVERIFY(first > 0.01);
    QVERIFY2(late < 0.1 * first, qPrintable(QString("amplitude %1 -> %2").arg(first).arg(late)));
}

QTEST_APPLESS_MAIN(TestCase1)
#include "test_case1.moc"
