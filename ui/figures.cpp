#include "figures.h"

#include "plotpanel.h"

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

bool savePlotSvg(QCustomPlot* plot, const QString& path, int width, int height) {
    // Written beside, then renamed: a failed write leaves no half picture.
    const QString temp = path + ".part";
    {
        QSvgGenerator svg;
        svg.setFileName(temp);
        svg.setSize(QSize(width, height));
        svg.setViewBox(QRect(0, 0, width, height));
        svg.setTitle(plot->objectName());
        QCPPainter painter;
        if (!painter.begin(&svg)) return false;
        plot->toPainter(&painter, width, height);
        painter.end();
    }
    if (!QFileInfo(temp).exists() || QFileInfo(temp).size() == 0) return false;
    QFile::remove(path);
    return QFile::rename(temp, path);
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
    const QDir out(QString::fromStdString(dir));
    for (const auto& [index, name] : wanted) {
        QCustomPlot* plot = panel.plots()[static_cast<std::size_t>(index)];
        const bool square = index >= 6;
        const int w = square ? 800 : 1000, h = square ? 800 : 560;
        plot->resize(w, h);
        plot->setNotAntialiasedElements(QCP::aeNone);  // the live view saves time there; a figure should not
        plot->setAntialiasedElements(QCP::aeAll);
        panel.refreshWhole(samples.back().t);
        const QString png = out.filePath(QString(name) + ".png"), svg = out.filePath(QString(name) + ".svg");
        if (!plot->savePng(png, w, h, 1.0)) {
            error = "cannot write '" + png.toStdString() + "'";
            return false;
        }
        if (!savePlotSvg(plot, svg, w, h)) {
            error = "cannot write '" + svg.toStdString() + "'";
            return false;
        }
    }
    return true;
}

}  // namespace gyro::ui
