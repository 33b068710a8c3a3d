#include "mainwindow.h"

#include "actions.h"
#include "comparison.h"
#include "editcommand.h"
#include "goaltool.h"
#include "helppage.h"
#include "integratorpanel.h"
#include "manualdrive.h"
#include "presentation.h"
#include "recordingcontrol.h"
#include "runfiles.h"
#include "scriptcontrol.h"
#include "statusline.h"
#include "ui/plots/instruments.h"
#include "ui/recording/recorddialog.h"
#include "ui/timeline/eventlist.h"
#include "ui/timeline/timeline.h"
#include "ui/widgets/aboutdialog.h"
#include "ui/widgets/parameterpanel.h"
#include "ui/widgets/scenekey.h"
#include "ui/widgets/screenfit.h"
#include "ui/widgets/translation.h"
#include "ui/widgets/settingsfile.h"
#include "ui/widgets/wheelguard.h"
#include "ui/widgets/widesttextbutton.h"

#include "core/control/controllers.h"
#include "core/files/sessionfile.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QComboBox>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QScreen>
#include <QSettings>
#include <QUndoStack>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QKeyEvent>
#include <QFileInfo>
#include <QLabel>
#include <QLocale>
#include <QMenuBar>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QSplitter>
#include <QStatusBar>
#include <QTimer>
#include <QWindow>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <functional>

namespace gyro::ui {

namespace {

struct SpeedChoice {
    const char* label;
    double factor;  // 0: as fast as possible
};
const SpeedChoice kSpeeds[] = {{"1/16x", 1.0 / 16}, {"1/8x", 0.125}, {"1/4x", 0.25}, {"1/2x", 0.5},
                               {"1x", 1},           {"2x", 2},       {"4x", 4},      {"8x", 8},
                               {"16x", 16},         {QT_TRANSLATE_NOOP("gyro::ui::MainWindow", "as fast as possible"), 0}};
constexpr int kDefaultSpeed = 4;
// A number as the user's locale writes it (a decimal comma in German); files keep the C locale.
QString number(double v, char format, int precision) { return QLocale().toString(v, format, precision); }

}  // namespace

MainWindow::MainWindow(const WindowOptions& options, QWidget* parent) : QMainWindow(parent) {
    setWindowTitle(tr("gyrosphere: a gyro-driven spherical robot"));
    qRegisterMetaType<gyro::Parameters>();
    qRegisterMetaType<gyro::IntegratorSettings>();
    m_useSettings = options.useSettings && settingsProblem().isEmpty();
    m_exportCapacity = std::max<std::size_t>(1, options.exportRows);
    m_undo = new QUndoStack(this);
    m_files = new RunFiles(this, m_useSettings);
    m_recorder = new RecordingControl(this, m_files);
    connect(m_recorder, &RecordingControl::finished, this, &MainWindow::recordingFinished);
    m_drive = new ManualDrive(this, [this] { return m_scene->cameraAzimuthDegrees(); }, [this](double wx, double wy) {
        m_thread->post([w = worker(), wx, wy] { w->setManualDrive(wx, wy); });
    });
    m_thread = std::make_unique<SimulationThread>(options.parameters, options.presetName, options.settings);
    m_scripts = new ScriptControl(this, options.scriptController);
    if (options.session && options.session->script) {
        m_scripts->openSessionOnceAgreed(*options.session);
    } else if (options.session) {
        const Session session = *options.session;
        m_thread->post([w = worker(), session] { w->openSession(session); });
    } else if (options.runLength > 0) {
        const double length = options.runLength;
        const QString title = QString::fromStdString(options.runTitle);
        m_thread->post([w = worker(), length, title] { w->setRunLength(length, title); });
    }
    connect(worker(), &SimulationWorker::parameterRejected, this,
            [this](const QString& why) { statusBar()->showMessage(why, 8000); });
    if (options.script) m_scripts->driveOnceShown(*options.script);

    QString reason;
    if (!options.allow3D) reason = tr("The 3D view is switched off for this run.");
    m_scene = options.allow3D ? makeSceneView() : std::make_unique<FallbackSceneView>(reason);
    m_plots = new PlotPanel;
    m_goal = new GoalTool(m_scene.get(), m_plots,
                          // An edit builds on the last one sent, which the panel may not show yet.
                          {.shown = [this] { return m_haveEditBase ? m_editBase : m_parameters->shown(); },
                           .edit = [this](const Parameters& p) { postEdit(p); },
                           .say = [this](const QString& text) { statusBar()->showMessage(text, 8000); },
                           .presetStart = [this] {
                               const Preset* preset = m_files->presetNamed(m_last.presetName);
                               return preset ? presetParameters(*preset) : Parameters::defaults();
                           }},
                          this);
    m_comparison = new BaselineComparison(
        m_plots, {.pinned = [this] { showReferencePath(); }, .say = [this](const QString& text) { statusBar()->showMessage(text, 10000); }}, this);

    m_banner = new QLabel;
    m_banner->setObjectName("banner");
    m_banner->setWordWrap(true);
    m_banner->setStyleSheet("QLabel { background: #b00020; color: white; padding: 6px; font-weight: bold; }");
    m_banner->hide();

    auto* left = new QWidget;
    auto* leftLayout = new QVBoxLayout(left);
    leftLayout->setContentsMargins(0, 0, 0, 0);
    leftLayout->addWidget(m_banner);
    leftLayout->addWidget(m_scene->widget(), 1);
    buildTimeline(leftLayout);
    m_sceneKey = new SceneKey;
    m_sceneKey->setVisible(m_scene->rendersPixels());
    leftLayout->addWidget(m_sceneKey);
    auto* split = new QSplitter(Qt::Horizontal);
    split->addWidget(left);
    split->addWidget(m_plots);
    split->setStretchFactor(0, 5);
    split->setStretchFactor(1, 6);
    setCentralWidget(split);

    auto* dock = new QDockWidget(tr("Controls"), this);
    dock->setObjectName("controls");
    dock->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable);
    auto* scroll = new QScrollArea;
    scroll->setWidgetResizable(true);
    scroll->setWidget(buildControls());
    wheelOnlyWithFocus(scroll->widget());
    // Wide enough for the panel in the window's language (German words are longer) with no
    // horizontal scroll bar; 330 px at least: with the 3D view and one plot column, 1024 px fit.
    scroll->setMinimumWidth(std::max(330, scroll->widget()->minimumSizeHint().width() +
                                              scroll->verticalScrollBar()->sizeHint().width() + 2 * scroll->frameWidth()));
    dock->setWidget(scroll);
    addDockWidget(Qt::LeftDockWidgetArea, dock);

    m_instruments = new Instruments(this);
    connect(m_instruments, &Instruments::exportRequested, m_files, &RunFiles::exportPlotFile);
    m_status = new StatusLine(statusBar());
    m_presentation = new Presentation(this, dock, m_plots, {statusBar(), m_sceneKey, m_timeline}, m_status->detailLines());
    connect(m_presentation, &Presentation::lineScaleChanged, this, [this](double scale) { m_scene->setLineScale(scale); });
    buildMenus();

    qApp->installEventFilter(this);
    m_frameTimer = new QTimer(this);
    m_frameTimer->setTimerType(Qt::PreciseTimer);
    m_frameTimer->setInterval(16);
    connect(m_frameTimer, &QTimer::timeout, this, &MainWindow::frame);
    m_frameTimer->start();
    // 1600x980 where the screen has room; on a small screen (a 1024x768 projector) the whole of it.
    QSize size(1600, 980);
    if (const QScreen* screen = QGuiApplication::primaryScreen()) size = size.boundedTo(screen->availableGeometry().size());
    resize(size);
    connect(m_plots, &PlotPanel::exportRequested, m_files, &RunFiles::exportPlotFile);
    if (m_useSettings) {
        QSettings settings;
        m_instruments->restoreUserPlots(settings.value("window/userPlots").toStringList());
        m_fitPending = !restoreGeometry(settings.value("window/geometry").toByteArray());
        // The panels' widths fit the language they were laid out in: another language lays them out anew.
        if (settings.value("window/stateLanguage").toString() == QLocale().name())
            restoreState(settings.value("window/state").toByteArray());
    }
}

MainWindow::~MainWindow() {
    qApp->removeEventFilter(this);
    m_frameTimer->stop();
    m_recorder->cancel();  // an unfinished video is removed
    m_thread.reset();  // stops the simulation thread before the views go
}

void MainWindow::closeEvent(QCloseEvent* e) {
    m_files->saveWindowSettings();
    m_frameTimer->stop();
    m_thread.reset();
    e->accept();
}

QAction* MainWindow::action(std::string_view id) const { return m_actions.at(std::string(id)); }

void MainWindow::buildMenus() {
    std::map<std::string_view, std::function<void()>> run = m_files->actions();
    const auto camera = [this](CameraPreset preset) { return [this, preset] { m_scene->applyCameraPreset(preset); }; };
    run.insert({
        {"quit", [this] { close(); }},
        {"play-pause", [this] { togglePlayFromTimeline(); }},
        {"continue-past-end", [this] { play(); }},
        {"step", [this] { stepForward(); }},
        {"reset", [this] { m_comparison->cancel(); m_thread->post([w = worker()] { w->reset(); }); }},
        {"kick", [this] { kickNow(); }},
        {"back-one-sample", [this] { scrubBy(-1); }},
        {"back-one-second", [this] { scrubBy(-std::max(1L, std::lround(1.0 / m_last.sampleInterval))); }},
        {"forward-one-second", [this] { scrubBy(std::max(1L, std::lround(1.0 / m_last.sampleInterval))); }},
        {"continue-from-here", [this] { continueFromHere(); }},
        {"live-end", [this] { m_timeline->goLive(); }},
        {"reset-view", camera(CameraPreset::Follow)},
        {"new-user-plot", [this] { m_instruments->addUserPlot(); }},
        {"camera-follow", camera(CameraPreset::Follow)},
        {"camera-top", camera(CameraPreset::Top)},
        {"camera-side", camera(CameraPreset::Side)},
        {"camera-close-up", camera(CameraPreset::CloseUp)},
        {"clear-trail", [this] { m_scene->clearTrail(); }},
        {"pin-reference", [this] { pinReference(); }},
        {"clear-reference", [this] { clearReference(); }},
        {"clear-goal", [this] { m_goal->clearGoal(); }},
        {"compare-baseline", [this] { m_comparison->start(worker()->sessionRecord(), m_last.runLength, m_last.t); }},
        {"events", [this] { eventList()->show(); eventList()->raise(); }},
        {"help", [this] { showHelp(); }},
        {"about", [this] { showAboutDialog(this); }},
        {"load-script", [this] { m_scripts->loadFromFile(); }},
    });
    const std::map<std::string_view, bool SceneOptions::*> sceneToggles = {
        {"follow", &SceneOptions::follow},
        {"show-shell-rate", &SceneOptions::showShellRate},
        {"show-momentum", &SceneOptions::showMomentum}};

    std::map<ActionMenu, QMenu*> menus;
    menus[ActionMenu::File] = menuBar()->addMenu(tr("&File"));
    menus[ActionMenu::Edit] = menuBar()->addMenu(tr("&Edit"));
    m_presetMenu = menuBar()->addMenu(tr("&Presets"));
    rebuildPresetChoices();
    menus[ActionMenu::Simulation] = menuBar()->addMenu(tr("&Simulation"));
    menus[ActionMenu::Controller] = menuBar()->addMenu(tr("&Controller"));
    menus[ActionMenu::View] = menuBar()->addMenu(tr("&View"));
    menus[ActionMenu::Help] = menuBar()->addMenu(tr("&Help"));
    for (const ActionSpec& spec : windowActions()) {
        if (spec.menu == ActionMenu::Gesture) continue;
        if (spec.menu == ActionMenu::Camera && !menus.count(ActionMenu::Camera))
            menus[ActionMenu::Camera] = menus[ActionMenu::View]->addMenu(tr("Camera"));
        QMenu* menu = menus.at(spec.menu);
        if (spec.separatorBefore) menu->addSeparator();
        const std::string_view id = spec.id;
        QAction* a = id == "undo"   ? m_undo->createUndoAction(this, actionText(spec))
                     : id == "redo" ? m_undo->createRedoAction(this, actionText(spec))
                                    : new QAction(this);
        applyActionSpec(spec, a, id == "undo" || id == "redo");
        if (const auto it = run.find(id); it != run.end()) connect(a, &QAction::triggered, this, it->second);
        if (const auto it = sceneToggles.find(id); it != sceneToggles.end()) {
            a->setChecked(m_sceneOptions.*(it->second));
            connect(a, &QAction::toggled, this, [this, member = it->second](bool on) {
                m_sceneOptions.*member = on;
                m_scene->setOptions(m_sceneOptions);
                showSceneKey();
            });
        }
        menu->addAction(a);
        m_actions[spec.id] = a;
        if (id == "save-3d-picture")
            m_recorder->setAction(menu->addAction(recordActionText(), m_recorder, &RecordingControl::toggle));
        if (id == "reset-view") menu->addAction(m_instruments->energyAction());
    }
    m_presentation->addActions(menus[ActionMenu::View]);
}

QWidget* MainWindow::buildControls() {
    auto* panel = new QWidget;
    auto* layout = new QVBoxLayout(panel);

    auto* transport = new QGroupBox(tr("Run"));
    auto* t = new QFormLayout(transport);
    auto* buttons = new QHBoxLayout;
    // Each button triggers its action of the Simulation menu.
    const auto button = [buttons](const QString& text, const char* name, const char* actionId) {
        auto* b = new QPushButton(text);
        b->setObjectName(name);
        b->setToolTip(buttonToolTip(windowAction(actionId)));
        buttons->addWidget(b);
        return b;
    };
    m_playButton = new WidestTextButton(tr("Play"), {tr("Pause"), tr("Continue")});
    m_playButton->setObjectName("play");
    m_playButton->setToolTip(buttonToolTip(windowAction("play-pause")));
    buttons->addWidget(m_playButton);
    QPushButton* step = button(tr("Step"), "step", "step");
    step->setAutoRepeat(true);
    QPushButton* reset = button(tr("Reset"), "reset", "reset");
    t->addRow(buttons);
    // Paused at the run's end, the Play button reads and does Continue Past the End.
    connect(m_playButton, &QPushButton::clicked, this,
            [this] { action(atRunEnd() ? "continue-past-end" : "play-pause")->trigger(); });
    connect(step, &QPushButton::clicked, this, [this] { action("step")->trigger(); });
    connect(reset, &QPushButton::clicked, this, [this] { action("reset")->trigger(); });
    m_speed = new QComboBox;
    m_speed->setObjectName("speed");
    for (const auto& s : kSpeeds) m_speed->addItem(tr(s.label));
    m_speed->setCurrentIndex(kDefaultSpeed);
    connect(m_speed, &QComboBox::currentIndexChanged, this, &MainWindow::setSpeedIndex);
    t->addRow(tr("Speed"), m_speed);
    layout->addWidget(transport);

    auto* presetBox = new QGroupBox(tr("Preset"));
    auto* p = new QVBoxLayout(presetBox);
    m_preset = new QComboBox;
    m_preset->setObjectName("preset");
    m_presetText = new QLabel;
    m_presetText->setWordWrap(true);
    p->addWidget(m_preset);
    p->addWidget(m_presetText);
    connect(m_preset, &QComboBox::activated, this, [this](int i) { selectPreset(m_preset->itemData(i).toString()); });
    layout->addWidget(presetBox);

    auto* control = new QGroupBox(tr("Drive"));
    auto* c = new QFormLayout(control);
    m_controller = new QComboBox;
    m_controller->setObjectName("controller");
    for (const auto& row : control::controllers())
        m_controller->addItem(QCoreApplication::translate("Controllers", row.label));
    m_controller->addItem(tr("manual drive (arrow keys / WASD)"));  // after the controllers
    connect(m_controller, &QComboBox::activated, this, [this](int i) {
        // A built-in controller in place of the script: the run starts again without it.
        if (!m_last.scriptFile.isEmpty()) m_thread->post([w = worker()] { w->useScript(std::nullopt, {}); });
        Parameters q = m_parameters->shown();
        const int manualDrive = static_cast<int>(control::controllers().size());
        q.controller = i == manualDrive ? ControllerKind::Feedback : static_cast<ControllerKind>(i);
        if (i == manualDrive) {  // manual drive: feedback on a held set-point that the keys move
            q.w_d = Vec3::Zero();
            q.t_d = 1e6;
            // Away from the spin boxes, where the arrow keys edit values, so that they steer.
            m_plots->setFocus(Qt::OtherFocusReason);
            statusBar()->showMessage(tr("Manual drive: hold the arrow keys or W A S D to roll the sphere"), 8000);
        }
        postEdit(q);
    });
    c->addRow(tr("Controller"), m_controller);
    c->addRow(m_scripts->label());
    m_kickButton = new QPushButton(tr("Kick: apply the impulse now (K)"));
    m_kickButton->setObjectName("kick");
    connect(m_kickButton, &QPushButton::clicked, this, [this] { action("kick")->trigger(); });
    c->addRow(m_kickButton);
    auto* driveHint = new QLabel(tr("Manual drive: hold the arrow keys or W A S D to roll the sphere "
                                    "(desired shell rate %1 rad/s)").arg(QLocale().toString(ManualDrive::kRate)));
    driveHint->setWordWrap(true);
    c->addRow(driveHint);
    layout->addWidget(control);
    layout->addWidget(m_goal->panel());

    m_parameters = new ParameterPanel;
    connect(m_parameters, &ParameterPanel::parametersEdited, this, &MainWindow::postEdit);
    layout->addWidget(m_parameters);
    m_integrator = new IntegratorPanel([this] { return m_last.integrator; }, [this](const IntegratorSettings& s) {
        m_thread->post([w = worker(), s] { w->setIntegrator(s); });
    });
    connect(m_integrator, &IntegratorPanel::refused, this, [this](const QString& why) { statusBar()->showMessage(why, 15000); });
    layout->addWidget(m_integrator);
    layout->addStretch();
    return panel;
}

void MainWindow::postEdit(const Parameters& p) {
    const Parameters before = m_haveEditBase ? m_editBase : shownParameters(m_last);
    postEditWithoutUndo(p);
    m_undo->push(new EditCommand([this](const Parameters& q) { postEditWithoutUndo(q); }, before, p));
}

void MainWindow::postEditWithoutUndo(const Parameters& p) {
    m_status->clearRunNote();  // the change it spoke of is made
    if (holdEdit(p)) return;
    ++m_editsPosted;
    m_editBase = p;
    m_haveEditBase = true;
    m_thread->post([w = worker(), p] { w->applyEdit(p); });
}

void MainWindow::play() {
    m_status->clearRunNote();  // the run moves on from where the note said
    m_timeline->goLive();  // from a scrubbed instant, Play goes on from the live end
    m_thread->post([w = worker()] { w->play(); });
}
void MainWindow::pause() { m_thread->post([w = worker()] { w->pause(); }); }

void MainWindow::selectPreset(const QString& name) {
    if (const Preset* p = m_files->presetNamed(name.toStdString())) startSet(*p);
}

void MainWindow::startSet(const Preset& set) {
    clearReference();  // a pinned run of another set would widen the new one's axes, unnamed
    if (findPreset(set.name) != nullptr) {
        const QString name = QString::fromStdString(set.name);
        m_thread->post([w = worker(), name] { w->setPreset(name); });
        return;
    }
    // A user's own set: a fresh run of it with the integrator in use.
    SimulationSettings settings;
    settings.integrator = m_last.integrator;
    settings.sampleInterval = m_last.sampleInterval;
    const Session session{set.name, presetParameters(set), settings, set.duration, {}, {}};
    const QString title = QString::fromStdString(set.title);
    m_thread->post([w = worker(), session, title] { w->openSession(session, title); });
}

void MainWindow::rebuildPresetChoices() {
    const QStringList skipped = m_files->readUserSets();
    if (!skipped.isEmpty()) statusBar()->showMessage(tr("Parameter sets skipped: %1").arg(skipped.join("; ")), 15000);
    const QString current = m_preset->currentData().toString();
    m_preset->clear();
    m_presetMenu->clear();
    const auto add = [this](const Preset& p) {
        const QString name = QString::fromStdString(p.name), title = presetTitle(p);
        m_preset->addItem(title, name);
        m_presetMenu->addAction(title, this, [this, name] { selectPreset(name); });
    };
    for (const auto& p : presets()) add(p);
    if (!m_files->userSets().empty()) m_presetMenu->addSection(tr("Your parameter sets"));
    for (const auto& p : m_files->userSets()) add(p);
    const int index = m_preset->findData(current);
    if (index >= 0) m_preset->setCurrentIndex(index);
}

void MainWindow::setSpeedIndex(int index) {
    if (index < 0 || index >= static_cast<int>(std::size(kSpeeds))) return;
    if (m_speed->currentIndex() != index) m_speed->setCurrentIndex(index);
    const double factor = kSpeeds[index].factor;
    m_thread->post([w = worker(), factor] { w->setSpeed(factor); });
}

Parameters MainWindow::shownParameters(const Snapshot& s) {
    // The live rows as the simulation has them (an opened session changes them as it runs), the
    // at-reset rows as they will apply at the next reset.
    Parameters shown = s.resetParameters;
    for (const auto& spec : parameterTable())
        if (spec.applies == Applies::Live) copyParameter(shown, s.parameters, spec);
    return shown;
}

void MainWindow::frame() {
    if (!m_thread) return;
    QElapsedTimer work;
    work.start();
    Snapshot s;
    if (!worker()->takeSnapshot(s)) return;
    if (s.generation != m_generation) {
        m_generation = s.generation;
        m_plots->clear();
        m_instruments->clear();
        m_exportRows.clear();
        m_timeline->clear();
        m_simulationEvents.clear();
        m_branches = s.branches;
        m_eventsChanged = true;
        if (s.origin != m_origin) m_undo->clear();  // a reset keeps the undo history; another run does not
        m_comparison->cancel();  // a comparison still computing was of the run before
        m_origin = s.origin;
        m_haveEditBase = false;
        m_status->clearRunNote();  // a reset, another preset, set or session: a note of the run before
        m_banner->hide();
        m_integrator->showInUse(s.integrator);  // an opened session brings its own
        const Preset* preset = m_files->presetNamed(s.presetName);
        if (preset) {
            m_preset->setCurrentIndex(m_preset->findData(QString::fromStdString(preset->name)));
            m_presetText->setText(presetLookFor(*preset));
            m_parameters->setDefaults(presetParameters(*preset));
        }
    }
    takeTimeline(s);
    m_plots->append(s.newSamples, s.parameters);
    m_instruments->append(s.newSamples, s.parameters);
    for (const Sample& sample : s.newSamples) m_exportRows.push_back(csvRow(sample));
    while (m_exportRows.size() > m_exportCapacity) m_exportRows.pop_front();
    // The 3D view at 30 Hz: on software GL every scene change costs a full redraw, which would
    // otherwise take the CPU the window and the simulation need. Its trail gets every sample.
    // A reset or an opened session: the last run's samples the view has not drawn yet are not
    // this run's (its trail would start with a line from where the last run was).
    if (s.generation != m_sceneGeneration) m_sceneSamples.clear();
    m_sceneSamples.insert(m_sceneSamples.end(), s.newSamples.begin(), s.newSamples.end());
    if (m_framesHandled % 2 == 0 || s.generation != m_sceneGeneration || m_drawEveryFrame) {
        std::swap(s.newSamples, m_sceneSamples);  // the view sees every sample since its last update
        if (const Sample* scrubbed = m_timeline->shown()) {
            const Sample live = s.sample;  // the kept instant, in place of the live one
            s.sample = *scrubbed;
            m_scene->showSnapshot(s);
            s.sample = live;
        } else {
            m_scene->showSnapshot(s);
        }
        std::swap(s.newSamples, m_sceneSamples);
        m_sceneSamples.clear();
        m_sceneGeneration = s.generation;
    }
    m_plots->refresh(plotsEnd(s.t), m_drawEveryFrame ? 1000 : 1);  // two plots a frame; every plot at 15 Hz, the time plots shown together
    const double shownTime = frameTime(s);
    m_timeline->showRange(shownTime);
    if (m_framesHandled % 2 == 1 || m_drawEveryFrame)  // the instruments at 30 Hz, over the window the time plots show
        m_instruments->refresh(m_exportRows, m_plots->shownUntil() - m_plots->windowSeconds(), m_plots->shownUntil());
    if (s.editsApplied >= m_editsPosted) m_parameters->showParameters(shownParameters(s));
    const bool goalWasShown = m_goal->drawing().shown;
    m_goal->showFrame(s, m_timeline->shown() ? *m_timeline->shown() : s.sample);
    if (m_goal->drawing().shown != goalWasShown) showSceneKey();
    updateStatus(s, shownTime);
    m_last = std::move(s);
    ++m_framesHandled;
    m_frameWork.push_back(work.nsecsElapsed() * 1e-6);
    if (m_frameWork.size() > 2000) m_frameWork.pop_front();
    emit frameShown(m_last);
}

double MainWindow::frameTime(const Snapshot& s) const {
    // The time plots are drawn over a few frames for the instant their cycle began and shown
    // together: that instant is the frame's time, which the status line and the timeline's
    // label say too (at 8x a cycle is half a simulated second). Frozen or scrubbed, the time
    // plots show no live time: the live time itself.
    if (m_plots->frozen() || m_timeline->shown() != nullptr || m_plots->historySize() == 0) return s.t;
    return std::min(s.t, m_plots->shownUntil());
}

void MainWindow::updateStatus(const Snapshot& s, double shownTime) {
    const bool atEnd = !s.running && !s.endNote.isEmpty();
    // At the run's end it reads Continue, and says Continue Past the End (Ctrl+Space) as its tooltip.
    m_playButton->setText(s.running ? tr("Pause") : atEnd ? tr("Continue") : tr("Play"));
    m_playButton->setToolTip(buttonToolTip(windowAction(atEnd ? "continue-past-end" : "play-pause")));
    const bool stopped = s.status == RunStatus::LiftOff || s.status == RunStatus::IntegratorFailure;
    m_playButton->setEnabled(!stopped);
    if (stopped && !s.message.isEmpty()) {
        m_banner->setText(tr("Stopped: %1. The data so far is kept; press Reset to start again.").arg(s.message));
        m_banner->show();
    }
    const int controllerIndex =
        (s.parameters.controller == ControllerKind::Feedback && s.parameters.t_d >= 1e6)
            ? static_cast<int>(control::controllers().size())  // manual drive, after the controllers
            : static_cast<int>(s.parameters.controller);
    // Like the sliders: only once every edit sent has been taken, so that a frame still
    // showing the old controller does not flip the choice back (and drop the drive keys).
    if (s.editsApplied >= m_editsPosted && m_controller->currentIndex() != controllerIndex)
        m_controller->setCurrentIndex(controllerIndex);
    m_scripts->showFrame(s);
    action("compare-baseline")->setEnabled(BaselineComparison::applies(s.parameters, !s.scriptFile.isEmpty()));
    QString target = tr("as fast as possible");
    for (const auto& choice : kSpeeds)
        if (choice.factor == s.targetSpeed && choice.factor > 0) target = choice.label;
    const QString speed = s.running            ? tr("speed %1 (actual %2x)").arg(target, number(s.actualSpeed, 'g', 2))
                          : s.endNote.isEmpty() ? tr("paused (speed %1)").arg(target)
                                                : tr("%1: %2 goes on").arg(s.endNote, buttonToolTip(windowAction("continue-past-end")));
    const double from = m_plots->shownUntil() - m_plots->windowSeconds();
    m_status->show(s, shownTime, speed, m_timeline->shown() ? *m_timeline->shown() : s.sample, m_plots->measuredNutationPeriod(3.0),
                   m_instruments->precessionText(from, s.parameters));
    m_status->showGoal(m_goal->statusText());
    m_integrator->showRates(s.stepsPerSecond, s.evaluationsPerSecond);
}

bool MainWindow::eventFilter(QObject* watched, QEvent* event) {
    if (m_fitPending && event->type() == QEvent::Expose && watched == windowHandle() && windowHandle()->isExposed()) {
        m_fitPending = false;  // the first time the window is on the screen: its frame is known now
        QTimer::singleShot(0, this, [this] { fitOnScreen(this); });
    }
    if ((event->type() == QEvent::KeyPress || event->type() == QEvent::KeyRelease) && isActiveWindow()) {
        auto* key = static_cast<QKeyEvent*>(event);
        QWidget* focus = QApplication::focusWidget();
        const bool typing = focus && (focus->inherits("QAbstractSpinBox") || focus->inherits("QLineEdit"));
        if (!typing && m_controller->currentIndex() == static_cast<int>(control::controllers().size()) && m_drive->take(*key)) return true;
    }
    return QMainWindow::eventFilter(watched, event);
}

QString MainWindow::helpHtml() const { return HelpPage::html(menuBar(), actions()); }

void MainWindow::showHelp() { HelpPage::show(this, helpHtml()); }

void MainWindow::showSceneKey() {
    m_sceneKey->showItems(m_sceneOptions.showShellRate, m_sceneOptions.showMomentum, m_plots->hasReference(),
                          m_goal->drawing().shown);
}

void MainWindow::showReferencePath() {
    m_scene->setReferencePath(m_plots->referencePath());
    showSceneKey();
}

void MainWindow::pinReference() {
    // Named briefly ("Case 2"), as the end note names the run: the legend keeps room for it.
    const Preset* preset = findPreset(m_preset->currentData().toString().toStdString());
    m_comparison->pin(preset ? presetShortTitle(*preset) : m_preset->currentText());
    statusBar()->showMessage(tr("Pinned: this run stays on the plots as pale curves and in the 3D view as a violet path"), 8000);
}

void MainWindow::clearReference() { m_comparison->clear(); }

}  // namespace gyro::ui
