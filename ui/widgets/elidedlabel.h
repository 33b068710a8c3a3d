#pragma once
// A one-line label that may be narrower than its text: it draws the text cut with an ellipsis
// where it would run into its neighbours (the status bar's cursor read-out), and keeps the whole
// text in text() and in its tooltip. Given a brief form (the end's note without how to go on),
// it shows that with an ellipsis where the text does not fit, rather than the text cut mid-word.
#include <QLabel>

namespace gyro::ui {

class ElidedLabel : public QLabel {
public:
    explicit ElidedLabel(QWidget* parent = nullptr);
    void setFullText(const QString& text, const QString& brief = {});
    QString shownText() const;  // what is drawn at the label's width
    QSize minimumSizeHint() const override;
    QSize sizeHint() const override;  // a line high even before it has text (the status line keeps its height)

protected:
    void paintEvent(QPaintEvent* event) override;

private:
    QString m_brief;
};

}  // namespace gyro::ui
