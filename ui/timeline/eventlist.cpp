#include "eventlist.h"

#include "eventmarkers.h"

#include <QEvent>
#include <QFontMetrics>
#include <QHeaderView>
#include <QLabel>
#include <QLocale>
#include <QScreen>
#include <QTableWidget>
#include <QVBoxLayout>

#include <cmath>

namespace gyro::ui {

namespace {

const QSize kEventListSize(720, 420);  // px: the window at the font it is made with

}  // namespace

EventListDialog::EventListDialog(QWidget* parent) : QDialog(parent) {
    setWindowTitle(tr("Events of the run"));
    setObjectName("event-list");
    auto* layout = new QVBoxLayout(this);
    m_count = new QLabel;
    m_table = new QTableWidget(0, 3);
    m_table->setObjectName("event-table");
    m_table->setHorizontalHeaderLabels({tr("t (s)"), tr("kind"), tr("detail")});
    m_table->horizontalHeader()->setStretchLastSection(true);
    m_table->verticalHeader()->hide();
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_table->setSelectionMode(QAbstractItemView::SingleSelection);
    layout->addWidget(m_count);
    layout->addWidget(m_table, 1);
    auto* hint = new QLabel(tr("Click an event to show the run at that instant (the run pauses there)."));
    hint->setWordWrap(true);
    layout->addWidget(hint);
    connect(m_table, &QTableWidget::cellClicked, this, [this](int row, int) {
        if (row >= 0 && row < static_cast<int>(m_events.size())) emit eventChosen(m_events[static_cast<std::size_t>(row)].t);
    });
    m_lineAtStart = QFontMetrics(font()).height();
    resize(kEventListSize);
}

void EventListDialog::changeEvent(QEvent* event) {
    QDialog::changeEvent(event);
    if (event->type() != QEvent::FontChange || m_lineAtStart <= 0) return;
    const int line = QFontMetrics(font()).height();
    m_table->verticalHeader()->setDefaultSectionSize(line + line / 3);
    m_table->resizeColumnToContents(0);  // the time and the kind whole; the detail takes the rest
    m_table->resizeColumnToContents(1);
    const double scale = static_cast<double>(line) / m_lineAtStart;
    QSize size(static_cast<int>(std::lround(kEventListSize.width() * scale)), static_cast<int>(std::lround(kEventListSize.height() * scale)));
    if (const QScreen* screen = this->screen()) size = size.boundedTo(screen->availableGeometry().size() * 0.9);
    resize(size);
}

void EventListDialog::setEvents(const std::vector<RunEvent>& events) {
    if (events.size() == m_events.size() &&
        std::equal(events.begin(), events.end(), m_events.begin(),
                   [](const RunEvent& a, const RunEvent& b) { return a.t == b.t && a.kind == b.kind && a.detail == b.detail; }))
        return;
    m_events = events;
    m_table->setRowCount(static_cast<int>(m_events.size()));
    for (int row = 0; row < static_cast<int>(m_events.size()); ++row) {
        const RunEvent& e = m_events[static_cast<std::size_t>(row)];
        auto* time = new QTableWidgetItem(QLocale().toString(e.t, 'f', 6));
        time->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
        auto* kind = new QTableWidgetItem(eventKindText(e.kind));
        kind->setForeground(eventColour(e.kind));
        m_table->setItem(row, 0, time);
        m_table->setItem(row, 1, kind);
        m_table->setItem(row, 2, new QTableWidgetItem(eventDetailText(e)));
    }
    m_table->resizeColumnsToContents();
    m_count->setText(tr("%n event(s) so far", nullptr, static_cast<int>(m_events.size())));
}

}  // namespace gyro::ui
