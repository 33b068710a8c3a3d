#include "userplot.h"

#include "core/physics/spectrum.h"
#include "plotpanel.h"

#include <qcustomplot.h>

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QMenu>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace gyro::ui {

namespace {

constexpr int kMaxPoints = 20000;  // a longer window is drawn every n-th row

// Hz: the right end of a spectrum's axis. Up to the Nyquist frequency a 4 Hz peak would sit
// squeezed at the left; the axis ends a half beyond the highest frequency whose magnitude is
// above 2 % of the peak's, at least three times the peak's frequency, at most the Nyquist's.
double spectrumShownUntil(const Spectrum& s) {
    if (s.frequency.empty()) return 1;
    const double nyquist = s.frequency.back();
    if (!(s.peakFrequency > 0) || !(s.peakMagnitude > 0)) return nyquist;
    double highest = s.peakFrequency;
    for (std::size_t i = 0; i < s.frequency.size(); ++i)
        if (s.magnitude[i] > 0.02 * s.peakMagnitude) highest = std::max(highest, s.frequency[i]);
    return std::min(nyquist, std::max(3 * s.peakFrequency, 1.5 * highest));
}

int columnIndex(const QString& name) {
    const auto& columns = csvColumns();
    for (std::size_t i = 0; i < columns.size(); ++i)
        if (name == columns[i].name) return static_cast<int>(i);
    return -1;
}

QString axisLabel(int column) {
    const CsvColumn& c = csvColumns()[static_cast<std::size_t>(column)];
    const QString unit = c.unit;
    return unit == "1" || unit.isEmpty() ? QString(c.name) : QString("%1 (%2)").arg(c.name, unit);
}

}  // namespace

UserPlot::UserPlot(QWidget* parent) : QWidget(parent) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    auto* bar = new QHBoxLayout;
    m_mode = new QComboBox;
    m_mode->setObjectName("userPlotMode");
    m_mode->addItem(tr("y against x"), static_cast<int>(Mode::Curve));
    m_mode->addItem(tr("spectrum of y"), static_cast<int>(Mode::Spectrum));
    m_x = new QComboBox;
    m_x->setObjectName("userPlotX");
    m_y = new QComboBox;
    m_y->setObjectName("userPlotY");
    for (const CsvColumn& c : csvColumns()) {
        const QString tip = QString("%1 [%2]").arg(c.description, c.unit);
        m_x->addItem(c.name, QString(c.name));
        m_x->setItemData(m_x->count() - 1, tip, Qt::ToolTipRole);
        m_y->addItem(c.name, QString(c.name));
        m_y->setItemData(m_y->count() - 1, tip, Qt::ToolTipRole);
    }
    m_x->setMaxVisibleItems(20);
    m_y->setMaxVisibleItems(20);
    bar->addWidget(m_mode);
    bar->addWidget(new QLabel(tr("x:")));
    bar->addWidget(m_x, 1);
    bar->addWidget(new QLabel(tr("y:")));
    bar->addWidget(m_y, 1);
    layout->addLayout(bar);

    m_plot = new QCustomPlot;
    m_plot->setObjectName("userPlot");
    styleAxes(m_plot, tr("User plot"), QString(), QString());
    m_plot->legend->setVisible(false);
    m_curve = new QCPCurve(m_plot->xAxis, m_plot->yAxis);
    m_curve->setPen(QPen(QColor(30, 80, 200), 1.2));
    m_spectrum = m_plot->addGraph();
    m_spectrum->setPen(QPen(QColor(200, 40, 40), 1.2));
    m_peakLine = new QCPItemStraightLine(m_plot);
    m_peakLine->setPen(QPen(QColor(110, 110, 110), 1, Qt::DashLine));
    m_peakText = new QCPItemText(m_plot);
    m_peakText->position->setType(QCPItemPosition::ptAxisRectRatio);
    m_peakText->position->setCoords(0.98, 0.04);
    m_peakText->setPositionAlignment(Qt::AlignRight | Qt::AlignTop);
    m_peakText->setFont(QFont("Sans", 9, QFont::Bold));
    m_plot->setMinimumSize(320, 220);
    layout->addWidget(m_plot, 1);

    m_plot->setContextMenuPolicy(Qt::CustomContextMenu);
    connect(m_plot, &QWidget::customContextMenuRequested, this, [this](const QPoint& at) {
        QMenu menu;
        addPlotExportActions(menu, [this](PlotExportKind kind) { emit exportRequested(m_plot, kind); });
        menu.exec(m_plot->mapToGlobal(at));
    });
    for (QComboBox* box : {m_mode, m_x, m_y})
        connect(box, &QComboBox::currentIndexChanged, this, [this] {
            m_x->setEnabled(mode() == Mode::Curve);
            m_dirty = true;
            emit choiceChanged();
        });
    setAxes("w20x", "w20y", Mode::Curve);
}

bool UserPlot::setAxes(const QString& x, const QString& y, Mode mode) {
    const int xi = m_x->findData(x), yi = m_y->findData(y);
    if (xi < 0 || yi < 0) return false;
    m_x->setCurrentIndex(xi);
    m_y->setCurrentIndex(yi);
    m_mode->setCurrentIndex(m_mode->findData(static_cast<int>(mode)));
    m_dirty = true;
    return true;
}

QString UserPlot::xColumn() const { return m_x->currentData().toString(); }
QString UserPlot::yColumn() const { return m_y->currentData().toString(); }
UserPlot::Mode UserPlot::mode() const { return static_cast<Mode>(m_mode->currentData().toInt()); }

QString UserPlot::choice() const {
    return QString("x=%1;y=%2;mode=%3").arg(xColumn(), yColumn(), mode() == Mode::Spectrum ? "spectrum" : "curve");
}

bool UserPlot::setChoice(const QString& text) {
    QString x, y, mode;
    for (const QString& part : text.split(';')) {
        const QString key = part.section('=', 0, 0), value = part.section('=', 1);
        if (key == "x") x = value;
        if (key == "y") y = value;
        if (key == "mode") mode = value;
    }
    if (mode != "curve" && mode != "spectrum") return false;
    return setAxes(x, y, mode == "spectrum" ? Mode::Spectrum : Mode::Curve);
}

void UserPlot::refresh(const std::deque<CsvRow>& rows, double from, double to) {
    const double newest = rows.empty() ? NAN : rows.back()[0];
    const auto same = [](double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); };
    if (!m_dirty && rows.size() == m_rows && same(newest, m_newest) && same(from, m_from) && same(to, m_to)) return;
    m_dirty = false;
    m_rows = rows.size();
    m_newest = newest;
    m_from = from;
    m_to = to;
    const int xi = columnIndex(xColumn()), yi = columnIndex(yColumn());
    m_t.clear();
    m_xs.clear();
    m_ys.clear();
    const auto first = std::lower_bound(rows.begin(), rows.end(), from, [](const CsvRow& r, double t) { return r[0] < t; });
    for (auto it = first; it != rows.end() && (*it)[0] <= to; ++it) {
        m_t.push_back((*it)[0]);
        m_xs.push_back((*it)[static_cast<std::size_t>(xi)]);
        m_ys.push_back((*it)[static_cast<std::size_t>(yi)]);
    }
    redraw();
}

void UserPlot::redraw() {
    const int yi = columnIndex(yColumn());
    auto* title = qobject_cast<QCPTextElement*>(m_plot->plotLayout()->element(0, 0));
    m_peak = NAN;
    if (mode() == Mode::Curve) {
        const int xi = columnIndex(xColumn());
        const std::size_t stride = std::max<std::size_t>(1, m_t.size() / kMaxPoints + 1);
        QVector<double> t, x, y;
        for (std::size_t i = 0; i < m_t.size(); i += stride) t << m_t[i], x << m_xs[i], y << m_ys[i];
        m_curve->setData(t, x, y, true);
        m_points = static_cast<int>(t.size());
        m_spectrum->data()->clear();
        m_curve->setVisible(true);
        m_spectrum->setVisible(false);
        m_peakLine->setVisible(false);
        m_peakText->setVisible(false);
        m_plot->xAxis->setLabel(axisLabel(xi));
        m_plot->yAxis->setLabel(axisLabel(yi));
        if (title) title->setText(tr("%1 against %2").arg(yColumn(), xColumn()));
    } else {
        const double dt = m_t.size() > 1 ? (m_t.back() - m_t.front()) / static_cast<double>(m_t.size() - 1) : 0.0;
        const Spectrum s = magnitudeSpectrum(m_ys, dt);
        m_spectrumUntil = spectrumShownUntil(s);
        m_spectrum->setData(QVector<double>(s.frequency.begin(), s.frequency.end()),
                            QVector<double>(s.magnitude.begin(), s.magnitude.end()), true);
        m_points = static_cast<int>(s.frequency.size());
        m_curve->data()->clear();
        m_curve->setVisible(false);
        m_spectrum->setVisible(true);
        const bool peak = s.peakFrequency > 0;
        if (peak) m_peak = s.peakFrequency;
        m_peakLine->setVisible(peak);
        m_peakText->setVisible(peak);
        m_peakLine->point1->setCoords(s.peakFrequency, 0);
        m_peakLine->point2->setCoords(s.peakFrequency, 1);
        m_peakText->setText(peak ? tr("peak %1 Hz (period %2 s)").arg(QLocale().toString(s.peakFrequency, 'f', 4), QLocale().toString(1.0 / s.peakFrequency, 'f', 4))
                                 : QString());
        const QString unit = csvColumns()[static_cast<std::size_t>(yi)].unit;
        m_plot->xAxis->setLabel(tr("frequency (Hz)"));
        m_plot->yAxis->setLabel(unit == "1" ? tr("amplitude") : tr("amplitude (%1)").arg(unit));
        if (title) title->setText(tr("Spectrum of %1 over the shown window").arg(yColumn()));
    }
    m_plot->rescaleAxes(true);
    if (mode() == Mode::Spectrum) {
        m_plot->yAxis->setRangeLower(0);
        m_plot->xAxis->setRange(0, m_spectrumUntil);
    }
    for (QCPAxis* axis : {m_plot->xAxis, m_plot->yAxis})
        if (axis->range().size() <= 0) axis->setRange(axis->range().center() - 1, axis->range().center() + 1);
    m_plot->replot(QCustomPlot::rpQueuedReplot);
}

}  // namespace gyro::ui
