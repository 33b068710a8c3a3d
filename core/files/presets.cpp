#include "presets.h"

#include "sessionfile.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>

#include <algorithm>
#include <cstdio>
#include <optional>

namespace gyro {

namespace {

// Reads every parameter-set file of a folder; a file with a preset's name replaces it, others
// are added. A bad file is reported and passed over: it never takes the program down.
void readPresetFolder(const QDir& dir, std::vector<Preset>& out) {
    // In the order of their names without ".json": case3 before case3-goal (a name that another
    // begins with comes first).
    QStringList files = dir.entryList({"*.json"}, QDir::Files);
    std::sort(files.begin(), files.end(), [](const QString& a, const QString& b) { return a.chopped(5) < b.chopped(5); });
    for (const QString& file : files) {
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

namespace {
std::optional<QString>& namedPresetFolder() {
    static std::optional<QString> folder;
    return folder;
}
}  // namespace

void setInstalledPresetFolder(const QString& folder) { namedPresetFolder() = folder; }

QString installedPresetFolder() {
    if (namedPresetFolder()) return *namedPresetFolder();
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
        const QString folder = installedPresetFolder();
        if (!folder.isEmpty() && QDir(folder).exists()) readPresetFolder(QDir(folder), out);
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
