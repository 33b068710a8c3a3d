#include "sweeptable.h"

#include "core/physics/parameters.h"

#include <cstdio>

// Marks a text for the translation tools without translating it here.
#ifndef GYRO_TRANSLATE_NOOP
#define GYRO_TRANSLATE_NOOP(context, text) text
#endif

namespace gyro {

namespace {

std::string printed(const char* format, double v) {
    char text[40];
    std::snprintf(text, sizeof text, format, v);
    return text;
}
// 15 significant digits, as the run CSV's values.
std::string digits15(double v) { return printed("%.15g", v); }
// NaN (none) as an empty cell.
std::string orEmpty(double v) { return std::isfinite(v) ? formatNumber(v) : std::string(); }

const SweepColumn kColumns[] = {
    {.name = "status", .label = "", .shownScale = 1, .cell = [](const RunHeadline& h) { return std::string(runStatusName(h.status)); }},
    {.name = "end_time", .label = GYRO_TRANSLATE_NOOP("SweepFigures", "end time (s)"), .shownScale = 1,
     .cell = [](const RunHeadline& h) { return digits15(h.endTime); }},
    {.name = "final_x", .label = GYRO_TRANSLATE_NOOP("SweepFigures", "final x (m)"), .shownScale = 1,
     .cell = [](const RunHeadline& h) { return digits15(h.finalX + 0.0); }},  // + 0.0: no "-0"
    {.name = "final_y", .label = GYRO_TRANSLATE_NOOP("SweepFigures", "final y (m)"), .shownScale = 1,
     .cell = [](const RunHeadline& h) { return digits15(h.finalY + 0.0); }},
    {.name = "peak_eta", .label = GYRO_TRANSLATE_NOOP("SweepFigures", "peak tilt \u03b7 (deg)"), .shownScale = 180.0 / M_PI,
     .cell = [](const RunHeadline& h) { return digits15(h.peakEta); }},
    {.name = "H_drift_relative", .label = GYRO_TRANSLATE_NOOP("SweepFigures", "relative drift of H, max |H - H(0)| / |H(0)|"),
     .shownScale = 1, .cell = [](const RunHeadline& h) { return printed("%.6g", h.hDriftRelative); }},
    {.name = "slip_time", .label = GYRO_TRANSLATE_NOOP("SweepFigures", "time slipping (s)"), .shownScale = 1,
     .cell = [](const RunHeadline& h) { return digits15(h.slipTime); }},
    {.name = "stop_time", .label = GYRO_TRANSLATE_NOOP("SweepFigures", "time it comes to rest (s)"), .shownScale = 1,
     .cell = [](const RunHeadline& h) { return std::isfinite(h.stopTime) ? printed("%.12g", h.stopTime) : std::string(); }},
    {.name = "precession_rate", .label = "", .shownScale = 1, .cell = [](const RunHeadline& h) { return orEmpty(h.precessionRate); }},
    {.name = "precession_rate_estimate", .label = "", .shownScale = 1,
     .cell = [](const RunHeadline& h) { return orEmpty(h.precessionRateEstimate); }},
    {.name = "goal_error_final", .label = GYRO_TRANSLATE_NOOP("SweepFigures", "final distance to the goal (m)"), .shownScale = 1,
     .cell = [](const RunHeadline& h) { return orEmpty(h.goalErrorFinal); }},
    {.name = "time_to_goal", .label = GYRO_TRANSLATE_NOOP("SweepFigures", "time it arrives at the goal to stay (s)"), .shownScale = 1,
     .cell = [](const RunHeadline& h) { return orEmpty(h.timeToGoal); }},
    {.name = "hold_speed_max", .label = GYRO_TRANSLATE_NOOP("SweepFigures", "largest speed at the goal (m/s)"), .shownScale = 1,
     .cell = [](const RunHeadline& h) { return orEmpty(h.holdSpeedMax); }},
    {.name = "path_rms_error", .label = GYRO_TRANSLATE_NOOP("SweepFigures", "RMS distance to the path (m)"), .shownScale = 1,
     .cell = [](const RunHeadline& h) { return orEmpty(h.pathRmsError); }},
    {.name = "tau_peak", .label = GYRO_TRANSLATE_NOOP("SweepFigures", "largest motor torque component (N m)"), .shownScale = 1,
     .cell = [](const RunHeadline& h) { return formatNumber(h.torquePeak); }},
    {.name = "offset_estimate", .label = GYRO_TRANSLATE_NOOP("SweepFigures", "estimated offset mass moment (kg m)"), .shownScale = 1,
     .cell = [](const RunHeadline& h) { return orEmpty(h.offsetEstimate); }},
    {.name = "offset_moment", .label = GYRO_TRANSLATE_NOOP("SweepFigures", "offset mass moment (kg m)"), .shownScale = 1,
     .cell = [](const RunHeadline& h) { return orEmpty(h.offsetMoment); }},
    {.name = "wall_time_s", .label = "", .shownScale = 1, .cell = [](const RunHeadline& h) { return formatNumber(h.wallTime); }},
};

}  // namespace

std::span<const SweepColumn> sweepColumns() { return kColumns; }

const SweepColumn* findSweepColumn(const std::string& name) {
    for (const SweepColumn& c : kColumns)
        if (name == c.name) return &c;
    return nullptr;
}

}  // namespace gyro
