#pragma once

#include "control/controller.h"
#include "sim_settings.h"

#include <QWidget>

#include <vector>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QGridLayout;
class QLabel;
class QSlider;
class QSpinBox;

namespace sp {

/// The controller and its gains (C1, h, k, rho_bar, Phi), the nominal vehicle model (Table I) and
/// the disturbance set, each with its unit and a tooltip. Gains have a spin box and a slider
/// (logarithmic over the gain's range). The panel shows a Tuning (setTuning) and says what the
/// user changed (edited) at once, so that the view re-simulates while a slider moves; it keeps no
/// state of its own beyond what it shows: the document's tuning is the truth (commands::setTuning).
class TuningPanel : public QWidget {
    Q_OBJECT

public:
    explicit TuningPanel(QWidget* parent = nullptr);

    /// What the panel shows: the tuning last set, with the user's changes since.
    [[nodiscard]] Tuning tuning() const;
    /// Shows `tuning` without signalling edited().
    void setTuning(const Tuning& tuning);

    /// The spin box of a vehicle-model parameter by its key ("mass", "iz", "c_alpha_f",
    /// "c_alpha_r", "mu"), for tests and tools.
    [[nodiscard]] QDoubleSpinBox* vehicleSpinBox(const QString& key) const;
    /// The spin box of a gain by its key ("C1", "h", "k", "rho_bar", "Phi"), for tests and tools.
    [[nodiscard]] QDoubleSpinBox* gainSpinBox(const QString& key) const;
    [[nodiscard]] QSlider* gainSlider(const QString& key) const;

signals:
    /// The user changed the controller, a gain, the model or a disturbance: `tuning` is what the
    /// panel shows now, `what` names the changed setting for people ("C1", "GNSS noise").
    void edited(const Tuning& tuning, const QString& what);

private:
    struct Gain {
        QString key;
        double ControllerParams::*member;
        double min, max;
        bool logarithmic;
        QDoubleSpinBox* spin;
        QSlider* slider;
    };
    void addGain(QGridLayout* grid, const QString& key, const QString& label, double ControllerParams::*member,
                 double min, double max, int decimals, const QString& unit, const QString& tip);
    void updateEnabled();
    void userChanged(const QString& what);

    Tuning shown_;  // the last tuning set; keeps the gains the panel has no widget for
    bool setting_ = false;
    QComboBox* controller_;
    QLabel* gainNote_;
    std::vector<Gain> gains_;
    QCheckBox* ideal_;
    QDoubleSpinBox* gnssNoise_;
    QDoubleSpinBox* latency_;
    QDoubleSpinBox* mismatch_;
    QDoubleSpinBox* slope_;
    QDoubleSpinBox* offset_;
    QSpinBox* seed_;
    QDoubleSpinBox* mass_;
    QDoubleSpinBox* iz_;
    QDoubleSpinBox* cAlphaF_;
    QDoubleSpinBox* cAlphaR_;
    QDoubleSpinBox* mu_;
};

}  // namespace sp
