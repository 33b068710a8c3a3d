// The window's files: sessions, the run's data (CSV with a JSON sidecar), parameter sets (the
// user's own are listed among the presets), pictures of the window and the 3D view, and a plot's
// data or picture. Each menu action asks for a path, acts on it and says in the status line which
// file it wrote or read, or, when that fails, says why; the run in the window stays as it was.
#pragma once

#include "core/files/export.h"
#include "core/files/fileio.h"
#include "core/files/presets.h"
#include "core/physics/session.h"
#include "ui/plots/plotexport.h"

#include <QObject>
#include <QString>
#include <QStringList>

#include <deque>
#include <functional>
#include <map>
#include <string_view>
#include <vector>

class QCustomPlot;

namespace gyro::ui {

class MainWindow;
struct WindowOptions;

class RunFiles final : public QObject {
    Q_OBJECT

public:
    RunFiles(MainWindow* window, bool useSettings);  // useSettings: the last folder from QSettings

    // The File menu's actions by their id in the table of actions (actions.h).
    std::map<std::string_view, std::function<void()>> actions();

    // Each returns false with the reason in error and leaves the window's run as it was.
    bool saveSession(const QString& path, QString* error);
    bool openSession(const QString& path, QString* error);
    bool exportData(const QString& csvPath, bool wholeRun, QString* error);
    bool saveParameterSet(const QString& path, QString* error);
    bool loadParameterSet(const QString& path, QString* error);
    bool saveWindowPicture(const QString& path, WriteError* error);
    void exportPlotFile(QCustomPlot* plot, PlotExportKind kind);  // asks for the size and the path

    struct FileAsk {
        bool save;
        QString title, name, filter;  // the dialog's title, the suggested file name, the file types
        QString failure;              // said above the reason when act fails
        QString done;                 // said in the status line when act succeeds (see confirm); "": act says it
    };
    // Asks for a path, acts on it, and shows what it did or why it failed; the path ("" when none was chosen).
    QString askAndAct(const FileAsk& ask, const std::function<bool(const QString&, QString*)>& act);
    void fileError(const QString& what, const QString& error);
    // In the status line: what, with %1 the file's name and %2 its folder ("Session saved: a.json in /tmp").
    void confirm(const QString& what, const QString& path);

    void saveWindowSettings();  // in QSettings, when the window uses them

    // A shipped preset or one of the user's sets by name; nullptr when there is none.
    const Preset* presetNamed(const std::string& name) const;
    const std::vector<Preset>& userSets() const { return m_userSets; }
    QStringList readUserSets();  // from userSetFolder(); the files skipped, with why
    // Where a file dialog starts: the folder last used while it is still there, else the
    // documents folder if there is one, else home (a clean home has no ~/Documents: Export had
    // started in the working folder, and Record Video had suggested a file there it could not write).
    QString startFolder() const;
    void setLastFolder(const QString& folder) { m_lastFolder = folder; }

    static QString userSetFolder();
    static bool restoreLastUsed(WindowOptions& options, QString* note);

private:
    QString askPath(bool save, const QString& title, const QString& name, const QString& filter);
    Session shownSession() const;  // the run's session up to the simulated time shown
    bool writeRows(const QString& csvPath, const std::deque<CsvRow>& rows, const Session& session, bool wholeRun,
                   QString* error);

    MainWindow* m_window;
    QString m_lastFolder;
    std::vector<Preset> m_userSets;
};

}  // namespace gyro::ui
