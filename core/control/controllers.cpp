#include "controllers.h"

#include "baseline.h"
#include "feedback.h"
#include "goal.h"
#include "impulse.h"
#include "none.h"

// Marks a text for the translation tools without translating it here (no Qt in the core).
#ifndef GYRO_TRANSLATE_NOOP
#define GYRO_TRANSLATE_NOOP(context, text) text
#endif

namespace gyro::control {

namespace {

const ControllerInfo kControllers[] = {
    {.name = "none", .label = GYRO_TRANSLATE_NOOP("Controllers", "none"), .make = makeNoController},
    {.name = "impulse", .label = GYRO_TRANSLATE_NOOP("Controllers", "impulse (controller 1)"), .make = makeImpulseController},
    {.name = "feedback", .label = GYRO_TRANSLATE_NOOP("Controllers", "velocity feedback (controller 2)"),
     .make = makeFeedbackController},
    {.name = "goal", .label = GYRO_TRANSLATE_NOOP("Controllers", "goal seeking and path following"), .make = makeGoalController},
    {.name = "baseline", .label = GYRO_TRANSLATE_NOOP("Controllers", "controller 2 sent to the goal (baseline)"),
     .make = makeBaselineController},
};

}  // namespace

std::span<const ControllerInfo> controllers() { return kControllers; }

}  // namespace gyro::control
