// MainWindow's timeline: the time slider under the 3D view, scrubbing through the kept
// history while paused, Continue from here (a branch of the run at a kept sample), and the
// run's events on the plots and in View > Events. The window's other parts are in mainwindow.cpp.
#include "mainwindow.h"

#include "comparison.h"
#include "presentation.h"
#include "statusline.h"
#include "ui/widgets/elidedlabel.h"
#include "ui/timeline/eventlist.h"
#include "ui/timeline/eventmarkers.h"
#include "ui/timeline/timeline.h"

#include <QLabel>
#include <QLocale>
#include <QStatusBar>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace gyro::ui {

namespace {

constexpr int kEventRefreshFrames = 15;  // while running, the events are drawn again this often (t_d, kicks to come)

}  // namespace

void MainWindow::buildTimeline(QVBoxLayout* under3D) {
    m_timeline = new TimelineBar(m_exportCapacity);
    under3D->addWidget(m_timeline);
    connect(m_timeline, &TimelineBar::scrubbed, this, &MainWindow::showScrubbed);
    connect(m_timeline, &TimelineBar::branchRequested, this, &MainWindow::continueFromHere);
    m_statusCursor = new ElidedLabel;
    m_statusCursor->setObjectName("cursor-status");
    m_statusCursor->hide();
    statusBar()->addWidget(m_statusCursor, 1);
}

EventListDialog* MainWindow::eventList() {
    if (m_eventList == nullptr) {
        m_eventList = new EventListDialog(this);
        m_eventList->setEvents(runEvents());
        m_presentation->adopt(m_eventList);
        connect(m_eventList, &EventListDialog::eventChosen, this, [this](double t) {
            QString error;
            if (!scrubTo(t, &error)) statusBar()->showMessage(error, 10000);
        });
    }
    return m_eventList;
}

const std::vector<RunEvent>& MainWindow::runEvents() const { return m_plots->markers()->events(); }

void MainWindow::scrubBy(long samples) {
    if (m_last.running) pause();
    if (!m_timeline->step(samples, m_last.t) && samples < 0 && m_timeline->history().empty())
        statusBar()->showMessage(tr("Nothing kept yet to go back to"), 4000);
}

bool MainWindow::scrubTo(double t, QString* error) {
    if (!m_timeline->scrubTo(t, error)) return false;
    if (m_last.running) pause();
    return true;
}

void MainWindow::stepForward() {
    // Scrubbed: one kept sample on (past the last, the live end); at the live end: the run steps.
    if (m_timeline->step(1, m_last.t)) return;
    m_thread->post([w = worker()] { w->stepOnce(); });
}

void MainWindow::togglePlayFromTimeline() {
    // Play from a scrubbed instant goes on from the live end.
    if (m_timeline->scrubbing() && !m_last.running) {
        m_status->clearRunNote();
        m_timeline->goLive();
        m_thread->post([w = worker()] { w->play(); });
        return;
    }
    if (!m_last.running) m_status->clearRunNote();  // Space plays: the run moves on from where the note said
    m_thread->post([w = worker()] { w->togglePlay(); });
}

bool MainWindow::holdEdit(const Parameters& p) {
    if (!m_timeline->scrubbing()) return false;
    if (!m_haveHeldEdit) ++m_editsPosted;  // one edit goes out for all that are held
    m_haveHeldEdit = true;
    m_heldEdit = p;
    m_editBase = p;
    m_haveEditBase = true;
    statusBar()->showMessage(tr("The change waits: it applies at t = %1 s with Continue from Here (Ctrl+B), or at the "
                                "live end with Play")
                                 .arg(QLocale().toString(m_timeline->shown()->t, 'f', 2)),
                             10000);
    return true;
}

void MainWindow::kickNow() {
    if (m_timeline->scrubbing()) {
        m_heldKick = true;
        statusBar()->showMessage(tr("The kick waits: it comes at t = %1 s with Continue from Here (Ctrl+B), or at the "
                                    "live end with Play")
                                     .arg(QLocale().toString(m_timeline->shown()->t, 'f', 2)),
                                 10000);
        return;
    }
    m_thread->post([w = worker()] { w->kick(); });
}

void MainWindow::releaseHeld() {
    if (m_haveHeldEdit) {
        m_haveHeldEdit = false;
        m_thread->post([w = worker(), p = m_heldEdit] { w->applyEdit(p); });
    }
    if (m_heldKick) {
        m_heldKick = false;
        m_thread->post([w = worker()] { w->kick(); });
    }
}

void MainWindow::continueFromHere() {
    const Sample* shown = m_timeline->shown();
    if (shown == nullptr) {
        statusBar()->showMessage(tr("Continue from Here branches the run at a scrubbed instant: go back first "
                                    "(the time slider, or , and Shift+,)"),
                                 10000);
        return;
    }
    QString error;
    if (!branchAt(shown->t, &error)) statusBar()->showMessage(error, 10000);
}

bool MainWindow::branchAt(double t, QString* error) {
    const Timeline& history = m_timeline->history();
    const std::string outside = history.outsideReason(t);
    const auto index = outside.empty() ? history.nearest(t) : std::nullopt;
    if (!index || std::abs(history.at(*index).t - t) > 1e-9 * std::max(1.0, std::abs(t))) {
        if (error)
            *error = tr("Continue from Here was refused: %1")
                         .arg(outside.empty() ? tr("no kept sample at t = %1 s").arg(t)
                                              : QString::fromStdString(outside) +
                                                    tr("; a branch needs the kept state there"));
        return false;
    }
    const Sample& kept = history.at(*index);
    const int generation = m_generation;
    m_thread->post([w = worker(), generation, t = kept.t, x = kept.x] { w->branchAt(generation, t, x); });
    m_timeline->goLive();  // the live end is the branch now; a held edit or kick applies there
    m_status->showRunNote(tr("Continued from t = %1 s: the run after it stays as the pinned reference "
                   "(pale curves, violet path); a change made now applies at t = %1 s")
                    .arg(QLocale().toString(kept.t, 'f', 2)));
    return true;
}

void MainWindow::takeTimeline(const Snapshot& s) {
    if (s.generation != m_generation) return;  // frame() clears for a new generation first
    if (s.branches != m_branches) {
        m_branches = s.branches;
        const double tb = s.branchTime;
        // The abandoned future becomes the reference, as Pin keeps a run; then it leaves the run.
        m_comparison->pin();
        m_plots->dropAfter(tb);
        while (!m_exportRows.empty() && m_exportRows.back()[0] > tb) m_exportRows.pop_back();
        m_timeline->dropAfter(tb);
        std::erase_if(m_simulationEvents, [tb](const Event& e) { return e.t > tb; });
        m_scene->clearTrail();
        m_sceneSamples.clear();
        const Timeline& history = m_timeline->history();
        for (std::size_t i = 0; i < history.size(); ++i) m_sceneSamples.push_back(history.at(i));
        m_banner->hide();
        m_eventsChanged = true;
    }
    m_timeline->append(s.newSamples);
    if (!s.newEvents.empty()) {
        m_simulationEvents.insert(m_simulationEvents.end(), s.newEvents.begin(), s.newEvents.end());
        m_eventsChanged = true;
    }
    // Again when the log grows, and as time passes (a kick or t_d comes when the run gets there):
    // every few frames while running, at once when paused.
    if (m_eventsChanged || (s.t != m_eventsUntil && (!s.running || ++m_eventsFrame % kEventRefreshFrames == 0))) {
        m_eventsChanged = false;
        m_eventsUntil = s.t;
        m_plots->markers()->setEvents(gyro::runEvents(worker()->sessionRecord(), m_simulationEvents, s.t));
        if (m_eventList) m_eventList->setEvents(runEvents());
    }
}

void MainWindow::showScrubbed() {
    const Sample* shown = m_timeline->shown();
    m_plots->markers()->setCursor(shown ? shown->t : NAN);
    m_statusCursor->setVisible(shown != nullptr);
    // The read-out of the shown sample has its time, normal force and contact: the live end's
    // are hidden meanwhile (the timeline's label keeps the live end's time).
    m_status->showLive(shown == nullptr);
    if (!shown) {
        releaseHeld();
        return;
    }
    if (m_last.running) pause();
    m_statusCursor->setFullText(TimelineBar::cursorText(*shown));
    // The 3D view at once, at the kept instant (frame() keeps showing it while scrubbing).
    Snapshot view = m_last;
    view.newSamples.clear();
    view.sample = *shown;
    view.t = shown->t;
    m_scene->showSnapshot(view);
    m_plots->refresh(plotsEnd(m_last.t), 1000);
}

double MainWindow::plotsEnd(double liveTime) const {
    const Sample* shown = m_timeline->shown();
    if (!shown) return liveTime;
    const double w = m_plots->windowSeconds();
    return std::min(liveTime, std::max(shown->t + 0.5 * w, w));
}

}  // namespace gyro::ui
