#include "gui.h"

#include "app/cli/headless.h"
#include "videorun.h"
#include "app/cli/windowlibrary.h"
#include "core/files/fileio.h"
#include "ui/window/mainwindow.h"
#include "ui/widgets/translation.h"

#include <QApplication>
#include <QGuiApplication>
#include <QIcon>
#include <QRegularExpression>
#include <QStatusBar>
#include <QTimer>

#include <clocale>
#include <optional>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace gyro::app {

namespace {

struct HeldMessage {
    QtMsgType type;
    std::string category;
    QString text;
};
QtMessageHandler g_passOn = nullptr;
std::string (*g_failure)(const std::string&) = nullptr;
std::vector<HeldMessage> g_held;

void holdPlatformMessage(QtMsgType type, const QMessageLogContext& context, const QString& text) {
    if (type != QtFatalMsg) {
        g_held.push_back({type, context.category ? context.category : "", text});
        return;
    }
    // Qt's reason is in its platform's warnings ("could not connect to display :55", "Could not
    // find the Qt platform plugin "bogus""); its fatal message only says that none started.
    std::string reason;
    for (const HeldMessage& m : g_held)
        if (QString::fromStdString(m.category).startsWith("qt.qpa") && m.type != QtDebugMsg)
            reason += (reason.empty() ? "" : "; ") + QString(m.text.trimmed()).remove(QRegularExpression("\\.$")).toStdString();
    if (reason.empty()) reason = text.section('\n', 0, 0).trimmed().toStdString();
    std::fflush(stdout);  // what was said so far stays said
    std::fprintf(stderr, "gyrosphere: error: %s\n", g_failure(reason).c_str());
    removeTemporaryFilesNow();
    std::_Exit(kExitBadInput);
}

std::string windowFailure(const std::string& reason) { return noDisplayMessage(reason); }

}  // namespace

PlatformStart::PlatformStart(std::string (*failure)(const std::string& reason)) {
    g_failure = failure;
    g_held.clear();
    g_passOn = qInstallMessageHandler(holdPlatformMessage);
}

PlatformStart::~PlatformStart() {
    qInstallMessageHandler(g_passOn);
    for (const HeldMessage& m : g_held) {
        const QMessageLogContext context(nullptr, 0, nullptr, m.category.empty() ? nullptr : m.category.c_str());
        if (g_passOn) g_passOn(m.type, context, m.text);
        else qt_message_output(m.type, context, m.text);
    }
    g_held.clear();
}

void keepNumbersInCLocale() {
    // QApplication sets the C library's locale from the environment; under de_DE, printf would
    // write 0,5 into the files and strtod stop at the point of 0.5. The widgets format numbers
    // through QLocale, which still follows the user's locale.
    std::setlocale(LC_NUMERIC, "C");
}

int runGui(int& argc, char** argv, const CommandLine& cl, const ProgramServices& services) {
    std::optional<PlatformStart> starting(std::in_place, &windowFailure);
    QApplication app(argc, argv);
    starting.reset();
    keepNumbersInCLocale();
    ui::installTranslators(app);  // the system locale's language (LANG, LC_ALL, LC_MESSAGES)
    QApplication::setApplicationName("gyrosphere");
    QApplication::setOrganizationName("gyrosphere");
    QGuiApplication::setDesktopFileName(QStringLiteral("org.gyrosphere.gyrosphere"));
    QApplication::setWindowIcon(QIcon(QStringLiteral(":/icons/gyrosphere.svg")));
    ui::WindowOptions options;
    options.presetName = cl.preset->name;
    options.parameters = cl.parameters;
    options.settings = cl.settings;
    options.session = cl.session;
    options.script = cl.script;
    options.scriptController = services.scriptController;
    if (cl.loadedSet) {
        options.runLength = cl.loadedSet->duration;
        options.runTitle = cl.loadedSet->title;
    }
    // Scripted pictures are made from the command line alone; a plain start remembers.
    options.useSettings = cl.screenshotPath.empty() && cl.video.path.empty();
    QString restoreNote;
    if (options.useSettings && !cl.runGiven) ui::MainWindow::restoreLastUsed(options, &restoreNote);
    ui::MainWindow window(options);
    if (!restoreNote.isEmpty()) window.statusBar()->showMessage(restoreNote, 15000);
    window.show();
    if (!cl.video.path.empty()) return recordVideo(window, cl);

    if (!cl.screenshotPath.empty() || cl.runFor > 0) {
        window.setSpeedIndex(9);  // as fast as possible
        const double until = cl.runFor;
        window.simulation()->post([w = window.worker(), until] { w->runUntil(until); });
    }
    if (cl.screenshotPath.empty()) return app.exec();

    // Wait until the run has reached its time (or stopped), then let the views draw a few more
    // frames before reading the window back.
    auto* poll = new QTimer(&window);
    int settled = 0;
    int result = -1;
    QObject::connect(poll, &QTimer::timeout, [&] {
        const auto& s = window.lastSnapshot();
        const bool done = (s.t >= cl.runFor - 1e-9 && !s.running) || s.status != RunStatus::Running;
        if (!done || window.framesHandled() < 5) return;
        if (++settled < 25) return;  // 25 x 40 ms: plots replotted, 3D frames drawn
        poll->stop();
        WriteError error;
        if (!window.saveWindowPicture(QString::fromStdString(cl.screenshotPath), &error)) {
            std::fprintf(stderr, "gyrosphere: error: option --screenshot: %s\n", error.message.c_str());
            result = error.machine ? kExitIoFailure : kExitBadInput;
        } else {
            result = kExitOk;
        }
        app.quit();
    });
    poll->start(40);
    app.exec();
    return result < 0 ? kExitOk : result;
}

}  // namespace gyro::app
