// The standard figures of a run as PNG and SVG, drawn by the window's own plotting code
// offscreen: w20 (nutation), x and y, the top view of the path, the gyro-axis trace on the
// floor plane and the tilt eta, each with labelled axes and units.
#pragma once

#include "core/physics/events.h"
#include "core/files/fileio.h"
#include "core/physics/simulation.h"

#include <QSize>

#include <string>
#include <vector>

class QByteArray;
class QCustomPlot;
class QImage;
class QString;

namespace gyro::ui {

// The figures' words in the current language: lupdate files a tr() of a free function under its
// namespace, gyro::ui, and so does this.
QString tr(const char* text);

// Makes the folder if needed and checks that files can be written there.
bool prepareFigureFolder(const std::string& dir, std::string& error);

// Writes w20, position, path, axis-trace and eta as .png and .svg into dir, the run's events
// marked on the time plots as in the window. Needs a QApplication (the offscreen platform will
// do). Returns every file that failed, each named with its reason; empty when all were written.
// Each at size when it is valid (--figure-size), else at its own (1000x560, the planar ones 800x800).
std::vector<WriteError> writeFigures(const std::vector<Sample>& samples, const Parameters& params, const std::string& dir,
                                     const std::vector<RunEvent>& events = {}, QSize size = QSize());

// One plot as PNG or SVG (vector, for slides and papers), width x height in pixels, drawn in
// memory and then written whole; false with the reason in error.
bool savePlot(QCustomPlot* plot, const QString& path, int width, int height, bool svg, QString* error);

// A picture as the bytes of a PNG file, drawn in memory: writing the file is then one checked
// write (Qt's PNG writer does not report a failed write).
QByteArray pngBytes(const QImage& image);

}  // namespace gyro::ui
