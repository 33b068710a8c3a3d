#include "session.h"

#include "runsettings.h"

#include <cmath>

namespace gyro {

namespace {

const std::pair<ChangeKind, const char*> kKindNames[] = {
    {ChangeKind::Parameters, "parameters"}, {ChangeKind::Controller, "controller"}, {ChangeKind::Kick, "kick"},
    {ChangeKind::ManualDrive, "manual-drive"}, {ChangeKind::Integrator, "integrator"}};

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

std::unique_ptr<Simulation> replaySession(const Session& session, const Simulation::SampleSink& sink) {
    auto sim = std::make_unique<Simulation>(session.start, session.settings);
    for (const SessionChange& change : session.timeline) {
        // A change after the shown time (made while the run was a step ahead of the view)
        // has no effect on the run up to the duration.
        if (change.t > session.duration) break;
        if (sim->advanceLanding(change.t, sink) != RunStatus::Finished) return sim;
        applyChange(*sim, change);
    }
    sim->advanceTo(session.duration, sink, false);
    return sim;
}

}  // namespace gyro
