// What the window's status line says, offscreen: a note about the run as it was ("Continued
// from t = ...", "end of Case 2 (10 s)") goes once it no longer holds; every file action names
// the file it wrote or read; the status line, the timeline's label and the time plots show one
// time in every frame, at 8x too.
#include "ui/timeline/timeline.h"
#include "ui/widgets/parameterpanel.h"
#include "ui/widgets/statusmessage.h"
#include "windowsupport.h"

#include <qcustomplot.h>

#include <QDialog>
#include <QFileDialog>
#include <QLabel>
#include <QLineEdit>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QtTest>

using namespace gyro;
using namespace gyro::ui;

namespace {

ui::WindowOptions offscreen(const char* preset) {
    ui::WindowOptions o = test::presetOptions(preset);
    o.allow3D = false;
    return o;
}

QLabel* statusLabel(MainWindow& w, const QString& startsWith) {
    for (QLabel* l : w.statusBar()->findChildren<QLabel*>())
        if (l->text().startsWith(startsWith)) return l;
    return nullptr;
}

// Runs case2 to t and waits until the window shows it, paused.
bool runTo(MainWindow& w, double t) {
    w.setSpeedIndex(9);  // as fast as possible
    w.simulation()->post([worker = w.worker(), t] { worker->runUntil(t); });
    return QTest::qWaitFor([&] { return w.lastSnapshot().t >= t - 1e-9 && !w.lastSnapshot().running; }, 30000);
}

// The number after "t = " in a text, as written ("1.23"), or "" without one.
QString timeIn(const QString& text) {
    const QRegularExpressionMatch m = QRegularExpression("t = ([-0-9.,]+) s").match(text);
    return m.hasMatch() ? m.captured(1) : QString();
}

// Answers the next file dialog with path.
void answerFileDialog(QObject* context, const QString& path, bool* answered) {
    QTimer::singleShot(300, context, [path, answered] {
        auto* dialog = qobject_cast<QFileDialog*>(QApplication::activeModalWidget());
        if (!dialog) return;
        dialog->selectFile(path);
        if (auto* name = dialog->findChild<QLineEdit*>("fileNameEdit")) name->setText(path);
        static_cast<QDialog*>(dialog)->accept();  // QFileDialog::accept itself is protected
        *answered = true;
    });
}

}  // namespace

class TestStatusLine : public QObject {
    Q_OBJECT

private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }
    void branchNoteGoesWithTheRunItSpokeOf_data();
    void branchNoteGoesWithTheRunItSpokeOf();
    void endNoteGoesWithTheEnd_data();
    void endNoteGoesWithTheEnd();
    void everyFileActionNamesItsFile_data();
    void everyFileActionNamesItsFile();
    void oneTimeInEveryFrameAt8x();
    void statusLineWholeAt1600x1000_data();
    void statusLineWholeAt1600x1000();
};

void TestStatusLine::branchNoteGoesWithTheRunItSpokeOf_data() {
    QTest::addColumn<QString>("then");
    QTest::newRow("Reset") << "reset";
    QTest::newRow("another preset") << "preset";
    QTest::newRow("an edit") << "edit";
    QTest::newRow("Play") << "play";
}

void TestStatusLine::branchNoteGoesWithTheRunItSpokeOf() {
    QFETCH(QString, then);
    MainWindow w(offscreen("case2"));
    w.show();
    QVERIFY(runTo(w, 1.0));
    QString error;
    QVERIFY2(w.branchAt(0.5, &error), qPrintable(error));
    QTRY_VERIFY(w.statusBar()->currentMessage().startsWith("Continued from t = 0.50 s"));
    QTest::qWait(200);
    if (then == "reset") w.action("reset")->trigger();
    else if (then == "preset") w.selectPreset("case1");
    else if (then == "play") w.play();
    else {
        Parameters p = w.parameterPanel()->shown();
        p.mu = 0.5;
        emit w.parameterPanel()->parametersEdited(p);
    }
    // The note would stay 10 s; it goes within a few frames.
    QTRY_VERIFY_WITH_TIMEOUT(!w.statusBar()->currentMessage().startsWith("Continued from"), 2000);
}

void TestStatusLine::endNoteGoesWithTheEnd_data() {
    QTest::addColumn<QString>("then");
    QTest::newRow("Reset") << "reset";
    QTest::newRow("another preset") << "preset";
    QTest::newRow("a session opened") << "session";
    QTest::newRow("Continue Past the End") << "continue";
}

void TestStatusLine::endNoteGoesWithTheEnd() {
    QFETCH(QString, then);
    QTemporaryDir dir;
    MainWindow w(offscreen("case2"));
    w.show();
    w.simulation()->post([worker = w.worker()] { worker->setRunLength(0.4, "the short run"); });
    w.setSpeedIndex(9);
    w.play();
    QTRY_VERIFY_WITH_TIMEOUT(!w.lastSnapshot().endNote.isEmpty(), 30000);
    QTRY_VERIFY(statusLabel(w, "end of the short run (0.4 s)"));
    QString error;
    const QString session = dir.filePath("s.json");
    if (then == "reset") w.action("reset")->trigger();
    else if (then == "preset") w.selectPreset("case1");
    else if (then == "continue") w.action("continue-past-end")->trigger();
    else QVERIFY2(w.saveSession(session, &error) && w.openSession(session, &error), qPrintable(error));
    QTRY_VERIFY_WITH_TIMEOUT(!statusLabel(w, "end of"), 2000);
}

void TestStatusLine::everyFileActionNamesItsFile_data() {
    QTest::addColumn<QString>("action");
    QTest::addColumn<QString>("file");
    QTest::newRow("Save Session") << "save-session" << "my-session.json";
    QTest::newRow("Open Session") << "open-session" << "opened.json";
    QTest::newRow("Export whole run") << "export-whole-run" << "whole.csv";
    QTest::newRow("Export plotted window") << "export-plotted-window" << "window.csv";
    QTest::newRow("Save Parameter Set") << "save-parameter-set" << "set-saved.json";
    QTest::newRow("Load Parameter Set") << "load-parameter-set" << "set-loaded.json";
    QTest::newRow("Save Window Picture") << "save-window-picture" << "window.png";
    QTest::newRow("Save 3D View Picture") << "save-3d-picture" << "view.png";
    QTest::newRow("a plot's data") << "plot-csv" << "plot.csv";
}

void TestStatusLine::everyFileActionNamesItsFile() {
    QFETCH(QString, action);
    QFETCH(QString, file);
    QTemporaryDir dir;
    const QString path = dir.filePath(file);
    MainWindow w(offscreen("case2"));
    w.resize(1600, 980);
    w.show();
    QVERIFY(runTo(w, 0.3));
    QString error;
    const bool opens = action == "open-session" || action == "load-parameter-set";
    if (action == "open-session") QVERIFY2(w.saveSession(path, &error), qPrintable(error));
    if (action == "load-parameter-set") QVERIFY2(w.saveParameterSet(path, &error), qPrintable(error));
    w.statusBar()->clearMessage();
    bool answered = false;
    answerFileDialog(this, path, &answered);
    if (action == "plot-csv") emit w.plots()->exportRequested(w.plots()->plots()[0], PlotExportKind::Csv);
    else w.action(action.toStdString())->trigger();
    QVERIFY(answered);
    QTRY_VERIFY2(QFile::exists(path), qPrintable(QDir(dir.path()).entryList(QDir::Files).join(", ") + " | " +
                                                 w.statusBar()->currentMessage()));
    if (!opens) QVERIFY(QFileInfo(path).size() > 0);
    QTRY_VERIFY2(w.statusBar()->currentMessage().contains(file), qPrintable(w.statusBar()->currentMessage()));
    QVERIFY2(w.statusBar()->currentMessage().contains(QDir::toNativeSeparators(dir.path())) || opens,
             qPrintable(w.statusBar()->currentMessage()));
    qInfo("%s", qPrintable(w.statusBar()->currentMessage()));
}

void TestStatusLine::oneTimeInEveryFrameAt8x() {
    MainWindow w(offscreen("case2"));
    w.resize(1600, 980);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    auto* timelineLabel = w.timeline()->findChild<QLabel*>("timeline-label");
    QVERIFY(timelineLabel);
    w.setSpeedIndex(7);  // 8x
    w.play();
    int frames = 0, apart = 0;
    QString first;
    const QLocale here;
    connect(&w, &MainWindow::frameShown, this, [&] {
        if (w.lastSnapshot().t < 0.5 || !w.lastSnapshot().running) return;  // the plots' first cycle drawn
        QLabel* status = statusLabel(w, "t = ");
        const QString inStatus = status ? timeIn(status->text()) : "none";
        const QString inTimeline = timeIn(timelineLabel->text());
        const QString inPlots = here.toString(w.plots()->shownUntil(), 'f', 2);
        ++frames;
        if (inStatus != inPlots || inTimeline != inPlots) {
            ++apart;
            if (first.isEmpty())
                first = QString("status %1 s, timeline %2 s, plots %3 s (live %4 s)")
                            .arg(inStatus, inTimeline, inPlots)
                            .arg(w.lastSnapshot().t);
        }
        // Every time plot on the screen ends where the others do.
        for (std::size_t k = 1; k < PlotPanel::timePlotSpecs().size(); ++k)
            if (w.plots()->shownTimeRange(k) != w.plots()->shownTimeRange(0)) ++apart;
    });
    QTest::qWait(1100);  // about 9 s of the 10 s run
    w.pause();
    qInfo("%d frames at 8x (to t = %.2f s), %d of them showing more than one time", frames, w.lastSnapshot().t, apart);
    QVERIFY(frames > 20);
    QVERIFY2(apart == 0, qPrintable(first));
}

void TestStatusLine::statusLineWholeAt1600x1000_data() {
    QTest::addColumn<QString>("preset");
    QTest::addColumn<bool>("messageWhole");
    QTest::addColumn<bool>("atTheEnd");  // the speed's label says how to go on past the end
    QTest::newRow("Case 2") << "case2" << true << false;
    QTest::newRow("Case 2 at its end") << "case2" << false << true;
    // Case 3's precession line (why the heavy-top estimate does not apply, two reasons) leaves
    // the message 230 px: two lines of it, the rest in the tooltip.
    QTest::newRow("Case 3 (the longest precession line)") << "case3" << false << false;
}

void TestStatusLine::statusLineWholeAt1600x1000() {
    QFETCH(QString, preset);
    QFETCH(bool, messageWhole);
    QFETCH(bool, atTheEnd);
    MainWindow w(offscreen(qPrintable(preset)));
    w.resize(1600, 1000);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    if (atTheEnd) {
        w.simulation()->post([worker = w.worker()] { worker->setRunLength(1.0, "Case 2: velocity feedback"); });
        w.setSpeedIndex(9);
        w.play();
        QTRY_VERIFY_WITH_TIMEOUT(statusLabel(w, "end of"), 30000);
    } else {
        QVERIFY(runTo(w, 1.0));
    }
    w.pinReference();  // "Pinned: this run stays on the plots as pale curves and in the 3D view as a violet path"
    const QString message = w.statusBar()->currentMessage();
    QTest::qWait(200);
    auto* drawing = w.statusBar()->findChild<StatusMessageDrawing*>();
    QVERIFY(drawing);
    // The message on the bar's two lines, whole where the labels leave it the room.
    const QString lines = drawing->shownLines().join(" | ");
    QVERIFY2(drawing->shownLines().size() == 2, qPrintable(lines));
    if (messageWhole) QVERIFY2(drawing->shownLines().join(QLatin1Char(' ')) == message, qPrintable(lines));
    QCOMPARE(w.statusBar()->toolTip(), message);
    // Every label of the status line whole, and on the bar. At the end, the speed's long note
    // ("end of Case 2 (1 s): Continue Past the End (Ctrl+Space) goes on") gives way to the
    // message while it shows: cut with an ellipsis, whole in its tooltip.
    const int bar = w.statusBar()->width();
    for (QLabel* label : w.statusBar()->findChildren<QLabel*>()) {
        if (!label->isVisible()) continue;
        const QRect at(label->mapTo(w.statusBar(), QPoint(0, 0)), label->size());
        const QString text = label->text();
        const bool givesWay = atTheEnd && label->objectName() == "statusSpeed" && label->toolTip() == text;
        QVERIFY2((givesWay || label->width() >= label->sizeHint().width()) && at.right() < bar,
                 qPrintable(QString("'%1' has %2 of its %3 px, from x = %4 in a bar %5 px wide")
                                .arg(text).arg(label->width()).arg(label->sizeHint().width()).arg(at.x()).arg(bar)));
    }
    qInfo("%s: the message on %lld lines: %s", qPrintable(preset), static_cast<long long>(drawing->shownLines().size()),
          qPrintable(drawing->shownLines().join(" | ")));
}

QTEST_MAIN(TestStatusLine)
#include "test_statusline.moc"
