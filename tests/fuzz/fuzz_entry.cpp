#include "fuzz_entry.h"

#include "app/cli/sweepfolder.h"
#include "app/cli/sweepplan.h"
#include "core/files/fileio.h"
#include "core/files/presets.h"
#include "core/files/sessionfile.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

namespace gyro::fuzz {

namespace {

[[noreturn]] void finding(const char* what) {
    std::fprintf(stderr, "fuzz finding: %s\n", what);
    std::abort();
}

// The plan whose run-001 the run files are judged against: case1 for 1 s, mu swept over 0.5.
const app::SweepPlan& runPlan() {
    static const app::SweepPlan plan = [] {
        return app::gridPlan("case1", presetParameters(*findPreset("case1")), SimulationSettings{}, 1, {{"mu", {0.5}}});
    }();
    return plan;
}

// A folder of this process's own for the run files, removed at its end.
const std::filesystem::path& runFolder() {
    static const std::filesystem::path dir = [] {
        std::error_code ec;
        std::filesystem::path base = std::filesystem::exists("/dev/shm", ec) ? "/dev/shm" : std::filesystem::temp_directory_path();
        std::string name = (base / "gyrosphere-fuzz-XXXXXX").string();
        if (!::mkdtemp(name.data())) finding("cannot make a folder for the run files");
        static const std::string made = name;
        std::atexit([] {
            std::error_code ignored;
            std::filesystem::remove_all(made, ignored);
        });
        return std::filesystem::path(name);
    }();
    return dir;
}

void put(const std::filesystem::path& path, const char* data, std::size_t size) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(data, static_cast<std::streamsize>(size));
    if (!out) finding("cannot write a run file");
}

void readAsPlan(const QByteArray& bytes) {
    try {
        const app::SweepPlan plan = app::planFromJson(bytes, "plan.json");
        const QByteArray written = app::planToJson(plan);
        const app::SweepPlan back = app::planFromJson(written, "plan.json");
        if (app::planToJson(back) != written) finding("a plan does not read back as written");
        if (!app::planJsonIs(written, back)) finding("a plan read back is not the plan written");
    } catch (const InputError&) {
    }
}

void readAsRunFiles(const std::uint8_t* data, std::size_t size) {
    const char* text = reinterpret_cast<const char*>(data);
    const char* end = text + size;
    const char* parts[3] = {};
    std::size_t lengths[3] = {};
    int count = 0;
    for (const char* p = text; count < 3;) {
        const char* nul = static_cast<const char*>(std::memchr(p, '\0', static_cast<std::size_t>(end - p)));
        parts[count] = p;
        lengths[count] = static_cast<std::size_t>((nul ? nul : end) - p);
        ++count;
        if (!nul) break;
        p = nul + 1;
    }
    const std::filesystem::path& dir = runFolder();
    const app::SweepPlan& plan = runPlan();
    put(dir / "run-001.row", parts[0], lengths[0]);
    if (count > 1) put(dir / "run-001.csv", parts[1], lengths[1]);
    else std::filesystem::remove(dir / "run-001.csv");
    if (count > 2) {
        put(dir / "run-001.session.json", parts[2], lengths[2]);
    } else {
        const QByteArray session = app::runSessionJson(plan, 0);
        put(dir / "run-001.session.json", session.constData(), static_cast<std::size_t>(session.size()));
    }
    try {
        const app::RunCheck check = app::checkRun(dir, plan, 0);
        if (check.state == app::RunCheck::Complete && (check.row.rfind("run-001,", 0) != 0 || check.header.rfind("run,mu", 0) != 0))
            finding("a run judged complete whose row is not run-001's");
    } catch (const InputError&) {
    } catch (const IoError&) {
    }
}

}  // namespace

int readOneInput(const std::uint8_t* data, std::size_t size) {
    const QByteArray bytes(reinterpret_cast<const char*>(data), static_cast<qsizetype>(size));
    try {
        const Session s = sessionFromJson(bytes);
        // What was accepted is written and read back to the same file.
        const QByteArray written = sessionToJson(s, "fuzz");
        if (sessionToJson(sessionFromJson(written), "fuzz") != written) finding("a session does not read back as written");
    } catch (const InputError&) {
    }
    try {
        const Preset p = parameterSetFromJson(bytes);
        const QByteArray written = parameterSetToJson(p, presetParameters(p));
        const Preset back = parameterSetFromJson(written);
        if (parameterSetToJson(back, presetParameters(back)) != written) finding("a parameter set does not read back as written");
    } catch (const InputError&) {
    }
    readAsPlan(bytes);
    readAsRunFiles(data, size);
    return 0;
}

}  // namespace gyro::fuzz
