// The goal controller on the real simulation (events, stick/slip, the default tolerances):
// Case 3's robot sent to a goal and held there with its gyro hanging, a circle followed, the
// torque limit on every controller, the offset estimate, the true offset fed forward, a goal
// changed in a session replayed to the bit, and the refusal of each new row's bad values
// (docs/control.md).
#include "support.h"

#include "app/cli/cli.h"
#include "app/cli/runstats.h"
#include "app/cli/sweep.h"
#include "core/control/path.h"
#include "core/control/goal.h"
#include "core/files/export.h"
#include "core/files/sessionfile.h"
#include "core/physics/session.h"

#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <sstream>

using namespace gyro;
using namespace gyro::test;

namespace {

const Vec3 kGoal(1, 0.5, 0);  // m, the case3-goal preset's

double distanceTo(const Sample& s, const Vec3& point) {
    const Vec3 p = vec3At(s.x, idx::r0);
    return std::hypot(p.x() - point.x(), p.y() - point.y());
}

double speedOf(const Sample& s) { return vec3At(s.x, idx::v).norm(); }

// docs/control.md section 3: at rest the inner subsystem's mass centre hangs straight below the
// centre, so the spin axis makes with the vertical the angle between a3^(2) and -c23^(2).
double hangingTilt(const Vec3& c23) { return std::acos(-c23.z() / c23.norm()); }

std::string refusal(std::initializer_list<const char*> assignments) {
    try {
        presetWith("case3", assignments);
    } catch (const InputError& e) {
        return e.what();
    }
    return "accepted";
}

}  // namespace

class TestGoal : public QObject {
    Q_OBJECT

private slots:
    void holdsTheGoalWithTheGyroHanging();
    void followsACircle();
    void torqueLimitClipsEveryController();
    void estimatesTheOffset();
    void trueOffsetFedForward();
    void goalChangeReplaysToTheBit();
    void refusesBadValues_data();
    void refusesBadValues();
    void waypointsAreNotSwept();
    void distanceToEachPath();
    void meterFollowsTheGoalInForce();
    void pathRmsErrorIsTheDistanceToThePath();
    void baselineIsMeasuredAsAGoalRun();
    void sweepRowsHaveTheGoalColumns();
};

void TestGoal::holdsTheGoalWithTheGyroHanging() {
    const Parameters p = presetWith("case3-goal");
    QVERIFY(p.controller == ControllerKind::Goal && !p.offset_feedforward);
    const Run run = simulate(p, 60);
    QCOMPARE(run.status, RunStatus::Finished);
    const double hanging = hangingTilt(innerOffsetMoment(p));  // 1.127 rad
    double at30 = NAN, errorMax = 0, speedMax = 0, tiltOff = 0, tiltMax = 0;
    for (const Sample& s : run.samples) {
        tiltMax = std::max(tiltMax, s.diagnostics.tilt);
        if (s.t == 30) at30 = distanceTo(s, kGoal);
        if (s.t < 30) continue;
        errorMax = std::max(errorMax, distanceTo(s, kGoal));
        speedMax = std::max(speedMax, speedOf(s));
        tiltOff = std::max(tiltOff, std::abs(s.diagnostics.tilt - hanging));
    }
    // The targets: within 5 mm by 30 s; from 30 to 60 s within 5 mm at under 1 mm/s.
    QVERIFY2(at30 < 0.005, qPrintable(QString("error at 30 s: %1 mm").arg(1000 * at30)));
    QVERIFY2(errorMax < 0.005, qPrintable(QString("largest error over [30, 60] s: %1 mm").arg(1000 * errorMax)));
    QVERIFY2(speedMax < 0.001, qPrintable(QString("largest speed over [30, 60] s: %1 mm/s").arg(1000 * speedMax)));
    // The tilt grows to the hanging equilibrium and stops there: it never passes it by more than
    // the swing that is left, and over [30, 60] s it stays within 0.1 rad of it (the case's
    // heading on the hanging set and its slow swing move it by a few hundredths).
    QVERIFY2(tiltOff < 0.1, qPrintable(QString("tilt off the hanging %1 rad by %2 rad").arg(hanging).arg(tiltOff)));
    QVERIFY2(tiltMax < hanging + 0.1, qPrintable(QString("largest tilt %1 rad").arg(tiltMax)));
}

void TestGoal::followsACircle() {
    // A circle of 0.5 m about (0, 0.5) m starts at (0, 0), where the robot is, heading along +x.
    const double radius = 0.5, speed = 0.1;
    const Parameters p = presetWith("case3", {"controller=goal", "goal=0,0.5,0", "path=circle", "path_radius=0.5",
                                              "path_speed=0.1"});
    const double lap = 2 * M_PI * radius / speed;  // 31.4 s
    const double from = lap / 4, to = from + 2 * lap;
    const Run run = simulate(p, to);
    QCOMPARE(run.status, RunStatus::Finished);
    double squares = 0, turned = 0, lastAngle = NAN;
    int n = 0;
    for (const Sample& s : run.samples) {
        if (s.t < from) continue;
        const Vec3 r = vec3At(s.x, idx::r0) - Vec3(0, 0.5, 0);
        const double crossTrack = std::hypot(r.x(), r.y()) - radius;
        squares += crossTrack * crossTrack;
        ++n;
        const double angle = std::atan2(r.y(), r.x());
        if (std::isfinite(lastAngle)) turned += std::remainder(angle - lastAngle, 2 * M_PI);
        lastAngle = angle;
    }
    const double rms = std::sqrt(squares / n);
    QVERIFY2(rms < 0.01, qPrintable(QString("RMS cross-track error %1 mm").arg(1000 * rms)));
    // And it went round: two laps anticlockwise, as the reference did, within 2 % (it lags the
    // reference by the position loop's small along-track error, the same at both ends).
    QVERIFY2(std::abs(turned - 4 * M_PI) < 0.02 * 4 * M_PI, qPrintable(QString("turned %1 rad").arg(turned)));
}

void TestGoal::torqueLimitClipsEveryController() {
    const double limit = 0.05;  // N m
    const auto largest = [](const Run& run) {
        double m = 0;
        for (const Sample& s : run.samples) m = std::max(m, s.contact.motorTorque.cwiseAbs().maxCoeff());
        return m;
    };
    // The goal controller asks for 0.89 N m at its first sample (K1 w_d at v_max), controller 2 for
    // 1 N m, the impulse for 1 N m: each is held to the limit, and reaches it.
    const Run goal = simulate(presetWith("case3-goal", {"tau_max=0.05"}), 10);
    const Run feedback = simulate(presetWith("case2", {"tau_max=0.05"}), 10);
    const Run kick = simulate(presetWith("case1", {"tau_max=0.05"}), 2);
    for (const Run* run : {&goal, &feedback, &kick}) {
        QCOMPARE(run->status, RunStatus::Finished);
        QCOMPARE(largest(*run), limit);
    }
    // The kick's impulse is the limit times its duration, 0.05 N m x 0.08 s = 0.004 N m s in
    // place of 0.08: the shell rolls at r 0.004 / (J1x + M r^2) (MODEL.md section 7), within
    // 1 % as the unclipped Case 1 does at 0.0976 m/s.
    const Parameters p = presetWith("case1");
    const double expected = p.r * limit * p.impulse_t / (p.J1.x() + (p.m1 + p.m2 + p.m3) * p.r * p.r);
    const double rolling = speedOf(kick.samples.back());
    QVERIFY2(std::abs(rolling - expected) < 0.01 * expected,
             qPrintable(QString("rolls at %1 m/s, expected %2").arg(rolling).arg(expected)));
}

void TestGoal::estimatesTheOffset() {
    // The controller never reads R2 and R3; from its sensed rates, its own torque and the nominal
    // inertias its estimate of c23^(2) = m2 R2 + m3 R3 (0.0224 kg m) must come within 1 % by
    // 20 s. The tolerance: the momentum balance it solves leaves out the offsets' own inertia,
    // m2 |R2|^2 + m3 |R3|^2 = 4e-4 kg m^2 or 2 % of the case's, which acts only through the case's
    // rates, and the centre's acceleration is taken from velocity differences over 2 ms.
    const Parameters p = presetWith("case3-goal");
    const Vec3 truth = innerOffsetMoment(p);
    Simulation sim(p, SimulationSettings{});
    QVERIFY(sim.controller().offsetMomentEstimate().has_value());
    QCOMPARE(sim.controller().offsetMomentEstimate()->norm(), 0.0);  // it starts knowing nothing
    QCOMPARE(sim.advanceTo(20, {}), RunStatus::Finished);
    const Vec3 estimate = *sim.controller().offsetMomentEstimate();
    QVERIFY2((estimate - truth).norm() < 0.01 * truth.norm(),
             qPrintable(QString("estimate [%1, %2, %3] kg m, truth [%4, %5, %6]")
                            .arg(estimate.x()).arg(estimate.y()).arg(estimate.z())
                            .arg(truth.x()).arg(truth.y()).arg(truth.z())));
    // Its effect: the hanging attitude it predicts is the true one to 0.01 rad.
    QVERIFY(std::abs(hangingTilt(estimate) - hangingTilt(truth)) < 0.01);
    // A controller that estimates nothing says so.
    QVERIFY(!Simulation(presetWith("case3"), SimulationSettings{}).controller().offsetMomentEstimate());
}

void TestGoal::trueOffsetFedForward() {
    // Told the true offset, the controller cancels its gravity torque on the case. At t = 0 the
    // two runs are in the same state, and their torques differ by exactly that torque,
    // -g e_z x c23, in the case frame (aligned with the floor's at the start).
    const Parameters plain = presetWith("case3-goal");
    const Parameters told = presetWith("case3-goal", {"offset_feedforward=on"});
    const Run a = simulate(plain, 60), b = simulate(told, 60);
    QCOMPARE(b.status, RunStatus::Finished);
    const Vec3 cancelled = -plain.g * Vec3::UnitZ().cross(innerOffsetMoment(plain));
    QVERIFY((b.samples.front().contact.motorTorque - a.samples.front().contact.motorTorque - cancelled).norm() < 1e-12);
    // What it changes: nothing lasting. Only gravity and friction change H about the contact
    // point (docs/control.md (1)); a torque the motors put on the case is taken from the shell,
    // whose rate loop hands it back within I_P / K1 = 0.12 s. So the gyro still tilts to the
    // hanging attitude, where gravity has no torque, and the robot still comes to the goal.
    const double hanging = hangingTilt(innerOffsetMoment(told));
    QVERIFY(std::abs(b.samples.back().diagnostics.tilt - hanging) < 0.1);
    QVERIFY(distanceTo(b.samples.back(), kGoal) < 0.005);
    QVERIFY(speedOf(b.samples.back()) < 0.001);
}

void TestGoal::goalChangeReplaysToTheBit() {
    // Case 3's robot sent to (1, 0.5) m; at 7.3 s the goal moves to (0.4, -0.2) m, at 12.05 s the
    // path becomes a circle about it. Through the session file and replayed twice.
    Session session;
    session.presetName = "case3-goal";
    session.start = presetWith("case3-goal");
    session.duration = 20;
    const auto change = [&](double t, std::vector<Assignment> assignments) {
        SessionChange c;
        c.t = t;
        c.assignments = std::move(assignments);
        session.timeline.push_back(c);
    };
    change(7.3, {{"goal", "0.4,-0.2,0"}});
    change(12.05, {{"path", "circle"}, {"path_radius", "0.3"}});
    const Session read = sessionFromJson(sessionToJson(session, "gyrosphere test"));
    const auto replayCsv = [&] {
        std::ostringstream csv;
        csv << csvHeader() << '\n';
        const auto sim = replaySession(read, [&](const Sample& s) { writeCsvRow(csv, s); });
        return std::make_pair(csv.str(), std::string(runStatusName(sim->status())));
    };
    const auto [first, firstStatus] = replayCsv();
    const auto [second, secondStatus] = replayCsv();
    QCOMPARE(firstStatus, std::string("finished"));
    QCOMPARE(secondStatus, std::string("finished"));
    QVERIFY(first.size() > 100000);
    QVERIFY(first == second);
    // The changes acted: a run without them ends elsewhere.
    std::ostringstream unchanged;
    unchanged << csvHeader() << '\n';
    Simulation sim(session.start, SimulationSettings{});
    sim.advanceTo(20, [&](const Sample& s) { writeCsvRow(unchanged, s); });
    QVERIFY(unchanged.str() != first);
}

void TestGoal::refusesBadValues_data() {
    QTest::addColumn<QString>("assignment");
    QTest::addColumn<QString>("message");
    const QString inRange = "a number in ";
    QTest::newRow("goal-z") << "goal=1,0.5,0.2"
                            << "parameter goal = 1,0.5,0.2 is not physical: the goal is a point on the floor: its z must be 0 (give x,y,0)";
    QTest::newRow("goal-two-numbers") << "goal=1,0.5"
                                      << "parameter goal: '1,0.5' has 2 component(s) (allowed: three numbers x,y,z, each in [-1000, 1000])";
    QTest::newRow("goal-far") << "goal=2000,0,0"
                              << "parameter goal = 2000,0,0 is out of range (allowed: three numbers x,y,z, each in [-1000, 1000])";
    QTest::newRow("path") << "path=square"
                          << "parameter path: 'square' is not a path (allowed: point, waypoints, circle or figure8 (or 0, 1, 2, 3))";
    const QString points = "1 to 64 points x,y separated by ';', each number in [-1000, 1000]";
    QTest::newRow("waypoints-empty") << "waypoints=" << "parameter waypoints: '' has no point (allowed: " + points + ")";
    QTest::newRow("waypoints-one-number") << "waypoints=0,0;1"
                                          << "parameter waypoints: point 2 '1' has 1 component(s) (allowed: " + points + ")";
    QTest::newRow("waypoints-z") << "waypoints=0,0,0"
                                 << "parameter waypoints: point 1 '0,0,0' has 3 component(s) (allowed: " + points + ")";
    QTest::newRow("waypoints-far") << "waypoints=0,0;2000,0"
                                   << "parameter waypoints = 0,0;2000,0 is out of range (allowed: " + points + ")";
    QTest::newRow("waypoints-not-a-number") << "waypoints=0,0;x,1"
                                            << "parameter waypoints: '0,0;x,1' is not a number (allowed: " + points + ")";
    QString many = "waypoints=0,0";
    for (int i = 1; i < 65; ++i) many += QString(";%1,0").arg(i);
    QTest::newRow("waypoints-65") << many << "parameter waypoints: '" + many.mid(10) + "' has 65 points (allowed: " + points + ")";
    QTest::newRow("path_speed") << "path_speed=0.2" << "parameter path_speed = 0.2 is out of range (allowed: " + inRange + "[0, 0.12])";
    QTest::newRow("path_radius") << "path_radius=0" << "parameter path_radius = 0 is out of range (allowed: " + inRange + "(0, 100])";
    QTest::newRow("goal_kp") << "goal_kp=-1" << "parameter goal_kp = -1 is out of range (allowed: " + inRange + "[0, 100])";
    QTest::newRow("goal_ki") << "goal_ki=nan" << "parameter goal_ki: 'nan' is not finite (allowed: " + inRange + "[0, 100])";
    QTest::newRow("goal_Kz") << "goal_Kz=1e4" << "parameter goal_Kz = 1e4 is out of range (allowed: " + inRange + "[0, 1000])";
    QTest::newRow("goal_Kc") << "goal_Kc=-0.5" << "parameter goal_Kc = -0.5 is out of range (allowed: " + inRange + "[0, 1000])";
    QTest::newRow("goal_dt-range") << "goal_dt=0" << "parameter goal_dt = 0 is out of range (allowed: " + inRange + "[0.0001, 1])";
    // docs/control.md section 8: held every 5 ms the goal controller diverges (614 T_s > 2).
    QTest::newRow("goal_dt-diverges")
        << "goal_dt=0.005"
        << "parameter goal_dt = 0.005 is not physical: the goal controller's held torque would diverge: its fastest mode, "
           "about (goal_Kz + goal_Kc + 2 K1) / (J2x + J3x) = 631 1/s, times goal_dt must stay below 2; at these gains "
           "goal_dt may be at most 0.00316 s";
    // A light shell: while it slips, the shell-rate loop turns it on J1 alone, faster than the case.
    QTest::newRow("goal_dt-slipping")
        << "J1=0.001,0.001,0.001"
        << "parameter goal_dt = 0.002 is not physical: the goal controller's held torque would diverge: its fastest mode, "
           "the shell-rate loop on a slipping shell, about K1 (1 / J1 + 1 / (J2x + J3x)) = 1049 1/s, times goal_dt must "
           "stay below 2; at these gains goal_dt may be at most 0.0019 s";
    QTest::newRow("offset_feedforward") << "offset_feedforward=maybe"
                                        << "parameter offset_feedforward: 'maybe' is not a switch value (allowed: on or off)";
    QTest::newRow("tau_max-zero") << "tau_max=0" << "parameter tau_max = 0 is out of range (allowed: " + inRange + "(0, 1000000])";
    QTest::newRow("tau_max-inf") << "tau_max=inf" << "parameter tau_max: 'inf' is not finite (allowed: " + inRange + "(0, 1000000])";
}

void TestGoal::refusesBadValues() {
    QFETCH(QString, assignment);
    QFETCH(QString, message);
    const QByteArray text = assignment.toUtf8();
    QCOMPARE(QString::fromStdString(refusal({"controller=goal", text.constData()})), message);
}

void TestGoal::waypointsAreNotSwept() {
    try {
        app::parseCommandLine({"--headless", "--preset", "case3-goal", "--sweep", "waypoints=0,0;1,1", "--out-dir", "/tmp/x"});
        QFAIL("a sweep of the waypoints was taken");
    } catch (const InputError& e) {
        QCOMPARE(QString(e.what()), QString("option --sweep 'waypoints=0,0;1,1': waypoints is a list of points, not a "
                                            "number; a sweep varies one scalar parameter"));
    }
}

void TestGoal::distanceToEachPath() {
    control::PathSettings path;
    path.goal = Vec3(1, 2, 0);
    QCOMPARE(control::distanceToPath(path, Vec3(4, 6, 0.3)), 5.0);  // the point: 3-4-5, z ignored
    path.kind = control::PathKind::Waypoints;
    path.waypoints = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0)};
    QCOMPARE(control::distanceToPath(path, Vec3(0.5, 0.2, 0)), 0.2);    // beside the first leg
    QCOMPARE(control::distanceToPath(path, Vec3(1.25, 0.5, 0)), 0.25);  // beside the second
    QCOMPARE(control::distanceToPath(path, Vec3(-3, -4, 0)), 5.0);      // before the first corner
    QCOMPARE(control::distanceToPath(path, Vec3(1, 3, 0)), 2.0);        // past the last
    path.kind = control::PathKind::Circle;
    path.radius = 0.5;
    QCOMPARE(control::distanceToPath(path, Vec3(1, 2.75, 0)), 0.25);  // outside
    QCOMPARE(control::distanceToPath(path, Vec3(1.1, 2, 0)), 0.4);    // inside
    path.kind = control::PathKind::Figure8;  // loops about (1, 2.5) and (1, 1.5)
    QCOMPARE(control::distanceToPath(path, Vec3(1, 3.5, 0)), 0.5);
    QCOMPARE(control::distanceToPath(path, Vec3(1, 0.5, 0)), 0.5);
    QCOMPARE(control::distanceToPath(path, Vec3(1, 2, 0)), 0.0);  // the crossing
}

void TestGoal::meterFollowsTheGoalInForce() {
    // Case 3's robot sent to (1, 0.5) m, and at 2 s to (0.2, 0.1) m.
    Session session;
    session.presetName = "case3-goal";
    session.start = presetWith("case3-goal");
    session.duration = 3;
    SessionChange change;
    change.t = 2;
    change.assignments = {{"goal", "0.2,0.1,0"}};
    session.timeline.push_back(change);
    app::RunMeter followed(session), atStart(session.start);
    std::vector<Sample> samples;
    const auto sim = replaySession(session, [&](const Sample& s) {
        followed.add(s);
        atStart.add(s);
        samples.push_back(s);
    });
    const app::RunStatistics st = followed.finish(*sim), st0 = atStart.finish(*sim);
    QVERIFY(st.goal.applies && !st.goal.pathApplies);
    const Sample& last = samples.back();
    QCOMPARE(st.headline.goalErrorFinal, distanceTo(last, Vec3(0.2, 0.1, 0)));
    QCOMPARE(st0.headline.goalErrorFinal, distanceTo(last, kGoal));
    QVERIFY(std::abs(st.headline.goalErrorFinal - st0.headline.goalErrorFinal) > 0.5);  // the goals are 0.89 m apart
    // Not there at 3 s: no time to the goal, no hold speed.
    QVERIFY(std::isnan(st.headline.timeToGoal) && std::isnan(st.headline.holdSpeedMax));
    // The torque peak and the offset estimate beside the truth.
    double peak = 0;
    for (const Sample& s : samples) peak = std::max(peak, s.contact.motorTorque.cwiseAbs().maxCoeff());
    QCOMPARE(st.headline.torquePeak, peak);
    QCOMPARE(st.headline.offsetEstimate, sim->controller().offsetMomentEstimate()->norm());
    QCOMPARE(st.headline.offsetMoment, innerOffsetMoment(session.start).norm());
    QVERIFY2(std::abs(st.headline.offsetEstimate / st.headline.offsetMoment - 1) < 0.05,
             qPrintable(QString("estimate %1, true %2 kg m").arg(st.headline.offsetEstimate).arg(st.headline.offsetMoment)));
}

void TestGoal::pathRmsErrorIsTheDistanceToThePath() {
    // The circle of followsACircle for 3 s: the meter's RMS against the distance to the circle by hand.
    const Parameters p = presetWith("case3", {"controller=goal", "goal=0,0.5,0", "path=circle", "path_radius=0.5",
                                              "path_speed=0.1"});
    Simulation sim(p, SimulationSettings{});
    app::RunMeter meter(p);
    double squares = 0;
    int n = 0;
    sim.advanceTo(3, [&](const Sample& s) {
        meter.add(s);
        const Vec3 r = vec3At(s.x, idx::r0) - Vec3(0, 0.5, 0);
        const double crossTrack = std::hypot(r.x(), r.y()) - 0.5;
        squares += crossTrack * crossTrack;
        ++n;
    });
    const app::RunStatistics st = meter.finish(sim);
    QVERIFY(st.goal.pathApplies && !st.goal.applies && std::isnan(st.headline.goalErrorFinal));
    const double rms = std::sqrt(squares / n);
    QVERIFY2(std::abs(st.headline.pathRmsError - rms) < 1e-12, qPrintable(QString("%1 against %2 m").arg(st.headline.pathRmsError).arg(rms)));
    QVERIFY2(rms > 1e-4 && rms < 0.02, qPrintable(QString("RMS %1 m").arg(rms)));  // it follows, not perfectly
}

void TestGoal::baselineIsMeasuredAsAGoalRun() {
    // The baseline holds the goal too: its runs get the goal's figures, and no offset estimate.
    const Parameters p = presetWith("case3-goal", {"controller=baseline"});
    Simulation sim(p, SimulationSettings{});
    app::RunMeter meter(p);
    Sample last;
    sim.advanceTo(2, [&](const Sample& s) {
        meter.add(s);
        last = s;
    });
    const app::RunStatistics st = meter.finish(sim);
    QVERIFY(st.goal.applies);
    QCOMPARE(st.headline.goalErrorFinal, distanceTo(last, kGoal));
    QVERIFY(std::isnan(st.headline.offsetEstimate) && std::isnan(st.headline.pathRmsError));
}

void TestGoal::sweepRowsHaveTheGoalColumns() {
    QTemporaryDir dir;
    const auto cl = app::parseCommandLine({"--headless", "--preset", "case3-goal", "--duration", "2", "--sweep",
                                           "goal_kp=0.5,1", "--jobs", "1", "--out-dir", dir.path().toStdString()});
    std::ostringstream out, err;
    QCOMPARE(app::runSweep(cl, out, err), 0);
    QFile table(dir.filePath("sweep.csv"));
    QVERIFY(table.open(QIODevice::ReadOnly));
    const QStringList header = QString::fromUtf8(table.readLine()).trimmed().split(',');
    const auto cell = [&](const QStringList& row, const char* name) {
        const int i = header.indexOf(name);
        if (i < 0) qFatal("no column %s", name);
        return row.value(i);
    };
    const double truth = innerOffsetMoment(presetWith("case3-goal")).norm();
    int rows = 0;
    while (!table.atEnd()) {
        const QStringList row = QString::fromUtf8(table.readLine()).trimmed().split(',');
        ++rows;
        const double x = cell(row, "final_x").toDouble(), y = cell(row, "final_y").toDouble();
        QVERIFY(std::abs(cell(row, "goal_error_final").toDouble() - std::hypot(x - 1, y - 0.5)) < 1e-12);
        QVERIFY(cell(row, "time_to_goal").isEmpty() && cell(row, "hold_speed_max").isEmpty());  // 2 s: still on its way
        QVERIFY(cell(row, "path_rms_error").isEmpty());  // a point, no path
        // The first sample asks for K1 w_d at v_max (docs/control.md section 8), within tau_max.
        const double peak = cell(row, "tau_peak").toDouble();
        QVERIFY2(peak > 0.5 && peak <= 1.0, qPrintable(cell(row, "tau_peak")));
        QCOMPARE(cell(row, "offset_moment").toDouble(), truth);
        QVERIFY(std::abs(cell(row, "offset_estimate").toDouble() / truth - 1) < 0.1);
    }
    QCOMPARE(rows, 2);
}

QTEST_APPLESS_MAIN(TestGoal)
#include "test_goal.moc"
