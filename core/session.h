// A session: where a run starts (preset, full parameter set, stepper and tolerances) and the
// timeline of every change made while it ran, each at its simulated time. Replaying a session
// reproduces the run exactly (see Simulation::advanceLanding). Reading and writing the JSON
// form is in sessionfile.h.
#pragma once

#include "simulation.h"

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace gyro {

enum class ChangeKind { Parameters, Controller, Kick, ManualDrive, Integrator };

const char* changeKindName(ChangeKind kind);  // "parameters", "controller", "kick", "manual-drive", "integrator"
std::optional<ChangeKind> parseChangeKind(const std::string& name);

using Assignment = std::pair<std::string, std::string>;  // row name, value as setParameter reads it

struct SessionChange {
    double t = 0;  // s, simulated
    ChangeKind kind = ChangeKind::Parameters;
    std::vector<Assignment> assignments;  // every kind but Integrator: live rows only
    IntegratorSettings integrator;        // Integrator only
};

struct Session {
    std::string presetName = "case2";
    Parameters start = Parameters::defaults();
    SimulationSettings settings;
    double duration = 0;  // s, simulated time the run covers
    std::vector<SessionChange> timeline;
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

// Runs the session from its start to its duration, each change at its time; every sample goes
// to sink. Returns the simulation as it ended (status, events, steps).
std::unique_ptr<Simulation> replaySession(const Session& session, const Simulation::SampleSink& sink);

}  // namespace gyro
