// A session: where a run starts (preset, full parameter set, stepper and tolerances) and the
// timeline of every change made while it ran, each at its simulated time. Replaying a session
// reproduces the run exactly (see Simulation::advanceLanding). Reading and writing the JSON
// form is in sessionfile.h.
#pragma once

#include "simulation.h"
#include "core/control/script.h"

#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace gyro {

// Branch: the run continued from its kept sample at t; what came after t was dropped (see
// Simulation::branchFrom). The changes after a branch in the timeline are the continued run's.
enum class ChangeKind { Parameters, Controller, Kick, ManualDrive, Integrator, Branch };

// "parameters", "controller", "kick", "manual-drive", "integrator", "branch"
const char* changeKindName(ChangeKind kind);
std::optional<ChangeKind> parseChangeKind(const std::string& name);

using Assignment = std::pair<std::string, std::string>;  // row name, value as setParameter reads it

struct SessionChange {
    double t = 0;  // s, simulated
    ChangeKind kind = ChangeKind::Parameters;
    std::vector<Assignment> assignments;  // every kind but Integrator: live rows only
    IntegratorSettings integrator;        // Integrator only
    // Branch only: s, the time of the first change the branch dropped (infinite: none). No step
    // before the branch crossed it, so a replay's steps up to the branch land on it too.
    double land = INFINITY;
};

struct Session {
    std::string presetName = "case2";
    Parameters start = Parameters::defaults();
    SimulationSettings settings;
    double duration = 0;  // s, simulated time the run covers
    std::vector<SessionChange> timeline;
    // The controller script that drove the motor instead of the parameters' controller; none for
    // a run of the built-in controllers. A session with a script is code: it runs only where the
    // user agreed to run it.
    std::optional<control::ControllerScript> script;
};

// The live rows that differ between two sets, as assignments that turn before into after.
std::vector<Assignment> liveDifferences(const Parameters& before, const Parameters& after);

// Applies one change to a simulation at its current time. Throws InputError when the change
// names a row that is not live or makes the set unphysical.
void applyChange(Simulation& sim, const SessionChange& change);

// Checks what a file can get wrong beyond its syntax: a valid start set, positive settings,
// a timeline in time order from 0, live rows only, every changed set valid. A change may lie
// after the duration (the run was a step ahead of what was shown): a replay to the duration
// does not reach it, a window that runs on applies it. Throws
// InputError naming the place ("timeline[2].set.K1") and the rule.
void checkSession(const Session& session);

// The set and the integrator in force after the first n entries of the session's timeline.
struct SessionState {
    Parameters parameters;
    IntegratorSettings integrator;
};
SessionState sessionStateAfter(const Session& session, std::size_t n);

// Drops what comes after t from the session's timeline (a branch at t) and records the branch
// there. t must be at or after every entry kept; returns the entries dropped.
std::size_t branchSession(Session& session, double t);

// Runs the session from its start to its duration, each change at its time; every sample goes
// to sink. Returns the simulation as it ended (status, events, steps). A session with a script
// needs the maker of its script's controller (scriptController): without one it is refused
// (InputError), never run with another controller.
std::unique_ptr<Simulation> replaySession(const Session& session, const Simulation::SampleSink& sink,
                                          const Simulation::ControllerMaker& scriptController = {});

}  // namespace gyro
