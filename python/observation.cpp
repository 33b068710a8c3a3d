#include "observation.h"

#include "core/physics/parameters.h"

#include <pybind11/numpy.h>

#include <algorithm>
#include <string>
#include <vector>

namespace gyro::python {

namespace {

py::array_t<double> arrayOf(const double* data, std::vector<py::ssize_t> shape) {
    py::array_t<double> a(shape);
    std::copy(data, data + a.size(), a.mutable_data());
    return a;
}

}  // namespace

py::dict observationDict(const control::Observation& o) {
    py::dict d;
    d["t"] = o.t;
    d["shell_attitude"] = arrayOf(o.shellAttitude.data(), {4});
    d["case_attitude"] = arrayOf(o.caseAttitude.data(), {4});
    const Eigen::Matrix<double, 3, 3, Eigen::RowMajor> frame = o.caseFrame;
    d["case_frame"] = arrayOf(frame.data(), {3, 3});
    d["position"] = arrayOf(o.position.data(), {3});
    d["velocity"] = arrayOf(o.velocity.data(), {3});
    d["shell_rate"] = arrayOf(o.shellRate.data(), {3});
    d["case_rate"] = arrayOf(o.caseRate.data(), {3});
    d["gyro_spin_rate"] = o.gyroSpinRate;
    return d;
}

control::Vec3 returnedTorque(const py::object& out, double t) {
    const auto tau = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(out);
    if (!tau || tau.size() != 3) {
        PyErr_Clear();
        PyErr_SetString(PyExc_TypeError, ("the controller returned " + py::repr(out).cast<std::string>() + " at t = " +
                                          formatNumber(t) + " s; it returns three motor torques (N m, case frame)").c_str());
        throw py::error_already_set();
    }
    const control::Vec3 v(tau.data()[0], tau.data()[1], tau.data()[2]);
    if (!v.allFinite()) {
        PyErr_SetString(PyExc_ValueError, ("the controller returned a torque that is not finite at t = " + formatNumber(t) +
                                           " s: " + py::repr(out).cast<std::string>()).c_str());
        throw py::error_already_set();
    }
    return v;
}

}  // namespace gyro::python
