#pragma once

#include "sim/sim_metrics.h"

#include <QTableWidget>

#include <optional>

namespace sp {

/// The metrics that tuning by eye needs, for the current run, the previous run and a baseline
/// controller side by side: cross-track RMS and max, minimum lane margin and chattering
/// (steering total variation and high-frequency share), each with its unit.
class MetricsTable : public QTableWidget {
    Q_OBJECT

public:
    enum Column { Current = 0, Previous = 1, Baseline = 2 };
    static constexpr int kRows = 5;

    explicit MetricsTable(QWidget* parent = nullptr);

    /// Fills a column; nullopt shows a dash (no run) and `pending` says it is being computed.
    void setColumn(Column column, const std::optional<SimMetrics>& metrics, bool pending = false);
    void setBaselineName(const QString& name);
    /// The shown text of a cell, for tests.
    [[nodiscard]] QString cellText(int row, Column column) const;

    [[nodiscard]] QSize sizeHint() const override;
};

}  // namespace sp
