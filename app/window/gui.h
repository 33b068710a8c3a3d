// The windowed program: the main window, and the --run-for / --screenshot run.
#pragma once

#include "app/cli/cli.h"
#include "app/cli/windowlibrary.h"

#include <string>

namespace gyro::app {

int runGui(int& argc, char** argv, const CommandLine& cl, const ProgramServices& services);

// Numbers in files and on the terminal stay in the C locale whatever the user's locale: called
// right after every QApplication is made (Qt sets LC_NUMERIC from the environment).
void keepNumbersInCLocale();

// Qt ends the process with SIGABRT when its platform cannot start (no X server at DISPLAY, a
// QT_QPA_PLATFORM it does not have). Around the making of an application object, the program
// ends instead with exit code 2 and "gyrosphere: error: " + failure(Qt's reason), having removed
// its temporary files; Qt's other messages of that time are passed on once it has started.
class PlatformStart {
public:
    explicit PlatformStart(std::string (*failure)(const std::string& reason));
    ~PlatformStart();  // the application has started
    PlatformStart(const PlatformStart&) = delete;
    PlatformStart& operator=(const PlatformStart&) = delete;
};

}  // namespace gyro::app
