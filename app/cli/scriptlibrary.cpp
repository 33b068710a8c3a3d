#include "scriptlibrary.h"

#include "pluginlibrary.h"
#include "core/files/fileio.h"

#include <cmath>

namespace gyro::app {

const char* scriptLibraryFileName() { return "libgyrosphere-script.so"; }

const ScriptEntryPoints& scriptLibrary() {
    static const ScriptEntryPoints* loaded = nullptr;
    if (loaded) return *loaded;
    std::string reasons;
    const auto matches = [](const void* p) {
        return static_cast<const ScriptEntryPoints*>(p)->interfaceVersion == kScriptInterfaceVersion;
    };
    loaded = static_cast<const ScriptEntryPoints*>(loadPlugin(scriptLibraryFileName(), GYRO_SCRIPT_ENTRY_SYMBOL, matches, reasons));
    if (loaded) return *loaded;
    throw IoError(std::string("the controller scripts' library ") + scriptLibraryFileName() +
                  " could not be loaded (a controller script needs it, with Python 3 and NumPy; a run without a "
                  "script does not):" + reasons);
}

Simulation::ControllerMaker scriptControllerMaker(const control::ControllerScript& script) {
    const ScriptEntryPoints& library = scriptLibrary();
    library.makeController(script);  // throws when the script does not load
    return [&library, script] { return library.makeController(script); };
}

std::string scriptFailureText(const control::ControllerScriptError& e) {
    const std::string when = std::isnan(e.t) ? "the controller script could not be loaded"
                                             : "the controller script failed at t = " + formatNumber(e.t) + " s";
    return when + ":\n" + e.message;
}

}  // namespace gyro::app
