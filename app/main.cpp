// gyrosphere's entry point: the command line, the headless runner and (later) the window.
#include "cli.h"
#include "gui.h"
#include "headless.h"

#include <iostream>

int main(int argc, char** argv) {
    using namespace gyro;
    std::vector<std::string> args(argv + 1, argv + argc);
    app::CommandLine cl;
    try {
        cl = app::parseCommandLine(args);
    } catch (const InputError& e) {
        std::cerr << "gyrosphere: error: " << e.what() << "\n";
        return app::kExitBadInput;
    }
    if (cl.help) {
        std::cout << app::helpText();
        return app::kExitOk;
    }
    if (cl.version) {
        std::cout << "gyrosphere " GYROSPHERE_VERSION "\n";
        return app::kExitOk;
    }
    if (cl.listParams) {
        std::cout << app::parameterListText();
        return app::kExitOk;
    }
    if (!cl.headless) return app::runGui(argc, argv, cl);
    try {
        return app::runHeadless(cl, std::cout, std::cerr);
    } catch (const InputError& e) {
        std::cerr << "gyrosphere: error: " << e.what() << "\n";
        return app::kExitBadInput;
    }
}
