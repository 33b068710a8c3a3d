// The goal controller's benchmark: the measured targets of docs/control.md, each printed beside
// its target, MISS where it misses, ending "N of M targets met":
//   1. Case 3's robot to the goal (1, 0.5) m, the baseline (controller 2 with a position loop) beside it;
//   2. the Monte-Carlo of docs/control.md section 10 through the program's own seeded sweep: how
//      many of 100 runs end within 1 cm at under 2 mm/s over [40, 60] s, and the median final
//      error against the baseline's on the same runs;
//   3. a circle of 0.5 m at 0.1 m/s: the cross-track RMS over two laps after the first quarter;
//   4. no run of the study non-finite, past tau_max or slipping (and how often it slips);
//   5. the study's wall time with --jobs 2 at rtol 1e-8, and one right-hand side with the goal
//      controller against controller 2's.
//
// usage: gyrosphere_bench_goal [--exe PATH]   (PATH: the program to start; default: this build's)
#include "benchsupport.h"
#include "targets.h"

#include "core/files/export.h"
#include "core/physics/model.h"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

using namespace gyro;
using namespace gyro::bench;

namespace {

Targets targets;

double distance(const Sample& s, double x, double y) { return std::hypot(s.x[idx::r0] - x, s.x[idx::r0 + 1] - y); }

struct Hold {
    double at30 = NAN;       // m
    double arrived = NAN;    // s: within 5 mm from here on
    double errorMax = 0;     // m, over [30, 60] s
    double speedMax = 0;     // m/s, over [30, 60] s
};

Hold toTheGoal(const char* controller) {
    Parameters p = presetParameters(*findPreset("case3-goal"));
    setParameter(p, "controller", controller);
    Simulation sim(p, SimulationSettings{});
    Hold h;
    double lastAway = 0;
    sim.advanceTo(60, [&](const Sample& s) {
        const double e = distance(s, p.goal.x(), p.goal.y());
        if (e >= 0.005) lastAway = s.t;
        if (s.t == 30) h.at30 = e;
        if (s.t < 30) return;
        h.errorMax = std::max(h.errorMax, e);
        h.speedMax = std::max(h.speedMax, vec3At(s.x, idx::v).norm());
    });
    h.arrived = lastAway < 60 ? lastAway : NAN;  // NaN: not within 5 mm at the end
    return h;
}

double circleRms() {
    Parameters p = presetParameters(*findPreset("case3"));
    for (const char* a : {"controller=goal", "goal=0,0.5,0", "path=circle", "path_radius=0.5", "path_speed=0.1"})
        applyAssignment(p, a);
    const double lap = 2 * M_PI * 0.5 / 0.1, from = lap / 4, to = from + 2 * lap;
    Simulation sim(p, SimulationSettings{});
    double squares = 0;
    long n = 0;
    sim.advanceTo(to, [&](const Sample& s) {
        if (s.t < from) return;
        const double crossTrack = std::hypot(s.x[idx::r0], s.x[idx::r0 + 1] - 0.5) - 0.5;
        squares += crossTrack * crossTrack;
        ++n;
    });
    return std::sqrt(squares / static_cast<double>(n));
}

struct Study {
    int runs = 0, succeeded = 0, unfinished = 0, slipping = 0, pastLimit = 0;
    double medianFinal = NAN;  // m
    double wall = NAN;         // s
};

// The seeded Monte-Carlo through the program (controller: goal or baseline), read back from its
// sweep.csv and run CSVs.
Study monteCarlo(const std::string& exe, const char* controller, const char* jobs) {
    const std::string dir = (std::filesystem::temp_directory_path() / (std::string("gyrosphere-bench-goal-") + controller)).string();
    std::filesystem::remove_all(dir);
    Study st;
    st.wall = processMs(exe, {"--headless", "--preset", "case3-goal", "--set", std::string("controller=") + controller,
                              "--duration", "60", "--rtol", "1e-8", "--sample", "R2=sphere:0:0.007", "--sample",
                              "R3=sphere:0:0.007", "--sample", "goal=circle:0.5:1.5", "--sample", "mu=0.3:0.8",
                              "--sample", "mu_k=0.1:0.3", "--runs", "100", "--seed", "1", "--jobs", jobs, "--out-dir", dir}) /
              1000;
    std::ifstream table(dir + "/sweep.csv");
    std::string line;
    std::getline(table, line);
    const auto header = csvCells(line);
    const auto column = [&](const char* name) { return std::find(header.begin(), header.end(), name) - header.begin(); };
    std::vector<double> finals;
    while (std::getline(table, line)) {
        const auto row = csvCells(line);
        ++st.runs;
        if (row[column("status")] != "finished") ++st.unfinished;
        if (std::stod(row[column("slip_time")]) > 0) ++st.slipping;
        if (std::stod(row[column("tau_peak")]) > presetParameters(*findPreset("case3-goal")).tau_max) ++st.pastLimit;
        const double gx = std::stod(row[column("goal_x")]), gy = std::stod(row[column("goal_y")]);
        finals.push_back(std::stod(row[column("goal_error_final")]));
        std::ifstream csv(dir + "/" + row[0] + ".csv");
        std::getline(csv, line);
        const auto h = csvCells(line);
        const auto at = [&](const char* name) { return std::find(h.begin(), h.end(), name) - h.begin(); };
        const auto t = at("t"), x = at("x"), y = at("y"), vx = at("vx"), vy = at("vy"), vz = at("vz");
        double errorMax = 0, speedMax = 0;
        bool finite = true;
        while (std::getline(csv, line)) {
            const auto c = csvCells(line);
            for (const auto& cell : c) finite = finite && std::isfinite(std::stod(cell));
            if (std::stod(c[t]) < 40) continue;
            errorMax = std::max(errorMax, std::hypot(std::stod(c[x]) - gx, std::stod(c[y]) - gy));
            speedMax = std::max(speedMax, std::sqrt(std::pow(std::stod(c[vx]), 2) + std::pow(std::stod(c[vy]), 2) +
                                                    std::pow(std::stod(c[vz]), 2)));
        }
        if (!finite) ++st.unfinished;
        if (errorMax < 0.01 && speedMax < 0.002) ++st.succeeded;
    }
    std::filesystem::remove_all(dir);
    if (!finals.empty()) st.medianFinal = median(finals);
    return st;
}

}  // namespace

int main(int argc, char** argv) {
    const std::string exe = programFromArguments(argc, argv, GYROSPHERE_EXE);
    std::printf("gyrosphere goal benchmark\n\n");

    const Hold goal = toTheGoal("goal"), baseline = toTheGoal("baseline");
    std::printf("1. Case 3's robot to (1, 0.5) m (dopri5, default tolerances)      goal        baseline\n");
    std::printf("   error at 30 s                         %8.2f mm  %8.2f mm   target < 5 mm: %s\n", 1e3 * goal.at30,
                1e3 * baseline.at30, targets.below(goal.at30, 0.005));
    const auto when = [](double t) {
        char text[32] = "   never  ";
        if (std::isfinite(t)) std::snprintf(text, sizeof text, "%8.2f s ", t);
        return std::string(text);
    };
    std::printf("   within 5 mm for good from             %s  %s   target by 30 s: %s\n", when(goal.arrived).c_str(),
                when(baseline.arrived).c_str(), targets.below(std::isfinite(goal.arrived) ? goal.arrived : -1, 30));
    std::printf("   largest error over [30, 60] s         %8.2f mm  %8.2f mm   target < 5 mm: %s\n", 1e3 * goal.errorMax,
                1e3 * baseline.errorMax, targets.below(goal.errorMax, 0.005));
    std::printf("   largest speed over [30, 60] s         %8.3f mm/s %7.3f mm/s target < 1 mm/s: %s\n", 1e3 * goal.speedMax,
                1e3 * baseline.speedMax, targets.below(goal.speedMax, 0.001));

    const Study study = monteCarlo(exe, "goal", "2");
    const Study base = monteCarlo(exe, "baseline", "1");
    std::printf("\n2. Monte-Carlo, 100 seeded runs (seed 1, rtol 1e-8, 60 s; docs/control.md section 10)\n");
    std::printf("   within 1 cm at under 2 mm/s over [40, 60] s  %3d of %d   target >= 95: %s   (baseline: %d)\n",
                study.succeeded, study.runs, targets.atLeast(study.runs == 100 ? study.succeeded : -1, 95), base.succeeded);
    std::printf("   median final error: goal %.2f mm, baseline %.2f mm, ratio %.1f   target >= 10: %s\n",
                1e3 * study.medianFinal, 1e3 * base.medianFinal, base.medianFinal / study.medianFinal,
                targets.atLeast(base.medianFinal / study.medianFinal, 10));

    const double rms = circleRms();
    std::printf("\n3. circle r 0.5 m at 0.1 m/s, Case 3's offsets: cross-track RMS %.2f mm   target < 10 mm: %s\n", 1e3 * rms,
                targets.below(rms, 0.01));

    std::printf("\n4. the study's runs: %d unfinished or non-finite, %d past tau_max, %d slipping   target 0, 0, 0: %s\n",
                study.unfinished, study.pastLimit, study.slipping,
                targets.atMost(study.unfinished + study.pastLimit + study.slipping, 0));

    const Parameters p3 = presetParameters(*findPreset("case3"));
    Parameters withGoal = p3;
    setParameter(withGoal, "controller", "goal");
    const State x = case3State();
    const double rhsGoal = nsPerEvaluation(ContactMode::Stick, x, withGoal), rhsTwo = nsPerEvaluation(ContactMode::Stick, x, p3);
    std::printf("\n5. the study with --jobs 2 at rtol 1e-8: %.2f s (%u cores here)   target < 10 s: %s\n", study.wall,
                std::thread::hardware_concurrency(), targets.below(study.wall, 10));
    std::printf("   one right-hand side (Case 3 state at 20 s, the law evaluated in it): goal %.0f ns, controller 2 %.0f ns, "
                "ratio %.2f   target <= 1.2: %s\n",
                rhsGoal, rhsTwo, rhsGoal / rhsTwo, targets.atMost(rhsGoal / rhsTwo, 1.2));
    targets.summary();
    return 0;
}
