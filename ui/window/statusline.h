// The status line's read-outs of the run (time, speed, contact, nutation and precession, the
// change of H) and its note: a temporary message about the run that goes as soon as what it spoke
// of changes (the run moves on, is reset or replaced, or is edited).
#pragma once

#include "ui/simulation/simulationworker.h"

#include <QObject>
#include <QString>

#include <vector>

class QLabel;
class QStatusBar;
class QWidget;

namespace gyro::ui {

class ElidedLabel;

class StatusLine : public QObject {
    Q_OBJECT

public:
    explicit StatusLine(QStatusBar* bar);

    // One frame's read-outs. shownTime: the time the plots show; speed: the speed's words;
    // shown: the sample the contact is read from (a scrubbed one, or the live end's);
    // measuredNutation: s, NaN for none; precession: the precession line's text.
    void show(const Snapshot& s, double shownTime, const QString& speed, const Sample& shown, double measuredNutation,
              const QString& precession);
    // While a scrubbed sample's read-out is shown, the live end's time and contact are hidden.
    void showLive(bool live);
    // The goal tool's words (distance, cross-track error, clipping); empty hides them.
    void showGoal(const QString& text);

    void showRunNote(const QString& text);
    void clearRunNote();

    // The lines presentation mode hides.
    std::vector<QWidget*> detailLines() const;

private:
    QStatusBar* m_bar;
    QLabel* m_time;
    QLabel* m_speed;
    QLabel* m_contact;
    QLabel* m_nutation;
    ElidedLabel* m_precession;  // its reasons run long (in German): cut with an ellipsis, whole in its tooltip
    QLabel* m_drift;
    QLabel* m_goal;
    QString m_runNote;  // the message showRunNote shows, while it shows
};

}  // namespace gyro::ui
