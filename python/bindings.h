// The Python module gyrosphere: a thin binding over the C++ API the command line uses (the
// parameter and run-settings tables, the simulation, sessions, sweeps). No physics here: each
// function converts Python values to the program's own types and back.
#pragma once

#include "core/control/controller.h"
#include "core/files/export.h"
#include "core/files/presets.h"
#include "core/physics/parameters.h"
#include "core/physics/session.h"

#include <pybind11/pybind11.h>

#include <array>
#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace gyro::python {

namespace py = pybind11;

// A parameter set as Python sees it: the set and the preset it came from.
struct ParameterSet {
    Parameters values = Parameters::defaults();
    std::string presetName = "case2";
};

// Where the columns of a long record live: one mapping from the system for all of them, advised
// for huge pages, so that a run's few megabytes of samples cost a few page faults instead of
// hundreds, and giving them back one unmapping instead of the heap's trimming (on a virtual
// machine each of those is dear). Columns take their room from it in turn.
class ColumnBlock {
public:
    explicit ColumnBlock(std::size_t bytes);
    ~ColumnBlock();
    ColumnBlock(const ColumnBlock&) = delete;
    ColumnBlock& operator=(const ColumnBlock&) = delete;
    double* take(std::size_t n);  // room for n numbers; nullptr when the block is full
    bool holds(const double* p) const { return m_base != nullptr && p >= m_base && p < m_base + m_capacity; }

private:
    double* m_base = nullptr;
    std::size_t m_capacity = 0, m_used = 0;  // numbers
    void* m_mapping = nullptr;
    std::size_t m_mappingBytes = 0;
};

// A column's allocator: from its record's block while there is room, else from the heap.
template <class T>
struct BlockAllocator {
    using value_type = T;
    using propagate_on_container_move_assignment = std::true_type;
    std::shared_ptr<ColumnBlock> block;
    BlockAllocator() = default;
    explicit BlockAllocator(std::shared_ptr<ColumnBlock> b) : block(std::move(b)) {}
    template <class U>
    BlockAllocator(const BlockAllocator<U>& o) : block(o.block) {}
    T* allocate(std::size_t n) {
        if (block)
            if (double* p = block->take(n)) return p;
        return std::allocator<T>().allocate(n);
    }
    void deallocate(T* p, std::size_t n) {
        if (block && block->holds(p)) return;  // the block goes with its last column
        std::allocator<T>().deallocate(p, n);
    }
    bool operator==(const BlockAllocator& o) const { return block == o.block; }
    bool operator!=(const BlockAllocator& o) const { return block != o.block; }
};
using Column = std::vector<double, BlockAllocator<double>>;

// The samples of one run (or of one part of it), column by column in the order of the CSV's
// table (core/files/export.h): the NumPy arrays a Result gives view these buffers.
struct Record {
    std::array<Column, kCsvColumns> columns;
    std::string summaryJson;  // the headless --summary document of the run up to this record's end
    void add(const Sample& s);
    // Room for n samples in every column, so that a run's samples go in without a reallocation
    // (on an empty record; past a megabyte in one block).
    void reserve(std::size_t n);
    std::size_t size() const { return columns[0].size(); }
};

// A Python error raised inside a run (a controller's exception, Ctrl+C): thrown through the
// simulation, which is not an std::exception so that nothing on the way takes it for a failure
// of the integrator; the binding raises the Python error it stands for.
struct PythonRaised {};

// Looks for a pending Python signal (Ctrl+C) while a run goes without the GIL: called for each
// sample, it takes the GIL once every 50 ms of wall time; a signal handler that raised leaves its
// error in `raised` and PythonRaised is thrown.
class SignalWatch {
public:
    explicit SignalWatch(std::optional<py::error_already_set>& raised) : m_raised(raised) {}
    void operator()();

private:
    std::optional<py::error_already_set>& m_raised;
    std::chrono::steady_clock::time_point m_next = std::chrono::steady_clock::now();
};

// Python values of a row and back: a number, a tuple of three, a switch, a controller's name.
py::object parameterValue(const Parameters& p, const ParamSpec& spec);
// The text setParameter reads for a Python value (numbers in the shortest text that reads back).
std::string parameterText(const py::handle& value);
// The row named, or KeyError with the command line's message and its suggestion.
const ParamSpec& rowNamed(const std::string& name);

// The preset named, or KeyError naming the allowed ones.
const Preset& presetNamed(const std::string& name);

// The settings of a run, each checked by the run-settings table (ValueError with its message).
SimulationSettings runSettings(const std::string& stepper, double rtol, double atol, double dt, double sampleDt);

// One dict per row of a table: fill(row, dict) sets its entries.
template <class Rows, class Fill>
py::list dictsOf(const Rows& rows, Fill fill) {
    py::list out;
    for (const auto& row : rows) {
        py::dict d;
        fill(row, d);
        out.append(d);
    }
    return out;
}


// A sampled controller whose torque is set from outside (a constant, an environment's action):
// sampled at every multiple of `period`, it holds what `torque` says then.
class HeldTorque final : public control::Controller {
public:
    HeldTorque(const control::Vec3& torque, double period) : m_torque(torque), m_period(period) {}
    double samplePeriod() const override { return m_period; }
    control::Vec3 torque(const control::Observation&) const override { return m_torque; }

private:
    const control::Vec3& m_torque;  // N m, case frame
    double m_period;                // s
};

py::object wrapRecord(Record record);  // a Result owning the record
py::object jsonToPython(const std::string& json);

void bindParameters(py::module_& m);
void bindResult(py::module_& m);
void bindSimulation(py::module_& m);
void bindSessions(py::module_& m);
void bindSweeps(py::module_& m);
void bindEnv(py::module_& m);

}  // namespace gyro::python
