#include "scriptfile.h"

#include <QString>

namespace gyro {

control::ControllerScript readControllerScript(const std::string& path) {
    QByteArray bytes = readFile(QString::fromStdString(path), kMaxScriptBytes, "a controller script");
    bytes.replace("\r\n", "\n");
    const QString text = QString::fromUtf8(bytes);
    if (text.toUtf8() != bytes) throw InputError(path + " is not UTF-8 text (a Python script is)");
    for (const QChar c : text)
        if (c.unicode() < 0x20 && c != '\n' && c != '\t')
            throw InputError(path + " holds a control character (U+" +
                             QString::number(c.unicode(), 16).rightJustified(4, '0').toUpper().toStdString() +
                             "); a Python script is text");
    if (bytes.trimmed().isEmpty()) throw InputError(path + " is empty (a controller script defines RATE and control(t, obs))");
    return control::ControllerScript{path, bytes.toStdString()};
}

}  // namespace gyro
