#include "mainwindow.h"

#include "parameterpanel.h"

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QCloseEvent>
#include <QComboBox>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDockWidget>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QKeyEvent>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QPushButton>
#include <QScrollArea>
#include <QSplitter>
#include <QStatusBar>
#include <QTextBrowser>
#include <QTimer>
#include <QVBoxLayout>

#include <cmath>

namespace gyro::ui {

namespace {

struct SpeedChoice {
    const char* label;
    double factor;  // 0: as fast as possible
};
const SpeedChoice kSpeeds[] = {{"1/16x", 1.0 / 16}, {"1/8x", 0.125}, {"1/4x", 0.25}, {"1/2x", 0.5},
                               {"1x", 1},           {"2x", 2},       {"4x", 4},      {"8x", 8},
                               {"16x", 16},         {"as fast as possible", 0}};
constexpr int kDefaultSpeed = 4;
const double kTolerances[] = {1e-4, 1e-6, 1e-8, 1e-10, 1e-12};
const double kSteps[] = {1e-2, 5e-3, 2e-3, 1e-3, 5e-4, 1e-4};
constexpr double kDriveRate = 1.5;  // rad/s of desired shell rate while a drive key is held

QString number(double v, int digits = 4) { return QString::number(v, 'g', digits); }

bool isDriveKey(int key) {
    switch (key) {
    case Qt::Key_Up: case Qt::Key_Down: case Qt::Key_Left: case Qt::Key_Right:
    case Qt::Key_W: case Qt::Key_A: case Qt::Key_S: case Qt::Key_D: return true;
    default: return false;
    }
}

}  // namespace

MainWindow::MainWindow(const WindowOptions& options, QWidget* parent) : QMainWindow(parent) {
    setWindowTitle(tr("gyrosphere: a gyro-driven spherical robot"));
    qRegisterMetaType<gyro::Parameters>();
    qRegisterMetaType<gyro::IntegratorSettings>();
    m_thread = std::make_unique<SimulationThread>(options.parameters, options.presetName, options.settings);
    connect(worker(), &SimulationWorker::parameterRejected, this,
            [this](const QString& why) { statusBar()->showMessage(why, 8000); });

    QString reason;
    if (!options.allow3D) reason = tr("The 3D view is switched off for this run.");
    m_scene = options.allow3D ? makeSceneView() : std::make_unique<FallbackSceneView>(reason);
    m_plots = new PlotPanel;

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
    scroll->setMinimumWidth(390);
    dock->setWidget(scroll);
    addDockWidget(Qt::LeftDockWidgetArea, dock);

    m_statusTime = new QLabel;
    m_statusSpeed = new QLabel;
    m_statusContact = new QLabel;
    m_statusNutation = new QLabel;
    m_statusDrift = new QLabel;
    for (QLabel* l : {m_statusTime, m_statusSpeed, m_statusContact, m_statusNutation, m_statusDrift})
        statusBar()->addPermanentWidget(l);
    buildMenus();

    qApp->installEventFilter(this);
    m_frameTimer = new QTimer(this);
    m_frameTimer->setTimerType(Qt::PreciseTimer);
    m_frameTimer->setInterval(16);
    connect(m_frameTimer, &QTimer::timeout, this, &MainWindow::frame);
    m_frameTimer->start();
    resize(1600, 980);
}

MainWindow::~MainWindow() {
    qApp->removeEventFilter(this);
    m_frameTimer->stop();
    m_thread.reset();  // stops the simulation thread before the views go
}

void MainWindow::closeEvent(QCloseEvent* e) {
    m_frameTimer->stop();
    m_thread.reset();
    e->accept();
}

void MainWindow::buildMenus() {
    QMenu* sim = menuBar()->addMenu(tr("&Simulation"));
    QAction* playPause = sim->addAction(tr("Play / pause"), this, [this] { m_thread->post([w = worker()] { w->togglePlay(); }); });
    playPause->setShortcut(Qt::Key_Space);
    QAction* step = sim->addAction(tr("Step one sample"), this, [this] { m_thread->post([w = worker()] { w->stepOnce(); }); });
    step->setShortcut(Qt::Key_Period);
    step->setAutoRepeat(true);
    QAction* reset = sim->addAction(tr("Reset to the preset's start"), this,
                                    [this] { m_thread->post([w = worker()] { w->reset(); }); });
    reset->setShortcut(Qt::Key_R);
    QAction* kick = sim->addAction(tr("Kick (impulse now)"), this, [this] { m_thread->post([w = worker()] { w->kick(); }); });
    kick->setShortcut(Qt::Key_K);
    sim->addSeparator();
    sim->addAction(tr("Quit"), QKeySequence::Quit, this, &QWidget::close);

    QMenu* view = menuBar()->addMenu(tr("&View"));
    const auto toggle = [&](const QString& text, bool on, auto apply) {
        QAction* a = view->addAction(text);
        a->setCheckable(true);
        a->setChecked(on);
        connect(a, &QAction::toggled, this, [this, apply](bool v) {
            apply(m_sceneOptions, v);
            m_scene->setOptions(m_sceneOptions);
        });
    };
    toggle(tr("Camera follows the sphere"), m_sceneOptions.follow, [](SceneOptions& o, bool v) { o.follow = v; });
    toggle(tr("Arrow: shell angular velocity"), m_sceneOptions.showShellRate,
           [](SceneOptions& o, bool v) { o.showShellRate = v; });
    toggle(tr("Arrow: angular momentum H"), m_sceneOptions.showMomentum,
           [](SceneOptions& o, bool v) { o.showMomentum = v; });
    view->addAction(tr("Clear the trail"), this, [this] { m_scene->clearTrail(); });

    QMenu* help = menuBar()->addMenu(tr("&Help"));
    QAction* h = help->addAction(tr("Help"), this, &MainWindow::showHelp);
    h->setShortcut(Qt::Key_F1);
}

QWidget* MainWindow::buildControls() {
    auto* panel = new QWidget;
    auto* layout = new QVBoxLayout(panel);

    auto* transport = new QGroupBox(tr("Run"));
    auto* t = new QFormLayout(transport);
    auto* buttons = new QHBoxLayout;
    m_playButton = new QPushButton(tr("Play"));
    m_playButton->setObjectName("play");
    m_playButton->setToolTip(tr("Play / pause (Space)"));
    auto* step = new QPushButton(tr("Step"));
    step->setObjectName("step");
    step->setToolTip(tr("Advance one sample interval (.); hold to repeat"));
    step->setAutoRepeat(true);
    auto* reset = new QPushButton(tr("Reset"));
    reset->setObjectName("reset");
    reset->setToolTip(tr("Back to the preset's initial state (R)"));
    buttons->addWidget(m_playButton);
    buttons->addWidget(step);
    buttons->addWidget(reset);
    t->addRow(buttons);
    connect(m_playButton, &QPushButton::clicked, this, [this] { m_thread->post([w = worker()] { w->togglePlay(); }); });
    connect(step, &QPushButton::clicked, this, [this] { m_thread->post([w = worker()] { w->stepOnce(); }); });
    connect(reset, &QPushButton::clicked, this, [this] { m_thread->post([w = worker()] { w->reset(); }); });
    m_speed = new QComboBox;
    m_speed->setObjectName("speed");
    for (const auto& s : kSpeeds) m_speed->addItem(s.label);
    m_speed->setCurrentIndex(kDefaultSpeed);
    connect(m_speed, &QComboBox::currentIndexChanged, this, &MainWindow::setSpeedIndex);
    t->addRow(tr("Speed"), m_speed);
    layout->addWidget(transport);

    auto* presetBox = new QGroupBox(tr("Preset"));
    auto* p = new QVBoxLayout(presetBox);
    m_preset = new QComboBox;
    m_preset->setObjectName("preset");
    for (const auto& preset : presets()) m_preset->addItem(QString::fromStdString(preset.title), QString::fromStdString(preset.name));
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
    m_controller->addItems({tr("none"), tr("impulse (controller 1)"), tr("velocity feedback (controller 2)"),
                            tr("manual drive (arrow keys / WASD)")});
    connect(m_controller, &QComboBox::activated, this, [this](int i) {
        Parameters q = m_parameters->shown();
        q.controller = static_cast<ControllerKind>(std::min(i, 2));
        if (i == 3) {  // manual drive: feedback on a held set-point that the keys move
            q.w_d = Vec3::Zero();
            q.t_d = 1e6;
            // Away from the spin boxes, where the arrow keys edit values, so that they steer.
            m_plots->setFocus(Qt::OtherFocusReason);
            statusBar()->showMessage(tr("Manual drive: hold the arrow keys or W A S D to roll the sphere"), 8000);
        }
        postEdit(q);
    });
    c->addRow(tr("Controller"), m_controller);
    m_kickButton = new QPushButton(tr("Kick: apply the impulse now (K)"));
    m_kickButton->setObjectName("kick");
    connect(m_kickButton, &QPushButton::clicked, this, [this] { m_thread->post([w = worker()] { w->kick(); }); });
    c->addRow(m_kickButton);
    auto* driveHint = new QLabel(tr("Manual drive: hold the arrow keys or W A S D to roll the sphere "
                                    "(desired shell rate %1 rad/s)").arg(kDriveRate));
    driveHint->setWordWrap(true);
    c->addRow(driveHint);
    layout->addWidget(control);

    m_parameters = new ParameterPanel;
    connect(m_parameters, &ParameterPanel::parametersEdited, this, &MainWindow::postEdit);
    layout->addWidget(m_parameters);
    layout->addWidget(buildIntegratorPanel());
    layout->addStretch();
    return panel;
}

QWidget* MainWindow::buildIntegratorPanel() {
    auto* box = new QGroupBox(tr("Integrator (advanced)"));
    box->setCheckable(true);
    box->setChecked(false);
    auto* inner = new QWidget;
    auto* f = new QFormLayout(inner);
    m_stepper = new QComboBox;
    m_stepper->setObjectName("stepper");
    for (const auto& [kind, name] : stepperNames()) m_stepper->addItem(name, static_cast<int>(kind));
    m_rtol = new QComboBox;
    m_atol = new QComboBox;
    for (double v : kTolerances) m_rtol->addItem(QString::number(v, 'g', 2), v);
    for (double v : kTolerances) m_atol->addItem(QString::number(v * 1e-2, 'g', 2), v * 1e-2);
    m_rtol->setCurrentIndex(3);
    m_atol->setCurrentIndex(4);
    m_dt = new QComboBox;
    for (double v : kSteps) m_dt->addItem(QString::number(v, 'g', 2) + " s", v);
    m_dt->setCurrentIndex(3);
    f->addRow(tr("Stepper"), m_stepper);
    f->addRow(tr("rtol"), m_rtol);
    f->addRow(tr("atol"), m_atol);
    f->addRow(tr("rk4 step / first step"), m_dt);
    m_integratorRates = new QLabel;
    f->addRow(m_integratorRates);
    auto* note = new QLabel(tr("Watch the energy plot: rk4 with a coarse step drifts, dopri5 holds it."));
    note->setWordWrap(true);
    f->addRow(note);
    for (QComboBox* combo : {m_stepper, m_rtol, m_atol, m_dt})
        connect(combo, &QComboBox::activated, this, &MainWindow::applyIntegrator);
    auto* layout = new QVBoxLayout(box);
    layout->addWidget(inner);
    inner->setVisible(false);
    connect(box, &QGroupBox::toggled, inner, &QWidget::setVisible);
    return box;
}

void MainWindow::postEdit(const Parameters& p) {
    ++m_editsPosted;
    m_thread->post([w = worker(), p] { w->applyEdit(p); });
}

void MainWindow::applyIntegrator() {
    IntegratorSettings s;
    s.stepper = static_cast<StepperKind>(m_stepper->currentData().toInt());
    s.rtol = m_rtol->currentData().toDouble();
    s.atol = m_atol->currentData().toDouble();
    s.dt = m_dt->currentData().toDouble();
    m_thread->post([w = worker(), s] { w->setIntegrator(s); });
}

void MainWindow::play() { m_thread->post([w = worker()] { w->play(); }); }
void MainWindow::pause() { m_thread->post([w = worker()] { w->pause(); }); }

void MainWindow::selectPreset(const QString& name) {
    m_thread->post([w = worker(), name] { w->setPreset(name); });
}

void MainWindow::setSpeedIndex(int index) {
    if (index < 0 || index >= static_cast<int>(std::size(kSpeeds))) return;
    if (m_speed->currentIndex() != index) m_speed->setCurrentIndex(index);
    const double factor = kSpeeds[index].factor;
    m_thread->post([w = worker(), factor] { w->setSpeed(factor); });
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
        m_banner->hide();
        const Preset* preset = findPreset(s.presetName);
        if (preset) {
            m_preset->setCurrentIndex(m_preset->findData(QString::fromStdString(preset->name)));
            m_presetText->setText(QString::fromStdString(preset->lookFor));
            m_parameters->setDefaults(presetParameters(*preset));
        }
    }
    m_plots->append(s.newSamples, s.parameters);
    // The 3D view at 30 Hz: on software GL every scene change costs a full redraw, which would
    // otherwise take the CPU the window and the simulation need. Its trail gets every sample.
    m_sceneSamples.insert(m_sceneSamples.end(), s.newSamples.begin(), s.newSamples.end());
    if (m_framesHandled % 2 == 0 || s.generation != m_sceneGeneration) {
        std::swap(s.newSamples, m_sceneSamples);  // the view sees every sample since its last update
        m_scene->showSnapshot(s);
        std::swap(s.newSamples, m_sceneSamples);
        m_sceneSamples.clear();
        m_sceneGeneration = s.generation;
    }
    m_plots->refresh(s.t, 2);  // each of the 8 plots at 15 Hz
    if (s.editsApplied >= m_editsPosted) m_parameters->showParameters(s.resetParameters);
    updateStatus(s);
    m_last = std::move(s);
    ++m_framesHandled;
    m_frameWork.push_back(work.nsecsElapsed() * 1e-6);
    if (m_frameWork.size() > 2000) m_frameWork.pop_front();
}

void MainWindow::updateStatus(const Snapshot& s) {
    m_playButton->setText(s.running ? tr("Pause") : tr("Play"));
    const bool stopped = s.status == RunStatus::LiftOff || s.status == RunStatus::IntegratorFailure;
    m_playButton->setEnabled(!stopped);
    if (stopped && !s.message.isEmpty()) {
        m_banner->setText(tr("Stopped: %1. The data so far is kept; press Reset to start again.").arg(s.message));
        m_banner->show();
    }
    const int controllerIndex =
        (s.parameters.controller == ControllerKind::Feedback && s.parameters.t_d >= 1e6) ? 3
                                                                                         : static_cast<int>(s.parameters.controller);
    if (m_controller->currentIndex() != controllerIndex) m_controller->setCurrentIndex(controllerIndex);
    m_statusTime->setText(tr("t = %1 s").arg(s.t, 0, 'f', 2));
    const QString target = s.targetSpeed > 0 ? number(s.targetSpeed, 3) + "x" : tr("max");
    m_statusSpeed->setText(s.running ? tr("speed: target %1, actual %2x").arg(target, number(s.actualSpeed, 3))
                                     : tr("paused (speed %1)").arg(target));
    m_statusContact->setText(tr("%1, normal force %2 N")
                                 .arg(s.sample.slipping ? tr("<b style='color:#c00'>SLIP</b>") : tr("stick"))
                                 .arg(s.sample.contact.normalForce, 0, 'f', 2));
    const double theory = nutationPeriodEstimate(s.parameters);
    const double measured = m_plots->measuredNutationPeriod(3.0);
    m_statusNutation->setText(tr("nutation period: theory %1 s, measured %2")
                                  .arg(std::isfinite(theory) ? QString::number(theory, 'f', 4) : QString("-"),
                                       std::isfinite(measured) ? QString::number(measured, 'f', 4) + " s" : QString("-")));
    m_statusDrift->setText(tr("H change since start %1 (relative)").arg(s.hDriftRelative, 0, 'e', 1));
    m_integratorRates->setText(tr("%1 steps/s, %2 evaluations/s")
                                   .arg(s.stepsPerSecond, 0, 'f', 0)
                                   .arg(s.evaluationsPerSecond, 0, 'f', 0));
}

void MainWindow::updateManualDrive() {
    double wx = 0, wy = 0;  // desired shell rate; rolling along +x needs +wy (MODEL.md section 5)
    for (int key : m_driveKeys) {
        if (key == Qt::Key_Up || key == Qt::Key_W) wy += kDriveRate;
        if (key == Qt::Key_Down || key == Qt::Key_S) wy -= kDriveRate;
        if (key == Qt::Key_Left || key == Qt::Key_A) wx -= kDriveRate;
        if (key == Qt::Key_Right || key == Qt::Key_D) wx += kDriveRate;
    }
    m_thread->post([w = worker(), wx, wy] { w->setManualDrive(wx, wy); });
}

bool MainWindow::eventFilter(QObject* watched, QEvent* event) {
    if ((event->type() == QEvent::KeyPress || event->type() == QEvent::KeyRelease) && isActiveWindow()) {
        auto* key = static_cast<QKeyEvent*>(event);
        QWidget* focus = QApplication::focusWidget();
        const bool typing = focus && (focus->inherits("QAbstractSpinBox") || focus->inherits("QLineEdit"));
        if (!typing && isDriveKey(key->key()) && m_controller->currentIndex() == 3) {
            if (!key->isAutoRepeat()) {
                if (event->type() == QEvent::KeyPress) m_driveKeys.insert(key->key());
                else m_driveKeys.erase(key->key());
                updateManualDrive();
            }
            return true;
        }
    }
    return QMainWindow::eventFilter(watched, event);
}

void MainWindow::showHelp() {
    QDialog dialog(this);
    dialog.setWindowTitle(tr("gyrosphere help"));
    auto* layout = new QVBoxLayout(&dialog);
    auto* text = new QTextBrowser;
    QString presetsHtml;
    for (const auto& p : presets())
        presetsHtml += QString("<li><b>%1</b>: %2</li>")
                           .arg(QString::fromStdString(p.title).toHtmlEscaped(), QString::fromStdString(p.lookFor).toHtmlEscaped());
    text->setHtml(tr(
        "<h2>gyrosphere</h2>"
        "<p>A sphere (the <b>shell</b>) carries a <b>gyro case</b> on a three-axis drive, and in the case a fast "
        "<b>rotor</b>. The motors twist the case against the shell; the spinning rotor turns that into a "
        "torque on the shell, and the shell rolls.</p>"
        "<h3>Keys</h3><table>"
        "<tr><td>Space</td><td>play / pause</td></tr><tr><td>.</td><td>one sample step (hold to repeat)</td></tr>"
        "<tr><td>R</td><td>reset to the preset's start</td></tr><tr><td>K</td><td>kick: the impulse now</td></tr>"
        "<tr><td>arrows / WASD</td><td>manual drive (choose it under Drive)</td></tr>"
        "<tr><td>F1</td><td>this help</td></tr><tr><td>mouse</td><td>3D view: left drag orbits, right drag pans, "
        "wheel zooms</td></tr></table>"
        "<h3>Symbols and frames</h3><ul>"
        "<li>a^(0): the floor's frame, z up. a^(1), a^(2), a^(3): frames fixed in shell, case and rotor.</li>"
        "<li>w10 (omega_10): the shell's angular velocity; w20: the gyro case's (its wobble is the nutation); "
        "theta_dot: the rotor's rate relative to the case.</li>"
        "<li>eta: tilt of the gyro axis from the vertical. H: angular momentum about the contact point.</li>"
        "<li>lambda_Phi: normal force. lambda_Psi: friction force while the contact sticks; it slips when "
        "|lambda_Psi| would exceed mu lambda_Phi, and then the friction is mu_k lambda_Phi against the slip.</li>"
        "<li>R1, R2, R3: offsets of the three mass centres from the sphere's centre.</li>"
        "<li>v_eps: the rolling friction is regularised at rest, |v| taken as sqrt(|v|^2 + v_eps^2).</li></ul>"
        "<h3>Presets</h3><ul>%1</ul>"
        "<h3>In the 3D view</h3><p>Orange arrow: the gyro axis. Coloured rings are fixed in the shell, so its "
        "rolling shows. Blue line: the path of the contact point. A red ring at the contact and a reddish shell: "
        "the contact slips.</p>")
                      .arg(presetsHtml));
    text->setMinimumSize(620, 560);
    layout->addWidget(text);
    auto* close = new QDialogButtonBox(QDialogButtonBox::Close);
    connect(close, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
    layout->addWidget(close);
    dialog.exec();
}

}  // namespace gyro::ui
