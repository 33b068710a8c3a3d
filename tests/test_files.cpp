// Session and parameter-set files: round trips, every way a file can be wrong (each refused
// with the place in the file named), atomic writes where nothing can be written, the presets
// shipped as files, and a sweep's table against its own runs.
#include "app/cli/sweep.h"
#include "core/files/export.h"
#include "core/files/fileio.h"
#include "core/physics/precession.h"
#include "core/files/sessionfile.h"
#include "ui/widgets/settingsfile.h"

#include <QDir>
#include <QDirIterator>
#include <QRegularExpression>
#include <QSettings>
#include <QElapsedTimer>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

#include <sstream>
#include <sys/file.h>
#include <sys/stat.h>
#include <fcntl.h>
#include <unistd.h>

using namespace gyro;

namespace {

Session sampleSession() {
    Session s;
    s.presetName = "case3";
    s.start = presetParameters(*findPreset("case3"));
    s.start.K1 = 0.1 + 0.2;  // a value with no short decimal form
    s.settings.integrator.stepper = StepperKind::Rkck54;
    s.settings.integrator.rtol = 1e-9;
    s.settings.sampleInterval = 0.02;
    s.duration = 4.25;
    s.timeline.push_back({0.123456789012345, ChangeKind::Parameters, {{"K1", "2.5"}, {"R2", "0.001,0,-0.002"}}, {}});
    s.timeline.push_back({1.0, ChangeKind::Kick, {{"controller", "impulse"}, {"impulse_start", "1"}}, {}});
    s.timeline.push_back({2.0, ChangeKind::Controller, {{"controller", "none"}}, {}});
    s.timeline.push_back({2.5, ChangeKind::ManualDrive, {{"controller", "feedback"}, {"w_d", "1.5,0,0"}, {"t_d", "1000000"}}, {}});
    IntegratorSettings rk4;
    rk4.stepper = StepperKind::Rk4;
    rk4.dt = 5e-4;
    s.timeline.push_back({3.0, ChangeKind::Integrator, {}, rk4});
    return s;
}

QJsonObject validSessionJson() { return QJsonDocument::fromJson(sessionToJson(sampleSession(), "test")).object(); }

QByteArray json(const QJsonObject& o) { return QJsonDocument(o).toJson(); }

bool sameSets(const Parameters& a, const Parameters& b) {
    for (const auto& spec : parameterTable())
        if (!sameParameter(a, b, spec)) return false;
    return true;
}

}  // namespace

class TestFiles : public QObject {
    Q_OBJECT

private slots:
    void sessionRoundTrip();
    void parameterSetRoundTrip();
    void presetsShipAsFiles();
    void malformedSessionIsRefused_data();
    void malformedSessionIsRefused();
    void malformedParameterSetIsRefused_data();
    void malformedParameterSetIsRefused();
    void unreadableFileIsRefused_data();
    void unreadableFileIsRefused();
    void atomicWriteWhereNothingCanBeWritten();
    void atomicWriteFollowsLinksAndRefusesDevices();
    void replayAppliesChangesAtTheirTimes();
    void sweepTableMatchesItsRuns();
    void everyReadGoesThroughTheOneReader();
    void readLinesStreamsRegularFilesOnly();
    void aSecondWriterOfOneFileIsRefused();
    void settingsAreCheckedFirst();
};

void TestFiles::sessionRoundTrip() {
    const Session a = sampleSession();
    const Session b = sessionFromJson(sessionToJson(a, "test"));
    QCOMPARE(b.presetName, a.presetName);
    QVERIFY(sameSets(a.start, b.start));
    QCOMPARE(b.start.K1, 0.1 + 0.2);  // bit for bit
    QVERIFY(b.settings.integrator.stepper == StepperKind::Rkck54);
    QCOMPARE(b.settings.integrator.rtol, 1e-9);
    QCOMPARE(b.settings.sampleInterval, 0.02);
    QCOMPARE(b.duration, 4.25);
    QCOMPARE(b.timeline.size(), a.timeline.size());
    for (std::size_t i = 0; i < a.timeline.size(); ++i) {
        QCOMPARE(b.timeline[i].t, a.timeline[i].t);
        QVERIFY(b.timeline[i].kind == a.timeline[i].kind);
        QCOMPARE(b.timeline[i].assignments.size(), a.timeline[i].assignments.size());
        Parameters pa = a.start, pb = a.start;
        for (const auto& [n, v] : a.timeline[i].assignments) setParameter(pa, n, v);
        for (const auto& [n, v] : b.timeline[i].assignments) setParameter(pb, n, v);
        QVERIFY(sameSets(pa, pb));
    }
    QVERIFY(b.timeline[4].integrator.stepper == StepperKind::Rk4);
    QCOMPARE(b.timeline[4].integrator.dt, 5e-4);
    // Written again, the same bytes.
    QCOMPARE(sessionToJson(b, "test"), sessionToJson(a, "test"));
}

void TestFiles::parameterSetRoundTrip() {
    Parameters p = presetParameters(*findPreset("case3"));
    p.mu = 0.55;
    p.R1 = Vec3(0.001, -0.002, 1.0 / 3.0 * 0.01);
    p.friction_spin = false;
    p.m2 = 2.9;
    const Preset meta{"mine", "My set", "Watch the tilt.", 42.0, {}};
    const Preset back = parameterSetFromJson(parameterSetToJson(meta, p));
    QCOMPARE(back.name, std::string("mine"));
    QCOMPARE(back.title, std::string("My set"));
    QCOMPARE(back.lookFor, std::string("Watch the tilt."));
    QCOMPARE(back.duration, 42.0);
    QVERIFY(sameSets(presetParameters(back), p));
}

void TestFiles::presetsShipAsFiles() {
    QStringList names;
    for (const auto& p : presets()) names << QString::fromStdString(p.name);
    QCOMPARE(names, QStringList({"case1", "case2", "case3", "case3-goal", "free"}));  // by name
    const Parameters c3 = presetParameters(*findPreset("case3"));
    QCOMPARE(c3.R2, Vec3(0.004, -0.006, -0.007));
    QCOMPARE(c3.R3, Vec3(0, 0, 0.01));
    QCOMPARE(findPreset("case3")->duration, 70.0);
    const Parameters c1 = presetParameters(*findPreset("case1"));
    QVERIFY(c1.controller == ControllerKind::Impulse && !c1.friction_rolling && !c1.friction_spin && !c1.friction_internal);
    // Every shipped file reads on its own, as a user's file would.
    const QDir dir(":/presets");
    QCOMPARE(dir.entryList({"*.json"}).size(), 5);
    for (const QString& f : dir.entryList({"*.json"})) parameterSetFromJson(readFile(dir.filePath(f)));
}

void TestFiles::malformedSessionIsRefused_data() {
    QTest::addColumn<QByteArray>("file");
    QTest::addColumn<QString>("expected");
    const QJsonObject base = validSessionJson();
    const auto with = [&](auto change) {
        QJsonObject o = base;
        change(o);
        return json(o);
    };
    const auto timelineWith = [&](int i, const QString& key, const QJsonValue& v) {
        return with([&](QJsonObject& o) {
            QJsonArray t = o["timeline"].toArray();
            QJsonObject e = t[i].toObject();
            e[key] = v;
            t[i] = e;
            o["timeline"] = t;
        });
    };
    const auto paramWith = [&](const QString& key, const QJsonValue& v) {
        return with([&](QJsonObject& o) {
            QJsonObject p = o["parameters"].toObject();
            p[key] = v;
            o["parameters"] = p;
        });
    };
    QByteArray full = json(base);
    QTest::newRow("not JSON") << QByteArray("{ format: gyrosphere }") << "line 1, column 4";
    QTest::newRow("cut short") << full.left(full.size() / 2) << "cut short";
    QTest::newRow("empty file") << QByteArray() << "line 1, column 1";
    QTest::newRow("a list, not an object") << QByteArray("[1, 2]") << "one JSON object";
    QTest::newRow("another format") << with([](QJsonObject& o) { o["format"] = "gyrosphere-parameter-set"; })
                                    << "format: 'gyrosphere-parameter-set' is not a gyrosphere session";
    QTest::newRow("newer version") << with([](QJsonObject& o) { o["version"] = kSessionFormatVersion + 1; })
                                   << QString("version: format version %1 is newer").arg(kSessionFormatVersion + 1);
    QTest::newRow("version not whole") << with([](QJsonObject& o) { o["version"] = 1.5; }) << "version: 1.5 is not a format version";
    QTest::newRow("no version") << with([](QJsonObject& o) { o.remove("version"); }) << "version: missing";
    QTest::newRow("no parameters") << with([](QJsonObject& o) { o.remove("parameters"); }) << "parameters: missing";
    QTest::newRow("unknown parameter") << paramWith("K3", 1.0) << "parameters.K3: unknown parameter 'K3' (did you mean";
    QTest::newRow("a parameter left out") << with([](QJsonObject& o) {
        QJsonObject p = o["parameters"].toObject();
        p.remove("m2");
        o["parameters"] = p;
    }) << "parameters.m2: missing (a session gives every parameter; m2 is a number in (0, 1000], default 2.8)";
    QTest::newRow("text for a number") << paramWith("mu", "high") << "parameters.mu: expected a number, found a string";
    QTest::newRow("two components") << paramWith("R2", QJsonArray{0, 0}) << "parameters.R2: expected a list of 3 numbers";
    QTest::newRow("component not a number") << paramWith("R2", QJsonArray{0, "a", 0}) << "parameters.R2[1]: expected a number";
    QTest::newRow("switch as text") << paramWith("friction_spin", "maybe") << "parameters.friction_spin: expected true or false";
    QTest::newRow("out of range") << paramWith("K1", -4.0) << "parameters.K1: parameter K1 = -4 is out of range";
    QTest::newRow("unknown controller") << paramWith("controller", "pid") << "parameters.controller:";
    QTest::newRow("unphysical set") << paramWith("mu_k", 0.9) << "parameters: ";
    QTest::newRow("unknown stepper")
        << with([](QJsonObject& o) { o["integrator"] = QJsonObject{{"stepper", "euler"}, {"rtol", 1e-8}, {"atol", 1e-10}, {"dt", 1e-3}}; })
        << "integrator.stepper: stepper 'euler' is not known (allowed: dopri5, rkck54, rkf78, bulirsch_stoer, rk4)";
    QTest::newRow("negative tolerance")
        << with([](QJsonObject& o) { o["integrator"] = QJsonObject{{"stepper", "dopri5"}, {"rtol", -1}, {"atol", 1e-10}, {"dt", 1e-3}}; })
        << "integrator.rtol: rtol = -1 is out of range";
    QTest::newRow("zero sample interval") << with([](QJsonObject& o) { o["sample_dt"] = 0; }) << "sample_dt: sample_dt = 0 is out of range (allowed: a time in s in [0.0001, 100])";
    QTest::newRow("negative duration") << with([](QJsonObject& o) { o["duration"] = -1; }) << "duration: duration = -1 is out of range";
    // The run settings of a file are held to the command line's table.
    const auto integratorWith = [&](const char* stepper, double rtol, double atol, double dt) {
        return with([&](QJsonObject& o) {
            o["integrator"] = QJsonObject{{"stepper", stepper}, {"rtol", rtol}, {"atol", atol}, {"dt", dt}};
        });
    };
    QTest::newRow("sample interval of 1e-300 s") << with([](QJsonObject& o) { o["sample_dt"] = 1e-300; })
                                                 << "sample_dt: sample_dt = 1e-300 is out of range";
    QTest::newRow("rk4 step of 5 s") << integratorWith("rk4", 1e-10, 1e-12, 5)
                                     << "integrator.dt: dt = 5 is out of range (allowed: a time in s in [0.0001, 0.02])";
    QTest::newRow("atol 2") << integratorWith("dopri5", 1e-10, 2, 1e-3)
                            << "integrator.atol: atol = 2 is out of range (allowed: a number in [1e-16, 0.001])";
    QTest::newRow("rtol 1e300") << integratorWith("dopri5", 1e300, 1e-12, 1e-3)
                                << "integrator.rtol: rtol = 1e+300 is out of range (allowed: a number in [1e-14, 0.001])";
    QTest::newRow("timeline integrator atol 2")
        << timelineWith(4, "integrator", QJsonObject{{"stepper", "rk4"}, {"rtol", 1e-10}, {"atol", 2}, {"dt", 1e-3}})
        << "timeline[4].integrator.atol: atol = 2 is out of range";
    QTest::newRow("more samples than a run holds")
        << with([](QJsonObject& o) {
               o["sample_dt"] = 1e-3;
               o["duration"] = 1e6;
           })
        << "sample_dt: sample_dt = 0.001 over duration = 1000000 s makes 1000000000 samples; a run holds at most 10000000";
    QTest::newRow("timeline not a list") << with([](QJsonObject& o) { o["timeline"] = 3; }) << "timeline: expected a list";
    QTest::newRow("change out of order") << timelineWith(1, "t", 0.01) << "timeline[1].t: 0.01 is not allowed";
    QTest::newRow("change at negative time") << timelineWith(0, "t", -0.5) << "timeline[0].t: -0.5 is not allowed";
    QTest::newRow("unknown change kind") << timelineWith(0, "kind", "teleport") << "timeline[0].kind: 'teleport' is not a change";
    QTest::newRow("change without time") << with([](QJsonObject& o) {
        QJsonArray t = o["timeline"].toArray();
        QJsonObject e = t[0].toObject();
        e.remove("t");
        t[0] = e;
        o["timeline"] = t;
    }) << "timeline[0].t: missing";
    QTest::newRow("reset-only row while running") << timelineWith(0, "set", QJsonObject{{"m1", 2.0}})
                                                  << "timeline[0].set.m1: 'm1' applies only at a reset";
    QTest::newRow("change out of range") << timelineWith(0, "set", QJsonObject{{"K2", 1e9}}) << "timeline[0].set.K2:";
    // Qt's parser alone lets these through: raw control characters in a string, unknown keys.
    const QByteArray named = QByteArray(full).replace("\"preset\": \"case3\"", "\"preset\": \"ca\x01se3\"");
    QTest::newRow("control character inside a string") << named << ", column 18: a control character (U+0001) inside a string";
    QByteArray withNul = json(base);
    withNul.replace("\"preset\": \"case3\"", QByteArray("\"preset\": \"ca\0se3\"", 19));
    QTest::newRow("NUL inside a string") << withNul << "a control character (U+0000) inside a string";
    QTest::newRow("control character outside a string") << QByteArray("{\x0c\"format\": 1}") << "line 1, column 2: a control character (U+000C) outside a string";
    QTest::newRow("escaped NUL in the preset name") << with([](QJsonObject& o) { o["preset"] = QString("ca") + QChar(0) + "se3"; })
                                                    << "preset: a control character";
    QTest::newRow("unknown top-level key") << with([](QJsonObject& o) { o["duraton"] = 5; })
                                           << "duraton: unknown key (allowed: format, version, program, preset, parameters";
    QTest::newRow("unknown integrator key")
        << with([](QJsonObject& o) { o["integrator"] = QJsonObject{{"stepper", "dopri5"}, {"rtol", 1e-8}, {"atol", 1e-10}, {"dt", 1e-3}, {"order", 5}}; })
        << "integrator.order: unknown key (allowed: stepper, rtol, atol, dt)";
    QTest::newRow("unknown key of a change") << timelineWith(0, "when", 3.0) << "timeline[0].when: unknown key (allowed: t, kind, set, integrator, land)";
    // Qt's parser keeps the last of a key given twice: the first value would go unseen.
    QTest::newRow("key given twice") << QByteArray(full).replace("\"preset\": \"case3\"", "\"preset\": \"case3\", \"preset\": \"case1\"")
                                     << "the key 'preset' is given twice in one object (first at line ";
    QTest::newRow("key given twice, once escaped")
        << QByteArray(full).replace("\"preset\": \"case3\"", "\"preset\": \"case3\", \"pr\\u0065set\": \"case1\"")
        << "the key 'preset' (written 'pr\\u0065set') is given twice in one object (first at line ";
    QTest::newRow("change makes the set unphysical") << timelineWith(0, "set", QJsonObject{{"mu", 0.1}})
                                                     << "timeline[0]: the set after this change is not allowed";
}

void TestFiles::malformedSessionIsRefused() {
    QFETCH(QByteArray, file);
    QFETCH(QString, expected);
    try {
        sessionFromJson(file);
        QFAIL("accepted");
    } catch (const InputError& e) {
        QVERIFY2(QString(e.what()).contains(expected), e.what());
    }
}

void TestFiles::malformedParameterSetIsRefused_data() {
    QTest::addColumn<QByteArray>("file");
    QTest::addColumn<QString>("expected");
    QJsonObject base = QJsonDocument::fromJson(parameterSetToJson({"s", "S", "", 10, {}}, Parameters::defaults())).object();
    const auto with = [&](auto change) {
        QJsonObject o = base;
        change(o);
        return json(o);
    };
    QTest::newRow("a session, not a set") << json(validSessionJson()) << "format: 'gyrosphere-session' is not a gyrosphere parameter set";
    QTest::newRow("no name") << with([](QJsonObject& o) { o.remove("name"); }) << "name: missing";
    QTest::newRow("parameter given twice")
        << QByteArray(json(base)).replace("\"mu\": 0.8", "\"mu\": 0.8, \"mu\": 5")
        << "the key 'mu' is given twice in one object";
    // The reader decodes escapes in keys: "m\u0075" is mu, and would override the mu in view.
    QTest::newRow("parameter given twice, once escaped")
        << QByteArray(json(base)).replace("\"mu\": 0.8", "\"mu\": 0.5, \"m\\u0075\": 5")
        << "the key 'mu' (written 'm\\u0075') is given twice in one object";
    QTest::newRow("parameter given twice, both escaped")
        << QByteArray(json(base)).replace("\"mu\": 0.8", "\"\\u006du\": 0.5, \"m\\u0075\": 5")
        << "the key 'mu' (written 'm\\u0075') is given twice in one object";
    QTest::newRow("empty name") << with([](QJsonObject& o) { o["name"] = ""; }) << "name: must not be empty";
    QTest::newRow("negative duration") << with([](QJsonObject& o) { o["duration"] = -1; })
                                       << "duration: duration = -1 is out of range (allowed: a time in s in [0, 1000000])";
    // A v_eps whose square a double cannot hold made the forces NaN.
    QTest::newRow("v_eps beyond what the law can take")
        << with([](QJsonObject& o) {
               QJsonObject p = o["parameters"].toObject();
               p["v_eps"] = 1e-300;
               o["parameters"] = p;
           })
        << "parameters.v_eps: parameter v_eps = 1e-300 is out of range (allowed: a number in [1e-06, 1])";
    QTest::newRow("offset outside the shell")
        << with([](QJsonObject& o) {
               QJsonObject p = o["parameters"].toObject();
               p["R2"] = QJsonArray{0, 0, 0.5};
               o["parameters"] = p;
           })
        << "parameters: the set is not allowed";
    QTest::newRow("newer version") << with([](QJsonObject& o) { o["version"] = 7; }) << "version: format version 7 is newer";
    QTest::newRow("unknown top-level key") << with([](QJsonObject& o) { o["lookfor"] = "x"; })
                                           << "lookfor: unknown key (allowed: format, version, name, title, look_for, duration, parameters)";
    QByteArray tab = json(base);
    tab.replace("\"name\": \"s\"", "\"name\": \"s\tt\"");
    QTest::newRow("tab inside a string") << tab << "a control character (U+0009) inside a string";
}

void TestFiles::malformedParameterSetIsRefused() {
    QFETCH(QByteArray, file);
    QFETCH(QString, expected);
    try {
        parameterSetFromJson(file);
        QFAIL("accepted");
    } catch (const InputError& e) {
        QVERIFY2(QString(e.what()).contains(expected), e.what());
    }
}

void TestFiles::atomicWriteWhereNothingCanBeWritten() {
    QTemporaryDir dir;
    QString error;
    // A path through a plain file: no one can make a file there, root included.
    const QString plain = dir.filePath("plain");
    QVERIFY(writeFileAtomically(plain, "first", &error));
    QVERIFY(!writeFileAtomically(plain + "/run.csv", "data", &error));
    QVERIFY2(error.contains(plain + "/run.csv"), qPrintable(error));
    // A folder without write permission (root ignores permissions; the kernel's /proc does not).
    QString locked = dir.filePath("locked");
    QVERIFY(QDir().mkpath(locked));
    QVERIFY(writeFileAtomically(locked + "/run.csv", "old", &error));
    if (geteuid() == 0) {
        locked = "/proc/gyrosphere-no-such-folder";
    } else {
        QFile::setPermissions(locked, QFileDevice::ReadOwner | QFileDevice::ExeOwner);
    }
    error.clear();
    QVERIFY(!writeFileAtomically(locked + "/run.csv", "new", &error));
    QVERIFY2(error.startsWith("cannot write '" + locked + "/run.csv'"), qPrintable(error));
    QVERIFY(!QFileInfo::exists(locked + "/run.csv.part"));
    QFile::setPermissions(dir.filePath("locked"), QFileDevice::ReadOwner | QFileDevice::WriteOwner | QFileDevice::ExeOwner);
    // The file that was there is untouched, and an overwrite replaces it whole.
    QCOMPARE(readFile(dir.filePath("locked/run.csv")), QByteArray("old"));
    QVERIFY(writeFileAtomically(dir.filePath("locked/run.csv"), "replaced", &error));
    QCOMPARE(readFile(dir.filePath("locked/run.csv")), QByteArray("replaced"));
    QVERIFY(!QFileInfo::exists(dir.filePath("locked/run.csv.part")));
}

void TestFiles::unreadableFileIsRefused_data() {
    QTest::addColumn<QString>("path");
    QTest::addColumn<QString>("expected");
    // Each of these once grew without bound (/dev/zero, /dev/urandom) or blocked for ever (a FIFO without writer).
    QTest::newRow("endless zeros") << "/dev/zero" << "cannot read '/dev/zero': it is a character device, not a regular file";
    QTest::newRow("endless random bytes") << "/dev/urandom" << "cannot read '/dev/urandom': it is a character device";
    QTest::newRow("FIFO without a writer") << "FIFO" << "it is a FIFO (named pipe), not a regular file (give a file, or - for standard input)";
    QTest::newRow("a folder") << "/tmp" << "cannot read '/tmp': it is a folder";
    QTest::newRow("over the cap") << "LARGE" << "it holds more than 8.0 MiB, the most a session or parameter set may hold (8.0 MiB)";
    QTest::newRow("missing") << "/nonexistent-folder/s.json" << "cannot read '/nonexistent-folder/s.json' (No such file or directory)";
}

void TestFiles::unreadableFileIsRefused() {
    QFETCH(QString, path);
    QFETCH(QString, expected);
    QTemporaryDir dir;
    if (path == "FIFO") {
        path = dir.filePath("fifo");
        QCOMPARE(mkfifo(path.toLocal8Bit().constData(), 0600), 0);
    } else if (path == "LARGE") {
        path = dir.filePath("large.json");
        QVERIFY(writeFileAtomically(path, QByteArray(kMaxInputFileBytes + 1, ' '), static_cast<QString*>(nullptr)));
    }
    QElapsedTimer clock;
    clock.start();
    try {
        readFile(path);
        QFAIL("read");
    } catch (const InputError& e) {
        QVERIFY2(QString(e.what()).contains(expected), e.what());
    }
    QVERIFY(clock.elapsed() < 2000);
    // The cap itself is allowed.
    if (path.endsWith("large.json")) {
        QVERIFY(writeFileAtomically(path, QByteArray(kMaxInputFileBytes, ' '), static_cast<QString*>(nullptr)));
        QCOMPARE(readFile(path).size(), kMaxInputFileBytes);
    }
}

void TestFiles::atomicWriteFollowsLinksAndRefusesDevices() {
    QTemporaryDir dir;
    // A link is followed: its target is replaced, the link stays a link.
    QVERIFY(writeFileAtomically(dir.filePath("target.csv"), "old", static_cast<QString*>(nullptr)));
    QVERIFY(QFile::link("target.csv", dir.filePath("link.csv")));
    QVERIFY(QDir().mkpath(dir.filePath("sub")));
    QVERIFY(QFile::link("../link.csv", dir.filePath("sub/chain.csv")));
    QString error;
    QVERIFY2(writeFileAtomically(dir.filePath("sub/chain.csv"), "new", &error), qPrintable(error));
    QVERIFY(QFileInfo(dir.filePath("link.csv")).isSymLink() && QFileInfo(dir.filePath("sub/chain.csv")).isSymLink());
    QCOMPARE(readFile(dir.filePath("target.csv")), QByteArray("new"));
    // A FIFO (like a device) is refused, and stays what it was.
    const QString fifo = dir.filePath("fifo");
    QCOMPARE(mkfifo(fifo.toLocal8Bit().constData(), 0600), 0);
    WriteError e;
    QVERIFY(!writeFileAtomically(fifo, "data", &e));
    QVERIFY2(QString::fromStdString(e.message).contains("cannot write '" + fifo + "': it is a FIFO (named pipe), not a regular file"),
             e.message.c_str());
    QVERIFY(!e.machine);
    struct stat st;
    QVERIFY(stat(fifo.toLocal8Bit().constData(), &st) == 0 && S_ISFIFO(st.st_mode));
    QVERIFY(!QFileInfo::exists(fifo + ".part"));
    // A device: the machine's /dev/full, refused before anything is written (root could replace it).
    QVERIFY(!writeFileAtomically("/dev/full", "data", &e));
    QVERIFY2(QString::fromStdString(e.message).contains("it is a character device"), e.message.c_str());
    QVERIFY(stat("/dev/full", &st) == 0 && S_ISCHR(st.st_mode));
    // A file keeps its permissions when replaced.
    QFile::setPermissions(dir.filePath("target.csv"), QFileDevice::ReadOwner | QFileDevice::WriteOwner);
    QVERIFY(writeFileAtomically(dir.filePath("target.csv"), "again", &error));
    QVERIFY(stat(dir.filePath("target.csv").toLocal8Bit().constData(), &st) == 0);
    QCOMPARE(st.st_mode & 0777, 0600u);
}

void TestFiles::replayAppliesChangesAtTheirTimes() {
    // A hand-written time that is no step end is met exactly; the change takes effect there.
    Session s;
    s.presetName = "case2";
    s.start = presetParameters(*findPreset("case2"));
    s.duration = 2.0;
    s.timeline.push_back({0.7312345, ChangeKind::Parameters, {{"K1", "4"}}, {}});
    auto sim = replaySession(s, nullptr);
    bool logged = false;
    for (const auto& e : sim->events())
        if (e.kind == EventKind::ParameterChange) {
            QCOMPARE(e.t, 0.7312345);
            QCOMPARE(e.detail, std::string("K1: 1 -> 4"));
            logged = true;
        }
    QVERIFY(logged);
    QCOMPARE(sim->parameters().K1, 4.0);
}

void TestFiles::sweepTableMatchesItsRuns() {
    QTemporaryDir dir;
    const auto cl = app::parseCommandLine({"--headless", "--preset", "case2", "--duration", "3", "--sweep", "K1=0.5:2:2",
                                           "--sweep", "mu_i=0.05,0.2", "--jobs", "2", "--out-dir",
                                           dir.path().toStdString()});
    std::ostringstream out, err;
    QCOMPARE(app::runSweep(cl, out, err), 0);
    QString header;
    QFile table(dir.filePath("sweep.csv"));
    QVERIFY(table.open(QIODevice::ReadOnly));
    header = QString::fromUtf8(table.readLine()).trimmed();
    QCOMPARE(header, QString("run,K1,mu_i,status,end_time,final_x,final_y,peak_eta,H_drift_relative,slip_time,stop_time,"
                             "precession_rate,precession_rate_estimate,goal_error_final,time_to_goal,hold_speed_max,"
                             "path_rms_error,tau_peak,offset_estimate,offset_moment,wall_time_s"));
    const std::vector<std::pair<double, double>> combos = {{0.5, 0.05}, {0.5, 0.2}, {2, 0.05}, {2, 0.2}};
    int rows = 0;
    while (!table.atEnd()) {
        const QStringList cells = QString::fromUtf8(table.readLine()).trimmed().split(',');
        QCOMPARE(cells.size(), 21);
        const int k = rows++;
        QCOMPARE(cells[0], QString("run-%1").arg(k + 1, 3, 10, QChar('0')));
        QCOMPARE(cells[1].toDouble(), combos[k].first);
        QCOMPARE(cells[2].toDouble(), combos[k].second);
        QCOMPARE(cells[3], QString("finished"));
        // Against the run's own CSV: its last row and the peak of its eta column.
        QFile csv(dir.filePath(cells[0] + ".csv"));
        QVERIFY(csv.open(QIODevice::ReadOnly));
        QCOMPARE(QString::fromUtf8(csv.readLine()).trimmed(), QString::fromStdString(csvHeader()));
        QStringList last;
        double peakEta = 0;
        PrecessionMeter precession;  // from the CSV's axis columns
        while (!csv.atEnd()) {
            last = QString::fromUtf8(csv.readLine()).trimmed().split(',');
            peakEta = std::max(peakEta, last[25].toDouble());
            precession.add(last[0].toDouble(), Vec3(last[22].toDouble(), last[23].toDouble(), last[24].toDouble()), 0);
        }
        // precession_rate is the slope of the unwrapped azimuth over the run (15-digit CSV values).
        QVERIFY(std::abs(cells[11].toDouble() - precession.measuredRate()) < 1e-9 * std::abs(precession.measuredRate()));
        QVERIFY(std::isfinite(cells[12].toDouble()));
        QCOMPARE(last[0].toDouble(), 3.0);
        QCOMPARE(cells[5].toDouble(), last[1].toDouble());
        QCOMPARE(cells[6].toDouble(), last[2].toDouble());
        QCOMPARE(cells[7].toDouble(), peakEta);
        // And against replaying the run's session file.
        const Session session = sessionFromJson(readFile(dir.filePath(cells[0] + ".session.json")));
        QCOMPARE(session.start.K1, combos[k].first);
        QCOMPARE(session.start.mu_i, combos[k].second);
        Sample end;
        replaySession(session, [&](const Sample& s) { end = s; });
        QCOMPARE(end.t, 3.0);
        QVERIFY(std::abs(end.x[idx::r0] - cells[5].toDouble()) <= 1e-14);
    }
    QCOMPARE(rows, 4);
    // Different gains give different runs.
    QVERIFY(out.str().find("4 of 4 runs finished") != std::string::npos);
}

void TestFiles::everyReadGoesThroughTheOneReader() {
    // Every way the program's sources could open a file for reading; the one reader
    // (core/fileio) refuses what is not a regular file and caps or streams what it reads, so
    // that a FIFO or a device named like one of the program's files cannot hang or flood it.
    const QRegularExpression read(QStringLiteral(
        "\\bi?fstream\\b|\\bfopen\\s*\\(|\\bfreopen\\s*\\(|QIODevice::Read|\\bO_RDONLY\\b|\\bO_RDWR\\b|\\bQFile::copy\\b|"
        "\\bQTextStream\\b|\\bQDataStream\\b|\\bQImageReader\\b|\\bQImage\\s*\\(\\s*[a-zA-Z\"]|(\\.|->)load\\s*\\(|"
        "\\bmmap\\s*\\(|\\bQSettings\\s*\\(|\\bQSettings\\s+\\w+\\s*[;({]"));
    // Reads that are not of the user's files: the compiled-in translations and Qt's own from
    // its installation; and the window's settings, which QSettings reads only once
    // settingsProblem() found them a regular file of a bounded size (see settingsAreCheckedFirst).
    const QStringList allowed = {"translation.cpp: if (own->load(locale, QStringLiteral(\"gyrosphere\"), QStringLiteral(\"_\"), QStringLiteral(\":/i18n\"))) {",
                                 "translation.cpp: if (qt->load(locale, QStringLiteral(\"qtbase\"), QStringLiteral(\"_\"), QLibraryInfo::path(QLibraryInfo::TranslationsPath)))",
                                 // The video recorder reads back the file its own ffmpeg just wrote, to judge it
                                 // whole (by seeking through its boxes, not reading it in), and the kernel's
                                 // /proc entry of that ffmpeg for its CPU time: neither is a file of the user's.
                                 "videorecorder.cpp: #include <fstream>",
                                 "videorecorder.cpp: std::ifstream in(path, std::ios::binary);",
                                 "videorecorder.cpp: std::ifstream in(\"/proc/\" + std::to_string(m_ffmpeg->processId()) + \"/stat\");"};
    const QDir root(GYRO_SOURCE_DIR);
    QStringList reads, bypassing;
    int files = 0;
    for (const char* folder : {"core", "app", "ui"}) {
        QDirIterator it(root.filePath(folder), {"*.cpp", "*.h"}, QDir::Files, QDirIterator::Subdirectories);
        while (it.hasNext()) {
            const QString path = it.next(), name = root.relativeFilePath(path);
            QFile f(path);
            QVERIFY(f.open(QIODevice::ReadOnly));
            ++files;
            const QStringList lines = QString::fromUtf8(f.readAll()).split('\n');
            for (const QString& line : lines) {
                const QString code = line.section("//", 0, 0);
                if (!code.contains(read)) continue;
                const QString file = QFileInfo(name).fileName();  // wherever its folder
                reads << name + ": " + line.trimmed();
                const bool settings = (file == "mainwindow.cpp" || file == "runfiles.cpp") && code.contains("QSettings");
                if (!file.startsWith("fileio.") && !allowed.contains(file + ": " + line.trimmed()) && !settings)
                    bypassing << name + ": " + line.trimmed();
            }
        }
    }
    QVERIFY2(files > 50, qPrintable(QString("%1 source files under %2").arg(files).arg(root.path())));
    qInfo("%s", qPrintable("the program's reads:\n  " + reads.join("\n  ")));
    QVERIFY2(bypassing.isEmpty(), qPrintable("reads that bypass core/fileio:\n  " + bypassing.join("\n  ")));
}

void TestFiles::readLinesStreamsRegularFilesOnly() {
    QTemporaryDir dir;
    // A file of 20 MiB (more than any capped read takes), streamed line by line.
    const QString big = dir.filePath("big.csv");
    {
        QFile f(big);
        QVERIFY(f.open(QIODevice::WriteOnly));
        const QByteArray line = QByteArray(99, 'x') + '\n';
        for (int i = 0; i < 200 * 1024; ++i) f.write(line);
        f.write("last, without its newline");
    }
    long long lines = 0, bytes = 0;
    bool sawCut = false;
    readLines(big, 1024, [&](std::string_view line, bool whole) {
        ++lines;
        bytes += static_cast<long long>(line.size());
        if (!whole) sawCut = line == "last, without its newline";
        return true;
    });
    QCOMPARE(lines, 200LL * 1024 + 1);
    QCOMPARE(bytes, 200LL * 1024 * 99 + 25);
    QVERIFY(sawCut);
    // Stopped by the reader: the first line only.
    lines = 0;
    readLines(big, 1024, [&](std::string_view, bool) { return ++lines < 1; });
    QCOMPARE(lines, 1LL);
    // Capped reads name the kind of file and the cap.
    try {
        readFile(big, 1024 * 1024, "a run's row file");
        QFAIL("a 20 MiB row file was read");
    } catch (const InputError& e) {
        QVERIFY2(QString(e.what()).contains("it holds more than 1.0 MiB, the most a run's row file may hold (19.5 MiB)"), e.what());
    }
    // A line longer than any the file holds, and a FIFO without a writer (that would block
    // for ever), are refused at once.
    try {
        readLines(big, 50, [](std::string_view, bool) { return true; });
        QFAIL("a line of 99 bytes passed a limit of 50");
    } catch (const InputError& e) {
        QVERIFY2(QString(e.what()).contains("its line 1 is longer than 50 bytes"), e.what());
    }
    const QString fifo = dir.filePath("run-002.csv");
    QCOMPARE(::mkfifo(QFile::encodeName(fifo).constData(), 0644), 0);
    QElapsedTimer clock;
    clock.start();
    try {
        readLines(fifo, 1024, [](std::string_view, bool) { return true; });
        QFAIL("a FIFO was read");
    } catch (const InputError& e) {
        QVERIFY2(QString(e.what()).contains("it is a FIFO (named pipe), not a regular file"), e.what());
    }
    QVERIFY(clock.elapsed() < 5000);
}

void TestFiles::aSecondWriterOfOneFileIsRefused() {
    // Two processes writing one file (the same sweep run twice, two merges of one folder) each
    // wrote TARGET.part, cut each other's bytes and renamed the other's file half-written.
    QTemporaryDir dir;
    const std::string target = dir.filePath("sweep.csv").toStdString();
    ReplacingFile first;
    WriteError error;
    QVERIFY(first.open(target, &error));
    first.stream() << "the first writer's table\n";
    first.stream().flush();
    ReplacingFile second;  // another open file: flock excludes it as it would another process
    QVERIFY(!second.open(target, &error));
    QVERIFY2(QString::fromStdString(error.message).contains("another process is writing it now"), error.message.c_str());
    QVERIFY(!error.machine);
    // A .part held by a live writer is not removed as abandoned; one without a writer is.
    QVERIFY(!removeAbandonedTemporary(target + ".part"));
    QVERIFY(QFileInfo::exists(QString::fromStdString(target + ".part")));
    QVERIFY(first.commit(&error));
    QFile written(QString::fromStdString(target));
    QVERIFY(written.open(QIODevice::ReadOnly));
    QCOMPARE(written.readAll(), QByteArray("the first writer's table\n"));
    const QString left = dir.filePath("run-001.csv.part");
    {
        QFile f(left);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("killed midway");
    }
    QVERIFY(removeAbandonedTemporary(left.toStdString()));
    QVERIFY(!QFileInfo::exists(left));
    // After the first writer is done, the next one writes as before.
    QVERIFY(second.open(target, &error));
    second.stream() << "the second writer's table\n";
    QVERIFY(second.commit(&error));
}

void TestFiles::settingsAreCheckedFirst() {
    // The window's settings are read by QSettings, which would wait for ever on a FIFO: the
    // window reads them only once settingsProblem() finds them missing or a small regular file.
    QTemporaryDir config;
    qputenv("XDG_CONFIG_HOME", QFile::encodeName(config.path()));
    QCoreApplication::setOrganizationName("gyrosphere");
    QCoreApplication::setApplicationName("gyrosphere");
    const QStringList files = ui::settingsFiles();
    QCOMPARE(files.front(), config.filePath("gyrosphere/gyrosphere.conf"));
    QCOMPARE(QSettings().fileName(), files.front());  // the file QSettings itself reads
    QVERIFY(ui::settingsProblem().isEmpty());  // none yet
    QVERIFY(QDir(config.path()).mkpath("gyrosphere"));
    for (const QString& path : files) {
        QCOMPARE(::mkfifo(QFile::encodeName(path).constData(), 0644), 0);
        QCOMPARE(ui::settingsProblem(), QString("the settings file '%1' is not a regular file").arg(path));
        QVERIFY(QFile::remove(path));
    }
    {
        QFile huge(files.front());
        QVERIFY(huge.open(QIODevice::WriteOnly));
        QVERIFY(huge.resize(2 * 1024 * 1024));
    }
    QVERIFY2(ui::settingsProblem().contains("holds 2097152 bytes, more than the 1 MiB settings may hold"),
             qPrintable(ui::settingsProblem()));
    QVERIFY(QFile::remove(files.front()));
    {
        QSettings settings;
        settings.setValue("files/lastFolder", "/somewhere");
    }
    QVERIFY(ui::settingsProblem().isEmpty());
    qunsetenv("XDG_CONFIG_HOME");
}

QTEST_MAIN(TestFiles)
#include "test_files.moc"
