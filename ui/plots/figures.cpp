#include "figures.h"

#include "ui/timeline/eventmarkers.h"
#include "plotpanel.h"

#include "core/physics/model.h"

#include <qcustomplot.h>

#include <QDir>
#include <QFileInfo>
#include <QSvgGenerator>
#include <QBuffer>
#include <QCoreApplication>
#include <QTemporaryFile>

#include <algorithm>
#include <cmath>

namespace gyro::ui {

bool prepareFigureFolder(const std::string& dir, std::string& error) {
    const QString path = QString::fromStdString(dir);
    if (!QDir().mkpath(path)) {
        error = "cannot make the folder '" + dir + "'";
        return false;
    }
    QTemporaryFile probe(QDir(path).filePath("gyrosphere-XXXXXX"));
    if (!probe.open()) {
        error = "cannot write into '" + dir + "' (" + probe.errorString().toStdString() + ")";
        return false;
    }
    return true;
}

QByteArray pngBytes(const QImage& image) {
    QByteArray bytes;
    QBuffer buffer(&bytes);
    if (image.isNull() || !buffer.open(QIODevice::WriteOnly) || !image.save(&buffer, "PNG")) return {};
    return bytes;
}

QString tr(const char* text) { return QCoreApplication::translate("gyro::ui", text); }

namespace {

QByteArray plotPicture(QCustomPlot* plot, int width, int height, bool svg) {
    if (!svg) {
        QImage image = plot->toPixmap(width, height, 1.0).toImage();
        const int dotsPerMeter = qRound(96 / 0.0254);  // 96 dpi, as QCustomPlot::savePng marks it
        image.setDotsPerMeterX(dotsPerMeter);
        image.setDotsPerMeterY(dotsPerMeter);
        return pngBytes(image);
    }
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    QSvgGenerator generator;
    generator.setOutputDevice(&buffer);
    generator.setSize(QSize(width, height));
    generator.setViewBox(QRect(0, 0, width, height));
    generator.setTitle(plot->objectName());
    QCPPainter painter;
    if (!painter.begin(&generator)) return {};
    plot->toPainter(&painter, width, height);
    painter.end();
    return bytes;
}


// The reference a goal run is measured against: the baseline holds its goal point, the goal
// controller follows its path (a point too, for path = point).
control::PathSettings referenceOf(const Parameters& p) {
    control::PathSettings path = pathSettings(p);
    if (p.controller == ControllerKind::Baseline) path.kind = control::PathKind::Point;
    return path;
}

// s: how long the reference takes to run its whole path once (0 for a point).
double pathDuration(const control::PathSettings& path) {
    if (path.speed <= 0) return 0;
    switch (path.kind) {
    case control::PathKind::Point: return 0;
    case control::PathKind::Circle: return 2 * M_PI * path.radius / path.speed;
    case control::PathKind::Figure8: return 4 * M_PI * path.radius / path.speed;
    case control::PathKind::Waypoints: {
        double length = 0;
        for (std::size_t i = 0; i + 1 < path.waypoints.size(); ++i)
            length += std::hypot(path.waypoints[i + 1].x() - path.waypoints[i].x(), path.waypoints[i + 1].y() - path.waypoints[i].y());
        return length / path.speed;
    }
    }
    return 0;
}

// A goal run's two figures: the centre's track on the floor against the goal and the path it
// follows (its waypoints, circle or figure eight), at equal scales; and its distance to them
// over time. Measured against the goal in force at the end.
void writeGoalFigures(const std::vector<Sample>& samples, const Parameters& params, const QDir& out, QSize chosen,
                      std::vector<WriteError>& failures) {
    const control::PathSettings path = referenceOf(params);
    const bool point = path.kind == control::PathKind::Point;
    QCustomPlot floor, error;
    styleAxes(&floor, point ? tr("Track of the centre against the goal") : tr("Track of the centre against the path"),
              tr("x (m)"), tr("y (m)"));
    styleAxes(&error, point ? tr("Distance to the goal") : tr("Distance to the path"), tr("t (s)"), tr("distance (mm)"));
    QVector<double> t, x, y, d;
    for (const Sample& s : samples) {
        t.push_back(s.t);
        x.push_back(s.x[idx::r0]);
        y.push_back(s.x[idx::r0 + 1]);
        d.push_back(1e3 * control::distanceToPath(path, vec3At(s.x, idx::r0)));
    }
    auto* track = new QCPCurve(floor.xAxis, floor.yAxis);
    track->setData(t, x, y);
    track->setName(tr("centre"));
    track->setPen(QPen(QColor(31, 119, 180), 2));
    double xMin = *std::min_element(x.begin(), x.end()), xMax = *std::max_element(x.begin(), x.end());
    double yMin = *std::min_element(y.begin(), y.end()), yMax = *std::max_element(y.begin(), y.end());
    const auto take = [&](double px, double py) {
        xMin = std::min(xMin, px), xMax = std::max(xMax, px), yMin = std::min(yMin, py), yMax = std::max(yMax, py);
    };
    if (!point) {
        auto* reference = new QCPCurve(floor.xAxis, floor.yAxis);
        const double whole = pathDuration(path);
        QVector<double> s, rx, ry;
        for (int i = 0; i <= 2000; ++i) {
            const control::Reference r = control::referenceAt(path, whole * i / 2000.0);
            s.push_back(i), rx.push_back(r.position.x()), ry.push_back(r.position.y());
            take(r.position.x(), r.position.y());
        }
        reference->setData(s, rx, ry);
        reference->setName(tr("path"));
        reference->setPen(QPen(QColor(150, 150, 150), 1.5, Qt::DashLine));
    }
    auto* marks = floor.addGraph();
    marks->setLineStyle(QCPGraph::lsNone);
    if (path.kind == control::PathKind::Waypoints) {
        for (const Vec3& w : path.waypoints) marks->addData(w.x(), w.y()), take(w.x(), w.y());
        marks->setName(tr("waypoints"));
    } else {
        marks->addData(path.goal.x(), path.goal.y());
        take(path.goal.x(), path.goal.y());
        marks->setName(point ? tr("goal") : tr("goal (centre)"));
    }
    marks->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCrossCircle, QColor(200, 40, 30), 12));
    const QSize floorSize = chosen.isValid() && !chosen.isEmpty() ? chosen : QSize(800, 800);
    const QSize errorSize = chosen.isValid() && !chosen.isEmpty() ? chosen : QSize(1000, 560);
    // Equal scales: the larger span, with a margin, on both axes.
    const double span = 1.1 * std::max({xMax - xMin, yMax - yMin, 0.05});
    floor.xAxis->setRange((xMin + xMax) / 2 - span / 2, (xMin + xMax) / 2 + span / 2);
    floor.yAxis->setRange((yMin + yMax) / 2 - span / 2, (yMin + yMax) / 2 + span / 2);
    auto* distance = error.addGraph();
    distance->setData(t, d, true);
    distance->setName(point ? tr("distance to the goal") : tr("distance to the path"));
    distance->setPen(QPen(QColor(31, 119, 180), 1.5));
    error.rescaleAxes();
    error.yAxis->setRangeLower(0);
    for (auto* plot : {&floor, &error}) {
        plot->legend->setVisible(true);
        plot->setNotAntialiasedElements(QCP::aeNone);
        plot->setAntialiasedElements(QCP::aeAll);
    }
    floor.resize(floorSize);
    error.resize(errorSize);
    floor.replot();
    error.replot();
    const std::pair<QCustomPlot*, const char*> figures[] = {{&floor, "goal-track"}, {&error, "goal-distance"}};
    for (const auto& [plot, name] : figures) {
        const QSize size = plot == &floor ? floorSize : errorSize;
        for (const bool svg : {false, true}) {
            const QString file = out.filePath(QString(name) + (svg ? ".svg" : ".png"));
            const QByteArray bytes = plotPicture(plot, size.width(), size.height(), svg);
            WriteError e;
            if (bytes.isEmpty())
                failures.push_back({"cannot write '" + file.toStdString() + "': the plot could not be drawn", false});
            else if (!writeFileAtomically(file, bytes, &e))
                failures.push_back(e);
        }
    }
}

}  // namespace

bool savePlot(QCustomPlot* plot, const QString& path, int width, int height, bool svg, QString* error) {
    const QByteArray bytes = plotPicture(plot, width, height, svg);
    if (bytes.isEmpty()) {
        if (error) *error = QString("cannot write '%1': the plot could not be drawn").arg(path);
        return false;
    }
    return writeFileAtomically(path, bytes, error);
}

std::vector<WriteError> writeFigures(const std::vector<Sample>& samples, const Parameters& params, const std::string& dir,
                                     const std::vector<RunEvent>& events, QSize chosen) {
    if (samples.empty()) return {WriteError{"the run has no samples to draw", false}};
    PlotPanel panel(nullptr, samples.size());
    panel.markers()->setEvents(events);
    panel.resize(1400, 1600);
    panel.append(samples, params);
    panel.refreshWhole(samples.back().t);
    // The plots of PlotPanel, in its order: position, w20, eta, H, energy, forces, path, axis trace.
    const std::pair<int, const char*> wanted[] = {{1, "w20"}, {0, "position"}, {6, "path"}, {7, "axis-trace"}, {2, "eta"}};
    const auto size = [chosen](int index) {
        if (chosen.isValid() && !chosen.isEmpty()) return chosen;
        return index >= 6 ? QSize(800, 800) : QSize(1000, 560);  // planar ones square
    };
    // Each plot at its figure size first (decimation follows the pixel width), then one redraw.
    for (const auto& [index, name] : wanted) {
        QCustomPlot* plot = panel.plots()[static_cast<std::size_t>(index)];
        plot->resize(size(index));
        plot->setNotAntialiasedElements(QCP::aeNone);  // the live view saves time there; a figure should not
        plot->setAntialiasedElements(QCP::aeAll);
    }
    panel.refreshWhole(samples.back().t);
    const QDir out(QString::fromStdString(dir));
    std::vector<WriteError> failures;
    for (const auto& [index, name] : wanted) {
        QCustomPlot* plot = panel.plots()[static_cast<std::size_t>(index)];
        for (const bool svg : {false, true}) {
            const QString path = out.filePath(QString(name) + (svg ? ".svg" : ".png"));
            const QByteArray bytes = plotPicture(plot, size(index).width(), size(index).height(), svg);
            WriteError error;
            if (bytes.isEmpty())
                failures.push_back({"cannot write '" + path.toStdString() + "': the plot could not be drawn", false});
            else if (!writeFileAtomically(path, bytes, &error))
                failures.push_back(error);
        }
    }
    if (params.controller == ControllerKind::Goal || params.controller == ControllerKind::Baseline)
        writeGoalFigures(samples, params, out, chosen, failures);
    return failures;
}

}  // namespace gyro::ui
