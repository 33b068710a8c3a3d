#include "statusline.h"

#include "core/physics/model.h"
#include "ui/widgets/elidedlabel.h"
#include "ui/widgets/statusmessage.h"

#include <QEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QSizeGrip>
#include <QStatusBar>
#include <QStyle>
#include <QVBoxLayout>

#include <algorithm>
#include <array>
#include <cmath>

namespace gyro::ui {

namespace {

QString number(double v, char format, int precision) { return QLocale().toString(v, format, precision); }

// Two labels one above the other, in the space of one.
QWidget* twoLines(QWidget* upper, QWidget* lower) {
    auto* both = new QWidget;
    auto* lines = new QVBoxLayout(both);
    lines->setContentsMargins(0, 0, 0, 0);
    lines->setSpacing(0);
    lines->addWidget(upper);
    lines->addWidget(lower);
    return both;
}

}  // namespace

StatusLine::StatusLine(QStatusBar* bar)
    : QObject(bar), m_bar(bar), m_time(new QLabel), m_speed(new ElidedLabel), m_contact(new QLabel),
      m_nutation(new ElidedLabel), m_precession(new ElidedLabel), m_drift(new ElidedLabel), m_goal(new QLabel) {
    m_time->setObjectName("statusTime");
    m_speed->setObjectName("statusSpeed");
    m_contact->setObjectName("statusContact");
    m_nutation->setObjectName("statusNutation");
    m_precession->setObjectName("statusPrecession");
    m_drift->setObjectName("statusDrift");
    m_goal->setObjectName("statusGoal");
    for (ElidedLabel* l : {m_speed, m_nutation, m_precession, m_drift})
        l->setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Preferred);  // its text's width where there is room
    m_goal->hide();
    // Other parts' read-outs (addReadout) first, in a row of their own.
    m_readouts = new QWidget;
    auto* readouts = new QHBoxLayout(m_readouts);
    readouts->setContentsMargins(0, 0, 0, 0);
    m_readouts->hide();
    bar->addPermanentWidget(m_readouts);
    bar->addPermanentWidget(m_goal);
    // Two lines: nutation over precession (side by side they would not fit 1024 px), the contact
    // over the change of H (beside them, Case 3's precession line would not fit 1600 px).
    m_contactLines = twoLines(m_contact, m_drift);
    m_gyroLines = twoLines(m_nutation, m_precession);
    for (QWidget* l : std::initializer_list<QWidget*>{m_time, m_speed, m_contactLines, m_gyroLines}) bar->addPermanentWidget(l);
    m_drawing = StatusMessageDrawing::install(bar);
    bar->installEventFilter(this);
    connect(bar, &QStatusBar::messageChanged, this, &StatusLine::fit);
}

void StatusLine::addReadout(QWidget* readout) {
    m_readouts->layout()->addWidget(readout);
    m_readouts->show();
    fit();
}

bool StatusLine::eventFilter(QObject* watched, QEvent* event) {
    if (watched == m_bar && (event->type() == QEvent::Resize || event->type() == QEvent::FontChange)) fit();
    return false;
}

int StatusLine::messageRoom() const {
    const QString message = m_bar->currentMessage();
    if (message.isEmpty()) return 0;
    const int beside = 6 + m_drawing->gap();  // where the message starts, and its gap before the labels
    const QFontMetrics metrics(m_bar->font());
    // Wrapped onto the bar's lines (StatusMessageDrawing), a fifth more for the words' ends.
    const int lines = std::max(1, m_bar->height() / metrics.lineSpacing());
    const int needs = metrics.horizontalAdvance(message) * 6 / (5 * lines) + 2 * metrics.averageCharWidth();
    return beside + std::min(needs, 22 * metrics.averageCharWidth());
}

void StatusLine::fit() {
    // The read-outs that give way, each from the least it shows (the contact and the nutation
    // period whole, the speed's words up to 24 characters: "paused (speed 1x)", "end of Case 2
    // (10 s)..."; a few characters of the change of H) to its text's width.
    struct Share {
        QWidget* widget;
        int weight;  // the gyro's lines (the lesson's numbers) take twice a share
        int least = 0;
        int natural = 0;
        int given = 0;
    };
    const int few = 8 * QFontMetrics(m_bar->font()).averageCharWidth();
    std::array<Share, 3> shares{{{m_speed, 1}, {m_contactLines, 1}, {m_gyroLines, 2}}};
    for (Share& s : shares) {
        s.natural = s.widget->sizeHint().width();
        s.least = std::min(s.natural, few);
    }
    // The contact and the nutation period are shown whole: the precession gives way before them.
    const auto wholeLine = [](const QWidget* line, const QWidget* in) {
        return line->isHidden() ? 0 : line->sizeHint().width() + in->contentsMargins().left() + in->contentsMargins().right();
    };
    shares[0].least = std::min(shares[0].natural, 3 * few);
    shares[1].least = std::min(shares[1].natural, std::max(shares[1].least, wholeLine(m_contact, m_contactLines)));
    shares[2].least = std::min(shares[2].natural, std::max(shares[2].least, wholeLine(m_nutation, m_gyroLines)));
    // What is left of the bar after the message's room, the read-outs shown whole, the size grip
    // and the row's spacing (one between two widgets, one at each end).
    const int spacing = std::max(6, m_bar->style()->pixelMetric(QStyle::PM_LayoutHorizontalSpacing));
    int left = m_bar->width() - messageRoom() - 4 * spacing - 8;
    for (QWidget* whole : {m_readouts, static_cast<QWidget*>(m_time), static_cast<QWidget*>(m_goal)})
        if (!whole->isHidden()) left -= whole->sizeHint().width() + spacing;
    if (const auto* grip = m_bar->findChild<QSizeGrip*>(); grip != nullptr && !grip->isHidden()) left -= grip->width();
    for (Share& s : shares) {
        s.given = s.least;
        left -= s.least;
    }
    // The rest shared out by weight, none given more than its text's width: those that want
    // least for their share are whole first, the rest shared among the others.
    std::array<Share*, 3> byWant{&shares[0], &shares[1], &shares[2]};
    std::sort(byWant.begin(), byWant.end(), [](const Share* a, const Share* b) {
        return (a->natural - a->least) * b->weight < (b->natural - b->least) * a->weight;
    });
    int weights = 0;
    for (const Share& s : shares) weights += s.weight;
    for (Share* s : byWant) {
        const int more = std::min(std::max(0, left) * s->weight / weights, s->natural - s->least);
        s->given += more;
        left -= more;
        weights -= s->weight;
    }
    for (const Share& s : shares) s.widget->setMaximumWidth(s.given >= s.natural ? QWIDGETSIZE_MAX : s.given);
}

void StatusLine::show(const Snapshot& s, double shownTime, const QString& speed, const Sample& shown, double measuredNutation,
                      const QString& precession) {
    m_time->setText(tr("t = %1 s").arg(number(shownTime, 'f', 2)));
    m_speed->setFullText(speed, !s.running ? s.endNote : QString());  // where it does not fit, "end of Case 1 (10 s)..."
    m_contact->setText(tr("%1, normal force %2 N")
                           .arg(shown.slipping ? tr("<b style='color:#c00'>SLIP</b>") : tr("stick"))
                           .arg(number(shown.contact.normalForce, 'f', 2)));
    const double theory = nutationPeriodEstimate(s.parameters);
    m_nutation->setFullText(tr("nutation period: theory %1 s, measured %2")
                            .arg(std::isfinite(theory) ? number(theory, 'f', 4) : QString("-"),
                                 std::isfinite(measuredNutation) ? number(measuredNutation, 'f', 4) + " s" : QString("-")));
    m_precession->setFullText(precession);
    m_drift->setFullText(tr("H change since start %1 (relative)").arg(number(s.hDriftRelative, 'e', 1)));
    fit();
}

void StatusLine::showLive(bool live) {
    if (m_time->isHidden() != live) return;
    m_time->setVisible(live);
    m_contact->setVisible(live);
    fit();
}

// Each frame, after show(): the bar is shared out again only when the goal's words change.
void StatusLine::showGoal(const QString& text) {
    if (text == m_goal->text() && m_goal->isHidden() == text.isEmpty()) return;
    m_goal->setText(text);
    m_goal->setVisible(!text.isEmpty());
    fit();
}

void StatusLine::showRunNote(const QString& text) {
    m_runNote = text;
    m_bar->showMessage(text, 10000);
}

void StatusLine::clearRunNote() {
    if (!m_runNote.isEmpty() && m_bar->currentMessage() == m_runNote) m_bar->clearMessage();
    m_runNote.clear();
}

// The nutation period and the precession stay: they are the lesson's numbers.
std::vector<QWidget*> StatusLine::detailLines() const { return {m_drift}; }

}  // namespace gyro::ui
