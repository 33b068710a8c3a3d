#include "sweepmerge.h"

#include "headless.h"
#include "joblist.h"
#include "sweep.h"
#include "sweepfolder.h"

#include <QByteArray>

#include <filesystem>
#include <ostream>

namespace gyro::app {

namespace fs = std::filesystem;

int runMerge(const CommandLine& cl, std::ostream& out, std::ostream& err) {
    std::optional<SweepPlan> given;
    if (cl.sweeps()) given = planOf(cl);
    return mergeSweep(cl.mergeDir, given, SweepOptions{cl.mergeDir, cl.jobs, cl.resume, 0, 0, cl.figuresDir}, out, err);
}

int mergeSweep(const std::string& folder, const std::optional<SweepPlan>& given, const SweepOptions& options, std::ostream& out,
               std::ostream& err) {
    const fs::path dir(folder);
    const std::string where = "option --merge: '" + folder + "'";
    if (!fs::is_directory(dir)) throw InputError(where + " is not a folder");
    std::optional<SweepPlan> plan = folderPlan(dir);
    if (given) {
        if (plan && !*folderHoldsPlan(dir, *given))
            throw InputError(where + " holds another sweep: its plan.json is not the sweep of the options given");
        if (!plan) plan = given;
    }
    if (!plan)
        throw InputError(where + " has no plan.json, so it is no sweep's folder (--sweep, --shard and --emit-jobs "
                                 "write one)");
    if (options.resume) return runPlan(*plan, SweepOptions{folder, options.jobs, true, 0, 0, options.figuresDir}, out, err);

    const auto another = [&](const std::string& why) {
        throw InputError(where + " holds another sweep's files (" + why + "): they are not merged");
    };
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(dir, ec)) {
        const std::string name = entry.path().filename().string();
        const auto index = sweepFileIndex(name);
        if (index && *index >= static_cast<long>(plan->runs.size()))
            another(name + " is beyond this sweep's " + std::to_string(plan->runs.size()) + " runs");
    }
    // Every run checked before anything is written; the header is the row files' own.
    std::string header, headerOf, rows;
    std::vector<std::string> notComplete;
    std::size_t complete = 0;
    for (std::size_t i = 0; i < plan->runs.size(); ++i) {
        const RunCheck check = checkRun(dir, *plan, i);
        if (check.state == RunCheck::Foreign) another(check.why);
        if (check.state == RunCheck::Missing) notComplete.push_back(runName(i) + " (no files)");
        if (check.state == RunCheck::Incomplete) notComplete.push_back(runName(i) + " (" + check.why + ")");
        if (check.state != RunCheck::Complete) continue;
        if (header.empty()) header = check.header, headerOf = runName(i);
        if (check.header != header)
            another(runName(i) + ".row has the columns " + check.header + ", " + headerOf + ".row the columns " + header);
        rows += check.row + "\n";
        ++complete;
    }
    if (header.empty()) header = sweepTableHeader(plan->columns);
    const std::string table = header + "\n" + rows;
    const std::string tablePath = (dir / "sweep.csv").string();
    WriteError error;
    if (!writeFileAtomically(QString::fromStdString(tablePath), QByteArray::fromStdString(table), &error)) {
        ExitCode exit(err);
        exit.failed("option --merge", error);
        return exit.code();
    }
    out << "gyrosphere merge: " << complete << " of " << plan->runs.size() << " runs complete; " << tablePath << "\n";
    ExitCode exit(err);
    for (const WriteError& e : options.figuresDir.empty() ? std::vector<WriteError>{} : drawSweepFigures(table, *plan, options.figuresDir))
        exit.failed("", e);
    if (!exit.ok()) return exit.code();
    if (notComplete.empty()) return kExitOk;
    err << "gyrosphere: error: " << notComplete.size() << " of " << plan->runs.size() << " runs are not complete:\n";
    for (std::size_t k = 0; k < notComplete.size() && k < 20; ++k) err << "  " << notComplete[k] << "\n";
    if (notComplete.size() > 20) err << "  ... and " << notComplete.size() - 20 << " more\n";
    err << "sweep.csv lists the " << complete << " complete runs; run the others again with: gyrosphere --headless --merge "
        << shellWord(folder) << " --resume\n";
    return kExitStoppedEarly;
}

}  // namespace gyro::app
