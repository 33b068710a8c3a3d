// The entry points of libgyrosphere-window.so (app/windowlibrary.h): the window and the figures.
#include "gui.h"
#include "windowlibrary.h"
#include "ui/figures.h"

#include <QApplication>

#include <memory>

namespace gyro::app {

namespace {

std::vector<WriteError> writeFiguresOffscreen(const std::vector<Sample>& samples, const Parameters& params,
                                              const std::string& dir) {
    // The plots need an application object; the offscreen platform needs no display.
    std::unique_ptr<QApplication> own;
    if (!QCoreApplication::instance()) {
        if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
        static int argc = 1;
        static char name[] = "gyrosphere";
        static char* argv[] = {name, nullptr};
        own = std::make_unique<QApplication>(argc, argv);
        keepNumbersInCLocale();
    }
    return ui::writeFigures(samples, params, dir);
}

const WindowEntryPoints kEntryPoints{kWindowInterfaceVersion, sizeof(CommandLine), &runGui, &ui::prepareFigureFolder,
                                     &writeFiguresOffscreen};

}  // namespace

}  // namespace gyro::app

extern "C" __attribute__((visibility("default"))) const gyro::app::WindowEntryPoints* gyrosphere_window_entry_points() {
    return &gyro::app::kEntryPoints;
}
