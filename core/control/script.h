// A controller written as a Python script (docs/user/python.md): the file defines RATE (Hz) and
// control(t, obs), which returns the three motor torques on the case (N m, case frame a^(2)).
// The core holds the script as text only; the embedded interpreter that runs it lives in a
// library of its own (app/script), loaded when a script is used.
#pragma once

#include <string>

namespace gyro::control {

// s of wall time: a call of the script's control that takes longer is interrupted (raised into
// as TimeoutError when it runs Python code again) and stops the run.
constexpr double kScriptCallLimit = 0.5;

struct ControllerScript {
    std::string file;    // the file's name as given, for tracebacks and messages
    std::string source;  // the whole file, newlines as "\n": what a session records
};

// A script's call failed (an exception in it, a call over the time limit): the run cannot go
// on. Not an std::exception, so that nothing on the way (the stepper's guard) takes it for a
// failure of the integrator; the run's owner reports it.
struct ControllerScriptError {
    double t;             // s, the sample instant of the failed call; NaN when the script failed to load
    std::string message;  // what went wrong, with Python's traceback
};

}  // namespace gyro::control
