// The window's half of the program, kept in its own shared library (libgyrosphere-window.so) so
// that a headless run loads Qt Core alone, not Qt Gui, Widgets, Qt3D and QCustomPlot. The
// program loads it with dlopen on first need (a window, --screenshot, --figures); everything that
// needs a widget, a picture or a GL context is reached through these entry points.
#pragma once

#include "cli.h"
#include "core/files/fileio.h"
#include "core/physics/events.h"
#include "core/physics/simulation.h"

#include <string>
#include <vector>

namespace gyro::app {

// Changes whenever WindowEntryPoints or a type it passes changes: a library of another build is
// refused rather than called.
constexpr int kWindowInterfaceVersion = 5;

// What the program lends the window's library, which does not link the command line's code.
struct ProgramServices {
    // The maker of a controller script's controller (scriptlibrary.h: the interpreter's library is
    // loaded on first use); throws IoError when it cannot be loaded, ControllerScriptError when the
    // script does not load.
    Simulation::ControllerMaker (*scriptController)(const control::ControllerScript& script);
};

struct WindowEntryPoints {
    int interfaceVersion;
    unsigned commandLineSize;  // sizeof(CommandLine) in the library's build
    // The window (or the --run-for / --screenshot run); the program's exit code.
    int (*runWindow)(int& argc, char** argv, const CommandLine& cl, const ProgramServices& services);
    // Makes the folder of --figures if needed and checks that files can be written there.
    bool (*prepareFigureFolder)(const std::string& dir, std::string& error);
    // The standard figures of a run as PNG and SVG (ui/plots/figures.h), drawn offscreen by an
    // application object of their own, the run's events marked on the time plots, width x height
    // pixels each (0 x 0: each figure's own size); every file that failed, each with its reason.
    std::vector<WriteError> (*writeFigures)(const std::vector<Sample>& samples, const Parameters& params,
                                            const std::string& dir, const std::vector<RunEvent>& events, int width,
                                            int height);
    // A sweep's figures from the text of its sweep.csv and its swept columns (ui/plots/sweepfigures.h),
    // drawn the same way; every file that failed.
    std::vector<WriteError> (*writeSweepFigures)(const std::string& table, const std::vector<std::string>& axes,
                                                 const std::string& dir);
};

// What the program says when the window has no display to open on: `why` names the cause
// ("DISPLAY is not set", or Qt's own words on the display or platform it could not start).
inline std::string noDisplayMessage(const std::string& why) {
    return "no display to open the window on (" + why +
           "); run with --headless, under xvfb-run, or with QT_QPA_PLATFORM=offscreen";
}

// The C name of the library's one exported function, which returns its entry points.
#define GYRO_WINDOW_ENTRY_SYMBOL "gyrosphere_window_entry_points"

// The library's file name, and where it is looked for, relative to the program's own folder:
// the installed tree (bin/ -> lib/gyrosphere/), then the build tree (bin/ -> lib/).
const char* windowLibraryFileName();
std::vector<std::string> windowLibraryCandidates();

// Loads the library on first use; throws IoError naming every place looked in and why it could
// not be loaded (exit code 4: the installation is incomplete).
const WindowEntryPoints& windowLibrary();

}  // namespace gyro::app
