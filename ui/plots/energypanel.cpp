#include "energypanel.h"

#include <qcustomplot.h>

#include <QLabel>
#include <QLocale>
#include <QMenu>
#include <QVBoxLayout>

#include <cmath>

namespace gyro::ui {

namespace {

constexpr double kLowestBar = 1e-6;  // J: the log axis starts here; smaller entries show no bar
const QColor kStored(40, 90, 200), kGained(30, 150, 70), kTaken(200, 50, 40);
// The ledger plot's series: colour and whether dashed.
struct LedgerSeries {
    const char* name;
    QColor color;
    bool dashed;
};

}  // namespace

EnergyPanel::EnergyPanel(QWidget* parent) : QWidget(parent) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);

    m_barPlot = new QCustomPlot;
    m_barPlot->setObjectName("energyBars");
    styleAxes(m_barPlot, tr("Where the energy is, and where it went"), QString(), tr("energy (J, log scale)"));
    m_barPlot->setInteractions(QCP::Interactions());
    const QStringList names = {tr("shell"), tr("case"), tr("rotor"), tr("potential"), tr("motor work"),
                               tr("sliding"), tr("rolling"), tr("spin"), tr("internal")};
    QSharedPointer<QCPAxisTickerText> ticker(new QCPAxisTickerText);
    for (int i = 0; i < kBars; ++i) ticker->addTick(i + 1, names[i]);
    m_barPlot->xAxis->setTicker(ticker);
    m_barPlot->xAxis->setTickLabelRotation(-30);  // each name ends at its bar: the last stays inside
    m_barPlot->xAxis->setRange(0.3, kBars + 0.7);
    m_barPlot->yAxis->setScaleType(QCPAxis::stLogarithmic);
    m_barPlot->yAxis->setTicker(QSharedPointer<QCPAxisTickerLog>(new QCPAxisTickerLog));
    m_barPlot->yAxis->setNumberFormat("eb");
    m_barPlot->yAxis->setNumberPrecision(0);
    m_barPlot->yAxis->setRange(kLowestBar, 100);
    const auto bars = [&](const QString& name, const QColor& color) {
        auto* b = new QCPBars(m_barPlot->xAxis, m_barPlot->yAxis);
        b->setName(name);
        b->setWidth(0.7);
        b->setBaseValue(kLowestBar * 1e-3);
        b->setPen(QPen(color.darker(130)));
        b->setBrush(color);
        return b;
    };
    m_stored = bars(tr("stored (kinetic, potential)"), kStored);
    m_gained = bars(tr("motor work"), kGained);
    m_taken = bars(tr("dissipated"), kTaken);
    for (int i = 0; i < kBars; ++i) {
        auto* label = new QCPItemText(m_barPlot);
        label->position->setType(QCPItemPosition::ptPlotCoords);
        label->setPositionAlignment(Qt::AlignHCenter | Qt::AlignBottom);
        label->setFont(QFont("Sans", 7));
        label->setClipToAxisRect(false);
        m_labels[i] = label;
    }
    m_barPlot->legend->setVisible(true);
    m_barPlot->legend->setFont(QFont("Sans", 8));
    m_barPlot->setMinimumSize(300, 230);
    layout->addWidget(m_barPlot, 3);

    m_ledgerPlot = new QCustomPlot;
    m_ledgerPlot->setObjectName("energyLedger");
    styleAxes(m_ledgerPlot, tr("Energy ledger: E - E(0) = motor work - dissipated"), tr("t (s)"), tr("energy (J)"));
    const LedgerSeries series[] = {
        {QT_TR_NOOP("E - E(0)"), QColor(20, 20, 20), false},       {QT_TR_NOOP("motor work"), kGained, false},
        {QT_TR_NOOP("sliding"), kTaken, false},                    {QT_TR_NOOP("rolling"), QColor(220, 120, 0), false},
        {QT_TR_NOOP("spin"), QColor(150, 60, 170), false},         {QT_TR_NOOP("internal"), QColor(120, 80, 40), false},
        {QT_TR_NOOP("work - dissipated"), QColor(120, 120, 120), true},
    };
    for (const LedgerSeries& s : series) {
        QCPGraph* g = m_ledgerPlot->addGraph();
        g->setName(tr(s.name));
        QPen pen(s.color, s.dashed ? 2.0 : 1.3);
        if (s.dashed) pen.setStyle(Qt::DashLine);
        g->setPen(pen);
    }
    m_ledgerPlot->legend->setVisible(true);
    m_ledgerPlot->legend->setFont(QFont("Sans", 8));
    m_ledgerPlot->legend->setWrap(4);
    m_ledgerPlot->setMinimumSize(300, 230);
    layout->addWidget(m_ledgerPlot, 3);

    m_residual = new QLabel;
    m_residual->setObjectName("ledgerResidual");
    m_residual->setWordWrap(true);
    layout->addWidget(m_residual);

    for (QCustomPlot* plot : {m_barPlot, m_ledgerPlot}) {
        plot->setContextMenuPolicy(Qt::CustomContextMenu);
        connect(plot, &QWidget::customContextMenuRequested, this, [this, plot](const QPoint& at) {
            QMenu menu;
            addPlotExportActions(menu, [this, plot](PlotExportKind kind) { emit exportRequested(plot, kind); });
            menu.exec(plot->mapToGlobal(at));
        });
    }
    clear();
}

void EnergyPanel::clear() {
    m_history.clear();
    m_haveLatest = false;
    m_largestResidual = m_largestEntry = 0;
    m_shown.fill(0);
    refresh(0, 1);
}

void EnergyPanel::append(const std::vector<Sample>& samples) {
    for (const Sample& s : samples) {
        const EnergyLedger& l = s.ledger;
        const double change = s.diagnostics.energy - l.origin;
        m_history.append(s.t, {change, l.workMotor, l.dissipatedSliding, l.dissipatedRolling, l.dissipatedSpin,
                               l.dissipatedInternal, l.workMotor - l.dissipated()});
        m_largestResidual = std::max(m_largestResidual, std::abs(l.residual));
        m_largestEntry = std::max(m_largestEntry, l.largestEntry());
        m_latest = l;
        m_haveLatest = true;
    }
}

void EnergyPanel::refresh(double from, double to) {
    const EnergyLedger& l = m_latest;
    if (m_haveLatest)
        m_shown = {l.keShell, l.keCase, l.keRotor, l.pe, l.workMotor, l.dissipatedSliding, l.dissipatedRolling,
                   l.dissipatedSpin, l.dissipatedInternal};
    QVector<double> keys, stored, gained, taken;
    for (int i = 0; i < kBars; ++i) keys << i + 1;
    for (int i = 0; i < kBars; ++i) {
        const double magnitude = std::abs(m_shown[i]);
        stored << (i < 4 ? magnitude : 0.0);
        gained << (i == 4 ? magnitude : 0.0);
        taken << (i > 4 ? magnitude : 0.0);
        m_labels[i]->position->setCoords(i + 1, std::max(magnitude, kLowestBar));
        // Below the axis there is no bar to label: "0" when it is nothing at all, else "~0".
        const QString text = magnitude >= kLowestBar ? QLocale().toString(m_shown[i], 'g', 3)
                             : magnitude == 0       ? QString("0")
                                                    : QString("~0");
        m_labels[i]->setText(m_haveLatest ? text : QString());
    }
    m_stored->setData(keys, stored, true);
    m_gained->setData(keys, gained, true);
    m_taken->setData(keys, taken, true);
    double top = 1;
    for (double v : m_shown) top = std::max(top, std::abs(v));
    m_barPlot->yAxis->setRange(kLowestBar, std::pow(10.0, std::ceil(std::log10(top)) + 0.5));
    m_barPlot->replot(QCustomPlot::rpQueuedReplot);

    const int pixels = std::max(100, m_ledgerPlot->axisRect()->width());
    for (int k = 0; k < m_ledgerPlot->graphCount(); ++k) {
        QVector<double> x, y;
        if (m_history.size() > 0)
            for (const auto& [t, v] : decimate(m_history.times(), m_history.values(k), from, to, pixels)) x << t, y << v;
        m_ledgerPlot->graph(k)->setData(x, y, true);
    }
    m_ledgerPlot->xAxis->setRange(from, std::max(to, from + 1e-3));
    m_ledgerPlot->yAxis->rescale();
    // A margin above and below, so that a line at the extreme is not hidden by the frame.
    const QCPRange r = m_ledgerPlot->yAxis->range();
    const double margin = std::max(0.05 * r.size(), 1e-6);
    m_ledgerPlot->yAxis->setRange(r.lower - margin, r.upper + margin);
    m_ledgerPlot->replot(QCustomPlot::rpQueuedReplot);

    m_residual->setText(m_haveLatest ? tr("Ledger residual E - E(0) - (work - dissipated): now %1 J; largest so far %2 J "
                                          "(%3 of the largest entry)")
                                           .arg(QLocale().toString(l.residual, 'e', 1), QLocale().toString(m_largestResidual, 'e', 1),
                                                QLocale().toString(m_largestEntry > 0 ? m_largestResidual / m_largestEntry : 0.0, 'e', 1))
                                     : QString());
}

}  // namespace gyro::ui
