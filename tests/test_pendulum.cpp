// Gravity on an offset mass centre, gyro stopped: the sphere rocks like a rolling pendulum; and
// an absurd drive lifts the sphere off the floor, which is detected and reported.
#include "support.h"

#include <QtTest>

using namespace gyro;
using namespace gyro::test;

class TestPendulum : public QObject {
    Q_OBJECT

private slots:
    void rocksWithSmallAnglePeriod_data();
    void rocksWithSmallAnglePeriod();
    void liftOffIsDetected();
};

void TestPendulum::rocksWithSmallAnglePeriod_data() {
    QTest::addColumn<double>("d");
    QTest::newRow("d=0.05") << 0.05;
    QTest::newRow("d=0.02") << 0.02;
    QTest::newRow("d=0.10") << 0.10;
}

void TestPendulum::rocksWithSmallAnglePeriod() {
    // Shell mass centre a distance d below the centre (R1 = [0,0,-d]); the inner bodies are
    // centred, so with no motor and no internal friction they only translate with the centre.
    // Rolling without slip about the contact point, tilt angle phi:
    //   T = 1/2 phi_dot^2 (J1y + m1 (r - d)^2 + (m2 + m3) r^2),  V = -m1 g d cos(phi)
    //   => omega^2 = m1 g d / (J1y + m1 (r - d)^2 + (m2 + m3) r^2)  for small phi.
    // Amplitude 0.02 rad/s / omega ~ 0.01 rad: the finite-amplitude correction is ~1e-5, so the
    // measured period must match within 2e-4.
    QFETCH(double, d);
    const QByteArray offset = QByteArray("R1=0,0,") + QByteArray::number(-d);
    const Parameters p = presetWith("case1", {"controller=none", "theta_dot0=0", "w10_0=0,0.02,0", offset.constData()});
    const double omega =
        std::sqrt(p.m1 * p.g * d / (p.J1.y() + p.m1 * (p.r - d) * (p.r - d) + (p.m2 + p.m3) * p.r * p.r));
    const double expected = 2 * M_PI / omega;
    const Run run = simulate(p, 5 * expected);
    QVERIFY(run.status == RunStatus::Finished);
    const auto w10y = column(run, [](const Sample& s) { return s.x[idx::w1 + 1]; });
    const double measured = periodFromCrossings(times(run), w10y, 0.0);
    qInfo("d = %.2f m: measured %.6f s, small-angle theory %.6f s (relative %.1e)", d, measured, expected,
          measured / expected - 1);
    QVERIFY2(std::abs(measured - expected) < 2e-4 * expected,
             qPrintable(QString("measured %1 s, expected %2 s").arg(measured, 0, 'g', 8).arg(expected, 0, 'g', 8)));
    // Rocking without slip or dissipation: energy constant (integrator tolerance).
    const double e0 = run.samples.front().diagnostics.energy;
    for (const auto& s : run.samples) QVERIFY(std::abs(s.diagnostics.energy - e0) < 1e-9 * e0);
}

void TestPendulum::liftOffIsDetected() {
    // A 20 N m motor torque about x swings a heavy, high gyro case around so fast that the
    // floor would have to pull: lambda_Phi reaches zero and the run stops there, saying so.
    const Parameters p =
        presetWith("case1", {"theta_dot0=0", "R2=0,0,0.1", "impulse=20,0,0", "impulse_t=1"});
    const Run run = simulate(p, 3.0);
    QVERIFY(run.status == RunStatus::LiftOff);
    QVERIFY(run.events.back().kind == EventKind::LiftOff);
    const double tLift = run.events.back().t;
    QVERIFY(tLift > 0 && tLift < 1);
    QVERIFY(QString::fromStdString(run.stopReason).contains("lift-off at t ="));
    // Every sample so far is kept and has a positive normal force; none lies past the lift-off.
    QVERIFY(!run.samples.empty());
    for (const auto& s : run.samples) {
        QVERIFY(s.t <= tLift);
        QVERIFY(s.contact.normalForce > 0);
    }
    // The located instant: the normal force there is zero to the bracket's precision.
    Simulation sim(p, SimulationSettings{});
    sim.advanceTo(3.0, nullptr);
    QVERIFY(std::abs(sim.sampleAt(tLift).contact.normalForce) < 1e-6);
}

QTEST_APPLESS_MAIN(TestPendulum)
#include "test_pendulum.moc"
