#include "gui.h"

#include "headless.h"
#include "ui/mainwindow.h"

#include <QApplication>
#include <QGuiApplication>
#include <QPixmap>
#include <QScreen>
#include <QTimer>

#include <cstdio>

namespace gyro::app {

namespace {

// The whole window as on screen. A GL window container is empty in QWidget::grab, so where a
// display exists the screen area is read back; the offscreen platform has no 3D view to miss.
QPixmap grabWindow(QWidget& w) {
    if (QGuiApplication::platformName() != "offscreen" && w.screen() != nullptr) {
        const QRect frame = w.frameGeometry();
        return w.screen()->grabWindow(0, frame.x(), frame.y(), frame.width(), frame.height());
    }
    return w.grab();
}

}  // namespace

int runGui(int& argc, char** argv, const CommandLine& cl) {
    QApplication app(argc, argv);
    QApplication::setApplicationName("gyrosphere");
    QApplication::setOrganizationName("gyrosphere");
    ui::WindowOptions options;
    options.presetName = cl.preset->name;
    options.parameters = cl.parameters;
    options.settings = cl.settings;
    ui::MainWindow window(options);
    window.show();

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
        const QPixmap shot = grabWindow(window);
        if (shot.isNull() || !shot.save(QString::fromStdString(cl.screenshotPath), "PNG")) {
            std::fprintf(stderr, "gyrosphere: error: option --screenshot: cannot write '%s'\n", cl.screenshotPath.c_str());
            result = kExitBadInput;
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
