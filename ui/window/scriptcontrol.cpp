#include "scriptcontrol.h"

#include "mainwindow.h"
#include "runfiles.h"

#include "core/files/scriptfile.h"

#include <QDialog>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFontDatabase>
#include <QLabel>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QStatusBar>
#include <QTimer>
#include <QVBoxLayout>

#include <cmath>

namespace gyro::ui {

ScriptControl::ScriptControl(MainWindow* window, ScriptController maker)
    : QObject(window), m_window(window), m_maker(maker), m_label(new QLabel) {
    connect(window->worker(), &SimulationWorker::scriptFailed, this, &ScriptControl::showFailure);
    m_label->setObjectName("script");
    m_label->setWordWrap(true);
    m_label->hide();
}

void ScriptControl::openSessionOnceAgreed(const Session& session) {
    // Code: it runs once the user, shown the script, agrees; asked when the window is up.
    QTimer::singleShot(0, this, [this, session] {
        Simulation::ControllerMaker maker;
        QString error;
        if (agreeToRun(session, tr("The session"), maker, &error))
            m_window->m_thread->post([w = m_window->worker(), session, maker] { w->openSession(session, {}, maker); });
        else
            m_window->statusBar()->showMessage(error.isEmpty() ? tr("The session was not opened: its controller script was not run")
                                                               : tr("The session was not opened: %1").arg(error));
    });
}

void ScriptControl::driveOnceShown(const control::ControllerScript& script) {
    QTimer::singleShot(0, this, [this, script] {
        QString error;
        if (!drive(script, &error)) m_window->m_files->fileError(tr("The controller script was not loaded."), error);
    });
}

void ScriptControl::showFrame(const Snapshot& s) {
    m_label->setVisible(!s.scriptFile.isEmpty());
    if (!s.scriptFile.isEmpty())
        m_label->setText(tr("The controller script %1 drives the motor (choose a controller above to stop it)")
                             .arg(QFileInfo(s.scriptFile).fileName()));
}

Simulation::ControllerMaker ScriptControl::makerFor(const control::ControllerScript& script, QString* error) const {
    if (!m_maker) {
        if (error) *error = tr("This window runs no controller scripts.");
        return {};
    }
    try {
        return m_maker(script);
    } catch (const control::ControllerScriptError& e) {
        if (error) *error = QString::fromStdString(e.message).trimmed();
    } catch (const std::runtime_error& e) {  // IoError: the interpreter's library could not be loaded
        if (error) *error = QString::fromUtf8(e.what());
    }
    return {};
}

void ScriptControl::loadFromFile() {
    const QString path = QFileDialog::getOpenFileName(m_window, tr("Load a controller script"), m_window->files()->startFolder(),
                                                      tr("Python controller scripts (*.py)"));
    if (path.isEmpty()) return;
    m_window->files()->setLastFolder(QFileInfo(path).absolutePath());
    QString error;
    try {
        if (drive(readControllerScript(path.toStdString()), &error)) return;
    } catch (const std::runtime_error& e) {  // InputError, or IoError when reading failed
        error = QString::fromUtf8(e.what());
    }
    m_window->files()->fileError(tr("The controller script was not loaded; the run in the window stays as it was."), error);
}

bool ScriptControl::drive(const control::ControllerScript& script, QString* error) {
    const Simulation::ControllerMaker maker = makerFor(script, error);
    if (!maker) return false;
    m_window->simulation()->post([w = m_window->worker(), script, maker] { w->useScript(script, maker); });
    m_window->statusBar()->showMessage(
        tr("The controller script %1 drives the motor; the run starts again from t = 0: press Play")
            .arg(QFileInfo(QString::fromStdString(script.file)).fileName()),
        15000);
    return true;
}

bool ScriptControl::agreeToRun(const Session& session, const QString& from, Simulation::ControllerMaker& maker,
                               QString* error) {
    maker = {};
    if (!session.script) return true;
    const control::ControllerScript& script = *session.script;
    QDialog ask(m_window);
    ask.setObjectName("script-consent");
    ask.setWindowTitle(tr("Run the session's controller script?"));
    auto* layout = new QVBoxLayout(&ask);
    auto* why = new QLabel(tr("%1 carries a controller script, %2: Python code that runs with your rights when the "
                              "session plays. Run it only if you trust where it came from.")
                               .arg(from, QString::fromStdString(script.file).toHtmlEscaped()));
    why->setWordWrap(true);
    layout->addWidget(why);
    auto* source = new QPlainTextEdit(QString::fromStdString(script.source));
    source->setObjectName("script-source");
    source->setReadOnly(true);
    source->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
    source->setMinimumSize(640, 360);
    layout->addWidget(source);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Cancel);
    QPushButton* run = buttons->addButton(tr("Run the Script"), QDialogButtonBox::AcceptRole);
    run->setObjectName("run-script");
    connect(buttons, &QDialogButtonBox::accepted, &ask, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, &ask, &QDialog::reject);
    layout->addWidget(buttons);
    if (ask.exec() != QDialog::Accepted) {
        if (error) error->clear();
        return false;
    }
    maker = makerFor(script, error);
    return static_cast<bool>(maker);
}

void ScriptControl::showFailure(const QString& file, double t, const QString& text) {
    const QString name = QFileInfo(file).fileName();
    const QString what = std::isnan(t) ? tr("The controller script %1 could not be loaded.").arg(name)
                                       : tr("The controller script %1 stopped the run at t = %2 s.")
                                             .arg(name, QLocale().toString(t, 'g', 6));
    m_window->statusBar()->showMessage(what + " " + text.section('\n', -1).trimmed());
    if (m_failure) m_failure->close();
    // Not modal: the window stays usable (Reset, another script, a session) while it is open.
    m_failure = new QMessageBox(QMessageBox::Critical, tr("gyrosphere"), what, QMessageBox::Close, m_window);
    m_failure->setObjectName("script-failure");
    m_failure->setAttribute(Qt::WA_DeleteOnClose);
    m_failure->setWindowModality(Qt::NonModal);
    m_failure->setInformativeText("<pre>" + text.toHtmlEscaped() + "</pre>" +
                                  tr("Press Reset to run it again from the start, or load another script."));
    connect(m_failure, &QObject::destroyed, this, [this, box = m_failure] {
        if (m_failure == box) m_failure = nullptr;
    });
    m_failure->show();
}

}  // namespace gyro::ui
