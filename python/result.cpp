// Result: a run's samples as NumPy arrays that view the record's buffers (no copy per sample),
// the record kept alive by the Result each array names as its base.
#include "bindings.h"

#include "core/files/fileio.h"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <sys/mman.h>

#include <cstdint>

namespace gyro::python {

namespace {

std::size_t columnIndex(const std::string& name) {
    const auto& table = csvColumns();
    for (std::size_t i = 0; i < table.size(); ++i)
        if (name == table[i].name) return i;
    std::string names;
    for (const auto& c : table) names += std::string(names.empty() ? "" : ", ") + c.name;
    throw py::key_error("'" + name + "' is not a column of a run (its columns: " + names + ")");
}

// A read-only array over one column; `owner` (the Result) is its base and keeps the buffer alive.
py::array columnArray(const py::object& owner, const Column& column) {
    py::array a(py::dtype::of<double>(), {column.size()}, {sizeof(double)}, column.data(), owner);
    py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
    return a;
}

py::object summaryEntry(const Record& r, const char* key) {
    const py::object summary = jsonToPython(r.summaryJson);
    return summary[key];
}

}  // namespace

ColumnBlock::ColumnBlock(std::size_t bytes) {
    // Aligned to a huge page, so that the kernel can back it with huge pages where it has them.
    constexpr std::size_t kHuge = 2u << 20;
    const std::size_t size = (bytes + kHuge - 1) / kHuge * kHuge;
    void* p = mmap(nullptr, size + kHuge, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (p == MAP_FAILED) return;  // every column then takes the heap's memory
    m_mapping = p;
    m_mappingBytes = size + kHuge;
    const auto start = (reinterpret_cast<std::uintptr_t>(p) + kHuge - 1) / kHuge * kHuge;
    m_base = reinterpret_cast<double*>(start);
    m_capacity = size / sizeof(double);
    madvise(m_base, size, MADV_HUGEPAGE);
}

ColumnBlock::~ColumnBlock() {
    if (m_mapping) munmap(m_mapping, m_mappingBytes);
}

double* ColumnBlock::take(std::size_t n) {
    if (m_base == nullptr || n > m_capacity - m_used) return nullptr;
    double* p = m_base + m_used;
    m_used += n;
    return p;
}

void Record::reserve(std::size_t n) {
    if (n * kCsvColumns * sizeof(double) >= (1u << 20)) {
        const auto block = std::make_shared<ColumnBlock>(n * kCsvColumns * sizeof(double));
        for (auto& c : columns) c = Column(BlockAllocator<double>(block));
    }
    for (auto& c : columns) c.reserve(n);
}

void Record::add(const Sample& s) {
    const CsvRow row = csvRow(s);
    for (std::size_t i = 0; i < kCsvColumns; ++i) columns[i].push_back(row[i]);
}

py::object jsonToPython(const std::string& json) { return py::module_::import("json").attr("loads")(json); }

py::object wrapRecord(Record record) {
    // A buffer is never empty, so that an array over it never owns memory of its own.
    for (auto& c : record.columns) c.reserve(1);
    return py::cast(std::move(record));
}

void bindResult(py::module_& m) {
    py::class_<Record>(m, "Result", R"(The samples of a run, one NumPy array per column of the program's CSV.

res["t"], res["x"], res["energy"], ... (res.columns lists them, res.column_info gives each
one's unit and meaning): each array is a read-only view of memory the Result owns (arr.base is
the Result), so no sample is copied on the way to Python. res.events and res.summary are those
of the headless run's --summary document; res.to_pandas() makes a DataFrame, res.to_csv(path)
writes the program's CSV, byte for byte what --csv writes.)")
        .def("__getitem__", [](const py::object& self, const std::string& name) {
                 return columnArray(self, self.cast<const Record&>().columns[columnIndex(name)]);
             },
             py::arg("column"), "The column's samples (SI units: column_info).")
        .def("__len__", &Record::size, "The number of samples.")
        .def("__contains__", [](const Record&, const std::string& name) {
            for (const auto& c : csvColumns())
                if (name == c.name) return true;
            return false;
        })
        .def_property_readonly("columns", [](const Record&) {
                 py::list names;
                 for (const auto& c : csvColumns()) names.append(c.name);
                 return names;
             },
             "The column names, in the CSV's order.")
        .def_property_readonly("column_info", [](const Record&) {
                 return dictsOf(csvColumns(), [](const CsvColumn& c, py::dict& d) {
                     d["name"] = c.name;
                     d["unit"] = c.unit;
                     d["description"] = c.description;
                 });
             },
             "Each column's name, unit and description.")
        .def_property_readonly("summary", [](const Record& r) { return jsonToPython(r.summaryJson); },
                               R"(The run's summary as a dict, the document `gyrosphere --headless --summary` writes:
status, stop_reason, steps, events, final_state, drifts, the energy ledger's residual, ...)")
        .def_property_readonly("events", [](const Record& r) { return summaryEntry(r, "events"); },
                               "The run's events (stick/slip switches, lift-off, parameter changes): dicts of t, kind, detail.")
        .def_property_readonly("status", [](const Record& r) { return summaryEntry(r, "status"); },
                               "How the run ended: \"finished\", \"lift_off\" or \"integrator_failure\".")
        .def("to_csv",
             [](const Record& r, const std::string& path) {
                 ReplacingFile file;
                 WriteError error;
                 if (!file.open(path, &error)) throw py::value_error(error.message);
                 file.stream() << csvHeader() << '\n';
                 CsvRow row;
                 for (std::size_t k = 0; k < r.size(); ++k) {
                     for (std::size_t i = 0; i < kCsvColumns; ++i) row[i] = r.columns[i][k];
                     writeCsvRow(file.stream(), row);
                 }
                 if (!file.commit(&error)) throw py::value_error(error.message);
             },
             py::arg("path"), "Writes the samples as the program's CSV (the same header, numbers and bytes as --csv).")
        .def("to_pandas",
             [](const py::object& self) {
                 py::object pandas;
                 try {
                     pandas = py::module_::import("pandas");
                 } catch (const py::error_already_set&) {
                     PyErr_SetString(PyExc_ImportError,
                                     "Result.to_pandas() needs pandas, which does not import here; install it "
                                     "(apt-get install python3-pandas, or pip install pandas) or use the arrays: res[\"t\"]");
                     throw py::error_already_set();
                 }
                 py::dict columns;
                 for (const auto& c : csvColumns()) columns[c.name] = self[py::str(c.name)];
                 return pandas.attr("DataFrame")(columns);
             },
             "A pandas DataFrame of the columns (ImportError, saying how to install pandas, when it does not import).")
        .def("__repr__", [](const Record& r) {
            const auto& t = r.columns[0];
            return "<gyrosphere.Result: " + std::to_string(r.size()) + " samples" +
                   (t.empty() ? std::string() : ", t = " + formatNumber(t.front()) + " .. " + formatNumber(t.back()) + " s") +
                   ", " + std::to_string(kCsvColumns) + " columns>";
        });
}

}  // namespace gyro::python
