#pragma once
// The status bar's temporary message (QStatusBar::showMessage) drawn so that it never runs into
// the permanent labels at its right: it ends a gap before the first of them, its words wrapped
// onto as many lines as the bar is high (two in the window, beside its two-line read-out of the
// gyro), cut with an ellipsis only where it is longer still, and its whole text is the status
// bar's tooltip while it shows.
// QStatusBar itself draws it up to the labels' edge and clips it mid-letter there
// ("...a change madet = 55.05 s").
#include <QObject>
#include <QString>
#include <QStringList>

class QStatusBar;

namespace gyro::ui {

class StatusMessageDrawing final : public QObject {
    Q_OBJECT

public:
    // Draws bar's messages from now on; owned by bar.
    static StatusMessageDrawing* install(QStatusBar* bar);
    // The lines as drawn now (the last one elided where the message is longer), none without a message.
    QStringList shownLines() const;
    QString shownText() const;  // shownLines() joined by newlines
    // px: the room left between the message's end and the first permanent label.
    int gap() const;

    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    explicit StatusMessageDrawing(QStatusBar* bar);
    int messageRight() const;  // px: where the message may end
    QStatusBar* m_bar;
};

}  // namespace gyro::ui
