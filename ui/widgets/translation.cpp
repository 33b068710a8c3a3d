#include "translation.h"

#include <QCoreApplication>
#include <QLibraryInfo>
#include <QTranslator>

namespace gyro::ui {

namespace {

// The shipped presets' titles and what to look for (resources/presets), for lupdate; the
// translation test checks that every shipped preset's texts are here.
[[maybe_unused]] const char* const kPresetTexts[] = {
    QT_TRANSLATE_NOOP("Presets", "Case 1: impulse, ideal robot"),
    QT_TRANSLATE_NOOP("Presets", "A 0.08 s motor impulse sets the shell rolling at a constant 0.098 m/s along -x while the gyro nutates like a dual-spin satellite; H about the contact point is conserved."),
    QT_TRANSLATE_NOOP("Presets", "Case 2: velocity feedback, ideal robot"),
    QT_TRANSLATE_NOOP("Presets", "The feedback rolls the robot along +x and stops it a little after t = 5 s; a slow spin about the vertical remains and fades, and the gyro axis stays tilted (eta peaks near 5 s)."),
    QT_TRANSLATE_NOOP("Presets", "Case 3: velocity feedback, offset mass centres"),
    QT_TRANSLATE_NOOP("Presets", "Gravity on the offset mass centres precesses the gyro like a spinning top: the tilt keeps growing and the shell cannot come to rest."),
    QT_TRANSLATE_NOOP("Presets", "Free play"),
    QT_TRANSLATE_NOOP("Presets", "Velocity feedback with no set-point: steer the sphere yourself and watch the gyro axis tilt and nutate as the drive borrows its angular momentum."),
    QT_TRANSLATE_NOOP("Presets", "Case 3's robot sent to a goal"),
    QT_TRANSLATE_NOOP("Presets", "The goal controller drives Case 3's robot to (1, 0.5) m and holds it there. Gravity on the offset mass centres still tilts the gyro, but the controller damps its precession, so the tilt grows to the hanging 1.13 rad, where the mass centre is straight below the centre, and stops there; the robot is within 5 mm of the goal by 30 s and stays, at under 1 mm/s."),
};

}  // namespace

QStringList installTranslators(QCoreApplication& app, const QLocale& locale) {
    QStringList loaded;
    // The program's own texts first, then Qt's (the file dialogs' and message boxes' buttons).
    auto* own = new QTranslator(&app);
    if (own->load(locale, QStringLiteral("gyrosphere"), QStringLiteral("_"), QStringLiteral(":/i18n"))) {
        QCoreApplication::installTranslator(own);
        loaded << own->language();
    } else {
        delete own;
    }
    auto* qt = new QTranslator(&app);
    if (qt->load(locale, QStringLiteral("qtbase"), QStringLiteral("_"), QLibraryInfo::path(QLibraryInfo::TranslationsPath)))
        QCoreApplication::installTranslator(qt);
    else
        delete qt;
    return loaded;
}

QString parameterWords(const ParamSpec& spec) { return QCoreApplication::translate("Parameters", spec.words); }

QString parameterDescription(const ParamSpec& spec) {
    return QCoreApplication::translate("Parameters", spec.description);
}

QString presetTitle(const Preset& preset) { return QCoreApplication::translate("Presets", preset.title.c_str()); }

QString presetShortTitle(const Preset& preset) { return presetTitle(preset).section(':', 0, 0).trimmed(); }

QString presetLookFor(const Preset& preset) {
    return QCoreApplication::translate("Presets", preset.lookFor.c_str());
}

}  // namespace gyro::ui
