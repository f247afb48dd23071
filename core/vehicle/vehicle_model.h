#pragma once

#include "vehicle/tyre_model.h"
#include "vehicle/vehicle_params.h"

#include <Eigen/Core>

namespace sp {

/// The true state of the plant. Local frame: X east-like, Y north-like (m), psi counter-clockwise
/// from +X (rad); body frame: v_x forward, v_y to the left (m/s), r = psi' (rad/s).
struct PlantState {
    Eigen::Vector3d pose = Eigen::Vector3d::Zero();  ///< X, Y (m, local frame), psi (rad)
    Eigen::Vector3d nu = Eigen::Vector3d::Zero();    ///< v_x, v_y (m/s, body frame), r (rad/s)
    double deltaF = 0.0;                             ///< actual front steering angle, rad (left positive)
    double deltaR = 0.0;                             ///< actual rear steering angle, rad (left positive)
};

/// What a controller asks of the actuators.
struct ActuatorCommand {
    double deltaF = 0.0;  ///< commanded front steering angle, rad (left positive)
    double deltaR = 0.0;  ///< commanded rear steering angle, rad (left positive)
    double ax = 0.0;      ///< commanded longitudinal acceleration, m/s^2 (body x)
};

/// Forces and slip angles at the end of a step, for logging. Body frame, N and rad.
struct PlantOutputs {
    double Fyf = 0.0;     ///< lateral force of the front axle, N, times dynamicWeight (0 in the kinematic range)
    double Fyr = 0.0;     ///< lateral force of the rear axle, N
    double Fx = 0.0;      ///< total longitudinal force Fxf + Fxr = m a_x (limited), N
    double alphaF = 0.0;  ///< front slip angle, rad (0 in the kinematic range)
    double alphaR = 0.0;  ///< rear slip angle, rad
    double dynamicWeight = 1.0;  ///< 1: dynamic tyre model, 0: kinematic model, in between: blend
};

/// Slip-geometry terms of eqs. (18)-(19): the direction of each axle's velocity in the body frame,
/// atan((v_y + l_f r) / v_x) and atan((v_y - l_r r) / v_x) (rad), so that alpha = term - delta.
/// The paper's (v_y + l_f r)/v_x is the small-angle form of this; the arctangent keeps the
/// low-speed limit exactly kinematic (radius L / (2 tan delta) in opposite phase). Only meaningful
/// for |v_x| > 0; returns 0 for the axle whose numerator and v_x are both 0.
[[nodiscard]] double slipGeometryFront(const Eigen::Vector3d& nu, double lf);
[[nodiscard]] double slipGeometryRear(const Eigen::Vector3d& nu, double lr);

/// The planar four-wheel-steer model of READING-NOTES §4 with the brush tyre of eqs. (16)-(17),
/// per-axle normal loads, first-order steering actuators and a kinematic low-speed range
/// (docs/vehicle.md):
///   v_x' = (Fxf + Fxr)/m + r v_y,  v_y' = (Fyf + Fyr)/m - r v_x,  r' = (l_f Fyf - l_r Fyr)/I_z,
///   X' = v_x cos psi - v_y sin psi,  Y' = v_x sin psi + v_y cos psi,  psi' = r.
class VehicleModel {
public:
    /// Parameters must be valid (validate() them first); the model keeps copies.
    VehicleModel(const VehicleParams& params, const ActuatorLimits& limits);

    /// Advances `s` by dt (s, > 0) with a fixed-step RK4. The steering command is clamped to
    /// +-steerMaxRad, passed through the first-order lag and the rate limit (exactly, over the
    /// step; the angle moves linearly within the step), a_x is clamped to +-accelMaxMps2.
    /// externalForceGlobal (N, local frame, e.g. m g sin(slope) across the slope) acts at the
    /// centre of gravity; in the kinematic range only its longitudinal component acts (the tyres
    /// hold the rest, as static friction does at rest). Allocates nothing and never throws. A
    /// non-finite command or force is treated as zero, so the state stays finite.
    /// `out`, if given, receives the forces and slip angles at the end of the step.
    void step(PlantState& s, const ActuatorCommand& u, const Eigen::Vector2d& externalForceGlobal, double dt,
              PlantOutputs* out = nullptr) const;

    /// `steps` consecutive step()s of dt with the command and the force held, as the simulator
    /// runs the plant between controller updates. The same RK4 steps, equal to calling step()
    /// `steps` times up to rounding (a few 1e-16 relative): the heading's cosine and sine and the
    /// steering angles' tangents are carried from one step to the next by exact angle-addition
    /// updates instead of fresh library calls (READING-NOTES §4 model, docs/vehicle.md). steps <= 0
    /// does nothing. Allocates nothing and never throws.
    void advance(PlantState& s, const ActuatorCommand& u, const Eigen::Vector2d& externalForceGlobal, double dt,
                 int steps) const;

    /// Tyre forces and slip angles of a state (N, rad), as step() reports them.
    [[nodiscard]] PlantOutputs outputs(const PlantState& s, double axCommand = 0.0) const;

    /// Weight of the dynamic model at longitudinal speed vx (m/s): 0 below
    /// lowSpeedBlendStartMps, 1 above lowSpeedBlendEndMps, a C1 smoothstep in between.
    [[nodiscard]] double dynamicWeight(double vx) const;

    [[nodiscard]] const VehicleParams& params() const { return p_; }
    [[nodiscard]] const ActuatorLimits& limits() const { return lim_; }
    [[nodiscard]] const TyreModel& tyreFront() const { return tyreF_; }
    [[nodiscard]] const TyreModel& tyreRear() const { return tyreR_; }

private:
    VehicleParams p_;
    ActuatorLimits lim_;
    TyreModel tyreF_;
    TyreModel tyreR_;
    // Reciprocals and ratios for step(): divisions are the slowest arithmetic of the step.
    double invMass_, invIz_, invBlendWidth_;
    double invL_, lrOverL_, lfOverL_;  // 1/L, l_r/L, l_f/L of the kinematic range
    double invSteerLag_;               // 1/steerLagS (0 without a lag)
};

}  // namespace sp
