// The sliders, generated from the parameter table: every row gets an editor with its unit,
// range and description; live rows apply at once, at-reset rows on the next reset. A value
// that makes the set unphysical is refused here, with the reason shown, and never sent.
#pragma once

#include "core/physics/parameters.h"

#include <QWidget>

#include <functional>
#include <map>
#include <vector>

class QLabel;
class QSlider;
class QDoubleSpinBox;
class QCheckBox;
class QComboBox;
class QLineEdit;

namespace gyro::ui {

class ParameterPanel : public QWidget {
    Q_OBJECT

public:
    explicit ParameterPanel(QWidget* parent = nullptr);

    // Shows p (from the simulation) without sending anything back.
    void showParameters(const Parameters& p);
    // The values a group's Defaults button restores (the current preset's).
    void setDefaults(const Parameters& p) { m_defaults = p; }
    const Parameters& shown() const { return m_current; }

signals:
    void parametersEdited(const gyro::Parameters& p);
    // With parametersEdited: the change in words as the box writes the numbers, "mu = 0.02 (was 0.8)".
    void changeMade(const QString& change);

private:
    struct Editor {
        const ParamSpec* spec;
        int component;  // 0..2 for vectors, 0 otherwise
        QSlider* slider = nullptr;
        QDoubleSpinBox* spin = nullptr;
        QCheckBox* check = nullptr;
        QComboBox* combo = nullptr;
        QLineEdit* line = nullptr;  // a list's text, "x,y; x,y"
        QLabel* error = nullptr;  // the group's message line
    };
    void buildGroup(const char* group, const QString& title, QWidget* into);
    void edited(const Editor& e, double value);
    void listEdited(const Editor& e);
    void refreshEditor(const Editor& e);
    double valueOf(const Parameters& p, const Editor& e) const;
    QString rowName(const Editor& e) const;  // "mu", "w_d y"
    QString valueText(const Editor& e, double value) const;
    void setValue(Parameters& p, const Editor& e, double value) const;
    void restoreGroup(const char* group);
    void hideMessages();
    void showRefusal(const Editor& e, const QString& text);

    std::vector<Editor> m_editors;
    std::map<std::string, QLabel*> m_groupErrors;
    Parameters m_current;
    Parameters m_defaults;
    bool m_updating = false;
    bool m_shownOnce = false;
};

}  // namespace gyro::ui
