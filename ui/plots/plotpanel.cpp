#include "plotpanel.h"

#include "ui/timeline/eventmarkers.h"
#include "figures.h"
#include "plotexport.h"
#include "ui/widgets/scenekey.h"

#include <qcustomplot.h>

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QFontInfo>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QMenu>
#include <QScrollArea>
#include <QScrollBar>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace gyro::ui {

namespace {

constexpr int kNarrowestPlot = 120;  // px

// The values' range of a plot with nothing to show: QCustomPlot's own for a new axis.
const QCPRange kEmptyRange(0, 5);

const QColor kRed(200, 40, 40), kGreen(30, 140, 60), kBlue(30, 80, 200), kGrey(110, 110, 110), kOrange(220, 120, 0);

// Tick labels that differ from each other: the axis's default six significant digits print a
// nearly constant energy as the same number at every tick; take as many as the ticks need.
void distinctTickLabels(QCPAxis* axis) {
    const QLocale locale = axis->parentPlot()->locale();
    for (int precision = 6; precision <= 15; ++precision) {
        QVector<double> ticks;
        QVector<QString> labels;
        axis->ticker()->generate(axis->range(), locale, 'g', precision, ticks, nullptr, &labels);
        bool distinct = true;
        for (int i = 1; i < labels.size() && distinct; ++i) distinct = labels[i] != labels[i - 1];
        if (distinct || precision == 15) {
            axis->setNumberPrecision(precision);
            return;
        }
    }
}

}  // namespace

void styleAxes(QCustomPlot* plot, const QString& title, const QString& xLabel, const QString& yLabel) {
    plot->plotLayout()->insertRow(0);
    auto* heading = new QCPTextElement(plot, title, QFont("Sans", 9, QFont::Bold));
    heading->setObjectName("title");
    plot->plotLayout()->addElement(0, 0, heading);
    // The legend as one compact row under the title, outside the axes: never over the data.
    plot->plotLayout()->insertRow(1);
    plot->axisRect()->insetLayout()->take(plot->legend);
    plot->plotLayout()->addElement(1, 0, plot->legend);
    plot->legend->setWrap(3);  // three entries a row: four (with a pinned reference) take two rows
    plot->legend->setFillOrder(QCPLayoutGrid::foColumnsFirst);
    plot->legend->setIconSize(18, 8);
    plot->legend->setBorderPen(Qt::NoPen);
    plot->legend->setMargins(QMargins(2, 0, 2, 0));
    plot->legend->setRowSpacing(0);
    plot->legend->setColumnSpacing(10);
    plot->plotLayout()->setRowStretchFactor(1, 0.001);
    plot->plotLayout()->setRowSpacing(0);
    plot->xAxis->setLabel(xLabel);
    plot->yAxis->setLabel(yLabel);
    plot->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
    plot->setNoAntialiasingOnDrag(true);
    plot->setNotAntialiasedElements(QCP::aePlottables | QCP::aeGrid | QCP::aeAxes);  // 3x cheaper replots
    plot->setMinimumSize(300, 190);
    // A click on a plot takes the keyboard from a value box typed into: Space and R act on the
    // run again (the box had kept them, and the run went on to its end).
    plot->setFocusPolicy(Qt::ClickFocus);
}

namespace {

// px: the width of a legend laid out `columns` entries a row (filled row by row): each column
// is as wide as its widest entry, so a long entry widens its whole column.
int legendRowWidth(QCPLegend* legend, int columns) {
    std::vector<int> widest(static_cast<std::size_t>(columns), 0);
    int placed = 0;
    for (int i = 0; i < legend->itemCount(); ++i) {
        if (!legend->item(i)) continue;
        int& column = widest[static_cast<std::size_t>(placed++ % columns)];
        column = std::max(column, legend->item(i)->minimumOuterSizeHint().width());
    }
    const int used = std::min(placed, columns);
    int width = legend->margins().left() + legend->margins().right() + std::max(0, used - 1) * legend->columnSpacing();
    for (int w : widest) width += w;
    return width;
}

}  // namespace

void fitLegend(QCustomPlot* plot, int width) {
    int columns = 3;
    while (columns > 1 && legendRowWidth(plot->legend, columns) > width) --columns;
    if (plot->legend->wrap() != columns) {
        plot->legend->setWrap(columns);
        plot->legend->setFillOrder(QCPLayoutGrid::foColumnsFirst, true);
    }
    // An entry wider than the plot even alone in its row: smaller text, down to 8 px.
    QFont font = plot->legend->font();
    int size = QFontInfo(font).pixelSize();
    while (size > 8 && legendRowWidth(plot->legend, 1) > width) {
        font.setPixelSize(--size);
        plot->legend->setFont(font);  // and every entry's
    }
}

void History::clear() {
    m_t.clear();
    for (auto& c : m_columns) c.clear();
}

void History::append(double t, const std::vector<double>& values) {
    if (m_columns.size() != values.size()) m_columns.assign(values.size(), {});
    m_t.push_back(t);
    for (std::size_t i = 0; i < values.size(); ++i) m_columns[i].push_back(values[i]);
    if (m_t.size() > m_capacity) {
        m_t.pop_front();
        for (auto& c : m_columns) c.pop_front();
    }
}

void History::dropAfter(double t) {
    while (!m_t.empty() && m_t.back() > t) {
        m_t.pop_back();
        for (auto& c : m_columns) c.pop_back();
    }
}

std::vector<std::pair<double, double>> decimate(const std::deque<double>& t, const std::deque<double>& y,
                                                double from, double to, int pixels) {
    std::vector<std::pair<double, double>> out;
    const auto begin = std::lower_bound(t.begin(), t.end(), from);
    const auto end = std::upper_bound(t.begin(), t.end(), to);
    const std::size_t i0 = static_cast<std::size_t>(begin - t.begin()), i1 = static_cast<std::size_t>(end - t.begin());
    if (i1 <= i0) return out;
    pixels = std::max(pixels, 1);
    if (i1 - i0 <= static_cast<std::size_t>(2 * pixels)) {
        out.reserve(i1 - i0);
        for (std::size_t i = i0; i < i1; ++i) out.emplace_back(t[i], y[i]);
        return out;
    }
    // Min and max of every pixel column, in time order: the drawn envelope is exact.
    out.reserve(2 * static_cast<std::size_t>(pixels) + 2);
    const double width = (to - from) / pixels;
    std::size_t i = i0;
    for (int px = 0; px < pixels && i < i1; ++px) {
        const double columnEnd = from + (px + 1) * width;
        std::size_t lo = i, hi = i;
        while (i < i1 && (t[i] < columnEnd || px == pixels - 1)) {
            if (y[i] < y[lo]) lo = i;
            if (y[i] > y[hi]) hi = i;
            ++i;
        }
        if (lo == hi) {
            out.emplace_back(t[lo], y[lo]);
        } else {
            const std::size_t a = std::min(lo, hi), b = std::max(lo, hi);
            out.emplace_back(t[a], y[a]);
            out.emplace_back(t[b], y[b]);
        }
    }
    return out;
}

const std::vector<TimePlotSpec>& PlotPanel::timePlotSpecs() {
    static const std::vector<TimePlotSpec> specs = {
        {QT_TRANSLATE_NOOP("gyro::ui::PlotPanel", "Position of the centre"), "m",
         {{"x", kRed, [](const Sample& s, const Parameters&) { return s.x[idx::r0]; }},
          {"y", kGreen, [](const Sample& s, const Parameters&) { return s.x[idx::r0 + 1]; }}}},
        {QT_TRANSLATE_NOOP("gyro::ui::PlotPanel", "Gyro case rate \u03c9\u2082\u2080 (nutation)"), "rad/s",
         {{"\u03c9\u2082\u2080x", kRed, [](const Sample& s, const Parameters&) { return s.x[idx::w2]; }},
          {"\u03c9\u2082\u2080y", kGreen, [](const Sample& s, const Parameters&) { return s.x[idx::w2 + 1]; }},
          {"\u03c9\u2082\u2080z", kBlue, [](const Sample& s, const Parameters&) { return s.x[idx::w2 + 2]; }}}},
        {QT_TRANSLATE_NOOP("gyro::ui::PlotPanel", "Tilt \u03b7 of the gyro axis"), "deg",
         {{"\u03b7", kOrange, [](const Sample& s, const Parameters&) { return s.diagnostics.tilt * 180.0 / M_PI; }}}},
        {QT_TRANSLATE_NOOP("gyro::ui::PlotPanel", "Angular momentum H about the contact"), "kg m\u00b2/s",
         {{"Hx", kRed, [](const Sample& s, const Parameters&) { return s.diagnostics.angularMomentum.x(); }},
          {"Hy", kGreen, [](const Sample& s, const Parameters&) { return s.diagnostics.angularMomentum.y(); }},
          {"Hz", kBlue, [](const Sample& s, const Parameters&) { return s.diagnostics.angularMomentum.z(); }}}},
        {QT_TRANSLATE_NOOP("gyro::ui::PlotPanel", "Mechanical energy"), "J",
         {{QT_TRANSLATE_NOOP("gyro::ui::PlotPanel", "energy"), kBlue, [](const Sample& s, const Parameters&) { return s.diagnostics.energy; }}}},
        {QT_TRANSLATE_NOOP("gyro::ui::PlotPanel", "Contact forces"), "N",
         {{QT_TRANSLATE_NOOP("gyro::ui::PlotPanel", "normal \u03bb\u03a6"), kBlue, [](const Sample& s, const Parameters&) { return s.contact.normalForce; }},
          {QT_TRANSLATE_NOOP("gyro::ui::PlotPanel", "|friction|"), kRed, [](const Sample& s, const Parameters&) { return s.contact.frictionForce.norm(); }},
          {QT_TRANSLATE_NOOP("gyro::ui::PlotPanel", "limit \u03bc\u03bb\u03a6"), kGrey,
           [](const Sample& s, const Parameters& p) { return p.mu * s.contact.normalForce; }},
          // The share of the limit the friction takes, on its own axis: at mu = 0.02 the friction
          // and its limit are flat lines under the normal force's scale, its use reaches 1.
          {QT_TRANSLATE_NOOP("gyro::ui::PlotPanel", "use |friction| / \u03bc\u03bb\u03a6 (right)"), kOrange,
           [](const Sample& s, const Parameters& p) {
               const double limit = p.mu * s.contact.normalForce;
               return limit > 0 ? s.contact.frictionForce.norm() / limit : NAN;
           },
           true}}},
    };
    return specs;
}

PlotPanel::PlotPanel(QWidget* parent, std::size_t historyCapacity) : QWidget(parent), m_history(historyCapacity) {
    setFocusPolicy(Qt::StrongFocus);  // a place for the keyboard while driving
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    m_toolbar = new QWidget;
    m_toolbar->setObjectName("plot-toolbar");
    auto* bar = new QHBoxLayout(m_toolbar);
    bar->setContentsMargins(0, 0, 0, 0);
    m_freeze = new QCheckBox(tr("Freeze plots"));
    m_freeze->setToolTip(tr("Stop the scrolling: drag and zoom a plot to inspect the history"));
    connect(m_freeze, &QCheckBox::toggled, this, [this](bool on) {
        if (on) showTimePlots();
    });
    m_window = new QDoubleSpinBox;
    m_window->setRange(1, 120);
    m_window->setValue(10);
    m_window->setSuffix(" s");
    m_window->setToolTip(tr("Length of the rolling time window"));
    bar->addWidget(new QLabel(tr("Window")));
    bar->addWidget(m_window);
    bar->addWidget(m_freeze);
    bar->addStretch();
    layout->addWidget(m_toolbar);
    m_scroll = new QScrollArea;
    m_scroll->setWidgetResizable(true);
    m_scroll->setFrameShape(QFrame::NoFrame);
    m_scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);  // reflows to fewer columns instead
    auto* sheet = new QWidget;
    m_grid = new QGridLayout(sheet);
    m_grid->setContentsMargins(0, 0, 0, 0);
    m_scroll->setWidget(sheet);
    layout->addWidget(m_scroll, 1);

    std::size_t column = 0;
    for (const auto& spec : timePlotSpecs()) {
        auto* plot = new QCustomPlot;
        // One curve: its name on the axis; several: the unit, and a legend names them.
        const QString unit = QString::fromUtf8(spec.unit);
        styleAxes(plot, tr(spec.title), tr("t (s)"),
                  spec.series.size() == 1 ? QString("%1 (%2)").arg(tr(spec.series.front().name), unit) : unit);
        m_firstColumn.push_back(column);
        for (const auto& series : spec.series) {
            QCPGraph* g = series.rightAxis ? plot->addGraph(plot->xAxis, plot->yAxis2) : plot->addGraph();
            if (series.rightAxis) {
                plot->yAxis2->setVisible(true);
                plot->yAxis2->setLabel(tr("friction use"));
                plot->yAxis2->setRange(0, 1.1);  // 1: the friction at its limit (slipping)
                plot->yAxis2->setLabelColor(series.color);
                plot->yAxis2->setTickLabelColor(series.color);
            }
            g->setName(tr(series.name));
            g->setPen(QPen(series.color, 1.5, series.color == kGrey ? Qt::DashLine : Qt::SolidLine));
            ++column;
        }
        m_liveGraphs.push_back(spec.series.size());
        // Ghosts of a pinned reference run: the same series, pale, behind the live ones.
        for (std::size_t i = 0; i < spec.series.size(); ++i) {
            QCPGraph* ghost = spec.series[i].rightAxis ? plot->addGraph(plot->xAxis, plot->yAxis2) : plot->addGraph();
            QColor pale = spec.series[i].color;
            pale.setAlpha(90);
            ghost->setPen(QPen(pale, 2.5));
            ghost->setName(tr("pinned reference"));
            ghost->setVisible(false);
            ghost->removeFromLegend();
        }
        plot->legend->setVisible(spec.series.size() > 1);  // one curve needs no legend until a reference joins it
        if (spec.series.size() >= 4) {  // four names in rows of three are wider than a narrow column's plot
            plot->legend->setWrap(2);
            plot->legend->setFillOrder(QCPLayoutGrid::foColumnsFirst, true);  // true: places the entries anew
        }
        plot->legend->setFont(QFont("Sans", 8));
        plot->legend->setBrush(Qt::NoBrush);
        m_plots.push_back(plot);
    }
    m_markers = new EventMarkers(m_plots, this);  // the time plots, before the planar ones join
    m_pathColumn = 0;  // x and y of the first plot
    m_axisColumn = column;

    m_path = new QCustomPlot;
    styleAxes(m_path, tr("Path of the contact (top view)"), "x (m)", "y (m)");
    m_pathGhost = new QCPCurve(m_path->xAxis, m_path->yAxis);
    QColor ghost = sceneColours().reference;  // the colour of the pinned path in the 3D view
    ghost.setAlpha(110);
    m_pathGhost->setPen(QPen(ghost, 2.5));
    m_pathGhost->setVisible(false);
    buildGoalDrawing();  // under the contact's path
    m_pathCurve = new QCPCurve(m_path->xAxis, m_path->yAxis);
    m_pathCurve->setPen(QPen(kBlue, 1.5));
    m_axisTrace = new QCustomPlot;
    styleAxes(m_axisTrace, tr("Gyro-axis tip on the floor plane"), tr("axis x"), tr("axis y"));
    m_axisGhost = new QCPCurve(m_axisTrace->xAxis, m_axisTrace->yAxis);
    m_axisGhost->setPen(QPen(ghost, 2.0));
    m_axisGhost->setVisible(false);
    m_axisCurve = new QCPCurve(m_axisTrace->xAxis, m_axisTrace->yAxis);
    m_axisCurve->setPen(QPen(kOrange, 1.2));
    m_plots.push_back(m_path);
    m_plots.push_back(m_axisTrace);
    reflow(2);
    for (std::size_t i = 0; i < m_plots.size(); ++i) {
        QCustomPlot* plot = m_plots[i];
        // One column as narrow as the panel gets (a 900 px window): the plots narrow with it
        // rather than run off its right edge (no horizontal scroll bar shows the rest).
        plot->setMinimumWidth(kNarrowestPlot);
        plot->setContextMenuPolicy(Qt::CustomContextMenu);
        connect(plot, &QWidget::customContextMenuRequested, this, [this, plot](const QPoint& at) {
            QMenu menu;
            addPlotExportActions(menu, [this, plot](PlotExportKind kind) { emit exportRequested(plot, kind); });
            menu.exec(plot->mapToGlobal(at));
        });
    }
}

void PlotPanel::buildGoalDrawing() {
    const QColor goal = sceneColours().goal;
    m_goalPath = new QCPCurve(m_path->xAxis, m_path->yAxis);
    m_goalPath->setPen(QPen(goal, 2.5));
    m_goalPoint = m_path->addGraph();
    m_goalPoint->setLineStyle(QCPGraph::lsNone);
    m_goalPoint->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCrossCircle, QPen(goal, 2.5), Qt::NoBrush, 16));
    m_waypointMarks = m_path->addGraph();
    m_waypointMarks->setLineStyle(QCPGraph::lsNone);
    m_waypointMarks->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCircle, QPen(goal, 2), QBrush(Qt::white), 9));
    for (QCPAbstractPlottable* p : {static_cast<QCPAbstractPlottable*>(m_goalPath), static_cast<QCPAbstractPlottable*>(m_goalPoint),
                                    static_cast<QCPAbstractPlottable*>(m_waypointMarks)})
        p->removeFromLegend();
    m_goalPath->setName(tr("path to the goal"));
    m_goalPoint->setName(tr("goal"));
    m_waypointMarks->setName(tr("waypoints"));
    connect(m_path, &QCustomPlot::mousePress, this, [this](QMouseEvent* e) { topViewMouse(e, FloorPointer::Phase::Press); });
    connect(m_path, &QCustomPlot::mouseMove, this, [this](QMouseEvent* e) { topViewMouse(e, FloorPointer::Phase::Move); });
    connect(m_path, &QCustomPlot::mouseRelease, this, [this](QMouseEvent* e) { topViewMouse(e, FloorPointer::Phase::Release); });
}

void PlotPanel::setGoalDrawing(const GoalDrawing& d) {
    if (d == m_goalDrawing) return;
    m_goalDrawing = d;
    drawGoal();
    // Framed and drawn at once, paused too: the top view's axes take the goal in where it lies
    // outside them (a frozen view's are the user's; inside them, the next click's point stays put).
    std::vector<Vec3> marks = d.path;
    marks.push_back(d.goal);
    const bool inSight = std::all_of(marks.begin(), marks.end(), [&](const Vec3& p) {
        return m_path->xAxis->range().contains(p.x()) && m_path->yAxis->range().contains(p.y());
    });
    if (m_freeze->isChecked() || !d.shown || inSight) {
        m_path->replot();
        return;
    }
    std::vector<bool> due(m_plots.size(), false);
    due[timePlotSpecs().size()] = true;
    draw(m_now - windowSeconds(), m_now, due);
}

void PlotPanel::drawGoal() {
    const GoalDrawing& d = m_goalDrawing;
    QVector<QCPCurveData> path;
    QVector<double> wx, wy;
    if (d.shown) {
        for (const Vec3& p : d.path) path.append(QCPCurveData(path.size(), p.x(), p.y()));
        for (const Vec3& p : d.waypoints) wx << p.x(), wy << p.y();
    }
    m_goalPath->data()->set(path, true);
    m_waypointMarks->setData(wx, wy, true);
    if (d.shown && d.goalMarked) m_goalPoint->setData({d.goal.x()}, {d.goal.y()}, true);
    else m_goalPoint->data()->clear();
}

void PlotPanel::topViewMouse(QMouseEvent* event, FloorPointer::Phase phase) {
    FloorPointer pointer;
    pointer.phase = phase;
    pointer.modifiers = event->modifiers();
    pointer.x = m_path->xAxis->pixelToCoord(event->position().x());
    pointer.y = m_path->yAxis->pixelToCoord(event->position().y());
    if (phase == FloorPointer::Phase::Press) {
        if (event->button() != Qt::LeftButton) return;
        if (event->modifiers() & Qt::ControlModifier) {
            m_path->setInteraction(QCP::iRangeDrag, false);  // a press for the goal, not a drag of the axes
            emit floorPointer(pointer);
            return;
        }
        if (!m_goalDrawing.shown) return;
        for (std::size_t i = 0; i < m_goalDrawing.waypoints.size(); ++i) {
            const Vec3& w = m_goalDrawing.waypoints[i];
            const double dx = m_path->xAxis->coordToPixel(w.x()) - event->position().x();
            const double dy = m_path->yAxis->coordToPixel(w.y()) - event->position().y();
            if (std::hypot(dx, dy) <= 10) {
                m_dragged = static_cast<int>(i);
                m_path->setInteraction(QCP::iRangeDrag, false);
                pointer.waypoint = m_dragged;
                emit floorPointer(pointer);
                return;
            }
        }
        return;
    }
    if (phase == FloorPointer::Phase::Release && event->button() == Qt::LeftButton) m_path->setInteraction(QCP::iRangeDrag, true);
    if (m_dragged < 0) return;
    pointer.waypoint = m_dragged;
    if (phase == FloorPointer::Phase::Release) m_dragged = -1;
    emit floorPointer(pointer);
}

void PlotPanel::reflow(int columns) {
    if (!m_only.empty()) columns = m_onlyColumns;
    if (columns == m_columns) return;
    m_columns = columns;
    for (QCustomPlot* plot : m_plots) m_grid->removeWidget(plot);
    std::vector<std::size_t> order = m_only;
    if (order.empty())
        for (std::size_t i = 0; i < m_plots.size(); ++i) order.push_back(i);
    for (int i = 0; i < static_cast<int>(order.size()); ++i)
        m_grid->addWidget(m_plots[order[static_cast<std::size_t>(i)]], i / columns, i % columns);
    // In the grid (a child of the sheet) first: a widget without a parent would show as a window.
    for (std::size_t k = 0; k < m_plots.size(); ++k)
        m_plots[k]->setVisible(std::find(order.begin(), order.end(), k) != order.end());
    for (int c = 0; c < 4; ++c) m_grid->setColumnStretch(c, c < columns ? 1 : 0);
}

void PlotPanel::showOnly(const std::vector<std::size_t>& shown, int columns) {
    m_only = shown;
    m_onlyColumns = std::max(1, columns);
    m_columns = 0;  // laid out again
    const int available = width() - m_scroll->verticalScrollBar()->sizeHint().width();
    reflow(std::clamp(available / 380, 1, 3));
}

void PlotPanel::resizeEvent(QResizeEvent* event) {
    QWidget::resizeEvent(event);
    // A column per 380 px (a plot whose titles, legend and ticks have room), one to three (4K).
    const int available = width() - m_scroll->verticalScrollBar()->sizeHint().width();
    reflow(std::clamp(available / 380, 1, 3));
}

void PlotPanel::pinReference(const QString& runName) {
    m_reference = m_history;
    const QString mu = QLocale().toString(m_lastParameters.mu, 'g', 4);
    m_referenceName = runName.isEmpty() ? tr("reference: \u03bc = %1").arg(mu) : tr("reference: %1, \u03bc = %2").arg(runName, mu);
    if (m_reference.size() == 0) m_referenceName.clear();
    showReference();
}

void PlotPanel::pinSamples(const std::vector<Sample>& samples, const std::vector<std::pair<double, Parameters>>& sets,
                           const QString& name) {
    History reference(std::max<std::size_t>(m_history.capacity(), samples.size()));
    auto from = samples.begin();
    for (std::size_t k = 0; k < sets.size() && from != samples.end(); ++k) {
        // The samples up to the next set's time are this set's.
        const double until = k + 1 < sets.size() ? sets[k + 1].first : INFINITY;
        const auto to = std::find_if(from, samples.end(), [until](const Sample& s) { return s.t >= until; });
        record(reference, std::vector<Sample>(from, to), sets[k].second);
        from = to;
    }
    m_reference = std::move(reference);
    m_referenceName = m_reference.size() > 0 ? name : QString();
    showReference();
}

// The ghosts follow m_reference: shown with its data, or hidden when it is empty.
void PlotPanel::showReference() {
    const bool on = m_reference.size() > 0;
    for (std::size_t k = 0; k < timePlotSpecs().size(); ++k) {
        QCustomPlot* plot = m_plots[k];
        for (int g = static_cast<int>(m_liveGraphs[k]); g < plot->graphCount(); ++g) {
            plot->graph(g)->setVisible(on);
            plot->graph(g)->data()->clear();
            if (g == static_cast<int>(m_liveGraphs[k])) {
                plot->graph(g)->setName(on ? m_referenceName : tr("pinned reference"));
                if (on) plot->graph(g)->addToLegend();
                else plot->graph(g)->removeFromLegend();
            }
        }
        plot->legend->setVisible(on || timePlotSpecs()[k].series.size() > 1);
        if (plot->width() > 0) fitLegend(plot, plot->width() - 8);  // the reference's entry may need fewer a row
    }
    // The planar ghosts are fixed: the reference's whole history, thinned.
    const auto fill = [&](QCPCurve* curve, std::size_t cx) {
        QVector<QCPCurveData> data;
        if (on) {
            const auto& xs = m_reference.values(cx);
            const auto& ys = m_reference.values(cx + 1);
            const std::size_t n = xs.size(), stride = std::max<std::size_t>(1, n / 4000);
            for (std::size_t i = 0; i < n; i += stride) data.append(QCPCurveData(static_cast<double>(data.size()), xs[i], ys[i]));
        }
        curve->data()->set(data, true);
        curve->setVisible(on);
    };
    fill(m_pathGhost, m_pathColumn);
    fill(m_axisGhost, m_axisColumn);
    refresh(m_now);  // redraws every plot, ghosts included, unless frozen or empty
    if (m_history.size() == 0) drawReferenceAlone();
    if (m_freeze->isChecked() || m_history.size() == 0)
        for (QCustomPlot* plot : m_plots) plot->replot();
}

void PlotPanel::drawReferenceAlone() {
    // A pinned reference is drawn over the run's first window, on its own ranges.
    if (m_reference.size() == 0) return;
    std::vector<bool> due(m_plots.size(), true);
    due[timePlotSpecs().size()] = due[timePlotSpecs().size() + 1] = false;
    draw(0, windowSeconds(), due);
}

void PlotPanel::clearReference() {
    m_reference.clear();
    m_referenceName.clear();
    showReference();  // with an empty reference: hides every ghost
}

std::vector<std::pair<double, double>> PlotPanel::referencePath() const {
    std::vector<std::pair<double, double>> path;
    if (m_reference.size() == 0) return path;
    const auto& xs = m_reference.values(m_pathColumn);
    const auto& ys = m_reference.values(m_pathColumn + 1);
    for (std::size_t i = 0; i < xs.size(); ++i) path.emplace_back(xs[i], ys[i]);
    return path;
}

bool PlotPanel::exportPlot(std::size_t index, const QString& path, bool svg, QString* error) {
    if (index >= m_plots.size()) return false;
    QCustomPlot* plot = m_plots[index];
    return savePlot(plot, path, std::max(400, plot->width()), std::max(300, plot->height()), svg, error);
}

double PlotPanel::measuredNutationPeriod(double window) const {
    const auto& t = m_history.times();
    if (t.size() < 10) return NAN;
    const auto& y = m_history.values(m_firstColumn[1]);  // w20x
    const double from = t.back() - window;
    const auto start = static_cast<std::size_t>(std::lower_bound(t.begin(), t.end(), from) - t.begin());
    double mean = 0;
    for (std::size_t i = start; i < t.size(); ++i) mean += y[i];
    mean /= static_cast<double>(t.size() - start);
    // Upward crossings only: an offset of the mean shifts every one of them alike.
    std::vector<double> rising;
    for (std::size_t i = start + 1; i < t.size(); ++i) {
        const double a = y[i - 1] - mean, b = y[i] - mean;
        if (a < 0 && b >= 0) rising.push_back(t[i - 1] - a * (t[i] - t[i - 1]) / (b - a));
    }
    if (rising.size() < 3) return NAN;
    return (rising.back() - rising.front()) / static_cast<double>(rising.size() - 1);
}

void PlotPanel::dropAfter(double t) { m_history.dropAfter(t); }

double PlotPanel::windowSeconds() const { return m_window->value(); }

bool PlotPanel::frozen() const { return m_freeze->isChecked(); }
void PlotPanel::setWindowSeconds(double s) { m_window->setValue(s); }

void PlotPanel::clear() {
    m_history.clear();
    m_now = 0;
    // The last run's event marks go with it: an empty plot is not drawn again to hide them.
    m_markers->clear();
    // Empty at once: a run that starts paused (an opened session) has no sample to draw yet.
    // The pinned reference's ghosts stay.
    // Every time plot starts again at one range, shown at once: a cycle held half drawn would
    // leave some plots on the old run's range.
    // Their values' axes start again as a new plot's: the last run's ranges (another preset's
    // scale) would frame nothing.
    for (std::size_t k = 0; k < timePlotSpecs().size(); ++k) {
        for (int g = 0; g < static_cast<int>(m_liveGraphs[k]); ++g) m_plots[k]->graph(g)->data()->clear();
        m_plots[k]->xAxis->setRange(0, windowSeconds());
        m_plots[k]->yAxis->setRange(kEmptyRange);
    }
    m_pathCurve->data()->clear();
    m_axisCurve->data()->clear();
    for (QCustomPlot* plot : {m_path, m_axisTrace}) {
        plot->xAxis->setRange(kEmptyRange);
        plot->yAxis->setRange(kEmptyRange);
    }
    drawReferenceAlone();
    for (QCustomPlot* plot : m_plots) plot->replot();
    showTimePlots();
    m_shownUntil = 0;
}

void PlotPanel::append(const std::vector<Sample>& samples, const Parameters& params) {
    if (!samples.empty()) m_lastParameters = params;
    record(m_history, samples, params);
}

void PlotPanel::record(History& history, const std::vector<Sample>& samples, const Parameters& params) {
    std::vector<double> values;
    for (const Sample& s : samples) {
        values.clear();
        for (const auto& spec : timePlotSpecs())
            for (const auto& series : spec.series) values.push_back(series.value(s, params));
        values.push_back(s.diagnostics.spinAxis.x());
        values.push_back(s.diagnostics.spinAxis.y());
        history.append(s.t, values);
    }
}

void PlotPanel::revealTimePlots() {
    m_shownRanges.resize(timePlotSpecs().size());
    for (std::size_t k = 0; k < timePlotSpecs().size(); ++k) {
        m_plots[k]->setUpdatesEnabled(true);
        m_shownRanges[k] = {m_plots[k]->xAxis->range().lower, m_plots[k]->xAxis->range().upper};
    }
}

void PlotPanel::showTimePlots() {
    revealTimePlots();
    m_slot = 0;  // the next cycle starts afresh
}

std::pair<double, double> PlotPanel::shownTimeRange(std::size_t k) const {
    if (!m_plots[k]->updatesEnabled() && k < m_shownRanges.size()) return m_shownRanges[k];
    return {m_plots[k]->xAxis->range().lower, m_plots[k]->xAxis->range().upper};
}

void PlotPanel::refresh(double now, int steps) {
    m_now = now;
    if (m_freeze->isChecked() || m_history.size() == 0) {
        showTimePlots();  // a frozen plot is the user's to drag and zoom: never held back
        return;
    }
    const std::size_t timePlots = timePlotSpecs().size();
    const int timeSlots = static_cast<int>((timePlots + 1) / 2);
    if (steps > timeSlots) {  // everything now
        draw(now - windowSeconds(), now, std::vector<bool>(m_plots.size(), true));
        showTimePlots();
        m_shownUntil = now;
        return;
    }
    for (int i = 0; i < steps; ++i) {
        std::vector<bool> due(m_plots.size(), false);
        if (m_slot < timeSlots) {
            // Two time plots a frame, all for the time at the cycle's start, each held off the
            // screen (its picture stays the last cycle's) until the last of them is drawn.
            if (m_slot == 0) m_cycleNow = now;
            for (std::size_t k = 2 * static_cast<std::size_t>(m_slot); k < std::min(timePlots, 2 * static_cast<std::size_t>(m_slot) + 2); ++k) {
                due[k] = true;
                m_plots[k]->setUpdatesEnabled(false);
            }
            draw(m_cycleNow - windowSeconds(), m_cycleNow, due);
            if (m_slot == timeSlots - 1) {
                revealTimePlots();  // shown together
                m_shownUntil = m_cycleNow;
            }
        } else {
            for (std::size_t k = timePlots; k < m_plots.size(); ++k) due[k] = true;
            draw(now - windowSeconds(), now, due);
        }
        m_slot = (m_slot + 1) % (timeSlots + 1);
    }
}

void PlotPanel::refreshWhole(double now) {
    m_now = now;
    if (m_history.size() == 0) return;
    draw(m_history.times().front(), now, std::vector<bool>(m_plots.size(), true));
}

void PlotPanel::draw(double from, double now, const std::vector<bool>& due) {
    const std::size_t timePlots = timePlotSpecs().size();
    for (std::size_t k = 0; k < timePlots; ++k) {
        if (!due[k]) continue;
        QCustomPlot* plot = m_plots[k];
        const int pixels = std::max(50, plot->axisRect()->width());
        double lo = INFINITY, hi = -INFINITY;
        const int live = static_cast<int>(m_liveGraphs[k]);
        // Graph g of the plot from one history column, widening the y range [lo, hi].
        const auto fill = [&](int g, const History& h, std::size_t column) {
            const auto points = decimate(h.times(), h.values(column), from, now, pixels);
            const bool ownAxis = plot->graph(g)->valueAxis() != plot->yAxis;  // the right axis keeps its range
            QVector<QCPGraphData> data;
            data.reserve(static_cast<int>(points.size()));
            for (const auto& [x, y] : points) {
                data.append(QCPGraphData(x, y));
                if (ownAxis || !std::isfinite(y)) continue;
                lo = std::min(lo, y);
                hi = std::max(hi, y);
            }
            plot->graph(g)->data()->set(data, true);
        };
        for (int g = 0; g < live; ++g) {
            fill(g, m_history, m_firstColumn[k] + static_cast<std::size_t>(g));
            if (m_reference.size() > 0) fill(live + g, m_reference, m_firstColumn[k] + static_cast<std::size_t>(g));
        }
        plot->xAxis->setRange(std::max(0.0, from), std::max(now, (now - from) * 0.05 + std::max(0.0, from)));
        if (std::isfinite(lo)) {
            const double pad = std::max(1e-9, 0.08 * (hi - lo) + 1e-6 * std::max(std::abs(lo), std::abs(hi)));
            plot->yAxis->setRange(lo - pad, hi + pad);
            distinctTickLabels(plot->yAxis);
        }
        m_markers->place(k, std::max(0.0, from), now);
        plot->replot();
    }
    // The two planar traces show the whole history, thinned to a few thousand points.
    const auto fillCurve = [&](QCPCurve* curve, QCustomPlot* plot, std::size_t cx, std::size_t cy, bool equal) {
        static const std::deque<double> none;  // no columns before the first sample
        const auto& xs = m_history.size() > 0 ? m_history.values(cx) : none;
        const auto& ys = m_history.size() > 0 ? m_history.values(cy) : none;
        const std::size_t n = xs.size(), stride = std::max<std::size_t>(1, n / 4000);
        QVector<QCPCurveData> data;
        data.reserve(static_cast<int>(n / stride + 1));
        double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
        for (std::size_t i = 0; i < n; i += stride) {
            data.append(QCPCurveData(static_cast<double>(data.size()), xs[i], ys[i]));
            x0 = std::min(x0, xs[i]), x1 = std::max(x1, xs[i]), y0 = std::min(y0, ys[i]), y1 = std::max(y1, ys[i]);
        }
        if (n > 0 && (n - 1) % stride != 0) data.append(QCPCurveData(static_cast<double>(data.size()), xs[n - 1], ys[n - 1]));
        curve->data()->set(data, true);
        if (plot == m_path && m_goalDrawing.shown) {  // the goal and its path in sight too, before the first sample
            std::vector<Vec3> marks = m_goalDrawing.path;
            marks.push_back(m_goalDrawing.goal);
            for (const Vec3& p : marks)
                x0 = std::min(x0, p.x()), x1 = std::max(x1, p.x()), y0 = std::min(y0, p.y()), y1 = std::max(y1, p.y());
        }
        if (!std::isfinite(x0)) return;
        if (m_reference.size() > 0) {  // the pinned run's trace in sight too
            const auto& rx = m_reference.values(cx);
            const auto& ry = m_reference.values(cy);
            for (std::size_t i = 0; i < rx.size(); ++i)
                if (std::isfinite(rx[i]) && std::isfinite(ry[i]))
                    x0 = std::min(x0, rx[i]), x1 = std::max(x1, rx[i]), y0 = std::min(y0, ry[i]), y1 = std::max(y1, ry[i]);
        }
        if (plot == m_path && m_dragged >= 0) {  // the axes hold still under a waypoint being dragged
            plot->replot();
            return;
        }
        const double span = std::max({x1 - x0, y1 - y0, equal ? 0.2 : 0.02}) * 0.55;
        // The top view at one scale on both axes (a circle drawn round), the longer side wider.
        const double w = plot->axisRect()->width(), h = plot->axisRect()->height();
        const double sx = equal && w > h && h > 0 ? span * w / h : span, sy = equal && h > w && w > 0 ? span * h / w : span;
        const double cxm = 0.5 * (x0 + x1), cym = 0.5 * (y0 + y1);
        plot->xAxis->setRange(cxm - sx, cxm + sx);
        plot->yAxis->setRange(cym - sy, cym + sy);
        plot->replot();
    };
    if (due[timePlots]) fillCurve(m_pathCurve, m_path, m_pathColumn, m_pathColumn + 1, true);
    if (due[timePlots + 1]) fillCurve(m_axisCurve, m_axisTrace, m_axisColumn, m_axisColumn + 1, false);
}

}  // namespace gyro::ui
