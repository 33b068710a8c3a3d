// gyrosphere's benchmark: nanoseconds per right-hand-side evaluation and the cost of each
// reference case at rtol 1e-8. Medians over repeated runs (the machines are shared and noisy).
#include "app/sweep.h"
#include "core/presets.h"
#include "core/simulation.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <thread>
#include <vector>

using namespace gyro;
using Clock = std::chrono::steady_clock;

namespace {

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

// A representative state: Case 3 after 20 s (tilted gyro, rolling, offsets, every force on).
State case3State() {
    const Parameters p = presetParameters(*findPreset("case3"));
    Simulation sim(p, SimulationSettings{});
    sim.advanceTo(20.0, nullptr);
    return sim.sampleAt(20.0).x;
}

double nsPerEvaluation(ContactMode mode, const State& x, const Parameters& p) {
    SegmentContext ctx;
    ctx.params = &p;
    ctx.mode = mode;
    ctx.desiredShellRate = p.w_d;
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

}  // namespace

int main() {
    std::printf("gyrosphere benchmark (medians of 7 runs)\n\n");
    const Parameters p3 = presetParameters(*findPreset("case3"));
    const State x = case3State();
    std::printf("right-hand side, one evaluation (Case 3 state at t = 20 s):\n");
    std::printf("  stick (13x13 contact system)      %8.0f ns\n", nsPerEvaluation(ContactMode::Stick, x, p3));
    std::printf("  slip (11x11 contact system)       %8.0f ns\n", nsPerEvaluation(ContactMode::Slip, x, p3));
    std::printf("  frictionless (11x11)              %8.0f ns\n\n", nsPerEvaluation(ContactMode::Frictionless, x, p3));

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
        std::printf("  %-6s %8.0f s %12.1f %8ld %14ld %14.0f\n", name, preset.duration, wall, steps, evaluations,
                    wall * 1e6 / static_cast<double>(evaluations));
    }
    std::printf("\ntargets: one evaluation under 2000 ns; case3 under 200 ms of wall time\n");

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
                "(target <= 0.60 on 2 cores; %u cores here)\n",
                median(serial), median(parallel), median(parallel) / median(serial), std::thread::hardware_concurrency());
    return 0;
}
