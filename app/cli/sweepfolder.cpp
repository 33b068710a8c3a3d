#include "sweepfolder.h"

#include "core/files/export.h"
#include "core/files/fileio.h"

#include <QJsonDocument>
#include <QJsonObject>
#include <QSaveFile>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <signal.h>
#include <sstream>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

namespace gyro::app {

namespace fs = std::filesystem;

namespace {

// The most a run's row file holds: a header and a row of a sweep over a few axes take 1 KiB.
constexpr long long kMaxRowFileBytes = 1024 * 1024;
// The longest line of a run's CSV: a sample is some 40 numbers of at most 23 characters.
constexpr std::size_t kMaxCsvLineBytes = 64 * 1024;

double number(const std::string& text) {
    char* end = nullptr;
    const double x = std::strtod(text.c_str(), &end);
    return !text.empty() && end == text.c_str() + text.size() ? x : NAN;
}

bool knownStatus(const std::string& text) {
    for (const RunStatus s : {RunStatus::Finished, RunStatus::LiftOff, RunStatus::IntegratorFailure})
        if (text == runStatusName(s)) return true;
    return false;
}

// Why the run's CSV is not the whole record of a run that ended at `end` with `status`, sampled
// every `interval`; empty when it is. Its samples lie at 0, h, 2h, ... up to the end time, one
// per line; a stop (lift-off, a failure) ends it at the last sample before the stop.
std::string csvDefect(const std::string& path, const std::string& file, double interval, double end, bool finished) {
    const std::string& header = csvHeader();
    const std::size_t columns = csvCells(header).size();
    std::string defect;
    long long line = 0, samples = 0;
    double last = NAN;
    readLines(QString::fromStdString(path), kMaxCsvLineBytes, [&](std::string_view text, bool whole) {
        ++line;
        if (!whole) {
            defect = file + " is cut short: its last line is not a whole sample";
            return false;
        }
        if (line == 1) {
            if (text != header) defect = file + " does not begin with the header of a run's CSV";
            return defect.empty();
        }
        // Cells of numbers, never quoted: counted by their commas.
        const std::size_t cells = static_cast<std::size_t>(std::count(text.begin(), text.end(), ',')) + 1;
        double t = NAN;
        std::from_chars(text.data(), text.data() + text.size(), t);
        const double expected = static_cast<double>(samples) * interval;
        if (cells != columns) {
            defect = file + " line " + std::to_string(line) + " has " + std::to_string(cells) + " cells, not the header's " +
                     std::to_string(columns);
        } else if (!(std::abs(t - expected) <= 1e-9 * std::max(1.0, expected))) {
            defect = file + " line " + std::to_string(line) + " is the sample at t = " + formatNumber(t) +
                     " s where the one at " + formatNumber(expected) + " s belongs: samples are missing";
        }
        ++samples;
        last = t;
        return defect.empty();
    });
    if (!defect.empty()) return defect;
    const double slack = 1e-9 * std::max(1.0, end);
    const bool reachesEnd = finished ? std::abs(last - end) <= slack : last <= end + slack && end - last < interval + slack;
    if (reachesEnd) return {};
    if (!std::isfinite(last)) return file + " is cut short: it holds no sample";
    return file + " ends at t = " + formatNumber(last) + " s, not at the run's end time " + formatNumber(end) + " s";
}

}  // namespace

std::optional<long> sweepFileIndex(const std::string& name) {
    if (name == "sweep.csv") return -1;
    if (name.rfind("run-", 0) != 0) return std::nullopt;
    std::size_t digits = 4;
    while (digits < name.size() && std::isdigit(static_cast<unsigned char>(name[digits]))) ++digits;
    const std::string rest = name.substr(digits);
    if (digits < 7 || digits > 13 || (rest != ".csv" && rest != ".session.json" && rest != ".row")) return std::nullopt;
    return std::stol(name.substr(4, digits - 4)) - 1;
}

RunCheck checkRun(const fs::path& dir, const SweepPlan& plan, std::size_t index) {
    const std::string name = runName(index);
    const std::string base = (dir / name).string();
    const bool haveCsv = fs::exists(base + ".csv"), haveSession = fs::exists(base + ".session.json"),
               haveRow = fs::exists(base + ".row");
    RunCheck check;
    const auto foreign = [&](const std::string& why) {
        check.state = RunCheck::Foreign;
        check.why = why;
        return check;
    };
    // A file that cannot be parsed was cut by a kill or a full disk: the run is incomplete and
    // run again. One that parses and is another run's is refused.
    std::string defect;
    if (haveSession) {
        QJsonParseError error;
        const QJsonDocument doc = QJsonDocument::fromJson(readFile(QString::fromStdString(base + ".session.json")), &error);
        if (error.error != QJsonParseError::NoError || !doc.isObject())
            defect = name + ".session.json is cut short or garbled (not a session)";
        else if (withoutProgram(doc.object()) != withoutProgram(QJsonDocument::fromJson(runSessionJson(plan, index)).object()))
            return foreign(name + ".session.json is not this sweep's " + name + ": " + plan.runs[index].label);
    }
    std::string header, row;
    std::vector<std::string> names, values;
    if (haveRow) {
        const QByteArray bytes = readFile(QString::fromStdString(base + ".row"), kMaxRowFileBytes, "a run's row file");
        const std::string text = bytes.toStdString();
        const auto firstEnd = text.find('\n');
        const auto secondEnd = firstEnd == std::string::npos ? firstEnd : text.find('\n', firstEnd + 1);
        if (secondEnd == std::string::npos || secondEnd + 1 != text.size()) {
            if (defect.empty()) defect = name + ".row is cut short or garbled (not a header and one row)";
        } else {
            header = text.substr(0, firstEnd);
            row = text.substr(firstEnd + 1, secondEnd - firstEnd - 1);
            names = csvCells(header), values = csvCells(row);
            if (names.size() != values.size() || names.size() <= plan.columns.size() + 1 || names[0] != "run") {
                if (defect.empty()) defect = name + ".row is cut short or garbled (its row does not fit its header)";
                names.clear();
            } else {
                bool same = values[0] == name;
                for (std::size_t a = 0; same && a < plan.columns.size(); ++a)
                    same = names[a + 1] == plan.columns[a] && std::strtod(values[a + 1].c_str(), nullptr) == plan.runs[index].values[a];
                if (!same) return foreign(name + ".row is not the row of this sweep's " + name + ": " + plan.runs[index].label);
            }
        }
    }
    const bool underWay = fs::exists(base + ".csv.part");
    if (!haveCsv && !haveSession && !haveRow && !underWay) return check;  // Missing
    check.state = RunCheck::Incomplete;
    if (!defect.empty()) {
        check.why = defect;
        return check;
    }
    if (!haveRow) {
        check.why = underWay ? name + ".csv.part: under way, or killed midway" : "no " + name + ".row: the run did not finish";
        return check;
    }
    if (!haveSession || !haveCsv) {
        check.why = std::string("no ") + (haveCsv ? name + ".session.json" : name + ".csv");
        return check;
    }
    // The row names the run's status and end time (columns found by their names); the CSV must
    // hold every sample up to it.
    const auto cell = [&](const char* column) -> const std::string* {
        const auto at = std::find(names.begin(), names.end(), column);
        return at == names.end() ? nullptr : &values[static_cast<std::size_t>(at - names.begin())];
    };
    const std::string* status = cell("status");
    const std::string* endText = cell("end_time");
    if (!status || !endText) {
        check.why = name + ".row has no " + (status ? "end_time" : "status") + " column";
        return check;
    }
    if (!knownStatus(*status)) {
        check.why = name + ".row has the status '" + *status + "', not a run's (finished, lift_off, integrator_failure)";
        return check;
    }
    const double end = number(*endText);
    if (!std::isfinite(end) || end < 0) {
        check.why = name + ".row has the end time '" + *endText + "', not a time";
        return check;
    }
    for (std::size_t c = plan.columns.size() + 1; c < names.size(); ++c)
        if (names[c] != "status" && !values[c].empty() && !std::isfinite(number(values[c]))) {
            check.why = name + ".row has " + names[c] + " = '" + values[c] + "', not a number";
            return check;
        }
    check.why = csvDefect(base + ".csv", name + ".csv", plan.settings.sampleInterval, end, *status == runStatusName(RunStatus::Finished));
    if (!check.why.empty()) return check;
    check.state = RunCheck::Complete;
    check.header = header;
    check.row = row;
    return check;
}

std::optional<SweepPlan> folderPlan(const fs::path& dir) {
    const fs::path path = dir / "plan.json";
    if (!fs::exists(path)) return std::nullopt;
    return planFromJson(readFile(QString::fromStdString(path.string())), path.string());
}

std::optional<bool> folderHoldsPlan(const fs::path& dir, const SweepPlan& plan) {
    const fs::path path = dir / "plan.json";
    if (!fs::exists(path)) return std::nullopt;
    return planJsonIs(readFile(QString::fromStdString(path.string())), plan);
}

void writePlan(const fs::path& dir, const SweepPlan& plan) {
    // QSaveFile writes into a temporary file of its own name and renames it: shards that start
    // together each write the same plan whole, and a reader sees one of them, never a part.
    // Qt cleans a path lexically (link/.. to the folder holding the link): the folder is named
    // as the kernel resolves it.
    std::error_code ec;
    const fs::path resolved = fs::canonical(dir, ec);
    const QString path = QString::fromStdString(((ec ? dir : resolved) / "plan.json").string());
    QSaveFile file(path);
    const QByteArray bytes = planToJson(plan);
    if (!file.open(QIODevice::WriteOnly) || file.write(bytes) != bytes.size() || !file.commit())
        throw IoError("cannot write '" + path.toStdString() + "' (" + file.errorString().toStdString() + ")");
}

namespace {

std::string hostName() {
    char name[256] = "";
    if (::gethostname(name, sizeof name - 1) != 0) return "unknown";
    return name;
}

// A process's start, in clock ticks after the boot (field 22 of /proc/PID/stat): a pid with
// another start is another process under a reused number. Empty when there is no such process,
// or when it has ended and waits to be reaped (a zombie, state Z or X).
std::string processStart(long pid) {
    char path[64];
    std::snprintf(path, sizeof path, "/proc/%ld/stat", pid);
    std::string text;
    try {
        text = readFile(QString::fromLatin1(path), 64 * 1024, "a process's status").toStdString();
    } catch (const std::exception&) {
        return {};
    }
    const auto close = text.rfind(')');
    if (close == std::string::npos) return {};
    std::istringstream fields(text.substr(close + 1));
    std::string field;
    for (int k = 3; k <= 22 && fields >> field; ++k) {
        if (k == 3 && (field == "Z" || field == "X")) return {};
        if (k == 22) return field;
    }
    return {};
}

struct LockOwner {
    std::string host, start;
    long pid = 0;
    double heartbeatAge = 0;  // s since the lock was made or renewed
};

std::string describe(const LockOwner& owner) {
    if (owner.pid <= 0) return "a process that is making its lock now";
    return "pid " + std::to_string(owner.pid) + " on host " + owner.host + " (heartbeat " +
           std::to_string(static_cast<long>(owner.heartbeatAge)) + " s ago)";
}

bool isStale(const LockOwner& owner) {
    if (owner.pid > 0 && owner.host == hostName()) {  // this host's process table tells
        if (::kill(static_cast<pid_t>(owner.pid), 0) != 0 && errno == ESRCH) return true;
        const std::string start = processStart(owner.pid);
        return start.empty() || (!owner.start.empty() && start != owner.start);
    }
    return owner.heartbeatAge > kLockStaleSeconds;  // another host's: only the heartbeat tells
}

// The owner a lock file names; nullopt when there is no such file.
std::optional<LockOwner> readOwner(const std::string& path, std::string* text) {
    struct stat st;
    if (::stat(path.c_str(), &st) != 0) return std::nullopt;
    LockOwner owner;
    try {
        *text = readFile(QString::fromStdString(path), 4096, "a run's lock file").toStdString();
    } catch (const InputError&) {
        if (::stat(path.c_str(), &st) != 0) return std::nullopt;  // gone meanwhile
        throw;
    }
    const auto now = std::chrono::system_clock::now().time_since_epoch();
    owner.heartbeatAge = std::chrono::duration<double>(now).count() - (static_cast<double>(st.st_mtim.tv_sec) + 1e-9 * static_cast<double>(st.st_mtim.tv_nsec));
    std::istringstream lines(*text);
    for (std::string key, value; lines >> key >> value;) {
        if (key == "host") owner.host = value;
        else if (key == "pid") owner.pid = std::strtol(value.c_str(), nullptr, 10);
        else if (key == "start") owner.start = value;
    }
    return owner;
}

}  // namespace

std::string RunLocks::lockName(std::size_t index) const { return runName(index) + ".lock"; }

std::string RunLocks::take(std::size_t index) {
    const std::string path = (m_dir / lockName(index)).string();
    const std::string me = "host " + hostName() + "\npid " + std::to_string(::getpid()) + "\nstart " +
                           processStart(::getpid()) + "\n";
    for (int attempt = 0; attempt < 5; ++attempt) {
        const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
        if (fd >= 0) {
            const bool written = ::write(fd, me.data(), me.size()) == static_cast<ssize_t>(me.size());
            const int err = errno;
            ::close(fd);
            if (!written) {
                ::unlink(path.c_str());
                throw IoError("cannot write '" + path + "' (" + std::strerror(err) + ")");
            }
            std::lock_guard lock(m_mutex);
            m_held.insert(index);
            return {};
        }
        if (errno != EEXIST) {
            const int err = errno;
            throw InputError("option --out-dir: cannot make '" + path + "' (" + std::strerror(err) + ")");
        }
        std::string text;
        const std::optional<LockOwner> owner = readOwner(path, &text);
        if (!owner) continue;  // let go of meanwhile
        if (!isStale(*owner)) return describe(*owner);
        // Taken over through a rename only one process can make; a lock that is not the stale
        // one read (made anew between the read and the rename) is put back.
        const std::string aside = path + ".stale." + hostName() + "." + std::to_string(::getpid());
        if (::rename(path.c_str(), aside.c_str()) != 0) continue;
        std::string moved;
        try {
            moved = readFile(QString::fromStdString(aside), 4096, "a run's lock file").toStdString();
        } catch (const std::exception&) {
        }
        if (moved != text) {
            const bool restored = ::link(aside.c_str(), path.c_str()) == 0;
            ::unlink(aside.c_str());
            if (restored) {
                std::string again;
                const std::optional<LockOwner> fresh = readOwner(path, &again);
                return fresh ? describe(*fresh) : std::string("another process");
            }
            continue;
        }
        ::unlink(aside.c_str());
    }
    return "another process (its lock " + lockName(index) + " keeps changing hands)";
}

void RunLocks::release(std::size_t index) {
    std::lock_guard lock(m_mutex);
    if (m_held.erase(index)) ::unlink((m_dir / lockName(index)).c_str());
}

void RunLocks::renewHeartbeats() {
    std::lock_guard lock(m_mutex);
    for (const std::size_t index : m_held) ::utimensat(AT_FDCWD, (m_dir / lockName(index)).c_str(), nullptr, 0);
}

RunLocks::~RunLocks() {
    for (const std::size_t index : m_held) ::unlink((m_dir / lockName(index)).c_str());
}

}  // namespace gyro::app
