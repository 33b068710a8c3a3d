// What the benchmarks share: medians, the cost of one right-hand side, a process's wall time.
#pragma once

#include "core/files/presets.h"
#include "core/physics/simulation.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace gyro::bench {

using Clock = std::chrono::steady_clock;

inline double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

// A representative state: Case 3 after 20 s (tilted gyro, rolling, offsets, every force on).
inline State case3State() {
    const Parameters p = presetParameters(*findPreset("case3"));
    Simulation sim(p, SimulationSettings{});
    sim.advanceTo(20.0, nullptr);
    return sim.sampleAt(20.0).x;
}

inline double nsPerEvaluation(ContactMode mode, const State& x, const Parameters& p) {
    SegmentContext ctx;
    ctx.params = &p;
    ctx.mode = mode;
    const auto controller = makeController(p);  // p's controller as before its first switch
    controller->startSegment(0.0);
    ctx.controller = controller.get();
    const int n = 200000;
    std::vector<double> runs;
    State dxdt{};
    double sink = 0;
    for (int rep = 0; rep < 7; ++rep) {
        State y = x;
        const auto start = Clock::now();
        for (int i = 0; i < n; ++i) {
            y[idx::w1] = x[idx::w1] + 1e-12 * (i & 7);  // defeat hoisting of the whole call
            Model::derivative(y, dxdt, ctx);
            sink += dxdt[idx::v];
        }
        runs.push_back(std::chrono::duration<double, std::nano>(Clock::now() - start).count() / n);
    }
    if (sink == 12345.678) std::printf(" ");
    return median(runs);
}

// Wall time of one start of the program, to its exit (output to /dev/null); -1 if it failed.
// The program the benchmark starts: the build's (built), or the one after --exe.
inline std::string programFromArguments(int argc, char** argv, const char* built) {
    std::string exe = built;
    for (int i = 1; i + 1 < argc; ++i)
        if (std::strcmp(argv[i], "--exe") == 0) exe = argv[i + 1];
    return exe;
}

inline double processMs(const std::string& exe, const std::vector<std::string>& args) {
    std::vector<char*> argv{const_cast<char*>(exe.c_str())};
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    posix_spawn_file_actions_t files;
    posix_spawn_file_actions_init(&files);
    posix_spawn_file_actions_addopen(&files, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&files, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
    const auto start = Clock::now();
    pid_t pid = 0;
    const int spawned = posix_spawn(&pid, exe.c_str(), &files, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&files);
    if (spawned != 0) return -1;
    int status = 0;
    if (waitpid(pid, &status, 0) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0) return -1;
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

}  // namespace gyro::bench
