#include "statusmessage.h"

#include <QEvent>
#include <QFontMetrics>
#include <QPainter>
#include <QStatusBar>
#include <QStyle>
#include <QStyleOption>
#include <QTextLayout>

#include <algorithm>

namespace gyro::ui {

namespace {

constexpr int kLeft = 6;  // px: where QStatusBar starts a message

}  // namespace

StatusMessageDrawing* StatusMessageDrawing::install(QStatusBar* bar) {
    if (auto* existing = bar->findChild<StatusMessageDrawing*>(QString(), Qt::FindDirectChildrenOnly)) return existing;
    return new StatusMessageDrawing(bar);
}

StatusMessageDrawing::StatusMessageDrawing(QStatusBar* bar) : QObject(bar), m_bar(bar) {
    bar->installEventFilter(this);
    bar->setToolTip(bar->currentMessage());
    connect(bar, &QStatusBar::messageChanged, this, [this](const QString& message) {
        m_bar->setToolTip(message);
        m_bar->update();
    });
}

int StatusMessageDrawing::gap() const { return std::max(12, QFontMetrics(m_bar->font()).horizontalAdvance(QStringLiteral("MM"))); }

int StatusMessageDrawing::messageRight() const {
    int right = m_bar->width() - 4;
    // The permanent labels are the bar's visible direct children right of the message's start.
    for (QWidget* child : m_bar->findChildren<QWidget*>(QString(), Qt::FindDirectChildrenOnly))
        if (child->isVisible() && child->x() > 4 && !child->isWindow()) right = std::min(right, child->x() - gap());
    return right;
}

QStringList StatusMessageDrawing::shownLines() const {
    const QString message = m_bar->currentMessage();
    if (message.isEmpty()) return {};
    const QFontMetrics metrics(m_bar->font());
    const int room = std::max(0, messageRight() - kLeft);
    // As many lines as the bar's height holds (two beside the window's two-line read-out of
    // the gyro), the words wrapped at the room's width; the last line cut with an ellipsis.
    const int lines = std::max(1, m_bar->height() / metrics.lineSpacing());
    QTextLayout layout(message, m_bar->font());
    QTextOption option;
    option.setWrapMode(QTextOption::WrapAtWordBoundaryOrAnywhere);
    layout.setTextOption(option);
    layout.beginLayout();
    QStringList shown;
    while (static_cast<int>(shown.size()) < lines - 1) {
        QTextLine line = layout.createLine();
        if (!line.isValid()) break;
        line.setLineWidth(room);
        shown << message.mid(line.textStart(), line.textLength()).trimmed();
    }
    layout.endLayout();
    int start = 0;  // where the text of the lines so far ends
    for (int i = 0; i < layout.lineCount() && i < static_cast<int>(shown.size()); ++i)
        start = layout.lineAt(i).textStart() + layout.lineAt(i).textLength();
    const QString rest = message.mid(start).trimmed();
    if (!rest.isEmpty()) shown << metrics.elidedText(rest, Qt::ElideRight, room);
    return shown;
}

QString StatusMessageDrawing::shownText() const { return shownLines().join(QLatin1Char('\n')); }

bool StatusMessageDrawing::eventFilter(QObject* watched, QEvent* event) {
    if (watched != m_bar || event->type() != QEvent::Paint || m_bar->currentMessage().isEmpty()) return false;
    // As QStatusBar paints itself with a message (its panel, the permanent labels' frames, the
    // text in the window's text colour, vertically centred), the text within the room left.
    QPainter painter(m_bar);
    QStyleOption panel;
    panel.initFrom(m_bar);
    m_bar->style()->drawPrimitive(QStyle::PE_PanelStatusBar, &panel, &painter, m_bar);
    for (QWidget* child : m_bar->findChildren<QWidget*>(QString(), Qt::FindDirectChildrenOnly)) {
        if (!child->isVisible() || child->isWindow() || child->inherits("QSizeGrip")) continue;
        QStyleOption frame(0);
        frame.rect = child->geometry().adjusted(-2, -1, 2, 1);
        frame.palette = m_bar->palette();
        frame.state = QStyle::State_None;
        m_bar->style()->drawPrimitive(QStyle::PE_FrameStatusBarItem, &frame, &painter, child);
    }
    painter.setPen(m_bar->palette().windowText().color());
    const QStringList lines = shownLines();
    const int spacing = QFontMetrics(m_bar->font()).lineSpacing();
    const int top = (m_bar->height() - spacing * static_cast<int>(lines.size())) / 2;
    for (int i = 0; i < static_cast<int>(lines.size()); ++i) {
        const QRect room(kLeft, top + i * spacing, std::max(0, messageRight() - kLeft), spacing);
        painter.drawText(room, Qt::AlignLeading | Qt::AlignVCenter | Qt::TextSingleLine, lines[i]);
    }
    return true;
}

}  // namespace gyro::ui
