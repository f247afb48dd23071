#pragma once

// The plots of one simulation run (the paper's Figs. 5-9 and S against time), drawn with
// QCustomPlot and written as PNG files. docs/simulate-cli.md shows and explains each one.
// QCustomPlot stays inside sim_plots.cpp: nothing here needs its header.

#include "common/error.h"
#include "field/field_model.h"
#include "field/field_params.h"
#include "plan/path_planner.h"
#include "sim/sim_result.h"

#include <QSize>
#include <QString>
#include <QStringList>

#include <array>

namespace sp::plots {

enum class SimPlot {
    Path,            ///< map: beds, field boundary, planned and actual path, wheel tracks (Figs. 5 and 7)
    Heading,         ///< target and actual heading, and their difference, against time (Fig. 6)
    LaneMargins,     ///< w_dl and w_dr against +/- (w_f/2 + tyre width/2), against time (Fig. 8)
    Steering,        ///< front and rear steering angles, actual and commanded, against time (Fig. 9)
    SlidingSurface,  ///< the sliding variable S of eq. (25), per component, against time
};

inline constexpr std::array<SimPlot, 5> kAllSimPlots = {SimPlot::Path, SimPlot::Heading, SimPlot::LaneMargins,
                                                         SimPlot::Steering, SimPlot::SlidingSurface};

/// "path.png", "heading.png", "lane-margins.png", "steering.png", "sliding-surface.png".
[[nodiscard]] QString fileName(SimPlot plot);

struct SimPlotOptions {
    QString filePrefix;  ///< put in front of every file name, e.g. "demo-bsmc-" gives "demo-bsmc-path.png"
    QString context;     ///< the second title line: what was run, e.g. "demo, BSMC, default disturbances, seed 1"
    QSize mapSizePx{1000, 1250};  ///< the map (SimPlot::Path), pixels; portrait, as the demo field is
    QSize timeSizePx{1200, 800};  ///< every plot against time, pixels
};

/// The size of a plot's PNG, pixels.
[[nodiscard]] QSize imageSize(SimPlot plot, const SimPlotOptions& options);

/// Draws one plot of `result` (a run of simulate() on `path`, `field` and `footprint`) and writes
/// it to `filePath` as PNG through QSaveFile, so a failed write leaves an existing file as it was.
///
/// Needs a QApplication, because QCustomPlot is a widget; without a display, create it on the
/// offscreen platform (QT_QPA_PLATFORM=offscreen). Fails (Error::Kind::Invalid) without one or
/// with fewer than two samples, and (Error::Kind::Io, naming the file) if the file cannot be
/// written.
[[nodiscard]] Expected<void> writeSimPlot(SimPlot plot, const SimResult& result, const PlannedPath& path,
                                          const FieldModel& field, const VehicleFootprint& footprint,
                                          const QString& filePath, const SimPlotOptions& options = {});

/// Writes all five plots into `dir` (created if missing), named options.filePrefix + fileName().
/// Returns the paths written, in the order of kAllSimPlots; stops at the first failure.
[[nodiscard]] Expected<QStringList> writeSimPlots(const SimResult& result, const PlannedPath& path,
                                                  const FieldModel& field, const VehicleFootprint& footprint,
                                                  const QString& dir, const SimPlotOptions& options = {});

}  // namespace sp::plots
