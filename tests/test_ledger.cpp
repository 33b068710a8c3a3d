// The energy ledger (core/physics/ledger.h): each power is the rate of change of the mechanical energy
// it claims, the integrated ledger closes to the integrator's tolerance, every dissipation only
// grows, and the quadratures leave the trajectory untouched bit for bit.
#include "support.h"

#include "core/files/export.h"
#include "core/physics/ledger.h"

#include <QtTest>

using namespace gyro;
using namespace gyro::test;

class TestLedger : public QObject {
    Q_OBJECT

private slots:
    void powersAreTheEnergyRate_data();
    void powersAreTheEnergyRate();
    void ledgerCloses_data();
    void ledgerCloses();
    void conservedWithoutFrictionOrMotor();
    void closesAcrossALiveChangeOfTheMassCentres();
    void trajectoryIsUntouched_data();
    void trajectoryIsUntouched();
    void csvColumnsAreTheLedger();
};

namespace {

// A state in motion: rolling, the case tilted and turning relative to the shell, the rotor spinning.
State movingState(const Parameters& p) {
    State x = Model::initialState(p);
    putQuat(x, idx::p, axisAngle(Vec3(1, 2, 0.5).normalized(), 0.4));
    putQuat(x, idx::q, axisAngle(Vec3(0.3, -1, 0.2).normalized(), 0.3));
    const Vec3 w1(0.4, -0.9, 0.25), w2(1.1, 0.3, -0.6);
    putVec3(x, idx::w1, w1);
    putVec3(x, idx::w2, w2);
    putVec3(x, idx::v, -w1.cross(Vec3(0, 0, -p.r)));  // Psi = 0
    startLedger(x, 0.0);
    return x;
}

// The rate of the mechanical energy along the motion, by central differences of diagnose().
double energyRate(const State& x, const State& dxdt, const Parameters& p) {
    const double h = 1e-6;  // s: the truncation error h^2 E''' is far below what is compared
    State a = x, b = x;
    for (int k = 0; k < kStateSize; ++k) a[k] += h * dxdt[k], b[k] -= h * dxdt[k];
    return (diagnose(a, p).energy - diagnose(b, p).energy) / (2 * h);
}

}  // namespace

void TestLedger::powersAreTheEnergyRate_data() {
    QTest::addColumn<QString>("mode");
    QTest::addColumn<QString>("preset");
    for (const char* preset : {"case2", "case3"})
        for (const char* mode : {"stick", "slip", "frictionless"})
            QTest::newRow(qPrintable(QString("%1 %2").arg(preset, mode))) << QString(mode) << QString(preset);
}

void TestLedger::powersAreTheEnergyRate() {
    // The powers are derived on paper (core/physics/ledger.h, docs/model.md); here each state's
    // dE/dt from the energy function itself must equal motor power less the dissipation rates.
    // Pointwise, no integration: a wrong power formula fails here, an integration error cannot.
    QFETCH(QString, mode);
    QFETCH(QString, preset);
    Parameters p = presetWith(preset.toStdString());  // feedback, every friction on
    SegmentContext ctx;
    ctx.params = &p;
    const auto controller = makeController(p);  // p's controller as before its first switch
    controller->startSegment(0.0);
    ctx.controller = controller.get();
    State x = movingState(p);
    if (mode == "slip") {
        ctx.mode = ContactMode::Slip;
        x[idx::v] += 0.05, x[idx::v + 1] -= 0.03;  // the contact point slides
        const Vec3 psi = Model::contactSlipVelocity(x, p);
        ctx.slipReference = Vec3(psi.x(), psi.y(), 0).normalized();
    } else if (mode == "frictionless") {
        ctx.mode = ContactMode::Frictionless;
        x[idx::v] += 0.05;
    }
    State dxdt;
    ContactSolution c;
    stateDerivative(x, dxdt, ctx, true, &c);
    QVERIFY(c.normalForce > 0);
    const LedgerPowers w = ledgerPowers(x, c, ctx);
    const double ledgerRate = w.motor - (w.sliding + w.rolling + w.spin + w.internal);
    const double rate = energyRate(x, dxdt, p);
    qInfo("dE/dt %.12g W, ledger %.12g W (motor %.6g, sliding %.6g, rolling %.6g, spin %.6g, internal %.6g)", rate,
          ledgerRate, w.motor, w.sliding, w.rolling, w.spin, w.internal);
    // Every term is present and of its sign (rolling and spin with the shell turning and moving).
    QVERIFY(std::abs(w.motor) > 1e-3 && w.internal > 1e-3 && w.rolling > 0 && w.spin > 0);
    QVERIFY(mode == "slip" ? w.sliding > 1e-3 : w.sliding == 0);
    // Central differences with h = 1e-6 s: round-off of about 1e-16 E / h ~ 1e-9 W.
    QVERIFY2(std::abs(rate - ledgerRate) < 1e-7, qPrintable(QString("difference %1 W").arg(rate - ledgerRate)));
}

void TestLedger::ledgerCloses_data() {
    QTest::addColumn<QString>("preset");
    QTest::addColumn<QStringList>("assignments");
    QTest::addColumn<bool>("stickAndSlip");  // the row must switch both ways
    const QStringList slippery = {"mu=0.05", "mu_k=0.04"};
    QTest::newRow("case1") << "case1" << QStringList{} << false;
    QTest::newRow("case2") << "case2" << QStringList{} << false;
    QTest::newRow("case3") << "case3" << QStringList{} << false;
    QTest::newRow("case1 slippery") << "case1" << slippery << true;
    QTest::newRow("case2 slippery") << "case2" << slippery << true;
    QTest::newRow("case3 slippery") << "case3" << slippery << true;
    // Each friction alone: the others off. The contact sticks (and so takes nothing) unless the
    // row is the sliding one, whose floor is slippery. Offset mass centres give gravity work to do.
    const QStringList others = {"friction_rolling=off", "friction_spin=off", "friction_internal=off"};
    for (const char* preset : {"case1", "case2"}) {
        for (const char* alone : {"sliding", "rolling", "spin", "internal"}) {
            QStringList a = others;
            a.replaceInStrings(QString("friction_%1=off").arg(alone), QString("friction_%1=on").arg(alone));
            a << "R2=0.004,-0.006,-0.007" << "R3=0,0,0.01";
            const bool sliding = alone == std::string("sliding");
            if (sliding) a << slippery;
            QTest::newRow(qPrintable(QString("%1 %2 alone").arg(preset == std::string("case1") ? "impulse" : "feedback", alone)))
                << preset << a << sliding;
        }
    }
}

void TestLedger::ledgerCloses() {
    // energy(t) - energy(0) = work_motor - every dissipation, to 1e-8 of the largest entry at
    // the default tolerances (dopri5, rtol 1e-10, atol 1e-12): the residual is the integrator's
    // error in the energy, about rtol times the rotor's 26 J per unit of simulated time.
    QFETCH(QString, preset);
    QFETCH(QStringList, assignments);
    QFETCH(bool, stickAndSlip);
    Parameters p = presetWith(preset.toStdString());
    for (const QString& a : assignments) applyAssignment(p, a.toStdString());
    validate(p);
    const double duration = findPreset(preset.toStdString())->duration;
    const Run run = simulate(p, duration);
    QVERIFY2(run.status == RunStatus::Finished, run.stopReason.c_str());
    if (stickAndSlip) {
        bool toSlip = false, toStick = false;
        for (const Event& e : run.events) {
            toSlip |= e.kind == EventKind::StickToSlip;
            toStick |= e.kind == EventKind::SlipToStick;
        }
        QVERIFY2(toSlip && toStick, "the slippery floor must make the contact slip and stick again");
    }
    double residual = 0, largest = 0;
    const EnergyLedger* previous = nullptr;
    for (const Sample& s : run.samples) {
        const EnergyLedger& l = s.ledger;
        residual = std::max(residual, std::abs(l.residual));
        largest = std::max(largest, l.largestEntry());
        // energy is the sum of its parts (to round-off of a sum of four).
        QVERIFY(std::abs(s.diagnostics.energy - (l.keShell + l.keCase + l.keRotor + l.pe)) <= 1e-14 * largest);
        const double d[] = {l.dissipatedSliding, l.dissipatedRolling, l.dissipatedSpin, l.dissipatedInternal};
        for (double v : d) QVERIFY2(v >= 0, qPrintable(QString("a dissipation of %1 J at t = %2 s").arg(v).arg(s.t)));
        if (previous != nullptr) {
            const double before[] = {previous->dissipatedSliding, previous->dissipatedRolling, previous->dissipatedSpin,
                                     previous->dissipatedInternal};
            for (int k = 0; k < 4; ++k)
                QVERIFY2(d[k] >= before[k], qPrintable(QString("dissipation %1 fell from %2 to %3 J at t = %4 s")
                                                           .arg(k).arg(before[k], 0, 'g', 17).arg(d[k], 0, 'g', 17).arg(s.t)));
        }
        previous = &l;
    }
    const EnergyLedger& end = run.samples.back().ledger;
    // A friction switched off takes nothing; one switched on takes something (the rows move).
    QCOMPARE(end.dissipatedRolling > 0, p.friction_rolling);
    QCOMPARE(end.dissipatedSpin > 0, p.friction_spin);
    QCOMPARE(end.dissipatedInternal > 0, p.friction_internal);
    // Sticking throughout, or frictionless: the contact takes nothing at all.
    bool slipped = false;
    for (const Event& e : run.events) slipped |= e.kind == EventKind::StickToSlip;
    if (!slipped) QCOMPARE(end.dissipatedSliding, 0.0);
    if (stickAndSlip) QVERIFY(end.dissipatedSliding > 0);
    QVERIFY(std::abs(end.workMotor) > 1e-4);
    qInfo("largest residual %.3e J of %.6g J (%.2e); motor %.6g J, sliding %.6g, rolling %.6g, spin %.6g, internal %.6g",
          residual, largest, residual / largest, end.workMotor, end.dissipatedSliding, end.dissipatedRolling,
          end.dissipatedSpin, end.dissipatedInternal);
    QVERIFY2(residual < 1e-8 * largest, qPrintable(QString("residual %1 of %2 J").arg(residual).arg(largest)));
}

void TestLedger::conservedWithoutFrictionOrMotor() {
    // No friction, no motor: nothing can change the mechanical energy. The shell starts rolling
    // over a frictionless floor with offset mass centres, so kinetic and potential energy trade.
    const Parameters p = presetWith("case3", {"controller=none", "friction_sliding=off", "friction_rolling=off",
                                              "friction_spin=off", "friction_internal=off", "w10_0=0,1.5,0"});
    const Run run = simulate(p, 10.0);
    QVERIFY2(run.status == RunStatus::Finished, run.stopReason.c_str());
    const double e0 = run.samples.front().diagnostics.energy;
    double change = 0, peSwing = 0;
    for (const Sample& s : run.samples) {
        change = std::max(change, std::abs(s.diagnostics.energy - e0));
        peSwing = std::max(peSwing, std::abs(s.ledger.pe - run.samples.front().ledger.pe));
        QCOMPARE(s.ledger.workMotor, 0.0);
        QCOMPARE(s.ledger.dissipated(), 0.0);
    }
    qInfo("energy change %.3e J of %.6g J; potential energy swings by %.3e J", change, e0, peSwing);
    QVERIFY(peSwing > 1e-4);  // the test has something to conserve
    QVERIFY(change < 1e-8 * e0);
}

void TestLedger::closesAcrossALiveChangeOfTheMassCentres() {
    // A live change of R3 moves the energy of the very same state; the ledger's zero moves with it.
    Parameters p = presetWith("case2");
    Simulation sim(p, {});
    double residual = 0, largest = 0;
    const auto sink = [&](const Sample& s) {
        residual = std::max(residual, std::abs(s.ledger.residual));
        largest = std::max(largest, s.ledger.largestEntry());
    };
    sim.advanceTo(3.0, sink);
    const double before = sim.sampleAt(sim.time()).diagnostics.energy;
    p.R3 = Vec3(0, 0, 0.02);
    QVERIFY(sim.setParameters(p));
    const double after = sim.sampleAt(sim.time()).diagnostics.energy;
    QVERIFY(std::abs(after - before) > 1e-3);  // the change moved the energy
    sim.advanceTo(10.0, sink);
    QVERIFY(sim.status() == RunStatus::Running);
    QVERIFY2(residual < 1e-8 * largest, qPrintable(QString("residual %1 of %2 J").arg(residual).arg(largest)));
}

void TestLedger::trajectoryIsUntouched_data() {
    QTest::addColumn<QString>("stepper");
    for (const auto& [kind, name] : stepperNames()) QTest::newRow(name) << QString(name);
}

void TestLedger::trajectoryIsUntouched() {
    // The quadratures never feed back and the error control ignores them: every physics
    // component of every sample, the steps and the events are the same bit for bit with and
    // without the ledger (case 3 on a slippery floor: stick, slip and both switches).
    QFETCH(QString, stepper);
    const Parameters p = presetWith("case3", {"mu=0.05", "mu_k=0.04"});
    SimulationSettings with, without;
    QVERIFY(parseStepper(stepper.toStdString(), with.integrator.stepper));
    without.integrator.stepper = with.integrator.stepper;
    without.energyLedger = false;
    const Run a = simulate(p, 4.0, with), b = simulate(p, 4.0, without);
    QCOMPARE(a.steps, b.steps);
    QCOMPARE(a.events.size(), b.events.size());
    QVERIFY(a.events.size() >= 2);
    for (std::size_t i = 0; i < a.events.size(); ++i) QCOMPARE(a.events[i].t, b.events[i].t);
    QCOMPARE(a.samples.size(), b.samples.size());
    for (std::size_t i = 0; i < a.samples.size(); ++i)
        for (int k = 0; k < kPhysicsStateSize; ++k)
            QVERIFY2(a.samples[i].x[k] == b.samples[i].x[k], qPrintable(QString("sample %1 component %2").arg(i).arg(k)));
    QVERIFY(a.samples.back().ledger.dissipatedSliding > 0);
    QCOMPARE(b.samples.back().ledger.dissipatedSliding, 0.0);
}

void TestLedger::csvColumnsAreTheLedger() {
    // The exported columns carry the ledger under their names in core/physics/ledger.h, in joules.
    const char* names[] = {"ke_shell", "ke_case", "ke_rotor", "pe", "work_motor", "dissipated_sliding",
                           "dissipated_rolling", "dissipated_spin", "dissipated_internal"};
    const Run run = simulate(presetWith("case2"), 2.0);
    const Sample& s = run.samples.back();
    const CsvRow row = csvRow(s);
    const double expected[] = {s.ledger.keShell, s.ledger.keCase, s.ledger.keRotor, s.ledger.pe, s.ledger.workMotor,
                               s.ledger.dissipatedSliding, s.ledger.dissipatedRolling, s.ledger.dissipatedSpin,
                               s.ledger.dissipatedInternal};
    double sum = 0, energy = NAN;
    for (std::size_t c = 0; c < kCsvColumns; ++c)
        if (csvColumns()[c].name == std::string("energy")) energy = row[c];
    for (int k = 0; k < 9; ++k) {
        std::size_t found = kCsvColumns;
        for (std::size_t c = 0; c < kCsvColumns; ++c)
            if (csvColumns()[c].name == std::string(names[k])) found = c;
        QVERIFY2(found < kCsvColumns, names[k]);
        QCOMPARE(csvColumns()[found].unit, "J");
        QCOMPARE(row[found], expected[k]);
        if (k < 4) sum += row[found];
    }
    QVERIFY(std::abs(energy - sum) <= 1e-14 * std::abs(energy));
}

QTEST_GUILESS_MAIN(TestLedger)
#include "test_ledger.moc"
