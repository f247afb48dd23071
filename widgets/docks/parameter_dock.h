#pragma once

#include <QDockWidget>

class QDoubleSpinBox;
class QCheckBox;
class QComboBox;
class QLineEdit;
class QLabel;

namespace sp {

class MissionDocument;

/// The planning parameters with their units: vehicle footprint (Table I), field (Table II),
/// path style and timing, and the mission CRS. Spin boxes bound each value to its physical range; each change is
/// one command, and a refused one (e.g. a wheelbase of zero) is reported and shown back as it was.
class ParameterDock : public QDockWidget {
    Q_OBJECT

public:
    explicit ParameterDock(MissionDocument* doc, QWidget* parent = nullptr);

    /// The path-style selector (paper spline / straight rows), for tests.
    [[nodiscard]] QComboBox* pathStyleBox() const { return pathStyle_; }
    /// The spin box of a parameter by its key ("track", "w_p", "segment_time", ...), for tests.
    [[nodiscard]] QDoubleSpinBox* spinBox(const QString& key) const;

signals:
    void message(const QString& text);

private:
    QDoubleSpinBox* addSpin(const QString& key, double min, double max, double step, int decimals,
                            const QString& suffix, const QString& tip);
    void refresh();
    void applyVehicle();
    void applyField();
    void applyTiming();
    void applyCrs();

    MissionDocument* doc_;
    QWidget* page_;
    QCheckBox* fixedTime_;
    QComboBox* pathStyle_;
    QLineEdit* epsg_;
    QLabel* crsName_;
    bool refreshing_ = false;
};

}  // namespace sp
