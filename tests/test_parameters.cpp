// The parameter table: names, defaults, round trips and the physical rules (MODEL.md 1, 3, 6).
#include "core/physics/parameters.h"
#include "core/files/presets.h"

#include <QtTest>

#include <set>

using namespace gyro;

class TestParameters : public QObject {
    Q_OBJECT

private slots:
    void everyContractNameIsInTheTable();
    void defaultsAreModelValues();
    void formatReadsBack();
    void presetsAreValid();
    void rules_data();
    void rules();
    void decimalsAreRead_data();
    void decimalsAreRead();
    void suggestsCloseNames();
};

void TestParameters::everyContractNameIsInTheTable() {
    const char* names[] = {"m1", "m2", "m3", "J1", "J2", "J3", "r", "g", "R1", "R2", "R3", "mu", "mu_k", "mu_r",
                           "mu_z", "mu_i", "v_eps", "controller", "K1", "K2", "theta_dot0", "w_d", "t_d", "impulse",
                           "impulse_t", "friction_sliding", "friction_rolling", "friction_spin", "friction_internal"};
    for (const char* n : names) QVERIFY2(findParameter(n) != nullptr, n);
    std::set<std::string> unique;
    for (const auto& spec : parameterTable()) QVERIFY2(unique.insert(spec.name).second, spec.name);
}

void TestParameters::defaultsAreModelValues() {
    const Parameters p = Parameters::defaults();
    QCOMPARE(p.m2, 2.8);
    QCOMPARE(p.J3, Vec3(0.0026, 0.0026, 0.0052));
    QCOMPARE(p.r, 0.15);
    QCOMPARE(p.mu_k, 0.3);
    QCOMPARE(p.v_eps, 1e-4);
    QCOMPARE(p.theta_dot0, 100.0);
    QCOMPARE(p.impulse_t, 0.08);
    QVERIFY(p.controller == ControllerKind::Feedback);
    validate(p);
}

void TestParameters::formatReadsBack() {
    Parameters p = Parameters::defaults();
    applyAssignment(p, "R2=0.004,-0.006,-0.007");
    applyAssignment(p, "mu_r=3.3e-4");
    applyAssignment(p, "friction_spin=off");
    for (const auto& spec : parameterTable()) {
        Parameters q = Parameters::defaults();
        setParameter(q, spec.name, formatParameter(p, spec));
        QVERIFY2(sameParameter(p, q, spec), spec.name);
    }
}

void TestParameters::presetsAreValid() {
    for (const auto& preset : presets()) validate(presetParameters(preset));
    const Parameters c3 = presetParameters(*findPreset("case3"));
    QCOMPARE(c3.R2, Vec3(0.004, -0.006, -0.007));
    QCOMPARE(c3.R3, Vec3(0, 0, 0.01));
    QCOMPARE(findPreset("case3")->duration, 70.0);
    const Parameters c1 = presetParameters(*findPreset("case1"));
    QVERIFY(c1.controller == ControllerKind::Impulse && c1.friction_sliding && !c1.friction_rolling &&
            !c1.friction_spin && !c1.friction_internal);
}

void TestParameters::rules_data() {
    QTest::addColumn<QString>("assignment");
    QTest::addColumn<QString>("named");
    QTest::addColumn<QString>("rule");
    QTest::newRow("negative-mass") << "m1=-1" << "m1" << "out of range";
    QTest::newRow("zero-radius") << "r=0" << "r" << "out of range";
    QTest::newRow("zero-inertia") << "J1=0,0.015,0.015" << "J1" << "out of range";
    QTest::newRow("triangle") << "J2=0.001,0.001,0.02" << "J2" << "triangle inequality";
    QTest::newRow("offset-outside") << "R2=0.2,0,0" << "R2" << "inside the shell";
    QTest::newRow("offset-on-shell") << "R1=0,0,-0.15" << "R1" << "inside the shell";
    QTest::newRow("kinetic-above-static") << "mu_k=0.9" << "mu_k" << "may not exceed";
    QTest::newRow("negative-coefficient") << "mu_i=-0.1" << "mu_i" << "out of range";
    QTest::newRow("nan") << "mu=nan" << "mu" << "not finite";
    QTest::newRow("infinite-gain") << "K1=inf" << "K1" << "not finite";
    QTest::newRow("text-for-number") << "mu=abc" << "mu" << "not a number";
    QTest::newRow("short-vector") << "R2=0.1,0.2" << "R2" << "2 component(s)";
    QTest::newRow("bad-switch") << "friction_spin=maybe" << "friction_spin" << "on or off";
    QTest::newRow("bad-controller") << "controller=pid" << "controller" << "none, impulse, feedback, goal or baseline";
    QTest::newRow("zero-v_eps") << "v_eps=0" << "v_eps" << "out of range";
    // v_eps below what explicit steppers integrate (1e-12) and below what its square
    // holds (1e-300, which made the forces NaN).
    QTest::newRow("v_eps-1e-12") << "v_eps=1e-12" << "v_eps" << "out of range (allowed: a number in [1e-06, 1])";
    QTest::newRow("v_eps-1e-300") << "v_eps=1e-300" << "v_eps" << "out of range";
    // Numbers are read as decimals, whole.
    QTest::newRow("hex") << "K1=0x10" << "K1" << "'0x10' is not a number";
    QTest::newRow("hex-float") << "K1=0x1p3" << "K1" << "'0x1p3' is not a number";
    QTest::newRow("trailing-text") << "K1=2abc" << "K1" << "'2abc' is not a number";
    QTest::newRow("two-points") << "K1=1.2.3" << "K1" << "'1.2.3' is not a number";
    QTest::newRow("double-sign") << "K1=+-1" << "K1" << "'+-1' is not a number";
    QTest::newRow("nan-with-payload") << "K1=nan(1)" << "K1" << "'nan(1)' is not a number";
    QTest::newRow("overflow") << "K1=1e999" << "K1" << "beyond what a double holds";
    QTest::newRow("subnormal") << "mu_r=1e-320" << "mu_r" << "beyond what a double holds";
    QTest::newRow("hex-in-a-list") << "w_d=0,0x1,0" << "w_d" << "is not a number";
    QTest::newRow("switch-as-fraction") << "friction_spin=0.5" << "friction_spin" << "on or off";
    QTest::newRow("no-equals") << "mu" << "mu" << "NAME=VALUE";
}

void TestParameters::rules() {
    QFETCH(QString, assignment);
    QFETCH(QString, named);
    QFETCH(QString, rule);
    Parameters p = Parameters::defaults();
    try {
        applyAssignment(p, assignment.toStdString());
        validate(p);
        QFAIL("accepted");
    } catch (const InputError& e) {
        const QString msg = e.what();
        QVERIFY2(QRegularExpression("(?<![A-Za-z0-9_])" + QRegularExpression::escape(named) + "(?![A-Za-z0-9_])")
                     .match(msg)
                     .hasMatch(),
                 qPrintable(msg));
        QVERIFY2(msg.contains(rule), qPrintable(msg));
    }
}

void TestParameters::decimalsAreRead_data() {
    QTest::addColumn<QString>("text");
    QTest::addColumn<double>("value");
    QTest::newRow("integer") << "16" << 16.0;
    QTest::newRow("leading-plus") << "+2.5" << 2.5;
    QTest::newRow("negative") << "-0.5" << -0.5;
    QTest::newRow("point-first") << ".25" << 0.25;
    QTest::newRow("point-last") << "3." << 3.0;
    QTest::newRow("exponent") << "1e-4" << 1e-4;
    QTest::newRow("capital-exponent") << "2.5E+3" << 2500.0;
    QTest::newRow("zero-exponent-underflow") << "0e-500" << 0.0;
}

void TestParameters::decimalsAreRead() {
    QFETCH(QString, text);
    QFETCH(double, value);
    double x = -1;
    QCOMPARE(int(parseDecimal(text.toStdString(), x)), int(NumberText::Number));
    QCOMPARE(x, value);
}

void TestParameters::suggestsCloseNames() {
    QCOMPARE(suggestParameter("mu_kk").value_or(""), std::string("mu_k"));
    QCOMPARE(suggestParameter("K11").value_or(""), std::string("K1"));
    QCOMPARE(suggestParameter("theta_dot").value_or(""), std::string("theta_dot0"));
    QVERIFY(!suggestParameter("completely_unrelated").has_value());
}

QTEST_APPLESS_MAIN(TestParameters)
#include "test_parameters.moc"
