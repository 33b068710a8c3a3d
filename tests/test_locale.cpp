// Numbers in the CSV and on the terminal are written in the C locale whatever the user's locale:
// under de_DE a decimal comma would make the CSV's columns ambiguous and the files unreadable.
#include <QDir>
#include <QFile>
#include <QProcess>
#include <QProcessEnvironment>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QtTest>

#include <clocale>
#include <cstdio>

class TestLocale : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void headlessFilesUseThePoint_data();
    void headlessFilesUseThePoint();
};

void TestLocale::initTestCase() {
    // scripts/setup.sh generates de_DE.UTF-8; without it this test would prove nothing.
    const char* before = std::setlocale(LC_NUMERIC, nullptr);
    const std::string saved = before ? before : "C";
    QVERIFY2(std::setlocale(LC_NUMERIC, "de_DE.UTF-8"), "the de_DE.UTF-8 locale is missing: run scripts/test, which generates it");
    char text[8];
    std::snprintf(text, sizeof text, "%.1f", 0.5);
    QCOMPARE(QByteArray(text), QByteArray("0,5"));  // the locale really writes commas
    std::setlocale(LC_NUMERIC, saved.c_str());
}

void TestLocale::headlessFilesUseThePoint_data() {
    QTest::addColumn<bool>("figures");
    QTest::newRow("csv and summary") << false;
    // --figures makes an application object, which takes the locale from the environment.
    QTest::newRow("with figures") << true;
}

void TestLocale::headlessFilesUseThePoint() {
    QFETCH(bool, figures);
    QTemporaryDir dir;
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert("LC_ALL", "de_DE.UTF-8");
    env.insert("LANG", "de_DE.UTF-8");
    env.insert("QT_QPA_PLATFORM", "offscreen");
    p.setProcessEnvironment(env);
    QStringList args{"--headless", "--preset", "case1", "--duration", "0.25", "--csv", dir.filePath("run.csv")};
    if (figures) args << "--figures" << dir.filePath("figures");
    p.start(GYROSPHERE_EXE, args);
    QVERIFY(p.waitForFinished(60000));
    QCOMPARE(p.exitCode(), 0);

    const QString out = QString::fromUtf8(p.readAllStandardOutput());
    QVERIFY2(out.contains("0.25 s simulated"), qPrintable(out));
    QVERIFY2(QRegularExpression(R"(\d\.\d{3} s wall time)").match(out).hasMatch(), qPrintable(out));
    QVERIFY2(!QRegularExpression(R"(\d,\d)").match(out).hasMatch(), qPrintable(out));

    QFile csv(dir.filePath("run.csv"));
    QVERIFY(csv.open(QIODevice::ReadOnly));
    const QStringList lines = QString::fromUtf8(csv.readAll()).split('\n', Qt::SkipEmptyParts);
    QCOMPARE(lines.size(), 1 + 26);  // the header, then t = 0, 0.01, ..., 0.25
    const int columns = lines[0].split(',').size();
    for (int i = 1; i < lines.size(); ++i) {
        const QStringList fields = lines[i].split(',');
        QCOMPARE(fields.size(), columns);
        for (const QString& f : fields) {
            bool ok = false;
            f.toDouble(&ok);  // QString::toDouble reads the C locale only
            QVERIFY2(ok, qPrintable(QStringLiteral("row %1: %2").arg(i).arg(f)));
        }
    }
    QCOMPARE(lines[26].split(',')[0].toDouble(), 0.25);
    if (!figures) return;
    // The figures are read by a person: their titles in the locale's language, as the window's.
    QFile eta(dir.filePath("figures/eta.svg"));
    QVERIFY(eta.open(QIODevice::ReadOnly));
    QString words = QString::fromUtf8(eta.readAll());
    words.remove(QRegularExpression("<[^>]*>")).remove('\n');
    QVERIFY2(words.contains(QString::fromUtf8("Neigung η der Kreiselachse")), qPrintable(words.left(300)));

}

QTEST_GUILESS_MAIN(TestLocale)
#include "test_locale.moc"
