// The embedded Python interpreter that runs controller scripts, kept in a library of its own
// (libgyrosphere-script.so, python/script) so that a run without a script loads no Python: the
// program loads it with dlopen when a script is first used, as it loads the window's library.
#pragma once

#include "core/control/script.h"
#include "core/physics/simulation.h"

#include <memory>
#include <string>

namespace gyro::app {

// Changes whenever ScriptEntryPoints or a type it passes changes.
constexpr int kScriptInterfaceVersion = 1;

struct ScriptEntryPoints {
    int interfaceVersion;
    // A new controller running the script: its top level is run afresh in a namespace of its own
    // (its globals start as they did on the first run), then RATE and control are read. Each
    // call of control that raises or takes longer than control::kScriptCallLimit throws
    // ControllerScriptError from sample(); a script that does not load throws it from here.
    std::unique_ptr<control::Controller> (*makeController)(const control::ControllerScript& script);
};

#define GYRO_SCRIPT_ENTRY_SYMBOL "gyrosphere_script_entry_points"

const char* scriptLibraryFileName();

// Loads the library on first use; throws IoError naming every place looked in and why.
const ScriptEntryPoints& scriptLibrary();

// The maker of the script's controller for Simulation::useController and replaySession, after a
// first controller was made from it (so that a script that does not load is refused before any
// run: ControllerScriptError).
Simulation::ControllerMaker scriptControllerMaker(const control::ControllerScript& script);

// What the program says of a script's failure: the time of the call and Python's traceback.
std::string scriptFailureText(const control::ControllerScriptError& e);

}  // namespace gyro::app
