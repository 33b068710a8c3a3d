// View > Events: the run's events in a table (time, kind, detail); a click scrubs the timeline
// to that instant.
#pragma once

#include "core/physics/events.h"

#include <QDialog>

#include <vector>

class QLabel;
class QTableWidget;

namespace gyro::ui {

class EventListDialog final : public QDialog {
    Q_OBJECT

public:
    explicit EventListDialog(QWidget* parent = nullptr);
    void setEvents(const std::vector<RunEvent>& events);
    QTableWidget* table() const { return m_table; }

signals:
    void eventChosen(double t);  // s: the event clicked

protected:
    // Another text size (presentation, Ctrl + and -): rows as high as their text, the window as
    // large as it was for the text it had.
    void changeEvent(QEvent* event) override;

private:
    int m_lineAtStart = 0;  // px: a line's height in the font the dialog was made with
    QTableWidget* m_table = nullptr;
    QLabel* m_count = nullptr;
    std::vector<RunEvent> m_events;
};

}  // namespace gyro::ui
