#include "eventmarkers.h"

#include <qcustomplot.h>

#include <QHelpEvent>
#include <QLocale>
#include <QToolTip>

#include <algorithm>

namespace gyro::ui {

namespace {

constexpr std::size_t kMaxMarkers = 400;  // per plot and drawing: more in one window are thinned
constexpr int kTooltipPixels = 4;

QCPItemStraightLine* verticalLine(QCustomPlot* plot, const QPen& pen, const char* name) {
    auto* line = new QCPItemStraightLine(plot);
    line->setObjectName(name);
    line->setPen(pen);
    line->setSelectable(false);
    line->setClipToAxisRect(true);
    line->setVisible(false);
    return line;
}

void putAt(QCPItemStraightLine* line, double t) {
    line->point1->setCoords(t, 0);
    line->point2->setCoords(t, 1);
}

}  // namespace

QString eventKindText(RunEventKind kind) {
    switch (kind) {
    case RunEventKind::Kick: return EventMarkers::tr("kick");
    case RunEventKind::StickToSlip: return EventMarkers::tr("stick to slip");
    case RunEventKind::SlipToStick: return EventMarkers::tr("slip to stick");
    case RunEventKind::SetPointStep: return EventMarkers::tr("t_d (set-point step)");
    case RunEventKind::ParameterChange: return EventMarkers::tr("parameter change");
    case RunEventKind::Branch: return EventMarkers::tr("branch");
    case RunEventKind::LiftOff: return EventMarkers::tr("lift-off");
    case RunEventKind::Failure: return EventMarkers::tr("stop");
    }
    return {};
}

QColor eventColour(RunEventKind kind) {
    switch (kind) {
    case RunEventKind::Kick: return QColor(220, 120, 0);
    case RunEventKind::StickToSlip: return QColor(200, 30, 30);
    case RunEventKind::SlipToStick: return QColor(30, 140, 60);
    case RunEventKind::SetPointStep: return QColor(30, 80, 200);
    case RunEventKind::ParameterChange: return QColor(120, 120, 120);
    case RunEventKind::Branch: return QColor(140, 60, 190);
    case RunEventKind::LiftOff:
    case RunEventKind::Failure: return QColor(0, 0, 0);
    }
    return Qt::black;
}

EventMarkers::EventMarkers(const std::vector<QCustomPlot*>& timePlots, QObject* parent) : QObject(parent) {
    for (QCustomPlot* plot : timePlots) {
        m_plots.push_back({plot, {}, verticalLine(plot, QPen(QColor(20, 20, 20), 1.5), "timeline-cursor")});
        plot->installEventFilter(this);
    }
}

void EventMarkers::setEvents(std::vector<RunEvent> events) { m_events = std::move(events); }

void EventMarkers::clear() {
    m_events.clear();
    for (PlotItems& p : m_plots)
        for (QCPItemStraightLine* line : p.pool) line->setVisible(false);
}

void EventMarkers::setCursor(double t) {
    m_cursor = t;
    for (PlotItems& p : m_plots) {
        p.cursor->setVisible(std::isfinite(t));
        if (std::isfinite(t)) putAt(p.cursor, t);
        p.plot->replot(QCustomPlot::rpQueuedReplot);
    }
}

void EventMarkers::place(std::size_t k, double from, double to) {
    if (k >= m_plots.size()) return;
    PlotItems& p = m_plots[k];
    const auto earlier = [](const RunEvent& e, double t) { return e.t < t; };
    const auto begin = std::lower_bound(m_events.begin(), m_events.end(), from, earlier);
    const auto end = std::upper_bound(m_events.begin(), m_events.end(), to,
                                      [](double t, const RunEvent& e) { return t < e.t; });
    const auto count = static_cast<std::size_t>(end - begin);
    const std::size_t stride = std::max<std::size_t>(1, (count + kMaxMarkers - 1) / kMaxMarkers);
    std::size_t used = 0;
    for (std::size_t i = 0; i < count; i += stride) {
        const RunEvent& e = *(begin + static_cast<std::ptrdiff_t>(i));
        if (used == p.pool.size()) p.pool.push_back(verticalLine(p.plot, QPen(), "event-marker"));
        QCPItemStraightLine* line = p.pool[used++];
        QColor c = eventColour(e.kind);
        c.setAlpha(150);
        line->setPen(QPen(c, 1.0, e.kind == RunEventKind::ParameterChange ? Qt::DashLine : Qt::SolidLine));
        putAt(line, e.t);
        line->setVisible(true);
    }
    for (std::size_t i = used; i < p.pool.size(); ++i) p.pool[i]->setVisible(false);
}

QString EventMarkers::describeNear(std::size_t k, int x) const {
    if (k >= m_plots.size()) return {};
    const QCPAxis* axis = m_plots[k].plot->xAxis;
    const double lo = axis->pixelToCoord(x - kTooltipPixels), hi = axis->pixelToCoord(x + kTooltipPixels);
    QStringList lines;
    for (const RunEvent& e : m_events) {
        if (e.t < lo || e.t > hi) continue;
        if (lines.size() == 8) {
            lines << tr("... and more");
            break;
        }
        lines << tr("t = %1 s: %2 (%3)").arg(QLocale().toString(e.t, 'f', 4), eventKindText(e.kind), QString::fromStdString(e.detail));
    }
    return lines.join('\n');
}

bool EventMarkers::eventFilter(QObject* watched, QEvent* event) {
    if (event->type() == QEvent::ToolTip) {
        for (std::size_t k = 0; k < m_plots.size(); ++k) {
            if (watched != m_plots[k].plot) continue;
            auto* help = static_cast<QHelpEvent*>(event);
            const QString text = m_plots[k].plot->axisRect()->rect().contains(help->pos()) ? describeNear(k, help->pos().x()) : QString();
            if (text.isEmpty()) QToolTip::hideText();
            else QToolTip::showText(help->globalPos(), text, m_plots[k].plot);
            return true;
        }
    }
    return QObject::eventFilter(watched, event);
}

}  // namespace gyro::ui
