// The headless runner: one scripted run, its CSV and JSON summary, and a human summary.
#pragma once

#include "cli.h"
#include "core/files/export.h"
#include "core/files/fileio.h"

#include <iosfwd>

namespace gyro::app {

// Exit codes of the program.
constexpr int kExitOk = 0;
constexpr int kExitBadInput = 2;
constexpr int kExitStoppedEarly = 3;
constexpr int kExitIoFailure = 4;  // the machine failed: a file could not be written or read (disk full, I/O error)

// Folds the outcomes of a run's files into the program's exit code, naming each failure: a
// failure of the machine (4) outranks a bad path (2); an early stop (3) ranks below both.
class ExitCode {
public:
    explicit ExitCode(std::ostream& err) : m_err(err) {}
    void failed(const std::string& what, const WriteError& e);  // what: "option --csv", "" for none
    void stoppedEarly() { m_early = true; }
    bool ok() const { return m_code == kExitOk; }
    int code() const { return m_code != kExitOk ? m_code : (m_early ? kExitStoppedEarly : kExitOk); }

private:
    std::ostream& m_err;
    int m_code = kExitOk;
    bool m_early = false;
};

// One run to make, as the command line, a session file or a script describes it.
struct RunDescription {
    Session run;               // the preset's name, the start, the settings, the duration, the timeline
    bool replay = false;       // run it as a session replay (the window's steps, each change at its time)
    std::string title;         // the preset's title, for the human summary
    std::string sessionPath;   // the replayed file, for the summary; "" for none
};

// Where a run's results go; "" for each one not wanted, "-" for standard output (one at most).
struct RunOutputs {
    std::string csvPath;
    std::string summaryPath;
    std::string figuresDir;
    int figureWidth = 0, figureHeight = 0;  // pixels; 0: each figure's own size
    std::string sessionPath;  // the run's session, which replays it
};

RunDescription runOf(const CommandLine& cl);
RunOutputs outputsOf(const CommandLine& cl);

// The command line's headless mode: a merge, a sweep or one run.
int runHeadless(const CommandLine& cl, std::ostream& out, std::ostream& err);

// One run and its files; the exit code says how it went. Throws InputError for bad outputs.
int runSingle(const RunDescription& run, const RunOutputs& outputs, std::ostream& out, std::ostream& err);

}  // namespace gyro::app
