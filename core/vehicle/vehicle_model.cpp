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
    double invRelaxS;         // 1 / kinematic relaxation time constant, 1/s
    double psi0, cos0, sin0;  // heading at the start of the step and its cosine and sine
};

// The steering of one RK4 stage: the angles at the stage's time and, for the kinematic range,
// their tangents. RK4 evaluates the steering at only three times (tau = 0, dt/2, dt; the second
// and third stages share one), so step() fills three of these.
struct StageSteering {
    double dF = 0.0, dR = 0.0;  // delta_f, delta_r at the stage's time, rad
    double tF = 0.0, tR = 0.0;  // tan(delta_f), tan(delta_r); set by ensureTangents()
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
    // The first stage of a step that advance() continues: the expansion of an earlier step is kept
    // while u stays within 3e-4 of its centre (remainder below 5e-19), else it is made afresh here.
    double carried(double u)
    {
        const double h = u - u0;
        if (!valid || std::abs(h) > 3e-4)
            return first(u);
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
    , invL_(1.0 / params.wheelbase())
    , lrOverL_(params.lr * invL_)
    , lfOverL_(params.lf * invL_)
    , invSteerLag_(limits.steerLagS > 0.0 ? 1.0 / limits.steerLagS : 0.0)
{
}

double VehicleModel::dynamicWeight(double vx) const
{
    // Signed v_x: reversing is left to the kinematic model, whose sign conventions hold both ways
    // (the slip angles of eqs. (18)-(19) assume forward travel): a K-turn's reverse leg runs on it
    // throughout (docs/vehicle.md, "Low-speed treatment").
    const double x = std::clamp((vx - p_.lowSpeedBlendStartMps) * invBlendWidth_, 0.0, 1.0);
    return x * x * (3.0 - 2.0 * x);
}

namespace {

// Time derivative of the state. X and Y do not enter the right-hand side.
struct Rates {
    double X, Y, psi, vx, vy, r;
};

// tan(x) for |x| <= kSmallAngle by its Taylor series x + x^3/3 + 2x^5/15 + 17x^7/315; the remainder,
// below 62 x^9 / 2835 <= 2.2e-18 |x|, is far under the rounding of x itself (1.1e-16 |x|).
constexpr double kSmallAngle = 1e-2;
inline double tanSmall(double x)
{
    const double x2 = x * x;
    return x * (1.0 + x2 * (1.0 / 3.0 + x2 * (2.0 / 15.0 + x2 * (17.0 / 315.0))));
}

// tan(delta0 + e) from t0 = tan(delta0): the angle-addition formula (t0 + tan e) / (1 - t0 tan e) with
// the small increment's tangent by series. Within a 1 ms step |e| <= 60 deg/s * 1 ms = 1e-3 rad, so
// one library tan per axle per step serves all three stage times. Larger increments, and angles so
// close to 90 deg that the denominator would lose digits, go to the library.
inline double tanAdd(double t0, double delta0, double e)
{
    if (e == 0.0)
        return t0;
    if (std::abs(e) > kSmallAngle || std::abs(t0) > 10.0)
        return std::tan(delta0 + e);
    const double te = tanSmall(e);
    return (t0 + te) / (1.0 - t0 * te);
}

// The heading's cosine and sine, the steering angles' tangents and the slip arctangents' expansions
// at the start of a step. advance() hands each step's end values to the next step (angle-addition
// updates, a rounding or two each; series within 3e-4 of the expansion point) instead of calling the
// library again; step() and the first step of advance() start fresh.
struct Carried {
    double cosPsi = 0.0, sinPsi = 0.0;
    bool tangents = false;      // tF, tR valid
    double tF = 0.0, tR = 0.0;  // tan(delta_f), tan(delta_r)
    AtanNear atanF, atanR;      // the slip geometry's arctangents, expanded at an earlier stage
};

// The three stage steerings of one step, with tangents on first demand: a step that stays in the
// dynamic range never needs them.
struct StepSteering {
    StageSteering at[3];  // tau = 0, dt/2, dt
    bool tangents = false;

    StepSteering(const StepInputs& in, double dt)
    {
        const double taus[3] = {0.0, 0.5 * dt, dt};
        for (int i = 0; i < 3; ++i) {
            at[i].dF = in.deltaF0 + in.rateF * taus[i];
            at[i].dR = in.deltaR0 + in.rateR * taus[i];
        }
    }
    void ensureTangents(const StepInputs& in, const Carried& start, double dt)
    {
        if (tangents)
            return;
        tangents = true;
        const double tF0 = start.tangents ? start.tF : std::tan(in.deltaF0);
        const double tR0 = start.tangents ? start.tR : std::tan(in.deltaR0);
        const double taus[3] = {0.0, 0.5 * dt, dt};
        for (int i = 0; i < 3; ++i) {
            at[i].tF = tanAdd(tF0, in.deltaF0, in.rateF * taus[i]);
            at[i].tR = tanAdd(tR0, in.deltaR0, in.rateR * taus[i]);
        }
    }
};

// Geometry of the kinematic range, divided out once: l_r / L, l_f / L, 1 / L.
struct KinematicGeometry {
    double lrOverL, lfOverL, invL;
};

// What the right-hand side reads of the model, gathered in one place for the step.
struct ModelConstants {
    double lf, lr;
    double invMass, invIz;             // 1/m, 1/I_z: divisions are the slowest arithmetic of the step
    double blendStart, invBlendWidth;  // the low-speed blend, as in VehicleModel::dynamicWeight()
    KinematicGeometry kin;
    const TyreModel& tyreF;
    const TyreModel& tyreR;
};

// The kinematic (no-slip) four-wheel-steer model's v_y' and r': each axle moves along its wheels,
// v_y + l_f r = v_x tan(delta_f) and v_y - l_r r = v_x tan(delta_r). Differentiated in time, plus a
// fast relaxation onto that manifold (the state may start off it, or arrive off it from the dynamic
// range). The tangents come from StepSteering, l_r/L, l_f/L, 1/L and 1/tau_k are divided out once.
inline void kinematicRates(const KinematicGeometry& g, double vx, double vy, double r, double dvx,
                           const StageSteering& st, const StepInputs& in, double& vyKin, double& rKin)
{
    const double tf = st.tF, tr = st.tR;
    const double dtf = in.rateF * (1.0 + tf * tf), dtr = in.rateR * (1.0 + tr * tr);  // d tan(delta) / dt
    const double kv = g.lrOverL * tf + g.lfOverL * tr, kr = (tf - tr) * g.invL;
    const double dkv = g.lrOverL * dtf + g.lfOverL * dtr, dkr = (dtf - dtr) * g.invL;
    vyKin = dvx * kv + vx * dkv + (vx * kv - vy) * in.invRelaxS;
    rKin = dvx * kr + vx * dkr + (vx * kr - r) * in.invRelaxS;
}

// Right-hand side of the blended model at one stage (READING-NOTES §4). The first stage takes the
// heading's cosine and sine from `start` and evaluates the slip arctangents exactly; the others
// expand both around the first stage's values.
// Always inlined: as a call, the four stages' spills and reloads of the state cost more than their
// arithmetic (measured with BM_PlantStep).
template <bool FirstStage>
[[gnu::always_inline]] inline Rates derivative(const ModelConstants& k, double psi, double vx, double vy, double r,
                        StepSteering& steer, int stageTime, double dt, const StepInputs& in, const Carried& start,
                        AtanNear& atanF, AtanNear& atanR)
{
    double c = in.cos0, s = in.sin0;
    if constexpr (!FirstStage)
        rotate(in, psi, c, s);
    const StageSteering& st = steer.at[stageTime];
    const double fBodyX = c * in.fExt.x() + s * in.fExt.y();
    const double fBodyY = -s * in.fExt.x() + c * in.fExt.y();

    Rates d;
    d.X = vx * c - vy * s;
    d.Y = vx * s + vy * c;
    d.psi = r;
    d.vx = in.ax + fBodyX * k.invMass + r * vy;  // Fxf + Fxr = m a_x; the same in both ranges

    const double x = std::clamp((vx - k.blendStart) * k.invBlendWidth, 0.0, 1.0);
    const double w = x * x * (3.0 - 2.0 * x);  // VehicleModel::dynamicWeight(), inlined
    double vyDyn = 0.0, rDyn = 0.0;
    if (w > 0.0) {
        // w > 0 implies v_x > lowSpeedBlendStartMps >= 0: no division by zero.
        const double invVx = 1.0 / vx;
        const double uF = (vy + k.lf * r) * invVx, uR = (vy - k.lr * r) * invVx;
        // eqs. (18)-(19), corrected: alpha = slipGeometryFront/Rear() - delta.
        const double alphaF = (FirstStage ? atanF.carried(uF) : atanF(uF)) - st.dF;
        const double alphaR = (FirstStage ? atanR.carried(uR) : atanR(uR)) - st.dR;
        const double fyf = k.tyreF.force(alphaF);
        const double fyr = k.tyreR.force(alphaR);
        vyDyn = (fyf + fyr + fBodyY) * k.invMass - r * vx;
        rDyn = (k.lf * fyf - k.lr * fyr) * k.invIz;
    }
    if (w >= 1.0) {
        d.vy = vyDyn;
        d.r = rDyn;
        return d;
    }
    steer.ensureTangents(in, start, dt);
    double vyKin, rKin;
    kinematicRates(k.kin, vx, vy, r, d.vx, st, in, vyKin, rKin);
    d.vy = w * vyDyn + (1.0 - w) * vyKin;
    d.r = w * rDyn + (1.0 - w) * rKin;
    return d;
}

// Moves one steering angle towards its command over dt: clamp to the angle limit, first-order lag
// (exact over the step), then the rate limit. Returns the rate, rad/s, constant over the step.
double steeringRate(double delta, double command, double dt, double invDt, double decay, const ActuatorLimits& lim)
{
    const double target = std::clamp(finiteOr(command, 0.0), -lim.steerMaxRad, lim.steerMaxRad);
    const double lagged = target + (delta - target) * decay;
    const double maxStep = lim.steerRateMaxRadPerS * dt;
    return std::clamp(lagged - delta, -maxStep, maxStep) * invDt;
}

// What stays the same over the steps of one held command: the limited command, the external force,
// the step's reciprocals and the model's constants.
struct HeldInputs {
    double dt, invDt, decay;
    double ax;
    Eigen::Vector2d fExt;
    double invRelaxS;
};

// One RK4 step of `s` from `start` (cos/sin of s.pose.z(), maybe the steering tangents); with Carry,
// leaves the end-of-step values in `start` for the next step (a single step() has no use for them).
template <bool Carry>
void rk4Step(const ModelConstants& k, const ActuatorLimits& lim, const HeldInputs& held, PlantState& s,
             const ActuatorCommand& u, Carried& start)
{
    const double dt = held.dt;
    StepInputs in;
    in.deltaF0 = s.deltaF;
    in.deltaR0 = s.deltaR;
    in.rateF = steeringRate(s.deltaF, u.deltaF, dt, held.invDt, held.decay, lim);
    in.rateR = steeringRate(s.deltaR, u.deltaR, dt, held.invDt, held.decay, lim);
    in.ax = held.ax;
    in.fExt = held.fExt;
    in.invRelaxS = held.invRelaxS;
    in.psi0 = s.pose.z();
    in.cos0 = start.cosPsi;
    in.sin0 = start.sinPsi;
    StepSteering steer(in, dt);

    // Classic RK4 on [X, Y, psi, v_x, v_y, r], written out in scalars. The stages sit at tau = 0,
    // dt/2, dt/2, dt: steering times 0, 1, 1, 2.
    const double psi = s.pose.z(), vx = s.nu.x(), vy = s.nu.y(), r = s.nu.z();
    const double h = 0.5 * dt;
    AtanNear& atanF = start.atanF;
    AtanNear& atanR = start.atanR;
    const Rates k1 = derivative<true>(k, psi, vx, vy, r, steer, 0, dt, in, start, atanF, atanR);
    const Rates k2 = derivative<false>(k, psi + h * k1.psi, vx + h * k1.vx, vy + h * k1.vy, r + h * k1.r, steer, 1,
                                       dt, in, start, atanF, atanR);
    const Rates k3 = derivative<false>(k, psi + h * k2.psi, vx + h * k2.vx, vy + h * k2.vy, r + h * k2.r, steer, 1,
                                       dt, in, start, atanF, atanR);
    const Rates k4 = derivative<false>(k, psi + dt * k3.psi, vx + dt * k3.vx, vy + dt * k3.vy, r + dt * k3.r, steer,
                                       2, dt, in, start, atanF, atanR);
    const double sixth = dt * (1.0 / 6.0);
    s.pose.x() += sixth * (k1.X + 2.0 * (k2.X + k3.X) + k4.X);
    s.pose.y() += sixth * (k1.Y + 2.0 * (k2.Y + k3.Y) + k4.Y);
    s.pose.z() += sixth * (k1.psi + 2.0 * (k2.psi + k3.psi) + k4.psi);
    s.nu.x() += sixth * (k1.vx + 2.0 * (k2.vx + k3.vx) + k4.vx);
    s.nu.y() += sixth * (k1.vy + 2.0 * (k2.vy + k3.vy) + k4.vy);
    s.nu.z() += sixth * (k1.r + 2.0 * (k2.r + k3.r) + k4.r);
    s.deltaF = steer.at[2].dF;
    s.deltaR = steer.at[2].dR;

    if constexpr (Carry) {
        // The next step's starting trigonometry: psi moved by |r| dt ~ 1e-4 rad, the series of
        // rotate() is exact there; the tangents at tau = dt are those of the new angles.
        rotate(in, s.pose.z(), start.cosPsi, start.sinPsi);
        start.tangents = steer.tangents;
        start.tF = steer.at[2].tF;
        start.tR = steer.at[2].tR;
    }
}

// The inputs held over the steps of one command, from the model's limits and the command.
inline HeldInputs holdInputs(const ActuatorLimits& lim, double invSteerLag, const ActuatorCommand& u,
                      const Eigen::Vector2d& externalForceGlobal, double dt)
{
    HeldInputs held;
    held.dt = dt;
    held.invDt = 1.0 / dt;
    held.decay = lim.steerLagS > 0.0 ? expNeg(dt * invSteerLag) : 0.0;  // exact lag over dt
    held.ax = std::clamp(finiteOr(u.ax, 0.0), -lim.accelMaxMps2, lim.accelMaxMps2);
    held.fExt = externalForceGlobal.allFinite() ? externalForceGlobal : Eigen::Vector2d::Zero();
    // 1 / max(20 ms, 4 dt), the kinematic relaxation rate.
    held.invRelaxS = dt <= 0.25 * kKinematicRelaxS ? 1.0 / kKinematicRelaxS : 0.25 * held.invDt;
    return held;
}

}  // namespace

void VehicleModel::step(PlantState& s, const ActuatorCommand& u, const Eigen::Vector2d& externalForceGlobal, double dt,
                        PlantOutputs* out) const
{
    if (!std::isfinite(dt) || dt <= 0.0)
        return;
    const HeldInputs held = holdInputs(lim_, invSteerLag_, u, externalForceGlobal, dt);
    const ModelConstants k{p_.lf,          p_.lr, invMass_, invIz_, p_.lowSpeedBlendStartMps, invBlendWidth_,
                           {lrOverL_, lfOverL_, invL_}, tyreF_, tyreR_};
    Carried start;
    start.cosPsi = std::cos(s.pose.z());  // with the sine, one sincos call
    start.sinPsi = std::sin(s.pose.z());
    rk4Step<false>(k, lim_, held, s, u, start);
    if (out)
        *out = outputs(s, held.ax);
}

void VehicleModel::advance(PlantState& s, const ActuatorCommand& u, const Eigen::Vector2d& externalForceGlobal,
                           double dt, int steps) const
{
    if (!std::isfinite(dt) || dt <= 0.0)
        return;
    const HeldInputs held = holdInputs(lim_, invSteerLag_, u, externalForceGlobal, dt);
    const ModelConstants k{p_.lf,          p_.lr, invMass_, invIz_, p_.lowSpeedBlendStartMps, invBlendWidth_,
                           {lrOverL_, lfOverL_, invL_}, tyreF_, tyreR_};
    Carried start;
    start.cosPsi = std::cos(s.pose.z());  // with the sine, one sincos call per advance()
    start.sinPsi = std::sin(s.pose.z());
    for (int i = 0; i < steps; ++i)
        rk4Step<true>(k, lim_, held, s, u, start);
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
