// The windowed program: the main window, and the --run-for / --screenshot run.
#pragma once

#include "cli.h"

namespace gyro::app {

int runGui(int& argc, char** argv, const CommandLine& cl);

}  // namespace gyro::app
