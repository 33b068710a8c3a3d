// The JSON files of gyrosphere: sessions and parameter sets (the presets ship as parameter
// sets in resources/presets). Reading checks everything and throws InputError naming the place
// in the file (a key path such as "timeline[2].set.K1", or the line and column of a syntax
// error) and the problem. Uses Qt Core's JSON; the physics does not.
#pragma once

#include "fileio.h"
#include "presets.h"
#include "core/physics/session.h"

#include <QByteArray>
#include <QJsonObject>
#include <QString>

namespace gyro {

constexpr int kSessionFormatVersion = 2;
constexpr int kParameterSetFormatVersion = 1;

QByteArray sessionToJson(const Session& session, const std::string& programVersion);
Session sessionFromJson(const QByteArray& bytes);

// A parameter set on its own: a full set (or, in a preset, the rows that differ from the
// table's defaults) with a name, a title, what to look for and a suggested run length.
QByteArray parameterSetToJson(const Preset& meta, const Parameters& p);
// The rows of the file become the preset's assignments over the table's defaults.
Preset parameterSetFromJson(const QByteArray& bytes);

// The JSON of every row of a set ({"K1": 1.0, "R2": [0, 0, 0.01], "controller": "feedback", ...}).
QJsonObject parametersToJson(const Parameters& p);

}  // namespace gyro
