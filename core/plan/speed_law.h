#pragma once

#include <algorithm>

namespace sp {

/// A piece's speed over time (docs/uturn.md, "Timing"): a smoothstep change from vIn to vCruise
/// over tUp, cruise, and a smoothstep change to vOut over tDown. v = v0 + (v1 - v0) (3x^2 - 2x^3):
/// the acceleration is continuous and zero at both ends of a change, peaking at
/// 1.5 (v1 - v0) / t_change. Speeds are magnitudes (m/s, >= 0); a reverse leg has the same law.
struct SpeedLaw {
    double vIn = 0.0, vCruise = 0.0, vOut = 0.0;
    double tUp = 0.0, tDown = 0.0, duration = 0.0;

    /// Integral of 3x^2 - 2x^3 from 0 to x.
    [[nodiscard]] static double ramp(double x) { return x * x * x - 0.5 * x * x * x * x; }

    [[nodiscard]] double upDistance() const { return 0.5 * (vIn + vCruise) * tUp; }
    [[nodiscard]] double downDistance() const { return 0.5 * (vCruise + vOut) * tDown; }
    [[nodiscard]] double length() const { return upDistance() + vCruise * (duration - tUp - tDown) + downDistance(); }
    /// Distance covered after time t (s, clamped to [0, duration]), m.
    [[nodiscard]] double distance(double t) const;
    /// Speed at time t (s, clamped to [0, duration]), m/s: the derivative of distance().
    [[nodiscard]] double speed(double t) const;
    /// The time at which the distance s is reached, s: safeguarded Newton iteration (distance is
    /// non-decreasing, its derivative the speed), to 1e-12 of the duration.
    [[nodiscard]] double timeAt(double s) const;
};

/// The law for a piece of length `len` (m) at speeds (m/s): cruise at `vCruise`, changes of peak
/// acceleration `accel` (m/s^2); if the changes do not fit in the piece, a lower cruise speed.
[[nodiscard]] SpeedLaw lawBySpeed(double len, double vIn, double vCruise, double vOut, double accel);

/// The law for a piece of length `len` (m) in the fixed time `duration` (s): changes over a quarter
/// of the time each, cruise speed from len = vC (tau - tUp/2 - tDown/2) + (vIn tUp + vOut tDown)/2.
[[nodiscard]] SpeedLaw lawByTime(double len, double vIn, double vOut, double duration);

}  // namespace sp
