// The reference cases of MODEL.md section 6 and a free-play set, as assignments to the table.
// They ship as parameter-set files in resources/presets (see sessionfile.h).
#pragma once

#include "core/physics/parameters.h"

#include <QString>

#include <string>
#include <vector>

namespace gyro {

struct Preset {
    std::string name;         // as on the command line
    std::string title;        // for menus
    std::string lookFor;      // one or two sentences: what the preset demonstrates
    double duration;          // s, the run length of the reference case
    std::vector<std::string> assignments;  // NAME=VALUE over the table's defaults
};

// The compiled-in presets, then those of installedPresetFolder() (same name: the file wins).
const std::vector<Preset>& presets();
// PREFIX/share/gyrosphere/presets beside the running executable's PREFIX/bin, or the folder a
// library loaded by another program (the Python module in python3) named for itself with
// setInstalledPresetFolder(); empty when there is none.
QString installedPresetFolder();
// Takes the place of the executable's folder; called before the first presets(). An empty folder:
// the compiled-in presets only.
void setInstalledPresetFolder(const QString& folder);
const Preset* findPreset(const std::string& name);
Parameters presetParameters(const Preset& preset);

}  // namespace gyro
