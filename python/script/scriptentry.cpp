// libgyrosphere-script.so: the embedded Python interpreter that runs controller scripts, behind
// the entry points of app/cli/scriptlibrary.h. A script's controller is sampled: control(t, obs)
// is called RATE times a second on the simulation's thread and its torque held in between.
#include "app/cli/scriptlibrary.h"
#include "python/observation.h"

#include "core/physics/parameters.h"

#include <pybind11/embed.h>

#include <dlfcn.h>

#include <chrono>
#include <cmath>
#include <condition_variable>
#include <mutex>
#include <optional>
#include <thread>

namespace gyro::python {

namespace {

using Clock = std::chrono::steady_clock;

// The interpreter, started once for the program's life and never ended, without Python's signal
// handlers (Ctrl+C and SIGTERM stay the program's), as the build's interpreter (GYRO_PYTHON: its
// standard library and packages). The thread that starts it gives the GIL up; every call into
// Python takes it. Throws ControllerScriptError when Python or NumPy cannot start.
void startInterpreter() {
    static std::once_flag once;
    static std::string failure;
    std::call_once(once, [] {
        // This library was loaded on its own (RTLD_LOCAL): the extension modules Python imports
        // (NumPy's) find Python's own symbols only once libpython is global.
        Dl_info python{};
        if (::dladdr(reinterpret_cast<void*>(&Py_InitializeFromConfig), &python) != 0 && python.dli_fname != nullptr)
            ::dlopen(python.dli_fname, RTLD_NOW | RTLD_GLOBAL | RTLD_NOLOAD);
        PyConfig config;
        PyConfig_InitIsolatedConfig(&config);
        config.isolated = 0;
        config.use_environment = 1;
        config.install_signal_handlers = 0;
        PyConfig_SetBytesString(&config, &config.program_name, GYRO_PYTHON_EXECUTABLE);
        try {
            py::initialize_interpreter(&config, 0, nullptr, false);
        } catch (const std::runtime_error& e) {
            failure = std::string("Python could not start: ") + e.what() + "\n";
            return;
        }
        try {
            py::module_::import("numpy");  // the observation's arrays
        } catch (py::error_already_set& e) {
            failure = std::string("Python could not import NumPy, which controller scripts use:\n") + e.what() + "\n";
        }
        PyEval_SaveThread();
    });
    if (!failure.empty()) throw control::ControllerScriptError{NAN, failure};
}

// Stops a call into a script that takes longer than control::kScriptCallLimit: a thread of its
// own waits for the call's deadline, then raises TimeoutError in the calling thread (Python sees
// it at its next bytecode; a call blocked inside C code, such as time.sleep, sees it when it
// returns). One call at a time per watch.
class CallWatch {
public:
    CallWatch() : m_thread([this] { watch(); }) {}
    ~CallWatch() {
        {
            std::lock_guard lock(m_mutex);
            m_quit = true;
        }
        m_changed.notify_all();
        m_thread.join();
    }
    // The GIL held, the call about to start.
    void begin() {
        std::lock_guard lock(m_mutex);
        m_caller = PyThreadState_Get()->thread_id;
        m_deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(control::kScriptCallLimit));
        m_active = true;
        m_fired = false;
        ++m_call;
        m_changed.notify_all();
    }
    // The GIL held, the call over: whether the watch interrupted it (a TimeoutError it did not
    // see yet is taken back).
    bool end() {
        bool fired = false;
        {
            std::lock_guard lock(m_mutex);
            m_active = false;
            fired = m_fired;
        }
        m_changed.notify_all();
        if (fired) PyThreadState_SetAsyncExc(m_caller, nullptr);
        return fired;
    }

private:
    void watch() {
        std::unique_lock lock(m_mutex);
        while (!m_quit) {
            m_changed.wait(lock, [&] { return m_quit || m_active; });
            if (m_quit) return;
            const long call = m_call;
            const auto over = [&] { return m_quit || !m_active || m_call != call; };
            if (m_changed.wait_until(lock, m_deadline, over)) continue;
            lock.unlock();
            const PyGILState_STATE gil = PyGILState_Ensure();
            lock.lock();
            if (!over()) {
                PyThreadState_SetAsyncExc(m_caller, PyExc_TimeoutError);
                m_fired = true;
            }
            lock.unlock();
            PyGILState_Release(gil);
            lock.lock();
            m_changed.wait(lock, over);
        }
    }

    std::mutex m_mutex;
    std::condition_variable m_changed;
    unsigned long m_caller = 0;
    Clock::time_point m_deadline;
    long m_call = 0;
    bool m_active = false, m_fired = false, m_quit = false;
    std::thread m_thread;  // last: started when the rest is ready
};

// Python's own report of an error: "Traceback (most recent call last): ... TypeError: ...".
std::string tracebackText(py::error_already_set& e) {
    try {
        const py::object none = py::none();
        const py::list lines = py::module_::import("traceback").attr("format_exception")(
            e.type(), e.value() ? e.value() : none, e.trace() ? e.trace() : none);
        std::string text;
        for (const py::handle line : lines) text += line.cast<std::string>();
        return text;
    } catch (const py::error_already_set&) {
        return std::string(e.what()) + "\n";
    }
}

class ScriptController final : public control::Controller {
public:
    explicit ScriptController(const control::ControllerScript& script) : m_file(script.file) {
        startInterpreter();
        py::gil_scoped_acquire gil;
        try {
            load(script);
        } catch (...) {
            m_py.reset();  // with the GIL held
            throw;
        }
    }

    ~ScriptController() override {
        py::gil_scoped_acquire gil;
        m_py.reset();
    }

    double samplePeriod() const override { return m_period; }
    Vec3 torque(const control::Observation&) const override { return m_held; }
    Vec3 sample(const control::Observation& o) override {
        py::gil_scoped_acquire gil;
        watched(o.t, "control(t, obs)", [&] {
            PyObject* obs = m_py->observation.update(o);
            const py::object out = m_py->control(py::handle(m_py->observation.time()), py::handle(obs));
            m_held = returnedTorque(out.ptr(), o.t);
        });
        return m_held;
    }

private:
    // Runs the script's top level in a namespace of its own and reads RATE and control (the GIL held).
    void load(const control::ControllerScript& script) {
        m_py.emplace();
        watched(NAN, "its top level", [&] {
            // Tracebacks quote the script's lines from the source itself, also where the file is gone.
            const py::str source(script.source);
            py::module_::import("linecache").attr("cache")[py::str(m_file)] =
                py::make_tuple(script.source.size(), py::none(), source.attr("splitlines")(true), py::str(m_file));
            m_py->globals["__builtins__"] = py::module_::import("builtins");
            m_py->globals["__name__"] = "__gyrosphere_controller__";
            m_py->globals["__file__"] = m_file;
            const py::module_ builtins = py::module_::import("builtins");
            builtins.attr("exec")(builtins.attr("compile")(source, m_file, "exec"), m_py->globals);
        });
        if (!m_py->globals.contains("RATE")) fail("defines no RATE (the control rate in Hz, for example RATE = 200)");
        const py::object rate = m_py->globals["RATE"];
        if (!py::isinstance<py::int_>(rate) && !py::isinstance<py::float_>(rate))
            fail("RATE = " + py::repr(rate).cast<std::string>() + " is not allowed (allowed: a number in (0, 1e6] Hz)");
        const double hz = rate.cast<double>();
        if (!(std::isfinite(hz) && hz > 0 && hz <= 1e6))
            fail("RATE = " + formatNumber(hz) + " is out of range (allowed: a number in (0, 1e6] Hz)");
        m_period = 1.0 / hz;
        if (!m_py->globals.contains("control") || !PyCallable_Check(m_py->globals["control"].ptr()))
            fail("defines no function control(t, obs) (it returns the three motor torques, N m in the case frame)");
        m_py->control = m_py->globals["control"];
    }

    struct Python {
        py::dict globals;
        py::object control;
        ObservationObject observation;  // the same gyrosphere.Observation as the module's set_controller
    };

    [[noreturn]] void fail(const std::string& why) const {
        throw control::ControllerScriptError{NAN, m_file + " " + why};
    }

    // Runs f (the GIL held) under the watch; a Python error or a call over the limit becomes a
    // ControllerScriptError at t with the traceback.
    template <class F>
    void watched(double t, const char* what, F f) {
        const auto overTime = [&] {
            return m_file + ": " + what + " took longer than " + formatNumber(control::kScriptCallLimit) +
                   " s (the limit of one call of a controller script) and was stopped";
        };
        m_watch.begin();
        try {
            f();
        } catch (py::error_already_set& e) {
            const bool fired = m_watch.end();
            throw control::ControllerScriptError{t, (fired ? overTime() + ", in:\n" : std::string()) + tracebackText(e)};
        } catch (...) {
            m_watch.end();
            throw;
        }
        if (m_watch.end()) throw control::ControllerScriptError{t, overTime() + "\n"};
    }

    std::string m_file;
    std::optional<Python> m_py;  // made and dropped with the GIL held
    CallWatch m_watch;
    double m_period = 0;  // s
    Vec3 m_held = Vec3::Zero();
};

std::unique_ptr<control::Controller> makeScriptController(const control::ControllerScript& script) {
    return std::make_unique<ScriptController>(script);
}

const app::ScriptEntryPoints kEntryPoints{app::kScriptInterfaceVersion, &makeScriptController};

}  // namespace

}  // namespace gyro::python

extern "C" __attribute__((visibility("default"))) const gyro::app::ScriptEntryPoints* gyrosphere_script_entry_points() {
    return &gyro::python::kEntryPoints;
}
