// The program's libraries that are loaded only when needed (the window's, the script
// interpreter's): where they are looked for and how they are opened.
#pragma once

#include <string>
#include <vector>

namespace gyro::app {

// Where a library of the program is looked for, relative to the program's own folder: the
// installed tree (bin/ -> lib/gyrosphere/), then the build tree (bin/ -> lib/).
std::vector<std::string> pluginCandidates(const char* fileName);

// Opens the first candidate whose exported function `symbol` returns entry points that
// `matches` accepts, and returns them (the library stays loaded until the program ends); null
// with `reasons` naming every place looked in and why it was passed over.
const void* loadPlugin(const char* fileName, const char* symbol, bool (*matches)(const void* points),
                       std::string& reasons);

}  // namespace gyro::app
