#include "runfiles.h"

#include "mainwindow.h"
#include "scriptcontrol.h"
#include "ui/plots/figures.h"
#include "ui/plots/instruments.h"
#include "ui/plots/plotexport.h"
#include "ui/plots/plotpanel.h"
#include "ui/widgets/parameterpanel.h"
#include "ui/widgets/settingsfile.h"
#include "ui/widgets/translation.h"

#include "core/files/presets.h"
#include "core/files/sessionfile.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QGuiApplication>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLocale>
#include <QMessageBox>
#include <QPixmap>
#include <QProgressDialog>
#include <QScreen>
#include <QSettings>
#include <QStandardPaths>
#include <QStatusBar>

#include <qcustomplot.h>

#include <atomic>
#include <sstream>
#include <thread>

namespace gyro::ui {

RunFiles::RunFiles(MainWindow* window, bool useSettings) : QObject(window), m_window(window) {
    m_lastFolder = QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation);
    if (useSettings) m_lastFolder = QSettings().value("files/lastFolder", m_lastFolder).toString();
}

std::map<std::string_view, std::function<void()>> RunFiles::actions() {
    const QString sessions = tr("gyrosphere sessions (*.json)"), sets = tr("gyrosphere parameter sets (*.json)");
    const QString png = tr("PNG pictures (*.png)"), notSaved = tr("The picture was not saved.");
    const auto exportRun = [this](bool whole) {
        askAndAct({true, whole ? tr("Export the whole run") : tr("Export the plotted window"), "gyrosphere-run.csv",
                   tr("CSV tables (*.csv)"), tr("The data was not exported; it is still here, so try another folder."),
                   whole ? tr("The whole run exported: %1, with its session beside it, in %2")
                         : tr("The plotted window exported: %1, with its session beside it, in %2")},
                  [=, this](const QString& path, QString* error) { return exportData(path, whole, error); });
    };
    return {
        {"open-session",
         [=, this] {
             askAndAct({false, tr("Open a session"), "", sessions, tr("The session was not opened."), ""},
                       [this](const QString& path, QString* error) { return openSession(path, error); });
         }},
        {"save-session",
         [=, this] {
             askAndAct({true, tr("Save the session"), "session.json", sessions, tr("The session was not saved."),
                        tr("Session saved: %1 in %2")},
                       [this](const QString& path, QString* error) { return saveSession(path, error); });
         }},
        {"export-whole-run", [=] { exportRun(true); }},
        {"export-plotted-window", [=] { exportRun(false); }},
        {"load-parameter-set",
         [=, this] {
             askAndAct({false, tr("Load a parameter set"), "", sets, tr("The parameter set was not loaded."),
                        tr("Parameter set loaded: %1 from %2")},
                       [this](const QString& path, QString* error) { return loadParameterSet(path, error); });
         }},
        {"save-parameter-set",
         [=, this] {
             QDir().mkpath(userSetFolder());
             const QString dialogFolder = m_lastFolder;
             m_lastFolder = userSetFolder();  // saved there, a set appears in the Presets menu
             const QString path = askAndAct({true, tr("Save the parameter set"), "my-set.json", sets,
                                             tr("The parameter set was not saved."), tr("Parameter set saved: %1 in %2")},
                                            [this](const QString& path, QString* error) { return saveParameterSet(path, error); });
             if (path.isEmpty()) m_lastFolder = dialogFolder;
         }},
        {"save-window-picture",
         [=, this] {
             askAndAct({true, tr("Save a picture of the window"), "gyrosphere.png", png, notSaved,
                        tr("Picture of the window saved: %1 in %2")},
                       [this](const QString& path, QString* error) {
                           WriteError written;
                           if (saveWindowPicture(path, &written)) return true;
                           *error = QString::fromStdString(written.message);
                           return false;
                       });
         }},
        {"save-3d-picture",
         [=, this] {
             const QString saved = tr("Picture of the 3D view saved: %1 in %2");
             askAndAct({true, tr("Save a picture of the 3D view"), "gyrosphere-3d.png", png, notSaved, ""},
                       [=, this](const QString& path, QString* error) {
                           if (!m_window->m_scene->rendersPixels()) {
                               if (!writeFileAtomically(path, pngBytes(m_window->m_scene->widget()->grab().toImage()), error))
                                   return false;
                               confirm(saved, path);
                               return true;
                           }
                           // The next frame the view renders, written when it comes.
                           m_window->m_scene->captureFrame([=, this](const QImage& image) {
                               QString failure;
                               if (writeFileAtomically(path, pngBytes(image), &failure)) confirm(saved, path);
                               else fileError(notSaved, failure);
                           });
                           return true;
                       });
         }},
    };
}

QString RunFiles::askAndAct(const FileAsk& ask, const std::function<bool(const QString&, QString*)>& act) {
    const QString path = askPath(ask.save, ask.title, ask.name, ask.filter);
    if (path.isEmpty()) return path;
    QString error;
    if (!act(path, &error)) fileError(ask.failure, error);
    else if (!ask.done.isEmpty()) confirm(ask.done, path);
    return path;
}

QString RunFiles::startFolder() const {
    for (const QString& folder : {m_lastFolder, QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation)})
        if (!folder.isEmpty() && QFileInfo(folder).isDir()) return folder;
    return QDir::homePath();
}

QString RunFiles::askPath(bool save, const QString& title, const QString& name, const QString& filter) {
    const QString folder = startFolder();
    const QString path = save ? QFileDialog::getSaveFileName(m_window, title, QDir(folder).filePath(name), filter)
                              : QFileDialog::getOpenFileName(m_window, title, folder, filter);
    if (!path.isEmpty()) m_lastFolder = QFileInfo(path).absolutePath();
    return path;
}

void RunFiles::fileError(const QString& what, const QString& error) {
    QMessageBox::warning(m_window, tr("gyrosphere"), QString("%1\n\n%2").arg(what, error));
}

void RunFiles::confirm(const QString& what, const QString& path) {
    const QFileInfo file(path);
    m_window->statusBar()->showMessage(what.arg(file.fileName(), QDir::toNativeSeparators(file.absolutePath())), 10000);
}

Session RunFiles::shownSession() const {
    Session session = m_window->worker()->sessionRecord();
    session.duration = std::min(session.duration, m_window->m_last.t);  // up to what the window shows
    return session;
}

bool RunFiles::saveSession(const QString& path, QString* error) {
    const Session session = shownSession();
    return writeFileAtomically(path, sessionToJson(session, GYROSPHERE_VERSION), error);
}

bool RunFiles::openSession(const QString& path, QString* error) {
    Session session;
    try {
        session = sessionFromJson(readFile(path));
    } catch (const std::runtime_error& e) {  // InputError, or IoError when reading failed
        if (error) *error = QString("%1: %2").arg(path, e.what());
        return false;  // the run in the window stays as it is
    }
    Simulation::ControllerMaker script;
    if (!m_window->m_scripts->agreeToRun(session, QFileInfo(path).fileName(), script, error)) {
        if (error && error->isEmpty()) *error = tr("Its controller script was not run, so it was not opened.");
        return false;  // the run in the window stays as it is
    }
    m_window->m_thread->post([w = m_window->worker(), session, script] { w->openSession(session, {}, script); });
    m_window->statusBar()->showMessage(tr("Opened %1: %2 changes, %3 s; press Play to run it")
                                 .arg(QFileInfo(path).fileName())
                                 .arg(session.timeline.size())
                                 .arg(session.duration),
                             10000);
    return true;
}

bool RunFiles::writeRows(const QString& csvPath, const std::deque<CsvRow>& rows, const Session& session,
                           bool wholeRun, QString* error) {
    std::ostringstream csv;
    csv << csvHeader() << '\n';
    for (const CsvRow& row : rows) writeCsvRow(csv, row);
    QJsonObject sidecar = QJsonDocument::fromJson(sessionToJson(session, GYROSPHERE_VERSION)).object();
    QJsonArray columns;
    for (const auto& c : csvColumns())
        columns.append(QJsonObject{{"name", c.name}, {"unit", c.unit}, {"description", c.description}});
    sidecar["columns"] = columns;
    sidecar["export"] = QJsonObject{{"csv", QFileInfo(csvPath).fileName()},
                                    {"range", wholeRun ? "whole run" : "plotted window"},
                                    {"from", rows.empty() ? 0.0 : rows.front()[0]},
                                    {"to", rows.empty() ? 0.0 : rows.back()[0]},
                                    {"rows", static_cast<double>(rows.size())}};
    QString sidecarPath = csvPath;
    if (sidecarPath.endsWith(".csv", Qt::CaseInsensitive)) sidecarPath.chop(4);
    sidecarPath += ".session.json";
    return writeFileAtomically(csvPath, QByteArray::fromStdString(csv.str()), error) &&
           writeFileAtomically(sidecarPath, QJsonDocument(sidecar).toJson(QJsonDocument::Indented), error);
}

bool RunFiles::exportData(const QString& csvPath, bool wholeRun, QString* error) {
    const Session session = shownSession();
    if (!wholeRun) {
        const double from = m_window->m_last.t - m_window->m_plots->windowSeconds();
        std::deque<CsvRow> rows;
        for (const CsvRow& row : m_window->m_exportRows)
            if (row[0] >= from - 1e-12) rows.push_back(row);
        return writeRows(csvPath, rows, session, false, error);
    }
    if (!m_window->m_exportRows.empty() && m_window->m_exportRows.front()[0] == 0.0) return writeRows(csvPath, m_window->m_exportRows, session, true, error);
    // Older samples have left memory: the session replays the run exactly, off the GUI thread.
    std::deque<CsvRow> rows;
    std::atomic<double> reached{0};
    std::atomic<bool> done{false};
    std::string failure;
    QString noScript;
    const Simulation::ControllerMaker script = session.script ? m_window->m_scripts->makerFor(*session.script, &noScript) : nullptr;
    if (session.script && !script) {
        if (error) *error = noScript;
        return false;
    }
    std::thread replay([&] {
        try {
            replaySession(session, [&](const Sample& s) {
                rows.push_back(csvRow(s));
                reached = s.t;
            }, script);
        } catch (const InputError& e) {
            failure = e.what();
        } catch (const control::ControllerScriptError& e) {
            failure = e.message;
        }
        done = true;
    });
    QProgressDialog progress(tr("Replaying the run to export all of it..."), QString(), 0, 1000, m_window);
    progress.setWindowModality(Qt::WindowModal);
    progress.setMinimumDuration(300);
    while (!done) {
        progress.setValue(static_cast<int>(1000 * reached / std::max(session.duration, 1e-9)));
        QCoreApplication::processEvents(QEventLoop::AllEvents, 30);
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    replay.join();
    if (!failure.empty()) {
        if (error) *error = QString::fromStdString(failure);
        return false;
    }
    return writeRows(csvPath, rows, session, true, error);
}

bool RunFiles::saveParameterSet(const QString& path, QString* error) {
    Preset meta;
    meta.name = QFileInfo(path).completeBaseName().toStdString();
    meta.title = meta.name;
    const Preset* from = presetNamed(m_window->m_last.presetName);
    meta.lookFor = from ? tr("From %1, changed in gyrosphere.").arg(presetTitle(*from)).toStdString() : "";
    meta.duration = from ? from->duration : 10.0;
    const Parameters p = m_window->m_parameters->shown();
    if (!writeFileAtomically(path, parameterSetToJson(meta, p), error)) return false;
    if (QFileInfo(path).absolutePath() == QFileInfo(userSetFolder()).absoluteFilePath()) m_window->rebuildPresetChoices();
    return true;
}

bool RunFiles::loadParameterSet(const QString& path, QString* error) {
    try {
        Preset set = parameterSetFromJson(readFile(path));
        if (findPreset(set.name) != nullptr) set.name = "file:" + set.name;
        m_userSets.push_back(set);
        m_window->startSet(m_userSets.back());
    } catch (const std::runtime_error& e) {  // InputError, or IoError when reading failed
        if (error) *error = QString("%1: %2").arg(path, e.what());
        return false;
    }
    return true;
}

bool RunFiles::saveWindowPicture(const QString& path, WriteError* error) {
    // A GL window container is empty in QWidget::grab: where a display exists, read the screen.
    QPixmap shot;
    if (QGuiApplication::platformName() != "offscreen" && m_window->screen() != nullptr) {
        const QRect frame = m_window->frameGeometry();
        shot = m_window->screen()->grabWindow(0, frame.x(), frame.y(), frame.width(), frame.height());
    } else {
        shot = m_window->grab();
    }
    return writeFileAtomically(path, pngBytes(shot.toImage()), error);
}

bool RunFiles::restoreLastUsed(WindowOptions& options, QString* note) {
    if (const QString problem = settingsProblem(); !problem.isEmpty()) {
        if (note) *note = tr("The last-used parameters were not restored: %1").arg(problem);
        return false;
    }
    const QString saved = QSettings().value("last/parameters").toString();
    if (saved.isEmpty()) return false;
    try {
        const Preset last = parameterSetFromJson(saved.toUtf8());
        options.parameters = presetParameters(last);
        options.presetName = last.name;
        return true;
    } catch (const InputError& e) {
        if (note) *note = tr("The last-used parameters were not restored: %1").arg(e.what());
        return false;
    }
}

void RunFiles::exportPlotFile(QCustomPlot* plot, PlotExportKind kind) {
    const QString name = plot->objectName().isEmpty() ? QString("plot") : plot->objectName();
    QString error;
    if (kind == PlotExportKind::Csv) {
        const QString path = askPath(true, tr("Export the plot's data as CSV"), name + ".csv", tr("CSV files (*.csv)"));
        if (path.isEmpty()) return;
        if (writeFileAtomically(path, plotDataCsv(plot), &error)) confirm(tr("The plot's data exported: %1 in %2"), path);
        else fileError(tr("The plot's data was not exported."), error);
        return;
    }
    QSize size(std::max(400, plot->width()), std::max(300, plot->height()));
    if (!askPictureSize(m_window, size)) return;
    const bool svg = kind == PlotExportKind::Svg;
    const QString path = askPath(true, svg ? tr("Save the plot as SVG") : tr("Save the plot as PNG"),
                                 name + (svg ? ".svg" : ".png"), svg ? tr("SVG pictures (*.svg)") : tr("PNG pictures (*.png)"));
    if (path.isEmpty()) return;
    if (savePlot(plot, path, size.width(), size.height(), svg, &error)) confirm(tr("The plot saved: %1 in %2"), path);
    else fileError(tr("The plot was not saved."), error);
}

const Preset* RunFiles::presetNamed(const std::string& name) const {
    if (const Preset* p = findPreset(name)) return p;
    for (const auto& p : m_userSets)
        if (p.name == name) return &p;
    return nullptr;
}

QString RunFiles::userSetFolder() {
    return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + "/parameter-sets";
}

QStringList RunFiles::readUserSets() {
    m_userSets.clear();
    QStringList skipped;
    const QDir dir(userSetFolder());
    for (const QString& file : dir.entryList({"*.json"}, QDir::Files, QDir::Name)) {
        try {
            Preset set = parameterSetFromJson(readFile(dir.filePath(file)));
            if (findPreset(set.name) != nullptr) set.name = "user:" + set.name;  // never shadow a shipped preset
            m_userSets.push_back(std::move(set));
        } catch (const std::runtime_error& e) {  // InputError or IoError
            skipped << QString("%1 (%2)").arg(file, e.what());
        }
    }
    return skipped;
}

// The window's geometry and panels (with the language they were laid out in), the user's plots,
// the last folder and the parameters shown, for the next start.
void RunFiles::saveWindowSettings() {
    if (!m_window->m_useSettings) return;
    QSettings settings;
    settings.setValue("window/geometry", m_window->saveGeometry());
    settings.setValue("window/state", m_window->saveState());
    settings.setValue("window/stateLanguage", QLocale().name());
    settings.setValue("window/userPlots", m_window->m_instruments->userPlotChoices());
    settings.setValue("files/lastFolder", m_lastFolder);
    Preset meta{m_window->m_last.presetName, m_window->m_last.presetName, "", 10.0, {}};
    if (const Preset* p = presetNamed(m_window->m_last.presetName)) meta = *p;
    meta.assignments.clear();
    settings.setValue("last/parameters", QString::fromUtf8(parameterSetToJson(meta, m_window->shownParameters(m_window->m_last))));
}

}  // namespace gyro::ui
