#include "sweepfigures.h"

#include "figures.h"
#include "plotpanel.h"
#include "core/files/export.h"
#include "core/files/sweeptable.h"
#include "core/physics/parameters.h"

#include <qcustomplot.h>

#include <QCoreApplication>
#include <QDir>
#include <QLocale>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>

namespace gyro::ui {

namespace {

// Half the width of the scale a figure shows about a quantity with one value over the sweep:
// 5 % of the value, or one of its unit about zero (no slip, no drift).
double constantBand(double value) { return value != 0 ? 0.05 * std::abs(value) : 1.0; }

// The one value of a quantity that the sweep does not change (its runs agree to 1e-12 of its
// size, rounding apart; all within 1e-12 of zero is zero); NaN where it varies or has no value.
double constantValue(const std::vector<double>& values) {
    double lowest = INFINITY, highest = -INFINITY;
    for (const double v : values)
        if (std::isfinite(v)) lowest = std::min(lowest, v), highest = std::max(highest, v);
    if (!std::isfinite(lowest)) return NAN;
    if (std::max(std::abs(lowest), std::abs(highest)) < 1e-12) return 0.0;
    return highest - lowest > 1e-12 * std::max(1.0, std::abs(lowest)) ? NAN : 0.5 * (lowest + highest);
}

// What the title adds for such a quantity: its value, said once.
QString constantNote(double constant) {
    return std::isfinite(constant) ? tr(" (the same in every run: %1)").arg(QLocale().toString(constant, 'g', 6)) : QString();
}

double number(const std::string& text) {
    char* end = nullptr;
    const double x = std::strtod(text.c_str(), &end);
    return !text.empty() && end == text.c_str() + text.size() ? x : NAN;
}

// What a column of sweep.csv means, for the title and the axis, and the factor from the file's
// SI value to the unit a person reads it in (the window plots the tilt in degrees, sweep.csv keeps
// radians); a column this program does not know is drawn under its own name, as it is.
struct Quantity {
    QString label;
    double scale = 1;
};

Quantity quantityOf(const std::string& column) {
    const SweepColumn* known = findSweepColumn(column);
    if (known == nullptr || *known->label == '\0') return Quantity{QString::fromStdString(column), 1};
    return Quantity{QCoreApplication::translate("SweepFigures", known->label), known->shownScale};
}

QString parameterLabel(const std::string& name) {
    const ParamSpec* spec = findParameter(name);
    const std::string unit = spec ? spec->unit : "";
    return QString::fromStdString(name) + (unit.empty() ? QString() : QString(" (%1)").arg(QString::fromStdString(unit)));
}

// The swept values of an axis, ascending (a list may give them in any order).
std::vector<double> distinct(std::vector<double> column) {
    std::sort(column.begin(), column.end());
    column.erase(std::unique(column.begin(), column.end()), column.end());
    return column;
}

// Ticks at the cells of the grid, labelled with the swept values to six digits (a list of values
// need not be evenly spaced); at most about eight labels.
QSharedPointer<QCPAxisTickerText> valueTicker(const std::vector<double>& values) {
    auto ticker = QSharedPointer<QCPAxisTickerText>::create();
    const std::size_t stride = std::max<std::size_t>(1, (values.size() + 7) / 8);
    for (std::size_t i = 0; i < values.size(); i += stride)
        ticker->addTick(static_cast<double>(i), QLocale().toString(values[i], 'g', 6));  // 0.6, not 0.6000000000000001; 0,6 in German
    return ticker;
}

// One swept parameter: the quantity against it, a point a run.
void drawAgainst(QCustomPlot& plot, const QString& quantity, const std::string& axis, const std::vector<double>& x,
                 const std::vector<double>& values) {
    const double constant = constantValue(values);
    styleAxes(&plot, quantity + tr(" against ") + QString::fromStdString(axis) + constantNote(constant), parameterLabel(axis), quantity);
    plot.legend->setVisible(false);
    QCPGraph* graph = plot.addGraph();
    graph->setPen(QPen(QColor(30, 80, 200), 1.5));
    graph->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, 6));
    for (std::size_t r = 0; r < x.size(); ++r)
        if (std::isfinite(values[r])) graph->addData(x[r], values[r]);
    plot.rescaleAxes();
    // A margin round the points; a constant quantity gets a band about its value.
    for (QCPAxis* plotAxis : {plot.xAxis, plot.yAxis}) {
        const QCPRange r = plotAxis->range();
        const double pad = r.size() > 0 ? 0.06 * r.size() : constantBand(r.center());
        plotAxis->setRange(r.lower - pad, r.upper + pad);
    }
    if (std::isfinite(constant)) plot.yAxis->setRange(constant - constantBand(constant), constant + constantBand(constant));
}

// Two swept parameters: a heat map of the quantity over their grid, one cell a run.
void drawHeatMap(QCustomPlot& plot, const QString& quantity, const std::vector<std::string>& axes,
                 const std::vector<double>& xColumn, const std::vector<double>& yColumn, const std::vector<double>& values) {
    const double constant = constantValue(values);
    styleAxes(&plot, quantity + tr(" over ") + QString::fromStdString(axes[0]) + tr(" and ") +
                         QString::fromStdString(axes[1]) + constantNote(constant),
              parameterLabel(axes[0]), parameterLabel(axes[1]));
    plot.legend->setVisible(false);
    const std::vector<double> xs = distinct(xColumn), ys = distinct(yColumn);
    auto* map = new QCPColorMap(plot.xAxis, plot.yAxis);
    // Grid cell (i, j) spans [i - 1/2, i + 1/2] x [j - 1/2, j + 1/2], drawn as rep x rep
    // pixels of the map's picture: an SVG viewer scales that picture smoothly, and a
    // picture of a few hundred pixels keeps the cells' edges sharp there.
    const int nx = static_cast<int>(xs.size()), ny = static_cast<int>(ys.size());
    const int rep = std::max(1, 400 / std::max(nx, ny));
    map->data()->setSize(nx * rep, ny * rep);
    const double half = 0.5 / rep;
    map->data()->setRange(QCPRange(-0.5 + half, nx - 0.5 - half), QCPRange(-0.5 + half, ny - 0.5 - half));
    map->data()->fill(NAN);  // a run not in the table (a merge with runs missing) stays blank
    for (std::size_t r = 0; r < values.size(); ++r) {
        const int ix = static_cast<int>(std::find(xs.begin(), xs.end(), xColumn[r]) - xs.begin());
        const int iy = static_cast<int>(std::find(ys.begin(), ys.end(), yColumn[r]) - ys.begin());
        for (int a = 0; a < rep; ++a)
            for (int b = 0; b < rep; ++b) map->data()->setCell(ix * rep + a, iy * rep + b, values[r]);
    }
    map->setInterpolate(false);
    auto* scale = new QCPColorScale(&plot);
    plot.plotLayout()->addElement(2, 1, scale);  // right of the axes (rows: title, legend, axes)
    scale->setType(QCPAxis::atRight);
    scale->axis()->setLabel(quantity);
    map->setColorScale(scale);
    // Viridis: lightness rises evenly from dark violet to yellow, and no colour is the
    // white of a blank (missing) cell.
    QCPColorGradient gradient;
    gradient.setColorStops({{0.0, QColor(68, 1, 84)},
                            {0.25, QColor(59, 82, 139)},
                            {0.5, QColor(33, 145, 140)},
                            {0.75, QColor(94, 201, 98)},
                            {1.0, QColor(253, 231, 37)}});
    gradient.setNanHandling(QCPColorGradient::nhTransparent);
    map->setGradient(gradient);
    // The scale spans the values; one value everywhere gets a band about it (QCustomPlot
    // refuses a range of zero width and would keep its default scale).
    double lowest = INFINITY, highest = -INFINITY;
    for (const double v : values)
        if (std::isfinite(v)) lowest = std::min(lowest, v), highest = std::max(highest, v);
    if (std::isfinite(constant)) lowest = constant - constantBand(constant), highest = constant + constantBand(constant);
    if (std::isfinite(lowest)) map->setDataRange(QCPRange(lowest, highest));
    // The colour scale as tall as the axes.
    auto* group = new QCPMarginGroup(&plot);
    plot.axisRect()->setMarginGroup(QCP::msBottom | QCP::msTop, group);
    scale->setMarginGroup(QCP::msBottom | QCP::msTop, group);
    plot.xAxis->setTicker(valueTicker(xs));
    plot.yAxis->setTicker(valueTicker(ys));
    plot.xAxis->setRange(-0.5, static_cast<double>(xs.size()) - 0.5);
    plot.yAxis->setRange(-0.5, static_cast<double>(ys.size()) - 0.5);

}

}  // namespace


std::vector<WriteError> writeSweepFigures(const std::string& table, const std::vector<std::string>& axes,
                                          const std::string& dir) {
    std::stringstream in(table);
    std::string line;
    std::getline(in, line);
    const std::vector<std::string> header = csvCells(line);
    std::vector<std::vector<double>> columns(header.size());
    while (std::getline(in, line)) {
        if (line.empty()) continue;
        const auto cells = csvCells(line);
        for (std::size_t c = 0; c < header.size(); ++c) columns[c].push_back(c < cells.size() ? number(cells[c]) : NAN);
    }
    if (axes.empty() || axes.size() > 2)
        return {WriteError{"a sweep over " + std::to_string(axes.size()) +
                               " parameters has no figures (one parameter: each result against it; two: a heat map)",
                           false}};
    std::vector<std::size_t> axisColumn;
    for (const auto& name : axes) {
        const auto at = std::find(header.begin(), header.end(), name);
        if (at == header.end()) return {WriteError{"sweep.csv has no column " + name, false}};
        axisColumn.push_back(static_cast<std::size_t>(at - header.begin()));
    }
    if (columns.front().empty()) return {WriteError{"sweep.csv has no finished run to draw", false}};

    const QDir out(QString::fromStdString(dir));
    std::vector<WriteError> failures;
    for (std::size_t c = 0; c < header.size(); ++c) {
        const std::string& name = header[c];
        if (name == "run" || name == "wall_time_s" || std::find(axes.begin(), axes.end(), name) != axes.end()) continue;
        const Quantity shown = quantityOf(name);
        std::vector<double> values = columns[c];
        if (std::none_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); })) continue;  // status, or no value
        for (double& v : values) v *= shown.scale;

        QCustomPlot plot;
        plot.setAntialiasedElements(QCP::aeAll);
        const QString quantity = shown.label;
        int width = 1000, height = 600;
        if (axes.size() == 1) {
            drawAgainst(plot, quantity, axes[0], columns[axisColumn[0]], values);
        } else {
            width = 900, height = 760;
            drawHeatMap(plot, quantity, axes, columns[axisColumn[0]], columns[axisColumn[1]], values);
        }
        plot.resize(width, height);
        plot.replot();
        for (const bool svg : {false, true}) {
            const QString path = out.filePath(QString::fromStdString(name) + (svg ? ".svg" : ".png"));
            QString error;
            if (!savePlot(&plot, path, width, height, svg, &error)) failures.push_back(WriteError{error.toStdString(), false});
        }
    }
    return failures;
}

}  // namespace gyro::ui
