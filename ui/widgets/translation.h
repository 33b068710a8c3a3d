#pragma once
// The window in the user's language: the translators for the system locale, and the texts that
// come from the physics' tables and the shipped presets (which carry no Qt) put into that
// language.

#include "core/physics/parameters.h"
#include "core/files/presets.h"

#include <QLocale>
#include <QString>

class QCoreApplication;

namespace gyro::ui {

// Loads gyrosphere's own translation (built into the program) and Qt's (for its dialogs) for
// the locale; English needs none. Returns the languages that were loaded, e.g. "de".
QStringList installTranslators(QCoreApplication& app, const QLocale& locale = QLocale());

// A parameter's words ("shell mass") and description, in the window's language.
QString parameterWords(const ParamSpec& spec);
QString parameterDescription(const ParamSpec& spec);

// A shipped preset's title and what to look for in it; a user's own set keeps its own words.
QString presetTitle(const Preset& preset);
QString presetLookFor(const Preset& preset);
QString presetShortTitle(const Preset& preset);  // the title before its colon: "Case 2"

}  // namespace gyro::ui
