// Event markers and the timeline's cursor on the time plots: a thin vertical line at each
// event of the run (kick, stick/slip switch, t_d, parameter change, branch, stop), named in a
// tooltip, and one darker line at the instant the timeline shows. The same in the figures.
#pragma once

#include "core/physics/events.h"

#include <QColor>
#include <QObject>
#include <QString>

#include <cmath>
#include <vector>

class QCustomPlot;
class QCPItemStraightLine;

namespace gyro::ui {

// The translated name of an event kind ("kick", "stick to slip", ...).
QString eventKindText(RunEventKind kind);
// An event's detail in the window's language and numbers: core's words (English, as the
// command line and the files keep them) read back by their shape; a detail of a shape not
// known here (a rare integrator failure) stays as core wrote it.
QString eventDetailText(const RunEvent& event);
QColor eventColour(RunEventKind kind);

class EventMarkers final : public QObject {
    Q_OBJECT

public:
    EventMarkers(const std::vector<QCustomPlot*>& timePlots, QObject* parent = nullptr);

    void setEvents(std::vector<RunEvent> events);
    // No events, and no mark drawn: a new run (another preset) has none of the last one's.
    void clear();
    const std::vector<RunEvent>& events() const { return m_events; }
    // The cursor at t (s) on every time plot; NaN hides it. Replots the time plots.
    void setCursor(double t);
    double cursor() const { return m_cursor; }
    // Before plot k is drawn over [from, to] (s): its markers for the events in that range.
    void place(std::size_t k, double from, double to);
    // The events within a few pixels of x (widget pixels) on plot k, for its tooltip.
    QString describeNear(std::size_t k, int x) const;

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    struct PlotItems {
        QCustomPlot* plot;
        std::vector<QCPItemStraightLine*> pool;  // the markers, reused; unused ones hidden
        QCPItemStraightLine* cursor;
    };
    std::vector<PlotItems> m_plots;
    std::vector<RunEvent> m_events;
    double m_cursor = NAN;
};

}  // namespace gyro::ui
