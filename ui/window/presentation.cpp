#include "presentation.h"

#include "ui/plots/plotpanel.h"
#include "ui/widgets/parameterpanel.h"
#include "ui/widgets/statusmessage.h"

#include <qcustomplot.h>

#include <QAction>
#include <QDockWidget>
#include <QFontInfo>
#include <QFontMetrics>
#include <QKeySequence>
#include <QLabel>
#include <QLayout>
#include <QMainWindow>
#include <QMenu>
#include <QCoreApplication>
#include <QMenuBar>
#include <QPointer>
#include <QProxyStyle>
#include <QScreen>
#include <QScrollArea>
#include <QScrollBar>
#include <QSplitter>
#include <QStatusBar>
#include <QTimer>
#include <QToolTip>

#include <algorithm>
#include <cmath>

namespace gyro::ui {

namespace {

QCPTextElement* titleOf(QCustomPlot* plot) {
    return qobject_cast<QCPTextElement*>(plot->plotLayout()->element(0, 0));
}

// f times a font's size, in the unit the font was given in.
QFont scaledFont(QFont font, double f) {
    if (font.pointSizeF() > 0) font.setPointSizeF(font.pointSizeF() * f);
    else font.setPixelSize(std::max(1, static_cast<int>(std::lround(font.pixelSize() * f))));
    return font;
}

// Menu items as wide as the style draws them: Fusion draws an item's check column 0.79 of its
// height wide but sizes the item for a 21 px column, so at presentation's 30 px text the widest
// item lost 14 px and was cut in its middle ("New user plot (any column aga...t any other...)").
class MenuItemRoom final : public QProxyStyle {
public:
    QSize sizeFromContents(ContentsType type, const QStyleOption* option, const QSize& size, const QWidget* widget) const override {
        QSize s = QProxyStyle::sizeFromContents(type, option, size, widget);
        if (type == CT_MenuItem) s.rwidth() += std::max(0, static_cast<int>(std::lround(0.8 * s.height())) - 21);
        return s;
    }
};

QFont pixelFont(QFont font, int pixels) {
    font.setPixelSize(pixels);
    return font;
}

}  // namespace

Presentation::Presentation(QMainWindow* window, QDockWidget* controls, PlotPanel* plots, std::vector<QWidget*> scaled,
                           std::vector<QWidget*> detail)
    : QObject(window), m_window(window), m_controls(controls), m_plots(plots), m_scaled(std::move(scaled)),
      m_detail(std::move(detail)) {
    // What else the hall sees: the plots' bar (window length, freeze) and the controls panel
    // that F9 brings over the presentation. The menus join once they are made (remember()).
    m_scaled.push_back(m_plots->toolbar());
    m_scaled.push_back(m_controls);
    // The status line's messages end before its labels (at 30 px they ran into them).
    StatusMessageDrawing::install(m_window->statusBar());
    // A window of its own over the main window: the 3D view is a native GL window, which covers
    // any child widget drawn over it on the screen.
    m_caption = new QLabel(m_window, Qt::ToolTip | Qt::FramelessWindowHint | Qt::WindowDoesNotAcceptFocus);
    m_caption->setAttribute(Qt::WA_ShowWithoutActivating);
    m_caption->setObjectName("presentation-caption");
    m_caption->setStyleSheet("QLabel { background: rgba(20, 20, 30, 215); color: white; padding: 6px 14px; border-radius: 6px; }");
    m_caption->setAttribute(Qt::WA_TransparentForMouseEvents);
    m_caption->hide();
    m_captionTimer = new QTimer(this);
    m_captionTimer->setSingleShot(true);
    connect(m_captionTimer, &QTimer::timeout, m_caption, &QWidget::hide);
    if (auto* panel = m_controls->findChild<ParameterPanel*>())
        connect(panel, &ParameterPanel::changeMade, this, &Presentation::showCaption);
}

void Presentation::showCaption(const QString& text) {
    if (!m_presenting) return;
    m_caption->setText(text);
    QFont font = m_caption->font();
    font.setPixelSize(static_cast<int>(std::lround(textPixels() * 1.2)));
    font.setBold(true);
    m_caption->setFont(font);
    placeCaption();
    m_caption->show();
    m_caption->raise();
    m_captionTimer->start(kCaptionMs);
}

// At the top of the 3D view (the central widget's first part), centred on it.
void Presentation::placeCaption() {
    m_caption->adjustSize();
    QWidget* view = m_window->centralWidget();
    if (auto* split = qobject_cast<QSplitter*>(view); split && split->count() > 0) view = split->widget(0);
    if (!view) return;
    const int width = std::min(m_caption->width(), view->width() - 16);
    m_caption->resize(width, m_caption->height());
    m_caption->move(view->mapToGlobal(QPoint((view->width() - width) / 2, 12)));
}

// Presenting, the controls panel is as wide as its rows need at the projector's text (the
// desktop's width cut its boxes and buttons and showed a horizontal scroll bar), at most half
// the window. Measured once the layouts have taken the new fonts (a hidden panel's have not).
void Presentation::fitControls() {
    auto* scroll = qobject_cast<QScrollArea*>(m_controls->widget());
    if (!scroll || !scroll->widget()) return;
    QTimer::singleShot(0, this, [this, scroll] {
        if (!m_presenting || !m_controls->isVisible()) return;
        QWidget* rows = scroll->widget();
        for (QLayout* layout : rows->findChildren<QLayout*>()) layout->invalidate();
        rows->layout()->activate();
        const int inside = rows->minimumSizeHint().width() + scroll->verticalScrollBar()->sizeHint().width() + 2 * scroll->frameWidth();
        const int width = std::min(inside, m_window->width() / 2);
        scroll->setMinimumWidth(width);
        m_window->resizeDocks({m_controls}, {width + m_controls->width() - scroll->width()}, Qt::Horizontal);
    });
}

// Back to the desktop's panel: its own least width and the width it had before presenting.
void Presentation::restoreControls() {
    auto* scroll = qobject_cast<QScrollArea*>(m_controls->widget());
    if (!scroll || m_scrollMinimum < 0) return;
    scroll->setMinimumWidth(m_scrollMinimum);
    const int width = m_controlsWidth;
    m_window->resizeDocks({m_controls}, {width}, Qt::Horizontal);
    // Once more after the window has its normal geometry back (which lays the docks out anew).
    QTimer::singleShot(150, this, [this, width] {
        if (!m_presenting) m_window->resizeDocks({m_controls}, {width}, Qt::Horizontal);
    });
}

void Presentation::addActions(QMenu* view) {
    view->addSeparator();
    m_presentAction = view->addAction(tr("Presentation"), this, [this](bool on) { setPresenting(on); });
    m_presentAction->setObjectName("presentation");
    m_presentAction->setCheckable(true);
    m_presentAction->setShortcut(Qt::Key_F11);
    m_presentAction->setToolTip(tr("Full screen for a projector: large text and lines, the chosen plots (F11, Escape leaves)"));
    QAction* controls = view->addAction(tr("Show the Controls Panel"), this, [this] {
        m_controls->setVisible(!m_controls->isVisible());
        if (m_presenting && m_controls->isVisible()) fitControls();
    });
    controls->setObjectName("show-controls");
    controls->setShortcut(Qt::Key_F9);
    // Ticked while the panel shows (its words had stayed "Show" with the panel shown).
    controls->setCheckable(true);
    controls->setChecked(!m_controls->isHidden());
    connect(m_controls, &QDockWidget::visibilityChanged, controls, [this, controls] { controls->setChecked(!m_controls->isHidden()); });
    QMenu* chosen = view->addMenu(tr("Plots in Presentation"));
    const auto& plots = m_plots->plots();
    for (std::size_t i = 0; i < plots.size(); ++i) {
        QCPTextElement* title = titleOf(plots[i]);
        QAction* a = chosen->addAction(title ? title->text() : tr("plot %1").arg(i + 1));
        a->setCheckable(true);
        connect(a, &QAction::triggered, this, [this, i](bool on) {
            std::vector<std::size_t> next = m_presented;
            next.erase(std::remove(next.begin(), next.end(), i), next.end());
            if (on) next.push_back(i);
            if (next.size() > 4) next.erase(next.begin());  // one, two or four: the oldest choice goes
            if (next.empty()) next.push_back(i);           // at least one
            setPresentedPlots(next);
        });
        m_plotActions.push_back(a);
    }
    setPresentedPlots(m_presented);
    QAction* larger = view->addAction(tr("Larger Text and Lines"), this, [this] { zoomBy(1); });
    larger->setObjectName("zoom-in");
    // Ctrl + as the platform spells it, and Ctrl = (the same key without Shift), each once.
    QList<QKeySequence> in = QKeySequence::keyBindings(QKeySequence::ZoomIn);
    if (!in.contains(QKeySequence(Qt::CTRL | Qt::Key_Equal))) in.append(QKeySequence(Qt::CTRL | Qt::Key_Equal));
    larger->setShortcuts(in);
    QAction* smaller = view->addAction(tr("Smaller Text and Lines"), this, [this] { zoomBy(-1); });
    smaller->setObjectName("zoom-out");
    smaller->setShortcuts(QKeySequence::ZoomOut);
    QAction* normal = view->addAction(tr("Normal Text Size"), this, [this] { setZoom(1); });
    normal->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_0));
    // Escape leaves presentation; it is the window's only while presenting.
    m_leaveAction = new QAction(tr("Leave Presentation"), m_window);
    m_leaveAction->setShortcut(Qt::Key_Escape);
    m_leaveAction->setEnabled(false);
    connect(m_leaveAction, &QAction::triggered, this, [this] { setPresenting(false); });
    m_window->addAction(m_leaveAction);
}

double Presentation::screenScale() const {
    const QScreen* screen = m_window->screen();
    return screen ? screen->geometry().height() / 1080.0 : 1.0;
}

int Presentation::textPixels() const {
    // Larger than 48 px (at 1080) the plots of a 1080p screen have no room left for their data.
    const double px = std::min(kPresentationTextAt1080 * m_zoom, 48.0) * screenScale();
    return std::max(8, static_cast<int>(std::lround(px)));
}

void Presentation::setPresentedPlots(const std::vector<std::size_t>& plots) {
    std::vector<std::size_t> chosen;
    for (std::size_t i : plots)
        if (i < m_plots->plots().size() && chosen.size() < 4) chosen.push_back(i);
    m_presented = chosen;
    for (std::size_t i = 0; i < m_plotActions.size(); ++i)
        m_plotActions[i]->setChecked(std::find(m_presented.begin(), m_presented.end(), i) != m_presented.end());
    if (!m_presenting) return;
    m_plots->showOnly(m_presented, m_presented.size() <= 2 ? 1 : 2);
    apply();  // four plots take smaller titles; each title and legend fitted to its new width
}

bool Presentation::coversTheScreen() const {
    const QScreen* screen = m_window->screen();
    return screen == nullptr || (m_window->geometry() == screen->geometry() && m_window->frameGeometry() == screen->geometry());
}

void Presentation::setPresenting(bool on) {
    if (on == m_presenting) return;
    remember();
    m_presenting = on;
    if (m_presentAction) m_presentAction->setChecked(on);
    if (m_leaveAction) m_leaveAction->setEnabled(on);
    if (on) {
        m_controlsWereVisible = m_controls->isVisible();
        m_controlsWidth = m_controls->width();
        if (auto* scroll = qobject_cast<QScrollArea*>(m_controls->widget())) m_scrollMinimum = scroll->minimumWidth();
        m_wasMaximized = m_window->isMaximized();
        m_geometry = m_window->geometry();
        m_controls->hide();
        for (QWidget* w : m_detail) w->hide();
        m_plots->showOnly(m_presented, m_presented.size() <= 2 ? 1 : 2);
        m_window->showFullScreen();
        // A window manager that has not taken the full-screen request after a quarter second
        // is asked once more; without one, the screen's size is set. Set at once, it could come
        // before openbox took the request: the window kept its title bar and sat 20 px low, its
        // bottom off the screen (seen once by a tester after moving the window).
        QTimer::singleShot(250, this, [this] {
            if (!m_presenting || coversTheScreen()) return;
            m_window->showFullScreen();
            QTimer::singleShot(250, this, [this] {
                if (m_presenting && !coversTheScreen()) m_window->setGeometry(m_window->screen()->geometry());
            });
        });
        // Half the screen for the 3D view, half for the plots, once the window has its size.
        if (auto* split = qobject_cast<QSplitter*>(m_window->centralWidget())) {
            m_splitSizes = split->sizes();
            QTimer::singleShot(150, split, [this, split] {
                if (!m_presenting || split->count() != 2) return;
                const int total = split->sizes().value(0) + split->sizes().value(1);
                split->setSizes({total / 2, total - total / 2});
            });
        }
    } else {
        m_plots->showOnly({}, 0);
        for (QWidget* w : m_detail) w->show();
        m_controls->setVisible(m_controlsWereVisible);
        if (m_wasMaximized) m_window->showMaximized();
        else m_window->showNormal();
        if (!m_wasMaximized) m_window->setGeometry(m_geometry);
        if (auto* split = qobject_cast<QSplitter*>(m_window->centralWidget()); split && !m_splitSizes.isEmpty())
            split->setSizes(m_splitSizes);
    }
    apply();
    if (!on) restoreControls();
    // Once more with the desktop's text in force: set while the projector's text still held the
    // window's least size, the width came back larger (1084 px where it had been 1026).
    if (!on && !m_wasMaximized)
        QTimer::singleShot(200, this, [this] {
            if (!m_presenting) m_window->setGeometry(m_geometry);
        });
}

void Presentation::adopt(QWidget* window) {
    m_scaled.push_back(window);
    if (m_looks.empty()) return;  // its font is remembered with the others' when first needed
    m_scaledFonts.push_back(window->font());
    if (m_presenting || m_zoom != 1) apply();
}

void Presentation::zoomBy(int steps) { setZoom(m_zoom * std::pow(kZoomStep, steps)); }

void Presentation::setZoom(double zoom) {
    remember();
    m_zoom = std::clamp(zoom, kMinZoom, kMaxZoom);
    if (std::abs(m_zoom - 1) < 1e-9) m_zoom = 1;
    apply();
}

void Presentation::remember() {
    if (!m_looks.empty()) return;
    // The menu bar and its menus (windows of their own: a font does not pass on to them).
    m_scaled.push_back(m_window->menuBar());
    // One style for every window's menus, the application's own (a style must outlive its widgets).
    static QPointer<QStyle> menuStyle;
    if (!menuStyle) {
        menuStyle = new MenuItemRoom;
        menuStyle->setParent(QCoreApplication::instance());
    }
    for (QMenu* menu : m_window->findChildren<QMenu*>()) {
        m_scaled.push_back(menu);
        menu->setStyle(menuStyle);
    }
    for (QCustomPlot* plot : m_plots->plots()) {
        plot->installEventFilter(this);
        PlotLook look;
        if (QCPTextElement* title = titleOf(plot)) look.title = title->font();
        look.xLabel = plot->xAxis->labelFont();
        look.yLabel = plot->yAxis->labelFont();
        look.xTicks = plot->xAxis->tickLabelFont();
        look.yTicks = plot->yAxis->tickLabelFont();
        look.legend = plot->legend->font();
        for (int i = 0; i < plot->plottableCount(); ++i) look.pens.push_back(plot->plottable(i)->pen().widthF());
        m_looks.push_back(look);
    }
    for (QWidget* w : m_scaled) m_scaledFonts.push_back(w->font());
    m_tooltipFont = QToolTip::font();
}

// Titles and legends inside their plots at any size of text: a title wider than its plot gets
// a smaller font, a legend wider than it fewer entries a row (three at most, as styleAxes has).
void Presentation::fitPlotText() {
    if (m_plotTextHeld) return;
    const auto& plots = m_plots->plots();
    for (std::size_t k = 0; k < plots.size(); ++k)
        if (plots[k]->isVisible()) fitPlotText(plots[k], k);
}

// From the size apply() gave the title, not from the last fitted one: the text is the same
// whichever way the plot came to its width (F9's panel shown and hidden, a maximised window).
void Presentation::fitPlotText(QCustomPlot* plot, std::size_t k) {
    const int width = plot->width() - 8;
    if (QCPTextElement* title = titleOf(plot)) {
        QFont font = k < m_titleFonts.size() ? m_titleFonts[k] : title->font();
        int size = QFontInfo(font).pixelSize();
        while (size > 8 && QFontMetrics(font).horizontalAdvance(title->text()) > width) font.setPixelSize(--size);
        if (font != title->font()) title->setFont(font);
    }
    if (k < m_legendFonts.size() && plot->legend->font() != m_legendFonts[k]) plot->legend->setFont(m_legendFonts[k]);
    // As many ticks along x as labels as wide as "-0.25" fit with a label's width between them
    // (a narrow plot beside F9's panel ran them together, "02.57.510"), at most what apply() chose.
    if (k < m_tickCounts.size()) {
        const int label = QFontMetrics(plot->xAxis->tickLabelFont()).horizontalAdvance(QStringLiteral("-0.25"));
        const int fit = std::max(2, plot->axisRect()->width() / std::max(1, 2 * label));
        const int count = std::min(m_tickCounts[k], fit);
        if (plot->xAxis->ticker()->tickCount() != count) plot->xAxis->ticker()->setTickCount(count);
    }
    fitLegend(plot, width);
    plot->replot(QCustomPlot::rpQueuedReplot);
}

bool Presentation::eventFilter(QObject* watched, QEvent* event) {
    if (event->type() == QEvent::Resize && !m_plotTextHeld) {
        const auto& plots = m_plots->plots();
        for (std::size_t k = 0; k < plots.size(); ++k)
            if (plots[k] == watched) fitPlotText(plots[k], k);
    }
    return QObject::eventFilter(watched, event);
}

void Presentation::apply() {
    const int px = textPixels();
    const double lineScale = m_presenting ? 2.0 * screenScale() * std::min(m_zoom, 1.6) : m_zoom;
    // Text for the mode: the projector's size, or the window's own fonts times the zoom.
    const auto text = [&](const QFont& normal, double relative = 1.0) {
        return m_presenting ? pixelFont(normal, std::max(8, static_cast<int>(std::lround(px * relative))))
                            : scaledFont(normal, m_zoom);
    };
    const auto& plots = m_plots->plots();
    for (std::size_t k = 0; k < plots.size() && k < m_looks.size(); ++k) {
        QCustomPlot* plot = plots[k];
        const PlotLook& look = m_looks[k];
        // Four plots share half a screen: smaller titles, fewer ticks (QCustomPlot does not
        // thin them for the font's size).
        const bool four = m_presented.size() > 2;
        if (QCPTextElement* title = titleOf(plot)) {
            title->setFont(text(look.title, four ? 0.8 : 1.1));
            if (m_titleFonts.size() <= k) m_titleFonts.resize(k + 1);
            m_titleFonts[k] = title->font();
        }
        if (m_tickCounts.size() <= k) m_tickCounts.resize(k + 1);
        m_tickCounts[k] = m_presenting ? (four ? 3 : 4) : 5;
        for (QCPAxis* axis : {plot->xAxis, plot->yAxis}) axis->ticker()->setTickCount(m_tickCounts[k]);
        plot->xAxis->setLabelFont(text(look.xLabel));
        plot->yAxis->setLabelFont(text(look.yLabel));
        plot->yAxis2->setLabelFont(text(look.yLabel));
        plot->xAxis->setTickLabelFont(text(look.xTicks));
        plot->yAxis->setTickLabelFont(text(look.yTicks));
        plot->yAxis2->setTickLabelFont(text(look.yTicks));
        plot->legend->setFont(text(look.legend));
        if (m_legendFonts.size() <= k) m_legendFonts.resize(k + 1);
        m_legendFonts[k] = plot->legend->font();
        const double iconScale = m_presenting ? px / 12.0 : m_zoom;
        plot->legend->setIconSize(static_cast<int>(18 * iconScale), static_cast<int>(8 * iconScale));
        for (int i = 0; i < plot->plottableCount() && i < static_cast<int>(look.pens.size()); ++i) {
            QPen pen = plot->plottable(i)->pen();
            const double width = look.pens[static_cast<std::size_t>(i)] * lineScale;
            pen.setWidthF(m_presenting ? std::max(3.0, width) : width);
            plot->plottable(i)->setPen(pen);
        }
        for (QCPAxis* axis : {plot->xAxis, plot->yAxis, plot->yAxis2}) {
            QPen pen = axis->basePen();
            pen.setWidthF(m_presenting ? std::max(2.0, lineScale) : m_zoom);
            axis->setBasePen(pen);
        }
        plot->replot();
    }
    for (std::size_t i = 0; i < m_scaled.size() && i < m_scaledFonts.size(); ++i) m_scaled[i]->setFont(text(m_scaledFonts[i]));
    // Tooltips too: the whole text of a cut read-out on the status line had been 10 px high.
    QToolTip::setFont(text(m_tooltipFont));
    // The status line's labels apart by half a line's height: at 30 px they read as one
    // ("t = 0.00 spaused (speed 1x)").
    const int apart = m_presenting ? px / 2 : 0;
    for (QWidget* label : m_window->statusBar()->findChildren<QWidget*>(QString(), Qt::FindDirectChildrenOnly))
        if (!label->inherits("QSizeGrip")) label->setContentsMargins(apart, 0, apart, 0);
    fitPlotText();
    QTimer::singleShot(250, this, [this] { fitPlotText(); });  // once the layout has given the plots their widths
    if (!m_presenting) m_caption->hide();
    if (m_presenting && m_controls->isVisible()) fitControls();  // a zoom step: the panel's rows grow too
    emit lineScaleChanged(lineScale);
}

}  // namespace gyro::ui
