#include "parameterpanel.h"

#include "translation.h"


#include <QCheckBox>
#include <QComboBox>
#include <QCoreApplication>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QPushButton>
#include <QRegularExpression>
#include <QSignalBlocker>
#include <QScrollArea>
#include <QSlider>
#include <QTimer>
#include <QVBoxLayout>

#include <cmath>

namespace gyro::ui {

namespace {

constexpr int kSliderSteps = 1000;

// A unit as people write it: "kg m^2" as "kg m²".
QString unitText(const char* unit) {
    return QString(unit).replace("^2", QStringLiteral("\u00b2")).replace("^3", QStringLiteral("\u00b3"));
}

// "velocity-error gain K<sub>1</sub>": the row's words and, where it has one, its symbol.
QString wordsAndSymbol(const ParamSpec& spec) {
    QString text = parameterWords(spec).toHtmlEscaped();
    if (*spec.notation) text += QString(" %1").arg(spec.notation);
    return text;
}

// A number as the window's boxes write it (the locale's decimal separator, no group separator: a
// German 1.000 would read as one), as short as it reads back.
QString localNumber(double v) {
    QLocale locale;
    locale.setNumberOptions(QLocale::OmitGroupSeparator);
    return locale.toString(v, 'g', QLocale::FloatingPointShortest);
}

bool decimalComma() { return QLocale().decimalPoint() == QStringLiteral(","); }

// A list of points as the list box shows it: as files write it ("0.5,0; 0.5,0.5") where numbers
// have decimal points, and "(0,5; 0) (0,5; 0,5)" where they have commas (the German window had
// shown its one list with points among boxes with commas).
// Each number to the micrometre: a Ctrl+Shift+click's point had shown 16 digits
// ("0,1559966802597046"); the point itself keeps all of them until the box is edited.
QString listShown(const std::string& file) {
    const QString text = QString::fromStdString(file);
    QStringList points;
    const auto shown = [](const QString& v) { return localNumber(std::round(v.toDouble() * 1e6) / 1e6); };
    for (const QString& point : text.split(';', Qt::SkipEmptyParts)) {
        const QStringList xy = point.split(',');
        if (xy.size() != 2) return text;  // not a list of points: as it is
        points << (decimalComma() ? QString("(%1; %2)").arg(shown(xy[0]), shown(xy[1])) : shown(xy[0]) + "," + shown(xy[1]));
    }
    return points.join(decimalComma() ? " " : "; ");
}

// The list box's text as files write it: "(x; y) (x; y)" in the window's numbers, or the files'
// own form (pasted from a session); anything else as typed, for the rule table to name.
std::string listRead(const QString& shown) {
    const QString text = shown.simplified();
    static const QRegularExpression point(QStringLiteral("\\(\\s*([^;()]+?)\\s*;\\s*([^;()]+?)\\s*\\)"));
    if (decimalComma() && text.startsWith('(')) {
        QStringList points;
        int at = 0;
        QLocale here;
        for (auto it = point.globalMatch(text); it.hasNext();) {
            const QRegularExpressionMatch m = it.next();
            if (!text.mid(at, m.capturedStart() - at).trimmed().isEmpty()) return text.toStdString();
            bool okX = false, okY = false;
            const double x = here.toDouble(m.captured(1), &okX), y = here.toDouble(m.captured(2), &okY);
            if (!okX || !okY) return text.toStdString();
            points << formatNumber(x).c_str() + QString(",") + formatNumber(y).c_str();
            at = static_cast<int>(m.capturedEnd());
        }
        if (text.mid(at).trimmed().isEmpty() && !points.isEmpty()) return points.join(';').toStdString();
        return text.toStdString();
    }
    return QString(text).remove(' ').toStdString();
}

// What the rule table allows (allowedText), in the window's language and numbers. A list is typed
// as the list box shows it (listShown).
QString allowedWords(const ParamSpec& spec) {
    const QString range = spec.minExclusive ? ParameterPanel::tr("above %1, up to %2").arg(localNumber(spec.min), localNumber(spec.max))
                                            : ParameterPanel::tr("from %1 to %2").arg(localNumber(spec.min), localNumber(spec.max));
    switch (spec.kind) {
    case ParamKind::Scalar: return ParameterPanel::tr("a number %1").arg(range);
    case ParamKind::Vector: return ParameterPanel::tr("three numbers x, y, z, each %1").arg(range);
    case ParamKind::Diagonal: return ParameterPanel::tr("three principal values x, y, z, each %1").arg(range);
    case ParamKind::Switch: return ParameterPanel::tr("on or off");
    case ParamKind::Choice: return QString::fromStdString(allowedText(spec));
    case ParamKind::List:
        if (decimalComma())
            return ParameterPanel::tr("1 to %1 points (x; y) one after another, each number %2").arg(kMaxListPoints).arg(range);
        return ParameterPanel::tr("1 to %1 points x,y separated by ';', each number %2, written with a decimal point")
            .arg(kMaxListPoints)
            .arg(range);
    }
    return {};
}

QString tooltipFor(const ParamSpec& spec) {
    QString tip = QString("<b>%1</b>").arg(wordsAndSymbol(spec));
    if (*spec.unit) tip += " " + ParameterPanel::tr("in %1").arg(unitText(spec.unit));
    tip += QString("<br>%1").arg(parameterDescription(spec).toHtmlEscaped());
    tip += "<br>" + ParameterPanel::tr("allowed: %1").arg(allowedWords(spec).toHtmlEscaped());
    if (spec.kind != ParamKind::Switch && spec.kind != ParamKind::List && (spec.sliderMin > spec.min || spec.sliderMax < spec.max))
        tip += "<br>" + ParameterPanel::tr("The slider spans %1 to %2; type any allowed value into the box.")
                            .arg(localNumber(spec.sliderMin), localNumber(spec.sliderMax));
    tip += "<br>" + (spec.applies == Applies::Live ? ParameterPanel::tr("applies at once, while running") : ParameterPanel::tr("applies on reset"));
    tip += "<br>" + ParameterPanel::tr("on the command line and in files: %1").arg(QString("<tt>%1</tt>").arg(spec.name));
    if (std::string(spec.name) == "v_eps")
        tip += "<br>" + ParameterPanel::tr("The rolling-friction law &mu;<sub>r</sub> v/|v| (v the centre's velocity) is singular at rest; "
                                "|v| is taken as &radic;(|v|&sup2; + v<sub>&epsilon;</sub>&sup2;).");
    return tip;
}

// A value whose largest means "none": a time beyond any run (1e6 s, Free play's t_d) that never
// comes, the torque limit at its largest (no limit). The box says a word there ("never",
// "unlimited"), not 1000000.00, and takes the word typed in.
QString never() { return QCoreApplication::translate("gyro::ui::ParameterPanel", "never"); }
QString unlimited() { return QCoreApplication::translate("gyro::ui::ParameterPanel", "unlimited"); }

class WordAtMaximumBox final : public QDoubleSpinBox {
public:
    explicit WordAtMaximumBox(QString (*word)()) : m_word(word) {}
    QString textFromValue(double value) const override {
        return value >= maximum() ? m_word() : QDoubleSpinBox::textFromValue(value);
    }
    double valueFromText(const QString& text) const override {
        return text.trimmed() == m_word() ? maximum() : QDoubleSpinBox::valueFromText(text);
    }
    QValidator::State validate(QString& text, int& pos) const override {
        const QString typed = text.trimmed(), word = m_word();
        if (!typed.isEmpty() && word.startsWith(typed, Qt::CaseInsensitive))
            return typed.compare(word, Qt::CaseInsensitive) == 0 ? QValidator::Acceptable : QValidator::Intermediate;
        return QDoubleSpinBox::validate(text, pos);
    }

private:
    QString (*m_word)();
};

// A row's words, wrapped at the width the form gives them. QFormLayout sizes its labels by their
// size hint (their lines at the hint's width), not by their height at the width they are given,
// so a German label narrowed to the panel's column would lose its last line, the unit. The label
// asks for the height its lines need at its width each time that width or its font changes.
class RowLabel final : public QLabel {
public:
    explicit RowLabel(const QString& text) : QLabel(text) { setWordWrap(true); }

protected:
    void resizeEvent(QResizeEvent* event) override {
        QLabel::resizeEvent(event);
        askForItsLines();
    }
    void changeEvent(QEvent* event) override {
        QLabel::changeEvent(event);
        if (event->type() == QEvent::FontChange || event->type() == QEvent::StyleChange) askForItsLines();
    }

private:
    // QLabel's heightForWidth answers at least the minimum height: asked with the one set for a
    // larger text (presentation's), it kept that height after the text was small again (two
    // lines 175 px high). Asked here without it.
    void askForItsLines() {
        const int held = minimumHeight();
        setMinimumHeight(0);
        const int needs = heightForWidth(width());
        setMinimumHeight(needs > 0 ? needs : held);
    }
};

bool neverAtMaximum(const ParamSpec& spec) { return std::string(spec.unit) == "s" && spec.max >= 1e6; }

// tau_max: its slider is logarithmic over [sliderMin, sliderMax], and its last step is "unlimited".
bool unlimitedAtMaximum(const ParamSpec& spec) { return spec.max == kNoTorqueLimit && std::string(spec.unit) == "N m"; }

// The slider's position, 0 to kSliderSteps, for a value, and back.
double sliderFraction(const ParamSpec& spec, double v) {
    if (!unlimitedAtMaximum(spec)) return std::clamp((v - spec.sliderMin) / (spec.sliderMax - spec.sliderMin), 0.0, 1.0);
    if (v > spec.sliderMax) return 1.0;
    const double span = std::log(spec.sliderMax / spec.sliderMin);
    return std::clamp(std::log(std::max(v, spec.sliderMin) / spec.sliderMin) / span, 0.0, 1.0) * (kSliderSteps - 1) / kSliderSteps;
}
double sliderValue(const ParamSpec& spec, int position) {
    if (!unlimitedAtMaximum(spec)) return spec.sliderMin + (spec.sliderMax - spec.sliderMin) * position / kSliderSteps;
    if (position >= kSliderSteps) return spec.max;
    return spec.sliderMin * std::pow(spec.sliderMax / spec.sliderMin, static_cast<double>(position) / (kSliderSteps - 1));
}

int decimalsFor(double span) { return std::clamp(static_cast<int>(std::ceil(-std::log10(span / 1000.0))), 2, 7); }

}  // namespace

ParameterPanel::ParameterPanel(QWidget* parent) : QWidget(parent) {
    m_current = m_defaults = Parameters::defaults();
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    buildGroup("controller", tr("Controller"), this);
    buildGroup("path", tr("Path of the goal controller"), this);
    buildGroup("mass centres", tr("Mass-centre offsets"), this);
    buildGroup("friction", tr("Friction"), this);
    buildGroup("bodies", tr("Bodies and start (advanced: applies on reset)"), this);
    layout->addStretch();
    showParameters(m_current);
}

void ParameterPanel::buildGroup(const char* group, const QString& title, QWidget* into) {
    auto* box = new QGroupBox(title, into);
    box->setObjectName(QString("group-%1").arg(group).replace(' ', '-'));
    auto* form = new QFormLayout(box);
    form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    form->setRowWrapPolicy(QFormLayout::WrapLongRows);
    auto* error = new QLabel(box);
    error->setWordWrap(true);
    // Its colour by palette: a style sheet would fix the label's font at the one it was polished
    // with, and presentation's larger text would pass it by.
    QPalette red = error->palette();
    red.setColor(QPalette::WindowText, QColor(0xb0, 0x00, 0x20));
    error->setPalette(red);
    error->hide();
    m_groupErrors[group] = error;
    for (const auto& spec : parameterTable()) {
        if (std::string(spec.group) != group || spec.kind == ParamKind::Choice) continue;
        const int components = (spec.kind == ParamKind::Vector || spec.kind == ParamKind::Diagonal) ? 3 : 1;
        for (int c = 0; c < components; ++c) {
            Editor e{&spec, c};
            e.error = error;
            // A vector's words once, above its three components.
            const QString unit = *spec.unit ? QString(" (%1)").arg(unitText(spec.unit)) : QString();
            if (components == 3 && c == 0) {
                auto* heading = new RowLabel(wordsAndSymbol(spec) + unit);
                heading->setToolTip(tooltipFor(spec));
                form->addRow(heading);
            }
            QString label = components == 3 ? QString("&nbsp;&nbsp;&nbsp;%1 %2").arg(*spec.notation ? spec.notation : spec.name, QString("xyz"[c]))
                                            : wordsAndSymbol(spec) + unit;
            QWidget* field;
            if (spec.kind == ParamKind::List) {
                e.line = new QLineEdit;
                e.line->setObjectName(QString("param-%1").arg(spec.name));
                e.line->setPlaceholderText(decimalComma() ? "(x; y) (x; y) ..." : "x,y; x,y; ...");
                field = e.line;
            } else if (spec.kind == ParamKind::Switch) {
                e.check = new QCheckBox(parameterWords(spec));
                e.check->setObjectName(QString("param-%1").arg(spec.name));
                field = e.check;
            } else {
                field = new QWidget;
                auto* row = new QHBoxLayout(field);
                row->setContentsMargins(0, 0, 0, 0);
                e.slider = new QSlider(Qt::Horizontal);
                e.slider->setRange(0, kSliderSteps);
                e.spin = neverAtMaximum(spec)       ? new WordAtMaximumBox(never)
                         : unlimitedAtMaximum(spec) ? new WordAtMaximumBox(unlimited)
                                                    : new QDoubleSpinBox;
                e.spin->setRange(spec.min, spec.max);
                e.spin->setDecimals(decimalsFor(spec.sliderMax - spec.sliderMin));
                e.spin->setSingleStep((spec.sliderMax - spec.sliderMin) / 100.0);
                e.spin->setKeyboardTracking(false);
                e.spin->setMinimumWidth(90);
                const QString suffix = components == 3 ? QString("-%1").arg("xyz"[c]) : QString();
                e.slider->setObjectName(QString("slider-%1%2").arg(spec.name, suffix));
                e.spin->setObjectName(QString("param-%1%2").arg(spec.name, suffix));
                row->addWidget(e.slider, 1);
                row->addWidget(e.spin);
            }
            field->setToolTip(tooltipFor(spec));
            if (e.check) {
                form->addRow(field);  // the check box says what it is
            } else {
                auto* name = new RowLabel(label);
                name->setTextFormat(Qt::RichText);
                name->setToolTip(tooltipFor(spec));
                form->addRow(name, field);
            }
            m_editors.push_back(e);
            const Editor& stored = m_editors.back();
            const std::size_t index = m_editors.size() - 1;
            if (stored.line) {
                connect(stored.line, &QLineEdit::editingFinished, this, [this, index] { listEdited(m_editors[index]); });
            } else if (stored.check) {
                connect(stored.check, &QCheckBox::toggled, this,
                        [this, index](bool on) { edited(m_editors[index], on ? 1.0 : 0.0); });
            } else {
                connect(stored.slider, &QSlider::valueChanged, this, [this, index](int v) {
                    const Editor& ed = m_editors[index];
                    edited(ed, sliderValue(*ed.spec, v));
                });
                connect(stored.spin, &QDoubleSpinBox::valueChanged, this,
                        [this, index](double v) { edited(m_editors[index], v); });
            }
        }
    }
    auto* defaults = new QPushButton(tr("Defaults"));
    defaults->setObjectName(QString("defaults-%1").arg(group).replace(' ', '-'));
    defaults->setToolTip(tr("Back to the current preset's values for this group"));
    connect(defaults, &QPushButton::clicked, this, [this, group] { restoreGroup(group); });
    form->addRow(error);
    form->addRow(QString(), defaults);
    into->layout()->addWidget(box);
}

double ParameterPanel::valueOf(const Parameters& p, const Editor& e) const {
    return std::visit(
        [&](auto member) -> double {
            const auto& v = p.*member;
            using F = std::decay_t<decltype(v)>;
            if constexpr (std::is_same_v<F, double>) return v;
            else if constexpr (std::is_same_v<F, Vec3>) return v[e.component];
            else if constexpr (std::is_same_v<F, bool>) return v ? 1.0 : 0.0;
            else if constexpr (std::is_same_v<F, PointList>) return NAN;  // a list's editor reads its text (listEdited)
            else return static_cast<double>(v);
        },
        e.spec->field);
}

void ParameterPanel::setValue(Parameters& p, const Editor& e, double value) const {
    std::visit(
        [&](auto member) {
            auto& v = p.*member;
            using F = std::decay_t<decltype(v)>;
            if constexpr (std::is_same_v<F, double>) v = value;
            else if constexpr (std::is_same_v<F, Vec3>) v[e.component] = value;
            else if constexpr (std::is_same_v<F, bool>) v = value != 0.0;
            else if constexpr (std::is_same_v<F, PointList>) return;  // a list is set from its text (listEdited)
            else v = static_cast<F>(static_cast<int>(value));
        },
        e.spec->field);
}

void ParameterPanel::refreshEditor(const Editor& e) {
    if (e.line) {
        QSignalBlocker b(e.line);
        const QString text = listShown(formatParameter(m_current, *e.spec));
        if (e.line->text() != text) e.line->setText(text);
        return;
    }
    const double v = valueOf(m_current, e);
    if (e.check) {
        QSignalBlocker b(e.check);
        e.check->setChecked(v != 0.0);
        return;
    }
    QSignalBlocker b1(e.slider), b2(e.spin);
    e.spin->setValue(v);
    e.slider->setValue(static_cast<int>(std::lround(sliderFraction(*e.spec, v) * kSliderSteps)));
}

void ParameterPanel::edited(const Editor& e, double value) {
    if (m_updating) return;
    Parameters candidate = m_current;
    setValue(candidate, e, value);
    try {
        validate(candidate);  // the same rules as everywhere: every row's range, then the physics
    } catch (const InputError& err) {
        // Says what was refused and what is in force now, which the box shows again.
        const QString row = QString(e.spec->name) + (e.spec->kind == ParamKind::Vector || e.spec->kind == ParamKind::Diagonal
                                                         ? QString(" ") + "xyz"[e.component]
                                                         : QString());
        // Numbers as the box writes them, so that the message and the box agree.
        const auto shown = [&](double v) {
            return e.spin ? e.spin->textFromValue(v) : QString::fromStdString(formatNumber(v));
        };
        showRefusal(e, tr("%1 = %2 was not applied (%3). %1 stays %4.")
                           .arg(row, shown(value), QString::fromStdString(err.what()), shown(valueOf(m_current, e))));
        return;
    }
    hideMessages();
    const QString change = tr("%1 = %2 (was %3)").arg(rowName(e), valueText(e, value), valueText(e, valueOf(m_current, e)));
    m_current = candidate;
    refreshEditor(e);
    emit parametersEdited(candidate);
    emit changeMade(change);
}

void ParameterPanel::showRefusal(const Editor& e, const QString& text) {
    e.error->setText(text);
    e.error->show();
    refreshEditor(e);  // back to the value in force
    // The message sits under its group, often below the panel's visible part: scrolled to,
    // once the layout has placed it.
    QTimer::singleShot(0, e.error, [label = e.error] {
        for (QWidget* w = label->parentWidget(); w; w = w->parentWidget())
            if (auto* scroll = qobject_cast<QScrollArea*>(w)) {
                scroll->ensureWidgetVisible(label, 0, 8);
                break;
            }
    });
}

void ParameterPanel::listEdited(const Editor& e) {
    if (m_updating) return;
    Parameters candidate = m_current;
    const std::string file = listRead(e.line->text());
    const QString text = e.line->text().simplified();
    const QString before = listShown(formatParameter(m_current, *e.spec));
    if (file == formatParameter(m_current, *e.spec) || text == before) return;  // as shown: nothing changed
    try {
        setParameter(candidate, e.spec->name, file);  // the one reader of the rows' text
        validate(candidate);
    } catch (const InputError& err) {
        // In the window's words and the box's own form (the rule table's English described the
        // files' "x,y;x,y" to a German window that writes "(x; y)").
        showRefusal(e, decimalComma() ? tr("%1 = %2 was not applied (allowed: %3). %1 stays %4.")
                                            .arg(e.spec->name, text, allowedWords(*e.spec), before)
                                      : tr("%1 = %2 was not applied (%3). %1 stays %4.")
                                            .arg(e.spec->name, text, QString::fromStdString(err.what()), before));
        return;
    }
    hideMessages();
    m_current = candidate;
    refreshEditor(e);
    emit parametersEdited(candidate);
    emit changeMade(tr("%1 = %2 (was %3)").arg(e.spec->name, listShown(file), before));
}

QString ParameterPanel::rowName(const Editor& e) const {
    const bool components = e.spec->kind == ParamKind::Vector || e.spec->kind == ParamKind::Diagonal;
    return QString(e.spec->name) + (components ? QString(" ") + "xyz"[e.component] : QString());
}

// A value as its editor shows it: the box's digits, a switch's on or off, a choice's name.
QString ParameterPanel::valueText(const Editor& e, double value) const {
    if (e.spin) return e.spin->textFromValue(value);
    if (e.check) return value != 0 ? tr("on") : tr("off");
    if (e.combo) {
        const int i = static_cast<int>(std::lround(value));
        if (i >= 0 && i < e.combo->count()) return e.combo->itemText(i);
    }
    return QString::fromStdString(formatNumber(value));
}

void ParameterPanel::showParameters(const Parameters& p) {
    bool differs = !m_shownOnce;
    for (const auto& spec : parameterTable()) differs = differs || !sameParameter(p, m_current, spec);
    if (!differs) return;
    m_shownOnce = true;
    m_current = p;
    hideMessages();  // a refusal spoke of the values before these
    m_updating = true;
    for (const auto& e : m_editors) refreshEditor(e);
    m_updating = false;
}

void ParameterPanel::hideMessages() {
    for (auto& [group, label] : m_groupErrors) label->hide();
}

void ParameterPanel::restoreGroup(const char* group) {
    Parameters candidate = m_current;
    for (const auto& spec : parameterTable())
        if (std::string(spec.group) == group) copyParameter(candidate, m_defaults, spec);
    try {
        validate(candidate);
    } catch (const InputError& err) {
        m_groupErrors[group]->setText(QString::fromStdString(err.what()));
        m_groupErrors[group]->show();
        return;
    }
    hideMessages();
    m_current = candidate;
    m_updating = true;
    for (const auto& e : m_editors) refreshEditor(e);
    m_updating = false;
    emit parametersEdited(candidate);
}

}  // namespace gyro::ui
