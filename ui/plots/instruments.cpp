#include "instruments.h"

#include "energypanel.h"
#include "userplot.h"

#include <QAction>
#include <QDockWidget>
#include <QLocale>
#include <QMainWindow>

#include <cmath>

namespace gyro::ui {

namespace {

constexpr double kPrecessionHistory = 130;  // s: more than the longest plot window (120 s)

}  // namespace

Instruments::Instruments(QMainWindow* window) : QObject(window), m_window(window) {
    m_energy = new EnergyPanel;
    m_energyDock = new QDockWidget(tr("Energy"), window);
    m_energyDock->setObjectName("energy");
    m_energyDock->setWidget(m_energy);
    window->addDockWidget(Qt::RightDockWidgetArea, m_energyDock);
    m_energyDock->hide();
    connect(m_energy, &EnergyPanel::exportRequested, this, &Instruments::exportRequested);
}

QAction* Instruments::energyAction() const {
    QAction* a = m_energyDock->toggleViewAction();
    a->setText(tr("Energy panel (where the energy is and where it went)"));
    return a;
}

void Instruments::clear() {
    m_energy->clear();
    m_precession.clear();
}

void Instruments::append(const std::vector<Sample>& samples, const Parameters& params) {
    m_energy->append(samples);
    for (const Sample& s : samples)
        m_precession.add(s.t, s.diagnostics.spinAxis, precessionRateEstimate(params, s.diagnostics));
    if (!samples.empty()) m_precession.dropBefore(samples.back().t - kPrecessionHistory);
}

void Instruments::refresh(const std::deque<CsvRow>& rows, double from, double to) {
    if (m_energyDock->isVisible()) m_energy->refresh(from, to);
    for (std::size_t i = 0; i < m_userPlots.size(); ++i)
        if (m_userDocks[i]->isVisible()) m_userPlots[i]->refresh(rows, from, to);
}

QString Instruments::precessionText(double from, const Parameters& p) const {
    const double measured = measuredPrecession(from), estimate = estimatedPrecession(from);
    const QString rate = std::isfinite(measured) ? QLocale().toString(measured, 'f', 3) : QString("-");
    const PrecessionApplicability a = precessionApplicability(p);
    if (a.applies())
        return tr("precession %1 rad/s (estimate %2)").arg(rate, std::isfinite(estimate) ? QLocale().toString(estimate, 'f', 3) : QString("-"));
    QStringList why;
    if (a.feedback) why << tr("the feedback couples case and shell");
    if (a.sidewaysOffset) why << tr("the mass centres lie off the axis");
    return tr("precession %1 rad/s (the heavy-top estimate does not apply: %2)").arg(rate, why.join(tr(", ")));
}

UserPlot* Instruments::addUserPlot(const QString& choice) {
    auto* plot = new UserPlot;
    if (!choice.isEmpty()) plot->setChoice(choice);
    const int number = m_nextPlotNumber++;
    auto* dock = new QDockWidget(tr("User plot %1").arg(number), m_window);
    dock->setObjectName(QString("userplot-%1").arg(number));
    dock->setAttribute(Qt::WA_DeleteOnClose);
    dock->setWidget(plot);
    // Docked at the right, under the ones there: a floating window would open at the screen's
    // corner, over the menu bar and the run's buttons.
    m_window->addDockWidget(Qt::RightDockWidgetArea, dock);
    connect(plot, &UserPlot::exportRequested, this, &Instruments::exportRequested);
    // Closing a user plot's dock removes it (and from the saved layout).
    connect(dock, &QObject::destroyed, this, [this, dock] {
        for (std::size_t i = 0; i < m_userDocks.size(); ++i)
            if (m_userDocks[i] == dock) {
                m_userDocks.erase(m_userDocks.begin() + static_cast<long>(i));
                m_userPlots.erase(m_userPlots.begin() + static_cast<long>(i));
                return;
            }
    });
    m_userPlots.push_back(plot);
    m_userDocks.push_back(dock);
    dock->show();
    return plot;
}

QStringList Instruments::userPlotChoices() const {
    QStringList out;
    for (const UserPlot* p : m_userPlots) out << p->choice();
    return out;
}

void Instruments::restoreUserPlots(const QStringList& choices) {
    for (const QString& c : choices) addUserPlot(c);
}

}  // namespace gyro::ui
