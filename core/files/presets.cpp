#include "presets.h"

#include "sessionfile.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>

#include <algorithm>
#include <cstdio>

namespace gyro {

namespace {

// The texts of the presets shipped after ui/widgets/translation.cpp's list of them (kPresetTexts),
// for lupdate; the window translates every preset's title and what to look for (context "Presets").
[[maybe_unused]] const char* const kLaterPresetTexts[] = {
    QT_TRANSLATE_NOOP("Presets", "Case 3's robot sent to a goal"),
    QT_TRANSLATE_NOOP("Presets", "The goal controller drives Case 3's robot to (1, 0.5) m and holds it there. Gravity on the offset mass centres still tilts the gyro, but the controller damps its precession, so the tilt grows to the hanging 1.13 rad, where the mass centre is straight below the centre, and stops there; the robot is within 5 mm of the goal by 30 s and stays, at under 1 mm/s."),
};

// Reads every parameter-set file of a folder; a file with a preset's name replaces it, others
// are added. A bad file is reported and passed over: it never takes the program down.
void readPresetFolder(const QDir& dir, std::vector<Preset>& out) {
    for (const QString& file : dir.entryList({"*.json"}, QDir::Files, QDir::Name)) {
        try {
            Preset preset = parameterSetFromJson(readFile(dir.filePath(file)));
            auto same = std::find_if(out.begin(), out.end(), [&](const Preset& p) { return p.name == preset.name; });
            if (same != out.end()) *same = std::move(preset);
            else out.push_back(std::move(preset));
        } catch (const InputError& e) {
            std::fprintf(stderr, "gyrosphere: preset %s: %s\n", qPrintable(dir.filePath(file)), e.what());
        }
    }
}

}  // namespace

QString installedPresetFolder() {
    // The executable's own path, without needing an application object (headless runs have none).
    const QFileInfo exe(QFileInfo(QStringLiteral("/proc/self/exe")).canonicalFilePath());
    return QDir::cleanPath(exe.absolutePath() + QStringLiteral("/../share/gyrosphere/presets"));
}

// The presets ship as parameter-set files (resources/presets), compiled in as Qt resources; an
// installed program also reads PREFIX/share/gyrosphere/presets, where a lab can add its own.
const std::vector<Preset>& presets() {
    static const std::vector<Preset> list = [] {
        std::vector<Preset> out;
        readPresetFolder(QDir(QStringLiteral(":/presets")), out);
        const QDir installed(installedPresetFolder());
        if (installed.exists()) readPresetFolder(installed, out);
        return out;
    }();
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
