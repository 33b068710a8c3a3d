// The 3D view under a real display (run through xvfb-run): it renders, the picture changes as
// the sphere moves, and --screenshot writes the whole window with the 3D view's pixels.
#include "ui/mainwindow.h"
#include "windowsupport.h"

#include <qcustomplot.h>

#include <QAbstractSlider>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include <set>

using namespace gyro;
using namespace gyro::ui;

namespace {

int distinctColours(const QImage& image, const QRect& area) {
    std::set<QRgb> colours;
    for (int y = area.top(); y <= area.bottom(); y += 3)
        for (int x = area.left(); x <= area.right(); x += 3) colours.insert(image.pixel(x, y) & 0xF0F0F0);
    return static_cast<int>(colours.size());
}

double changedFraction(const QImage& a, const QImage& b) {
    const int w = std::min(a.width(), b.width()), h = std::min(a.height(), b.height());
    long changed = 0, total = 0;
    for (int y = 0; y < h; y += 2)
        for (int x = 0; x < w; x += 2) {
            ++total;
            const QRgb p = a.pixel(x, y), q = b.pixel(x, y);
            if (std::abs(qRed(p) - qRed(q)) + std::abs(qGreen(p) - qGreen(q)) + std::abs(qBlue(p) - qBlue(q)) > 30)
                ++changed;
        }
    return static_cast<double>(changed) / static_cast<double>(total);
}

}  // namespace

class TestGui3D : public QObject {
    Q_OBJECT

private slots:
    void viewRendersAndFollowsTheMotion();
    void screenshotHoldsTheWholeWindow();
    void pinnedReferenceShowsAsGhost();
};

// Pixels within a few levels of the reference path's colour (165, 95, 200).
int referencePixels(const QImage& image) {
    int n = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) {
            const QRgb p = image.pixel(x, y);
            if (std::abs(qRed(p) - 165) < 14 && std::abs(qGreen(p) - 95) < 14 && std::abs(qBlue(p) - 200) < 14) ++n;
        }
    return n;
}

void TestGui3D::pinnedReferenceShowsAsGhost() {
    WindowOptions o;
    o.presetName = "case2";
    o.parameters = presetParameters(*findPreset("case2"));
    MainWindow w(o);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    w.setSpeedIndex(9);
    w.simulation()->post([wk = w.worker()] { wk->runUntil(4.0); });
    QTRY_VERIFY_WITH_TIMEOUT(w.lastSnapshot().t >= 4.0 - 1e-9 && !w.lastSnapshot().running, 30000);
    QTest::qWait(300);
    const int before = referencePixels(gyro::test::captureFrame(w.scene()));
    w.pinReference();
    QVERIFY(w.plots()->hasReference());
    // A new run from the start with a lower gain: the pinned run stays as a ghost.
    w.findChild<QAbstractSlider*>("slider-K1")->setValue(60);  // K1 = 0.3
    QTRY_COMPARE(w.worker()->currentParameters().K1, 0.3);
    w.simulation()->post([wk = w.worker()] { wk->reset(); wk->runUntil(2.0); });
    QTRY_VERIFY_WITH_TIMEOUT(w.lastSnapshot().t >= 2.0 - 1e-9 && !w.lastSnapshot().running && w.lastSnapshot().t < 3, 30000);
    QTest::qWait(500);
    const int after = referencePixels(gyro::test::captureFrame(w.scene()));
    qInfo("reference-coloured pixels in the 3D view: %d before pinning, %d with the pinned path", before, after);
    QVERIFY(after > before + 100);
    // Every time plot carries the reference's curves over the new run's window.
    for (std::size_t k = 0; k < PlotPanel::timePlotSpecs().size(); ++k) {
        QCustomPlot* plot = w.plots()->plots()[k];
        const int live = static_cast<int>(PlotPanel::timePlotSpecs()[k].series.size());
        QVERIFY(plot->graph(live)->visible());
        QVERIFY(plot->graph(live)->dataCount() > 50);
    }
    QString error;
    const QString picture = qEnvironmentVariable("GYRO_TEST_PICTURES", QDir::tempPath()) + "/reference-ghost.png";
    QVERIFY2(w.saveWindowPicture(picture, &error), qPrintable(error));
    w.clearReference();
    QVERIFY(!w.plots()->hasReference());
    QVERIFY(!w.plots()->plots()[0]->graph(2)->visible());
}

void TestGui3D::viewRendersAndFollowsTheMotion() {
    WindowOptions o;
    o.presetName = "case1";
    o.parameters = presetParameters(*findPreset("case1"));
    MainWindow w(o);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY2(w.scene()->rendersPixels(), "no GL here: run this test under xvfb-run");
    QTRY_VERIFY_WITH_TIMEOUT(w.scene()->framesDrawn() > 3, 15000);
    const QImage before = gyro::test::captureFrame(w.scene());
    QVERIFY(!before.isNull());
    QVERIFY(before.width() > 200 && before.height() > 200);
    QVERIFY2(distinctColours(before, before.rect()) > 20, "the frame is nearly uniform");
    // Roll for 2 s: the shell turns about 1.3 rad and the nutating gyro axis swings.
    w.setSpeedIndex(9);
    w.simulation()->post([worker = w.worker()] { worker->runUntil(2.0); });
    QTRY_VERIFY_WITH_TIMEOUT(w.lastSnapshot().t >= 2.0 - 1e-9, 15000);
    QTest::qWait(500);
    const QImage after = gyro::test::captureFrame(w.scene());
    const double changed = changedFraction(before, after);
    qInfo("frame %dx%d, %d distinct colours; %.1f%% of the pixels changed over 2 s", before.width(), before.height(),
          distinctColours(before, before.rect()), 100 * changed);
    QVERIFY2(changed > 0.005, qPrintable(QString("only %1 of the pixels changed").arg(changed)));
}

void TestGui3D::screenshotHoldsTheWholeWindow() {
    QTemporaryDir dir;
    const QString png = dir.filePath("window.png");
    QProcess p;
    p.start(GYROSPHERE_EXE, {"--preset", "case3", "--run-for", "5", "--screenshot", png});
    QVERIFY(p.waitForFinished(60000));
    QCOMPARE(p.exitCode(), 0);
    QImage image(png);
    QVERIFY(!image.isNull());
    QVERIFY(image.width() >= 1200 && image.height() >= 800);
    // The 3D view sits left of the plots, right of the controls: its pixels must be real
    // (a plain widget grab leaves a GL container one flat colour).
    const QRect view(image.width() * 27 / 100, image.height() / 4, image.width() / 5, image.height() / 2);
    QVERIFY2(distinctColours(image, view) > 20, "the 3D view area of the screenshot is flat");
}

QTEST_MAIN(TestGui3D)
#include "test_gui3d.moc"
