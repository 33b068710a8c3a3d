// What a controller senses (core/control/controller.h's Observation) as Python sees it: one table
// of its fields, written into a flat buffer, and gyrosphere.Observation, a dict whose keys are
// also its attributes, made once and updated in place at every call of a controller; and the
// torque it gives back, checked. Shared by the module's set_controller and the embedded
// interpreter of controller scripts (python/script), so that both call a law the same way.
#pragma once

#include "core/control/controller.h"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <array>

namespace gyro::python {

namespace py = pybind11;

// One field of the observation: its name (the key and attribute), its values in the flat buffer
// and their shape, unit, meaning and bound (|value| <= bound: a run stops beyond the rates and
// speeds it can give a meaning, core/physics/simulation.cpp; INFINITY: none).
struct ObservationField {
    const char* name;
    int offset;  // first value in the buffer
    int size;
    int rows;    // 3 for the 3x3 case frame (row-major), else 1
    const char* unit;
    const char* meaning;
    double bound;
};

// In the order of the flat buffer; gyro_spin_rate last.
const std::array<ObservationField, 8>& observationFields();
constexpr int kObservationValues = 30;

// The fields of o in observationFields()'s order (kObservationValues numbers).
void writeObservation(const control::Observation& o, double* out);

// The Observation a Python controller is called with, made once (GIL held) and updated in place:
// its arrays are read-only views of one buffer, so that a call makes no Python object but the
// two floats t and gyro_spin_rate.
class ObservationObject {
public:
    ObservationObject();
    // GIL held: o's values written in. Returns the object; time() is its t as a Python float.
    PyObject* update(const control::Observation& o);
    PyObject* time() const { return m_time.ptr(); }

private:
    py::object m_obs;
    py::array_t<double> m_buffer;
    py::object m_time;
};

void bindObservation(py::module_& m);

// Three torques (N m) from a Python value: a tuple or list of three numbers, or anything NumPy
// makes three floats of. False, with no Python error left, for anything else.
bool readTorque(PyObject* value, control::Vec3& out);

// The three torques a controller returned at t (N m, case frame); sets a Python TypeError or
// ValueError and throws py::error_already_set when it returned anything else or a non-finite one.
control::Vec3 returnedTorque(PyObject* out, double t);

}  // namespace gyro::python
