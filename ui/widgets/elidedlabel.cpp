#include "elidedlabel.h"

#include <QPainter>

namespace gyro::ui {

ElidedLabel::ElidedLabel(QWidget* parent) : QLabel(parent) {
    setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
}

void ElidedLabel::setFullText(const QString& text, const QString& brief) {
    if (brief != m_brief) {
        m_brief = brief;
        update();
    }
    if (text == this->text()) return;  // set each frame: no layout or tooltip change for the same words
    setText(text);
    setToolTip(text);
}

QSize ElidedLabel::minimumSizeHint() const { return {0, sizeHint().height()}; }

QSize ElidedLabel::sizeHint() const {
    const QMargins m = contentsMargins();
    return QLabel::sizeHint().expandedTo({0, fontMetrics().height() + m.top() + m.bottom()});
}

QString ElidedLabel::shownText() const {
    const int width = contentsRect().width();
    const QFontMetrics metrics = fontMetrics();
    if (metrics.horizontalAdvance(text()) <= width || m_brief.isEmpty()) return metrics.elidedText(text(), Qt::ElideRight, width);
    return metrics.elidedText(m_brief + QChar(0x2026), Qt::ElideRight, width);
}

void ElidedLabel::paintEvent(QPaintEvent*) {
    QPainter painter(this);
    painter.setPen(palette().color(foregroundRole()));
    painter.drawText(contentsRect(), Qt::AlignLeft | Qt::AlignVCenter, shownText());
}

}  // namespace gyro::ui
