// The window in German: started with LANG=de_DE.UTF-8 (CTest sets it), the translators that
// the program installs put every menu, control and plot title into German, and no English text
// is left on the window that a German user reads.
#include "windowsupport.h"

#include "core/physics/events.h"
#include "ui/simulation/simulationworker.h"
#include "ui/timeline/eventmarkers.h"
#include "ui/window/presentation.h"
#include "ui/widgets/elidedlabel.h"
#include "ui/widgets/parameterpanel.h"
#include "ui/widgets/statusmessage.h"
#include "ui/widgets/translation.h"

#include <QDoubleSpinBox>
#include <QAbstractButton>
#include <QComboBox>
#include <QDockWidget>
#include <QSettings>
#include <QTemporaryDir>
#include <QTextDocumentFragment>
#include <QStatusBar>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QMenuBar>
#include <QRegularExpression>
#include <QScrollArea>
#include <QScrollBar>
#include <QTranslator>
#include <qcustomplot.h>

#include <clocale>
#include <set>

using namespace gyro;

namespace {

// The window as a 1366x768 laptop shows it (its frame and panel below the screen's 768), after
// `frames` frames of the run.
bool showAtTheLabLaptop(ui::MainWindow& w, int frames) {
    w.resize(1366, 740);
    w.show();
    return QTest::qWaitForWindowExposed(&w) && QTest::qWaitFor([&] { return w.framesHandled() >= frames; }, 10000);
}

// Every text the window shows: menus and their items, labels, buttons, group titles, combo
// box items and tooltips, and the plots' titles and axis labels.
std::set<QString> shownTexts(ui::MainWindow& w) {
    // Some texts (the preset's description, the status) come with the simulation's first frames.
    if (!QTest::qWaitFor([&] { return w.framesHandled() >= 3; }, 10000)) return {};
    std::set<QString> texts;
    const auto add = [&](const QString& t) {
        if (!t.trimmed().isEmpty()) texts.insert(t);
    };
    for (QAction* a : w.findChildren<QAction*>()) {
        add(a->text());
        add(a->toolTip() == QString(a->text()).remove('&') ? QString() : a->toolTip());
    }
    for (QLabel* l : w.findChildren<QLabel*>()) add(l->text());
    for (QAbstractButton* b : w.findChildren<QAbstractButton*>()) add(b->text());
    for (QGroupBox* g : w.findChildren<QGroupBox*>()) add(g->title());
    for (QComboBox* c : w.findChildren<QComboBox*>())
        for (int i = 0; i < c->count(); ++i) add(c->itemText(i));
    for (QWidget* widget : w.findChildren<QWidget*>()) add(widget->toolTip());
    for (QCustomPlot* plot : w.findChildren<QCustomPlot*>()) {
        for (int i = 0; i < plot->plotLayout()->elementCount(); ++i)
            if (auto* t = qobject_cast<QCPTextElement*>(plot->plotLayout()->elementAt(i))) add(t->text());
        add(plot->xAxis->label());
        add(plot->yAxis->label());
        for (int i = 0; i < plot->graphCount(); ++i) add(plot->graph(i)->name());
    }
    add(w.windowTitle());
    return texts;
}

// Words that are the same in both languages: symbols, names and units.
bool sameInBothLanguages(const QString& text) {
    static const QRegularExpression word(QStringLiteral("[A-Za-z]{4,}"));
    QString t = text;
    t.remove(QRegularExpression(QStringLiteral("<[^>]*>|&[a-z#0-9]+;")));  // markup and entities
    for (const char* same : {"gyrosphere", "Simulation", "Pause", "Dormand", "Prince", "Cash", "Karp", "Runge",
                             "Kutta", "Fehlberg", "Bulirsch", "Stoer", "rtol", "atol", "rk4", "rkck54", "dopri5", "Hz", "rad",
                             "Integrator", "Export", "normal", "Reset", "SVG", "PNG", "CSV", "JSON"})
        t.remove(QString::fromLatin1(same), Qt::CaseInsensitive);
    return !word.match(t).hasMatch();
}

}  // namespace

class TestTranslation : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void menusAreGerman();
    void controlsAndPlotsAreGerman();
    void noEnglishIsLeft();
    void helpListsEveryKey();
    void panelWidthsFitTheLanguage();
    void parameterTooltipsSayTheirRangeInGerman();
    void theEndNoteNamesTheCaseInGerman();
    void theWaypointsBoxWritesGermanNumbers();
    void theEventsSpeakGerman();
    void theStatusLineFitsTheLabLaptop();
    void everyParameterRowIsWholeAtTheLabLaptop();

private:
    std::set<QString> m_english;
};

void TestTranslation::initTestCase() {
    // As the program does after making its application (app/window/gui.cpp, keepNumbersInCLocale): the
    // application took LC_NUMERIC from LANG, and under de_DE strtod would stop at the point of 0.015.
    std::setlocale(LC_NUMERIC, "C");
    QCOMPARE(QLocale().language(), QLocale::German);  // LANG=de_DE.UTF-8, from CTest
    ui::MainWindow english(test::presetOptions("case1"));
    m_english = shownTexts(english);
    QVERIFY(m_english.count(QStringLiteral("&File")) == 1);  // the comparison below means something
    QCOMPARE(ui::installTranslators(*QCoreApplication::instance()), QStringList{QStringLiteral("de_DE")});
}

void TestTranslation::menusAreGerman() {
    ui::MainWindow w(test::presetOptions("case1"));
    QStringList titles;
    for (QAction* a : w.menuBar()->actions()) titles << a->text();
    QCOMPARE(titles, (QStringList{"&Datei", "&Bearbeiten", "&Voreinstellungen", "&Simulation", "&Regler", "&Ansicht", "&Hilfe"}));
    const auto texts = shownTexts(w);
    for (const char* item : {"Sitzung öffnen...", "Daten exportieren: ganzer Lauf...", "Rückgängig", "Ansicht zurücksetzen",
                             "Diesen Lauf als Referenz anheften", "Über gyrosphere"})
        QVERIFY2(texts.count(QString::fromUtf8(item)) == 1, item);
}

void TestTranslation::controlsAndPlotsAreGerman() {
    ui::MainWindow w(test::presetOptions("case1"));
    const auto texts = shownTexts(w);
    // A preset's title, a parameter's words, a plot's title and a legend entry: texts that come
    // from the physics' tables and the shipped presets, not from the window's own code.
    for (const char* t : {"Fall 1: Impuls, idealer Roboter", "Freies Spiel", "Lage des Mittelpunkts",
                          "Neigung η der Kreiselachse", "Energie", "Geschwindigkeitsregelung (Regler 2)",
                          "so schnell wie möglich", "Reibung"})
        QVERIFY2(texts.count(QString::fromUtf8(t)) == 1, t);
    const ParamSpec* mu = findParameter("mu");
    QVERIFY(mu);
    QCOMPARE(ui::parameterWords(*mu), QString::fromUtf8("Haftreibungskoeffizient"));
    QVERIFY(ui::parameterDescription(*mu).startsWith(QString::fromUtf8("Haftreibungskoeffizient des Kontakts")));
    bool labelled = false;
    for (QLabel* l : w.findChildren<QLabel*>()) labelled = labelled || l->text().contains("Haftreibungskoeffizient");
    QVERIFY2(labelled, "the parameter panel names mu in German");
    for (const auto& preset : presets()) QVERIFY2(ui::presetLookFor(preset) != QString::fromStdString(preset.lookFor), preset.name.c_str());
}

void TestTranslation::noEnglishIsLeft() {
    ui::MainWindow w(test::presetOptions("case1"));
    QStringList left;
    for (const QString& t : shownTexts(w))
        if (m_english.count(t) && !sameInBothLanguages(t)) left << t;
    QVERIFY2(left.isEmpty(), qPrintable("English on the German window: " + left.join(" | ")));
}

void TestTranslation::helpListsEveryKey() {
    // The help page in German lists the same keys as in English (it is made from the actions).
    ui::MainWindow w(test::presetOptions("case1"));
    const QStringList missing = test::keysMissingFromHelp(
        w, {"play-pause", "continue-past-end", "step", "back-one-sample", "back-one-second", "forward-one-second",
            "continue-from-here", "reset", "kick", "presentation", "show-controls", "zoom-in", "zoom-out"});
    QVERIFY2(missing.isEmpty(), qPrintable("the German help leaves out " + missing.join(", ")));
    const QString help = w.helpHtml();
    for (const char* german : {"<h3>Tasten</h3>", "Ansicht &gt; Ereignisse...", "Handsteuerung", "Voreinstellungen"})
        QVERIFY2(help.contains(QString::fromUtf8(german)), german);
    QVERIFY2(!help.contains("Keys") && !help.contains("one kept sample back"), qPrintable(help.left(400)));
}

void TestTranslation::panelWidthsFitTheLanguage() {
    // The controls panel is as wide as its German rows need (no horizontal scroll bar, no box
    // cut), and the remembered layout of a window in another language (laid out for English
    // words) is not restored in German; the layout of a German window is.
    QTemporaryDir home;
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, home.path());
    QCoreApplication::setOrganizationName("gyrosphere-test");
    QCoreApplication::setApplicationName("translation");
    ui::WindowOptions options = test::presetOptions("case1");
    options.useSettings = true;
    QByteArray hiddenPanel;
    {
        ui::MainWindow w(options);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        auto* scroll = w.findChild<QDockWidget*>("controls")->findChild<QScrollArea*>();
        QTRY_VERIFY(scroll->viewport()->width() > 0);
        QVERIFY2(scroll->widget()->minimumSizeHint().width() <= scroll->viewport()->width(),
                 qPrintable(QString("the panel's rows need %1 px, it shows %2")
                                .arg(scroll->widget()->minimumSizeHint().width())
                                .arg(scroll->viewport()->width())));
        QVERIFY(!scroll->horizontalScrollBar()->isVisible());
        w.findChild<QDockWidget*>("controls")->hide();
        hiddenPanel = w.saveState();
    }
    for (const char* language : {"en_US", "de_DE"}) {
        {
            QSettings settings;
            settings.setValue("window/state", hiddenPanel);
            settings.setValue("window/stateLanguage", QString::fromLatin1(language));
        }
        ui::MainWindow w(options);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        const bool restored = QByteArray(language) == "de_DE";
        QCOMPARE(w.findChild<QDockWidget*>("controls")->isVisible(), !restored);
    }
}

// A row's tooltip says what is allowed in German, with the window's decimal commas: mu's box
// takes 0 to 10, its slider spans 0 to 1.5.
void TestTranslation::parameterTooltipsSayTheirRangeInGerman() {
    ui::MainWindow w(test::presetOptions("case2"));
    auto* spin = w.findChild<QDoubleSpinBox*>("param-mu");
    QVERIFY(spin);
    const QString tip = QTextDocumentFragment::fromHtml(spin->parentWidget()->toolTip()).toPlainText();
    QVERIFY2(tip.contains("eine Zahl von 0 bis 10") && tip.contains("von 0 bis 1,5"), qPrintable(tip));
    QVERIFY2(!tip.contains("a number") && !tip.contains("1.5"), qPrintable(tip));
}

void TestTranslation::theEndNoteNamesTheCaseInGerman() {
    // Case 2 run to its end (10 s): the note names the case as the preset menu does, "Fall 2".
    ui::SimulationWorker worker(presetParameters(*findPreset("case2")), "case2", SimulationSettings{});
    worker.setLockstep(true);
    worker.stepTo(10.0);
    ui::Snapshot s;
    QVERIFY(worker.takeSnapshot(s));
    QCOMPARE(s.endNote, QString("Ende von Fall 2 (10 s)"));
}

void TestTranslation::theWaypointsBoxWritesGermanNumbers() {
    // case3-goal's waypoints in the German window: "(0,5; 0) (0,5; 0,5) ..." as every box writes
    // its numbers (it showed the files' "0.5,0; 0.5,0.5; ..."); typed so, they are taken; the
    // files' own form pasted in is taken too; a word where a number goes is refused and named.
    ui::MainWindow w(test::presetOptions("case3-goal"));
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    auto* box = w.findChild<QLineEdit*>("param-waypoints");
    QVERIFY(box);
    QTRY_COMPARE(box->text(), QString("(0,5; 0) (0,5; 0,5) (0; 0,5) (0; 0)"));
    QCOMPARE(box->placeholderText(), QString("(x; y) (x; y) ..."));
    const auto type = [&](const QString& text) {
        box->setText(text);
        emit box->editingFinished();
    };
    const auto points = [&] { return w.worker()->currentParameters().waypoints.points; };
    type("(1; 0,25)  (0,5;0,5)");
    QTRY_COMPARE(points().size(), std::size_t(2));
    QCOMPARE(points()[0], Vec3(1, 0.25, 0));
    QCOMPARE(points()[1], Vec3(0.5, 0.5, 0));
    QTRY_COMPARE(box->text(), QString("(1; 0,25) (0,5; 0,5)"));
    type("0.2,0.1;0.3,0.4");
    QTRY_COMPARE(points().size(), std::size_t(2));
    QTRY_COMPARE(points()[0], Vec3(0.2, 0.1, 0));
    QTRY_COMPARE(box->text(), QString("(0,2; 0,1) (0,3; 0,4)"));
    type("(1; zwei)");
    QTest::qWait(100);
    QCOMPARE(points()[0], Vec3(0.2, 0.1, 0));
    QString refusal;
    for (QLabel* l : w.findChildren<QLabel*>())
        if (l->isVisible() && l->text().contains("(1; zwei)")) refusal = l->text();
    QVERIFY2(refusal.contains("(0,2; 0,1) (0,3; 0,4)") && refusal.contains("erlaubt: 1 bis 64 Punkte (x; y)"),
             qPrintable("the refusal names the text, what is allowed in the box's form and the points in force: " + refusal));
    QVERIFY2(!refusal.contains("parameter waypoints") && !refusal.contains("separated"), qPrintable(refusal));
    // A point as a Ctrl+Shift+click gives it, to the micrometre in the box; the box left as it
    // is shown changes nothing.
    type("(0,1559966802597046; -0,3340979218482971)");
    QTRY_COMPARE(box->text(), QString("(0,155997; -0,334098)"));
    const Vec3 clicked(0.1559966802597046, -0.3340979218482971, 0);
    QTRY_VERIFY((points()[0] - clicked).norm() < 1e-12);
    emit box->editingFinished();
    QTest::qWait(100);
    QVERIFY2((points()[0] - clicked).norm() < 1e-12, "the box as shown changed the point to its micrometres");
}

void TestTranslation::theEventsSpeakGerman() {
    // Case 2 slipping (mu = 0.02, mu' = 0.01), K1 changed at 1 s, run past its t_d at 5 s: View >
    // Events and the markers' tooltips give each detail in German with decimal commas (they
    // were the program's English, "t_d: the desired shell rate steps from (0, 1, 0) rad/s to zero").
    Parameters p = presetParameters(*findPreset("case2"));
    p.mu = 0.02;
    p.mu_k = 0.01;
    ui::SimulationWorker worker(p, "case2", SimulationSettings{});
    worker.setLockstep(true);
    worker.stepTo(1.0);
    p.K1 = 0.25;
    p.R1 = Vec3(0, 0, -0.0020000000000000018);  // a slider's step
    worker.applyEdit(p);
    worker.stepTo(6.0);
    const std::vector<RunEvent> events = runEvents(worker.sessionRecord(), worker.eventLog(), 6.0);
    std::set<RunEventKind> kinds;
    QStringList english;
    for (const RunEvent& e : events) {
        kinds.insert(e.kind);
        const QString shown = ui::eventDetailText(e);
        static const QRegularExpression words("\\b(the|reached|steps|would|exceed|zero|impulse|for)\\b");
        static const QRegularExpression pointNumber("\\d\\.\\d");
        if (words.match(shown).hasMatch() || pointNumber.match(shown).hasMatch())
            english << QString("%1 (%2)").arg(shown, QString::fromStdString(e.detail));
    }
    for (RunEventKind k : {RunEventKind::StickToSlip, RunEventKind::SlipToStick, RunEventKind::SetPointStep, RunEventKind::ParameterChange})
        QVERIFY2(kinds.count(k), qPrintable(ui::eventKindText(k)));
    QVERIFY2(english.isEmpty(), qPrintable(english.join("; ")));
    for (const RunEvent& e : events) {
        if (e.kind == RunEventKind::SetPointStep)
            QCOMPARE(ui::eventDetailText(e), QString("t_d: die Soll-Drehrate der Schale springt von (0; 1; 0) rad/s auf null"));
        if (e.kind == RunEventKind::ParameterChange) QCOMPARE(ui::eventDetailText(e), QString("Parameter: R1 = (0; 0; -0,002); K1 = 0,25"));
    }
    qInfo("%zu events, e.g. '%s'", events.size(), qPrintable(ui::eventDetailText(events.front())));
}

void TestTranslation::theStatusLineFitsTheLabLaptop() {
    // A 1366x768 laptop in German, Case 3 (the longest precession line: both reasons the
    // estimate does not apply): no label of the status line runs past its room. A label too
    // long for it shows an ellipsis and keeps its whole text as its tooltip. A message (pinning
    // the run) keeps room for its words: the read-outs had left it 40 px ("Angehef…").
    ui::MainWindow w(test::presetOptions("case3"));
    QVERIFY(showAtTheLabLaptop(w, 5));
    const auto cutLabels = [&] {
        QStringList cut;
        for (QLabel* l : w.statusBar()->findChildren<QLabel*>()) {
            if (!l->isVisible() || l->text().isEmpty()) continue;
            const QString plain = QTextDocumentFragment::fromHtml(l->text()).toPlainText();
            const int needs = l->fontMetrics().horizontalAdvance(plain);
            const QRect at(l->mapTo(&w, QPoint(0, 0)), l->size());
            const bool elides = dynamic_cast<ui::ElidedLabel*>(l) != nullptr;
            if (at.right() > w.width()) cut << QString("'%1' ends at %2 of %3 px").arg(plain).arg(at.right()).arg(w.width());
            else if (needs > l->contentsRect().width() && !(elides && l->toolTip() == l->text()))
                cut << QString("'%1' needs %2 px, has %3").arg(plain).arg(needs).arg(l->contentsRect().width());
        }
        return cut;
    };
    QTest::qWait(200);
    QStringList cut = cutLabels();
    QVERIFY2(cut.isEmpty(), qPrintable(cut.join("; ")));
    auto* precession = w.statusBar()->findChild<QLabel*>("statusPrecession");
    QVERIFY(precession && precession->text().startsWith(QString::fromUtf8("Präzession")));
    w.pinReference();
    const QString message = w.statusBar()->currentMessage();
    QVERIFY2(message.startsWith("Angeheftet"), qPrintable(message));
    QTest::qWait(200);
    auto* drawing = w.statusBar()->findChild<ui::StatusMessageDrawing*>();
    QVERIFY(drawing);
    const QString shown = drawing->shownLines().join(' ').remove(QChar(0x2026));
    QVERIFY2(shown.size() >= 40, qPrintable(QString("%1 of the message's %2 characters shown: %3")
                                                 .arg(shown.size()).arg(message.size()).arg(drawing->shownLines().join(" | "))));
    cut = cutLabels();
    QVERIFY2(cut.isEmpty(), qPrintable("with the message: " + cut.join("; ")));
    qInfo("the message: %s", qPrintable(drawing->shownLines().join(" | ")));
}

void TestTranslation::everyParameterRowIsWholeAtTheLabLaptop() {
    // A 1366x768 laptop in German: every row of the controls panel shows its words and unit
    // whole. Each label's text is laid out at the width it is shown with, and needs no more
    // height than it is given and no word wider than that width; again after a larger text
    // size (Ctrl +), which changes the rows' fonts and not their widths.
    ui::MainWindow w(test::presetOptions("case3"));
    QVERIFY(showAtTheLabLaptop(w, 3));
    auto* scroll = w.findChild<QDockWidget*>("controls")->findChild<QScrollArea*>();
    QVERIFY(scroll && scroll->widget());
    const auto cutRows = [&] {
        QStringList cut;
        int rows = 0;
        for (QLabel* l : scroll->widget()->findChildren<QLabel*>()) {
            if (!l->isVisible() || l->text().isEmpty()) continue;
            ++rows;
            const QString plain = QTextDocumentFragment::fromHtml(l->text()).toPlainText().simplified();
            const int width = l->contentsRect().width();
            const int needs = l->wordWrap() ? l->heightForWidth(l->width()) : l->sizeHint().height();
            int widestWord = 0;
            for (const QString& word : plain.split(' ', Qt::SkipEmptyParts))
                widestWord = std::max(widestWord, l->fontMetrics().horizontalAdvance(word));
            if (needs > l->height() || widestWord > width ||
                (!l->wordWrap() && l->fontMetrics().horizontalAdvance(plain) > width))
                cut << QString("'%1' needs %2 px high (widest word %3 px), shown %4x%5")
                           .arg(plain).arg(needs).arg(widestWord).arg(width).arg(l->height());
        }
        if (rows < 30) cut << QString("only %1 labels in the panel").arg(rows);
        return cut;
    };
    QTest::qWait(100);
    QStringList cut = cutRows();
    QVERIFY2(cut.isEmpty(), qPrintable(cut.join("; ")));
    w.presentation()->zoomBy(1);
    QTest::qWait(100);
    cut = cutRows();
    QVERIFY2(cut.isEmpty(), qPrintable("after Ctrl +: " + cut.join("; ")));
}

QTEST_MAIN(TestTranslation)
#include "test_translation.moc"
