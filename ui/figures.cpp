#include "figures.h"

#include "plotpanel.h"
#include "core/sessionfile.h"

#include <qcustomplot.h>

#include <QDir>
#include <QFileInfo>
#include <QSvgGenerator>
#include <QTemporaryFile>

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

bool savePlot(QCustomPlot* plot, const QString& path, int width, int height, bool svg, QString* error) {
    return replaceFileAtomically(
        path,
        [&](const QString& temp, QString*) {
            if (!svg) return plot->savePng(temp, width, height, 1.0);
            {
                QSvgGenerator generator;
                generator.setFileName(temp);
                generator.setSize(QSize(width, height));
                generator.setViewBox(QRect(0, 0, width, height));
                generator.setTitle(plot->objectName());
                QCPPainter painter;
                if (!painter.begin(&generator)) return false;
                plot->toPainter(&painter, width, height);
                painter.end();
            }
            return QFileInfo(temp).exists() && QFileInfo(temp).size() > 0;
        },
        error);
}

bool writeFigures(const std::vector<Sample>& samples, const Parameters& params, const std::string& dir, std::string& error) {
    if (samples.empty()) {
        error = "the run has no samples to draw";
        return false;
    }
    PlotPanel panel(nullptr, samples.size());
    panel.resize(1400, 1600);
    panel.append(samples, params);
    panel.refreshWhole(samples.back().t);
    // The plots of PlotPanel, in its order: position, w20, eta, H, energy, forces, path, axis trace.
    const std::pair<int, const char*> wanted[] = {{1, "w20"}, {0, "position"}, {6, "path"}, {7, "axis-trace"}, {2, "eta"}};
    const auto size = [](int index) { return index >= 6 ? QSize(800, 800) : QSize(1000, 560); };  // planar ones square
    // Each plot at its figure size first (decimation follows the pixel width), then one redraw.
    for (const auto& [index, name] : wanted) {
        QCustomPlot* plot = panel.plots()[static_cast<std::size_t>(index)];
        plot->resize(size(index));
        plot->setNotAntialiasedElements(QCP::aeNone);  // the live view saves time there; a figure should not
        plot->setAntialiasedElements(QCP::aeAll);
    }
    panel.refreshWhole(samples.back().t);
    const QDir out(QString::fromStdString(dir));
    for (const auto& [index, name] : wanted) {
        QCustomPlot* plot = panel.plots()[static_cast<std::size_t>(index)];
        for (const bool svg : {false, true}) {
            QString why;
            if (!savePlot(plot, out.filePath(QString(name) + (svg ? ".svg" : ".png")), size(index).width(),
                          size(index).height(), svg, &why)) {
                error = why.toStdString();
                return false;
            }
        }
    }
    return true;
}

}  // namespace gyro::ui
