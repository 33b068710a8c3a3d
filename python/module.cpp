// The module gyrosphere: its manual page (help(gyrosphere)) and the program's errors as Python's.
#include "bindings.h"
#include "observation.h"

#include "core/files/fileio.h"
#include "core/files/presets.h"

#include <QDir>
#include <QFileInfo>

#include <dlfcn.h>

namespace gyro::python {

void SignalWatch::operator()() {
    const auto now = std::chrono::steady_clock::now();
    if (now < m_next) return;
    m_next = now + std::chrono::milliseconds(50);
    py::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) {
        m_raised.emplace();
        throw PythonRaised{};
    }
}

namespace {

// The module runs inside python3, whose executable says nothing of where gyrosphere is installed:
// an installed module (PREFIX/GYRO_INSTALL_PYTHONDIR) reads PREFIX/share/gyrosphere/presets; one
// in a build tree reads the compiled-in presets only, never those of another installation.
void nameThePresetFolder() {
    Dl_info info{};
    if (dladdr(reinterpret_cast<void*>(&nameThePresetFolder), &info) == 0 || !info.dli_fname) return;
    const QString dir = QFileInfo(QString::fromLocal8Bit(info.dli_fname)).canonicalPath();
    const QString installedIn = QStringLiteral("/" GYRO_INSTALL_PYTHONDIR);
    gyro::setInstalledPresetFolder(dir.endsWith(installedIn)
        ? QDir::cleanPath(dir.chopped(installedIn.size()) + QStringLiteral("/share/gyrosphere/presets"))
        : QString());
}

}  // namespace

}  // namespace gyro::python

PYBIND11_MODULE(gyrosphere, m) {
    namespace py = pybind11;
    using namespace gyro::python;
    nameThePresetFolder();
    m.doc() = R"(gyrosphere: the simulator of a spherical robot driven by a gyro inside its shell, from Python.

The same program as the command line `gyrosphere --headless`, bound thinly: its parameter
table, presets, simulation, sessions and sweeps; no physics lives in the binding.

    import gyrosphere
    p = gyrosphere.preset("case2")          # a Parameters, dict-like: p["mu"], p["R2"]
    p["mu"] = 0.3                           # checked by the parameter table (ValueError)
    sim = gyrosphere.Simulation(p, rtol=1e-10)
    res = sim.run(2.0)                      # a Result: res["t"], res["x"], ... NumPy arrays
    res.summary["status"]                   # the headless --summary document, as a dict
    s = sim.session(); s.save("run.json")   # gyrosphere --headless --session run.json replays it
    gyrosphere.replay(gyrosphere.load_session("run.json"))
    gyrosphere.sweep({"K1": [0.5, 1, 2]}, preset="case2", duration=2, out_dir="sweep")
    sim.set_controller(lambda t, obs: (0.0, 0.1, 0.0), rate=200)  # a controller in Python
    env = gyrosphere.Env(task="goal")       # the goal task step by step: reset(seed), step(action)

Units are SI; frames are those of docs/MODEL.md (the parameter table says each row's). A
refused value raises ValueError with the command line's message, an unknown name KeyError with
the likely one. docs/user/python.md is the manual.)";
    m.attr("__version__") = GYROSPHERE_VERSION;
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const gyro::InputError& e) {
            PyErr_SetString(PyExc_ValueError, e.what());
        } catch (const gyro::IoError& e) {
            PyErr_SetString(PyExc_OSError, e.what());
        }
    });
    bindParameters(m);
    bindResult(m);
    bindSimulation(m);
    bindSessions(m);
    bindSweeps(m);
    bindObservation(m);
    bindEnv(m);
}
