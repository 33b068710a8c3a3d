// The motor's controllers behind one interface (core/control): a sampled controller holds its
// torque between samples and every sample instant is a boundary of the integration; the model
// clips the torque per case-frame component; the controllers are one list, read by the
// parameter rules.
#include "support.h"

#include "core/control/baseline.h"
#include "core/control/controllers.h"
#include "core/control/feedback.h"
#include "core/control/impulse.h"

#include <QtTest>

#include <cmath>

using namespace gyro;
using namespace gyro::test;

namespace {

constexpr double kPeriod = 0.05;  // s

// A sampled law that damps the shell's roll rate, with a torque that also counts its samples
// (so that two samples never give the same torque); it logs what it senses at each sample.
class SampledDamper final : public control::Controller {
public:
    SampledDamper(std::vector<control::Observation>* log, int* continuousCalls)
        : m_log(log), m_continuousCalls(continuousCalls) {}
    double samplePeriod() const override { return kPeriod; }
    Vec3 torque(const control::Observation&) const override {
        ++*m_continuousCalls;  // a sampled controller's continuous law is never the model's
        return Vec3::Zero();
    }
    Vec3 sample(const control::Observation& o) override {
        m_log->push_back(o);
        return Vec3(-0.02 * o.shellRate.y(), 0.001 * static_cast<double>(m_log->size()), 0);
    }

private:
    std::vector<control::Observation>* m_log;
    int* m_continuousCalls;
};

}  // namespace

class TestControl : public QObject {
    Q_OBJECT

private slots:
    void sampledControllerHoldsItsTorque();
    void torqueIsClippedPerCaseComponent();
    void impulseSwitchesAreBoundaries();
    void controllersAreOneList();
    void baselineIsControllerTwoWithAPositionLoop();
};

void TestControl::sampledControllerHoldsItsTorque() {
    // Case 2's robot rolling, driven by a 20 Hz sampled law for 1 s.
    const Parameters p = presetWith("case2", {"controller=none"});
    Simulation sim(p, SimulationSettings{});
    std::vector<control::Observation> log;
    int continuousCalls = 0;
    sim.useController([&] { return std::make_unique<SampledDamper>(&log, &continuousCalls); });
    std::vector<Sample> samples;
    QCOMPARE(sim.advanceTo(1.0, [&](const Sample& s) { samples.push_back(s); }), RunStatus::Finished);

    // One sample at every multiple of the period, t = 0 and the end included, each at exactly
    // that instant: the integration stopped there.
    QCOMPARE(log.size(), std::size_t(21));
    for (std::size_t k = 0; k < log.size(); ++k) QCOMPARE(log[k].t, static_cast<double>(k) * kPeriod);
    QCOMPARE(continuousCalls, 0);

    // Between two sample instants every output sample carries the torque of the last sample,
    // unchanged: it is held, not re-evaluated.
    int checked = 0;
    for (const Sample& s : samples) {
        const double k = std::floor(s.t / kPeriod);
        if (std::abs(s.t - k * kPeriod) < 1e-9 || std::abs(s.t - (k + 1) * kPeriod) < 1e-9) continue;
        const control::Observation& o = log.at(static_cast<std::size_t>(k));
        const Vec3 held(-0.02 * o.shellRate.y(), 0.001 * (k + 1), 0);
        QVERIFY2(s.contact.motorTorque == held, qPrintable(QString("t = %1 s").arg(s.t)));
        ++checked;
    }
    QCOMPARE(checked, 80);  // the 101 samples of [0, 1], less the 21 at multiples of the period

    // What it sensed is the run's state at that instant (the sample of the run at 0.5 s).
    const Sample& half = samples.at(50);
    QCOMPARE(half.t, 0.5);
    QVERIFY((log[10].shellRate - vec3At(half.x, idx::w1)).norm() < 1e-12);
    QVERIFY((log[10].position - vec3At(half.x, idx::r0)).norm() < 1e-12);

    // A reset starts a fresh controller, which samples at t = 0 again.
    log.clear();
    sim.reset();
    QCOMPARE(log.size(), std::size_t(1));
    QCOMPARE(log[0].t, 0.0);
}

void TestControl::torqueIsClippedPerCaseComponent() {
    const Parameters p = presetWith("case1", {"controller=impulse", "impulse=2,-3,0.25", "impulse_start=0"});
    const State x = Model::initialState(p);
    const auto controller = makeController(p);
    controller->startSegment(0.0);  // inside the impulse
    SegmentContext ctx;
    ctx.params = &p;
    ctx.controller = controller.get();
    State dxdt;
    ContactSolution given, clipped;
    Model::derivative(x, dxdt, ctx, &given);  // no limit: the torque as the controller gives it
    QVERIFY(given.motorTorque == Vec3(2, -3, 0.25));
    const Vec3 caseAcceleration = vec3At(dxdt, idx::w2);

    ctx.torqueLimit = 0.5;  // N m per case-frame component
    Model::derivative(x, dxdt, ctx, &clipped);
    QVERIFY(clipped.motorTorque == Vec3(0.5, -0.5, 0.25));
    QVERIFY(clipped.motorTorqueInertial.isApprox(rotationMatrix(quatAt(x, idx::p)) * rotationMatrix(quatAt(x, idx::q)) *
                                                 Vec3(0.5, -0.5, 0.25)));
    QVERIFY((vec3At(dxdt, idx::w2) - caseAcceleration).norm() > 1e-3);  // the clipped torque is the one that acts
}

void TestControl::impulseSwitchesAreBoundaries() {
    const control::ImpulseController kick(Vec3(0, 1, 0), 1.0, 0.25);
    QCOMPARE(kick.nextSwitch(0.0), 1.0);
    QCOMPARE(kick.nextSwitch(1.0), 1.25);
    QCOMPARE(kick.nextSwitch(1.25), control::kNever);

    // A run with a kick at 0.31 s for 0.07 s: its torque is on exactly inside [0.31, 0.38).
    const Run run = simulate(presetWith("case1", {"controller=impulse", "impulse_start=0.31", "impulse_t=0.07"}), 0.5);
    for (const Sample& s : run.samples) {
        const bool inside = s.t > 0.31 + 1e-9 && s.t < 0.38 - 1e-9;
        const bool outside = s.t < 0.31 - 1e-9 || s.t > 0.38 + 1e-9;
        if (inside) QVERIFY2(s.contact.motorTorque.norm() > 0, qPrintable(QString("t = %1 s").arg(s.t)));
        if (outside) QVERIFY2(s.contact.motorTorque.norm() == 0, qPrintable(QString("t = %1 s").arg(s.t)));
    }
}

void TestControl::controllersAreOneList() {
    const auto list = control::controllers();
    QCOMPARE(list.size(), std::size_t(5));
    const char* names[] = {"none", "impulse", "feedback", "goal", "baseline"};
    Parameters p = Parameters::defaults();
    for (std::size_t i = 0; i < list.size(); ++i) {
        QCOMPARE(QString(list[i].name), QString(names[i]));
        setParameter(p, "controller", list[i].name);
        QCOMPARE(static_cast<std::size_t>(p.controller), i);
        QCOMPARE(QString(controllerName(p.controller)), QString(list[i].name));
        setParameter(p, "controller", std::to_string(i));
        QCOMPARE(static_cast<std::size_t>(p.controller), i);
        QVERIFY(list[i].make(control::ControllerSettings{}) != nullptr);
    }
    try {
        setParameter(p, "controller", "pid");
        QFAIL("a controller that is not in the list was taken");
    } catch (const InputError& e) {
        QCOMPARE(QString(e.what()),
                 QString("parameter controller: 'pid' is not a controller (allowed: none, impulse, feedback, goal or baseline (or 0, 1, 2, 3, 4))"));
    }
}

void TestControl::baselineIsControllerTwoWithAPositionLoop() {
    // Far from the goal the wanted speed is 0.15 m/s towards it; near it 0.5 1/s times the error.
    // Either way the torque is controller 2's with w_d = e_z x v_d / r.
    const double K1 = 1.3, K2 = 0.7, r = 0.15;
    const Vec3 goal(1, 0.5, 0.2);  // its z is ignored
    control::BaselineController baseline(K1, K2, goal, r);
    control::Observation o;
    o.caseFrame = Eigen::AngleAxisd(0.4, Vec3(1, 2, 3).normalized()).toRotationMatrix();
    o.shellRate = Vec3(0.3, -0.2, 0.05);
    o.caseRate = Vec3(-0.1, 0.4, 2.0);
    const auto controllerTwo = [&](const Vec3& wantedSpeed) {
        control::FeedbackController feedback(K1, K2, Vec3::UnitZ().cross(wantedSpeed) / r, INFINITY);
        feedback.startSegment(0);
        return feedback.torque(o);
    };
    o.position = Vec3(-2, -3.5, 0.15);  // 5 m away along (3, 4)
    QVERIFY((baseline.torque(o) - controllerTwo(Vec3(0.09, 0.12, 0))).norm() < 1e-12);
    o.position = Vec3(0.97, 0.54, 0.15);  // 5 cm away along (0.6, -0.8): 25 mm/s
    QVERIFY((baseline.torque(o) - controllerTwo(Vec3(0.015, -0.02, 0))).norm() < 1e-12);
    o.position = Vec3(1, 0.5, 0.15);  // at the goal: controller 2 holding the shell still
    QVERIFY((baseline.torque(o) - controllerTwo(Vec3::Zero())).norm() == 0);
    QVERIFY(baseline.torque(o).norm() > 0.1);  // the rates above are not nothing
}

QTEST_APPLESS_MAIN(TestControl)
#include "test_control.moc"
