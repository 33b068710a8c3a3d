#include "statusline.h"

#include "core/physics/model.h"
#include "ui/widgets/elidedlabel.h"

#include <QLabel>
#include <QLocale>
#include <QStatusBar>
#include <QVBoxLayout>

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
    : QObject(bar), m_bar(bar), m_time(new QLabel), m_speed(new QLabel), m_contact(new QLabel), m_nutation(new QLabel),
      m_precession(new ElidedLabel), m_drift(new QLabel), m_goal(new QLabel) {
    m_precession->setObjectName("statusPrecession");
    m_precession->setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Preferred);  // its text's width where there is room
    m_goal->setObjectName("statusGoal");
    m_goal->hide();
    bar->addPermanentWidget(m_goal);
    // Two lines: nutation over precession (side by side they would not fit 1024 px), the contact
    // over the change of H (beside them, Case 3's precession line would not fit 1600 px).
    for (QWidget* l : std::initializer_list<QWidget*>{m_time, m_speed, twoLines(m_contact, m_drift), twoLines(m_nutation, m_precession)})
        bar->addPermanentWidget(l);
}

void StatusLine::show(const Snapshot& s, double shownTime, const QString& speed, const Sample& shown, double measuredNutation,
                      const QString& precession) {
    m_time->setText(tr("t = %1 s").arg(number(shownTime, 'f', 2)));
    m_speed->setText(speed);
    m_contact->setText(tr("%1, normal force %2 N")
                           .arg(shown.slipping ? tr("<b style='color:#c00'>SLIP</b>") : tr("stick"))
                           .arg(number(shown.contact.normalForce, 'f', 2)));
    const double theory = nutationPeriodEstimate(s.parameters);
    m_nutation->setText(tr("nutation period: theory %1 s, measured %2")
                            .arg(std::isfinite(theory) ? number(theory, 'f', 4) : QString("-"),
                                 std::isfinite(measuredNutation) ? number(measuredNutation, 'f', 4) + " s" : QString("-")));
    m_precession->setFullText(precession);
    m_drift->setText(tr("H change since start %1 (relative)").arg(number(s.hDriftRelative, 'e', 1)));
}

void StatusLine::showLive(bool live) {
    m_time->setVisible(live);
    m_contact->setVisible(live);
}

void StatusLine::showGoal(const QString& text) {
    if (text != m_goal->text()) m_goal->setText(text);
    m_goal->setVisible(!text.isEmpty());
}

void StatusLine::showRunNote(const QString& text) {
    m_runNote = text;
    m_bar->showMessage(text, 10000);
}

void StatusLine::clearRunNote() {
    if (!m_runNote.isEmpty() && m_bar->currentMessage() == m_runNote) m_bar->clearMessage();
    m_runNote.clear();
}

std::vector<QWidget*> StatusLine::detailLines() const { return {m_nutation, m_drift}; }

}  // namespace gyro::ui
