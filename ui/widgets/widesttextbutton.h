// A push button whose words change (Play, Pause, Continue).
#pragma once

#include <QPushButton>
#include <QStringList>

#include <algorithm>

namespace gyro::ui {

// A button whose words change (Play, Pause, Continue) asks from the start for the
// room of its widest: its row, and so the controls panel, keep their width at any font (a
// longer text at the run's end brought the panel a horizontal scroll bar).
class WidestTextButton final : public QPushButton {
public:
    WidestTextButton(const QString& text, QStringList others) : QPushButton(text), m_others(std::move(others)) {}
    QSize sizeHint() const override {
        QSize hint = QPushButton::sizeHint();
        const int around = hint.width() - fontMetrics().horizontalAdvance(text());  // margins and frame
        for (const QString& other : m_others) hint.setWidth(std::max(hint.width(), around + fontMetrics().horizontalAdvance(other)));
        return hint;
    }
    QSize minimumSizeHint() const override { return sizeHint(); }

private:
    QStringList m_others;
};

}  // namespace gyro::ui
