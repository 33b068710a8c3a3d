#include "videorecorder.h"

#include "ui/plots/figures.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QPainter>
#include <QStandardPaths>
#include <QTimer>

#include <sys/statvfs.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace gyro::ui {

namespace {

// Frames handed to ffmpeg and not yet taken, at most: enough to keep it busy, never a pile.
constexpr int kQueuedFrames = 2;
const QColor kBorder(32, 32, 36);  // around a frame whose shape differs from the video's

QString local(const std::string& path) { return QFile::decodeName(QByteArray::fromStdString(path)); }

// Why the file ffmpeg wrote is not a whole video of its format; empty when it is. ffmpeg may
// exit 0 having written nothing (a GIF on a full disk: its trailer and close fail, it says so
// and exits 0), so the file itself is judged: an MP4 is a chain of boxes that covers the file
// exactly and holds the index (moov) and the data (mdat); a GIF starts with its signature and
// ends with its trailer byte; the first pass's files of a GIF are not empty.
QString notWhole(const std::string& path, const char* kind) {
    std::ifstream in(path, std::ios::binary);
    in.seekg(0, std::ios::end);
    const long long size = in ? static_cast<long long>(in.tellg()) : -1;
    if (size <= 0) return size == 0 ? QStringLiteral("it is empty") : QStringLiteral("it is missing");
    in.seekg(0);
    unsigned char head[16] = {};
    in.read(reinterpret_cast<char*>(head), sizeof head);
    const std::string k = kind;
    if (k == "gif") {
        unsigned char last = 0;
        in.clear();
        in.seekg(size - 1);
        in.read(reinterpret_cast<char*>(&last), 1);
        if (size < 14 || std::memcmp(head, "GIF8", 4) != 0 || last != 0x3B) return QStringLiteral("it is cut short");
        return {};
    }
    if (k != "mp4") return {};
    bool moov = false, mdat = false;
    for (long long at = 0; at < size;) {
        unsigned char box[16] = {};
        in.clear();
        in.seekg(at);
        if (!in.read(reinterpret_cast<char*>(box), 8)) return QStringLiteral("it is cut short");
        long long length = (static_cast<long long>(box[0]) << 24) | (box[1] << 16) | (box[2] << 8) | box[3];
        if (length == 1) {  // a 64-bit size follows the type
            if (!in.read(reinterpret_cast<char*>(box + 8), 8)) return QStringLiteral("it is cut short");
            length = 0;
            for (int i = 8; i < 16; ++i) length = (length << 8) | box[i];
        } else if (length == 0) {
            length = size - at;  // to the end of the file
        }
        if (length < 8 || at + length > size) return QStringLiteral("it is cut short");
        moov = moov || std::memcmp(box + 4, "moov", 4) == 0;
        mdat = mdat || std::memcmp(box + 4, "mdat", 4) == 0;
        at += length;
    }
    return moov && mdat ? QString() : QStringLiteral("it has no %1").arg(moov ? "data (mdat)" : "index (moov)");
}

// The system's reason a folder cannot take a file, where it is out of space; empty otherwise.
QString spaceReason(const std::string& path) {
    struct statvfs fs;
    const std::string dir = QFileInfo(local(path)).absolutePath().toStdString();
    if (::statvfs(dir.c_str(), &fs) == 0 && (fs.f_bavail == 0 || fs.f_favail == 0)) return QString::fromLocal8Bit(std::strerror(ENOSPC));
    return {};
}

}  // namespace

VideoFormat videoFormatOf(const QString& path) {
    if (path.endsWith(".mp4", Qt::CaseInsensitive)) return VideoFormat::Mp4;
    if (path.endsWith(".gif", Qt::CaseInsensitive)) return VideoFormat::Gif;
    return VideoFormat::PngSequence;
}

QString ffmpegProgram() { return QStandardPaths::findExecutable(QStringLiteral("ffmpeg")); }

long videoFrameCount(double seconds, int fps, double speed) {
    if (seconds <= 0 || fps <= 0 || speed <= 0) return 0;
    // Frames k with k * speed / fps < seconds; a product that lands on a whole number within
    // rounding (10 s at 30 fps: 300) is that number.
    const double exact = seconds * fps / speed;
    const double nearest = std::round(exact);
    return static_cast<long>(std::abs(exact - nearest) < 1e-9 * std::max(1.0, exact) ? nearest : std::ceil(exact));
}

double stallSeconds() {
    const QByteArray given = qgetenv("GYRO_STALL_SECONDS");
    char* end = nullptr;
    const double s = given.isEmpty() ? 0 : std::strtod(given.constData(), &end);
    return given.isEmpty() || *end != '\0' || !(s > 0) || !std::isfinite(s) ? 30.0 : s;
}

VideoEncoder::VideoEncoder(QObject* parent) : QObject(parent) {
    connect(&m_watchdog, &QTimer::timeout, this, &VideoEncoder::watch);
}

VideoEncoder::~VideoEncoder() {
    if (!m_done) cancel();
}

bool VideoEncoder::open(const VideoSettings& settings, QSize frameSize, WriteError* error) {
    m_settings = settings;
    m_size = settings.size.isValid() ? settings.size : frameSize;
    m_size = QSize(std::max(2, m_size.width() & ~1), std::max(2, m_size.height() & ~1));  // 4:2:0 needs even sides
    const std::string path = QFile::encodeName(settings.path).toStdString();
    if (settings.format == VideoFormat::PngSequence) {
        if (!QDir().mkpath(settings.path) || !QFileInfo(settings.path).isWritable()) {
            error->message = tr("cannot write PNG pictures into the folder '%1'").arg(settings.path).toStdString();
            error->machine = false;
            return false;
        }
        return true;
    }
    const QString ffmpeg = ffmpegProgram();
    if (ffmpeg.isEmpty()) {
        error->message = tr("ffmpeg is not installed (install it with: sudo apt-get install ffmpeg), or record PNG "
                            "pictures into a folder instead").toStdString();
        error->machine = true;
        return false;
    }
    m_target = std::make_unique<ReplacingFile>();
    if (!m_target->open(path, error)) return false;
    QStringList input{"-hide_banner", "-loglevel", "error", "-y", "-f", "rawvideo", "-pix_fmt", "rgb24", "-s",
                      QString("%1x%2").arg(m_size.width()).arg(m_size.height()), "-framerate",
                      QString::number(settings.fps), "-i", "pipe:0"};
    if (settings.format == VideoFormat::Mp4)
        return startFfmpeg(input + QStringList{"-c:v", "libx264", "-preset", "fast", "-crf", "20", "-pix_fmt", "yuv420p",
                                               "-movflags", "+faststart", "-f", "mp4", local(m_target->temporaryPath())},
                           error);
    // A GIF's 256 colours are chosen from every frame: the first pass keeps the frames lossless
    // and gathers the palette; the second (finish) maps the frames onto it.
    m_gifFrames = std::make_unique<ReplacingFile>();
    m_gifPalette = std::make_unique<ReplacingFile>();
    if (!m_gifFrames->open(path + ".frames.mkv", error) || !m_gifPalette->open(path + ".palette.png", error)) return false;
    return startFfmpeg(input + QStringList{"-filter_complex", "[0:v]split[frames][all];[all]palettegen=stats_mode=full[palette]",
                                           "-map", "[frames]", "-c:v", "ffv1", "-f", "matroska",
                                           local(m_gifFrames->temporaryPath()), "-map", "[palette]", "-c:v", "png",
                                           "-f", "image2", "-update", "1", local(m_gifPalette->temporaryPath())},
                       error);
}

bool VideoEncoder::startFfmpeg(const QStringList& arguments, WriteError* error) {
    m_ffmpeg = std::make_unique<QProcess>();
    m_stderr.clear();
    m_ffmpeg->setProcessChannelMode(QProcess::SeparateChannels);
    m_ffmpeg->setStandardOutputFile(QProcess::nullDevice());
    connect(m_ffmpeg.get(), &QProcess::readyReadStandardError, this, [this] {
        m_sinceProgress.restart();
        m_stderr += m_ffmpeg->readAllStandardError();
        if (m_stderr.size() > 65536) m_stderr = m_stderr.right(65536);
    });
    connect(m_ffmpeg.get(), &QProcess::bytesWritten, this, [this] {
        m_sinceProgress.restart();
        if (readyForFrame()) emit ready();
    });
    connect(m_ffmpeg.get(), &QProcess::finished, this, &VideoEncoder::onFfmpegFinished);
    connect(m_ffmpeg.get(), &QProcess::errorOccurred, this, [this](QProcess::ProcessError e) {
        if (e == QProcess::FailedToStart) fail(tr("ffmpeg did not start (%1)").arg(m_ffmpeg->errorString()), true);
    });
    m_ffmpeg->start(ffmpegProgram(), arguments);
    if (!m_ffmpeg->waitForStarted(10000)) {
        error->message = tr("ffmpeg did not start (%1)").arg(m_ffmpeg->errorString()).toStdString();
        error->machine = true;
        m_failed = true;
        return false;
    }
    m_sinceProgress.start();
    m_lastOutputBytes = m_lastCpuTicks = -1;
    m_watchdog.start(static_cast<int>(std::clamp(stallSeconds() * 250, 50.0, 1000.0)));
    return true;
}

qint64 VideoEncoder::outputBytes() const {
    qint64 bytes = 0;
    for (const ReplacingFile* file : {m_target.get(), m_gifFrames.get(), m_gifPalette.get()})
        if (file) bytes += QFileInfo(local(file->temporaryPath())).size();
    return bytes;
}

qint64 VideoEncoder::ffmpegCpuTicks() const {
    // Fields 14 and 15 of /proc/PID/stat, after the parenthesised command name.
    std::ifstream in("/proc/" + std::to_string(m_ffmpeg->processId()) + "/stat");
    std::string stat((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::size_t name = stat.rfind(')');
    if (name == std::string::npos) return -1;
    std::istringstream fields(stat.substr(name + 1));
    std::string field;
    long long user = -1, system = -1;
    for (int k = 3; k <= 15 && fields >> field; ++k) {
        if (k == 14) user = std::atoll(field.c_str());
        if (k == 15) system = std::atoll(field.c_str());
    }
    return user < 0 || system < 0 ? -1 : user + system;
}

void VideoEncoder::watch() {
    if (m_failed || m_done || !m_ffmpeg || m_ffmpeg->state() != QProcess::Running) {
        m_watchdog.stop();
        return;
    }
    const qint64 bytes = outputBytes(), cpu = ffmpegCpuTicks();
    const bool waiting = m_finishing || m_ffmpeg->bytesToWrite() > 0;  // else the window is the slow one
    if (!waiting || bytes != m_lastOutputBytes || cpu != m_lastCpuTicks) m_sinceProgress.restart();
    m_lastOutputBytes = bytes;
    m_lastCpuTicks = cpu;
    const double bound = stallSeconds();
    if (m_sinceProgress.elapsed() < bound * 1000) return;
    const QString said = m_stderr.trimmed().isEmpty() ? QString() : tr("; it said: %1").arg(ffmpegMessage());
    fail(tr("ffmpeg made no progress for %1 s (it took no frame, wrote nothing and used no CPU time), so it was "
            "stopped%2").arg(bound).arg(said),
         true);
}

bool VideoEncoder::readyForFrame() const {
    if (m_failed || !m_ffmpeg) return !m_failed;
    return m_ffmpeg->bytesToWrite() < static_cast<qint64>(kQueuedFrames) * m_size.width() * m_size.height() * 3;
}

bool VideoEncoder::addFrame(const QImage& image) {
    if (m_failed || m_finishing) return false;
    QImage frame(m_size, QImage::Format_RGB888);
    const QSize extra = image.size() - m_size;
    if (extra.width() >= 0 && extra.width() <= 1 && extra.height() >= 0 && extra.height() <= 1) {
        // The area itself, or it less the odd column or row that 4:2:0 cannot hold: pixel for pixel.
        frame = image.copy(QRect(QPoint(0, 0), m_size)).convertToFormat(QImage::Format_RGB888);
    } else {
        frame.fill(kBorder);
        // An area of the frame's shape but for its whole pixels (a 3d+plots recording's) fills
        // the frame: no border a pixel wide.
        const double shape = (static_cast<double>(image.width()) / image.height()) / (static_cast<double>(m_size.width()) / m_size.height());
        const QImage scaled = image.scaled(m_size, std::abs(shape - 1) < 0.01 ? Qt::IgnoreAspectRatio : Qt::KeepAspectRatio,
                                           Qt::SmoothTransformation);
        QPainter painter(&frame);
        painter.drawImage((m_size.width() - scaled.width()) / 2, (m_size.height() - scaled.height()) / 2, scaled);
    }
    const long k = m_frames++;
    if (m_settings.format == VideoFormat::PngSequence) {
        const QString file = QDir(m_settings.path).filePath(QString("frame-%1.png").arg(k, 5, 10, QChar('0')));
        WriteError error;
        if (!writeFileAtomically(file, pngBytes(frame), &error)) {
            fail(QString::fromStdString(error.message), error.machine);
            return false;
        }
        m_pngBytes += QFileInfo(file).size();
        return true;
    }
    // Rows without the scan lines' padding: rawvideo rgb24 is width * 3 bytes a row.
    QByteArray bytes;
    const qsizetype row = static_cast<qsizetype>(m_size.width()) * 3;
    bytes.reserve(row * m_size.height());
    for (int y = 0; y < m_size.height(); ++y) bytes.append(reinterpret_cast<const char*>(frame.constScanLine(y)), row);
    if (m_ffmpeg->write(bytes) != bytes.size()) {
        fail(tr("ffmpeg stopped taking frames: %1").arg(ffmpegMessage()), true);
        return false;
    }
    return true;
}

qint64 VideoEncoder::bytesWritten() const {
    if (m_settings.format == VideoFormat::PngSequence) return m_pngBytes;
    if (m_done && !m_failed) return QFileInfo(m_settings.path).size();  // renamed into place
    const ReplacingFile* file = m_gifSecondPass || !m_gifFrames ? m_target.get() : m_gifFrames.get();
    return file ? QFileInfo(local(file->temporaryPath())).size() : 0;
}

void VideoEncoder::finish() {
    if (m_failed || m_finishing || m_done) return;
    m_finishing = true;
    if (m_settings.format == VideoFormat::PngSequence) {
        m_done = true;
        QTimer::singleShot(0, this, [this] { emit finished(true); });
        return;
    }
    m_ffmpeg->closeWriteChannel();  // end of the frames: ffmpeg writes the file's end and exits
}

void VideoEncoder::onFfmpegFinished(int exitCode, QProcess::ExitStatus status) {
    if (m_failed || m_done) return;
    if (status != QProcess::NormalExit || exitCode != 0) {
        fail(tr("ffmpeg failed (exit code %1): %2").arg(exitCode).arg(ffmpegMessage()), true);
        return;
    }
    if (!m_finishing) {
        fail(tr("ffmpeg ended before the last frame: %1").arg(ffmpegMessage()), true);
        return;
    }
    // ffmpeg's exit status alone does not say the file is whole: the file is looked at.
    const auto judge = [this](const ReplacingFile& file, const char* kind) {
        const QString why = notWhole(file.temporaryPath(), kind);
        if (why.isEmpty()) return true;
        QString reason = ffmpegMessage();
        const QString space = spaceReason(file.temporaryPath());
        if (!space.isEmpty() && !reason.contains(space)) reason = space + "; " + reason;
        fail(tr("cannot write '%1' (%2): ffmpeg ended without error, but the file it wrote is not a whole video "
                "(%3)").arg(m_settings.path, reason, why),
             true);
        return false;
    };
    if (m_settings.format == VideoFormat::Gif && !m_gifSecondPass) {
        if (!judge(*m_gifFrames, "frames") || !judge(*m_gifPalette, "palette")) return;
        m_gifSecondPass = true;
        WriteError error;
        m_ffmpeg.release()->deleteLater();  // this is its own signal: not deleted under its feet
        if (!startFfmpeg({"-hide_banner", "-loglevel", "error", "-y", "-i", local(m_gifFrames->temporaryPath()), "-i",
                          local(m_gifPalette->temporaryPath()), "-lavfi", "[0:v][1:v]paletteuse=dither=sierra2_4a",
                          "-loop", "0", "-f", "gif", local(m_target->temporaryPath())},
                         &error))
            fail(QString::fromStdString(error.message), true);
        return;
    }
    if (!judge(*m_target, m_settings.format == VideoFormat::Gif ? "gif" : "mp4")) return;
    WriteError error;
    m_done = true;
    if (!m_target->commit(&error)) {
        m_done = false;
        fail(QString::fromStdString(error.message), error.machine);
        return;
    }
    m_gifFrames.reset();  // the first pass's files go
    m_gifPalette.reset();
    emit finished(true);
}

QString VideoEncoder::ffmpegMessage() const {
    const QStringList lines = QString::fromLocal8Bit(m_stderr).trimmed().split('\n', Qt::SkipEmptyParts);
    return lines.isEmpty() ? tr("no message") : lines.mid(std::max<qsizetype>(0, lines.size() - 3)).join("; ");
}

void VideoEncoder::fail(const QString& message, bool machine) {
    if (m_failed || m_done) return;
    m_failed = true;
    m_error.message = message.toStdString();
    m_error.machine = machine;
    cancel();
    emit finished(false);
}

void VideoEncoder::cancel() {
    m_done = true;
    m_watchdog.stop();
    if (m_ffmpeg) {
        disconnect(m_ffmpeg.get(), nullptr, this, nullptr);
        m_ffmpeg->kill();
        m_ffmpeg->waitForFinished(5000);
        m_ffmpeg.release()->deleteLater();
    }
    m_target.reset();  // the destructors remove the part files
    m_gifFrames.reset();
    m_gifPalette.reset();
}

}  // namespace gyro::ui
