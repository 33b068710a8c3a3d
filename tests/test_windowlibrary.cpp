// The window's half of the program lives in libgyrosphere-window.so: a headless run never loads
// it (nor Qt Gui, Widgets, Qt3D or QCustomPlot), --figures does, and a program whose library is
// missing says so and exits with 4 instead of crashing. Python is loaded (libgyrosphere-script.so,
// libpython3) by a controller script alone.
#include <QtTest>

#include <QDir>
#include <QFile>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>

class TestWindowLibrary : public QObject {
    Q_OBJECT

private slots:
    void headlessLoadsNoWindowLibraries_data();
    void headlessLoadsNoWindowLibraries();
    void figuresLoadTheWindowLibrary();
    void aControllerScriptLoadsPython();
    void missingWindowLibraryIsAClearError_data();
    void missingWindowLibraryIsAClearError();

private:
    struct Result {
        int code;
        QString out, err;
        QStringList libraries;  // the shared objects the dynamic loader initialised
    };
    static Result run(const QString& exe, const QStringList& args, bool traceLibraries) {
        QProcess p;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        if (traceLibraries) env.insert("LD_DEBUG", "libs");
        p.setProcessEnvironment(env);
        p.start(exe, args);
        if (!p.waitForFinished(120000)) {
            p.kill();
            p.waitForFinished(5000);
            return {-1, "", "timed out", {}};
        }
        Result r{p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1, p.readAllStandardOutput(),
                 p.readAllStandardError(), {}};
        // LD_DEBUG=libs writes "PID: calling init: /path/libX.so.6" for every object it starts.
        static const QRegularExpression init(R"(calling init: (\S+))");
        for (auto it = init.globalMatch(r.err); it.hasNext();) r.libraries << QFileInfo(it.next().captured(1)).fileName();
        return r;
    }
    static QStringList windowLibraries(const QStringList& loaded) {
        static const QRegularExpression window(R"(Qt6(Gui|Widgets|OpenGL|Svg|PrintSupport|3D)|qcustomplot|gyrosphere-window|libGL|libxcb)");
        return loaded.filter(window);
    }
    static QStringList pythonLibraries(const QStringList& loaded) {
        static const QRegularExpression python(R"(libpython|gyrosphere-script)");
        return loaded.filter(python);
    }
};

void TestWindowLibrary::headlessLoadsNoWindowLibraries_data() {
    QTest::addColumn<QStringList>("args");
    QTest::newRow("version") << QStringList{"--version"};
    QTest::newRow("help") << QStringList{"--help"};
    QTest::newRow("headless run") << QStringList{"--headless", "--preset", "case1", "--duration", "0.2"};
    QTest::newRow("bad option") << QStringList{"--headless", "--preset", "nosuch"};
}

void TestWindowLibrary::headlessLoadsNoWindowLibraries() {
    QFETCH(QStringList, args);
    const Result r = run(GYROSPHERE_EXE, args, true);
    QVERIFY2(r.code == 0 || r.code == 2, qPrintable(r.err.right(400)));
    // The trace is read: Qt Core and gyrosphere's own libraries are in it.
    QVERIFY2(!r.libraries.filter("libQt6Core").isEmpty(), qPrintable(r.libraries.join(' ')));
    QVERIFY2(!r.libraries.filter("libgyrosphere-files").isEmpty(), qPrintable(r.libraries.join(' ')));
    QVERIFY2(windowLibraries(r.libraries).isEmpty(), qPrintable(windowLibraries(r.libraries).join(' ')));
    QVERIFY2(pythonLibraries(r.libraries).isEmpty(), qPrintable(pythonLibraries(r.libraries).join(' ')));
}

void TestWindowLibrary::aControllerScriptLoadsPython() {
    QTemporaryDir dir;
    QFile script(dir.filePath("hold.py"));
    QVERIFY(script.open(QIODevice::WriteOnly));
    script.write("RATE = 100\n\ndef control(t, obs):\n    return (0.0, 0.0, 0.0)\n");
    script.close();
    const Result r = run(GYROSPHERE_EXE, {"--headless", "--preset", "case1", "--duration", "0.2", "--controller-script", script.fileName()}, true);
#ifndef GYRO_SCRIPT_LIBRARY_BUILT
    // A build without Python: the library is missing, and the program says so.
    QCOMPARE(r.code, 4);
    QVERIFY2(r.err.contains("libgyrosphere-script.so could not be loaded"), qPrintable(r.err.right(400)));
    return;
#endif
    QVERIFY2(r.code == 0, qPrintable(r.err.right(400)));
    QVERIFY2(!r.libraries.filter("libgyrosphere-script.so").isEmpty(), qPrintable(r.libraries.join(' ')));
    QVERIFY2(!r.libraries.filter("libpython3").isEmpty(), qPrintable(r.libraries.join(' ')));
    QVERIFY2(windowLibraries(r.libraries).isEmpty(), qPrintable(windowLibraries(r.libraries).join(' ')));
}

void TestWindowLibrary::figuresLoadTheWindowLibrary() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString figures = dir.filePath("figures");
    const Result r = run(GYROSPHERE_EXE, {"--headless", "--preset", "case1", "--duration", "0.5", "--figures", figures}, true);
    QVERIFY2(r.code == 0, qPrintable(r.err.right(400)));
    QVERIFY2(!r.libraries.filter("libgyrosphere-window.so").isEmpty(), qPrintable(r.libraries.join(' ')));
    QVERIFY2(!r.libraries.filter("libQt6Widgets").isEmpty(), qPrintable(r.libraries.join(' ')));
    const QStringList written = QDir(figures).entryList({"*.png"}, QDir::Files);
    QVERIFY2(written.size() >= 5, qPrintable(written.join(' ')));
    QVERIFY(QFileInfo(QDir(figures).filePath("eta.png")).size() > 1000);
}

void TestWindowLibrary::missingWindowLibraryIsAClearError_data() {
    QTest::addColumn<QStringList>("args");
    QTest::addColumn<bool>("needsWindow");
    QTest::newRow("window") << QStringList{"--preset", "case1"} << true;
    QTest::newRow("screenshot") << QStringList{"--run-for", "0.1", "--screenshot", "@/s.png"} << true;
    QTest::newRow("figures") << QStringList{"--headless", "--duration", "0.2", "--figures", "@/figures"} << true;
    QTest::newRow("headless run") << QStringList{"--headless", "--duration", "0.2", "--csv", "@/run.csv"} << false;
    QTest::newRow("version") << QStringList{"--version"} << false;
}

void TestWindowLibrary::missingWindowLibraryIsAClearError() {
    QFETCH(QStringList, args);
    QFETCH(bool, needsWindow);
    // The program alone in a tree of its own: its core libraries are found through the build's
    // run path, its window's library is not beside it.
    QTemporaryDir tree;
    QVERIFY(tree.isValid());
    QVERIFY(QDir(tree.path()).mkpath("bin"));
    const QString exe = tree.filePath("bin/gyrosphere");
    QVERIFY(QFile::copy(GYROSPHERE_EXE, exe));
    for (QString& a : args) a.replace("@/", tree.path() + "/");
    const Result r = run(exe, args, false);
    if (!needsWindow) {
        QVERIFY2(r.code == 0, qPrintable(r.err));
        return;
    }
    QCOMPARE(r.code, 4);
    QVERIFY2(r.err.contains("gyrosphere: error: the window's library libgyrosphere-window.so could not be loaded"),
             qPrintable(r.err));
    QVERIFY2(r.err.contains(tree.filePath("lib/gyrosphere/libgyrosphere-window.so") + ": not there"), qPrintable(r.err));
    QVERIFY2(!r.err.contains("Segmentation") && !r.err.contains("terminate"), qPrintable(r.err));
    QVERIFY(!QFileInfo::exists(tree.filePath("figures")) || QDir(tree.filePath("figures")).isEmpty());
    QVERIFY(!QFileInfo::exists(tree.filePath("s.png")));
}

QTEST_GUILESS_MAIN(TestWindowLibrary)
#include "test_windowlibrary.moc"
