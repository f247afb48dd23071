#pragma once

#include "field/field_model.h"
#include "field/field_params.h"
#include "sim/sim_result.h"

#include <QJsonObject>
#include <QString>

#include <span>
#include <utility>
#include <vector>

namespace sp {

/// Options of the metrics (docs/simulator.md, "Metrics").
struct MetricsOptions {
    double convergeBandM = 0.02;  ///< |cross-track| below this ...
    double convergeHoldS = 2.0;   ///< ... for this long counts as converged, s
    double hfCutoffHz = 2.0;      ///< steering power above this is "high frequency", Hz
};

/// The metrics of one run, computed from its time series (docs/simulator.md documents each one
/// with its JSON key). Lengths in m, angles in rad, times in s. A value with nothing to measure
/// (a margin on a path without rows, a converge time that never came) is NaN.
struct SimMetrics {
    // Cross-track error to the closest point of the path (SimSample::crossTrack), whole run.
    double crossTrackRmsM = 0.0;
    double crossTrackMaxM = 0.0;   ///< max |.|
    double crossTrackP95M = 0.0;   ///< 95th percentile of |.| (linear interpolation between order statistics)
    // The same split by where the closest point lies: on Row segments (over a bed) and on Turn
    // segments (headland); NaN where the run has no sample of that kind.
    double crossTrackRowRmsM = 0.0;
    double crossTrackRowMaxM = 0.0;
    double crossTrackTurnRmsM = 0.0;
    double crossTrackTurnMaxM = 0.0;
    double alongTrackRmsM = 0.0;
    double alongTrackMaxM = 0.0;   ///< max |.|
    double headingRmsRad = 0.0;    ///< of SimSample::headingError
    double headingMaxRad = 0.0;    ///< max |.|

    // Lane margins on Row segments: min over the run of |w_d| - (w_f/2 + tyreWidth/2), m; < 0 means
    // that side's wheel track ran onto the worked bed.
    double minLaneMarginLeftM = 0.0;
    double minLaneMarginRightM = 0.0;
    double minLaneMarginM = 0.0;       ///< min of left and right
    double minLaneMarginTS = 0.0;      ///< when, s
    // Distance travelled over any bed, whole run: per side the longer of its front and rear
    // wheel's, m; wheelOnBedM is left + right (as PathReport::wheelOnBedM).
    double wheelOnBedLeftM = 0.0;
    double wheelOnBedRightM = 0.0;
    double wheelOnBedM = 0.0;
    // Headland: on Turn segments (by the closest point), the distance the centre of gravity
    // travels while a footprint corner lies outside the field boundary, m; and the worst corner
    // clearance to the boundary there (m, < 0 outside; NaN without Turn segments).
    double outsideHeadlandM = 0.0;
    double headlandWorstClearanceM = 0.0;

    // Chattering of the commanded steering angles: total variation per second (rad/s), and the
    // share of the (mean-removed) signal's power above hfCutoffHz.
    double steerTvFrontRadPerS = 0.0;
    double steerTvRearRadPerS = 0.0;
    double steerTvRadPerS = 0.0;       ///< front + rear
    double steerHfShareFront = 0.0;
    double steerHfShareRear = 0.0;
    double steerHfShare = 0.0;         ///< front and rear power pooled
    double steerTvActualRadPerS = 0.0; ///< front + rear, of the actual (lagged, rate-limited) angles

    // Control effort: RMS of the actual steering rates (front and rear pooled), of the commanded
    // a_x, and the share of updates with a limit cutting the controller's demand.
    double steerRateRmsRadPerS = 0.0;
    double axRmsMps2 = 0.0;
    double saturatedShare = 0.0;

    /// First time from which |cross-track| < convergeBandM holds for convergeHoldS, s; NaN never.
    double convergeTimeS = 0.0;
    /// Integral of |cross-track| dt from 0 to convergeTimeS (to the end if it never converges), m s.
    double reachingIntegralMS = 0.0;

    double durationS = 0.0;        ///< run length, s
    double simWallTimeS = 0.0;     ///< SimResult::wallTimeS
};

/// Computes the metrics of an annotated run (SimResult from simulate(), or a series passed through
/// annotateSeries()) on the field it ran on; the path enters through the annotation. The wheels
/// sit result.config.vehicle.lf ahead of the pose and footprint.wheelbase - lf behind it. The
/// series needs at least two samples at a constant period; otherwise the per-second and spectral
/// values are 0.
[[nodiscard]] SimMetrics computeMetrics(const SimResult& result, const FieldModel& field,
                                        const VehicleFootprint& footprint, const MetricsOptions& options = {});

/// Total variation of x per second: sum |x_{k+1} - x_k| / ((n - 1) dt), in x's unit per second.
/// 0 for fewer than two samples or dt <= 0.
[[nodiscard]] double totalVariationPerSecond(std::span<const double> x, double dt);

/// Share (0..1) of the power of x (sampled every dt seconds, mean removed) at frequencies above
/// cutoffHz, from a radix-2 FFT of x zero-padded to a power of two (docs/simulator.md). Bins
/// strictly above the cutoff count as high. 0 for a constant signal or fewer than two samples.
[[nodiscard]] double highFrequencyShare(std::span<const double> x, double dt, double cutoffHz);

/// First t_i such that |e_j| < band for every sample j with t_i <= t_j <= t_i + hold, and the
/// series reaches t_i + hold; NaN if there is none. t ascending, same size as e.
[[nodiscard]] double convergeTime(std::span<const double> t, std::span<const double> e, double band, double hold);

/// The metrics as a flat list of (key, value) in a stable order, with the keys of
/// docs/simulator.md (cross_track_rms_m, ...). NaN stays NaN.
[[nodiscard]] std::vector<std::pair<QString, double>> toKeyValues(const SimMetrics& m);
/// The same as one flat JSON object; NaN and infinities become null.
[[nodiscard]] QJsonObject toJson(const SimMetrics& m);

}  // namespace sp
