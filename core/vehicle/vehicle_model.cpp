#include "vehicle/vehicle_model.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace sp {

namespace {

// Time constant with which the kinematic range pulls v_y and r onto the no-slip values of the
// current steering angles (docs/vehicle.md). Short against the 0.1 s the robot takes to cross the
// blend range, long against the 1 ms plant step (RK4 needs dt / tau < 2.78 to be stable).
constexpr double kKinematicRelaxS = 0.02;

double finiteOr(double v, double fallback) { return std::isfinite(v) ? v : fallback; }

// Everything that stays constant over one step.
struct StepInputs {
    double deltaF0, deltaR0;  // steering angles at the start of the step, rad
    double rateF, rateR;      // their (constant) rates over the step, rad/s
    double ax;                // limited longitudinal acceleration, m/s^2
    Eigen::Vector2d fExt;     // external force, local frame, N
    double relaxS;            // kinematic relaxation time constant, s
};

// x = [X, Y, psi, v_x, v_y, r].
using State6 = Eigen::Matrix<double, 6, 1>;

}  // namespace

double slipGeometryFront(const Eigen::Vector3d& nu, double lf)
{
    const double num = nu.y() + lf * nu.z();
    return nu.x() == 0.0 ? (num == 0.0 ? 0.0 : std::copysign(0.5 * std::numbers::pi, num)) : std::atan(num / nu.x());
}

double slipGeometryRear(const Eigen::Vector3d& nu, double lr)
{
    const double num = nu.y() - lr * nu.z();
    return nu.x() == 0.0 ? (num == 0.0 ? 0.0 : std::copysign(0.5 * std::numbers::pi, num)) : std::atan(num / nu.x());
}

VehicleModel::VehicleModel(const VehicleParams& params, const ActuatorLimits& limits)
    : p_(params)
    , lim_(limits)
    , tyreF_(params.cAlphaF, params.mu, params.normalLoadFront())
    , tyreR_(params.cAlphaR, params.mu, params.normalLoadRear())
{
}

double VehicleModel::dynamicWeight(double vx) const
{
    // Signed v_x: reversing is left to the kinematic model, whose sign conventions hold both ways
    // (the slip angles of eqs. (18)-(19) assume forward travel). The mission never reverses.
    const double x = std::clamp((vx - p_.lowSpeedBlendStartMps) / (p_.lowSpeedBlendEndMps - p_.lowSpeedBlendStartMps),
                                0.0, 1.0);
    return x * x * (3.0 - 2.0 * x);
}

namespace {

// Right-hand side of the blended model at time tau into the step.
State6 derivative(const VehicleModel& m, const State6& x, double tau, const StepInputs& in)
{
    const VehicleParams& p = m.params();
    const double psi = x[2], vx = x[3], vy = x[4], r = x[5];
    const double c = std::cos(psi), s = std::sin(psi);
    const double dF = in.deltaF0 + in.rateF * tau;
    const double dR = in.deltaR0 + in.rateR * tau;
    const double fBodyX = c * in.fExt.x() + s * in.fExt.y();
    const double fBodyY = -s * in.fExt.x() + c * in.fExt.y();

    State6 dx;
    dx[0] = vx * c - vy * s;  // READING-NOTES §4
    dx[1] = vx * s + vy * c;
    dx[2] = r;
    dx[3] = in.ax + fBodyX / p.massKg + r * vy;  // Fxf + Fxr = m a_x; same in both ranges

    const double w = m.dynamicWeight(vx);
    double vyDyn = 0.0, rDyn = 0.0, vyKin = 0.0, rKin = 0.0;
    if (w > 0.0) {
        const Eigen::Vector3d nu(vx, vy, r);
        const double alphaF = slipGeometryFront(nu, p.lf) - dF;  // eq. (18), corrected
        const double alphaR = slipGeometryRear(nu, p.lr) - dR;   // eq. (19), corrected
        const double fyf = m.tyreFront().force(alphaF);
        const double fyr = m.tyreRear().force(alphaR);
        vyDyn = (fyf + fyr + fBodyY) / p.massKg - r * vx;
        rDyn = (p.lf * fyf - p.lr * fyr) / p.izKgM2;
    }
    if (w < 1.0) {
        // No-slip four-wheel steer: each axle moves along its wheels, v_y + l_f r = v_x tan(delta_f)
        // and v_y - l_r r = v_x tan(delta_r). Differentiated in time, plus a fast relaxation onto
        // that manifold (the state may start off it, or arrive off it from the dynamic range).
        const double L = p.wheelbase();
        const double tf = std::tan(dF), tr = std::tan(dR);
        const double dtf = in.rateF * (1.0 + tf * tf), dtr = in.rateR * (1.0 + tr * tr);
        const double kv = (p.lr * tf + p.lf * tr) / L, kr = (tf - tr) / L;
        const double dkv = (p.lr * dtf + p.lf * dtr) / L, dkr = (dtf - dtr) / L;
        vyKin = dx[3] * kv + vx * dkv + (vx * kv - vy) / in.relaxS;
        rKin = dx[3] * kr + vx * dkr + (vx * kr - r) / in.relaxS;
    }
    dx[4] = w * vyDyn + (1.0 - w) * vyKin;
    dx[5] = w * rDyn + (1.0 - w) * rKin;
    return dx;
}

// Moves one steering angle towards its command over dt: clamp to the angle limit, first-order lag
// (exact over the step), then the rate limit. Returns the rate, rad/s, constant over the step.
double steeringRate(double delta, double command, double dt, const ActuatorLimits& lim)
{
    const double target = std::clamp(finiteOr(command, 0.0), -lim.steerMaxRad, lim.steerMaxRad);
    const double lagged = lim.steerLagS > 0.0 ? target + (delta - target) * std::exp(-dt / lim.steerLagS) : target;
    const double maxStep = lim.steerRateMaxRadPerS * dt;
    return std::clamp(lagged - delta, -maxStep, maxStep) / dt;
}

}  // namespace

void VehicleModel::step(PlantState& s, const ActuatorCommand& u, const Eigen::Vector2d& externalForceGlobal, double dt,
                        PlantOutputs* out) const
{
    if (!std::isfinite(dt) || dt <= 0.0)
        return;
    StepInputs in;
    in.deltaF0 = s.deltaF;
    in.deltaR0 = s.deltaR;
    in.rateF = steeringRate(s.deltaF, u.deltaF, dt, lim_);
    in.rateR = steeringRate(s.deltaR, u.deltaR, dt, lim_);
    in.ax = std::clamp(finiteOr(u.ax, 0.0), -lim_.accelMaxMps2, lim_.accelMaxMps2);
    in.fExt = externalForceGlobal.allFinite() ? externalForceGlobal : Eigen::Vector2d::Zero();
    in.relaxS = std::max(kKinematicRelaxS, 4.0 * dt);

    State6 x;
    x << s.pose, s.nu;
    const State6 k1 = derivative(*this, x, 0.0, in);
    const State6 k2 = derivative(*this, x + 0.5 * dt * k1, 0.5 * dt, in);
    const State6 k3 = derivative(*this, x + 0.5 * dt * k2, 0.5 * dt, in);
    const State6 k4 = derivative(*this, x + dt * k3, dt, in);
    x += dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);

    s.pose = x.head<3>();
    s.nu = x.tail<3>();
    s.deltaF = in.deltaF0 + in.rateF * dt;
    s.deltaR = in.deltaR0 + in.rateR * dt;
    if (out)
        *out = outputs(s, in.ax);
}

PlantOutputs VehicleModel::outputs(const PlantState& s, double axCommand) const
{
    PlantOutputs o;
    o.Fx = p_.massKg * std::clamp(finiteOr(axCommand, 0.0), -lim_.accelMaxMps2, lim_.accelMaxMps2);
    o.dynamicWeight = dynamicWeight(s.nu.x());
    if (o.dynamicWeight > 0.0) {
        o.alphaF = slipGeometryFront(s.nu, p_.lf) - s.deltaF;
        o.alphaR = slipGeometryRear(s.nu, p_.lr) - s.deltaR;
        o.Fyf = o.dynamicWeight * tyreF_.force(o.alphaF);
        o.Fyr = o.dynamicWeight * tyreR_.force(o.alphaR);
    }
    return o;
}

}  // namespace sp
