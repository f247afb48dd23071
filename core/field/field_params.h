#pragma once

#include "common/error.h"

#include <QString>

#include <numbers>
#include <optional>

namespace sp {

/// Field geometry, Table II (READING-NOTES §3). Metres.
struct FieldParams {
    double wf = 0.8;     ///< w_f: bed (crop strip) width
    double wp = 2.797;   ///< w_p: furrow width between beds
    double ww = 0.13;    ///< w_w: design clearance of a wheel centre line to the bed edge (Table II)
    double wb = 5.0;     ///< w_b: headland depth beyond the bed ends
    double rm = 2.5;     ///< r_m: planning turn radius of the U-turn (not the steering limit)

    /// Distance between neighbouring row centre lines, w_f + w_p.
    [[nodiscard]] double rowSpacing() const { return wf + wp; }

    friend bool operator==(const FieldParams&, const FieldParams&) = default;
};

/// The parts of the vehicle the planner and the checks need (Table I; READING-NOTES §3).
/// Metres and radians. The full dynamic model comes with core/vehicle.
struct VehicleFootprint {
    double track = 1.06;        ///< w: distance between left and right wheel centre lines
    double bodyLength = 2.4;    ///< l: body length, for the footprint
    double wheelbase = 1.6;     ///< L = l_f + l_r
    double tyreWidth = 0.0;     ///< tyre width; a wheel is on a bed when |w_d| < w_f/2 + tyreWidth/2
    double steerLimitRad = 30.0 * std::numbers::pi / 180.0;  ///< delta_max, per axle
    /// The robot may drive backwards, so the planner may use a three-point turn (K-turn) with a
    /// reverse leg where no forward turn fits the headland (docs/uturn.md).
    bool canReverse = true;
    /// The fastest the robot may drive along a row, m/s: what its drive and the crop allow (a
    /// mounted implement, spray drift). The checks flag a row driven faster (docs/field-and-checks.md).
    double maxRowSpeedMps = 1.0;
    /// The fastest it may drive in a headland turn, m/s (at r_m = 1.785 m, 0.6 m/s is 0.2 m/s² of
    /// lateral acceleration, a twentieth of what the tyres grip with).
    double maxTurnSpeedMps = 0.6;

    /// Kinematic minimum turning radius of the four-wheel-steered robot in opposite-phase
    /// steering, L / (2 tan(delta_max)) (READING-NOTES §3): 1.386 m with the defaults.
    [[nodiscard]] double physicalMinRadius() const;

    friend bool operator==(const VehicleFootprint&, const VehicleFootprint&) = default;
};

/// Checks that every value is finite and in its physical range (widths > 0, 0 < delta_max < 90 deg,
/// ...). The error names the parameter ("w_f", "track", ...) in Error::field.
[[nodiscard]] Expected<void> validate(const FieldParams& p);
[[nodiscard]] Expected<void> validate(const VehicleFootprint& v);

/// Clearance of a wheel centre line to the bed edge that the vehicle actually has when it runs
/// centred on a bed, w/2 - w_f/2 (m; READING-NOTES §3): 0.13 m with Tables I and II.
[[nodiscard]] double wheelClearance(const FieldParams& field, const VehicleFootprint& vehicle);

/// A Table II w_w that disagrees with w/2 - w_f/2 is not an error (w_w is only a design figure; the
/// checks use the geometry), but it usually means a mistyped parameter. Returns a sentence for the
/// user when |w_w - (w/2 - w_f/2)| > toleranceM (m), otherwise nullopt.
[[nodiscard]] std::optional<QString> wheelClearanceWarning(const FieldParams& field, const VehicleFootprint& vehicle,
                                                           double toleranceM = 1e-3);

}  // namespace sp
