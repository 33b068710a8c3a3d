// A controller script's file (core/control/script.h), read through the program's one file reader
// for the command line and the window alike.
#pragma once

#include "fileio.h"
#include "core/control/script.h"
#include "core/physics/parameters.h"

#include <string>

namespace gyro {

constexpr long long kMaxScriptBytes = 1 << 20;

// A regular file of at most kMaxScriptBytes of UTF-8 text without control characters but tab
// and newline ("\r\n" is read as "\n"), not empty. Throws InputError naming the file and why,
// IoError when reading fails.
control::ControllerScript readControllerScript(const std::string& path);

}  // namespace gyro
