#include "recordingcontrol.h"

#include "framegrabber.h"
#include "mainwindow.h"
#include "runfiles.h"
#include "statusline.h"
#include "ui/recording/recorddialog.h"

#include <QAction>
#include <QFileInfo>
#include <QLabel>
#include <QStatusBar>

namespace gyro::ui {

RecordingControl::RecordingControl(MainWindow* window, RunFiles* files)
    : QObject(window), m_window(window), m_files(files) {}

RecordingControl::~RecordingControl() = default;

void RecordingControl::setAction(QAction* action) {
    m_action = action;
    m_action->setObjectName("record-video");
}

void RecordingControl::cancel() { m_recording.reset(); }

void RecordingControl::toggle() {
    if (m_recording && m_recording->active()) {
        stop();
        return;
    }
    VideoSettings settings;
    MainWindow* window = m_window;
    if (!askVideoSettings(window, m_files->startFolder(), settings,
                          [window](const VideoSettings& asked) { return FrameGrabber::layoutRefusal(window, asked); }))
        return;
    m_files->setLastFolder(QFileInfo(settings.path).absolutePath());
    WriteError error;
    if (!start(settings, &error)) m_files->fileError(tr("The recording did not start."), QString::fromStdString(error.message));
}

bool RecordingControl::start(const VideoSettings& settings, WriteError* error) {
    if (m_recording && m_recording->active()) {
        error->message = tr("a recording is under way: stop it first").toStdString();
        return false;
    }
    m_recording.reset();
    auto recording = std::make_unique<FrameGrabber>(m_window, settings);
    if (!recording->start(error)) return false;
    m_recording = std::move(recording);
    if (!m_status) {
        m_status = new QLabel;
        m_status->setObjectName("recording");
        m_window->statusLine()->addReadout(m_status);
    }
    const auto show = [this] {
        m_status->setText(tr("<b style='color:#c00'>\u25CF REC</b> %1").arg(m_recording->progressText().toHtmlEscaped()));
    };
    show();
    m_status->show();
    m_action->setText(tr("Stop Recording"));
    connect(m_recording.get(), &FrameGrabber::progress, this, show);
    connect(m_recording.get(), &FrameGrabber::finished, this, [this](bool ok) {
        m_status->hide();
        m_action->setText(recordActionText());
        const QString message = ok ? tr("Recorded %1").arg(m_recording->progressText())
                                   : QString::fromStdString(m_recording->error().message);
        m_window->statusBar()->showMessage(ok ? message : tr("The video was not written: %1").arg(message), 15000);
        emit finished(ok, message, m_recording->error().machine);
    });
    return true;
}

void RecordingControl::stop() {
    if (m_recording) m_recording->stop();
}

}  // namespace gyro::ui
