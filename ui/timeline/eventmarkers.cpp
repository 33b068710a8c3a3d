#include "eventmarkers.h"

#include <qcustomplot.h>

#include <QHelpEvent>
#include <QLocale>
#include <QRegularExpression>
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

// The window's numbers: the locale's decimal separator, no group separator.
QLocale windowLocale() {
    QLocale here;
    here.setNumberOptions(QLocale::OmitGroupSeparator);
    return here;
}

// Between the numbers of a vector, or two assignments: "; " where numbers have decimal commas.
QString apart() { return QLocale().decimalPoint() == QStringLiteral(",") ? QStringLiteral("; ") : QStringLiteral(", "); }

// A number as the window writes it (decimal commas in German), to core's nine digits.
QString localNumber(const QString& text) {
    bool ok = false;
    const double v = text.trimmed().toDouble(&ok);  // core writes the C locale's numbers
    return ok ? windowLocale().toString(v, 'g', 9) : text;
}

// "(0, 1, 0)" as the window writes a vector: "(0; 1; 0)" where the decimal separator is a comma.
QString localVector(const QString& x, const QString& y, const QString& z) {
    return "(" + localNumber(x) + apart() + localNumber(y) + apart() + localNumber(z) + ")";
}

// A value of an assignment: a number, a vector "0,0,-0.002" (as files write it, "(0; 0; -0,002)"
// in German), or a word, as it is. Six digits, as the panel's boxes show them: a slider's
// -0.0020000000000000018 is -0.002.
QString localValue(const QString& value) {
    QStringList shown;
    for (const QString& part : value.split(',')) {
        bool ok = false;
        const double v = part.trimmed().toDouble(&ok);
        if (!ok) return value;
        shown << windowLocale().toString(v, 'g', 6);
    }
    return shown.size() == 1 ? shown.front() : "(" + shown.join(apart()) + ")";
}

// "mu = 0.02, K1 = 0.2": the names as the files and the command line give them, the values the
// window's numbers, one assignment from the next apart as a vector's numbers are.
QString localAssignments(const QString& text) {
    QStringList parts;
    static const QRegularExpression assignment(QStringLiteral("^\\s*([^=]+?) = (.*)$"));
    for (const QString& part : text.split(QStringLiteral(", "))) {
        const QRegularExpressionMatch m = assignment.match(part);
        parts << (m.hasMatch() ? m.captured(1) + " = " + localValue(m.captured(2)) : part);
    }
    return parts.join(apart());
}

}  // namespace

QString eventDetailText(const RunEvent& event) {
    const QString detail = QString::fromStdString(event.detail);
    const auto match = [&](const char* pattern) {
        return QRegularExpression(QString::fromLatin1(pattern)).match(detail);
    };
    static const char* const vector = "\\(([^,]+), ([^,]+), ([^)]+)\\)";
    QRegularExpressionMatch m;
    switch (event.kind) {
    case RunEventKind::Kick:
        m = match((QByteArray("^impulse tau2 = ") + vector + " N m \\(gyro-case frame\\) for (\\S+) s$").constData());
        if (m.hasMatch())
            return EventMarkers::tr("impulse τ₂ = %1 N m (gyro-case frame) for %2 s")
                .arg(localVector(m.captured(1), m.captured(2), m.captured(3)), localNumber(m.captured(4)));
        break;
    case RunEventKind::SetPointStep:
        m = match((QByteArray("^t_d: the desired shell rate steps from ") + vector + " rad/s to zero$").constData());
        if (m.hasMatch())
            return EventMarkers::tr("t_d: the desired shell rate steps from %1 rad/s to zero")
                .arg(localVector(m.captured(1), m.captured(2), m.captured(3)));
        break;
    case RunEventKind::StickToSlip:
        m = match("^\\|lambda_Psi\\| = (\\S+) N reached mu lambda_Phi = (\\S+) N$");
        if (m.hasMatch())
            return EventMarkers::tr("the friction |λΨ| = %1 N reached its limit μ λΦ = %2 N")
                .arg(localNumber(m.captured(1)), localNumber(m.captured(2)));
        m = match("^the stick force \\|lambda_Psi\\| = (\\S+) N would exceed mu lambda_Phi = (\\S+) N$");
        if (m.hasMatch())
            return EventMarkers::tr("the stick force |λΨ| = %1 N would exceed its limit μ λΦ = %2 N")
                .arg(localNumber(m.captured(1)), localNumber(m.captured(2)));
        break;
    case RunEventKind::SlipToStick:
        if (detail == QLatin1String("|Psi| reached zero; the stick force is admissible"))
            return EventMarkers::tr("the slip velocity |Ψ| reached zero; the stick force is admissible");
        break;
    case RunEventKind::ParameterChange:
        m = match("^integrator: (\\S+), rtol (\\S+), atol (\\S+), dt (\\S+)$");
        if (m.hasMatch())
            return EventMarkers::tr("integrator: %1, rtol %2, atol %3, dt %4")
                .arg(m.captured(1), localNumber(m.captured(2)), localNumber(m.captured(3)), localNumber(m.captured(4)));
        m = match("^(parameters|controller|manual-drive): ?(.*)$");
        if (m.hasMatch()) {
            const QString kind = m.captured(1) == "parameters"   ? EventMarkers::tr("parameters")
                                 : m.captured(1) == "controller" ? EventMarkers::tr("controller")
                                                                 : EventMarkers::tr("manual drive");
            return kind + ": " + localAssignments(m.captured(2));
        }
        break;
    case RunEventKind::Branch:
        if (detail == QLatin1String("continued from the kept sample here; the run after it was dropped"))
            return EventMarkers::tr("continued from the kept sample here; the run after it was dropped");
        break;
    case RunEventKind::LiftOff:
        m = match("^lift-off at t = (\\S+) s: the normal force fell to zero");
        if (m.hasMatch())
            return EventMarkers::tr("lift-off at t = %1 s: the normal force fell to zero (the robot would leave the floor, "
                                    "which the model does not cover)")
                .arg(localNumber(m.captured(1)));
        m = match("^lift-off at t = (\\S+) s: the normal force would be (\\S+) N");
        if (m.hasMatch())
            return EventMarkers::tr("lift-off at t = %1 s: the normal force would be %2 N; the model needs the shell on the floor")
                .arg(localNumber(m.captured(1)), localNumber(m.captured(2)));
        break;
    case RunEventKind::Failure: break;
    }
    return detail;
}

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
        lines << tr("t = %1 s: %2 (%3)").arg(QLocale().toString(e.t, 'f', 4), eventKindText(e.kind), eventDetailText(e));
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
