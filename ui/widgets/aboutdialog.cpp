#include "aboutdialog.h"

#include "settingsfile.h"
#include "core/files/presets.h"

#include <QCoreApplication>
#include <QDir>
#include <QMessageBox>
#include <QStandardPaths>

namespace gyro::ui {

namespace {

QString folderRow(const QString& what, const QString& path) {
    return QStringLiteral("<tr><td>%1</td><td><code>%2</code></td></tr>").arg(what, QDir::toNativeSeparators(path).toHtmlEscaped());
}

}  // namespace

QString aboutText() {
    const QString userSets = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + QStringLiteral("/parameter-sets");
    const QString installed = installedPresetFolder();
    const QString presets = !installed.isEmpty() && QDir(installed).exists()
                                ? installed
                                : QCoreApplication::translate("About", "built into the program (not installed)");
    return QCoreApplication::translate("About",
               "<h3>gyrosphere %1</h3>"
               "<p>A real-time simulator of a spherical rolling robot driven by a gyro (a momentum wheel) "
               "inside its shell.</p>"
               "<p>It implements the three-body model (shell, gyro case, rotor) of the paper <i>Dynamics and "
               "control of a spherical rolling robot equipped with a gyro</i>: rolling contact that sticks and "
               "slips, rolling, spin and internal friction, gravity on offset mass centres, an impulse and a "
               "velocity-feedback controller. The conventions are in docs/model.md.</p>"
               "<p>Free software under the GNU General Public License, version 3 or later. It comes with "
               "absolutely no warranty.</p>")
               .arg(QStringLiteral(GYROSPHERE_VERSION)) +
           QStringLiteral("<table>") +
           folderRow(QCoreApplication::translate("About", "Your parameter sets"), userSets) +
           folderRow(QCoreApplication::translate("About", "Settings"), settingsFiles().front()) +
           folderRow(QCoreApplication::translate("About", "Presets"), presets) + QStringLiteral("</table>");
}

void showAboutDialog(QWidget* parent) {
    QMessageBox::about(parent, QCoreApplication::translate("About", "About gyrosphere"), aboutText());
}

}  // namespace gyro::ui
