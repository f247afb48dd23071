#pragma once

// One interactive plot of a simulation run for the simulation view. QCustomPlot stays inside the
// .cpp file (widgets/CMakeLists.txt: no public header includes qcustomplot.h).

#include "common/error.h"

#include <QPointF>
#include <QSize>
#include <QString>
#include <QStringList>
#include <QVector>
#include <QWidget>

#include <array>
#include <memory>

namespace sp {

struct SimResult;
struct SimRun;
/// A run's columns for one plot, full rate and thinned to the plot's width (SimPlotWidget::prepare).
struct SimPlotData;

enum class SimPlotKind {
    Heading,         ///< target psi_ref and actual psi against time (Fig. 6)
    LaneMargins,     ///< w_dl and w_dr against the bed edges +/- (w_f/2 + tyre width/2) (Fig. 8)
    CrossTrack,      ///< signed cross-track error to the closest point of the path
    Steering,        ///< actual front and rear steering angles against their limit (Fig. 9)
    SlidingSurface,  ///< S of eq. (25), per component, against +/- Phi
};

inline constexpr std::array<SimPlotKind, 5> kAllSimPlotKinds = {SimPlotKind::Heading, SimPlotKind::LaneMargins,
                                                                 SimPlotKind::CrossTrack, SimPlotKind::Steering,
                                                                 SimPlotKind::SlidingSurface};

/// A plot against time of the current run, with the previous run faded behind it (the ghost), a
/// vertical cursor at the playback time, zoom and pan (wheel, drag; double-click resets) and
/// export (PNG, PDF, CSV) from its menu button or context menu. A click without dragging asks to
/// seek to the time under the mouse.
///
/// Drawing stays cheap whatever the run's length: each series is thinned to a minimum and a
/// maximum per pixel column of the visible time range, and moving the cursor redraws only the
/// cursor's own layer.
class SimPlotWidget : public QWidget {
    Q_OBJECT

public:
    explicit SimPlotWidget(SimPlotKind kind, QWidget* parent = nullptr);
    ~SimPlotWidget() override;

    [[nodiscard]] SimPlotKind kind() const { return kind_; }
    [[nodiscard]] QString title() const;
    /// Labels the time axis "t (s)"; in a stack of plots only the lowest needs it.
    void setTimeAxisLabelVisible(bool visible);

    /// Shows `current` and, faded, `ghost` (either may be null) and redraws once.
    void setRuns(std::shared_ptr<const SimRun> current, std::shared_ptr<const SimRun> ghost);
    /// The columns setRuns() draws for `result`, thinned for a plot `columns` pixels wide
    /// (thinningColumns()). Touches no widget: SimulationView's worker calls it, so that a new
    /// run reaches the GUI thread ready to draw (SimRun::plots). setRuns() makes them itself for
    /// a run without them, and thins again when the width or the visible time range differs.
    [[nodiscard]] static std::shared_ptr<const SimPlotData> prepare(SimPlotKind kind, const SimResult& result, int columns);
    /// prepare() for every kind (indexed by SimPlotKind), sharing one time column.
    [[nodiscard]] static std::array<std::shared_ptr<const SimPlotData>, 5> prepareAll(const SimResult& result,
                                                                                       const std::array<int, 5>& columns);
    /// The number of buckets a run is thinned to for this plot as it is laid out now.
    [[nodiscard]] int thinningColumns() const;

    /// Moves the time cursor to tS (s).
    void setCursorTime(double tS);
    /// The time the cursor line is drawn at, s (read back from the plot, for tests).
    [[nodiscard]] double cursorTime() const;
    /// Shows [t0S, t1S] on the time axis (the plots of a view keep one time range).
    void setTimeRange(double t0S, double t1S);
    /// Back to the whole run on the time axis and the default value range.
    void resetView();

    /// The CSV columns of this plot, each with its unit ("t_s", "psi_deg", ...).
    [[nodiscard]] QStringList csvColumns() const;
    /// The points drawn for the series of CSV column `column` (thinned; NaN marks a gap), of the
    /// current run or of the ghost. Empty for an unknown column.
    [[nodiscard]] QVector<QPointF> plottedSeries(const QString& column, bool ghost = false) const;

    /// Writes the plot as it is shown. `size` in pixels; empty: the widget's size, at least 1200 x 400.
    /// Through QSaveFile; fails (Error::Kind::Io, naming the file) if it cannot be written.
    [[nodiscard]] Expected<void> exportPng(const QString& path, QSize size = {}) const;
    [[nodiscard]] Expected<void> exportPdf(const QString& path) const;
    /// Writes the current run's samples of this plot at full rate, one column per csvColumns().
    [[nodiscard]] Expected<void> exportCsv(const QString& path) const;

signals:
    void seekRequested(double tS);
    void timeRangeChanged(double t0S, double t1S);
    /// Something for the status bar (an export that worked).
    void message(const QString& text);

private:
    struct Impl;
    void exportWithDialog(int format);

    SimPlotKind kind_;
    std::unique_ptr<Impl> d_;
};

}  // namespace sp
