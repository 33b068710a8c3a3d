// What the live plots and the controls show a lecturer, offscreen: the friction's use of its limit on its own
// axis (at mu = 0.02 the friction and its limit are flat lines under the normal force's scale),
// empty plots after a new start framed afresh, a pinned reference named in the legends, and the
// precession's heavy-top estimate shown only where it holds (docs/model.md, "Precession"), a
// narrow plot column whole, a time that never comes reading "never", status messages that end
// before the status line's labels, and the arrow keys driving as seen from the camera.
#include "core/files/presets.h"
#include "core/physics/precession.h"
#include "core/physics/simulation.h"
#include "ui/plots/instruments.h"
#include "ui/plots/plotpanel.h"
#include "ui/scene/cameracontroller.h"
#include "ui/timeline/eventmarkers.h"
#include "ui/widgets/parameterpanel.h"
#include "ui/widgets/statusmessage.h"

#include <qcustomplot.h>

#include <Qt3DRender/QCamera>

#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QMainWindow>
#include <QRegularExpression>
#include <QScrollArea>
#include <QStatusBar>
#include <QtTest>

using namespace gyro;
using namespace gyro::ui;

namespace {

std::vector<Sample> run(const Parameters& p, double duration) {
    Simulation sim(p, {});
    std::vector<Sample> out;
    sim.advanceTo(duration, [&](const Sample& s) { out.push_back(s); });
    return out;
}

Parameters preset(const char* name) { return presetParameters(*findPreset(name)); }

// Case 2 on a floor of mu = mu_k = 0.02, the reference a lecturer pins.
Parameters slipperyCase2() {
    Parameters p = preset("case2");
    p.mu = p.mu_k = 0.02;
    return p;
}

constexpr std::size_t kForces = 5, kTilt = 2;  // PlotPanel::plots(): the contact forces, the tilt
constexpr int kFrictionUse = 3;                // the forces plot's fourth series

QCPRange rangeOf(const QCPGraph* g) {
    bool found = false;
    return g->data()->valueRange(found);
}

}  // namespace

class TestPlots : public QObject {
    Q_OBJECT

private slots:
    void frictionUseReachesItsLimitAtLowFriction();
    void emptyPlotsStartWithFreshRanges();
    void eventMarksGoWithTheRun();
    void pinnedReferenceIsNamed();
    void everyLegendEntryStaysWholeWithAReference();
    void precessionEstimateOnlyWhereItHolds();
    void aNarrowPanelReflowsItsPlots();
    void aTimeThatNeverComesReadsNever();
    void statusMessagesEndBeforeTheLabels();
    void arrowKeysDriveAsSeenFromTheCamera();
};

void TestPlots::frictionUseReachesItsLimitAtLowFriction() {
    // Case 2 at mu = mu' = 0.02: the contact slips, and a slipping contact's friction is mu' lambda,
    // its whole limit mu lambda: the use is 1 there. At the preset's mu = 0.8 it sticks well inside.
    for (const double mu : {0.02, 0.8}) {
        Parameters p = preset("case2");
        p.mu = mu;
        p.mu_k = std::min(p.mu_k, mu);
        const std::vector<Sample> samples = run(p, 6.0);
        PlotPanel panel(nullptr, samples.size());
        panel.resize(1000, 1200);
        panel.show();
        panel.append(samples, p);
        panel.refresh(samples.back().t);
        QCustomPlot* forces = panel.plots()[kForces];
        QCPGraph* use = forces->graph(kFrictionUse);
        QCOMPARE(use->valueAxis(), forces->yAxis2);
        QVERIFY(forces->yAxis2->visible());
        QCOMPARE(forces->yAxis2->range().lower, 0.0);
        QCOMPARE(forces->yAxis2->range().upper, 1.1);
        int slipping = 0;
        double largest = 0;
        for (const Sample& s : samples) {
            if (s.t < samples.back().t - panel.windowSeconds()) continue;
            const double u = s.contact.frictionForce.norm() / (mu * s.contact.normalForce);
            largest = std::max(largest, u);
            if (s.slipping) {
                ++slipping;
                QVERIFY2(std::abs(u - p.mu_k / mu) < 1e-9, qPrintable(QString("t = %1: use %2").arg(s.t).arg(u)));
            }
        }
        const QCPRange drawn = rangeOf(use);
        qInfo("mu = %.2f: %d slipping samples, friction use up to %.4f (drawn up to %.4f); forces axis %.2f .. %.2f N", mu,
              slipping, largest, drawn.upper, forces->yAxis->range().lower, forces->yAxis->range().upper);
        QCOMPARE(drawn.upper, largest);  // the decimation keeps every pixel column's largest value
        if (mu < 0.1) {
            QVERIFY(slipping > 10);
            QVERIFY(drawn.upper > 0.999);
        } else {
            QCOMPARE(slipping, 0);
            QVERIFY(drawn.upper < 0.9);
        }
        // The normal force's axis is framed by the forces alone, not by the use's 0 to 1.
        double highestForce = 0;
        for (int g = 0; g < kFrictionUse; ++g) highestForce = std::max(highestForce, rangeOf(forces->graph(g)).upper);
        QVERIFY(forces->yAxis->range().upper < 1.2 * highestForce);
    }
}

// The marks of visible event lines (kicks, slips, changes) on the time plots.
int shownEventMarks(const PlotPanel& panel) {
    int shown = 0;
    for (QCustomPlot* plot : panel.plots())
        for (int i = 0; i < plot->itemCount(); ++i)
            shown += plot->item(i)->objectName() == "event-marker" && plot->item(i)->visible();
    return shown;
}

void TestPlots::eventMarksGoWithTheRun() {
    // Case 1's kick and a slip are marked on every time plot; cleared for another preset (Free
    // play starts paused, with no sample to draw and no event of its own), the marks go too.
    const Parameters p = preset("case1");
    const std::vector<Sample> samples = run(p, 2.0);
    PlotPanel panel(nullptr, samples.size());
    panel.resize(1000, 1200);
    panel.show();
    panel.markers()->setEvents({RunEvent{0.5, RunEventKind::Kick, "kick"}, RunEvent{1.2, RunEventKind::StickToSlip, "slip"}});
    panel.append(samples, p);
    panel.refresh(samples.back().t, 1000);
    QVERIFY2(shownEventMarks(panel) >= 2, qPrintable(QString("%1 marks").arg(shownEventMarks(panel))));
    panel.clear();
    panel.refresh(0, 1000);
    QCOMPARE(shownEventMarks(panel), 0);
    QVERIFY(panel.markers()->events().empty());
}

void TestPlots::emptyPlotsStartWithFreshRanges() {
    // After Case 2 the plots are cleared for a new start (a preset chosen): nothing of the old
    // run's ranges stays to frame the next one's first samples.
    const PlotPanel fresh;
    const Parameters p = preset("case2");
    const std::vector<Sample> samples = run(p, 4.0);
    PlotPanel panel(nullptr, samples.size());
    panel.resize(1000, 1200);
    panel.show();
    panel.append(samples, p);
    panel.refresh(samples.back().t);
    QVERIFY(panel.plots()[kForces]->yAxis->range().upper > 20);  // the normal force, ~47 N
    panel.clear();
    for (std::size_t k = 0; k < panel.plots().size(); ++k) {
        for (const auto& [axis, before] : {std::pair{panel.plots()[k]->yAxis, fresh.plots()[k]->yAxis},
                                           std::pair{panel.plots()[k]->yAxis2, fresh.plots()[k]->yAxis2}}) {
            QVERIFY2(axis->range() == before->range(),
                     qPrintable(QString("plot %1: %2 .. %3 after clearing").arg(k).arg(axis->range().lower).arg(axis->range().upper)));
        }
        if (k >= PlotPanel::timePlotSpecs().size())
            QVERIFY(panel.plots()[k]->xAxis->range() == fresh.plots()[k]->xAxis->range());
    }
    // With a pinned reference the cleared time plots frame its curves over the first window.
    panel.append(samples, p);
    panel.pinReference("Case 2");
    panel.clear();
    QCustomPlot* tilt = panel.plots()[kTilt];
    const QCPRange ghost = rangeOf(tilt->graph(1));
    QVERIFY(tilt->graph(1)->visible() && tilt->graph(1)->dataCount() > 100);
    QVERIFY(tilt->yAxis->range().contains(ghost.lower) && tilt->yAxis->range().contains(ghost.upper));
}

void TestPlots::pinnedReferenceIsNamed() {
    const Parameters p = slipperyCase2();
    const std::vector<Sample> samples = run(p, 2.0);
    PlotPanel panel(nullptr, samples.size());
    panel.resize(1000, 1200);
    panel.append(samples, p);
    panel.pinReference("Case 2");
    const QString name = QString("reference: Case 2, \u03bc = 0.02");
    QCOMPARE(panel.referenceName(), name);
    for (std::size_t k = 0; k < PlotPanel::timePlotSpecs().size(); ++k) {
        QCustomPlot* plot = panel.plots()[k];
        const int live = static_cast<int>(PlotPanel::timePlotSpecs()[k].series.size());
        QCOMPARE(plot->graph(live)->name(), name);
        QVERIFY(plot->legend->visible() && plot->legend->hasItemWithPlottable(plot->graph(live)));
    }
    panel.clearReference();
    QVERIFY(panel.referenceName().isEmpty());
    QVERIFY(!panel.plots()[kTilt]->legend->hasItemWithPlottable(panel.plots()[kTilt]->graph(1)));
    // Without a run's name: its friction alone.
    panel.pinReference();
    QCOMPARE(panel.referenceName(), QString("reference: \u03bc = 0.02"));
}

void TestPlots::everyLegendEntryStaysWholeWithAReference() {
    // A plot as presentation shows four on a projector (about 480 px wide, legend text 22 px):
    // after a reference is pinned every legend entry, each series and the reference, is shown at
    // the width its icon and words need, and the legend stays inside its plot.
    const Parameters p = slipperyCase2();
    const std::vector<Sample> samples = run(p, 2.0);
    PlotPanel panel(nullptr, samples.size());
    panel.resize(500, 3000);
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    QCOMPARE(panel.columns(), 1);
    QFont legendFont("Sans");
    legendFont.setPixelSize(22);
    for (QCustomPlot* plot : panel.plots()) {
        plot->legend->setFont(legendFont);
        plot->legend->setIconSize(33, 15);
        fitLegend(plot, plot->width() - 8);
    }
    panel.append(samples, p);
    panel.pinReference("Case 2");
    QStringList cut;
    for (std::size_t k = 0; k < PlotPanel::timePlotSpecs().size(); ++k) {
        QCustomPlot* plot = panel.plots()[k];
        plot->replot();
        QCPLegend* legend = plot->legend;
        if (legend->outerRect().right() > plot->width() || legend->outerRect().left() < 0)
            cut << QString("plot %1: the legend spans %2..%3 px of %4").arg(k).arg(legend->outerRect().left())
                       .arg(legend->outerRect().right()).arg(plot->width());
        for (int i = 0; i < legend->itemCount(); ++i) {
            auto* item = qobject_cast<QCPPlottableLegendItem*>(legend->item(i));
            if (!item) continue;
            const int needs = legend->item(i)->minimumOuterSizeHint().width(), has = item->outerRect().width();
            if (has < needs) cut << QString("plot %1: '%2' shown %3 px of %4").arg(k).arg(item->plottable()->name()).arg(has).arg(needs);
        }
    }
    QVERIFY2(cut.isEmpty(), qPrintable(cut.join("; ")));
}

void TestPlots::precessionEstimateOnlyWhereItHolds() {
    // Case 3: the feedback couples case and shell, and R2's sideways part (m2 |R2xy| = 0.020 kg m)
    // is twice the axial l: the heavy-top estimate is not shown as if it held.
    QMainWindow window;
    const Parameters case3 = preset("case3");
    const PrecessionApplicability a = precessionApplicability(case3);
    QVERIFY(a.feedback && a.sidewaysOffset);
    QVERIFY(a.sidewaysOffsetNorm > 1.5 * std::abs(a.axialOffset));
    {
        Instruments instruments(&window);
        instruments.append(run(case3, 6.0), case3);
        const QString text = instruments.precessionText(0, case3);
        qInfo("Case 3: %s", qPrintable(text));
        QVERIFY2(text.contains("does not apply") && text.contains("feedback") && text.contains("off the axis"), qPrintable(text));
        QVERIFY2(!text.contains(QString::number(instruments.estimatedPrecession(0), 'f', 3)), qPrintable(text));
        QVERIFY(text.startsWith(QString("precession %1 rad/s").arg(instruments.measuredPrecession(0), 0, 'f', 3)));
    }
    // Case 1 with the rotor's mass centre on the axis above the centre (docs/model.md's check):
    // no feedback, no sideways offset, the estimate beside the measured rate.
    Parameters top = preset("case1");
    top.R3 = Vec3(0, 0, 0.01);
    QVERIFY(precessionApplicability(top).applies());
    Instruments instruments(&window);
    instruments.append(run(top, 6.0), top);
    const QString text = instruments.precessionText(0, top);
    qInfo("Case 1, R3 = (0, 0, 0.01) m: %s", qPrintable(text));
    QCOMPARE(text, QString("precession %1 rad/s (estimate %2)")
                       .arg(instruments.measuredPrecession(0), 0, 'f', 3)
                       .arg(instruments.estimatedPrecession(0), 0, 'f', 3));
    // Case 2 (feedback, no offsets): the reason is the feedback alone.
    const QString case2 = instruments.precessionText(0, preset("case2"));
    QVERIFY2(case2.contains("feedback") && !case2.contains("off the axis"), qPrintable(case2));
    // In a locale of decimal commas the rates are written as the window's other numbers are.
    const QLocale before;
    QLocale::setDefault(QLocale(QLocale::German, QLocale::Germany));
    const QString german = instruments.precessionText(0, top);
    QLocale::setDefault(before);
    const QLocale de(QLocale::German, QLocale::Germany);
    QCOMPARE(german, QString("precession %1 rad/s (estimate %2)")
                         .arg(de.toString(instruments.measuredPrecession(0), 'f', 3), de.toString(instruments.estimatedPrecession(0), 'f', 3)));
    QVERIFY2(german.contains(',') && !QRegularExpression("\\d\\.\\d").match(german).hasMatch(), qPrintable(german));
}

void TestPlots::aNarrowPanelReflowsItsPlots() {
    // The plot column of a 900x600 window is about 260 px wide: one column, every plot whole
    // inside the visible width (the panel scrolls vertically only).
    PlotPanel panel;
    panel.resize(260, 700);
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    QCOMPARE(panel.columns(), 1);
    auto* scroll = panel.findChild<QScrollArea*>();
    QVERIFY(scroll);
    const int visible = scroll->viewport()->width();
    for (QCustomPlot* plot : panel.plots()) {
        const QRect r(plot->mapTo(scroll->viewport(), QPoint(0, 0)), plot->size());
        QVERIFY2(r.left() >= 0 && r.right() < visible,
                 qPrintable(QString("a plot spans %1..%2 px of a %3 px wide panel").arg(r.left()).arg(r.right()).arg(visible)));
    }
}

void TestPlots::aTimeThatNeverComesReadsNever() {
    // Free play's desired velocity never ends: t_d = 1e6 s, the largest the box takes.
    ParameterPanel panel;
    panel.showParameters(preset("free"));
    auto* box = panel.findChild<QDoubleSpinBox*>("param-t_d");
    QVERIFY(box);
    QCOMPARE(box->value(), 1e6);
    QCOMPARE(box->text(), QString("never"));
    panel.showParameters(preset("case2"));
    QCOMPARE(box->text(), QString("5.00"));  // Case 2's 5 s as before
    // Typed in, "never" is the largest time again, and the edit says so.
    QString change;
    connect(&panel, &ParameterPanel::changeMade, this, [&](const QString& c) { change = c; });
    auto* edit = box->findChild<QLineEdit*>();
    QVERIFY(edit);
    edit->selectAll();
    QTest::keyClicks(edit, "never");
    QTest::keyClick(edit, Qt::Key_Return);
    QCOMPARE(box->value(), 1e6);
    QCOMPARE(panel.shown().t_d, 1e6);
    QCOMPARE(change, QString("t_d = never (was 5.00)"));
}

namespace {

// Columns of a picture holding dark ink (text) in rows [top, bottom].
std::vector<bool> inkColumns(const QImage& image) {
    std::vector<bool> ink(static_cast<std::size_t>(image.width()), false);
    for (int x = 0; x < image.width(); ++x)
        for (int y = 0; y < image.height() && !ink[static_cast<std::size_t>(x)]; ++y) ink[static_cast<std::size_t>(x)] = qGray(image.pixel(x, y)) < 120;
    return ink;
}

}  // namespace

void TestPlots::statusMessagesEndBeforeTheLabels() {
    QMainWindow window;
    window.resize(700, 200);
    auto* time = new QLabel("t = 55.05 s");
    window.statusBar()->addPermanentWidget(time);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    const QString message = "Edits made while scrubbing wait for Continue from here or Play; press Play to apply a change made";
    const auto inkBeforeLabel = [&] {
        QTest::qWait(50);
        const std::vector<bool> ink = inkColumns(window.statusBar()->grab().toImage());
        int last = -1;  // the rightmost inked column left of the label
        for (int x = 0; x < time->x(); ++x)
            if (ink[static_cast<std::size_t>(x)]) last = x;
        return last;
    };
    // QStatusBar's own drawing: the message runs up to the label and is cut there, mid-letter.
    window.statusBar()->showMessage(message);
    const int plain = inkBeforeLabel();
    auto* drawing = StatusMessageDrawing::install(window.statusBar());
    window.statusBar()->showMessage(message);  // the window installs it before any message
    const int drawn = inkBeforeLabel();
    qInfo("the message's ink ends %d px before the label, %d px with its own drawing (gap %d px)", time->x() - 1 - plain,
          time->x() - 1 - drawn, drawing->gap());
    QVERIFY(time->x() - 1 - plain < 8);  // what the lecturer saw: "...a change madet = 55.05 s"
    QVERIFY(drawn > 100);                // the message is there
    QVERIFY2(time->x() - 1 - drawn >= drawing->gap() - 2, qPrintable(QString::number(time->x() - 1 - drawn)));
    QVERIFY(drawing->shownText().endsWith(QChar(0x2026)));  // cut with an ellipsis, the whole in the tooltip
    QCOMPARE(window.statusBar()->toolTip(), message);
    // A short message is drawn whole.
    window.statusBar()->showMessage("Pinned");
    QCOMPARE(drawing->shownText(), QString("Pinned"));
    window.statusBar()->clearMessage();
    QVERIFY(drawing->shownText().isEmpty());
}

void TestPlots::arrowKeysDriveAsSeenFromTheCamera() {
    // Up rolls the sphere away from the camera, Right to the camera's right, wherever the camera
    // was orbited to. The camera's view on the floor: Qt3D's (X, -Z) are the floor's (x, y).
    Qt3DRender::QCamera camera;
    CameraController controller(&camera, 0.2);
    controller.applyPreset(CameraPreset::Follow);
    const double rate = 2.0;
    for (int turn = 0; turn < 8; ++turn) {
        const QVector3D view = camera.viewCenter() - camera.position();
        const double fx = view.x(), fy = -view.z(), fn = std::hypot(fx, fy);
        const double ahead[2] = {fx / fn, fy / fn}, side[2] = {ahead[1], -ahead[0]};  // right: a quarter clockwise
        // The centre's velocity of a rolling sphere is r (wy, -wx) (rolling along +x needs +wy).
        const auto along = [&](const QPointF& w, const double* dir) { return (w.y() * dir[0] - w.x() * dir[1]) / rate; };
        const double a = controller.azimuthDegrees();
        QVERIFY2(along(driveRateSeenFrom(1, 0, a, rate), ahead) > 1 - 1e-9, qPrintable(QString("Up at azimuth %1").arg(a)));
        QVERIFY(along(driveRateSeenFrom(-1, 0, a, rate), ahead) < -1 + 1e-9);
        QVERIFY2(along(driveRateSeenFrom(0, 1, a, rate), side) > 1 - 1e-9, qPrintable(QString("Right at azimuth %1").arg(a)));
        QVERIFY(along(driveRateSeenFrom(0, -1, a, rate), side) < -1 + 1e-9);
        const QPointF diagonal = driveRateSeenFrom(1, 1, a, rate);  // Up and Right: at the same rate, not faster
        QVERIFY(std::abs(std::hypot(diagonal.x(), diagonal.y()) - rate) < 1e-12);
        controller.orbit(97, 0);  // 39 deg further round
    }
    // Looking along +x (azimuth -90 deg, the 3D view's absence) Up is +x, as the world's axes were.
    const QPointF up = driveRateSeenFrom(1, 0, -90, rate);
    QVERIFY(std::abs(up.x()) < 1e-12 && std::abs(up.y() - rate) < 1e-12);
    QCOMPARE(driveRateSeenFrom(0, 0, 30, rate), QPointF(0, 0));
}

QTEST_MAIN(TestPlots)
#include "test_plots.moc"
