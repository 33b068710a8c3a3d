// Live plots (QCustomPlot): time plots over a rolling window, the top view of the path and the
// trace of the gyro-axis tip on the floor plane. History lives in bounded ring buffers; what
// is drawn is decimated to the plot's pixel width.
#pragma once

#include "core/physics/simulation.h"
#include "plotexport.h"
#include "ui/widgets/goaldrawing.h"

#include <QWidget>

#include <deque>
#include <utility>
#include <vector>

class QCustomPlot;
class QCPCurve;
class QCPGraph;
class QMouseEvent;
class QCheckBox;
class QDoubleSpinBox;
class QGridLayout;
class QScrollArea;

namespace gyro::ui {

class EventMarkers;

// One plotted quantity of a sample.
struct Series {
    const char* name;
    QColor color;
    double (*value)(const Sample&, const Parameters&);
    bool rightAxis = false;  // on the plot's right axis, a fixed 0 to 1.1 (the friction use)
};

struct TimePlotSpec {
    const char* title;
    const char* unit;
    std::vector<Series> series;
};

// Fixed-capacity history of the samples' plotted values.
class History {
public:
    explicit History(std::size_t capacity = 60000) : m_capacity(capacity) {}
    void clear();
    void append(double t, const std::vector<double>& values);
    std::size_t size() const { return m_t.size(); }
    const std::deque<double>& times() const { return m_t; }
    const std::deque<double>& values(std::size_t column) const { return m_columns[column]; }
    void dropAfter(double t);  // s: every entry after t leaves
    std::size_t capacity() const { return m_capacity; }

private:
    std::size_t m_capacity;
    std::deque<double> m_t;
    std::vector<std::deque<double>> m_columns;
};

// The look of every plot of the window and of the figures: a bold title, the legend in a row
// under it, labelled axes, drag and zoom.
void styleAxes(QCustomPlot* plot, const QString& title, const QString& xLabel, const QString& yLabel);
// The legend inside `width` px at its font: fewer entries a row (three at most, as styleAxes
// lays it out) where a row would be wider.
void fitLegend(QCustomPlot* plot, int width);

// Points of y(t) over [from, to] reduced to at most two per pixel column (min and max).
std::vector<std::pair<double, double>> decimate(const std::deque<double>& t, const std::deque<double>& y,
                                                double from, double to, int pixels);

class PlotPanel : public QWidget {
    Q_OBJECT

public:
    explicit PlotPanel(QWidget* parent = nullptr, std::size_t historyCapacity = 60000);

    void clear();
    void append(const std::vector<Sample>& samples, const Parameters& params);
    // Redraws `steps` slots of a cycle for the simulated time now: three slots draw two time
    // plots each, for the time at the cycle's start, and show all six together at the third
    // (so that every time plot on the screen shows one time range); the fourth draws the path
    // and the axis trace. One slot a frame keeps the GUI thread's work per frame at two plots;
    // more slots than a cycle has redraw everything now.
    void refresh(double now, int steps = 1000);
    // The end of the time range every time plot shows on the screen, s.
    double shownUntil() const { return m_shownUntil; }
    // Freeze is on: the time plots hold still for the user to drag and zoom.
    bool frozen() const;
    // The time range time plot k has on the screen: a plot held off the screen while its cycle
    // is drawn still shows the picture, and so the range, it had when it was last shown.
    std::pair<double, double> shownTimeRange(std::size_t k) const;  // s: lower, upper
    // Columns of the plot grid now (it reflows to the panel's width and scrolls vertically).
    int columns() const { return m_columns; }
    // Only these plots (indices of plots()), in this order, in `columns` columns (presentation
    // mode); empty: every plot, reflowed to the width.
    void showOnly(const std::vector<std::size_t>& shown, int columns);
    // What showOnly was last given (empty: every plot, reflowed).
    const std::vector<std::size_t>& shownOnly() const { return m_only; }
    int shownOnlyColumns() const { return m_onlyColumns; }
    // Redraws every plot over the whole history up to now (for figures and exports).
    void refreshWhole(double now);
    std::size_t historySize() const { return m_history.size(); }
    double windowSeconds() const;
    void setWindowSeconds(double s);
    const std::vector<QCustomPlot*>& plots() const { return m_plots; }
    QWidget* toolbar() const { return m_toolbar; }  // the window's length and Freeze, above the plots
    static const std::vector<TimePlotSpec>& timePlotSpecs();
    // The run's events and the timeline's cursor on the time plots.
    EventMarkers* markers() const { return m_markers; }
    // Forgets the history after t (s): the run was branched there.
    void dropAfter(double t);
    // The nutation period measured from w20x over the last `window` seconds (NaN if too few
    // crossings of its mean).
    double measuredNutationPeriod(double window) const;

    // Pins the history as a reference run: its curves stay on every plot as grey ghosts (at
    // the same simulated times) while a new run is drawn over them. The legends name it by
    // runName (a preset's title) and its friction, "reference: Case 2, μ = 0.02".
    void pinReference(const QString& runName = QString());
    // Pins another run's samples as the reference, named `name` in the legends: `sets` holds the
    // parameters in force from each time on (s, in time order; the first from the run's start).
    void pinSamples(const std::vector<Sample>& samples, const std::vector<std::pair<double, Parameters>>& sets,
                    const QString& name);
    void clearReference();
    QString referenceName() const { return m_referenceName; }  // empty without a reference
    bool hasReference() const { return m_reference.size() > 0; }
    // The reference run's contact path (x, y), for the 3D view.
    std::vector<std::pair<double, double>> referencePath() const;
    // Saves plot `index` (of plots()) as PNG or SVG at its size on screen; false, with the
    // reason in error, if it cannot be written.
    bool exportPlot(std::size_t index, const QString& path, bool svg, QString* error = nullptr);
    // The goal controller's goal, path and waypoints on the top view (not shown: none).
    void setGoalDrawing(const GoalDrawing& d);
    QCustomPlot* topView() const { return m_path; }

protected:
    void resizeEvent(QResizeEvent* event) override;

signals:
    // The user asked for a plot's data or picture (its context menu).
    void exportRequested(QCustomPlot* plot, gyro::ui::PlotExportKind kind);
    // The goal tool on the top view: a Ctrl (Ctrl+Shift) press, or a waypoint's drag.
    void floorPointer(const gyro::ui::FloorPointer& pointer);

private:
    std::vector<QCustomPlot*> m_plots;
    QCustomPlot* m_path = nullptr;
    QCustomPlot* m_axisTrace = nullptr;
    QCPCurve* m_pathCurve = nullptr;
    QCPCurve* m_axisCurve = nullptr;
    QWidget* m_toolbar = nullptr;
    QCheckBox* m_freeze = nullptr;
    QDoubleSpinBox* m_window = nullptr;
    History m_history;
    History m_reference;
    QString m_referenceName;
    Parameters m_lastParameters = Parameters::defaults();  // of the newest sample appended
    std::vector<std::size_t> m_liveGraphs;  // graphs of each time plot before the ghosts
    QCPCurve* m_pathGhost = nullptr;
    QCPCurve* m_axisGhost = nullptr;
    std::vector<std::size_t> m_firstColumn;  // first history column of each time plot
    std::size_t m_pathColumn = 0, m_axisColumn = 0;
    QCPCurve* m_goalPath = nullptr;
    QCPGraph* m_goalPoint = nullptr;
    QCPGraph* m_waypointMarks = nullptr;
    GoalDrawing m_goalDrawing;
    int m_dragged = -1;  // the waypoint a left drag on the top view moves
    // The plotted values of each sample into history.
    static void record(History& history, const std::vector<Sample>& samples, const Parameters& params);
    void buildGoalDrawing();
    void drawGoal();
    void topViewMouse(QMouseEvent* event, FloorPointer::Phase phase);
    void draw(double from, double now, const std::vector<bool>& due);
    void showReference();  // the ghosts from m_reference (hidden when it is empty)
    void drawReferenceAlone();  // the time plots' ghosts over the first window, before the run has a sample
    void reflow(int columns);
    void showTimePlots();  // every time plot's latest drawing on the screen; a new cycle next
    void revealTimePlots();  // lets every time plot show its latest drawing (and records its range)
    double m_now = 0;
    int m_slot = 0;
    double m_cycleNow = 0;     // s: the time the time plots of this cycle are drawn for
    double m_shownUntil = 0;   // s: the time they show
    std::vector<std::pair<double, double>> m_shownRanges;  // each time plot's range when it was last shown
    EventMarkers* m_markers = nullptr;
    QScrollArea* m_scroll = nullptr;
    QGridLayout* m_grid = nullptr;
    int m_columns = 0;
    std::vector<std::size_t> m_only;  // see showOnly
    int m_onlyColumns = 0;
};

}  // namespace gyro::ui
