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
    double psi0, cos0, sin0;  // heading at the start of the step and its cosine and sine
    double invMass, invIz;    // 1/m, 1/I_z: divisions are the slowest arithmetic of the step
    double blendStart, invBlendWidth;  // the low-speed blend, as in VehicleModel::dynamicWeight()
};

// cos and sin of psi0 + d from those of psi0. Within an RK4 step |d| = |r| dt is of order 1e-3 rad;
// up to 1e-2 rad the Taylor series below is exact to 1.4e-15. The library calls are left for larger
// increments.
inline void rotate(const StepInputs& in, double psi, double& c, double& s)
{
    const double d = psi - in.psi0;
    if (std::abs(d) > 1e-2) {
        c = std::cos(psi);
        s = std::sin(psi);
        return;
    }
    const double d2 = d * d;
    const double cd = 1.0 - d2 * (0.5 - d2 * (1.0 / 24.0));      // remainder < d^6 / 720
    const double sd = d * (1.0 - d2 * (1.0 / 6.0 - d2 * (1.0 / 120.0)));  // remainder < d^7 / 5040
    c = in.cos0 * cd - in.sin0 * sd;
    s = in.sin0 * cd + in.cos0 * sd;
}

// atan(u) near the u0 of the step's first RK4 stage by its Taylor series to fourth order: within a
// 1 ms step u moves by 1e-5..1e-3, where the remainder (below |u - u0|^5 / 5) is at rounding level,
// and the library atan (the largest single cost of a step) is needed once per axle, not four times.
struct AtanNear {
    bool valid = false;
    double u0 = 0.0, a0 = 0.0, c1 = 0.0, c2 = 0.0, c3 = 0.0, c4 = 0.0;

    double first(double u)
    {
        valid = true;
        u0 = u;
        a0 = std::atan(u);
        const double d = 1.0 / (1.0 + u * u);
        c1 = d;
        c2 = -u * d * d;
        c3 = (3.0 * u * u - 1.0) * (1.0 / 3.0) * d * d * d;
        c4 = u * (1.0 - u * u) * d * d * d * d;
        return a0;
    }
    double operator()(double u)
    {
        if (!valid)  // the first stage was in the kinematic range
            return first(u);
        const double h = u - u0;
        if (std::abs(h) > 1e-3)
            return std::atan(u);
        return a0 + h * (c1 + h * (c2 + h * (c3 + h * c4)));
    }
};

// exp(-x) for x >= 0: a Taylor polynomial for the small x of a 1 ms step against a lag of tens of
// milliseconds, the library otherwise.
inline double expNeg(double x)
{
    if (x > 0.05)
        return std::exp(-x);
    // Horner form of sum_{k=0..8} (-x)^k / k!; remainder below x^9 / 9! < 6e-18.
    double sum = 1.0 / 40320.0;
    constexpr double kInvFactorial[] = {1.0 / 5040.0, 1.0 / 720.0, 1.0 / 120.0, 1.0 / 24.0, 1.0 / 6.0, 0.5, 1.0, 1.0};
    for (const double c : kInvFactorial)
        sum = c - x * sum;
    return sum;
}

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
    , invMass_(1.0 / params.massKg)
    , invIz_(1.0 / params.izKgM2)
    , invBlendWidth_(1.0 / (params.lowSpeedBlendEndMps - params.lowSpeedBlendStartMps))
{
}

double VehicleModel::dynamicWeight(double vx) const
{
    // Signed v_x: reversing is left to the kinematic model, whose sign conventions hold both ways
    // (the slip angles of eqs. (18)-(19) assume forward travel). The mission never reverses.
    const double x = std::clamp((vx - p_.lowSpeedBlendStartMps) * invBlendWidth_, 0.0, 1.0);
    return x * x * (3.0 - 2.0 * x);
}

namespace {

// Time derivative of the state. X and Y do not enter the right-hand side.
struct Rates {
    double X, Y, psi, vx, vy, r;
};

// The kinematic (no-slip) four-wheel-steer model's v_y' and r', kept out of the hot path: each axle
// moves along its wheels, v_y + l_f r = v_x tan(delta_f) and v_y - l_r r = v_x tan(delta_r).
// Differentiated in time, plus a fast relaxation onto that manifold (the state may start off it,
// or arrive off it from the dynamic range).
void kinematicRates(const VehicleParams& p, double vx, double vy, double r, double dvx, double dF, double dR,
                    const StepInputs& in, double& vyKin, double& rKin)
{
    const double L = p.wheelbase();
    const double tf = std::tan(dF), tr = std::tan(dR);
    const double dtf = in.rateF * (1.0 + tf * tf), dtr = in.rateR * (1.0 + tr * tr);
    const double kv = (p.lr * tf + p.lf * tr) / L, kr = (tf - tr) / L;
    const double dkv = (p.lr * dtf + p.lf * dtr) / L, dkr = (dtf - dtr) / L;
    vyKin = dvx * kv + vx * dkv + (vx * kv - vy) / in.relaxS;
    rKin = dvx * kr + vx * dkr + (vx * kr - r) / in.relaxS;
}

// Right-hand side of the blended model at time tau into the step (READING-NOTES §4). The first
// stage evaluates the trigonometry exactly; the others expand it around the first stage's values.
template <bool FirstStage>
inline Rates derivative(const VehicleModel& m, double psi, double vx, double vy, double r, double tau,
                        const StepInputs& in, AtanNear& atanF, AtanNear& atanR)
{
    const VehicleParams& p = m.params();
    double c = in.cos0, s = in.sin0;
    if constexpr (!FirstStage)
        rotate(in, psi, c, s);
    const double dF = in.deltaF0 + in.rateF * tau;
    const double dR = in.deltaR0 + in.rateR * tau;
    const double fBodyX = c * in.fExt.x() + s * in.fExt.y();
    const double fBodyY = -s * in.fExt.x() + c * in.fExt.y();

    Rates d;
    d.X = vx * c - vy * s;
    d.Y = vx * s + vy * c;
    d.psi = r;
    d.vx = in.ax + fBodyX * in.invMass + r * vy;  // Fxf + Fxr = m a_x; the same in both ranges

    const double x = std::clamp((vx - in.blendStart) * in.invBlendWidth, 0.0, 1.0);
    const double w = x * x * (3.0 - 2.0 * x);  // VehicleModel::dynamicWeight(), inlined
    double vyDyn = 0.0, rDyn = 0.0;
    if (w > 0.0) {
        // w > 0 implies v_x > lowSpeedBlendStartMps >= 0: no division by zero.
        const double invVx = 1.0 / vx;
        const double uF = (vy + p.lf * r) * invVx, uR = (vy - p.lr * r) * invVx;
        // eqs. (18)-(19), corrected: alpha = slipGeometryFront/Rear() - delta.
        const double alphaF = (FirstStage ? atanF.first(uF) : atanF(uF)) - dF;
        const double alphaR = (FirstStage ? atanR.first(uR) : atanR(uR)) - dR;
        const double fyf = m.tyreFront().force(alphaF);
        const double fyr = m.tyreRear().force(alphaR);
        vyDyn = (fyf + fyr + fBodyY) * in.invMass - r * vx;
        rDyn = (p.lf * fyf - p.lr * fyr) * in.invIz;
    }
    if (w >= 1.0) {
        d.vy = vyDyn;
        d.r = rDyn;
        return d;
    }
    double vyKin, rKin;
    kinematicRates(p, vx, vy, r, d.vx, dF, dR, in, vyKin, rKin);
    d.vy = w * vyDyn + (1.0 - w) * vyKin;
    d.r = w * rDyn + (1.0 - w) * rKin;
    return d;
}

// Moves one steering angle towards its command over dt: clamp to the angle limit, first-order lag
// (exact over the step), then the rate limit. Returns the rate, rad/s, constant over the step.
double steeringRate(double delta, double command, double dt, double decay, const ActuatorLimits& lim)
{
    const double target = std::clamp(finiteOr(command, 0.0), -lim.steerMaxRad, lim.steerMaxRad);
    const double lagged = target + (delta - target) * decay;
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
    const double decay = lim_.steerLagS > 0.0 ? expNeg(dt / lim_.steerLagS) : 0.0;  // exact lag over dt
    in.rateF = steeringRate(s.deltaF, u.deltaF, dt, decay, lim_);
    in.rateR = steeringRate(s.deltaR, u.deltaR, dt, decay, lim_);
    in.ax = std::clamp(finiteOr(u.ax, 0.0), -lim_.accelMaxMps2, lim_.accelMaxMps2);
    in.fExt = externalForceGlobal.allFinite() ? externalForceGlobal : Eigen::Vector2d::Zero();
    in.relaxS = std::max(kKinematicRelaxS, 4.0 * dt);
    in.psi0 = s.pose.z();
    in.cos0 = std::cos(in.psi0);
    in.sin0 = std::sin(in.psi0);
    in.invMass = invMass_;
    in.invIz = invIz_;
    in.blendStart = p_.lowSpeedBlendStartMps;
    in.invBlendWidth = invBlendWidth_;

    // Classic RK4 on [X, Y, psi, v_x, v_y, r], written out in scalars.
    const double psi = s.pose.z(), vx = s.nu.x(), vy = s.nu.y(), r = s.nu.z();
    const double h = 0.5 * dt;
    AtanNear atanF, atanR;
    const Rates k1 = derivative<true>(*this, psi, vx, vy, r, 0.0, in, atanF, atanR);
    const Rates k2 = derivative<false>(*this, psi + h * k1.psi, vx + h * k1.vx, vy + h * k1.vy, r + h * k1.r, h, in,
                                       atanF, atanR);
    const Rates k3 = derivative<false>(*this, psi + h * k2.psi, vx + h * k2.vx, vy + h * k2.vy, r + h * k2.r, h, in,
                                       atanF, atanR);
    const Rates k4 = derivative<false>(*this, psi + dt * k3.psi, vx + dt * k3.vx, vy + dt * k3.vy, r + dt * k3.r, dt,
                                       in, atanF, atanR);
    const double sixth = dt / 6.0;
    s.pose.x() += sixth * (k1.X + 2.0 * (k2.X + k3.X) + k4.X);
    s.pose.y() += sixth * (k1.Y + 2.0 * (k2.Y + k3.Y) + k4.Y);
    s.pose.z() += sixth * (k1.psi + 2.0 * (k2.psi + k3.psi) + k4.psi);
    s.nu.x() += sixth * (k1.vx + 2.0 * (k2.vx + k3.vx) + k4.vx);
    s.nu.y() += sixth * (k1.vy + 2.0 * (k2.vy + k3.vy) + k4.vy);
    s.nu.z() += sixth * (k1.r + 2.0 * (k2.r + k3.r) + k4.r);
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
