// The status line's read-outs of the run (time, speed, contact, nutation and precession, the
// change of H) and its note: a temporary message about the run that goes as soon as what it spoke
// of changes (the run moves on, is reset or replaced, or is edited).
// The read-outs share the bar's width: the time, the goal, the contact and the nutation period
// are shown whole; the speed's words, the change of H and the precession give way where all would
// not fit, each cut with an ellipsis and whole in its tooltip, the longest first, the precession
// (the lesson's number, with its reasons) last; and a temporary message keeps room for its words (two
// lines of 22 characters): at 1366 px in German the read-outs had left it 40 px ("Ziel bei...").
#pragma once

#include "ui/simulation/simulationworker.h"

#include <QObject>
#include <QString>
#include <QStringList>

#include <vector>

class QLabel;
class QStatusBar;
class QWidget;

namespace gyro::ui {

class ElidedLabel;
class StatusMessageDrawing;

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

    // A read-out of another part (the recording's progress): before the run's, shown whole.
    void addReadout(QWidget* readout);

    void showRunNote(const QString& text);
    void clearRunNote();

    // The lines presentation mode hides.
    std::vector<QWidget*> detailLines() const;

    // px: the room a temporary message keeps when the read-outs would take it.
    int messageRoom() const;
    // Shares the bar's width out (the rule above); called as the texts, the message, the bar's
    // size or font change.
    void fit();

    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    QStatusBar* m_bar;
    QLabel* m_time;
    ElidedLabel* m_speed;  // "end of Case 2 (10 s): Continue Past the End (Ctrl+Space) goes on" runs long
    QLabel* m_contact;
    ElidedLabel* m_nutation;
    ElidedLabel* m_precession;  // its reasons run long (in German)
    ElidedLabel* m_drift;
    QLabel* m_goal;
    QWidget* m_contactLines;  // the contact over the change of H
    QWidget* m_gyroLines;     // nutation over precession
    QWidget* m_readouts = nullptr;  // addReadout's, in a row
    StatusMessageDrawing* m_drawing;
    QString m_runNote;  // the message showRunNote shows, while it shows
};

}  // namespace gyro::ui
