#include "windowlibrary.h"

#include "pluginlibrary.h"

namespace gyro::app {

const char* windowLibraryFileName() { return "libgyrosphere-window.so"; }

std::vector<std::string> windowLibraryCandidates() { return pluginCandidates(windowLibraryFileName()); }

const WindowEntryPoints& windowLibrary() {
    static const WindowEntryPoints* loaded = nullptr;
    if (loaded) return *loaded;
    std::string reasons;
    const auto matches = [](const void* p) {
        const auto* points = static_cast<const WindowEntryPoints*>(p);
        return points->interfaceVersion == kWindowInterfaceVersion && points->commandLineSize == sizeof(CommandLine);
    };
    loaded = static_cast<const WindowEntryPoints*>(loadPlugin(windowLibraryFileName(), GYRO_WINDOW_ENTRY_SYMBOL, matches, reasons));
    if (loaded) return *loaded;
    throw IoError(std::string("the window's library ") + windowLibraryFileName() +
                  " could not be loaded (the window, --screenshot and --figures need it; a headless run "
                  "without --figures does not):" + reasons);
}

}  // namespace gyro::app
