// The window on the offscreen platform: it builds with the 3D fallback, the sliders reach the
// running simulation, the transport does what it says, presets reset, plots fill, closing
// while running stops the simulation thread cleanly; undo and redo, plot pictures, exports
// (refused, and beyond what memory keeps), parameter sets and the remembered settings.
#include "core/control/controllers.h"
#include "core/physics/runsettings.h"
#include "core/physics/session.h"
#include "core/files/sessionfile.h"
#include "ui/window/mainwindow.h"
#include "ui/widgets/parameterpanel.h"
#include "ui/plots/plotpanel.h"
#include "ui/window/runfiles.h"
#include "windowsupport.h"

#include <qcustomplot.h>

#include <QAbstractButton>
#include <QCheckBox>
#include <QComboBox>
#include <QDockWidget>
#include <QStatusBar>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QGroupBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QScrollArea>
#include <QScrollBar>
#include <QTextDocument>
#include <QLabel>
#include <QLineEdit>
#include <QStatusBar>
#include <QPushButton>
#include <QSettings>
#include <QSlider>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>

#include <sstream>

using namespace gyro;
using namespace gyro::ui;

namespace {

WindowOptions options(const char* preset) { return test::presetOptions(preset); }

// Picks "manual drive" as a user would; the drive keys go to the active window only.
bool chooseManualDrive(MainWindow& w) {
    if (!QTest::qWaitForWindowActive(&w)) return false;
    auto* controller = w.findChild<QComboBox*>("controller");
    const int manualDrive = static_cast<int>(control::controllers().size());  // after the controllers
    controller->setCurrentIndex(manualDrive);
    emit controller->activated(manualDrive);
    QElapsedTimer clock;
    clock.start();
    while (w.worker()->currentParameters().t_d != 1e6 && clock.elapsed() < 5000) QTest::qWait(5);
    return w.worker()->currentParameters().t_d == 1e6;
}

// Case 1 from a headless run: after the impulse its energy is constant (no dissipation), the
// flattest curve a plot has to label.
std::vector<Sample> case1Samples(double duration) {
    Session session;
    session.presetName = "case1";
    session.start = presetParameters(*findPreset("case1"));
    session.duration = duration;
    std::vector<Sample> samples;
    replaySession(session, [&](const Sample& s) { samples.push_back(s); });
    return samples;
}

// Rich text as it reads.
QString plainText(const QString& html) {
    QTextDocument doc;
    doc.setHtml(html);
    return doc.toPlainText();
}

void sendWheel(QWidget* target, int notches) {
    const QPointF at(target->width() / 2.0, target->height() / 2.0);
    QWheelEvent wheel(at, target->mapToGlobal(at), QPoint(), QPoint(0, 120 * notches), Qt::NoButton, Qt::NoModifier,
                      Qt::NoScrollPhase, false);
    QApplication::sendEvent(target, &wheel);
}

QScrollArea* scrollAreaAround(QWidget* w) {
    for (QWidget* up = w->parentWidget(); up != nullptr; up = up->parentWidget())
        if (auto* area = qobject_cast<QScrollArea*>(up)) return area;
    return nullptr;
}

}  // namespace

class TestGui : public QObject {
    Q_OBJECT

private slots:
    void buildsWithFallbackView();
    void sliderChangesTheRunningSimulation();
    void invalidValueIsRefusedAtTheWidget();
    void playPauseStepReset();
    void presetSwitchResets();
    void plotsReceiveData();
    void closingWhileRunningStopsTheThread();
    void aStallNeverLetsTheRunRaceAhead();
    void manualDriveFollowsTheKeys();
    void liftOffPausesAndSaysSo();
    void thousandsOfChangesWhileRunning();
    void undoAndRedoParameterChanges();
    void plotsExportAsPngAndSvg();
    void refusedExportKeepsTheData();
    void parameterSetSavesAndLoads();
    void endlessFilesAreRefusedAtOnce();
    void settingsRememberTheLastParameters();
    void wholeRunBeyondMemoryIsReplayedForExport();
    void integratorRefusalSaysWhatTheCommandLineSays();
    void heldDriveKeyIsOneChange();
    void kickIsNotPartOfTheReset();
    void resetKeepsTheUndoHistory();
    void openedSessionClearsThePlots();
    void runPausesAtItsEnd();
    void spaceStaysAtTheEnd();
    void helpListsEveryKey();
    void wheelOverTheControlsScrollsThePanel();
    void labelsSayWhatEachControlIs();
    void refusalDescribesTheValuesInForce();
    void tickLabelsAreDistinct();
    void timePlotsShareOneRange();
    void clearedTimePlotsShareOneRange();
    void legendsStayOffTheData();
    void windowIsUsableFrom1024x700();
    void windowIsUsableFrom1024x700_data();
    void fileDialogsStartInAFolderThatIsThere();
    void aClickOnAPlotGivesTheKeysBack();
};

// Scrolling the panel over a slider or a box moves the panel, not the parameter; once clicked
// (focused) the control takes the wheel.
void TestGui::wheelOverTheControlsScrollsThePanel() {
    MainWindow w(options("case2"));
    w.resize(1024, 700);
    w.show();
    QVERIFY(QTest::qWaitForWindowActive(&w));
    QTRY_VERIFY(w.framesHandled() > 0);
    w.play();
    auto* slider = w.findChild<QSlider*>("slider-R1-z");
    auto* spin = w.findChild<QDoubleSpinBox*>("param-R1-z");
    QScrollArea* area = scrollAreaAround(slider);
    QVERIFY(slider && spin && area);
    QVERIFY(area->verticalScrollBar()->maximum() > 0);  // the panel is taller than the window
    const double r1z = w.worker()->currentParameters().R1.z();
    for (QWidget* control : {static_cast<QWidget*>(slider), static_cast<QWidget*>(spin)}) {
        const int scrolled = area->verticalScrollBar()->value();
        sendWheel(control, -3);
        QVERIFY2(area->verticalScrollBar()->value() > scrolled, qPrintable(control->objectName()));
    }
    QTest::qWait(200);
    QCOMPARE(spin->value(), r1z);
    QCOMPARE(w.worker()->currentParameters().R1.z(), r1z);
    QCOMPARE(w.undoStack()->count(), 0);
    spin->setFocus(Qt::MouseFocusReason);
    QTRY_VERIFY(spin->hasFocus());
    sendWheel(spin, 1);
    QTRY_VERIFY(w.worker()->currentParameters().R1.z() > r1z);
}

// Words, symbols in proper notation, units and frames, from the parameter table.
void TestGui::labelsSayWhatEachControlIs() {
    for (const auto& spec : parameterTable()) QVERIFY2(*spec.words, spec.name);
    MainWindow w(options("case2"));
    w.show();
    QTRY_VERIFY(w.framesHandled() > 0);
    ParameterPanel* panel = w.parameterPanel();
    const auto labelOf = [](QWidget* editor) {
        QWidget* field = editor->parentWidget();
        for (QWidget* up = field; up != nullptr; up = up->parentWidget())
            if (auto* form = qobject_cast<QFormLayout*>(up->layout()))
                if (auto* label = qobject_cast<QLabel*>(form->labelForField(field))) return label->text();
        return QString();
    };
    const QString k1 = plainText(labelOf(w.findChild<QDoubleSpinBox*>("param-K1")));
    QVERIFY2(k1.contains("velocity-error gain") && k1.contains("K1") && k1.contains("N m s/rad"), qPrintable(k1));
    QVERIFY2(labelOf(w.findChild<QDoubleSpinBox*>("param-K1")).contains("K<sub>1</sub>"), "K1's symbol is not subscripted");
    const QString muI = plainText(labelOf(w.findChild<QDoubleSpinBox*>("param-mu_i")));
    QVERIFY2(muI.contains("internal drive friction") && muI.contains(QString::fromUtf8("\u03bc")) &&
                 muI.contains(QString::fromUtf8("kg m\u00b2/s")),
             qPrintable(muI));
    auto* sliding = w.findChild<QCheckBox*>("param-friction_sliding");
    QVERIFY2(sliding->text().contains("stick/slip friction"), qPrintable(sliding->text()));
    // The kick's torque names its frame; every label reads without a raw table name.
    bool kickFrame = false;
    for (QLabel* l : panel->findChildren<QLabel*>()) {
        const QString text = plainText(l->text());
        kickFrame = kickFrame || (text.contains("kick torque") && text.contains("case frame"));
        QVERIFY2(!text.contains('_') && !text.contains('['), qPrintable(text));
        const QString tip = plainText(l->toolTip());
        QVERIFY2(!tip.contains("K1 (K1)"), qPrintable(tip));
    }
    QVERIFY(kickFrame);
    // K1's slider stops at 5, the box takes all of 0 to 1000, and the tooltip says so.
    auto* k1Spin = w.findChild<QDoubleSpinBox*>("param-K1");
    QCOMPARE(k1Spin->maximum(), 1000.0);
    const QString tip = plainText(k1Spin->parentWidget()->toolTip());
    QVERIFY2(tip.contains("slider spans 0 to 5") && tip.contains("allowed: a number from 0 to 1000"), qPrintable(tip));
    k1Spin->setValue(40);
    QTRY_COMPARE(w.worker()->currentParameters().K1, 40.0);
}

// Dragging mu below mu_k is refused; the message then names the value in force, which the box
// shows, and goes once the values change.
void TestGui::refusalDescribesTheValuesInForce() {
    MainWindow w(options("case2"));
    w.show();
    QTRY_VERIFY(w.framesHandled() > 0);
    auto* mu = w.findChild<QDoubleSpinBox*>("param-mu");
    mu->setValue(0.364);
    QTRY_COMPARE(w.worker()->currentParameters().mu, 0.364);
    w.findChild<QSlider*>("slider-mu")->setValue(0);  // mu = 0 < mu_k = 0.3: not physical
    QCOMPARE(mu->value(), 0.364);
    QLabel* message = nullptr;
    for (auto* l : w.findChild<QWidget*>("group-friction")->findChildren<QLabel*>())
        if (l->isVisible() && l->text().contains("not physical")) message = l;
    QVERIFY(message != nullptr);
    // In the box's own digits: what the message says is kept is what the box shows.
    QCOMPARE(mu->cleanText(), QString("0.364"));
    QVERIFY2(message->text().contains("mu stays 0.364.") && message->text().contains("mu = 0.000 was not applied"),
             qPrintable(message->text()));
    // Any later change of the values (here in another group) makes the refusal history: it goes.
    w.findChild<QDoubleSpinBox*>("param-K1")->setValue(2.0);
    QTRY_COMPARE(w.worker()->currentParameters().K1, 2.0);
    QVERIFY(!message->isVisible());
    // So does a change that comes from the simulation (an undo).
    w.findChild<QSlider*>("slider-mu")->setValue(0);
    QVERIFY(message->isVisible());
    w.undoStack()->undo();
    QTRY_COMPARE(w.worker()->currentParameters().K1, 1.0);
    QTRY_VERIFY(!message->isVisible());
}

// Case 1's energy is constant to about 1e-10 J after the impulse: its axis must still label
// every tick with a different number, each the value at its tick (the window 4-14 s).
void TestGui::tickLabelsAreDistinct() {
    const std::vector<Sample> samples = case1Samples(14);
    PlotPanel panel(nullptr, samples.size());
    panel.resize(1400, 1600);
    panel.show();
    panel.append(samples, presetParameters(*findPreset("case1")));
    panel.refresh(samples.back().t);
    for (std::size_t k = 0; k < PlotPanel::timePlotSpecs().size(); ++k) {
        QCPAxis* axis = panel.plots()[k]->yAxis;
        const QVector<QString> labels = axis->tickVectorLabels();
        const QVector<double> ticks = axis->tickVector();
        QVERIFY(labels.size() >= 3);
        for (int i = 0; i < labels.size(); ++i) {
            if (i > 0) QVERIFY2(labels[i] != labels[i - 1], qPrintable(PlotPanel::timePlotSpecs()[k].title + (": " + labels[i])));
            // Each label reads back as its tick's value, to a tenth of the tick step.
            const double step = ticks.size() > 1 ? ticks[1] - ticks[0] : 1;
            QVERIFY(std::abs(QLocale().toDouble(labels[i]) - ticks[i]) < 0.1 * step);
        }
    }
}

// Frame after frame, every time plot shows the same range, at any speed (here: a frame every
// 0.13 s of simulated time, as at 8x).
// A reset clears the plots in the middle of a drawing cycle: every time plot then shows one
// range, the start of the new run's window (the monkey test found two held back on the old one).
void TestGui::clearedTimePlotsShareOneRange() {
    const std::vector<Sample> samples = case1Samples(12);
    PlotPanel panel(nullptr, samples.size());
    panel.resize(1000, 1200);
    panel.show();
    panel.append(samples, presetParameters(*findPreset("case1")));
    panel.refresh(12, 1);  // the first slot of a cycle: two plots drawn for t = 12 s, held back
    panel.clear();
    panel.refresh(0, 1);   // a frame with no sample yet
    for (std::size_t k = 0; k < PlotPanel::timePlotSpecs().size(); ++k) {
        QVERIFY(panel.plots()[k]->updatesEnabled());
        const auto [lower, upper] = panel.shownTimeRange(k);
        QVERIFY2(lower == 0 && upper == panel.windowSeconds(),
                 qPrintable(QString("plot %1 shows %2-%3 s").arg(k + 1).arg(lower).arg(upper)));
    }
}

void TestGui::timePlotsShareOneRange() {
    const std::vector<Sample> samples = case1Samples(14);
    PlotPanel panel(nullptr, samples.size());
    panel.resize(1000, 1200);
    panel.show();
    const Parameters p = presetParameters(*findPreset("case1"));
    std::size_t next = 0;
    for (double now = 0.13; now < 14; now += 0.13) {
        std::vector<Sample> batch;
        while (next < samples.size() && samples[next].t <= now) batch.push_back(samples[next++]);
        panel.append(batch, p);
        panel.refresh(now, 1);  // as the window does each frame
        // What is on the screen: every plot that shows its latest drawing (one held back keeps
        // its last picture, drawn for the same range as these) ends at one time, at most five
        // frames behind.
        const double shown = panel.shownUntil();
        int onScreen = 0;
        for (std::size_t k = 0; k < PlotPanel::timePlotSpecs().size(); ++k) {
            QCustomPlot* plot = panel.plots()[k];
            if (!plot->updatesEnabled()) continue;
            ++onScreen;
            if (shown == 0) continue;  // the first cycle is still being drawn
            const QCPRange range = plot->xAxis->range();
            QVERIFY2(range.upper == std::max(shown, 0.05 * panel.windowSeconds() + std::max(0.0, shown - panel.windowSeconds())) &&
                         range.lower == std::max(0.0, shown - panel.windowSeconds()),
                     qPrintable(QString("t = %1: plot %2 shows %3-%4 s, the others end at %5 s")
                                    .arg(now).arg(k + 1).arg(range.lower).arg(range.upper).arg(shown)));
        }
        QVERIFY(onScreen >= 2);
        if (now > 1) QVERIFY(now - shown <= 5 * 0.13 + 1e-9);  // a cycle of 4 frames, then 2 to draw less 1
    }
    // Frozen mid-cycle, every plot is on the screen for the user to drag and zoom.
    for (int i = 0; i < 4 && panel.plots()[0]->updatesEnabled(); ++i) panel.refresh(14, 1);
    QVERIFY(!panel.plots()[0]->updatesEnabled());
    panel.findChild<QCheckBox*>()->setChecked(true);
    for (std::size_t k = 0; k < PlotPanel::timePlotSpecs().size(); ++k) QVERIFY(panel.plots()[k]->updatesEnabled());
}

// A legend never sits on the axes' rectangle, with a pinned reference too.
void TestGui::legendsStayOffTheData() {
    const std::vector<Sample> samples = case1Samples(4);
    PlotPanel panel(nullptr, samples.size());
    panel.resize(1000, 1200);
    panel.show();
    panel.append(samples, presetParameters(*findPreset("case1")));
    panel.refreshWhole(samples.back().t);
    for (const bool pinned : {false, true}) {
        if (pinned) panel.pinReference();
        int legends = 0;
        for (QCustomPlot* plot : panel.plots()) {
            plot->replot();
            if (!plot->legend->visible()) continue;
            ++legends;
            const QRect legend = plot->legend->outerRect(), data = plot->axisRect()->rect();
            QVERIFY2(!legend.intersects(data), qPrintable(QString("legend %1,%2 %3x%4 over the axes").arg(legend.x()).arg(legend.y()).arg(legend.width()).arg(legend.height())));
            QVERIFY(plot->rect().contains(legend));
        }
        QCOMPARE(legends, pinned ? 6 : 4);
    }
}

void TestGui::windowIsUsableFrom1024x700_data() {
    QTest::addColumn<QSize>("size");
    QTest::newRow("1024x700") << QSize(1024, 700);
    QTest::newRow("1920x1080") << QSize(1920, 1080);
    QTest::newRow("3840x2160") << QSize(3840, 2160);
}

// At every size: the window takes it, every plot lies whole inside the window's width, no text
// is cut (every title fits its plot, every label and button its width) and the controls need
// no sideways scrolling.
void TestGui::windowIsUsableFrom1024x700() {
    QFETCH(QSize, size);
    MainWindow w(options("case1"));
    w.resize(size);
    w.show();
    QTRY_VERIFY(w.framesHandled() > 2);
    w.pinReference();  // the widest legends: a pinned reference joins every time plot's
    QCOMPARE(w.size(), size);
    for (QCustomPlot* plot : w.plots()->plots()) {
        const QRect at(plot->mapTo(&w, QPoint(0, 0)), plot->size());
        QVERIFY2(at.left() >= 0 && at.right() < w.width(), qPrintable(QString("plot at x %1..%2").arg(at.left()).arg(at.right())));
        QVERIFY(plot->width() >= plot->minimumWidth());
        auto* title = qobject_cast<QCPTextElement*>(plot->plotLayout()->element(0, 0));
        QVERIFY(title != nullptr);
        QVERIFY2(QFontMetrics(title->font()).horizontalAdvance(title->text()) < plot->width(), qPrintable(title->text()));
        plot->replot();
        if (plot->legend->visible())
            QVERIFY2(plot->legend->minimumOuterSizeHint().width() <= plot->width(),
                     qPrintable(QString("legend of '%1' is cut: %2 of %3 px").arg(title->text()).arg(plot->legend->minimumOuterSizeHint().width()).arg(plot->width())));
    }
    for (QWidget* widget : w.findChildren<QWidget*>()) {
        if (!widget->isVisible()) continue;
        auto* label = qobject_cast<QLabel*>(widget);
        auto* button = qobject_cast<QAbstractButton*>(widget);
        if ((label && !label->wordWrap() && !label->text().isEmpty()) || (button && !button->text().isEmpty()))
            QVERIFY2(widget->width() >= widget->minimumSizeHint().width(),
                     qPrintable(QString("'%1' is cut: %2 of %3 px").arg(label ? label->text() : qobject_cast<QAbstractButton*>(widget)->text())
                                    .arg(widget->width()).arg(widget->minimumSizeHint().width())));
    }
    QScrollArea* controls = scrollAreaAround(w.parameterPanel());
    QCOMPARE(controls->horizontalScrollBar()->maximum(), 0);
}

void TestGui::buildsWithFallbackView() {
    MainWindow w(options("case1"));
    w.show();
    QVERIFY(!w.scene()->rendersPixels());  // no GL context offscreen: never a Qt3D window here
    auto* label = qobject_cast<QLabel*>(w.scene()->widget());
    QVERIFY(label != nullptr);
    QVERIFY(label->text().contains("No 3D view"));
    QTRY_VERIFY(w.framesHandled() > 0);
    QCOMPARE(w.lastSnapshot().presetName, std::string("case1"));
}

void TestGui::sliderChangesTheRunningSimulation() {
    MainWindow w(options("case2"));
    w.show();
    w.play();
    auto* slider = w.findChild<QSlider*>("slider-K1");
    QVERIFY(slider != nullptr);
    slider->setValue(600);  // the K1 slider spans [0, 5]: 600/1000 -> 3.0
    QTRY_COMPARE(w.worker()->currentParameters().K1, 3.0);
    auto* spin = w.findChild<QDoubleSpinBox*>("param-K1");
    QCOMPARE(spin->value(), 3.0);
    spin->setValue(0.25);
    QTRY_COMPARE(w.worker()->currentParameters().K1, 0.25);
    // The change is a logged boundary at a simulated time, with the old and new value.
    bool logged = false;
    for (const auto& e : w.worker()->eventLog())
        logged = logged || (e.kind == EventKind::ParameterChange && e.detail == "K1: 3 -> 0.25");
    QVERIFY(logged);
    // A vector component: R2 y.
    w.findChild<QDoubleSpinBox*>("param-R2-y")->setValue(-0.004);
    QTRY_COMPARE(w.worker()->currentParameters().R2.y(), -0.004);
}

void TestGui::invalidValueIsRefusedAtTheWidget() {
    MainWindow w(options("case2"));
    w.show();
    QTRY_VERIFY(w.framesHandled() > 0);
    auto* muK = w.findChild<QDoubleSpinBox*>("param-mu_k");
    muK->setValue(0.9);  // above mu = 0.8: not physical
    QCOMPARE(muK->value(), 0.3);  // back to the value in force
    auto* group = w.findChild<QWidget*>("group-friction");
    bool shown = false;
    for (auto* l : group->findChildren<QLabel*>())
        shown = shown || (l->isVisible() && l->text().contains("mu_k = 0.9") && l->text().contains("may not exceed"));
    QVERIFY(shown);
    QTest::qWait(100);
    QCOMPARE(w.worker()->currentParameters().mu_k, 0.3);  // never passed on
}

void TestGui::playPauseStepReset() {
    MainWindow w(options("case1"));
    w.show();
    QTRY_VERIFY(w.framesHandled() > 0);
    QCOMPARE(w.lastSnapshot().t, 0.0);
    w.findChild<QPushButton*>("play")->click();
    QTRY_VERIFY(w.lastSnapshot().t > 0.1);
    w.findChild<QPushButton*>("play")->click();  // pause
    QTRY_VERIFY(!w.lastSnapshot().running);
    QTest::qWait(100);
    const double paused = w.lastSnapshot().t;
    QTest::qWait(200);
    QCOMPARE(w.lastSnapshot().t, paused);
    w.findChild<QPushButton*>("step")->click();
    QTRY_COMPARE(w.lastSnapshot().t, paused + 0.01);
    const int generation = w.lastSnapshot().generation;
    w.findChild<QPushButton*>("reset")->click();
    QTRY_VERIFY(w.lastSnapshot().generation != generation);
    QCOMPARE(w.lastSnapshot().t, 0.0);
    QCOMPARE(w.worker()->currentTime(), 0.0);
}

void TestGui::presetSwitchResets() {
    MainWindow w(options("case2"));
    w.show();
    w.setSpeedIndex(9);
    w.play();
    QTRY_VERIFY(w.lastSnapshot().t > 1.0);
    w.pause();
    QTRY_VERIFY(!w.lastSnapshot().running);
    w.selectPreset("case3");
    QTRY_COMPARE(w.lastSnapshot().presetName, std::string("case3"));
    QCOMPARE(w.lastSnapshot().t, 0.0);  // started again from the preset's initial state
    QCOMPARE(w.worker()->currentParameters().R2, Vec3(0.004, -0.006, -0.007));
    QCOMPARE(w.findChild<QComboBox*>("preset")->currentData().toString(), QString("case3"));
}

void TestGui::plotsReceiveData() {
    MainWindow w(options("case1"));
    w.show();
    w.setSpeedIndex(9);
    w.play();
    QTRY_VERIFY(w.lastSnapshot().t > 2.0);
    QVERIFY(w.plots()->historySize() > 150);
    QTest::qWait(100);
    QCustomPlot* nutation = w.plots()->plots()[1];
    QVERIFY(nutation->graph(0)->dataCount() > 50);
    // What is plotted is the physics: w20x oscillates with the nutation (amplitude ~3 rad/s).
    double lo = INFINITY, hi = -INFINITY;
    for (auto it = nutation->graph(0)->data()->begin(); it != nutation->graph(0)->data()->end(); ++it)
        lo = std::min(lo, it->value), hi = std::max(hi, it->value);
    QVERIFY(hi - lo > 1.0);
}

void TestGui::aStallNeverLetsTheRunRaceAhead() {
    // Paced at 1x, simulated time follows the wall clock and never runs ahead of it. After a
    // stall, as a build loading the machine makes one, the run goes on from where it was: with
    // the simulation's thread held 0.4 s, no frame jumps by more than the re-anchoring lag
    // (kResyncSeconds) and a frame; with the window's thread held 0.5 s (no frame taken), the
    // next frame is at most that lag ahead of the last one shown (it was 0.5 s before).
    SimulationThread thread(presetParameters(*findPreset("case2")), "case2", SimulationSettings{});
    SimulationWorker* worker = thread.worker();
    thread.post([worker] { worker->play(); });
    QTRY_VERIFY(worker->isRunning());
    const double lag = SimulationWorker::kResyncSeconds, frame = 2 * SimulationWorker::kFrameSeconds;
    Snapshot s;
    double shown = 0, largestJump = 0;
    const auto showFor = [&](int ms) {  // the window's part: a frame every 10 ms
        QElapsedTimer clock;
        clock.start();
        while (clock.elapsed() < ms) {
            if (worker->takeSnapshot(s)) {
                largestJump = std::max(largestJump, s.t - shown);
                shown = s.t;
            }
            QThread::msleep(10);
        }
    };
    QElapsedTimer wall;
    wall.start();
    showFor(300);
    const double start = shown, startWall = wall.nsecsElapsed() * 1e-9;
    thread.post([] { QThread::msleep(400); });
    showFor(800);
    qInfo("simulation thread held: largest jump %.3f s, %.3f s simulated in %.3f s", largestJump, shown - start,
          wall.nsecsElapsed() * 1e-9 - startWall);
    QVERIFY2(largestJump <= lag + frame, qPrintable(QString("a frame jumped %1 s").arg(largestJump)));
    QVERIFY(shown - start <= wall.nsecsElapsed() * 1e-9 - startWall + 1e-3);
    const double before = shown;
    QThread::msleep(500);  // the window's thread held
    QVERIFY(QTest::qWaitFor([&] { return worker->takeSnapshot(s); }, 5000));
    qInfo("window held 0.5 s: the next frame %.3f s ahead", s.t - before);
    QVERIFY2(s.t - before <= lag + frame, qPrintable(QString("%1 s ahead after the window was held").arg(s.t - before)));
    const double resumed = shown = s.t;
    showFor(400);
    QVERIFY2(shown - resumed >= 0.2, "and it goes on");
    thread.post([worker] { worker->pause(); });
}

void TestGui::closingWhileRunningStopsTheThread() {
    auto* w = new MainWindow(options("case3"));
    w->show();
    w->setSpeedIndex(9);
    w->play();
    QTRY_VERIFY(w->lastSnapshot().t > 0.5);
    QPointer<SimulationWorker> worker = w->worker();
    QElapsedTimer clock;
    clock.start();
    w->close();
    delete w;
    QVERIFY(clock.elapsed() < 2000);
    QTRY_VERIFY(worker.isNull());  // deleted with its finished thread
}

void TestGui::thousandsOfChangesWhileRunning() {
    // Parameter changes from the GUI thread race with the paced simulation thread; the last one
    // must win and nothing may tear (this test is also run under ThreadSanitizer).
    MainWindow w(options("case2"));
    w.show();
    w.setSpeedIndex(9);
    w.play();
    Parameters p = w.worker()->currentParameters();
    for (int i = 0; i < 3000; ++i) {
        p.K1 = 0.5 + (i % 100) * 0.01;
        p.mu_i = 0.1 + (i % 7) * 0.01;
        const Parameters q = p;
        w.simulation()->post([worker = w.worker(), q] { worker->setParameters(q); });
        if (i % 50 == 0) {
            QCoreApplication::processEvents();
            QVERIFY(w.worker()->currentParameters().K1 >= 0.5);
        }
    }
    // The loop's values repeat; the last change carries values it never used, so that seeing
    // them means every earlier change has been taken, in order.
    p.K1 = 2.0;
    p.mu_i = 0.5;
    w.simulation()->post([worker = w.worker(), q = p] { worker->setParameters(q); });
    QTRY_VERIFY_WITH_TIMEOUT(w.worker()->currentParameters().K1 == 2.0, 60000);
    QCOMPARE(w.worker()->currentParameters().mu_i, 0.5);
    QTest::qWait(200);
    QCOMPARE(w.worker()->currentParameters().K1, 2.0);
    QVERIFY(w.lastSnapshot().status == RunStatus::Running);
}

void TestGui::manualDriveFollowsTheKeys() {
    MainWindow w(options("free"));
    w.show();
    QVERIFY(chooseManualDrive(w));
    // Up rolls the sphere along +x: the desired shell rate is +y (MODEL.md section 5).
    QTest::keyPress(&w, Qt::Key_Up);
    QTRY_COMPARE(w.worker()->currentParameters().w_d, Vec3(0, 1.5, 0));
    QTest::keyPress(&w, Qt::Key_A);  // and left, along +y: a negative x rate, the diagonal at the same rate
    const double half = 1.5 / std::sqrt(2.0);
    QTRY_VERIFY((w.worker()->currentParameters().w_d - Vec3(-half, half, 0)).norm() < 1e-12);
    QTest::keyRelease(&w, Qt::Key_Up);
    QTest::keyRelease(&w, Qt::Key_A);
    QTRY_COMPARE(w.worker()->currentParameters().w_d, Vec3(0, 0, 0));
    QVERIFY(w.worker()->currentParameters().controller == ControllerKind::Feedback);
}

void TestGui::liftOffPausesAndSaysSo() {
    WindowOptions o = options("case1");
    for (const char* a : {"theta_dot0=0", "R2=0,0,0.1", "impulse=20,0,0", "impulse_t=1"}) applyAssignment(o.parameters, a);
    MainWindow w(o);
    w.show();
    w.play();
    QTRY_VERIFY(w.lastSnapshot().status == RunStatus::LiftOff);
    QTRY_VERIFY(!w.lastSnapshot().running);
    auto* banner = w.findChild<QLabel*>("banner");
    QTRY_VERIFY(banner->isVisible());
    QVERIFY2(banner->text().contains("lift-off at t = 0.0166"), qPrintable(banner->text()));
    QVERIFY(!w.findChild<QPushButton*>("play")->isEnabled());
    QVERIFY(w.plots()->historySize() >= 2);  // the data so far is kept
}

void TestGui::undoAndRedoParameterChanges() {
    MainWindow w(options("case2"));
    w.show();
    QTRY_VERIFY(w.framesHandled() > 2);
    auto* spin = w.findChild<QDoubleSpinBox*>("param-K1");
    spin->setValue(2.0);
    QTRY_COMPARE(w.worker()->currentParameters().K1, 2.0);
    spin->setValue(2.2);  // soon after: the same step, as a slider drag would be
    QTRY_COMPARE(w.worker()->currentParameters().K1, 2.2);
    QTest::qWait(1700);
    spin->setValue(3.0);  // later: a step of its own
    QTRY_COMPARE(w.worker()->currentParameters().K1, 3.0);
    w.findChild<QDoubleSpinBox*>("param-mu_i")->setValue(0.5);
    QTRY_COMPARE(w.worker()->currentParameters().mu_i, 0.5);
    QCOMPARE(w.undoStack()->count(), 3);
    w.undoStack()->undo();
    QTRY_COMPARE(w.worker()->currentParameters().mu_i, 0.2);
    QCOMPARE(w.worker()->currentParameters().K1, 3.0);
    w.undoStack()->undo();
    QTRY_COMPARE(w.worker()->currentParameters().K1, 2.2);
    w.undoStack()->undo();
    QTRY_COMPARE(w.worker()->currentParameters().K1, 1.0);
    QTRY_COMPARE(spin->value(), 1.0);  // the widget follows the simulation
    w.undoStack()->redo();
    QTRY_COMPARE(w.worker()->currentParameters().K1, 2.2);
    // Ctrl+Z and Ctrl+Shift+Z reach the same stack.
    bool undoKey = false, redoKey = false;
    for (QAction* a : w.findChildren<QAction*>()) {
        undoKey = undoKey || a->shortcut() == QKeySequence(Qt::CTRL | Qt::Key_Z);
        redoKey = redoKey || a->shortcuts().contains(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z));
    }
    QVERIFY(undoKey && redoKey);
}

void TestGui::plotsExportAsPngAndSvg() {
    MainWindow w(options("case1"));
    w.resize(1400, 900);
    w.show();
    w.play();
    QTRY_VERIFY(w.plots()->historySize() > 100);
    QTemporaryDir dir;
    for (std::size_t i : {std::size_t(1), std::size_t(6)}) {
        const QString png = dir.filePath(QString("plot%1.png").arg(i)), svg = dir.filePath(QString("plot%1.svg").arg(i));
        QVERIFY(w.plots()->exportPlot(i, png, false));
        QVERIFY(w.plots()->exportPlot(i, svg, true));
        const QImage image(png);
        QVERIFY(image.width() >= 400 && image.height() >= 300);
        QFile f(svg);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QByteArray text = f.readAll();
        QVERIFY(text.contains("<svg") && text.size() > 5000);
    }
    QVERIFY(!w.plots()->exportPlot(1, "/proc/no-such-folder/plot.png", false));
}

void TestGui::refusedExportKeepsTheData() {
    MainWindow w(options("case2"));
    w.show();
    w.play();
    QTRY_VERIFY(w.exportRows().size() > 50);
    w.pause();
    QTRY_VERIFY(!w.lastSnapshot().running);
    const std::size_t rows = w.exportRows().size();
    QString error;
    QVERIFY(!w.exportData("/proc/no-such-folder/run.csv", true, &error));
    QVERIFY2(error.contains("/proc/no-such-folder/run.csv"), qPrintable(error));
    QCOMPARE(w.exportRows().size(), rows);  // nothing lost: try again elsewhere
    QTemporaryDir dir;
    QVERIFY2(w.exportData(dir.filePath("run.csv"), true, &error), qPrintable(error));
    QFile csv(dir.filePath("run.csv"));
    QVERIFY(csv.open(QIODevice::ReadOnly));
    QCOMPARE(static_cast<std::size_t>(csv.readAll().count('\n')), rows + 1);
    // The sidecar: the session, replayable, with the units of the columns.
    const Session s = sessionFromJson(readFile(dir.filePath("run.session.json")));
    QCOMPARE(s.presetName, std::string("case2"));
    QVERIFY(readFile(dir.filePath("run.session.json")).contains("\"unit\": \"rad/s\""));
}

void TestGui::parameterSetSavesAndLoads() {
    MainWindow w(options("case2"));
    w.show();
    QTRY_VERIFY(w.framesHandled() > 2);
    w.findChild<QDoubleSpinBox*>("param-K2")->setValue(2.75);
    QTRY_COMPARE(w.worker()->currentParameters().K2, 2.75);
    QTemporaryDir dir;
    QString error;
    QVERIFY2(w.saveParameterSet(dir.filePath("lab3.json"), &error), qPrintable(error));
    const Preset set = parameterSetFromJson(readFile(dir.filePath("lab3.json")));
    QCOMPARE(set.name, std::string("lab3"));
    QCOMPARE(presetParameters(set).K2, 2.75);
    MainWindow other(options("case1"));
    other.show();
    QTRY_VERIFY(other.framesHandled() > 2);
    QVERIFY2(other.loadParameterSet(dir.filePath("lab3.json"), &error), qPrintable(error));
    QTRY_COMPARE(other.worker()->currentParameters().K2, 2.75);
    QTRY_COMPARE(other.lastSnapshot().presetName, std::string("lab3"));
    QVERIFY(other.worker()->currentParameters().controller == ControllerKind::Feedback);
    // A broken set is refused, and the run stays.
    QFile broken(dir.filePath("broken.json"));
    QVERIFY(broken.open(QIODevice::WriteOnly));
    broken.write("{\"format\": \"gyrosphere-parameter-set\", \"version\": 1, \"name\": \"x\", \"parameters\": {\"mu\": \"lots\"}}");
    broken.close();
    QVERIFY(!other.loadParameterSet(dir.filePath("broken.json"), &error));
    QVERIFY2(error.contains("parameters.mu: expected a number"), qPrintable(error));
    QCOMPARE(other.lastSnapshot().presetName, std::string("lab3"));
}

void TestGui::endlessFilesAreRefusedAtOnce() {
    // Once the window aborted with bad_alloc on /dev/zero: the same reader as the command line.
    MainWindow w(options("case2"));
    w.show();
    QTRY_VERIFY(w.framesHandled() > 2);
    QElapsedTimer clock;
    clock.start();
    QString error;
    QVERIFY(!w.openSession("/dev/zero", &error));
    QVERIFY2(error.contains("cannot read '/dev/zero': it is a character device, not a regular file"), qPrintable(error));
    QVERIFY(!w.loadParameterSet("/dev/urandom", &error));
    QVERIFY2(error.contains("cannot read '/dev/urandom': it is a character device"), qPrintable(error));
    QVERIFY(clock.elapsed() < 2000);
    QCOMPARE(w.lastSnapshot().presetName, std::string("case2"));
    // A picture onto a device is refused, naming it; the device is not replaced.
    WriteError e;
    QVERIFY(!w.saveWindowPicture("/dev/full", &e));
    QVERIFY2(QString::fromStdString(e.message).contains("cannot write '/dev/full': it is a character device"), e.message.c_str());
}

void TestGui::settingsRememberTheLastParameters() {
    // A settings store of this test's own, not the user's.
    QCoreApplication::setOrganizationName("gyrosphere-test");
    QCoreApplication::setApplicationName(QString("settings-%1").arg(QCoreApplication::applicationPid()));
    QSettings().clear();
    WindowOptions none;
    QVERIFY(!MainWindow::restoreLastUsed(none, nullptr));  // nothing saved yet
    {
        WindowOptions o = options("case3");
        o.useSettings = true;
        MainWindow w(o);
        w.show();
        QTRY_VERIFY(w.framesHandled() > 2);
        w.findChild<QDoubleSpinBox*>("param-K1")->setValue(1.75);
        QTRY_COMPARE(w.lastSnapshot().resetParameters.K1, 1.75);
        w.close();
    }
    WindowOptions restored;
    QString note;
    QVERIFY(MainWindow::restoreLastUsed(restored, &note));
    QCOMPARE(restored.parameters.K1, 1.75);
    QCOMPARE(restored.parameters.R2, presetParameters(*findPreset("case3")).R2);
    QCOMPARE(restored.presetName, std::string("case3"));
    QVERIFY(QSettings().contains("window/geometry"));
    // A damaged entry is not used, and says why.
    QSettings().setValue("last/parameters", "{\"format\": \"gyrosphere-parameter-set\", \"version\": 1}");
    WindowOptions damaged;
    QVERIFY(!MainWindow::restoreLastUsed(damaged, &note));
    QVERIFY2(note.contains("name: missing"), qPrintable(note));
    QCOMPARE(damaged.parameters.K1, Parameters::defaults().K1);
    QSettings().clear();
    QFile::remove(QSettings().fileName());
}

void TestGui::wholeRunBeyondMemoryIsReplayedForExport() {
    WindowOptions o = options("case2");
    o.exportRows = 150;  // 1.5 s of samples in memory
    MainWindow w(o);
    w.show();
    w.setSpeedIndex(9);
    w.simulation()->post([wk = w.worker()] { wk->runUntil(4.0); });
    QTRY_VERIFY_WITH_TIMEOUT(w.lastSnapshot().t >= 4.0 - 1e-9 && !w.lastSnapshot().running, 30000);
    QTest::qWait(100);
    QCOMPARE(w.exportRows().size(), std::size_t(150));
    QVERIFY(w.exportRows().front()[0] > 2.0);
    QTemporaryDir dir;
    QString error;
    QVERIFY2(w.exportData(dir.filePath("all.csv"), true, &error), qPrintable(error));
    QFile f(dir.filePath("all.csv"));
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QList<QByteArray> lines = f.readAll().trimmed().split('\n');
    QCOMPARE(lines.size(), 1 + 401);  // the header, then t = 0, 0.01, ..., 4
    QVERIFY(lines[1].startsWith("0,"));
    // The replayed rows are the window's own: the last 150 equal what it kept, as written text.
    for (std::size_t i = 0; i < 150; ++i) {
        std::ostringstream kept;
        writeCsvRow(kept, w.exportRows()[i]);
        QCOMPARE(lines[static_cast<int>(401 - 150 + 1 + i)] + "\n", QByteArray::fromStdString(kept.str()));
    }
}

void TestGui::integratorRefusalSaysWhatTheCommandLineSays() {
    // Typed into the integrator panel, a value is held to the run-settings table: the refusal is
    // word for word what --rtol, --atol and --dt print (test_cli checks those against the same
    // function), and the run keeps the settings it had.
    MainWindow w(options("case1"));
    w.show();
    QTRY_VERIFY(w.framesHandled() > 0);
    const IntegratorSettings inUse = w.lastSnapshot().integrator;
    for (auto* box : w.findChildren<QGroupBox*>())
        if (box->title().startsWith("Integrator")) box->setChecked(true);  // the panel opens as a user opens it
    QVERIFY(w.findChild<QComboBox*>("dt")->isVisible());
    const std::pair<const char*, const char*> refused[] = {{"dt", "5"}, {"rtol", "1e300"}, {"atol", "2"}, {"dt", "0x10"}};
    for (const auto& [setting, text] : refused) {
        auto* combo = w.findChild<QComboBox*>(setting);
        QVERIFY(combo != nullptr && combo->isEditable());
        const int items = combo->count();
        combo->lineEdit()->setText(text);
        QTest::keyClick(combo->lineEdit(), Qt::Key_Return);
        std::string expected;
        try {
            parseRunSetting(*findRunSetting(setting), text);
        } catch (const InputError& e) {
            expected = e.what();
        }
        QVERIFY2(expected.find(setting) == 0, expected.c_str());
        QCOMPARE(w.statusBar()->currentMessage(), "Integrator not changed: " + QString::fromStdString(expected));
        QCOMPARE(combo->count(), items);  // the refused text is not kept as a choice
    }
    QCOMPARE(w.findChild<QComboBox*>("dt")->currentData().toDouble(), inUse.dt);
    QCOMPARE(w.findChild<QComboBox*>("rtol")->currentData().toDouble(), inUse.rtol);
    // An allowed value typed the same way reaches the simulation.
    auto* dt = w.findChild<QComboBox*>("dt");
    dt->lineEdit()->setText("0.0025");
    QTest::keyClick(dt->lineEdit(), Qt::Key_Return);
    QTRY_COMPARE(w.lastSnapshot().integrator.dt, 0.0025);
    QCOMPARE(w.lastSnapshot().integrator.rtol, inUse.rtol);
}

void TestGui::heldDriveKeyIsOneChange() {
    // X autorepeat, without a window manager, sends a release and a press about 30 times a
    // second while a key is held, none marked as autorepeat: the held key is still one change
    // at the press and one at the release in the run's timeline.
    MainWindow w(options("free"));
    w.show();
    QVERIFY(chooseManualDrive(w));
    w.play();
    QTest::keyPress(&w, Qt::Key_Up);
    for (int i = 0; i < 20; ++i) {
        QTest::qWait(33);
        QTest::keyRelease(&w, Qt::Key_Up);
        QTest::keyPress(&w, Qt::Key_Up);
        QCOMPARE(w.worker()->currentParameters().w_d.y(), 1.5);
    }
    QTest::keyRelease(&w, Qt::Key_Up);
    QTRY_COMPARE(w.worker()->currentParameters().w_d.y(), 0.0);
    int drives = 0;
    for (const auto& c : w.worker()->sessionRecord().timeline) drives += c.kind == ChangeKind::ManualDrive;
    QCOMPARE(drives, 2);
}

void TestGui::kickIsNotPartOfTheReset() {
    // Case 1: a kick at t > 0 is an event of that run; Reset starts the preset again, with
    // its own impulse at t = 0 (0.098 m/s along -x right after it, MODEL.md section 7).
    MainWindow w(options("case1"));
    w.show();
    w.play();
    QTRY_VERIFY(w.lastSnapshot().t > 0.5);
    w.findChild<QPushButton*>("kick")->click();
    QTRY_VERIFY(w.worker()->currentParameters().impulse_start > 0.5);
    const int generation = w.lastSnapshot().generation;
    w.findChild<QPushButton*>("reset")->click();
    QTRY_VERIFY(w.lastSnapshot().generation != generation);
    QCOMPARE(w.worker()->currentParameters().impulse_start, 0.0);
    QCOMPARE(w.lastSnapshot().resetParameters.impulse_start, 0.0);
    w.play();
    QTRY_VERIFY(w.lastSnapshot().t > 0.2);
    QVERIFY2(w.lastSnapshot().sample.x[idx::v] < -0.09, qPrintable(QString::number(w.lastSnapshot().sample.x[idx::v])));
    // A slider edit is the user's set: it stays after a reset.
    w.findChild<QDoubleSpinBox*>("param-mu_i")->setValue(0.5);
    QTRY_COMPARE(w.worker()->currentParameters().mu_i, 0.5);
    const int again = w.lastSnapshot().generation;
    w.findChild<QPushButton*>("reset")->click();
    QTRY_VERIFY(w.lastSnapshot().generation != again);
    QCOMPARE(w.worker()->currentParameters().mu_i, 0.5);
    QCOMPARE(w.worker()->currentParameters().impulse_start, 0.0);
}

void TestGui::resetKeepsTheUndoHistory() {
    MainWindow w(options("case2"));
    w.show();
    QTRY_VERIFY(w.framesHandled() > 2);
    auto* spin = w.findChild<QDoubleSpinBox*>("param-K1");
    spin->setValue(2.0);
    QTRY_COMPARE(w.worker()->currentParameters().K1, 2.0);
    QCOMPARE(w.undoStack()->count(), 1);
    const int generation = w.lastSnapshot().generation;
    w.findChild<QPushButton*>("reset")->click();
    QTRY_VERIFY(w.lastSnapshot().generation != generation);
    QTest::qWait(100);
    QCOMPARE(w.undoStack()->count(), 1);
    QVERIFY(w.undoStack()->canUndo());
    w.undoStack()->undo();
    QTRY_COMPARE(w.worker()->currentParameters().K1, 1.0);
    w.undoStack()->redo();
    QTRY_COMPARE(w.worker()->currentParameters().K1, 2.0);
    // Another preset is another run: its history starts empty.
    w.selectPreset("case1");
    QTRY_COMPARE(w.lastSnapshot().presetName, std::string("case1"));
    QTRY_COMPARE(w.undoStack()->count(), 0);
}

void TestGui::openedSessionClearsThePlots() {
    MainWindow w(options("case2"));
    w.show();
    w.setSpeedIndex(9);
    w.play();
    QTRY_VERIFY(w.lastSnapshot().t > 1.0);
    QTemporaryDir dir;
    Session s;
    s.presetName = "case1";
    s.start = presetParameters(*findPreset("case1"));
    s.duration = 2.0;
    const QString path = dir.filePath("s.json");
    QString error;
    QVERIFY(writeFileAtomically(path, sessionToJson(s, "test"), &error));
    const int generation = w.lastSnapshot().generation;
    QVERIFY2(w.openSession(path, &error), qPrintable(error));
    QTRY_VERIFY(w.lastSnapshot().generation != generation);
    QTest::qWait(200);
    QCOMPARE(w.lastSnapshot().t, 0.0);
    QVERIFY(!w.lastSnapshot().running);
    // Opened paused: no curve of the previous run is left on any plot.
    const auto plots = w.plots()->findChildren<QCustomPlot*>();
    QVERIFY(plots.size() >= 8);
    for (QCustomPlot* plot : plots) {
        for (int g = 0; g < plot->graphCount(); ++g) QCOMPARE(plot->graph(g)->dataCount(), 0);
        for (int i = 0; i < plot->plottableCount(); ++i)
            if (auto* curve = qobject_cast<QCPCurve*>(plot->plottable(i))) QCOMPARE(curve->dataCount(), 0);
    }
}

void TestGui::runPausesAtItsEnd() {
    // Case 1 runs 10 s: the run pauses there and says so; play() goes on; Reset pauses there again.
    MainWindow w(options("case1"));
    w.show();
    w.setSpeedIndex(0);
    auto labels = w.findChildren<QLabel*>();
    const auto status = [&] {
        QString all;
        for (QLabel* l : labels) all += l->text() + "\n";
        return all;
    };
    QTRY_VERIFY2(status().contains("paused (speed 1/16x)"), qPrintable(status()));
    w.setSpeedIndex(9);
    w.play();
    QTRY_VERIFY_WITH_TIMEOUT(!w.lastSnapshot().running && w.lastSnapshot().t > 0, 30000);
    QCOMPARE(w.lastSnapshot().t, 10.0);
    QTRY_VERIFY2(status().contains("end of Case 1 (10 s): Continue Past the End (Ctrl+Space) goes on"), qPrintable(status()));
    w.play();
    QTRY_VERIFY(w.lastSnapshot().t > 10.5);
    QVERIFY(w.lastSnapshot().running);
    // Paused first: a reset while running runs on, and as fast as possible the new run can reach
    // its end before a second Play arrives, which would then (rightly) play on past it.
    w.pause();
    QTRY_VERIFY(!w.lastSnapshot().running);
    const int generation = w.lastSnapshot().generation;
    w.findChild<QPushButton*>("reset")->click();
    QTRY_VERIFY(w.lastSnapshot().generation != generation);
    QVERIFY(!w.lastSnapshot().running);
    QCOMPARE(w.lastSnapshot().t, 0.0);
    w.play();
    const auto state = [&] {
        const auto& s = w.lastSnapshot();
        return QString("t = %1 s, running %2, generation %3").arg(s.t).arg(s.running).arg(s.generation);
    };
    QTRY_VERIFY2_WITH_TIMEOUT(!w.lastSnapshot().running && w.lastSnapshot().t > 0, qPrintable(state()), 30000);
    QCOMPARE(w.lastSnapshot().t, 10.0);
}

void TestGui::spaceStaysAtTheEnd() {
    // At the run's end, Space (the Play / pause action, pressed to pause just as the end came)
    // leaves the run there; Continue Past the End goes on, the Play button reading Continue; a Reset
    // then lands paused at the start, and an edit lands at t = 0.
    MainWindow w(options("case1"));
    w.show();
    w.setSpeedIndex(9);
    w.play();
    QTRY_VERIFY_WITH_TIMEOUT(!w.lastSnapshot().running && w.lastSnapshot().t > 0, 30000);
    QCOMPARE(w.lastSnapshot().t, 10.0);
    auto* play = w.findChild<QPushButton*>("play");
    QTRY_COMPARE(play->text(), QString("Continue"));
    QVERIFY2(play->toolTip().contains("Continue Past the End"), qPrintable(play->toolTip()));
    // Its longer words fit the panel as it was laid out: no horizontal scroll bar comes with them.
    auto* scroll = w.findChild<QDockWidget*>("controls")->findChild<QScrollArea*>();
    QTest::qWait(100);
    QVERIFY2(scroll->widget()->minimumSizeHint().width() <= scroll->viewport()->width(),
             qPrintable(QString("the panel's rows need %1 px, %2 shown").arg(scroll->widget()->minimumSizeHint().width()).arg(scroll->viewport()->width())));
    QVERIFY(!scroll->horizontalScrollBar()->isVisible());
    w.action("play-pause")->trigger();
    w.simulation()->post([wk = w.worker()] { wk->togglePlay(); });  // as a Space that arrives late
    QTest::qWait(400);
    QVERIFY(!w.lastSnapshot().running);
    QCOMPARE(w.lastSnapshot().t, 10.0);
    play->click();  // Continue Past the End
    QTRY_VERIFY(w.lastSnapshot().t > 10.5);
    QVERIFY(w.lastSnapshot().running);
    const int generation = w.lastSnapshot().generation;
    w.findChild<QPushButton*>("reset")->click();
    QTRY_VERIFY(w.lastSnapshot().generation != generation);
    QTest::qWait(300);
    QVERIFY(!w.lastSnapshot().running);
    QCOMPARE(w.lastSnapshot().t, 0.0);
    QCOMPARE(play->text(), QString("Play"));
    w.findChild<QDoubleSpinBox*>("param-mu")->setValue(0.5);
    QTRY_COMPARE(w.worker()->currentParameters().mu, 0.5);
    QCOMPARE(w.lastSnapshot().t, 0.0);
    for (const SessionChange& change : w.worker()->sessionRecord().timeline) QCOMPARE(change.t, 0.0);
}

void TestGui::helpListsEveryKey() {
    MainWindow w(options("case2"));
    const QStringList missing = test::keysMissingFromHelp(
        w, {"play-pause", "continue-past-end", "step", "back-one-sample", "back-one-second", "forward-one-second",
            "continue-from-here", "reset", "kick", "presentation", "show-controls", "zoom-in", "zoom-out"});
    QVERIFY2(missing.isEmpty(), qPrintable("the help leaves out " + missing.join(", ")));
    const QString help = w.helpHtml();
    for (const char* key : {"<td>Space</td>", "<td>,</td>", "<td>Shift+,</td>", "<td>Ctrl+B</td>", "<td>F11</td>",
                            "<td>F9</td>", "<td>Ctrl+0</td>", "<td>Esc</td>", "View &gt; Events..."})
        QVERIFY2(help.contains(QString::fromLatin1(key)), key);
}

// A clean home has no ~/Documents: File > Export had started in the working folder and Record
// Video had suggested ~/Documents/gyrosphere.mp4, which it then could not write. Both start in
// the folder last used while it is there, else in ~/Documents if there is one, else in home.
void TestGui::fileDialogsStartInAFolderThatIsThere() {
    QTemporaryDir home;
    const QByteArray ownHome = qgetenv("HOME");
    qputenv("HOME", home.path().toUtf8());
    MainWindow w(options("case2"));
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    w.files()->setLastFolder(home.filePath("gone"));
    QCOMPARE(w.files()->startFolder(), home.path());
    // File > Export Data: Whole Run, in the window's own dialog.
    QString exportFolder;
    QTimer::singleShot(300, this, [&] {
        if (auto* dialog = qobject_cast<QFileDialog*>(QApplication::activeModalWidget())) {
            exportFolder = dialog->directory().absolutePath();
            dialog->reject();
        }
    });
    w.findChild<QAction*>("export-whole-run")->trigger();
    QCOMPARE(exportFolder, home.path());
    // File > Record Video: the file it suggests is in a folder that is there.
    QVERIFY(QDir(home.path()).mkdir("Documents"));
    QCOMPARE(w.files()->startFolder(), home.filePath("Documents"));
    QString suggested;
    QTimer::singleShot(300, this, [&] {
        if (auto* dialog = qobject_cast<QDialog*>(QApplication::activeModalWidget())) {
            if (auto* path = dialog->findChild<QLineEdit*>("video-path")) suggested = path->text();
            dialog->reject();
        }
    });
    w.findChild<QAction*>("record-video")->trigger();
    QVERIFY2(QFileInfo(suggested).absolutePath() == home.filePath("Documents"), qPrintable(suggested));
    // The folder last used, once it is there again.
    QVERIFY(QDir(home.path()).mkdir("gone"));
    QCOMPARE(w.files()->startFolder(), home.filePath("gone"));
    qputenv("HOME", ownHome);
}

// mu typed into its box (Enter), then a click on a plot: Space plays the run and pauses it again
// (the box had kept the keyboard, and Space and R did nothing).
void TestGui::aClickOnAPlotGivesTheKeysBack() {
    MainWindow w(options("case2"));
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    w.activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(&w));
    auto* mu = w.findChild<QDoubleSpinBox*>("param-mu");
    QVERIFY(mu);
    mu->setFocus();
    QTRY_VERIFY(mu->hasFocus());
    mu->selectAll();
    QTest::keyClicks(mu, "0.7");
    QTest::keyClick(mu, Qt::Key_Return);
    QTRY_COMPARE(w.worker()->currentParameters().mu, 0.7);
    QCustomPlot* plot = w.plots()->plots()[0];
    QTest::mouseClick(plot, Qt::LeftButton, Qt::NoModifier, plot->rect().center());
    QTRY_VERIFY(plot->hasFocus());
    QVERIFY(!w.lastSnapshot().running);
    QTest::keyClick(QApplication::focusWidget(), Qt::Key_Space);
    QTRY_VERIFY(w.lastSnapshot().running);
    QTest::keyClick(QApplication::focusWidget(), Qt::Key_Space);
    QTRY_VERIFY(!w.lastSnapshot().running);
}

QTEST_MAIN(TestGui)
#include "test_gui.moc"
