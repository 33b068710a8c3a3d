// Presentation mode on a 1920x1080 screen (run through xvfb-run): full screen, the controls
// hidden (F9 brings them back), the chosen plots, and text and lines for the back of a lecture
// hall: axis labels, tick labels, legends, the status text and the 3D view's key at least 24 px,
// plot lines at least 3 px, measured in the fonts and pens and on a picture of the screen.
// Escape leaves it as the window was; Ctrl + and Ctrl - scale the normal window's text.
#include "ui/timeline/eventlist.h"
#include "ui/window/framegrabber.h"
#include "ui/window/mainwindow.h"
#include "ui/plots/plotpanel.h"
#include "ui/window/presentation.h"
#include "ui/widgets/elidedlabel.h"
#include "ui/widgets/scenekey.h"
#include "windowsupport.h"

#include <qcustomplot.h>

#include <QHeaderView>
#include <QTableWidget>
#include <QAbstractButton>
#include <QAbstractSlider>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QMenuBar>
#include <QLabel>
#include <QScreen>
#include <QScrollArea>
#include <QScrollBar>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTextDocumentFragment>
#include <QPainter>
#include <QStyleOptionMenuItem>
#include <QToolTip>
#include <QtTest>

using namespace gyro;
using namespace gyro::ui;

namespace {

// The height of the dark ink in rows [top, bottom] of an area: from the highest to the lowest
// row holding a pixel of text (dark on the light background), in its last run of such rows.
int lastInkRun(const QImage& image, QRect area) {
    area = area.intersected(image.rect());
    int runStart = -1, runEnd = -1, current = -1;
    for (int y = area.top(); y <= area.bottom(); ++y) {
        bool ink = false;
        for (int x = area.left(); x <= area.right() && !ink; ++x) ink = qGray(image.pixel(x, y)) < 110;
        if (ink && current < 0) current = y;
        if (!ink && current >= 0) {
            runStart = current, runEnd = y - 1;
            current = -1;
        }
    }
    if (current >= 0) runStart = current, runEnd = area.bottom();
    return runStart < 0 ? 0 : runEnd - runStart + 1;
}

QLabel* statusLabel(MainWindow& w, const QString& startsWith) {
    for (QLabel* l : w.statusBar()->findChildren<QLabel*>())
        if (l->isVisible() && l->text().startsWith(startsWith)) return l;
    return nullptr;
}

std::vector<QCustomPlot*> visiblePlots(MainWindow& w) {
    std::vector<QCustomPlot*> shown;
    for (QCustomPlot* p : w.plots()->plots())
        if (p->isVisible()) shown.push_back(p);
    return shown;
}

int px(const QFont& f) { return QFontInfo(f).pixelSize(); }

// QMenu's style option for an item, which it keeps to itself.
struct MenuOptions : QMenu {
    static QStyleOptionMenuItem of(QMenu* menu, QAction* action) {
        QStyleOptionMenuItem option;
        static_cast<MenuOptions*>(menu)->initStyleOption(&option, action);
        option.rect = menu->actionGeometry(action);
        return option;
    }
};

// An item as the menu's style draws it in a rect of that width, on white.
QImage menuItemPicture(QMenu* menu, QAction* action, int width) {
    QStyleOptionMenuItem option = MenuOptions::of(menu, action);
    option.rect = QRect(0, 0, width, option.rect.height());
    QImage picture(option.rect.size(), QImage::Format_RGB32);
    picture.fill(Qt::white);
    QPainter painter(&picture);
    menu->style()->drawControl(QStyle::CE_MenuItem, &option, &painter, menu);
    return picture;
}

// F11 pressed in the active window: true once it fills the 1920x1080 screen and has laid out.
bool presentByF11(MainWindow& w) {
    w.activateWindow();
    if (!QTest::qWaitForWindowActive(&w)) return false;
    QTest::keyClick(&w, Qt::Key_F11);
    if (!QTest::qWaitFor([&] { return w.geometry().size() == QSize(1920, 1080); }, 5000)) return false;
    QTest::qWait(500);
    return true;
}

}  // namespace

class TestPresentation : public QObject {
    Q_OBJECT

private slots:
    void presentationIsReadableFromTheBack();
    void ctrlPlusAndMinusScaleTheNormalWindow();
    void everythingTheHallSeesIsScaledTogether();
    void controlsFitTheirPresentationText();
    void theStatusLineKeepsTheLessonsNumbers();
    void menusHoldTheirItemsWhole();
    void leavingGivesTheControlsTheirRows();
};

void TestPresentation::presentationIsReadableFromTheBack() {
    QCOMPARE(QGuiApplication::primaryScreen()->geometry().size(), QSize(1920, 1080));
    MainWindow w(test::presetOptions("case2"));
    w.resize(1600, 980);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY2(w.scene()->rendersPixels(), "no GL here: run this test under xvfb-run");
    QTRY_VERIFY_WITH_TIMEOUT(w.scene()->framesDrawn() > 3, 15000);
    w.setSpeedIndex(9);
    w.simulation()->post([worker = w.worker()] { worker->runUntil(3.0); });
    QTRY_VERIFY_WITH_TIMEOUT(w.lastSnapshot().t >= 3.0 - 1e-9 && !w.lastSnapshot().running, 15000);
    QCOMPARE(visiblePlots(w).size(), w.plots()->plots().size());  // the normal window: every plot
    for (QCustomPlot* p : w.plots()->plots()) QVERIFY(!p->isWindow());
    const QRect before = w.geometry();
    auto* controls = w.findChild<QDockWidget*>("controls");
    QVERIFY(controls && controls->isVisible());
    const int normalLabel = px(w.plots()->plots()[0]->xAxis->labelFont());
    QVERIFY(normalLabel < 24);  // the normal window's text is the desktop's

    w.activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(&w));
    QTest::keyClick(&w, Qt::Key_F11);
    QTRY_COMPARE(w.geometry().size(), QSize(1920, 1080));
    QVERIFY(w.presentation()->presenting());
    QVERIFY(!controls->isVisible());
    QTest::qWait(500);
    // The chosen plots (the nutation and the path of the contact), the 3D view and its key.
    const auto shown = visiblePlots(w);
    QCOMPARE(shown.size(), std::size_t(2));
    QVERIFY(w.findChild<SceneKey*>("scene-key")->isVisible());
    QVERIFY(w.scene()->widget()->isVisible());
    QVERIFY(w.scene()->widget()->width() > 600);
    for (QCustomPlot* p : shown) {
        for (QCPAxis* axis : {p->xAxis, p->yAxis}) {
            QVERIFY2(px(axis->labelFont()) >= 24, qPrintable(QString::number(px(axis->labelFont()))));
            QVERIFY(px(axis->tickLabelFont()) >= 24);
        }
        QVERIFY(px(p->legend->font()) >= 24);
        for (int i = 0; i < p->plottableCount(); ++i)
            QVERIFY2(p->plottable(i)->pen().widthF() >= 3.0, qPrintable(QString::number(p->plottable(i)->pen().widthF())));
    }
    QLabel* speed = statusLabel(w, "paused");
    QVERIFY(speed);
    QVERIFY(px(speed->font()) >= 24);
    QVERIFY(px(w.findChild<SceneKey*>("scene-key")->font()) >= 24);
    // On a picture of the screen: the status line's ink (ascenders to descenders of "paused
    // (speed 1x)") and the time axis's label "t (s)" under the tick labels.
    // Every plot drawn at once (as a recording draws them), none held off the screen mid-cycle.
    w.setDrawEveryFrame(true);
    QTest::qWait(200);
    const QImage screen = FrameGrabber::compose(&w, VideoView::Window, test::captureFrame(w.scene()));
    QCOMPARE(screen.size(), QSize(1920, 1080));
    w.setDrawEveryFrame(false);
    const QRect status(speed->mapTo(&w, QPoint(0, 0)), speed->size());
    const int statusInk = lastInkRun(screen, status);
    QCustomPlot* nutation = shown.front();
    const QRect plotArea(nutation->mapTo(&w, QPoint(0, 0)), nutation->size());
    const QRect axisRect = nutation->axisRect()->rect().translated(plotArea.topLeft());
    const QRect underAxis(axisRect.left(), axisRect.bottom() + 2, axisRect.width(), plotArea.bottom() - axisRect.bottom() - 2);
    const int labelInk = lastInkRun(screen, underAxis);
    qInfo("on the screen: status text %d px high, the time axis's label %d px", statusInk, labelInk);
    QVERIFY2(statusInk >= 24, qPrintable(QString::number(statusInk)));
    QVERIFY2(labelInk >= 24, qPrintable(QString::number(labelInk)));

    // F9 brings the controls back over the presentation, and hides them again.
    QTest::keyClick(&w, Qt::Key_F9);
    QTRY_VERIFY(controls->isVisible());
    QTest::keyClick(&w, Qt::Key_F9);
    QTRY_VERIFY(!controls->isVisible());

    // Escape: the window as it was, every plot, the desktop's text.
    QTest::keyClick(&w, Qt::Key_Escape);
    QTRY_VERIFY(!w.presentation()->presenting());
    QTRY_COMPARE(w.geometry(), before);
    QVERIFY(controls->isVisible());
    QTRY_COMPARE(visiblePlots(w).size(), w.plots()->plots().size());
    QCOMPARE(px(w.plots()->plots()[0]->xAxis->labelFont()), normalLabel);
    // F11 enters again and leaves again.
    QTest::keyClick(&w, Qt::Key_F11);
    QTRY_VERIFY(w.presentation()->presenting());
    QTest::keyClick(&w, Qt::Key_F11);
    QTRY_VERIFY(!w.presentation()->presenting());
    QTRY_COMPARE(w.geometry(), before);
}

void TestPresentation::ctrlPlusAndMinusScaleTheNormalWindow() {
    MainWindow w(test::presetOptions("case2"));
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    w.activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(&w));
    QCustomPlot* plot = w.plots()->plots()[2];
    const double label = QFontInfo(plot->xAxis->labelFont()).pointSizeF();
    const double pen = plot->graph(0)->pen().widthF();
    for (int i = 0; i < 3; ++i) QTest::keyClick(&w, Qt::Key_Plus, Qt::ControlModifier);
    QCOMPARE(w.presentation()->zoom(), std::pow(Presentation::kZoomStep, 3));
    QVERIFY(std::abs(QFontInfo(plot->xAxis->labelFont()).pointSizeF() / label - std::pow(1.15, 3)) < 0.1);
    QVERIFY(std::abs(plot->graph(0)->pen().widthF() - pen * std::pow(1.15, 3)) < 1e-9);
    QTest::keyClick(&w, Qt::Key_Equal, Qt::ControlModifier);  // Ctrl = is Ctrl + without Shift
    QCOMPARE(w.presentation()->zoom(), std::pow(Presentation::kZoomStep, 4));
    for (int i = 0; i < 30; ++i) QTest::keyClick(&w, Qt::Key_Minus, Qt::ControlModifier);
    QCOMPARE(w.presentation()->zoom(), Presentation::kMinZoom);
    for (int i = 0; i < 30; ++i) QTest::keyClick(&w, Qt::Key_Plus, Qt::ControlModifier);
    QCOMPARE(w.presentation()->zoom(), Presentation::kMaxZoom);
    QTest::keyClick(&w, Qt::Key_0, Qt::ControlModifier);
    QCOMPARE(w.presentation()->zoom(), 1.0);
    QCOMPARE(QFontInfo(plot->xAxis->labelFont()).pointSizeF(), label);
    QCOMPARE(plot->graph(0)->pen().widthF(), pen);
}

void TestPresentation::everythingTheHallSeesIsScaledTogether() {
    MainWindow w(test::presetOptions("case2"));
    w.resize(1600, 980);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY2(w.scene()->rendersPixels(), "no GL here: run this test under xvfb-run");
    QTRY_VERIFY_WITH_TIMEOUT(w.scene()->framesDrawn() > 3, 15000);
    w.setSpeedIndex(9);
    w.simulation()->post([worker = w.worker()] { worker->runUntil(3.0); });
    QTRY_VERIFY_WITH_TIMEOUT(w.lastSnapshot().t >= 3.0 - 1e-9 && !w.lastSnapshot().running, 15000);
    QTest::qWait(300);
    auto* controls = w.findChild<QDockWidget*>("controls");
    auto* muBox = controls->findChild<QDoubleSpinBox*>("param-mu");
    QVERIFY(muBox);
    QVERIFY(px(w.menuBar()->font()) < 24 && px(muBox->font()) < 24);

    QVERIFY(presentByF11(w));
    // The menus, the plots' bar and F9's controls at the projector's size, as the plots are.
    const int text = w.presentation()->textPixels();
    QCOMPARE(text, 30);
    QCOMPARE(px(w.menuBar()->font()), text);
    for (QMenu* menu : w.menuBar()->findChildren<QMenu*>()) QCOMPARE(px(menu->font()), text);
    QCOMPARE(px(w.plots()->toolbar()->font()), text);
    for (QWidget* child : w.plots()->toolbar()->findChildren<QWidget*>()) QCOMPARE(px(child->font()), text);
    // View > Events, opened while presenting (a window made after the mode began): its table at
    // the projector's size, each row as high as its text.
    w.findChild<QAction*>("events")->trigger();
    QTRY_VERIFY(w.eventList()->isVisible());
    QTableWidget* events = w.eventList()->table();
    QCOMPARE(px(events->font()), text);
    const int rowHeight = events->verticalHeader()->defaultSectionSize();
    QVERIFY2(rowHeight >= QFontMetrics(events->font()).height(),
             qPrintable(QString("a row %1 px high for %2 px text").arg(rowHeight).arg(text)));
    w.eventList()->hide();
    w.activateWindow();
    // The status line's time and speed read apart: the end of one's text and the start of the
    // next's at least a third of a line's height apart (they ran together, "t = 0.00 spaused").
    QLabel* timeLabel = statusLabel(w, "t = ");
    QLabel* speedLabel = statusLabel(w, "paused");
    QVERIFY(timeLabel && speedLabel);
    const int timeEnd = timeLabel->mapTo(&w, QPoint(0, 0)).x() + timeLabel->contentsMargins().left() +
                        QFontMetrics(timeLabel->font()).horizontalAdvance(timeLabel->text());
    const int speedStart = speedLabel->mapTo(&w, QPoint(0, 0)).x() + speedLabel->contentsMargins().left();
    QVERIFY2(speedStart - timeEnd >= text / 3, qPrintable(QString("%1 px between the time and the speed").arg(speedStart - timeEnd)));
    QTest::keyClick(&w, Qt::Key_F9);
    QTRY_VERIFY(controls->isVisible());
    QCOMPARE(px(muBox->font()), text);
    QTRY_VERIFY2(controls->width() >= 400, qPrintable(QString("the controls %1 px wide").arg(controls->width())));
    // A change in the controls is named over the 3D view, large, for a few seconds.
    QLabel* caption = w.presentation()->caption();
    QVERIFY(!caption->isVisible());
    muBox->setValue(0.5);
    QTRY_VERIFY(caption->isVisible());
    QVERIFY2(QRegularExpression("^mu = 0\\.50* \\(was 0\\.80*\\)$").match(caption->text()).hasMatch(), qPrintable(caption->text()));
    QVERIFY(px(caption->font()) >= text);
    const QRect shown(caption->mapToGlobal(QPoint(0, 0)), caption->size());
    const QRect view(w.scene()->widget()->mapToGlobal(QPoint(0, 0)), w.scene()->widget()->size());
    QVERIFY2(view.contains(shown), "over the 3D view");
    // On the screen itself (the X server's pixels, not a picture the window composes): the
    // caption's dark background (20, 20, 30) over most of its area. A widget child of the window
    // is covered there by the 3D view's GL window.
    QTRY_VERIFY_WITH_TIMEOUT(
        [&] {
            const QImage screen = w.screen()->grabWindow(0, shown.x(), shown.y(), shown.width(), shown.height()).toImage();
            int dark = 0;
            for (int y = 0; y < screen.height(); ++y)
                for (int x = 0; x < screen.width(); ++x) {
                    const QColor c = screen.pixelColor(x, y);
                    dark += c.red() < 60 && c.green() < 60 && c.blue() < 70;
                }
            return dark > screen.width() * screen.height() / 3;
        }(),
        3000);
    const QImage picture = FrameGrabber::compose(&w, VideoView::Window, test::captureFrame(w.scene()));
    picture.save(qEnvironmentVariable("GYRO_TEST_PICTURES", QDir::tempPath()) + "/presentation-caption.png");
    QTRY_VERIFY_WITH_TIMEOUT(!caption->isVisible(), Presentation::kCaptionMs + 3000);

    // Text enlarged four times (Ctrl + four times): every title and legend still inside its plot.
    QTest::keyClick(&w, Qt::Key_F9);
    QTRY_VERIFY(!controls->isVisible());
    for (int i = 0; i < 4; ++i) QTest::keyClick(&w, Qt::Key_Plus, Qt::ControlModifier);
    QTest::qWait(800);
    for (QCustomPlot* p : visiblePlots(w)) {
        auto* title = qobject_cast<QCPTextElement*>(p->plotLayout()->element(0, 0));
        QVERIFY(title);
        const int titleWidth = QFontMetrics(title->font()).horizontalAdvance(title->text());
        QVERIFY2(titleWidth <= p->width(), qPrintable(QString("'%1' %2 px in a plot %3 px wide").arg(title->text()).arg(titleWidth).arg(p->width())));
        QVERIFY(px(title->font()) >= 24);
        if (!p->legend->visible()) continue;
        for (int i = 0; i < p->legend->itemCount(); ++i) {
            const QRect item = p->legend->item(i)->outerRect();
            QVERIFY2(item.left() >= 0 && item.right() <= p->width(),
                     qPrintable(QString("legend entry %1 of '%2' at %3..%4 in %5 px").arg(i).arg(title->text()).arg(item.left()).arg(item.right()).arg(p->width())));
        }
    }
    QTest::keyClick(&w, Qt::Key_0, Qt::ControlModifier);

    QTest::keyClick(&w, Qt::Key_Escape);
    QTRY_VERIFY(!w.presentation()->presenting());
    QVERIFY(px(w.menuBar()->font()) < 24);
}

void TestPresentation::controlsFitTheirPresentationText() {
    // F9's panel over the presentation is as wide as its 30 px rows need: no horizontal scroll
    // bar, every value box and button whole; a refused value's message is as large as the rest.
    // Leaving presentation gives the panel back its desktop width.
    MainWindow w(test::presetOptions("case2"));
    w.resize(1600, 980);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    w.activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(&w));
    auto* controls = w.findChild<QDockWidget*>("controls");
    auto* scroll = controls->findChild<QScrollArea*>();
    QVERIFY(scroll && controls->isVisible());
    QTest::qWait(300);
    const int normalWidth = controls->width();
    QTest::keyClick(&w, Qt::Key_F11);
    QTRY_COMPARE(w.geometry().size(), QSize(1920, 1080));
    QTest::keyClick(&w, Qt::Key_F9);
    QTRY_VERIFY(controls->isVisible());
    QTest::qWait(500);
    const int text = w.presentation()->textPixels();
    const auto fits = [&] {
        QStringList cut;
        if (scroll->horizontalScrollBar()->isVisible()) cut << "a horizontal scroll bar";
        const int needed = scroll->widget()->minimumSizeHint().width();
        if (needed > scroll->viewport()->width()) cut << QString("rows need %1 px, %2 shown").arg(needed).arg(scroll->viewport()->width());
        const QRect inside = scroll->viewport()->rect();
        for (QWidget* field : scroll->widget()->findChildren<QWidget*>()) {
            if (!field->isVisible() || !(qobject_cast<QAbstractSpinBox*>(field) || qobject_cast<QAbstractButton*>(field))) continue;
            const QRect at(field->mapTo(scroll->viewport(), QPoint(0, 0)), field->size());
            if (at.left() < inside.left() || at.right() > inside.right() || field->width() < field->minimumSizeHint().width())
                cut << QString("%1 at %2..%3 (needs %4 px) in %5 px").arg(field->objectName()).arg(at.left()).arg(at.right())
                           .arg(field->minimumSizeHint().width()).arg(inside.width());
        }
        return cut;
    };
    QStringList cut = fits();
    QVERIFY2(cut.isEmpty(), qPrintable(QString("panel %1 px wide: ").arg(controls->width()) + cut.join("; ")));
    // mu below mu_k (0.3) is refused, with a message at the presentation's size.
    auto* muBox = controls->findChild<QDoubleSpinBox*>("param-mu");
    QVERIFY(muBox);
    muBox->setValue(0.1);
    QLabel* refusal = nullptr;
    for (QLabel* l : scroll->widget()->findChildren<QLabel*>())
        if (l->isVisible() && l->text().contains("was not applied")) refusal = l;
    QVERIFY2(refusal, "a refusal shown");
    QVERIFY2(px(refusal->font()) == text, qPrintable(QString("the refusal in %1 px, the rest in %2 px").arg(px(refusal->font())).arg(text)));
    QVERIFY(QFontMetrics(refusal->font()).height() >= text);
    // Four plots chosen while presenting, beside the panel: each title inside its plot.
    w.presentation()->setPresentedPlots({1, 6, 2, 7});
    QTest::qWait(600);
    for (QCustomPlot* p : visiblePlots(w)) {
        auto* title = qobject_cast<QCPTextElement*>(p->plotLayout()->element(0, 0));
        const int titleWidth = QFontMetrics(title->font()).horizontalAdvance(title->text());
        QVERIFY2(titleWidth <= p->width(), qPrintable(QString("'%1' %2 px in a plot %3 px wide").arg(title->text()).arg(titleWidth).arg(p->width())));
    }
    QCOMPARE(visiblePlots(w).size(), std::size_t(4));
    // The nutation, the top view, the contact forces and the tilt beside the panel: every legend
    // entry at the width its words need. Then F9 hides the panel: the titles are as large as
    // when the same four plots are chosen with no panel (the size does not hang on the route).
    w.presentation()->setPresentedPlots({1, 6, 5, 2});
    QTest::qWait(600);
    const auto legendsCut = [&] {
        QStringList squeezed;
        for (QCustomPlot* p : visiblePlots(w))
            for (int i = 0; i < p->legend->itemCount(); ++i) {
                auto* item = qobject_cast<QCPPlottableLegendItem*>(p->legend->item(i));
                if (item && item->outerRect().width() < p->legend->item(i)->minimumOuterSizeHint().width())
                    squeezed << QString("'%1' %2 of %3 px").arg(item->plottable()->name()).arg(item->outerRect().width())
                                    .arg(p->legend->item(i)->minimumOuterSizeHint().width());
            }
        return squeezed;
    };
    cut = legendsCut();
    QVERIFY2(cut.isEmpty(), qPrintable("beside the panel: " + cut.join("; ")));
    // Their x tick labels apart: neighbours at least a third of a label's height between them
    // (they ran together beside the panel, "02.57.510").
    for (QCustomPlot* p : visiblePlots(w)) {
        p->replot();
        const QFontMetrics metrics(p->xAxis->tickLabelFont());
        const QVector<double> ticks = p->xAxis->tickVector();
        const QVector<QString> labels = p->xAxis->tickVectorLabels();
        for (int i = 1; i < ticks.size() && i < labels.size(); ++i) {
            const double gap = std::abs(p->xAxis->coordToPixel(ticks[i]) - p->xAxis->coordToPixel(ticks[i - 1])) -
                               0.5 * (metrics.horizontalAdvance(labels[i]) + metrics.horizontalAdvance(labels[i - 1]));
            QVERIFY2(gap >= metrics.height() / 3.0,
                     qPrintable(QString("ticks '%1' and '%2' %3 px apart in a plot %4 px wide").arg(labels[i - 1], labels[i]).arg(gap).arg(p->width())));
        }
    }
    const auto titleSizes = [&] {
        std::vector<int> sizes;
        for (QCustomPlot* p : visiblePlots(w)) sizes.push_back(px(qobject_cast<QCPTextElement*>(p->plotLayout()->element(0, 0))->font()));
        return sizes;
    };
    QTest::keyClick(&w, Qt::Key_F9);
    QTRY_VERIFY(!controls->isVisible());
    QTest::qWait(600);
    const std::vector<int> afterPanel = titleSizes();
    w.presentation()->setPresentedPlots({1, 6});
    w.presentation()->setPresentedPlots({1, 6, 5, 2});
    QTest::qWait(600);
    QCOMPARE(afterPanel, titleSizes());
    cut = legendsCut();
    QVERIFY2(cut.isEmpty(), qPrintable("without the panel: " + cut.join("; ")));
    QTest::keyClick(&w, Qt::Key_F9);
    QTRY_VERIFY(controls->isVisible());
    QTest::qWait(300);
    w.presentation()->setPresentedPlots({1, 6});
    // Ctrl +: the panel grows with its text.
    QTest::keyClick(&w, Qt::Key_Plus, Qt::ControlModifier);
    QTest::qWait(500);
    cut = fits();
    QVERIFY2(cut.isEmpty(), qPrintable(QString("one step larger, panel %1 px wide: ").arg(controls->width()) + cut.join("; ")));
    QTest::keyClick(&w, Qt::Key_0, Qt::ControlModifier);
    QTest::keyClick(&w, Qt::Key_Escape);
    QTRY_VERIFY(!w.presentation()->presenting());
    QVERIFY(controls->isVisible());
    QTRY_VERIFY2(std::abs(controls->width() - normalWidth) <= 2,
                 qPrintable(QString("the panel %1 px wide after presentation, %2 px before").arg(controls->width()).arg(normalWidth)));
    QVERIFY(px(refusal->font()) < 24);
}


void TestPresentation::theStatusLineKeepsTheLessonsNumbers() {
    // Presenting Case 1 at its end at 1920x1080: the nutation period (theory and measured) and
    // the precession are on the status line whole, at the projector's text (they had been hidden
    // and cut to "precession..."). The end's long note gives way instead, cut with an ellipsis
    // and whole in its tooltip; no label runs past its room or off the bar.
    MainWindow w(test::presetOptions("case1"));
    w.resize(1600, 980);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    w.simulation()->post([worker = w.worker()] { worker->setRunLength(2.0, "Case 1"); });
    w.setSpeedIndex(9);
    w.play();
    QTRY_VERIFY_WITH_TIMEOUT(statusLabel(w, "end of"), 30000);
    QVERIFY(presentByF11(w));
    const int text = w.presentation()->textPixels();
    const auto whole = [&](QLabel* l) { return l && l->isVisible() && l->width() >= l->sizeHint().width(); };
    QLabel* nutation = statusLabel(w, "nutation period: theory ");
    QLabel* precession = statusLabel(w, "precession ");
    QVERIFY2(whole(nutation), nutation ? qPrintable(QString("'%1' %2 of %3 px").arg(nutation->text()).arg(nutation->width()).arg(nutation->sizeHint().width())) : "no nutation line");
    QVERIFY2(whole(precession), precession ? qPrintable(QString("'%1' %2 of %3 px").arg(precession->text()).arg(precession->width()).arg(precession->sizeHint().width())) : "no precession line");
    QVERIFY(nutation->text().contains("measured 0."));
    QCOMPARE(px(nutation->font()), text);
    QCOMPARE(px(QToolTip::font()), text);  // the whole text of a cut read-out, as large
    QLabel* end = statusLabel(w, "end of Case 1");
    QVERIFY(end && dynamic_cast<ElidedLabel*>(end));
    // Cut, it says where the run is whole ("end of Case 1 (2 s)..."), not half of how to go on.
    const QString endShown = dynamic_cast<ElidedLabel*>(end)->shownText();
    QVERIFY2(end->width() >= end->sizeHint().width() || endShown == QString::fromUtf8("end of Case 1 (2 s)…"),
             qPrintable(endShown));
    const int bar = w.statusBar()->width();
    QStringList cut;
    for (QLabel* l : w.statusBar()->findChildren<QLabel*>()) {
        if (!l->isVisible() || l->text().isEmpty()) continue;
        const QRect at(l->mapTo(w.statusBar(), QPoint(0, 0)), l->size());
        const bool elides = dynamic_cast<ElidedLabel*>(l) != nullptr && l->toolTip() == l->text();
        if (at.right() >= bar || (l->width() < l->sizeHint().width() && !elides))
            cut << QString("'%1' %2 of %3 px at x = %4").arg(l->text()).arg(l->width()).arg(l->sizeHint().width()).arg(at.x());
    }
    QVERIFY2(cut.isEmpty(), qPrintable(cut.join("; ")));
    qInfo("presenting: '%s' %d of %d px, shown '%s'; '%s' whole", qPrintable(end->text()), end->width(), end->sizeHint().width(), qPrintable(endShown),
          qPrintable(precession->text()));
    QTest::keyClick(&w, Qt::Key_Escape);
    QTRY_VERIFY(!w.presentation()->presenting());
    QVERIFY(statusLabel(w, "H change since start"));
    QVERIFY(px(QToolTip::font()) < 24);
}

void TestPresentation::menusHoldTheirItemsWhole() {
    // Presenting (30 px text), every menu item is drawn whole: drawn as wide again, an item
    // without a shortcut or a submenu shows the same pixels (its text had been cut in the
    // middle, "New user plot (any column aga...t any other, or its spectrum)"). Ctrl + twice too.
    MainWindow w(test::presetOptions("case2"));
    w.resize(1600, 980);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY(presentByF11(w));
    for (int zoom = 0; zoom < 2; ++zoom) {
        QStringList cut;
        int items = 0;
        for (QMenu* menu : w.menuBar()->findChildren<QMenu*>()) {
            menu->popup(QPoint(0, 0));
            QTRY_VERIFY(menu->isVisible());
            for (QAction* action : menu->actions()) {
                if (action->isSeparator() || action->menu() || !action->shortcut().isEmpty() || !action->isVisible()) continue;
                ++items;
                const int width = menu->actionGeometry(action).width();
                const QImage shown = menuItemPicture(menu, action, width);
                const QImage room = menuItemPicture(menu, action, width + 400).copy(shown.rect());
                if (shown != room) cut << QString("'%1' in %2 px").arg(action->text()).arg(width);
            }
            menu->hide();
        }
        QVERIFY2(items > 30, qPrintable(QString::number(items)));
        QVERIFY2(cut.isEmpty(), qPrintable(QString("at %1 px: ").arg(w.presentation()->textPixels()) + cut.join("; ")));
        w.presentation()->zoomBy(1);
        w.presentation()->zoomBy(1);
        QTest::qWait(200);
    }
    QTest::keyClick(&w, Qt::Key_Escape);
}

void TestPresentation::leavingGivesTheControlsTheirRows() {
    // F11 and Escape: every row of the controls panel is again as high as its words need at the
    // desktop's text (the rows had kept the height of the projector's, 130 px for two lines).
    // As the program starts it: its settings in use (a clean home's, here an empty folder).
    QTemporaryDir config;
    const QByteArray ownConfig = qgetenv("XDG_CONFIG_HOME");
    qputenv("XDG_CONFIG_HOME", config.path().toUtf8());
    ui::WindowOptions options = test::presetOptions("case2");
    options.useSettings = true;
    MainWindow w(options);
    w.resize(1600, 980);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    auto* scroll = w.findChild<QDockWidget*>("controls")->findChild<QScrollArea*>();
    QVERIFY(scroll && scroll->widget());
    const auto tallRows = [&] {
        QStringList tall;
        int rows = 0;
        for (QLabel* l : scroll->widget()->findChildren<QLabel*>()) {
            if (!l->isVisible() || !l->wordWrap() || l->text().isEmpty()) continue;
            ++rows;
            // What its words need at its width, asked of a twin (the label's own answer is at
            // least its minimum height).
            QLabel twin(l->text());
            twin.setWordWrap(true);
            twin.setFont(l->font());
            twin.setContentsMargins(l->contentsMargins());
            const int needs = twin.heightForWidth(l->width());
            if (l->height() > needs + l->fontMetrics().lineSpacing())
                tall << QString("'%1' %2 px high, needs %3").arg(QTextDocumentFragment::fromHtml(l->text()).toPlainText()).arg(l->height()).arg(needs);
        }
        if (rows < 20) tall << QString("only %1 rows").arg(rows);
        return tall;
    };
    QTest::qWait(200);
    QStringList tall = tallRows();
    QVERIFY2(tall.isEmpty(), qPrintable("before: " + tall.join("; ")));
    // View > Show the Controls Panel (F9) is ticked while the panel shows.
    QAction* showControls = w.findChild<QAction*>("show-controls");
    QVERIFY(showControls && showControls->isCheckable() && showControls->isChecked());
    QVERIFY(presentByF11(w));
    QTRY_VERIFY(!showControls->isChecked());
    QTest::keyClick(&w, Qt::Key_F9);
    QTRY_VERIFY(showControls->isChecked());
    QTest::keyClick(&w, Qt::Key_F9);
    QTRY_VERIFY(!showControls->isChecked());
    QTest::keyClick(&w, Qt::Key_Escape);
    QTRY_VERIFY(!w.presentation()->presenting());
    QTRY_VERIFY(showControls->isChecked());
    QTest::qWait(600);
    tall = tallRows();
    qputenv("XDG_CONFIG_HOME", ownConfig);
    QVERIFY2(tall.isEmpty(), qPrintable("after Escape: " + tall.join("; ")));
}

QTEST_MAIN(TestPresentation)
#include "test_presentation.moc"
