#pragma once

#include "common/error.h"
#include "field/field_params.h"
#include "vehicle/vehicle_params.h"

#include <Eigen/Core>

#include <cstdint>
#include <numbers>

namespace sp {

/// The GNSS receiver (docs/simulator.md, "Sensing"). A fix is a measurement of the true pose
/// [X, Y, psi] (local frame, m, m, rad) taken every 1/rateHz seconds, starting at t = 0, with
/// independent Gaussian noise on X, Y and psi, and handed to the estimator latencyS later.
struct GnssConfig {
    double positionSigmaM = 0.01;                        ///< 1-sigma noise of X and of Y, each, m (RTK: 1 cm)
    double headingSigmaRad = 0.2 * std::numbers::pi / 180.0;  ///< 1-sigma heading noise, rad (dual-antenna RTK, ~1 m baseline)
    double rateHz = 10.0;                                ///< fixes per second, Hz (the period rounded to whole plant steps)
    double latencyS = 0.05;                              ///< delay from measurement to delivery, s (rounded to the plant step)

    friend bool operator==(const GnssConfig&, const GnssConfig&) = default;
};

/// Odometry: wheel encoders plus steering angles give the body velocities v_x, v_y, a gyro the yaw
/// rate r. Each sample is measured = (1 + scale) * true + bias + N(0, sigma^2), per channel, taken
/// at every controller update. Body frame, m/s and rad/s.
struct OdometryConfig {
    double speedScaleError = 0.01;        ///< relative scale error of v_x and v_y (wheel radius 1 % off)
    double yawRateScaleError = 0.005;     ///< relative scale error of r
    double vxBiasMps = 0.002;             ///< bias of v_x, m/s
    double vyBiasMps = 0.002;             ///< bias of v_y, m/s (a slightly misaligned wheel)
    double yawRateBiasRadPerS = 0.0005;   ///< gyro bias, rad/s (0.03 deg/s, a consumer MEMS gyro after calibration)
    double speedNoiseMps = 0.005;         ///< 1-sigma white noise of v_x and v_y per sample, m/s
    double yawRateNoiseRadPerS = 0.002;   ///< 1-sigma white noise of r per sample, rad/s

    friend bool operator==(const OdometryConfig&, const OdometryConfig&) = default;
};

/// What the controller is given as its state.
enum class EstimatorKind {
    Exact,          ///< the true pose and body velocities (no sensing at all; SimConfig::ideal())
    HoldFix,        ///< the latest GNSS fix held until the next one, odometry velocities; READING-NOTES
                    ///< §5 found it unstable at 0.5 m/s; kept to show the lag (docs/simulator.md)
    PropagatedFix,  ///< the latest fix propagated to the present with odometry, re-integrated over
                    ///< the latency (READING-NOTES §5)
    Kalman,         ///< an extended Kalman filter on [X, Y, psi] driven by odometry, with each fix
                    ///< fused at the time it was measured and the odometry since re-integrated
};

/// The pose estimator (docs/simulator.md, "Estimator"). The Kalman filter's noise model is what
/// the estimator *assumes*, kept apart from what the sensors really do (GnssConfig,
/// OdometryConfig), as on a real robot.
struct EstimatorConfig {
    EstimatorKind kind = EstimatorKind::Kalman;
    /// Assumed 1-sigma GNSS noise of X and Y (m) and of psi (rad) per fix. Floored internally at
    /// 1e-4 m and 1e-5 rad so that a noise-free receiver keeps the filter well conditioned.
    double assumedFixSigmaM = 0.01;
    double assumedFixHeadingSigmaRad = 0.2 * std::numbers::pi / 180.0;
    /// Assumed odometry error, as the rates at which it adds variance while integrating (the
    /// process noise Q per second): along each of X and Y, (assumedSpeedRelSigma |v|)^2 +
    /// assumedVelocitySigmaMps^2 in m^2/s, where |v| is the odometry speed; on psi,
    /// assumedYawRateSigmaRadPerS^2 in rad^2/s. They cover the scale errors, the biases and the
    /// sample noise of OdometryConfig, which the filter does not estimate.
    double assumedSpeedRelSigma = 0.02;          ///< dimensionless (relative to |v|); variance rate (0.02 |v|)^2
    double assumedVelocitySigmaMps = 0.003;      ///< m/s; variance rate 0.003^2 m^2/s
    double assumedYawRateSigmaRadPerS = 0.002;   ///< rad/s; variance rate 0.002^2 rad^2/s

    friend bool operator==(const EstimatorConfig&, const EstimatorConfig&) = default;
};

/// The plant differs from the controller's (nominal) model by these relative amounts:
/// plant value = nominal * (1 + fraction). The controller always keeps the nominal model.
struct MismatchConfig {
    double massFraction = 0.2;        ///< m: plant 20 % heavier (a full tank, a mounted implement)
    double izFraction = 0.2;          ///< I_z: 20 % more yaw inertia
    double cAlphaFraction = -0.2;     ///< C_alpha front and rear: 20 % softer tyres (soft soil)
    double muFraction = -0.2;         ///< mu: 20 % less grip (wet soil)

    /// The pattern the CLI's --mismatch F uses: mass and I_z by +F, C_alpha and mu by -F, i.e. the
    /// plant is heavier and grips less than the controller believes (the direction in which a
    /// nominal model is over-confident). F = 0.2 is READING-NOTES §5's 20 %.
    [[nodiscard]] static MismatchConfig uniform(double fraction);

    friend bool operator==(const MismatchConfig&, const MismatchConfig&) = default;
};

/// A constant external force as on a uniform slope: |F| = m_plant g sin(atan(grade)), pointing
/// down the slope, in a fixed direction of the local frame. It acts at the centre of gravity
/// (VehicleModel::step). On the demo field the rows run along +Y, so the default direction +X
/// pushes the robot across its rows.
struct SlopeConfig {
    double grade = 0.0;          ///< rise over run, dimensionless (0.05 = 5 %); sign flips the direction
    double downhillRad = 0.0;    ///< downhill direction, rad counter-clockwise from +X (local frame)

    friend bool operator==(const SlopeConfig&, const SlopeConfig&) = default;
};

/// Everything a simulation run is configured with besides the path, the field and the controller.
/// Default-constructed it is the default disturbance set of docs/simulator.md; ideal() turns every
/// disturbance off.
struct SimConfig {
    std::uint64_t seed = 1;        ///< seeds every random stream (GNSS and odometry noise), reproducibly
    double plantRateHz = 1000.0;   ///< RK4 rate of the plant, Hz; the controller period
                                   ///< (ControllerParams::controlPeriodS) must be a whole number of plant steps
    double settleTimeS = 5.0;      ///< the run lasts the path's duration plus this, s

    VehicleParams vehicle;         ///< the nominal model: what the controller is built with
    ActuatorLimits limits;         ///< actuator limits, the same for plant and controller
    MismatchConfig mismatch;       ///< how the plant differs from `vehicle`
    GnssConfig gnss;
    OdometryConfig odometry;
    EstimatorConfig estimator;
    SlopeConfig slope;
    /// Initial lateral offset of the robot from the path's start, m, positive to the left of the
    /// path's start direction. The robot starts at rest, heading along the path's start direction.
    double initialOffsetM = 0.0;

    /// All disturbances off: the controller gets the exact state (EstimatorKind::Exact), no
    /// mismatch, no noise, no bias, no latency, no slope, no offset. Rates and the vehicle stay.
    [[nodiscard]] static SimConfig ideal();

    /// Copies the footprint's geometry into the vehicle (track, body length, steering limit, and
    /// the wheelbase by scaling l_f and l_r alike) so that plant, controller and the metrics'
    /// footprint agree; simulate() refuses a footprint that disagrees.
    void applyFootprint(const VehicleFootprint& footprint);

    friend bool operator==(const SimConfig&, const SimConfig&) = default;
};

/// Checks every field: finite, in range (rates > 0, sigmas, biases' magnitudes and settle time
/// >= 0, latency in [0, 1] s, |grade| < 1, mismatch fractions in (-1, 1) with the plant's
/// parameters valid), and the vehicle and limits (validate()). The error names the field in Error::field using its path
/// ("gnss.latencyS", "mismatch.muFraction", "vehicle.massKg", ...) and in its sentence, with units.
[[nodiscard]] Expected<void> validate(const SimConfig& config);

/// The plant's parameters: config.vehicle with config.mismatch applied (C_alpha front and rear
/// alike). Not validated here; validate(config) checks them.
[[nodiscard]] VehicleParams plantParams(const SimConfig& config);

/// The slope force in the local frame, N: m_plant g sin(atan(grade)) along downhillRad.
[[nodiscard]] Eigen::Vector2d slopeForce(const SimConfig& config);

}  // namespace sp
