#include "session.h"

#include "runsettings.h"

#include <algorithm>
#include <cmath>

namespace gyro {

namespace {

const std::pair<ChangeKind, const char*> kKindNames[] = {
    {ChangeKind::Parameters, "parameters"}, {ChangeKind::Controller, "controller"}, {ChangeKind::Kick, "kick"},
    {ChangeKind::ManualDrive, "manual-drive"}, {ChangeKind::Integrator, "integrator"},
    {ChangeKind::Branch, "branch"}};

std::string at(std::size_t i) { return "timeline[" + std::to_string(i) + "]"; }

// The run-settings table's rules, with the place in the file named.
void checkIntegrator(const IntegratorSettings& s, const std::string& where) {
    try {
        validate(s);
    } catch (const InputError& e) {
        const std::string text = e.what();
        throw InputError(where + "." + text.substr(0, text.find(' ')) + ": " + text);
    }
}

}  // namespace

const char* changeKindName(ChangeKind kind) {
    for (const auto& [k, name] : kKindNames)
        if (k == kind) return name;
    return "?";
}

std::optional<ChangeKind> parseChangeKind(const std::string& name) {
    for (const auto& [k, n] : kKindNames)
        if (name == n) return k;
    return std::nullopt;
}

std::vector<Assignment> liveDifferences(const Parameters& before, const Parameters& after) {
    std::vector<Assignment> out;
    for (const auto& spec : parameterTable())
        if (spec.applies == Applies::Live && !sameParameter(before, after, spec))
            out.emplace_back(spec.name, formatParameter(after, spec));
    return out;
}

void applyChange(Simulation& sim, const SessionChange& change) {
    if (change.kind == ChangeKind::Branch) return;  // replaySession continues the run there
    if (change.kind == ChangeKind::Integrator) {
        sim.setIntegratorSettings(change.integrator);
        return;
    }
    Parameters p = sim.parameters();
    for (const auto& [name, value] : change.assignments) setParameter(p, name, value);
    std::string error;
    if (!sim.setParameters(p, &error)) throw InputError(error);
}

void checkSession(const Session& s) {
    try {
        validate(s.start);
    } catch (const InputError& e) {
        throw InputError(std::string("parameters: ") + e.what());
    }
    checkIntegrator(s.settings.integrator, "integrator");
    try {
        validate(s.settings, s.duration);
    } catch (const InputError& e) {
        const std::string text = e.what();
        throw InputError(text.substr(0, text.find(' ')) + ": " + text);
    }
    Parameters p = s.start;
    double previous = 0;
    for (std::size_t i = 0; i < s.timeline.size(); ++i) {
        const SessionChange& c = s.timeline[i];
        if (!(std::isfinite(c.t) && c.t >= previous && c.t <= 1e6))
            throw InputError(at(i) + ".t: " + formatNumber(c.t) + " is not allowed: changes come in time order, so at " +
                             formatNumber(previous) + " s or later (and at most 1e6 s)");
        previous = c.t;
        if (c.kind == ChangeKind::Branch) {
            if (!(c.land > c.t)) throw InputError(at(i) + ".land: " + formatNumber(c.land) + " is not allowed: it comes after the branch's t (" + formatNumber(c.t) + " s)");
            const double k = c.t / s.settings.sampleInterval;
            if (std::abs(k - std::round(k)) > 1e-6)
                throw InputError(at(i) + ".t: " + formatNumber(c.t) + " is not allowed: a branch lies on a sample instant (a multiple of sample_dt = " + formatNumber(s.settings.sampleInterval) + " s)");
            continue;
        }
        if (c.kind == ChangeKind::Integrator) {
            checkIntegrator(c.integrator, at(i) + ".integrator");
            continue;
        }
        for (const auto& [name, value] : c.assignments) {
            const ParamSpec* spec = findParameter(name);
            if (spec != nullptr && spec->applies != Applies::Live)
                throw InputError(at(i) + ".set." + name + ": '" + name +
                                 "' applies only at a reset, so it cannot change while running");
            try {
                setParameter(p, name, value);
            } catch (const InputError& e) {
                throw InputError(at(i) + ".set." + name + ": " + e.what());
            }
        }
        try {
            validate(p);
        } catch (const InputError& e) {
            throw InputError(at(i) + ": the set after this change is not allowed: " + e.what());
        }
    }
}

SessionState sessionStateAfter(const Session& session, std::size_t n) {
    SessionState state{session.start, session.settings.integrator};
    for (std::size_t i = 0; i < n && i < session.timeline.size(); ++i) {
        const SessionChange& c = session.timeline[i];
        if (c.kind == ChangeKind::Integrator) state.integrator = c.integrator;
        else
            for (const auto& [name, value] : c.assignments) setParameter(state.parameters, name, value);
    }
    return state;
}

std::size_t branchSession(Session& session, double t) {
    auto& timeline = session.timeline;
    const auto firstDropped = std::find_if(timeline.begin(), timeline.end(), [t](const SessionChange& c) { return c.t > t; });
    const std::size_t dropped = static_cast<std::size_t>(timeline.end() - firstDropped);
    SessionChange branch;
    branch.t = t;
    branch.kind = ChangeKind::Branch;
    if (firstDropped != timeline.end()) branch.land = firstDropped->t;
    timeline.erase(firstDropped, timeline.end());
    timeline.push_back(branch);
    session.duration = t;
    return dropped;
}

std::unique_ptr<Simulation> replaySession(const Session& session, const Simulation::SampleSink& sink,
                                          const Simulation::ControllerMaker& scriptController) {
    if (session.script && !scriptController)
        throw InputError("the session's motor is driven by the controller script " + session.script->file +
                         " (Python code it carries), which is not run here");
    auto sim = std::make_unique<Simulation>(session.start, session.settings);
    if (session.script) sim->useController(scriptController);
    // Samples pass through here; before a branch at tBranch those after it are the dropped run's.
    double tBranch = INFINITY;
    bool haveLast = false;
    Sample last;
    const auto pass = [&](const Sample& s) {
        if (s.t > tBranch) return;
        last = s;
        haveLast = true;
        if (sink) sink(s);
    };
    for (std::size_t i = 0; i < session.timeline.size(); ++i) {
        const SessionChange& change = session.timeline[i];
        // A change after the shown time (made while the run was a step ahead of the view)
        // has no effect on the run up to the duration.
        if (change.t > session.duration) break;
        if (change.kind == ChangeKind::Branch) {
            // The steps of the run that was branched: up to the branch, none crossing the first
            // change it dropped; then the run continues from the sample at the branch.
            tBranch = change.t;
            sim->advanceNoCrossing(change.t, change.land, pass);
            tBranch = INFINITY;
            if (!haveLast || last.t != change.t)
                throw InputError("timeline[" + std::to_string(i) + "]: the branch at t = " + formatNumber(change.t) +
                                 " s has no sample of the run there (it " +
                                 (sim->status() == RunStatus::Running ? "is no sample instant" : "stopped before, at " + formatNumber(sim->endTime()) + " s") + ")");
            const SessionState state = sessionStateAfter(session, i);
            sim->branchFrom(change.t, last.x, state.parameters, state.integrator);
            continue;
        }
        // A run that stopped takes no change; a later branch may continue it from before the stop.
        if (sim->advanceLanding(change.t, pass) != RunStatus::Finished) continue;
        applyChange(*sim, change);
    }
    sim->advanceTo(session.duration, pass, false);
    return sim;
}

}  // namespace gyro
