#include "observation.h"

#include "core/physics/parameters.h"

#include <pybind11/eval.h>

#include <cmath>
#include <cstring>
#include <string>

namespace gyro::python {

namespace {

// rad/s and m/s: the fastest rate and speed a run goes on at (core/physics/simulation.cpp).
constexpr double kRateBound = 1e5, kSpeedBound = 1e4;

// gyrosphere.Observation, made when the module is loaded and kept for the interpreter's life (a
// reference never given back, so that no destructor runs after the interpreter has gone).
PyObject* g_observationClass = nullptr;

const char* const kObservationClass = R"(
class Observation(dict):
    """What the robot senses at a controller's call (core/control/controller.h), named: obs.position
and obs["position"] are the same array. Its keys:

    t                s, the sample instant
    shell_attitude   Euler parameters (scalar first) of the shell frame a^(1) relative to the floor's
    case_attitude    Euler parameters of the case frame a^(2) relative to the shell's
    case_frame       3x3: case-frame components to inertial ones (A^(0,2))
    position         m, the shell's centre, inertial
    velocity         m/s, the shell's centre, inertial
    shell_rate       rad/s, omega_10, inertial components
    case_rate        rad/s, omega_20, inertial components
    gyro_spin_rate   rad/s, the rotor relative to the case

One Observation is made for a run and updated in place at every call; its arrays are read-only
views of one buffer. A controller that keeps a value past its call keeps a copy
(obs.position.copy()), else it sees the latest values."""

    def __init__(self, *args, **kwargs):
        dict.__init__(self, *args, **kwargs)
        self.__dict__ = self
)";

}  // namespace

const std::array<ObservationField, 8>& observationFields() {
    static const std::array<ObservationField, 8> fields{{
        {"shell_attitude", 0, 4, 1, "", "Euler parameters of the shell frame a^(1) relative to the floor's, scalar first", 1},
        {"case_attitude", 4, 4, 1, "", "Euler parameters of the case frame a^(2) relative to the shell's, scalar first", 1},
        {"case_frame", 8, 9, 3, "", "A^(0,2), case-frame components to inertial ones, row-major", 1},
        {"position", 17, 3, 1, "m", "the shell's centre, inertial", INFINITY},
        {"velocity", 20, 3, 1, "m/s", "the shell's centre, inertial", kSpeedBound},
        {"shell_rate", 23, 3, 1, "rad/s", "omega_10, inertial components", kRateBound},
        {"case_rate", 26, 3, 1, "rad/s", "omega_20, inertial components", kRateBound},
        {"gyro_spin_rate", 29, 1, 1, "rad/s", "the rotor relative to the case", kRateBound},
    }};
    return fields;
}

void writeObservation(const control::Observation& o, double* out) {
    std::memcpy(out, o.shellAttitude.data(), 4 * sizeof(double));
    std::memcpy(out + 4, o.caseAttitude.data(), 4 * sizeof(double));
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) out[8 + 3 * i + j] = o.caseFrame(i, j);
    std::memcpy(out + 17, o.position.data(), 3 * sizeof(double));
    std::memcpy(out + 20, o.velocity.data(), 3 * sizeof(double));
    std::memcpy(out + 23, o.shellRate.data(), 3 * sizeof(double));
    std::memcpy(out + 26, o.caseRate.data(), 3 * sizeof(double));
    out[29] = o.gyroSpinRate;
}

namespace {

// GIL held: gyrosphere.Observation, made on first use (the module's import, or the first script
// controller of an embedded interpreter).
PyObject* observationClass() {
    if (!g_observationClass) {
        py::dict scope;
        scope["__builtins__"] = py::module_::import("builtins");
        scope["__name__"] = "gyrosphere";
        py::exec(kObservationClass, scope);
        g_observationClass = py::object(scope["Observation"]).release().ptr();
    }
    return g_observationClass;
}

}  // namespace

ObservationObject::ObservationObject() : m_obs(py::handle(observationClass())()), m_buffer(kObservationValues), m_time(py::float_(0.0)) {
    std::fill(m_buffer.mutable_data(), m_buffer.mutable_data() + kObservationValues, 0.0);
    const py::dict obs = py::reinterpret_borrow<py::dict>(m_obs);
    obs["t"] = m_time;
    for (const ObservationField& f : observationFields()) {
        if (f.size == 1) {
            obs[f.name] = py::float_(0.0);
            continue;
        }
        std::vector<py::ssize_t> shape{f.size}, strides{sizeof(double)};
        if (f.rows > 1) {
            shape = {f.rows, f.size / f.rows};
            strides = {static_cast<py::ssize_t>(f.size / f.rows * sizeof(double)), sizeof(double)};
        }
        py::array view(py::dtype::of<double>(), shape, strides, m_buffer.data() + f.offset, m_buffer);
        py::detail::array_proxy(view.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
        obs[f.name] = view;
    }
}

PyObject* ObservationObject::update(const control::Observation& o) {
    double* data = m_buffer.mutable_data();
    writeObservation(o, data);
    m_time = py::reinterpret_steal<py::object>(PyFloat_FromDouble(o.t));
    static PyObject* const tKey = PyUnicode_InternFromString("t");
    static PyObject* const spinKey = PyUnicode_InternFromString("gyro_spin_rate");
    PyDict_SetItem(m_obs.ptr(), tKey, m_time.ptr());
    const py::object spin = py::reinterpret_steal<py::object>(PyFloat_FromDouble(o.gyroSpinRate));
    PyDict_SetItem(m_obs.ptr(), spinKey, spin.ptr());
    return m_obs.ptr();
}

void bindObservation(py::module_& m) { m.attr("Observation") = py::handle(observationClass()); }

bool readTorque(PyObject* value, control::Vec3& out) {
    if (PyTuple_Check(value) || PyList_Check(value)) {
        if (PySequence_Fast_GET_SIZE(value) != 3) return false;
        PyObject** items = PySequence_Fast_ITEMS(value);
        for (int i = 0; i < 3; ++i) {
            out[i] = PyFloat_AsDouble(items[i]);
            if (out[i] == -1.0 && PyErr_Occurred()) {
                PyErr_Clear();
                return false;
            }
        }
        return true;
    }
    const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(value);
    if (!a || a.size() != 3) {
        PyErr_Clear();
        return false;
    }
    out = control::Vec3(a.data()[0], a.data()[1], a.data()[2]);
    return true;
}

control::Vec3 returnedTorque(PyObject* out, double t) {
    control::Vec3 v;
    if (!readTorque(out, v)) {
        PyErr_SetString(PyExc_TypeError, ("the controller returned " + py::repr(out).cast<std::string>() + " at t = " +
                                          formatNumber(t) + " s; it returns three motor torques (N m, case frame)").c_str());
        throw py::error_already_set();
    }
    if (!v.allFinite()) {
        PyErr_SetString(PyExc_ValueError, ("the controller returned a torque that is not finite at t = " + formatNumber(t) +
                                           " s: " + py::repr(out).cast<std::string>()).c_str());
        throw py::error_already_set();
    }
    return v;
}

}  // namespace gyro::python
