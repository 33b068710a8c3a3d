// The monkey test of the window (under xvfb-run, with the 3D view): seeded random episodes of a
// few seconds of real input events (held drive keys with X autorepeat's release/press pairs,
// kicks, controller, preset and speed choices through the combo boxes' popups, slider drags,
// the wheel over the parameter panel, camera drags and zoom in the 3D view, play, step, reset,
// undo, redo, pin). After every episode: no integrator failure or non-finite state on a valid
// parameter set, Reset View brings the sphere into the frame (read from the view's pixels), and
// the headless replay of the recorded session equals the window's own export in every column.
// Along the way it checks what a user sees each action do: a held key is one change at
// press and one at release, the wheel over an unfocused control changes nothing, a kick and a
// reset leave the run's start and the undo history alone, the time plots share one range, a run
// stops at its preset's end.
//
// GYRO_MONKEY_SEED (default 1) and GYRO_MONKEY_SECONDS (default 60) choose the run;
// GYRO_MONKEY_EPISODE="hold 0 0 0 900; kick 1 0 0 0" runs that one list of actions instead
// (each failure prints its episode in this form; GYRO_MONKEY_EXPORT_RUNNING=1 or 0 exports it while
// running or paused, else every other episode exports while running). GYRO_MONKEY_SECONDS=1800
// is the benchmark run (bench_monkey).
#include "core/control/controllers.h"
#include "core/files/sessionfile.h"
#include "ui/window/mainwindow.h"
#include "ui/widgets/parameterpanel.h"
#include "ui/scene/qt3dscene.h"
#include "windowsupport.h"

#include <qcustomplot.h>

#include <Qt3DExtras/Qt3DWindow>

#include <QAbstractItemView>
#include <QAbstractSpinBox>
#include <QAction>
#include <QComboBox>
#include <QPushButton>
#include <QScrollArea>
#include <QSlider>
#include <QStyle>
#include <QStyleOptionSlider>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QWheelEvent>
#include <QtTest>

#include <csignal>
#include <cstring>
#include <map>
#include <random>
#include <unistd.h>

using namespace gyro;
using namespace gyro::ui;

namespace {

// ---- actions: what a user does, each printable and readable back ----

enum class Act { Hold, Kick, Controller, Preset, Speed, Slider, WheelPanel, CameraDrag, Zoom, Play, Step, Reset, Undo, Redo, Pin, Wait };
const std::map<Act, const char*> kActNames = {
    {Act::Hold, "hold"},         {Act::Kick, "kick"},        {Act::Controller, "controller"}, {Act::Preset, "preset"},
    {Act::Speed, "speed"},       {Act::Slider, "slider"},    {Act::WheelPanel, "wheel-panel"}, {Act::CameraDrag, "camera-drag"},
    {Act::Zoom, "zoom"},         {Act::Play, "play"},        {Act::Step, "step"},             {Act::Reset, "reset"},
    {Act::Undo, "undo"},         {Act::Redo, "redo"},        {Act::Pin, "pin"},               {Act::Wait, "wait"}};
const Qt::Key kDriveKeys[] = {Qt::Key_Up, Qt::Key_Down, Qt::Key_Left, Qt::Key_Right, Qt::Key_W, Qt::Key_A, Qt::Key_S, Qt::Key_D};
const char* const kPresetNames[] = {"case1", "case2", "case3", "free"};
constexpr int kAutorepeatMs = 33;  // X autorepeat: a release/press pair about every 33 ms

// a, b, c: the action's arguments (see describe), ms: how long it lasts.
struct Action {
    Act kind = Act::Wait;
    int a = 0, b = 0, c = 0;
    int ms = 0;
};

QString toText(const Action& x) {
    return QString("%1 %2 %3 %4 %5").arg(kActNames.at(x.kind)).arg(x.a).arg(x.b).arg(x.c).arg(x.ms);
}

QString keyName(int key) { return QKeySequence(key).toString(); }

QString describe(const Action& x) {
    const auto by = [&](int via) { return via ? QString("key") : QString("button"); };
    switch (x.kind) {
    case Act::Hold:
        return QString("hold %1%2 for %3 ms (X autorepeat pairs)")
            .arg(keyName(kDriveKeys[x.a]), x.b ? "+" + keyName(kDriveKeys[x.b - 1]) : QString())
            .arg(x.ms);
    case Act::Kick: return "Kick by " + by(x.a);
    case Act::Controller: return QString("controller item %1 from its popup").arg(x.a);
    case Act::Preset: return QString("preset %1 from its popup").arg(kPresetNames[x.a]);
    case Act::Speed: return QString("speed item %1 from its popup").arg(x.a);
    case Act::Slider: return QString("drag slider #%1 to %2/1000").arg(x.a).arg(x.b);
    case Act::WheelPanel:
        return QString("wheel %1 notches over the parameter panel at (%2, %3)/1000 of its shown part").arg(x.c).arg(x.a).arg(x.b);
    case Act::CameraDrag:
        return QString("%1 drag in the 3D view by (%2, %3)/500 of its half size")
            .arg(x.a == 0 ? "left" : x.a == 1 ? "right" : "middle")
            .arg(x.b)
            .arg(x.c);
    case Act::Zoom: return QString("wheel %1 notches in the 3D view").arg(x.a);
    case Act::Play: return "play/pause by " + by(x.a);
    case Act::Step: return QString("step %1 times by %2").arg(x.b).arg(by(x.a));
    case Act::Reset: return "reset by " + by(x.a);
    case Act::Undo: return "undo (Ctrl+Z)";
    case Act::Redo: return "redo (Ctrl+Shift+Z)";
    case Act::Pin: return "pin the run (Ctrl+P)";
    case Act::Wait: return QString("wait %1 ms").arg(x.ms);
    }
    return {};
}

std::vector<Action> parseEpisode(const QString& text) {
    std::vector<Action> out;
    for (const QString& item : text.split(';', Qt::SkipEmptyParts)) {
        const QStringList f = item.simplified().split(' ');
        Action x;
        bool known = false;
        for (const auto& [kind, name] : kActNames)
            if (f.value(0) == name) x.kind = kind, known = true;
        if (!known) qFatal("GYRO_MONKEY_EPISODE: unknown action '%s'", qPrintable(f.value(0)));
        x.a = f.value(1).toInt(), x.b = f.value(2).toInt(), x.c = f.value(3).toInt(), x.ms = f.value(4).toInt();
        out.push_back(x);
    }
    return out;
}

// ---- a crash still tells how to reproduce it ----

char g_crashText[16384];
std::size_t g_crashLength = 0;
struct sigaction g_previous[32];

void onFatalSignal(int sig) {
    const char head[] = "\nmonkey: the window crashed during this episode:\n";
    [[maybe_unused]] auto r1 = write(2, head, sizeof head - 1);
    [[maybe_unused]] auto r2 = write(2, g_crashText, g_crashLength);
    sigaction(sig, &g_previous[sig], nullptr);  // then QtTest's handler (or the default) as before
    raise(sig);
}

void installCrashReport() {
    struct sigaction a {};
    a.sa_handler = onFatalSignal;
    sigemptyset(&a.sa_mask);
    for (int sig : {SIGSEGV, SIGABRT, SIGFPE, SIGBUS, SIGILL}) sigaction(sig, &a, &g_previous[sig]);
}

void setCrashText(const QString& text) {
    const QByteArray bytes = text.toUtf8();
    g_crashLength = std::min<std::size_t>(bytes.size(), sizeof g_crashText);
    std::memcpy(g_crashText, bytes.constData(), g_crashLength);
}

// ---- reading the 3D view ----

// Pixels of the shell seen over the floor: the translucent blue glass (its colour blended over
// the floor, shaded), its red, green and blue rings, the gold rotor and the yellow marker dot.
// The floor, grid and trail are greys and one saturated blue, none of them in these bands.
bool isSphereColour(QRgb p) {
    const int r = qRed(p), g = qGreen(p), b = qBlue(p);
    // (120,170,230) at 22 % over (228,231,236) is (204,218,235): green and blue above red, unlike
    // the floor (b - r = 8), the trail (r = 20) and the violet reference path (g < r).
    const bool glass = b > r + 22 && g > r + 5 && b > g + 6 && r > 90 && b > 150;
    const bool ring = (r > 120 && g < 90 && b < 90) || (g > 100 && r < 90 && b < 110);  // red, green ring
    const bool gold = r > 150 && g > 110 && b < 90 && r > b + 80;                        // rotor, marker dot
    return glass || ring || gold;
}

int spherePixels(const QImage& image, const QRect& area) {
    int n = 0;
    for (int y = area.top(); y <= area.bottom(); ++y)
        for (int x = area.left(); x <= area.right(); ++x)
            if (isSphereColour(image.pixel(x, y))) ++n;
    return n;
}

// The sphere is in the frame when at least this many of its pixels show in the middle (a disc
// of about 16 px across, farther than any zoom should go; the default view shows about 45,000,
// a lost view none).
constexpr int kSpherePixels = 200;

// Sphere-coloured pixels in the middle half of the frame (each way).
int spherePixelsInCentre(const QImage& image) {
    return spherePixels(image, QRect(image.width() / 4, image.height() / 4, image.width() / 2, image.height() / 2));
}

// The run's length in wall seconds (episodes start until it is over).
double monkeySeconds() {
    return qEnvironmentVariableIsSet("GYRO_MONKEY_SECONDS") ? qEnvironmentVariable("GYRO_MONKEY_SECONDS").toDouble() : 60;
}

// Frames of failures are kept where test_gui3d keeps its pictures.
QString picturePath(const QString& name) { return qEnvironmentVariable("GYRO_TEST_PICTURES", QDir::tempPath()) + "/" + name; }

bool finiteRow(const CsvRow& row) {
    for (double v : row)
        if (!std::isfinite(v)) return false;
    return true;
}

}  // namespace

class TestMonkey : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void randomEpisodes();
    void cleanupTestCase();

private:
    // One failure of a checked property in the current episode.
    void fail(const QString& property, const QString& detail);
    Action randomAction();
    void perform(const Action& x);
    void afterAction(const Action& x);
    void endOfEpisode();
    void resetView();
    void sphereStaysInView(const Action& x);
    bool sphereInFrame(const QString& property, const QString& when, const QString& pictureName);
    bool chooseFromPopup(QComboBox* combo, int index);
    QWindow* view3D() const;
    void press(Qt::Key key, Qt::KeyboardModifiers m = Qt::NoModifier);
    std::vector<QWidget*> wheelAt(QWidget* target, QPoint local, int notches);
    int timelineCount(ChangeKind kind) const;
    QScrollArea* controlsArea() const;

    std::unique_ptr<MainWindow> m_window;
    std::mt19937 m_rng;
    unsigned m_seed = 1;
    int m_episode = 0;
    long m_actions = 0;
    std::vector<Action> m_done;  // this episode's actions so far
    std::vector<std::pair<QString, QString>> m_failures;  // this episode's (property, detail)
    std::map<QString, int> m_failureCounts;               // property -> episodes in which it failed
    std::vector<QString> m_reports;                      // each property's first failing episode, in full
    int m_failedEpisodes = 0;
    int m_replays = 0;     // episodes whose export was compared with the headless replay
    long m_replayRows = 0;
    int m_endPlayedGeneration = -1;  // a generation in which the user pressed Play or Step at the run's end
    bool m_viewPanned = false;       // a right or middle drag since the view was last reset
    QTemporaryDir m_dir;
};

void TestMonkey::initTestCase() {
    m_seed = static_cast<unsigned>(qEnvironmentVariableIntValue("GYRO_MONKEY_SEED"));
    if (!qEnvironmentVariableIsSet("GYRO_MONKEY_SEED")) m_seed = 1;
    m_rng.seed(m_seed);
    WindowOptions o;
    o.presetName = "case1";
    o.parameters = presetParameters(*findPreset("case1"));
    m_window = std::make_unique<MainWindow>(o);
    m_window->resize(1600, 980);
    m_window->show();
    QVERIFY(QTest::qWaitForWindowExposed(m_window.get()));
    QVERIFY2(m_window->scene()->rendersPixels(), "no GL here: run this test under xvfb-run");
    m_window->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(m_window.get()));  // the drive keys go to the active window only
    QTRY_VERIFY_WITH_TIMEOUT(m_window->scene()->framesDrawn() > 3, 15000);
    QVERIFY(view3D() != nullptr);
    // The sphere detector sees the sphere in the default view (else its failures mean nothing).
    QTest::qWait(300);
    const QImage first = gyro::test::captureFrame(m_window->scene());
    QVERIFY(!first.isNull());
    const int pixels = spherePixelsInCentre(first);
    first.save(picturePath("monkey-default-view.png"));
    qInfo("monkey: seed %u; %d sphere-coloured pixels in the centre of the default %dx%d view", m_seed, pixels,
          first.width(), first.height());
    QVERIFY2(pixels > 20 * kSpherePixels, "the sphere detector does not see the sphere in the default view");
    // ... and sees nothing in the top fifth, which shows only the floor and its grid.
    const int floor = spherePixels(first, QRect(0, 0, first.width(), first.height() / 5));
    QVERIFY2(floor < 50, qPrintable(QString("%1 sphere-coloured pixels on the bare floor").arg(floor)));
    installCrashReport();
}

void TestMonkey::cleanupTestCase() { m_window.reset(); }

QWindow* TestMonkey::view3D() const {
    auto* scene = dynamic_cast<Qt3DSceneView*>(m_window->scene());
    return scene ? scene->window() : nullptr;
}

QScrollArea* TestMonkey::controlsArea() const {
    for (QWidget* p = m_window->parameterPanel(); p; p = p->parentWidget())
        if (auto* area = qobject_cast<QScrollArea*>(p)) return area;
    return nullptr;
}

void TestMonkey::fail(const QString& property, const QString& detail) {
    for (const auto& f : m_failures)
        if (f.first == property) return;  // once an episode
    m_failures.emplace_back(property, detail);
}

int TestMonkey::timelineCount(ChangeKind kind) const {
    int n = 0;
    for (const auto& c : m_window->worker()->sessionRecord().timeline) n += c.kind == kind;
    return n;
}

// A key typed on the window, routed as the window system routes it (focus, shortcuts).
void TestMonkey::press(Qt::Key key, Qt::KeyboardModifiers m) { QTest::keyClick(m_window->windowHandle(), key, m); }

// Wheel notches at a point of a widget (or of the 3D view's window when target is null), the
// mouse held still: each notch goes where the window system delivers it, to the widget under
// the point (which changes when the content scrolls), then to its parents. Returns those widgets.
std::vector<QWidget*> TestMonkey::wheelAt(QWidget* target, QPoint local, int notches) {
    std::vector<QWidget*> under;
    const int step = notches > 0 ? 120 : -120;
    for (int i = 0; i < std::abs(notches); ++i) {
        if (target == nullptr) {
            QWindow* view = view3D();
            QWheelEvent e(QPointF(local), QPointF(view->mapToGlobal(local)), QPoint(), QPoint(0, step), Qt::NoButton,
                          Qt::NoModifier, Qt::NoScrollPhase, false);
            QSpontaneKeyEvent::setSpontaneous(&e);
            QCoreApplication::sendEvent(view, &e);
        } else {
            QWidget* at = target->childAt(local);
            if (at == nullptr) at = target;
            under.push_back(at);
            const QPoint p = at->mapFrom(target, local);
            QWheelEvent e(QPointF(p), QPointF(at->mapToGlobal(p)), QPoint(), QPoint(0, step), Qt::NoButton,
                          Qt::NoModifier, Qt::NoScrollPhase, false);
            QSpontaneKeyEvent::setSpontaneous(&e);
            QCoreApplication::sendEvent(at, &e);
        }
        QTest::qWait(40);
    }
    return under;
}

// Opens the combo box's popup with a click and clicks the item, as a user does.
bool TestMonkey::chooseFromPopup(QComboBox* combo, int index) {
    if (QScrollArea* area = controlsArea()) area->ensureWidgetVisible(combo);
    QTest::qWait(20);
    QTest::mouseClick(combo, Qt::LeftButton, {}, combo->rect().center());
    QAbstractItemView* list = combo->view();
    if (!QTest::qWaitFor([&] { return list->isVisible(); }, 2000)) return false;
    // The popup ignores a release within a double-click interval of opening (the opening click's).
    QTest::qWait(QApplication::doubleClickInterval() + 100);
    const QModelIndex item = list->model()->index(index, combo->modelColumn(), list->rootIndex());
    list->scrollTo(item);
    QTest::qWait(50);
    const QRect rect = list->visualRect(item);
    QTest::mouseClick(list->viewport(), Qt::LeftButton, {}, rect.center());
    if (!QTest::qWaitFor([&] { return !list->isVisible(); }, 2000)) return false;
    // A window manager gives the main window the focus back when the popup closes; Xvfb alone
    // does not, and the keys would go on to the closed popup's list.
    m_window->activateWindow();
    return QTest::qWaitForWindowActive(m_window.get());
}

Action TestMonkey::randomAction() {
    const auto uniform = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(m_rng); };
    // Weights: the things a lecturer does most (play, drive, drag, watch) more often.
    static const std::vector<std::pair<Act, int>> weights = {
        {Act::Hold, 14},  {Act::Kick, 5},  {Act::Controller, 7}, {Act::Preset, 3}, {Act::Speed, 6},
        {Act::Slider, 9}, {Act::WheelPanel, 6}, {Act::CameraDrag, 7}, {Act::Zoom, 5}, {Act::Play, 6},
        {Act::Step, 3},   {Act::Reset, 4}, {Act::Undo, 4},       {Act::Redo, 3},   {Act::Pin, 2},
        {Act::Wait, 12}};
    int total = 0;
    for (const auto& [k, n] : weights) total += n;
    int pick = uniform(0, total - 1);
    Action x;
    for (const auto& [k, n] : weights) {
        if (pick < n) {
            x.kind = k;
            break;
        }
        pick -= n;
    }
    const int sliders = static_cast<int>(m_window->parameterPanel()->findChildren<QSlider*>().size());
    switch (x.kind) {
    case Act::Hold:
        x.a = uniform(0, 7);
        x.b = uniform(0, 3) == 0 ? uniform(1, 8) : 0;
        if (x.b == x.a + 1) x.b = 0;
        x.ms = uniform(150, 1500);
        break;
    case Act::Kick: case Act::Play: case Act::Reset: x.a = uniform(0, 1); break;
    case Act::Controller: {  // manual drive, after the controllers, most often
        const int manualDrive = static_cast<int>(control::controllers().size());
        x.a = uniform(0, 3) == 0 ? uniform(0, manualDrive - 1) : manualDrive;
        break;
    }
    case Act::Preset: x.a = uniform(0, 3); break;
    case Act::Speed: x.a = uniform(0, 3) == 0 ? uniform(0, 3) : uniform(4, 9); break;  // slow motion now and then
    case Act::Slider: x.a = uniform(0, sliders - 1), x.b = uniform(0, 1000); break;
    case Act::WheelPanel: x.a = uniform(50, 950), x.b = uniform(50, 950), x.c = uniform(-4, 4); break;
    case Act::CameraDrag:
        x.a = uniform(0, 2), x.b = uniform(-500, 500), x.c = uniform(-500, 500);
        break;
    case Act::Zoom: x.a = uniform(-12, 12); break;
    case Act::Step: x.a = uniform(0, 1), x.b = uniform(1, 6); break;
    case Act::Wait: x.ms = uniform(100, 1500); break;
    default: break;
    }
    return x;
}

void TestMonkey::perform(const Action& x) {
    MainWindow& w = *m_window;
    QWindow* window = w.windowHandle();
    switch (x.kind) {
    case Act::Hold: {
        const bool driving = w.findChild<QComboBox*>("controller")->currentIndex() == static_cast<int>(control::controllers().size());
        QWidget* focus = QApplication::focusWidget();
        const bool typing = focus && (focus->inherits("QAbstractSpinBox") || focus->inherits("QLineEdit"));
        const int generation = w.lastSnapshot().generation;
        const int before = timelineCount(ChangeKind::ManualDrive);
        std::vector<Qt::Key> keys{kDriveKeys[x.a]};
        if (x.b) keys.push_back(kDriveKeys[x.b - 1]);
        for (Qt::Key k : keys) QTest::keyPress(window, k);
        QElapsedTimer held;
        held.start();
        while (held.elapsed() < x.ms) {
            QTest::qWait(kAutorepeatMs);
            // What the window gets from X while a key is held without a window manager: a
            // release and a press back to back, neither marked as autorepeat.
            for (Qt::Key k : keys) {
                QTest::simulateEvent(window, false, k, Qt::NoModifier, QString(), false);
                QTest::simulateEvent(window, true, k, Qt::NoModifier, QString(), false);
            }
        }
        for (Qt::Key k : keys) QTest::keyRelease(window, k);
        QTest::qWait(150);
        const int changes = timelineCount(ChangeKind::ManualDrive) - before;
        const int allowed = 2 * static_cast<int>(keys.size());  // one at each press, one at each release
        if (driving && !typing && w.lastSnapshot().generation == generation && w.lastSnapshot().status == RunStatus::Running &&
            changes > allowed)
            fail("a held key is one change at press and one at release",
                 QString("%1 manual-drive changes in the timeline for %2 (at most %3)").arg(changes).arg(describe(x)).arg(allowed));
        break;
    }
    case Act::Kick: {
        const Parameters start = w.lastSnapshot().resetParameters;
        const bool running = w.lastSnapshot().status == RunStatus::Running;
        if (x.a) press(Qt::Key_K);
        else QTest::mouseClick(w.findChild<QPushButton*>("kick"), Qt::LeftButton);
        QTest::qWait(150);
        if (running && w.lastSnapshot().status == RunStatus::Running) {
            QStringList changed;
            for (const auto& spec : parameterTable())
                if (!sameParameter(start, w.lastSnapshot().resetParameters, spec)) changed << spec.name;
            if (!changed.isEmpty())
                fail("a kick is an event of the timeline, not a change of the run's start",
                     "after the kick the start a reset returns to has changed in: " + changed.join(", "));
        }
        break;
    }
    case Act::Controller:
        if (!chooseFromPopup(w.findChild<QComboBox*>("controller"), x.a)) fail("combo popups open and close", describe(x));
        break;
    case Act::Preset:
        if (!chooseFromPopup(w.findChild<QComboBox*>("preset"), x.a)) fail("combo popups open and close", describe(x));
        QTest::qWait(100);
        break;
    case Act::Speed:
        if (!chooseFromPopup(w.findChild<QComboBox*>("speed"), x.a)) fail("combo popups open and close", describe(x));
        break;
    case Act::Slider: {
        const auto sliders = w.parameterPanel()->findChildren<QSlider*>();
        QSlider* s = sliders.value(x.a);
        if (s == nullptr || !s->isEnabled()) break;
        if (QScrollArea* area = controlsArea()) area->ensureWidgetVisible(s);
        QTest::qWait(30);
        QStyleOptionSlider opt;
        opt.initFrom(s);
        opt.orientation = s->orientation();
        opt.minimum = s->minimum();
        opt.maximum = s->maximum();
        opt.sliderPosition = s->sliderPosition();
        opt.sliderValue = s->value();
        opt.subControls = QStyle::SC_All;
        const QRect handle = s->style()->subControlRect(QStyle::CC_Slider, &opt, QStyle::SC_SliderHandle, s);
        const QRect groove = s->style()->subControlRect(QStyle::CC_Slider, &opt, QStyle::SC_SliderGroove, s);
        const int span = std::max(1, groove.width() - handle.width());
        const int toX = groove.x() + handle.width() / 2 + QStyle::sliderPositionFromValue(s->minimum(), s->maximum(),
                                                                                          s->minimum() + (s->maximum() - s->minimum()) * x.b / 1000, span);
        const QPoint from = handle.center();
        QTest::mousePress(s, Qt::LeftButton, {}, from);
        for (int i = 1; i <= 6; ++i) {
            QTest::qWait(30);
            QTest::mouseMove(s, QPoint(from.x() + (toX - from.x()) * i / 6, from.y()));
        }
        QTest::mouseRelease(s, Qt::LeftButton, {}, QPoint(toX, from.y()));
        break;
    }
    case Act::WheelPanel: {
        QScrollArea* area = controlsArea();
        QWidget* panel = w.parameterPanel();
        QWidget* viewport = area->viewport();
        // A point of the viewport where the parameter panel shows.
        const QRect shown = QRect(panel->mapTo(viewport, QPoint(0, 0)), panel->size()) & viewport->rect();
        if (shown.isEmpty()) break;
        const QPoint at(shown.x() + shown.width() * x.a / 1000, shown.y() + shown.height() * x.b / 1000);
        const Parameters before = w.lastSnapshot().resetParameters;
        const int undoSteps = w.undoStack()->count();
        QWidget* focus = QApplication::focusWidget();
        const std::vector<QWidget*> under = wheelAt(viewport, at, x.c);
        QTest::qWait(150);
        bool focused = false;  // a control with focus takes the wheel; any other passes it on
        QStringList names;
        for (QWidget* u : under) {
            names << QString("%1 '%2'").arg(u->metaObject()->className(), u->objectName());
            for (QWidget* p = u; p && p != viewport; p = p->parentWidget()) focused = focused || p == focus;
        }
        names.removeDuplicates();
        QStringList changed;
        for (const auto& spec : parameterTable())
            if (!sameParameter(before, w.lastSnapshot().resetParameters, spec)) changed << spec.name;
        if (!focused && (!changed.isEmpty() || w.undoStack()->count() != undoSteps))
            fail("the wheel over an unfocused control changes nothing",
                 QString("%1 over %2 changed %3").arg(describe(x), names.join(", "), changed.join(", ")));
        break;
    }
    case Act::CameraDrag: {
        QWindow* view = view3D();
        const Qt::MouseButton button = x.a == 0 ? Qt::LeftButton : x.a == 1 ? Qt::RightButton : Qt::MiddleButton;
        const QPoint from(view->width() / 2, view->height() / 2);
        // Within the view: the drag's scale is the view's half size.
        const QPoint by(x.b * (view->width() / 2 - 2) / 500, x.c * (view->height() / 2 - 2) / 500);
        QTest::mousePress(view, button, {}, from);
        for (int i = 1; i <= 8; ++i) {
            QTest::qWait(25);
            QTest::mouseMove(view, from + by * i / 8);
        }
        QTest::mouseRelease(view, button, {}, from + by);
        m_viewPanned = m_viewPanned || button != Qt::LeftButton;
        sphereStaysInView(x);
        break;
    }
    case Act::Zoom: {
        QWindow* view = view3D();
        wheelAt(nullptr, QPoint(view->width() / 2, view->height() / 2), x.a);
        sphereStaysInView(x);
        break;
    }
    case Act::Play:
    case Act::Step: {
        // Play or Step at the run's end goes on past it, as the user asked.
        const auto noteEnd = [&] {
            const Preset* preset = findPreset(w.lastSnapshot().presetName);
            if (preset && w.lastSnapshot().t >= preset->duration - 1e-9) m_endPlayedGeneration = w.lastSnapshot().generation;
        };
        if (x.kind == Act::Play) {
            noteEnd();
            if (x.a) press(Qt::Key_Space);
            else QTest::mouseClick(w.findChild<QPushButton*>("play"), Qt::LeftButton);
        } else {
            for (int i = 0; i < x.b; ++i) {
                noteEnd();  // each press: the run may reach its end between two
                if (x.a) press(Qt::Key_Period);
                else QTest::mouseClick(w.findChild<QPushButton*>("step"), Qt::LeftButton);
                QTest::qWait(30);
            }
        }
        break;
    }
    case Act::Reset: {
        const int generation = w.lastSnapshot().generation;
        const int undoSteps = w.undoStack()->count();
        // A spin box with focus takes R as typing (it gets focus from a click or, with Qt's
        // default wheel focus, from the wheel).
        QWidget* focus = QApplication::focusWidget();
        const bool typing = focus && (focus->inherits("QAbstractSpinBox") || focus->inherits("QLineEdit"));
        if (x.a) press(Qt::Key_R);
        else QTest::mouseClick(w.findChild<QPushButton*>("reset"), Qt::LeftButton);
        if (!QTest::qWaitFor([&] { return w.lastSnapshot().generation != generation; }, 5000)) {
            if (!(x.a && typing))
                fail("reset starts the run again",
                     QString("no new run within 5 s of %1 (focus on %2 '%3')")
                         .arg(describe(x), focus ? focus->metaObject()->className() : "nothing", focus ? focus->objectName() : ""));
            break;
        }
        QTest::qWait(50);
        if (w.undoStack()->count() != undoSteps)
            fail("undo and redo survive a reset",
                 QString("the undo history had %1 steps before the reset, %2 after").arg(undoSteps).arg(w.undoStack()->count()));
        break;
    }
    case Act::Undo: press(Qt::Key_Z, Qt::ControlModifier); break;
    case Act::Redo: press(Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier); break;
    case Act::Pin: press(Qt::Key_P, Qt::ControlModifier); break;
    case Act::Wait: QTest::qWait(x.ms); break;
    }
    QTest::qWait(60);
}

// What must hold after any action.
void TestMonkey::afterAction(const Action& x) {
    const Snapshot& s = m_window->lastSnapshot();
    bool valid = true;
    try {
        validate(m_window->worker()->currentParameters());
    } catch (const InputError&) {
        valid = false;
    }
    if (s.status == RunStatus::IntegratorFailure)
        fail(valid ? "no integrator failure on a valid parameter set" : "the simulation only ever holds a valid parameter set",
             QString("after %1: %2").arg(describe(x), s.message));
    bool finite = std::isfinite(s.t);
    for (double v : s.sample.x) finite = finite && std::isfinite(v);
    if (!finite && s.status != RunStatus::IntegratorFailure) fail("the state stays finite", QString("after %1, t = %2 s").arg(describe(x)).arg(s.t));
    // Every time plot shows one time range.
    const auto& plots = m_window->plots()->plots();
    const std::size_t timePlots = PlotPanel::timePlotSpecs().size();
    for (std::size_t k = 1; k < timePlots && k < plots.size(); ++k) {
        // What the screen shows: a plot held back while its cycle is drawn keeps its last picture.
        const auto shown = [&](std::size_t i) { const auto r = m_window->plots()->shownTimeRange(i); return QCPRange(r.first, r.second); };
        const QCPRange a = shown(0), b = shown(k);
        if (std::abs(a.lower - b.lower) > 1e-9 || std::abs(a.upper - b.upper) > 1e-9) {
            fail("all time plots share one time range",
                 QString("after %1: plot 1 shows %2-%3 s, plot %4 shows %5-%6 s")
                     .arg(describe(x))
                     .arg(a.lower, 0, 'f', 3)
                     .arg(a.upper, 0, 'f', 3)
                     .arg(k + 1)
                     .arg(b.lower, 0, 'f', 3)
                     .arg(b.upper, 0, 'f', 3));
            break;
        }
    }
    // A run stops at its preset's end unless the user plays on.
    const Preset* preset = findPreset(s.presetName);
    if (preset && s.generation != m_endPlayedGeneration && s.t > preset->duration + 1e-9)
        fail("a run pauses at its preset's end", QString("after %1: t = %2 s in %3, whose duration is %4 s")
                                                      .arg(describe(x))
                                                      .arg(s.t)
                                                      .arg(QString::fromStdString(preset->name))
                                                      .arg(preset->duration));
}

// From the default view, left drags orbit about the sphere and the wheel zooms within limits
// (never so far that the sphere is a dot): until a right or middle drag pans, the sphere stays
// in the middle of the frame.
void TestMonkey::sphereStaysInView(const Action& x) {
    if (m_viewPanned) return;
    QTest::qWait(150);
    if (!sphereInFrame("left drags orbit about the sphere and the wheel zooms within limits",
                       QString("after %1 (no pan since the view was reset)").arg(describe(x)), "orbit"))
        m_viewPanned = true;  // the view is lost now: a pan could not be told from it
}

// Reads the next frame; a failure of property, with the frame kept, when the sphere is not in it.
bool TestMonkey::sphereInFrame(const QString& property, const QString& when, const QString& pictureName) {
    const QImage frame = gyro::test::captureFrame(m_window->scene());
    const int pixels = frame.isNull() ? 0 : spherePixelsInCentre(frame);
    if (pixels >= kSpherePixels) return true;
    const QString picture = picturePath(QString("%1-seed%2-episode%3.png").arg(pictureName).arg(m_seed).arg(m_episode));
    frame.save(picture);
    fail(property, QString("%1: %2 sphere-coloured pixels in the middle of the 3D view (at least %3); frame saved as %4")
                       .arg(when)
                       .arg(pixels)
                       .arg(kSpherePixels)
                       .arg(picture));
    return false;
}

void TestMonkey::resetView() {
    MainWindow& w = *m_window;
    QAction* reset = nullptr;
    for (QAction* a : w.findChildren<QAction*>()) {
        QString text = a->text();
        text.remove('&').remove("...");
        if (a->objectName() == "reset-view" || text.trimmed().compare("Reset View", Qt::CaseInsensitive) == 0) reset = a;
    }
    if (reset == nullptr) {
        fail("Reset View puts the sphere in the frame",
             "the window has no Reset View action (View > Reset View, Home): nothing brings a lost view back");
        return;
    }
    if (reset->shortcuts().contains(QKeySequence(Qt::Key_Home))) press(Qt::Key_Home);
    else {
        fail("Reset View is on the Home key", "View > Reset View has no Home shortcut");
        reset->trigger();
    }
    QTest::qWait(400);
    m_viewPanned = !sphereInFrame("Reset View puts the sphere in the frame", "after Reset View", "lost-view");
}

void TestMonkey::endOfEpisode() {
    MainWindow& w = *m_window;
    // Export Data as a user does it: in every other episode while the run goes on (the
    // simulation then is ahead of the shown time), else paused.
    const QString stem = m_dir.filePath(QString("episode%1").arg(m_episode));
    const bool whileRunning = (qEnvironmentVariableIsSet("GYRO_MONKEY_EXPORT_RUNNING")
                                   ? qEnvironmentVariableIntValue("GYRO_MONKEY_EXPORT_RUNNING") != 0
                                   : m_episode % 2 == 0) &&
                              w.lastSnapshot().running;
    QString error;
    bool exported = false;
    const auto exportNow = [&] {
        exported = w.exportData(stem + "-window.csv", true, &error);
        if (!exported) fail("the run exports", error);
    };
    if (whileRunning) exportNow();
    if (!gyro::test::pauseAndSettle(w)) fail("pause stops the run", "still running 10 s after pause");
    const Snapshot& s = w.lastSnapshot();
    if (!whileRunning && s.t > 0) exportNow();
    for (const CsvRow& row : w.exportRows())
        if (!finiteRow(row)) {
            fail("the state stays finite", QString("a sample at t = %1 s has a non-finite value").arg(row[0]));
            break;
        }
    resetView();
    if (!exported) return;
    // The export's own sidecar (its session) replayed headless equals the export, column by column.
    const bool stoppedEarly = s.status != RunStatus::Running;
    QProcess headless;
    headless.start(GYROSPHERE_EXE, {"--headless", "--session", stem + "-window.session.json", "--csv", stem + "-replay.csv"});
    if (!headless.waitForFinished(300000) || headless.exitStatus() != QProcess::NormalExit ||
        (headless.exitCode() != 0 && !(stoppedEarly && headless.exitCode() == 3))) {
        fail("the exported session replays headless",
             QString("exit %1: %2").arg(headless.exitCode()).arg(QString::fromUtf8(headless.readAllStandardError()).trimmed()));
        return;
    }
    QString h1, h2;
    const auto a = gyro::test::readCsv(stem + "-window.csv", h1), b = gyro::test::readCsv(stem + "-replay.csv", h2);
    const QStringList names = h1.split(',');
    if (h1 != h2 || a.size() != b.size()) {
        fail("the headless replay equals the window's export",
             QString("the window exported %1 rows%2, the replay has %3%4")
                 .arg(a.size())
                 .arg(whileRunning ? " while running" : "")
                 .arg(b.size())
                 .arg(h1 != h2 ? " and other columns" : ""));
        return;
    }
    ++m_replays;
    m_replayRows += static_cast<long>(a.size());
    long differing = 0;
    QString first;
    std::map<QString, long> byColumn;
    for (std::size_t i = 0; i < a.size(); ++i)
        for (std::size_t k = 0; k < a[i].size() && k < b[i].size(); ++k) {
            // The integrator is the same code on the same changes: only the text's 15 digits differ.
            if (std::abs(a[i][k] - b[i][k]) <= 1e-9 * std::max(1.0, std::abs(a[i][k]))) continue;
            if (differing++ == 0)
                first = QString("first at t = %1 s, %2: window %3, replay %4").arg(a[i][0]).arg(names.value(int(k))).arg(a[i][k]).arg(b[i][k]);
            ++byColumn[names.value(int(k))];
        }
    if (differing > 0) {
        QStringList columns;
        for (const auto& [name, n] : byColumn) columns << QString("%1 (%2)").arg(name).arg(n);
        fail("the headless replay equals the window's export",
             QString("%1 of %2 cells differ (%3 rows to t = %4 s, exported %5); %6; in %7")
                 .arg(differing)
                 .arg(a.size() * a.front().size())
                 .arg(a.size())
                 .arg(a.back()[0])
                 .arg(whileRunning ? "while running" : "paused")
                 .arg(first, columns.join(", ")));
    }
}

void TestMonkey::randomEpisodes() {
    const double seconds = monkeySeconds();
    const QString scripted = qEnvironmentVariable("GYRO_MONKEY_EPISODE");
    MainWindow& w = *m_window;
    QElapsedTimer clock;
    clock.start();
    while (m_episode == 0 || (scripted.isEmpty() && clock.elapsed() < seconds * 1000)) {
        ++m_episode;
        m_failures.clear();
        m_done.clear();
        // A long run makes every replay long: start again now and then, as a lecturer does.
        if (w.lastSnapshot().t > 40 || w.lastSnapshot().status != RunStatus::Running) {
            const int generation = w.lastSnapshot().generation;
            QTest::mouseClick(w.findChild<QPushButton*>("reset"), Qt::LeftButton);  // R could be a spin box's
            if (!QTest::qWaitFor([&] { return w.lastSnapshot().generation != generation; }, 5000))
                qWarning("monkey: Reset did not reset the run before episode %d", m_episode);
        }
        std::vector<Action> actions;
        if (!scripted.isEmpty()) {
            actions = parseEpisode(scripted);
        } else {
            const int n = std::uniform_int_distribution<int>(5, 12)(m_rng);
            if (!w.lastSnapshot().running) actions.push_back(Action{Act::Play, 1});  // most episodes run
            while (static_cast<int>(actions.size()) < n) actions.push_back(randomAction());
        }
        const QString header = QString("seed %1, episode %2 (replay with GYRO_MONKEY_SEED=%1, or alone with GYRO_MONKEY_EPISODE=\"...\")\n")
                                   .arg(m_seed)
                                   .arg(m_episode);
        QString log = header;
        QStringList soFar;
        for (const Action& x : actions) {
            log += QString("  %1   # %2\n").arg(toText(x), -28).arg(describe(x));
            soFar << toText(x);
            setCrashText(log + QString("  GYRO_MONKEY_EPISODE=\"%1\"\n").arg(soFar.join("; ")));
            perform(x);
            m_done.push_back(x);
            ++m_actions;
            afterAction(x);
        }
        endOfEpisode();
        if (!m_failures.empty()) {
            ++m_failedEpisodes;
            QStringList episode;
            for (const Action& x : m_done) episode << toText(x);
            QString report = header + log.mid(header.size()) + QString("  GYRO_MONKEY_EPISODE=\"%1\"\n").arg(episode.join("; "));
            bool firstOfAProperty = false;
            for (const auto& [property, detail] : m_failures) {
                report += QString("  FAILED: %1: %2\n").arg(property, detail);
                firstOfAProperty = m_failureCounts[property]++ == 0 || firstOfAProperty;
            }
            if (firstOfAProperty) m_reports.push_back(report);
            qWarning("monkey: episode %d failed:\n%s", m_episode, qPrintable(report));
        }
    }
    for (const QString& report : m_reports) qWarning("monkey: the first failing episode of a property:\n%s", qPrintable(report));
    QStringList summary;
    for (const auto& [property, n] : m_failureCounts) summary << QString("  %1: in %2 episodes").arg(property).arg(n);
    qInfo("monkey: seed %u, %.0f s: %d episodes, %ld actions, %d exports compared with their replay (%ld rows), %d "
          "episodes failed%s%s",
          m_seed, clock.elapsed() / 1000.0, m_episode, m_actions, m_replays, m_replayRows, m_failedEpisodes,
          summary.isEmpty() ? "" : ":\n", qPrintable(summary.join('\n')));
    QVERIFY2(m_failureCounts.empty(), qPrintable("failed properties (first failing episode of each above):\n" + summary.join('\n')));
}

int main(int argc, char** argv) {
    // QtTest ends a test function after 5 minutes; a long run gets its own length and margin.
    const double seconds = monkeySeconds();
    if (!qEnvironmentVariableIsSet("QTEST_FUNCTION_TIMEOUT"))
        qputenv("QTEST_FUNCTION_TIMEOUT", QByteArray::number(static_cast<qint64>((1.5 * seconds + 300) * 1000)));
    QApplication app(argc, argv);
    app.setAttribute(Qt::AA_Use96Dpi, true);
    TestMonkey test;
    QTEST_SET_MAIN_SOURCE_PATH
    return QTest::qExec(&test, argc, argv);
}

#include "test_monkey.moc"
