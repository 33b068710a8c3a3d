// gyrosphere's entry point: the command line, the headless runner, sweeps and the window.
#include "app/cli/cli.h"
#include "app/cli/headless.h"
#include "app/cli/scriptlibrary.h"
#include "app/cli/windowlibrary.h"
#include "core/files/fileio.h"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <new>

int main(int argc, char** argv) {
    using namespace gyro;
    removeTemporaryFilesOnSignals();
    std::vector<std::string> args(argv + 1, argv + argc);
    app::CommandLine cl;
    try {
        cl = app::parseCommandLine(args);
    } catch (const InputError& e) {
        std::cerr << "gyrosphere: error: " << e.what() << "\n";
        return app::kExitBadInput;
    } catch (const IoError& e) {
        std::cerr << "gyrosphere: error: " << e.what() << "\n";
        return app::kExitIoFailure;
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
    if (!cl.headless) {
        // Without a display Qt would abort with a platform-plugin message; say what to do instead.
        // An empty variable names no display. A display that cannot be reached, or a platform Qt
        // does not have, is found when the window's application starts.
        const auto given = [](const char* name) {
            const char* value = std::getenv(name);
            return value && *value;
        };
        if (!given("DISPLAY") && !given("WAYLAND_DISPLAY") && !given("QT_QPA_PLATFORM")) {
            std::cerr << "gyrosphere: error: " << app::noDisplayMessage("DISPLAY is not set") << "\n";
            return app::kExitBadInput;
        }
        try {
            return app::windowLibrary().runWindow(argc, argv, cl, app::ProgramServices{&app::scriptControllerMaker});
        } catch (const IoError& e) {
            std::cerr << "gyrosphere: error: " << e.what() << "\n";
            return app::kExitIoFailure;
        }
    }
    int code = app::kExitOk;
    try {
        code = app::runHeadless(cl, std::cout, std::cerr);
    } catch (const InputError& e) {
        std::cerr << "gyrosphere: error: " << e.what() << "\n";
        return app::kExitBadInput;
    } catch (const IoError& e) {
        std::cerr << "gyrosphere: error: " << e.what() << "\n";
        return app::kExitIoFailure;
    } catch (const std::bad_alloc&) {
        // The machine's limit (ulimit -v, a cgroup): the files under way were removed on the
        // way out, as on any other failure.
        std::cerr << "gyrosphere: error: out of memory (" << std::strerror(ENOMEM) << ")\n";
        return app::kExitIoFailure;
    }
    // The human summary itself may not have been written (standard output on a full disk).
    std::cout.flush();
    if (std::fflush(stdout) != 0 || std::ferror(stdout) || !std::cout) {
        std::cerr << "gyrosphere: error: cannot write standard output (" << std::strerror(errno) << ")\n";
        return app::kExitIoFailure;
    }
    return code;
}
