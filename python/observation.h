// What a Python controller sees and gives back, shared by the module's set_controller and the
// embedded interpreter of controller scripts (python/script), so that both call the same law
// with the same values: the Observation as a dict of its fields, the returned torque checked.
#pragma once

#include "core/control/controller.h"

#include <pybind11/pybind11.h>

namespace gyro::python {

namespace py = pybind11;

// What a controller senses, by the Observation's names (core/control/controller.h): t,
// shell_attitude, case_attitude, case_frame, position, velocity, shell_rate, case_rate,
// gyro_spin_rate. NumPy arrays of their own.
py::dict observationDict(const control::Observation& o);

// The three torques a controller returned at t (N m, case frame); sets a Python TypeError or
// ValueError and throws py::error_already_set when it returned anything else or a non-finite one.
control::Vec3 returnedTorque(const py::object& out, double t);

}  // namespace gyro::python
