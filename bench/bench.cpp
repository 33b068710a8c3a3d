// gyrosphere's benchmark: nanoseconds per right-hand-side evaluation, the cost of each reference
// case at rtol 1e-8, the program's start-up as a process, and sweeps. Medians over repeated runs
// (the machines are shared and noisy); each figure is printed beside its target.
//
// usage: gyrosphere_bench [--exe PATH]   (PATH: the program to start; default: this build's)
#include "app/cli/sweep.h"
#include "core/files/presets.h"
#include "core/physics/simulation.h"
#include "benchsupport.h"
#include "targets.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

using namespace gyro;
using namespace gyro::bench;

namespace {

// Median of n starts, after two that warm the page cache; -1 if any failed.
double medianProcessMs(const std::string& exe, const std::vector<std::string>& args, int n) {
    std::vector<double> runs;
    for (int i = 0; i < n + 2; ++i) {
        const double ms = processMs(exe, args);
        if (ms < 0) return -1;
        if (i >= 2) runs.push_back(ms);
    }
    return median(runs);
}

bench::Targets targets;
const char* verdict(double value, double target) { return targets.below(value, target); }

}  // namespace

int main(int argc, char** argv) {
    const std::string exe = programFromArguments(argc, argv, GYROSPHERE_EXE);
    std::printf("gyrosphere benchmark (medians of 7 runs unless said)\n\n");
    const Parameters p3 = presetParameters(*findPreset("case3"));
    const State x = case3State();
    std::printf("right-hand side, one evaluation (Case 3 state at t = 20 s):\n");
    const double stick = nsPerEvaluation(ContactMode::Stick, x, p3), slip = nsPerEvaluation(ContactMode::Slip, x, p3);
    std::printf("  stick                             %8.0f ns   target < 400 ns: %s\n", stick, verdict(stick, 400));
    std::printf("  slip                              %8.0f ns   target < 400 ns: %s\n", slip, verdict(slip, 400));
    std::printf("  frictionless                      %8.0f ns\n\n", nsPerEvaluation(ContactMode::Frictionless, x, p3));

    std::printf("reference cases, dopri5, rtol 1e-8, atol 1e-10:\n");
    std::printf("  %-6s %10s %12s %8s %14s %14s\n", "case", "simulated", "wall (ms)", "steps", "evaluations",
                "ns/evaluation");
    for (const char* name : {"case1", "case2", "case3"}) {
        const Preset& preset = *findPreset(name);
        const Parameters p = presetParameters(preset);
        SimulationSettings s;
        s.integrator.rtol = 1e-8;
        s.integrator.atol = 1e-10;
        std::vector<double> walls;
        long steps = 0, evaluations = 0;
        for (int rep = 0; rep < 7; ++rep) {
            const auto start = Clock::now();
            Simulation sim(p, s);
            long samples = 0;
            sim.advanceTo(preset.duration, [&](const Sample&) { ++samples; });
            walls.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count());
            steps = sim.steps();
            evaluations = sim.evaluations();
        }
        const double wall = median(walls);
        std::printf("  %-6s %8.0f s %12.1f %8ld %14ld %14.0f", name, preset.duration, wall, steps, evaluations,
                    wall * 1e6 / static_cast<double>(evaluations));
        if (std::strcmp(name, "case3") == 0) std::printf("   target < 50 ms: %s", verdict(wall, 50));
        std::printf("\n");
    }

    std::printf("\nthe program as a process (%s), medians of 21 starts:\n", exe.c_str());
    const double version = medianProcessMs(exe, {"--version"}, 21);
    const double headless = medianProcessMs(exe, {"--headless", "--preset", "case1", "--duration", "0.01"}, 21);
    std::printf("  gyrosphere --version              %8.1f ms   target < 15 ms: %s\n", version, verdict(version, 15));
    std::printf("  headless start (case1, 0.01 s)    %8.1f ms   target < 15 ms: %s\n", headless, verdict(headless, 15));
    const double case3Process = medianProcessMs(exe, {"--headless", "--preset", "case3", "--rtol", "1e-8", "--atol", "1e-10"}, 5);
    std::printf("  headless case3, rtol 1e-8         %8.1f ms   (median of 5)\n", case3Process);

    // A sweep of 1,000 short runs (case1, 0.5 s, each with its CSV and session) in one command
    // with two jobs, against 1,000 times one such run started as a process of its own.
    {
        const std::string dir = (std::filesystem::temp_directory_path() / "gyrosphere-bench-sweep1000").string();
        const std::vector<std::string> single{"--headless", "--preset", "case1", "--duration", "0.5", "--csv",
                                              dir + "-single.csv"};
        const double one = medianProcessMs(exe, single, 21);
        std::vector<double> sweeps;
        for (int rep = 0; rep < 3; ++rep) {
            std::filesystem::remove_all(dir);
            sweeps.push_back(processMs(exe, {"--headless", "--preset", "case1", "--duration", "0.5", "--sweep",
                                             "mu_k=0.1:0.6:1000", "--jobs", "2", "--out-dir", dir}) / 1000.0);
        }
        std::filesystem::remove_all(dir);
        std::filesystem::remove(dir + "-single.csv");
        const double sweep = median(sweeps);
        if (one < 0 || *std::min_element(sweeps.begin(), sweeps.end()) < 0) std::printf("\nsweep of 1,000 runs: FAILED\n");
        else std::printf("\nsweep of 1,000 case1 runs of 0.5 s, --jobs 2 (median of 3): %.2f s; 1,000 x one run as a "
                    "process (%.1f ms): %.2f s; ratio %.2f\n",
                    sweep, one, one, sweep / one);
    }

    // A sweep of four Case 3 runs, one at a time and two at a time, alternated (medians of 3).
    const std::string dir = (std::filesystem::temp_directory_path() / "gyrosphere-bench-sweep").string();
    std::vector<double> serial, parallel;
    for (int rep = 0; rep < 3; ++rep) {
        for (const char* jobs : {"1", "2"}) {
            const auto cl = app::parseCommandLine(
                {"--headless", "--preset", "case3", "--sweep", "K1=0.5:2.0:4", "--jobs", jobs, "--out-dir", dir});
            std::ostringstream out, err;
            std::filesystem::remove_all(dir);  // a folder holding a sweep's files is refused
            const auto start = Clock::now();
            app::runSweep(cl, out, err);
            (jobs[0] == '1' ? serial : parallel).push_back(std::chrono::duration<double>(Clock::now() - start).count());
        }
    }
    std::filesystem::remove_all(dir);
    std::printf("\nsweep of 4 case3 runs (70 s each): --jobs 1 %.3f s, --jobs 2 %.3f s, ratio %.2f "
                "(target <= 0.60 on 2 cores; %u cores here): %s\n",
                median(serial), median(parallel), median(parallel) / median(serial), std::thread::hardware_concurrency(),
                targets.atMost(median(parallel) / median(serial), 0.6));
    targets.summary();
    return 0;
}
