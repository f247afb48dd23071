#pragma once

#include <QDockWidget>

class QDoubleSpinBox;
class QCheckBox;
class QComboBox;
class QLineEdit;
class QLabel;
class QSpinBox;

namespace sp {

class MissionDocument;

/// The planning parameters with their units: vehicle footprint (Table I) and whether it may
/// reverse, field (Table II), path style, row order, anchor pairing and timing, and the mission
/// CRS. Spin boxes bound each value to its physical range; each change is one command, and a
/// refused one (e.g. a wheelbase of zero) is reported and shown back as it was. When the plan's
/// checks fail because of the paper's style, a line under the style box says so, with the figure.
class ParameterDock : public QDockWidget {
    Q_OBJECT

public:
    explicit ParameterDock(MissionDocument* doc, QWidget* parent = nullptr);

    /// The path-style selector (paper spline / straight rows), for tests.
    [[nodiscard]] QComboBox* pathStyleBox() const { return pathStyle_; }
    /// The row-order selector (auto, serpentine, skip K, as surveyed) and its K, for tests.
    [[nodiscard]] QComboBox* rowOrderBox() const { return rowOrder_; }
    [[nodiscard]] QSpinBox* skipBox() const { return skip_; }
    /// The anchor-pairing selector (geometry, driving), for tests.
    [[nodiscard]] QComboBox* anchorOrderBox() const { return anchorOrder_; }
    /// "May reverse (K-turns)", for tests.
    [[nodiscard]] QCheckBox* canReverseBox() const { return canReverse_; }
    /// The line beside the path style that says when the paper's style fails the checks (rich
    /// text, with a link that switches to straight rows); empty (and hidden) otherwise.
    [[nodiscard]] QString styleHint() const;
    /// The spin box of a parameter by its key ("track", "w_p", "segment_time", ...), for tests.
    [[nodiscard]] QDoubleSpinBox* spinBox(const QString& key) const;

signals:
    void message(const QString& text);

private:
    QDoubleSpinBox* addSpin(const QString& key, double min, double max, double step, int decimals,
                            const QString& suffix, const QString& tip);
    void refresh();
    void refreshHint();
    void applyVehicle();
    void applyRowOrder();
    void applyField();
    void applyTiming();
    void applyCrs();

    MissionDocument* doc_;
    QWidget* page_;
    QCheckBox* fixedTime_;
    QComboBox* pathStyle_;
    QLabel* styleHint_;
    QComboBox* rowOrder_;
    QSpinBox* skip_;
    QComboBox* anchorOrder_;
    QCheckBox* canReverse_;
    QLineEdit* epsg_;
    QLabel* crsName_;
    bool refreshing_ = false;
};

}  // namespace sp
