// The window's instruments, offscreen (no 3D view): the energy panel shows the ledger of the
// samples it is given, user plots draw any column against any other and the spectrum with the
// nutation peak, their choice survives a restart with the layout, and every plot's data and
// picture export writes what it shows; --figure-size sizes the figures.
#include "windowsupport.h"

#include "core/files/export.h"
#include "ui/plots/energypanel.h"
#include "ui/plots/figures.h"
#include "ui/plots/instruments.h"
#include "ui/plots/plotexport.h"
#include "ui/plots/sweepfigures.h"
#include "ui/plots/userplot.h"

#include <QDockWidget>
#include <QImage>
#include <QMenuBar>
#include <QSettings>
#include <QTemporaryDir>
#include <QtTest>

using namespace gyro;
using namespace gyro::ui;

class TestInstruments : public QObject {
    Q_OBJECT

private slots:
    void energyPanelShowsTheLedger();
    void userPlotDrawsThePhasePortraitAndTheSpectrum();
    void userPlotsAreKeptWithTheLayout();
    void aNewUserPlotOpensDocked();
    void sweepFiguresReadTheTiltInDegrees();
    void aQuantityTheSweepDoesNotChangeIsShownConstant();
    void plotDataExportIsWhatThePlotShows();
    void pictureSizeRule_data();
    void pictureSizeRule();
    void figuresAtAChosenSize();
};

namespace {

std::vector<Sample> run(const char* preset, double duration) {
    Simulation sim(presetParameters(*findPreset(preset)), {});
    std::vector<Sample> out;
    sim.advanceTo(duration, [&](const Sample& s) { out.push_back(s); });
    return out;
}

std::deque<CsvRow> rowsOf(const std::vector<Sample>& samples) {
    std::deque<CsvRow> rows;
    for (const Sample& s : samples) rows.push_back(csvRow(s));
    return rows;
}

}  // namespace

void TestInstruments::energyPanelShowsTheLedger() {
    const std::vector<Sample> samples = run("case2", 6.0);
    EnergyPanel panel;
    panel.resize(500, 700);
    panel.append(samples);
    panel.refresh(0, 6);
    const EnergyLedger& l = samples.back().ledger;
    const auto shown = panel.shownValues();
    const double expected[] = {l.keShell, l.keCase, l.keRotor, l.pe, l.workMotor, l.dissipatedSliding,
                               l.dissipatedRolling, l.dissipatedSpin, l.dissipatedInternal};
    for (int i = 0; i < EnergyPanel::kBars; ++i) QCOMPARE(shown[i], expected[i]);
    // Case 2: the rotor holds almost all the energy; the internal friction took most of the motor's work.
    QVERIFY(shown[2] > 25 && shown[8] > 0.5 * shown[4]);
    double residual = 0;
    for (const Sample& s : samples) residual = std::max(residual, std::abs(s.ledger.residual));
    QCOMPARE(panel.largestResidual(), residual);
    // The ledger plot: E - E(0) and work - dissipated lie on each other, sample by sample.
    QCustomPlot* plot = panel.ledgerPlot();
    QCOMPARE(plot->graphCount(), 7);
    const auto change = plot->graph(0)->data(), balance = plot->graph(6)->data();
    QCOMPARE(change->size(), balance->size());
    QVERIFY(change->size() > 100);
    for (int i = 0; i < change->size(); ++i) QVERIFY(std::abs(change->at(i)->value - balance->at(i)->value) < 1e-9);
    panel.clear();
    QCOMPARE(panel.shownValues()[2], 0.0);
}

void TestInstruments::userPlotDrawsThePhasePortraitAndTheSpectrum() {
    // Case 1: w20y against w20x is the nutation's circle about the origin; the spectrum of w20x
    // over the shown window peaks at the free dual-spin nutation frequency (MODEL.md section 7).
    const std::vector<Sample> samples = run("case1", 10.0);
    const std::deque<CsvRow> rows = rowsOf(samples);
    UserPlot plot;
    plot.resize(600, 450);
    QVERIFY(plot.setAxes("w20x", "w20y", UserPlot::Mode::Curve));
    plot.refresh(rows, 2.0, 10.0);
    QCOMPARE(plot.pointsShown(), 801);
    const QCPRange x = plot.plot()->xAxis->range(), y = plot.plot()->yAxis->range();
    QVERIFY(x.lower < -2.5 && x.upper > 2.5 && y.lower < -2.5 && y.upper > 2.5);  // |w20| ~ 3 rad/s
    QVERIFY(std::isnan(plot.peakFrequency()));
    QVERIFY(plot.setAxes("t", "w20x", UserPlot::Mode::Spectrum));
    plot.refresh(rows, 0.1, 10.0);
    const Parameters p = presetParameters(*findPreset("case1"));
    const double theory = 1.0 / nutationPeriodExact(p, samples.back().diagnostics.innerMomentum.norm());
    qInfo("spectrum peak %.4f Hz, nutation %.4f Hz", plot.peakFrequency(), theory);
    QVERIFY(std::abs(plot.peakFrequency() - theory) < 0.01);  // a tenth of the 0.1 Hz bin
    // The frequency axis is sized to the spectrum's content: the 4 Hz peak in the left third
    // to half of it, not squeezed against the left end of an axis to the 50 Hz Nyquist frequency.
    const QCPRange f = plot.plot()->xAxis->range();
    qInfo("spectrum axis %.2f .. %.2f Hz", f.lower, f.upper);
    QCOMPARE(f.lower, 0.0);
    QVERIFY2(f.upper >= 3 * plot.peakFrequency() - 1e-9 && f.upper < 25, qPrintable(QString::number(f.upper)));
    QVERIFY(!plot.setAxes("nosuch", "w20x", UserPlot::Mode::Curve));
    QCOMPARE(plot.yColumn(), QString("w20x"));  // unchanged
}

void TestInstruments::userPlotsAreKeptWithTheLayout() {
    QCoreApplication::setOrganizationName("gyrosphere-test");
    QCoreApplication::setApplicationName(QString("instruments-%1").arg(QCoreApplication::applicationPid()));
    QSettings().clear();
    WindowOptions o = test::presetOptions("case1");
    o.allow3D = false;
    o.useSettings = true;  // this test's own store (above)
    {
        MainWindow w(o);
        w.show();
        QTRY_VERIFY(w.framesHandled() > 2);
        w.instruments()->addUserPlot("x=w20x;y=w20y;mode=curve");
        w.instruments()->addUserPlot("x=t;y=eta;mode=spectrum");
        w.instruments()->energyDock()->show();
        w.close();
    }
    QCOMPARE(QSettings().value("window/userPlots").toStringList(),
             QStringList({"x=w20x;y=w20y;mode=curve", "x=t;y=eta;mode=spectrum"}));
    {
        MainWindow w(o);  // a restart: the same layout
        w.show();
        QTRY_VERIFY(w.framesHandled() > 2);
        const auto& plots = w.instruments()->userPlots();
        QCOMPARE(plots.size(), std::size_t(2));
        QCOMPARE(plots[1]->yColumn(), QString("eta"));
        QVERIFY(plots[1]->mode() == UserPlot::Mode::Spectrum);
        QVERIFY(w.instruments()->energyDock()->isVisible());
        // Closing a user plot's dock removes it from the layout.
        auto* dock = qobject_cast<QDockWidget*>(plots[0]->parentWidget());
        QVERIFY(dock != nullptr);
        dock->close();
        QTRY_COMPARE(w.instruments()->userPlots().size(), std::size_t(1));
        w.close();
    }
    QCOMPARE(QSettings().value("window/userPlots").toStringList(), QStringList({"x=t;y=eta;mode=spectrum"}));
    QSettings().clear();
    QFile::remove(QSettings().fileName());
}

void TestInstruments::aNewUserPlotOpensDocked() {
    // A new user plot joins the window at its right (not a floating window at the screen's
    // top-left corner, over the menu bar and the run's buttons).
    WindowOptions o = test::presetOptions("case1");
    o.allow3D = false;
    MainWindow w(o);
    w.resize(1400, 900);
    w.show();
    QTRY_VERIFY(w.framesHandled() > 2);
    UserPlot* plot = w.instruments()->addUserPlot("x=w20x;y=w20y;mode=curve");
    auto* dock = qobject_cast<QDockWidget*>(plot->parentWidget());
    QVERIFY(dock != nullptr);
    QTRY_VERIFY(dock->isVisible());
    QVERIFY(!dock->isFloating());
    QVERIFY(!dock->isWindow());
    QCOMPARE(w.dockWidgetArea(dock), Qt::RightDockWidgetArea);
    QVERIFY2(w.rect().contains(dock->geometry()), qPrintable(QString("%1,%2 %3x%4").arg(dock->x()).arg(dock->y())
                                                                 .arg(dock->width()).arg(dock->height())));
    QVERIFY(dock->geometry().top() > w.menuBar()->geometry().bottom());  // never over the menu bar
}

void TestInstruments::sweepFiguresReadTheTiltInDegrees() {
    // sweep.csv keeps the peak tilt in radians (SI); its figure reads it in degrees, as the
    // window's tilt plot does: 0.1 and 0.5 rad are 5.7 and 28.6 deg.
    const std::string table = "run,K1,status,end_time,peak_eta\n1,0.5,ok,2,0.1\n2,1,ok,2,0.5\n";
    QTemporaryDir dir;
    QVERIFY(writeSweepFigures(table, {"K1"}, dir.path().toStdString()).empty());
    QFile svg(dir.filePath("peak_eta.svg"));
    QVERIFY(svg.open(QIODevice::ReadOnly));
    const QString text = QString::fromUtf8(svg.readAll());
    // The SVG writes a label in runs of one font each ("peak tilt ", "\u03b7 (", "deg)"): read as one.
    QString words = text;
    words.remove(QRegularExpression("<[^>]*>")).remove('\n');
    QVERIFY2(words.contains("peak tilt \u03b7 (deg)") && !words.contains("\u03b7 (rad)"), "the axis says the unit it is drawn in");
    // Tick labels in degrees: 25 lies on the axis; 0.1 .. 0.5 rad would tick 0.1, 0.2, ...
    QVERIFY2(text.contains(">25<"), "a tick at 25 deg");
    QVERIFY(!text.contains(">0.2<"));
}

// The text of an SVG figure, its runs of one font joined.
QString svgWords(const QString& path) {
    QFile svg(path);
    if (!svg.open(QIODevice::ReadOnly)) return {};
    QString words = QString::fromUtf8(svg.readAll());
    return words.remove(QRegularExpression("<[^>]*>")).remove('\n');
}

void TestInstruments::aQuantityTheSweepDoesNotChangeIsShownConstant() {
    // Over a 2x2 grid no run slips (slip_time 0 s everywhere) and every run lasts 2 s: such a
    // figure says the one value and spans a readable scale about it, not +-1e-9 of noise; the
    // final x, which varies, is drawn over its range as before.
    const std::string table = "run,K1,mu,status,end_time,final_x,slip_time\n"
                              "1,0.5,0.3,ok,2,0.1,0\n2,1,0.3,ok,2,0.2,0\n3,0.5,0.8,ok,2,0.3,0\n4,1,0.8,ok,2,0.4,0\n";
    for (const std::vector<std::string>& axes : {std::vector<std::string>{"K1", "mu"}, std::vector<std::string>{"K1"}}) {
        QTemporaryDir dir;
        QVERIFY(writeSweepFigures(axes.size() == 2 ? table : "run,K1,status,end_time,final_x,slip_time\n1,0.5,ok,2,0.1,0\n2,1,ok,2,0.2,0\n",
                                  axes, dir.path().toStdString()).empty());
        for (const auto& [name, value] : {std::pair{"slip_time", "0"}, std::pair{"end_time", "2"}}) {
            const QString words = svgWords(dir.filePath(QString(name) + ".svg"));
            QVERIFY2(words.contains(QString("the same in every run: %1").arg(value)), qPrintable(words.left(400)));
            QVERIFY2(!QRegularExpression(QString::fromUtf8("e-0?9|e-1\\d|0\\.0000|·10-")).match(words).hasMatch(), qPrintable(words.left(600)));
        }
        QVERIFY(!svgWords(dir.filePath("final_x.svg")).contains("the same in every run"));
    }
}

void TestInstruments::plotDataExportIsWhatThePlotShows() {
    const std::vector<Sample> samples = run("case1", 3.0);
    UserPlot plot;
    plot.resize(600, 450);
    QVERIFY(plot.setAxes("t", "eta", UserPlot::Mode::Curve));
    plot.refresh(rowsOf(samples), 1.0, 2.0);
    const QList<QByteArray> lines = plotDataCsv(plot.plot()).trimmed().split('\n');
    QCOMPARE(lines.front(), QByteArray("series,t (s),eta (rad)"));
    QCOMPARE(lines.size(), 1 + 101);  // t = 1.00 ... 2.00
    const QList<QByteArray> first = lines[1].split(',');
    QCOMPARE(first[1].toDouble(), 1.0);
    QCOMPARE(first[2].toDouble(), samples[100].diagnostics.tilt);
    // The energy panel's bars export by name.
    EnergyPanel panel;
    panel.append(samples);
    panel.refresh(0, 3);
    const QByteArray bars = plotDataCsv(panel.barChart());
    QVERIFY2(bars.contains(QString(",rotor,%1").arg(samples.back().ledger.keRotor, 0, 'g', 15).toUtf8()), bars.constData());
    // A picture at the chosen size.
    QTemporaryDir dir;
    QString error;
    QVERIFY2(savePlot(plot.plot(), dir.filePath("eta.png"), 900, 350, false, &error), qPrintable(error));
    QCOMPARE(QImage(dir.filePath("eta.png")).size(), QSize(900, 350));
}

void TestInstruments::pictureSizeRule_data() {
    QTest::addColumn<QString>("text");
    QTest::addColumn<bool>("ok");
    QTest::newRow("1200x800") << "1200x800" << true;
    QTest::newRow("smallest") << "100X100" << true;
    QTest::newRow("largest") << "8000x8000" << true;
    QTest::newRow("too small") << "99x800" << false;
    QTest::newRow("too large") << "1200x8001" << false;
    QTest::newRow("one number") << "1200" << false;
    QTest::newRow("negative") << "-5x100" << false;
    QTest::newRow("words") << "bigxsmall" << false;
}

void TestInstruments::pictureSizeRule() {
    QFETCH(QString, text);
    QFETCH(bool, ok);
    QSize size;
    QString error;
    QCOMPARE(parsePictureSize(text, size, &error), ok);
    if (!ok) {
        QVERIFY2(error.contains("'" + text + "'") && error.contains("100 to 8000"), qPrintable(error));
    } else {
        QVERIFY(size.width() >= kMinPictureSide && size.height() <= kMaxPictureSide);
    }
}

void TestInstruments::figuresAtAChosenSize() {
    const std::vector<Sample> samples = run("case1", 1.0);
    const Parameters p = presetParameters(*findPreset("case1"));
    QTemporaryDir dir;
    QVERIFY(writeFigures(samples, p, dir.path().toStdString(), {}, QSize(640, 480)).empty());
    QCOMPARE(QImage(dir.filePath("w20.png")).size(), QSize(640, 480));
    QCOMPARE(QImage(dir.filePath("path.png")).size(), QSize(640, 480));
    QVERIFY(writeFigures(samples, p, dir.path().toStdString()).empty());
    QCOMPARE(QImage(dir.filePath("path.png")).size(), QSize(800, 800));  // each figure's own size
}

QTEST_MAIN(TestInstruments)
#include "test_instruments.moc"
