#include "presets.h"

namespace gyro {

const std::vector<Preset>& presets() {
    static const std::vector<Preset> list = {
        {"case1", "Case 1: impulse, ideal robot",
         "A 0.08 s motor impulse sets the shell rolling at a constant 0.098 m/s along -x while the gyro "
         "nutates like a dual-spin satellite; H about the contact point is conserved.",
         10.0,
         {"controller=impulse", "friction_rolling=off", "friction_spin=off", "friction_internal=off"}},
        {"case2", "Case 2: velocity feedback, ideal robot",
         "The feedback rolls the robot along +x and stops it a little after t = 5 s; a slow spin about the "
         "vertical remains and fades, and the gyro axis stays tilted (eta peaks near 5 s).",
         10.0,
         {"controller=feedback"}},
        {"case3", "Case 3: velocity feedback, offset mass centres",
         "Gravity on the offset mass centres precesses the gyro like a spinning top: the tilt keeps growing "
         "and the shell cannot come to rest.",
         70.0,
         {"controller=feedback", "R2=0.004,-0.006,-0.007", "R3=0,0,0.01"}},
        {"free", "Free play",
         "Velocity feedback with no set-point: steer the sphere yourself and watch the gyro axis tilt and "
         "nutate as the drive borrows its angular momentum.",
         30.0,
         {"controller=feedback", "w_d=0,0,0"}},
    };
    return list;
}

const Preset* findPreset(const std::string& name) {
    for (const auto& p : presets())
        if (p.name == name) return &p;
    return nullptr;
}

Parameters presetParameters(const Preset& preset) {
    Parameters p = Parameters::defaults();
    for (const auto& a : preset.assignments) applyAssignment(p, a);
    return p;
}

}  // namespace gyro
