// The main window: 3D view, live plots, transport and speed, presets, controller, the
// parameter sliders, the integrator panel and the status line.
#pragma once

#include "core/physics/events.h"
#include "core/files/export.h"
#include "core/files/fileio.h"
#include "ui/widgets/elidedlabel.h"
#include "ui/plots/plotpanel.h"
#include "ui/scene/sceneview.h"
#include "ui/simulation/simulationworker.h"
#include "recordingcontrol.h"
#include "runfiles.h"

#include <QElapsedTimer>
#include <QMainWindow>

#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <string_view>

class QComboBox;
class QLabel;
class QPushButton;
class QDoubleSpinBox;
class QTimer;
class QAction;
class QCheckBox;
class QMenu;
class QUndoStack;
class QVBoxLayout;

namespace gyro::ui {

class StatusLine;
class GoalTool;
class BaselineComparison;
class ScriptControl;

class Instruments;
class IntegratorPanel;
class ManualDrive;
class EventListDialog;
class FrameGrabber;
class ParameterPanel;
class Presentation;
class SceneKey;
class TimelineBar;
struct VideoSettings;

struct WindowOptions {
    std::string presetName = "case2";
    Parameters parameters = Parameters::defaults();
    SimulationSettings settings;
    bool allow3D = true;  // false: always the fallback view (tests on the offscreen platform)
    bool useSettings = false;  // remember layout, folder and parameters in QSettings (the program; not tests)
    std::optional<Session> session;  // open this session at start (one with a script once the user agrees)
    std::optional<control::ControllerScript> script;  // drive the motor by this controller script at start
    ScriptController scriptController = nullptr;      // the program's interpreter of scripts; null: none
    std::size_t exportRows = 60000;  // samples kept for export (600 s at 0.01 s); older ones are replayed
    double runLength = 0;            // s: a parameter-set file's run length (a preset's is known); 0: none
    std::string runTitle;            // its title, for the end note
};

class MainWindow : public QMainWindow {
    Q_OBJECT

public:
    explicit MainWindow(const WindowOptions& options, QWidget* parent = nullptr);
    ~MainWindow() override;

    SimulationWorker* worker() const { return m_thread->worker(); }
    SimulationThread* simulation() const { return m_thread.get(); }
    PlotPanel* plots() const { return m_plots; }
    Instruments* instruments() const { return m_instruments; }
    SceneView* scene() const { return m_scene.get(); }
    ParameterPanel* parameterPanel() const { return m_parameters; }
    const Snapshot& lastSnapshot() const { return m_last; }
    // Per-frame cost of the GUI thread's own work (snapshot, plots, scene transforms), ms.
    const std::deque<double>& frameWorkMs() const { return m_frameWork; }
    long framesHandled() const { return m_framesHandled; }

    void play();
    void pause();
    void selectPreset(const QString& name);
    void setSpeedIndex(int index);

    // Files (runfiles.h). Each returns false with the reason in error and leaves the window's run
    // as it was; the menu actions ask for the path and show the reason.
    bool saveSession(const QString& path, QString* error) { return m_files->saveSession(path, error); }
    bool openSession(const QString& path, QString* error) { return m_files->openSession(path, error); }
    // CSV with the headless --csv columns and a sidecar PATH-without-.csv + ".session.json" (the
    // session, the columns' units, the exported range). The whole run, or the plotted window.
    bool exportData(const QString& csvPath, bool wholeRun, QString* error) {
        return m_files->exportData(csvPath, wholeRun, error);
    }
    bool saveParameterSet(const QString& path, QString* error) { return m_files->saveParameterSet(path, error); }
    bool loadParameterSet(const QString& path, QString* error) { return m_files->loadParameterSet(path, error); }
    bool saveWindowPicture(const QString& path, WriteError* error) { return m_files->saveWindowPicture(path, error); }
    RunFiles* files() const { return m_files; }
    ScriptControl* scripts() const { return m_scripts; }  // controller scripts (scriptcontrol.h)
    // The run so far as exported rows (the newest WindowOptions::exportRows), for export and tests.
    const std::deque<CsvRow>& exportRows() const { return m_exportRows; }

    // A video of the window in lockstep with simulated time (see framegrabber.h), from the
    // state shown now; false with the reason when the file cannot be opened.
    bool startRecording(const VideoSettings& settings, WriteError* error) { return m_recorder->start(settings, error); }
    void stopRecording() { m_recorder->stop(); }  // the video ends with the frames so far; recordingFinished follows
    FrameGrabber* recording() const { return m_recorder->grabber(); }
    // Every snapshot to the 3D view and every plot redrawn each frame (a recording's pictures).
    void setDrawEveryFrame(bool on) { m_drawEveryFrame = on; }
    Presentation* presentation() const { return m_presentation; }
    GoalTool* goalTool() const { return m_goal; }
    // Controller > Compare with the Paper's Controller (comparison.h).
    BaselineComparison* comparison() const { return m_comparison; }

    // Compare runs: the current run's curves and path stay as ghosts.
    void pinReference();
    void clearReference();
    QUndoStack* undoStack() const { return m_undo; }
    // The window's action of the table in actions.h named id (its objectName).
    QAction* action(std::string_view id) const;
    // The help page (F1): the keys of every action in the menus, from the table of actions.
    QString helpHtml() const;

    // The timeline (mainwindow_timeline.cpp): the kept history under the 3D view, scrubbed while
    // paused; Continue from here branches the run at a kept sample.
    TimelineBar* timeline() const { return m_timeline; }
    StatusLine* statusLine() const { return m_status; }
    // Moves the shown instant by `samples` kept samples (, and . one, Shift+, and Shift+. one second).
    void scrubBy(long samples);
    // Shows the kept sample nearest t (s), pausing the run; false with why in error outside the kept history.
    bool scrubTo(double t, QString* error);
    // Continues the run from its kept sample at t (s): the future after it becomes the pinned
    // reference. False, with why in error, where no sample at t is kept.
    bool branchAt(double t, QString* error);
    void continueFromHere();  // Ctrl+B: branchAt the scrubbed instant, or say why not
    // The run's events as the plots' markers and View > Events show them.
    const std::vector<RunEvent>& runEvents() const;
    EventListDialog* eventList();
    QLabel* cursorStatus() const { return m_statusCursor; }
    // The parameters the window last closed with (QSettings), if they still read as a valid
    // set; false with the reason in note when they do not (nothing saved: false, no note).
    static bool restoreLastUsed(WindowOptions& options, QString* note) { return RunFiles::restoreLastUsed(options, note); }
    // The user's own parameter sets (listed in the Presets menu) live here.
    static QString userSetFolder() { return RunFiles::userSetFolder(); }

signals:
    void frameShown(const gyro::ui::Snapshot& s);  // after the views were given s
    // A recording ended: written whole (ok), or not, with the reason (machine: a failure of the
    // machine, not of the path given).
    void recordingFinished(bool ok, const QString& message, bool machine);

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;
    void closeEvent(QCloseEvent* e) override;

private:
    void buildMenus();
    QWidget* buildControls();
    void frame();
    // shownTime: the live time this frame shows, the same on the status line, the timeline's
    // label and the time plots (frameTime).
    void updateStatus(const Snapshot& s, double shownTime);
    double frameTime(const Snapshot& s) const;
    void showHelp();
    bool atRunEnd() const { return !m_last.running && !m_last.endNote.isEmpty(); }
    void showSceneKey();  // the key under the 3D view for what it shows now
    void showReferencePath();  // the pinned reference's path in the 3D view, and the key
    void postEdit(const Parameters& p);
    static Parameters shownParameters(const Snapshot& s);
    friend class RunFiles;
    friend class ScriptControl;
    void postEditWithoutUndo(const Parameters& p);
    void rebuildPresetChoices();
    void startSet(const Preset& set);
    void buildTimeline(QVBoxLayout* under3D);
    void takeTimeline(const Snapshot& s);  // per frame, before the plots: a branch, new samples, events
    void showScrubbed();                   // the scrubbed sample on the view, the cursor and the status
    double plotsEnd(double liveTime) const;  // the time plots' right end: the cursor in sight
    bool holdEdit(const Parameters& p);    // while scrubbing: the edit waits for the branch or Play
    void kickNow();
    void stepForward();
    void togglePlayFromTimeline();
    void releaseHeld();                    // held edits and kick go to the simulation now

    std::unique_ptr<SimulationThread> m_thread;
    std::unique_ptr<SceneView> m_scene;
    PlotPanel* m_plots = nullptr;
    Instruments* m_instruments = nullptr;
    ParameterPanel* m_parameters = nullptr;
    SceneKey* m_sceneKey = nullptr;
    QTimer* m_frameTimer = nullptr;
    Snapshot m_last;
    int m_generation = -1;
    long m_framesHandled = 0;
    std::deque<double> m_frameWork;
    SceneOptions m_sceneOptions;
    ManualDrive* m_drive = nullptr;
    int m_origin = -1;  // Snapshot::origin of the run shown
    long m_editsPosted = 0;
    std::vector<Sample> m_sceneSamples;  // samples the 3D view has not seen yet
    int m_sceneGeneration = -1;  // parameter edits sent to the simulation

    QComboBox* m_preset = nullptr;
    QLabel* m_presetText = nullptr;
    QComboBox* m_speed = nullptr;
    QComboBox* m_controller = nullptr;
    QPushButton* m_playButton = nullptr;
    QPushButton* m_kickButton = nullptr;
    QLabel* m_banner = nullptr;
    StatusLine* m_status = nullptr;
    ScriptControl* m_scripts = nullptr;
    IntegratorPanel* m_integrator = nullptr;
    QUndoStack* m_undo = nullptr;
    Parameters m_editBase;        // the set the next edit starts from (for undo)
    bool m_haveEditBase = false;
    std::deque<CsvRow> m_exportRows;
    std::size_t m_exportCapacity = 60000;
    RunFiles* m_files = nullptr;
    QMenu* m_presetMenu = nullptr;
    bool m_useSettings = false;

    TimelineBar* m_timeline = nullptr;
    EventListDialog* m_eventList = nullptr;
    ElidedLabel* m_statusCursor = nullptr;
    std::vector<Event> m_simulationEvents;  // the simulation's log as published
    int m_branches = 0;                     // Snapshot::branches taken
    bool m_eventsChanged = true;
    long m_eventsFrame = 0;
    double m_eventsUntil = -1;  // s: the time the events were drawn up to
    Parameters m_heldEdit;                  // made while scrubbing
    bool m_haveHeldEdit = false, m_heldKick = false;
    RecordingControl* m_recorder = nullptr;
    bool m_drawEveryFrame = false;
    Presentation* m_presentation = nullptr;
    GoalTool* m_goal = nullptr;
    BaselineComparison* m_comparison = nullptr;
    std::map<std::string, QAction*> m_actions;  // the table's actions by id
    bool m_fitPending = false;  // fitOnScreen when first shown: a start without a remembered geometry
};

}  // namespace gyro::ui
