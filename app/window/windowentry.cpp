// The entry points of libgyrosphere-window.so (app/cli/windowlibrary.h): the window and the figures.
#include "gui.h"
#include "app/cli/windowlibrary.h"
#include "ui/plots/figures.h"
#include "ui/plots/sweepfigures.h"
#include "ui/widgets/translation.h"

#include <QApplication>

#include <memory>
#include <optional>
#include <string>

namespace gyro::app {

namespace {

// The plots need an application object; the offscreen platform needs no display.
std::unique_ptr<QApplication> applicationForFigures() {
    if (QCoreApplication::instance()) return nullptr;
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
    static int argc = 1;
    static char name[] = "gyrosphere";
    static char* argv[] = {name, nullptr};
    const auto failure = [](const std::string& reason) {
        return "option --figures: the figures cannot be drawn: Qt's platform " +
               qEnvironmentVariable("QT_QPA_PLATFORM").toStdString() + " does not start (" + reason +
               "); unset QT_QPA_PLATFORM to draw them offscreen";
    };
    std::optional<PlatformStart> starting(std::in_place, +failure);
    auto own = std::make_unique<QApplication>(argc, argv);
    starting.reset();
    keepNumbersInCLocale();
    ui::installTranslators(*own);  // the figures' titles and axes in the locale's language, as the window's
    return own;
}

std::vector<WriteError> writeFiguresOffscreen(const std::vector<Sample>& samples, const Parameters& params,
                                              const std::string& dir, const std::vector<RunEvent>& events, int width,
                                              int height) {
    const auto own = applicationForFigures();
    return ui::writeFigures(samples, params, dir, events, width > 0 && height > 0 ? QSize(width, height) : QSize());
}

std::vector<WriteError> writeSweepFiguresOffscreen(const std::string& table, const std::vector<std::string>& axes,
                                                   const std::string& dir) {
    const auto own = applicationForFigures();
    return ui::writeSweepFigures(table, axes, dir);
}

const WindowEntryPoints kEntryPoints{kWindowInterfaceVersion, sizeof(CommandLine), &runGui, &ui::prepareFigureFolder,
                                     &writeFiguresOffscreen, &writeSweepFiguresOffscreen};

}  // namespace

}  // namespace gyro::app

extern "C" __attribute__((visibility("default"))) const gyro::app::WindowEntryPoints* gyrosphere_window_entry_points() {
    return &gyro::app::kEntryPoints;
}
