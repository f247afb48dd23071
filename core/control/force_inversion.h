#pragma once

#include "vehicle/tyre_model.h"
#include "vehicle/vehicle_model.h"
#include "vehicle/vehicle_params.h"

#include <Eigen/Core>

namespace sp {

/// Range of one axle's lateral force the tyre can give with the steering within its angle limit
/// (N, body frame): F(alpha) over alpha = g - delta, |delta| <= delta_max, |alpha| <= 90 deg.
struct ForceRange {
    double min = 0.0;
    double max = 0.0;
    [[nodiscard]] bool contains(double f) const { return f >= min && f <= max; }
};

/// Lateral forces of both axles, N.
struct AxleForces {
    double front = 0.0;
    double rear = 0.0;
};

/// Brings demanded axle forces into what the tyres can give while keeping the yaw moment's sign
/// (READING-NOTES §3). Inside both ranges the demand is returned unchanged. Otherwise, if zero force
/// is achievable on both axles, both forces are scaled by the same factor s in [0, 1], the largest
/// that fits: the ratio Fyf : Fyr, and so the ratio of lateral force to yaw moment and both signs,
/// is kept. If zero force is not achievable (the robot is sliding), each force is clamped to its
/// range; if that flips the sign of the yaw moment l_f Fyf - l_r Fyr, the corner of the ranges with
/// the largest yaw moment of the demanded sign is taken. `saturated` is set when the demand changed.
[[nodiscard]] AxleForces limitAxleForces(const AxleForces& demand, const ForceRange& front, const ForceRange& rear,
                                         double lf, double lr, bool& saturated);

/// The inversion of READING-NOTES §5 from body-frame accelerations to actuator commands, shared by
/// BSMC and feed-forward: u = [a_x, Fyf, Fyr] from B u = b, the tyre model inverted for the slip
/// angles, delta = slip-geometry term - alpha (eqs. (18)-(19)), and the angle limit with the
/// yaw-moment-preserving saturation. Below the low-speed range the slip geometry divides by a
/// vanishing v_x, so the steering comes from the kinematic no-slip inversion of a desired body
/// velocity instead (docs/controllers.md); between the two ranges the angles are blended. Driving
/// backwards (v_x < 0, a reverse leg) lies below the low-speed range: there the plant is the
/// kinematic model too (docs/vehicle.md), and the kinematic inversion, whose relations hold for
/// either sign of v_x, steers alone.
class ForceInversion {
public:
    ForceInversion(const VehicleParams& model, const ActuatorLimits& limits, double lowSpeedStartMps,
                   double lowSpeedEndMps);

    struct Result {
        ActuatorCommand cmd;
        AxleForces forces;  ///< the lateral forces the steering is meant to give, N
        bool saturated = false;
    };

    /// bodyAccel = [a_x (m/s^2), a_y = (Fyf + Fyr)/m (m/s^2), r' (rad/s^2)] = B u, the demanded
    /// body-frame accelerations; nu = [v_x, v_y, r], the state the slip geometry is evaluated at;
    /// nuKinematic = the body velocity wanted in the low-speed range; holdDeltaF/R (rad) = the angles
    /// to hold at a standstill (the previous command), where steering cannot correct anything;
    /// reverse = the reference drives backwards (the kinematic inversion then floors v_x at minus
    /// the standstill speed instead of plus). Never allocates.
    [[nodiscard]] Result invert(const Eigen::Vector3d& bodyAccel, const Eigen::Vector3d& nu,
                                const Eigen::Vector3d& nuKinematic, double holdDeltaF, double holdDeltaR,
                                bool reverse = false) const;

    /// Weight of the force inversion at v_x (m/s): 0 below the low-speed start, 1 above its end.
    [[nodiscard]] double dynamicWeight(double vx) const;

private:
    VehicleParams p_;
    ActuatorLimits lim_;
    TyreModel tyreF_, tyreR_;
    double lowStart_, lowEnd_;
};

/// Limits the commanded steering rate to ActuatorLimits::steerRateMaxRadPerS between consecutive
/// commands, so that what the controller asks is what the actuator can do.
class SteeringRateLimiter {
public:
    SteeringRateLimiter(double rateMaxRadPerS, double nominalPeriodS);
    void reset() { valid_ = false; }
    /// Limits cmd.deltaF / cmd.deltaR against the previous command (the first time against the
    /// current angles). Returns true if it changed the command.
    bool apply(ActuatorCommand& cmd, double t, double currentDeltaF, double currentDeltaR);
    /// The last command given (after limiting); `fallback` before the first (or after reset()).
    [[nodiscard]] double lastFront(double fallback) const { return valid_ ? lastF_ : fallback; }
    [[nodiscard]] double lastRear(double fallback) const { return valid_ ? lastR_ : fallback; }

private:
    double rateMax_, period_;
    bool valid_ = false;
    double lastT_ = 0.0, lastF_ = 0.0, lastR_ = 0.0;
};

}  // namespace sp
