#pragma once

#include "common/error.h"

#include <numbers>

namespace sp {

/// Physical parameters of the planar vehicle model (Table I; READING-NOTES §4). SI units: kg,
/// kg m^2, m, N/rad, m/s^2. All are editable; validate() before building a VehicleModel.
struct VehicleParams {
    double massKg = 440.0;     ///< m
    double izKgM2 = 121.0;     ///< I_z, yaw moment of inertia about the centre of gravity
    double lf = 0.8;           ///< l_f, centre of gravity to front axle, m
    double lr = 0.8;           ///< l_r, centre of gravity to rear axle, m
    double track = 1.06;       ///< w, left to right wheel centre line, m
    double bodyLength = 2.4;   ///< l, body length (footprint only), m
    double cAlphaF = 765.79;   ///< C_alpha of the front axle, N/rad
    double cAlphaR = 765.79;   ///< C_alpha of the rear axle, N/rad
    double mu = 0.45;          ///< tyre-ground friction coefficient
    double g = 9.81;           ///< gravitational acceleration, m/s^2

    /// Low-speed treatment (docs/vehicle.md): below lowSpeedBlendStartMps (|v_x|, m/s) the plant
    /// is the kinematic (no-slip) four-wheel-steer model, above lowSpeedBlendEndMps the dynamic
    /// tyre model, and in between a smooth blend of the two. The slip angles of eqs. (18)-(19)
    /// divide by v_x and the tyre dynamics become arbitrarily stiff as v_x -> 0.
    double lowSpeedBlendStartMps = 0.05;
    double lowSpeedBlendEndMps = 0.10;

    /// L = l_f + l_r, m.
    [[nodiscard]] double wheelbase() const { return lf + lr; }
    /// Static normal load on the front axle, N_f = m g l_r / L (READING-NOTES §4), N.
    [[nodiscard]] double normalLoadFront() const { return massKg * g * lr / wheelbase(); }
    /// Static normal load on the rear axle, N_r = m g l_f / L (READING-NOTES §4), N.
    [[nodiscard]] double normalLoadRear() const { return massKg * g * lf / wheelbase(); }

    friend bool operator==(const VehicleParams&, const VehicleParams&) = default;
};

/// Limits and dynamics of the actuators. The defaults are chosen for a 440 kg electric field robot
/// driving at 0.1-1 m/s (docs/vehicle.md): steering motors of a small four-wheel-steer platform
/// reach about 60 deg/s with a lag of a few tens of milliseconds; 1 m/s^2 (about 0.1 g) is well
/// within the traction the tyres give (mu g = 4.4 m/s^2) and comfortable for a mounted implement.
struct ActuatorLimits {
    /// |delta| limit of each axle, rad. 30 deg, not 17.7 deg: r_m is the planning radius, not the
    /// steering limit (READING-NOTES §3); physical minimum radius L / (2 tan 30 deg) = 1.386 m.
    double steerMaxRad = 30.0 * std::numbers::pi / 180.0;
    /// |d delta / dt| limit of each axle, rad/s (60 deg/s).
    double steerRateMaxRadPerS = 60.0 * std::numbers::pi / 180.0;
    /// Time constant of the first-order lag from commanded to actual steering angle, s; 0 means no
    /// lag (the angle still obeys the rate limit).
    double steerLagS = 0.05;
    /// |a_x| limit of the commanded longitudinal acceleration, m/s^2 (drive and brake alike).
    double accelMaxMps2 = 1.0;

    friend bool operator==(const ActuatorLimits&, const ActuatorLimits&) = default;
};

/// Checks that every value is finite and physically meaningful (masses, lengths, stiffnesses, mu
/// and g > 0; 0 <= blend start < blend end). The error names the parameter in Error::field
/// ("massKg", "lf", ...) and in its sentence, with the value and unit.
[[nodiscard]] Expected<void> validate(const VehicleParams& p);
/// Checks 0 < steerMaxRad < 90 deg, steerRateMaxRadPerS > 0, steerLagS >= 0 and accelMaxMps2 > 0,
/// all finite. The error names the parameter in Error::field and in its sentence.
[[nodiscard]] Expected<void> validate(const ActuatorLimits& a);

}  // namespace sp
