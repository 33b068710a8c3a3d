#include "framegrabber.h"

#include "presentation.h"

#include "mainwindow.h"
#include "ui/plots/plotpanel.h"
#include "ui/timeline/timeline.h"
#include "ui/widgets/scenekey.h"

#include <qcustomplot.h>

#include <QCoreApplication>
#include <QDir>
#include <QDockWidget>
#include <QFileInfo>
#include <QLocale>
#include <QLabel>
#include <QPainter>
#include <QScrollArea>
#include <QSplitter>
#include <QStyle>

#include <cmath>

namespace gyro::ui {

FrameGrabber::FrameGrabber(MainWindow* window, const VideoSettings& settings)
    : m_window(window), m_settings(settings) {
    connect(&m_encoder, &VideoEncoder::ready, this, [this] {
        if (!m_waitingForEncoder) return;
        m_waitingForEncoder = false;
        request();
    });
    connect(&m_encoder, &VideoEncoder::finished, this, [this](bool ok) {
        end();
        emit finished(ok);
    });
}

FrameGrabber::~FrameGrabber() {
    if (m_ended || m_generation < 0) return;  // given back, or never started
    m_encoder.cancel();
    end();
}

bool FrameGrabber::start(WriteError* error) {
    QWidget* scene = m_window->scene()->widget();
    if (m_settings.view == VideoView::SceneAndPlots) {
        bool setAside = false;
        RecordedLayout layout = layoutFor(m_window, m_settings, &setAside);
        if (layout.fits() && setAside) {
            // The 3D view and the plots hold every plot only with the controls panel's width:
            // the panel steps aside while recording (it is not in the picture) and comes back.
            QDockWidget* controls = besideControls(m_window);
            m_controlsWidth = controls->width();
            m_controlsSetAside = true;
            controls->hide();
            QCoreApplication::sendPostedEvents(nullptr, QEvent::LayoutRequest);
        }
        if (layout.fits()) layout = shapeArea();
        if (!layout.fits()) {
            giveBackArea();
            giveBackControls();
            error->message = layoutRefusal(m_window, m_settings).toStdString();
            error->machine = false;
            return false;
        }
        if (!m_encoder.open(m_settings, m_window->centralWidget()->size(), error)) {
            giveBackArea();
            giveBackControls();
            return false;
        }
        applyLayout(layout);
    } else if (!m_encoder.open(m_settings, m_settings.view == VideoView::Scene ? scene->size() * scene->devicePixelRatioF() : m_window->size(),
                               error)) {
        return false;
    }
    const Snapshot& s = m_window->lastSnapshot();
    m_t0 = s.t;
    m_generation = s.generation;
    m_k = 0;
    m_last = m_settings.duration > 0 ? videoFrameCount(m_settings.duration, m_settings.fps, m_settings.speed) - 1 : -1;
    m_active = true;
    m_running = true;
    m_window->setDrawEveryFrame(true);
    connect(m_window, &MainWindow::frameShown, this, &FrameGrabber::onShown);
    m_window->simulation()->post([w = m_window->worker()] {
        w->setLockstep(true);
        w->play();
    });
    request();
    return true;
}

double FrameGrabber::nextFrameTime() const {
    return m_t0 + static_cast<double>(m_k) * m_settings.speed / static_cast<double>(m_settings.fps);
}

long FrameGrabber::frames() const { return m_encoder.frames(); }
qint64 FrameGrabber::bytes() const { return m_encoder.bytesWritten(); }
const WriteError& FrameGrabber::error() const { return m_encoder.error(); }

QString FrameGrabber::progressText() const {
    const bool pictures = m_settings.format == VideoFormat::PngSequence;
    const QString name = pictures ? QDir(m_settings.path).dirName() + "/" : QFileInfo(m_settings.path).fileName();
    const QString t = QLocale().toString(m_window->lastSnapshot().t, 'f', 2);
    // An MP4 or GIF has its size only once ffmpeg has finished it (while recording, its file
    // held 48 bytes); a folder of pictures grows with each.
    if (m_active && !pictures) return tr("%1: %2 frames, t = %3 s").arg(name).arg(frames()).arg(t);
    return tr("%1: %2 frames, %3, t = %4 s").arg(name).arg(frames()).arg(QLocale().formattedDataSize(bytes(), 1)).arg(t);
}

void FrameGrabber::request() {
    if (!m_active || m_requested || m_capturing || m_waitingForEncoder || !m_running) return;
    m_requested = true;
    const double t = nextFrameTime();
    m_window->simulation()->post([w = m_window->worker(), t] { w->stepTo(t); });
}

void FrameGrabber::onShown(const Snapshot& s) {
    if (!m_active || m_capturing) return;
    if (s.generation != m_generation) {  // reset, another preset or session: the video ends here
        stop();
        return;
    }
    m_running = s.running;
    const double target = nextFrameTime();
    const double tolerance = 1e-9 * std::max(1.0, std::abs(target));
    if (s.t >= target - tolerance) {
        capture();
        return;
    }
    if (s.status != RunStatus::Running) {  // the run stopped (lift-off): the video ends with it
        stop();
        return;
    }
    // Paused: frames resume when Play is pressed (the step, if posted, was not taken).
    if (!s.running) m_requested = false;
    request();
}

void FrameGrabber::capture() {
    m_capturing = true;
    m_requested = false;
    if (m_layout.textPixels > 0) fitPlots();
    QPointer<FrameGrabber> self(this);
    m_window->scene()->captureFrame([self](const QImage& scene) {
        if (!self || !self->m_active) return;
        self->m_capturing = false;
        if (!self->m_encoder.addFrame(compose(self->m_window, self->m_settings.view, scene))) return;  // finished follows
        ++self->m_k;
        emit self->progress();
        if (self->m_last >= 0 && self->m_k > self->m_last) {
            self->stop();
            return;
        }
        if (!self->m_encoder.readyForFrame()) {
            self->m_waitingForEncoder = true;
            return;
        }
        self->request();
    });
}

QImage FrameGrabber::compose(MainWindow* window, VideoView view, const QImage& scene) {
    QWidget* sceneWidget = window->scene()->widget();
    if (view == VideoView::Scene) return scene.isNull() ? sceneWidget->grab().toImage() : scene;
    QWidget* area = view == VideoView::Window ? static_cast<QWidget*>(window) : window->centralWidget();
    // A GL window container is one flat colour in a widget grab: the rendered frame goes there.
    QImage picture = area->grab().toImage().convertToFormat(QImage::Format_RGB32);
    if (!scene.isNull() && sceneWidget->isVisible()) {
        QPainter painter(&picture);
        painter.drawImage(QRect(sceneWidget->mapTo(area, QPoint(0, 0)), sceneWidget->size()), scene);
    }
    // Presentation's caption floats over the 3D view in a window of its own.
    if (const QLabel* caption = window->presentation()->caption(); caption->isVisible()) {
        QPainter painter(&picture);
        painter.drawImage(caption->mapToGlobal(QPoint(0, 0)) - area->mapToGlobal(QPoint(0, 0)),
                          const_cast<QLabel*>(caption)->grab().toImage());
    }
    return picture;
}

int FrameGrabber::shownPlots(MainWindow* window) {
    const PlotPanel* plots = window->plots();
    return static_cast<int>(plots->shownOnly().empty() ? plots->plots().size() : plots->shownOnly().size());
}

QDockWidget* FrameGrabber::besideControls(MainWindow* window) {
    auto* dock = window->findChild<QDockWidget*>("controls");
    return dock && dock->isVisible() && !dock->isFloating() ? dock : nullptr;
}

RecordedLayout FrameGrabber::shapeArea() {
    QWidget* area = m_window->centralWidget();
    auto* split = qobject_cast<QSplitter*>(area);
    if (!m_settings.size.isValid() || !split || split->count() != 2) return layoutFor(m_window, m_settings);
    const QSize room = area->size();
    const QSize shaped = m_settings.size.scaled(room, Qt::KeepAspectRatio);
    const RecordedLayout layout = layoutIn(shaped, m_settings, shownPlots(m_window));
    if (shaped == room || !layout.fits()) return layoutFor(m_window, m_settings);
    // A splitter takes its largest size from its two sides (QSplitter sets its own maximum).
    m_shaped = true;
    m_splitSizes = split->sizes();  // the window's own, put back at the end
    for (int i = 0; i < 2; ++i) m_sideMaximum[i] = split->widget(i)->maximumSize();
    split->widget(0)->setMaximumSize(layout.sceneWidth, shaped.height());
    split->widget(1)->setMaximumSize(shaped.width() - layout.sceneWidth - split->handleWidth(), shaped.height());
    QCoreApplication::sendPostedEvents(nullptr, QEvent::LayoutRequest);
    return layoutFor(m_window, m_settings);  // of the area as it is now
}

void FrameGrabber::giveBackArea() {
    if (!m_shaped) return;
    m_shaped = false;
    if (auto* split = qobject_cast<QSplitter*>(m_window->centralWidget()); split && split->count() == 2)
        for (int i = 0; i < 2; ++i) split->widget(i)->setMaximumSize(m_sideMaximum[i]);
}

namespace {

// The tick labels up an axis apart: a label's height from one to the next at least.
bool ticksApart(const QCPAxis* axis, const QCustomPlot* plot) {
    int ticks = 0;
    for (double v : axis->tickVector()) ticks += axis->range().contains(v);
    return (ticks - 1) * QFontMetrics(axis->tickLabelFont()).height() <= plot->axisRect()->height();
}

}  // namespace

void FrameGrabber::fitPlots() {
    const auto& plots = m_window->plots()->plots();
    m_fittedSizes.resize(plots.size());
    for (std::size_t k = 0; k < plots.size(); ++k) {
        QCustomPlot* plot = plots[k];
        if (!plot->isVisible()) continue;
        if (plot->size() != m_fittedSizes[k]) {
            m_fittedSizes[k] = plot->size();
            fitLegend(plot, plot->width() - 8);
            plot->replot(QCustomPlot::rpImmediateRefresh);
        }
        // A right axis's label longer than the side is high ran past it into the legend ("friction
        // use" up 80 px); the legend names that axis ("use |friction| / μλΦ (right)"), so it goes.
        if (plot->yAxis2->visible() && k < m_looks.size()) {
            const bool fits = QFontMetrics(plot->yAxis2->labelFont()).horizontalAdvance(m_looks[k].y2Text) <= plot->axisRect()->height();
            if (plot->yAxis2->label() != (fits ? m_looks[k].y2Text : QString())) {
                plot->yAxis2->setLabel(fits ? m_looks[k].y2Text : QString());
                plot->replot(QCustomPlot::rpImmediateRefresh);
            }
        }
        // Fewer ticks up a side too low for them (the friction use's 0, 0.25, ... 1 ran
        // together), looked at each frame: the plots' ranges move as the run goes on.
        for (QCPAxis* axis : {plot->yAxis, plot->yAxis2})
            for (int count = axis->ticker()->tickCount(); axis->visible() && count > 1 && !ticksApart(axis, plot); --count) {
                axis->ticker()->setTickCount(count - 1);
                plot->replot(QCustomPlot::rpImmediateRefresh);
            }
    }
}

void FrameGrabber::giveBackControls() {
    if (!m_controlsSetAside) return;
    m_controlsSetAside = false;
    if (auto* dock = m_window->findChild<QDockWidget*>("controls")) {
        dock->show();
        m_window->resizeDocks({dock}, {m_controlsWidth}, Qt::Horizontal);
    }
}

RecordedLayout FrameGrabber::layoutFor(MainWindow* window, const VideoSettings& settings, bool* setAside) {
    const QSize area = window->centralWidget()->size();
    const RecordedLayout layout = layoutIn(area, settings, shownPlots(window));
    if (setAside) *setAside = false;
    const QDockWidget* controls = besideControls(window);
    if (layout.fits() || !setAside || !controls) return layout;
    // The area with the panel's width (and the separator beside it) added.
    const int separator = window->style()->pixelMetric(QStyle::PM_DockWidgetSeparatorExtent, nullptr, window);
    const RecordedLayout wider = layoutIn(QSize(area.width() + controls->width() + separator, area.height()), settings, shownPlots(window));
    *setAside = wider.fits();
    return wider.fits() ? wider : layout;
}

RecordedLayout FrameGrabber::layoutIn(QSize area, const VideoSettings& settings, int plots) {
    const QSize frame = settings.size.isValid() ? settings.size : QSize(area.width() & ~1, area.height() & ~1);
    // The encoder scales the area to fit the frame: text of the frame's share there is this
    // much larger or smaller in the area.
    const double scale = std::min(static_cast<double>(frame.width()) / area.width(),
                                  static_cast<double>(frame.height()) / area.height());
    const int framePixels = recordedTextPixels(frame.height());
    RecordedLayout layout = recordedLayout(frame.width(), frame.height(), framePixels, plots);
    if (!layout.fits()) return layout;  // the frame itself cannot hold the plots
    // The area's text, scaled to the frame, at least 2 % of its height (not of framePixels, a
    // whole pixel more: an odd area scaled to its even frame would ask a pixel more for nothing).
    const double wanted = std::max<double>(kRecordedTextMinimum, kRecordedTextShare * frame.height());
    const int areaPixels = static_cast<int>(std::ceil(wanted / scale - 1e-9));
    return recordedLayout(area.width(), area.height(), areaPixels, plots);
}

QString FrameGrabber::layoutRefusal(MainWindow* window, const VideoSettings& settings) {
    bool setAside = false;
    if (layoutFor(window, settings, &setAside).fits()) return {};
    const QSize area = window->centralWidget()->size();
    const QSize frame = settings.size.isValid() ? settings.size : QSize(area.width() & ~1, area.height() & ~1);
    const int plots = shownPlots(window);
    if (recordedLayout(frame.width(), frame.height(), plots).fits())
        return tr("the window's 3D view and plots (%1x%2) cannot hold every plot whole with the text a %3x%4 frame "
                  "needs (2 % of its height): make the window larger, or choose a smaller size")
            .arg(area.width())
            .arg(area.height())
            .arg(frame.width())
            .arg(frame.height());
    const ProposedSize p = proposedRecordedSize(frame.width(), frame.height(), plots);
    return tr("%1x%2 is too small for the 3D view with the plots: the smallest that holds every plot whole, with its "
              "text 2 % of the frame's height, is %3x%4 (or record the 3D view alone)")
        .arg(frame.width())
        .arg(frame.height())
        .arg(p.width)
        .arg(p.height);
}

void FrameGrabber::applyLayout(const RecordedLayout& layout) {
    m_layout = layout;
    m_window->presentation()->holdPlotText(true);
    PlotPanel* panel = m_window->plots();
    auto* split = qobject_cast<QSplitter*>(m_window->centralWidget());
    auto* scroll = panel->findChild<QScrollArea*>();
    m_looks.clear();
    for (QCustomPlot* plot : panel->plots()) {
        PlotLook look;
        if (auto* title = qobject_cast<QCPTextElement*>(plot->plotLayout()->element(0, 0))) look.title = title->font();
        look.xLabel = plot->xAxis->labelFont();
        look.yLabel = plot->yAxis->labelFont();
        look.xTicks = plot->xAxis->tickLabelFont();
        look.yTicks = plot->yAxis->tickLabelFont();
        look.legend = plot->legend->font();
        look.y2Label = plot->yAxis2->labelFont();
        look.y2Text = plot->yAxis2->label();
        look.y2Ticks = plot->yAxis2->tickLabelFont();
        look.minimum = plot->minimumSize();
        look.xTickCount = plot->xAxis->ticker()->tickCount();
        look.yTickCount = plot->yAxis->ticker()->tickCount();
        look.y2TickCount = plot->yAxis2->ticker()->tickCount();
        look.legendWrap = plot->legend->wrap();
        m_looks.push_back(look);

        const auto sized = [&](QFont font) {
            font.setPixelSize(layout.textPixels);
            return font;
        };
        if (auto* title = qobject_cast<QCPTextElement*>(plot->plotLayout()->element(0, 0))) title->setFont(sized(look.title));
        plot->xAxis->setLabelFont(sized(look.xLabel));
        plot->yAxis->setLabelFont(sized(look.yLabel));
        plot->xAxis->setTickLabelFont(sized(look.xTicks));
        plot->yAxis->setTickLabelFont(sized(look.yTicks));
        plot->legend->setFont(sized(look.legend));
        plot->yAxis2->setLabelFont(sized(look.y2Label));  // the friction use, right of the contact forces
        plot->yAxis2->setTickLabelFont(sized(look.y2Ticks));
        // Large text takes the ticks' room: fewer of them (QCustomPlot does not thin them itself).
        plot->xAxis->ticker()->setTickCount(4);
        plot->yAxis->ticker()->setTickCount(3);
        plot->yAxis2->ticker()->setTickCount(3);
        // The grid gives each plot its cell, which holds it (recordedlayout.h); a minimum of 0
        // would fall back on QCustomPlot's own hint, taller than a cell.
        plot->setMinimumSize(1, 1);
        plot->replot();
    }
    // The bar above the plots, the timeline and the key under the 3D view at the plots' text.
    m_texts.clear();
    std::vector<QWidget*> texts{panel->toolbar(), m_window->timeline()};
    if (auto* key = m_window->findChild<SceneKey*>()) texts.push_back(key);
    for (QWidget* widget : texts) {
        m_texts.emplace_back(widget, widget->font());
        QFont font = widget->font();
        font.setPixelSize(layout.textPixels);
        widget->setFont(font);
    }
    m_only = panel->shownOnly();
    m_onlyColumns = panel->shownOnlyColumns();
    std::vector<std::size_t> shown = m_only;
    if (shown.empty())
        for (std::size_t k = 0; k < panel->plots().size(); ++k) shown.push_back(k);
    panel->showOnly(shown, layout.columns);
    if (scroll) {
        m_scrollPolicy = scroll->verticalScrollBarPolicy();
        scroll->setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    }
    if (split && split->count() == 2) {
        if (!m_shaped) m_splitSizes = split->sizes();
        const int total = m_splitSizes.value(0) + m_splitSizes.value(1);
        split->setSizes({layout.sceneWidth, total - layout.sceneWidth});
    }
    QCoreApplication::sendPostedEvents(nullptr, QEvent::LayoutRequest);
    // Each legend inside its cell at the recorded text (a row of four entries ran past it) and
    // the tick labels apart, again before each frame wherever a plot's size has changed since.
    m_fittedSizes.clear();
    fitPlots();
}

void FrameGrabber::restoreLayout() {
    if (m_layout.textPixels == 0) return;
    m_layout = {};
    m_window->presentation()->holdPlotText(false);
    PlotPanel* panel = m_window->plots();
    for (std::size_t k = 0; k < panel->plots().size() && k < m_looks.size(); ++k) {
        QCustomPlot* plot = panel->plots()[k];
        const PlotLook& look = m_looks[k];
        if (auto* title = qobject_cast<QCPTextElement*>(plot->plotLayout()->element(0, 0))) title->setFont(look.title);
        plot->xAxis->setLabelFont(look.xLabel);
        plot->yAxis->setLabelFont(look.yLabel);
        plot->xAxis->setTickLabelFont(look.xTicks);
        plot->yAxis->setTickLabelFont(look.yTicks);
        plot->legend->setFont(look.legend);
        plot->yAxis2->setLabelFont(look.y2Label);
        plot->yAxis2->setLabel(look.y2Text);
        plot->yAxis2->setTickLabelFont(look.y2Ticks);
        plot->xAxis->ticker()->setTickCount(look.xTickCount);
        plot->yAxis->ticker()->setTickCount(look.yTickCount);
        plot->yAxis2->ticker()->setTickCount(look.y2TickCount);
        plot->setMinimumSize(look.minimum);
        plot->legend->setWrap(look.legendWrap);
        plot->legend->setFillOrder(QCPLayoutGrid::foColumnsFirst, true);
        plot->replot();
    }
    for (auto& [widget, font] : m_texts) widget->setFont(font);
    m_texts.clear();
    panel->showOnly(m_only, m_onlyColumns);
    if (auto* scroll = panel->findChild<QScrollArea*>())
        scroll->setVerticalScrollBarPolicy(static_cast<Qt::ScrollBarPolicy>(m_scrollPolicy));
    if (auto* split = qobject_cast<QSplitter*>(m_window->centralWidget()); split && !m_splitSizes.isEmpty())
        split->setSizes(m_splitSizes);
}

void FrameGrabber::stop() {
    if (!m_active) return;
    m_active = false;
    m_encoder.finish();
}

void FrameGrabber::end() {
    m_active = false;
    if (m_ended) return;
    m_ended = true;
    disconnect(m_window, &MainWindow::frameShown, this, &FrameGrabber::onShown);
    m_window->setDrawEveryFrame(false);
    giveBackArea();  // first: the splitter takes back its own sizes only without the frame's shape
    restoreLayout();
    giveBackControls();
    m_window->simulation()->post([w = m_window->worker()] {
        w->pause();
        w->setLockstep(false);
    });
}

}  // namespace gyro::ui
