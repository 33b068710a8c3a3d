#include "presets.h"

#include "sessionfile.h"

#include <QDir>

#include <cstdio>

namespace gyro {

// The presets ship as parameter-set files (resources/presets), compiled in as Qt resources.
const std::vector<Preset>& presets() {
    static const std::vector<Preset> list = [] {
        std::vector<Preset> out;
        const QDir dir(":/presets");
        for (const QString& file : dir.entryList({"*.json"}, QDir::Files, QDir::Name)) {
            try {
                out.push_back(parameterSetFromJson(readFile(dir.filePath(file))));
            } catch (const InputError& e) {
                // A shipped file is checked by the tests; never let one take the program down.
                std::fprintf(stderr, "gyrosphere: preset %s: %s\n", qPrintable(file), e.what());
            }
        }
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
