#include "sim/sim_config.h"

#include <cmath>

#include <QCoreApplication>

namespace sp {

namespace {

QString number(double v) { return QString::number(v, 'g', 6); }

std::unexpected<Error> bad(const QString& field, const QString& sentence)
{
    return fail(Error::Kind::Invalid, sentence, {}, -1, {}, field);
}

// "The <what> (<field>) must be ...; it is <v> <unit>."
Expected<void> require(bool ok, double value, const char* field, const char* what, const char* rule, const char* unit)
{
    if (ok && std::isfinite(value))
        return {};
    const QString u = *unit ? QStringLiteral(" ") + QString::fromLatin1(unit) : QString();
    return bad(
        QString::fromLatin1(field),
        QCoreApplication::translate("sp::Simulator", "The %1 (%2) must be finite and %3; it is %4%5.")
            .arg(QString::fromLatin1(what), QString::fromLatin1(field), QString::fromLatin1(rule), number(value), u));
}

// Re-labels an error of a nested validate() with the path of the struct it sits in.
std::unexpected<Error> nested(Error e, const QString& prefix)
{
    e.field = prefix + e.field;
    return std::unexpected(std::move(e));
}

}  // namespace

MismatchConfig MismatchConfig::uniform(double fraction)
{
    return MismatchConfig{fraction, fraction, -fraction, -fraction};
}

SimConfig SimConfig::ideal()
{
    SimConfig c;
    c.mismatch = MismatchConfig::uniform(0.0);
    c.gnss.positionSigmaM = 0.0;
    c.gnss.headingSigmaRad = 0.0;
    c.gnss.latencyS = 0.0;
    c.odometry = OdometryConfig{0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
    c.estimator.kind = EstimatorKind::Exact;
    c.slope = SlopeConfig{};
    c.initialOffsetM = 0.0;
    return c;
}

void SimConfig::applyFootprint(const VehicleFootprint& footprint)
{
    vehicle.track = footprint.track;
    vehicle.bodyLength = footprint.bodyLength;
    const double L = vehicle.wheelbase();
    if (L > 0.0 && std::isfinite(L)) {
        const double s = footprint.wheelbase / L;
        vehicle.lf *= s;
        vehicle.lr *= s;
    } else {
        vehicle.lf = vehicle.lr = footprint.wheelbase / 2.0;
    }
    limits.steerMaxRad = footprint.steerLimitRad;
}

VehicleParams plantParams(const SimConfig& config)
{
    VehicleParams p = config.vehicle;
    const MismatchConfig& m = config.mismatch;
    p.massKg *= 1.0 + m.massFraction;
    p.izKgM2 *= 1.0 + m.izFraction;
    p.cAlphaF *= 1.0 + m.cAlphaFraction;
    p.cAlphaR *= 1.0 + m.cAlphaFraction;
    p.mu *= 1.0 + m.muFraction;
    return p;
}

Eigen::Vector2d slopeForce(const SimConfig& config)
{
    const VehicleParams p = plantParams(config);
    const double f = p.massKg * p.g * std::sin(std::atan(config.slope.grade));
    return f * Eigen::Vector2d(std::cos(config.slope.downhillRad), std::sin(config.slope.downhillRad));
}

Expected<void> validate(const SimConfig& c)
{
    if (auto r = validate(c.vehicle); !r)
        return nested(r.error(), QStringLiteral("vehicle."));
    if (auto r = validate(c.limits); !r)
        return nested(r.error(), QStringLiteral("limits."));

    struct Check {
        bool ok;
        double value;
        const char* field;
        const char* what;
        const char* rule;
        const char* unit;
    };
    const GnssConfig& g = c.gnss;
    const OdometryConfig& o = c.odometry;
    const EstimatorConfig& e = c.estimator;
    const MismatchConfig& m = c.mismatch;
    const Check checks[] = {
        {c.plantRateHz > 0.0, c.plantRateHz, "plantRateHz", "plant integration rate", "greater than 0", "Hz"},
        {c.settleTimeS >= 0.0, c.settleTimeS, "settleTimeS", "settle time after the path's end", "at least 0", "s"},
        {g.positionSigmaM >= 0.0, g.positionSigmaM, "gnss.positionSigmaM", "GNSS position noise", "at least 0", "m"},
        {g.headingSigmaRad >= 0.0, g.headingSigmaRad, "gnss.headingSigmaRad", "GNSS heading noise", "at least 0",
         "rad"},
        {g.rateHz >= 1.0 && g.rateHz <= 100.0, g.rateHz, "gnss.rateHz", "GNSS fix rate", "between 1 and 100", "Hz"},
        {g.latencyS >= 0.0 && g.latencyS <= 1.0, g.latencyS, "gnss.latencyS", "GNSS latency", "between 0 and 1",
         "s"},
        {std::abs(o.speedScaleError) < 0.5, o.speedScaleError, "odometry.speedScaleError",
         "odometry speed scale error", "between -0.5 and 0.5", ""},
        {std::abs(o.yawRateScaleError) < 0.5, o.yawRateScaleError, "odometry.yawRateScaleError",
         "odometry yaw-rate scale error", "between -0.5 and 0.5", ""},
        {std::abs(o.vxBiasMps) <= 1.0, o.vxBiasMps, "odometry.vxBiasMps", "odometry v_x bias", "at most 1 in magnitude",
         "m/s"},
        {std::abs(o.vyBiasMps) <= 1.0, o.vyBiasMps, "odometry.vyBiasMps", "odometry v_y bias", "at most 1 in magnitude",
         "m/s"},
        {std::abs(o.yawRateBiasRadPerS) <= 1.0, o.yawRateBiasRadPerS, "odometry.yawRateBiasRadPerS",
         "odometry yaw-rate bias", "at most 1 in magnitude", "rad/s"},
        {o.speedNoiseMps >= 0.0, o.speedNoiseMps, "odometry.speedNoiseMps", "odometry speed noise", "at least 0",
         "m/s"},
        {o.yawRateNoiseRadPerS >= 0.0, o.yawRateNoiseRadPerS, "odometry.yawRateNoiseRadPerS",
         "odometry yaw-rate noise", "at least 0", "rad/s"},
        {e.assumedFixSigmaM >= 0.0, e.assumedFixSigmaM, "estimator.assumedFixSigmaM",
         "estimator's assumed GNSS position noise", "at least 0", "m"},
        {e.assumedFixHeadingSigmaRad >= 0.0, e.assumedFixHeadingSigmaRad, "estimator.assumedFixHeadingSigmaRad",
         "estimator's assumed GNSS heading noise", "at least 0", "rad"},
        {e.assumedSpeedRelSigma >= 0.0, e.assumedSpeedRelSigma, "estimator.assumedSpeedRelSigma",
         "estimator's assumed relative speed error", "at least 0", ""},
        {e.assumedVelocitySigmaMps >= 0.0, e.assumedVelocitySigmaMps, "estimator.assumedVelocitySigmaMps",
         "estimator's assumed velocity error", "at least 0", "m/s"},
        {e.assumedYawRateSigmaRadPerS >= 0.0, e.assumedYawRateSigmaRadPerS, "estimator.assumedYawRateSigmaRadPerS",
         "estimator's assumed yaw-rate error", "at least 0", "rad/s"},
        {std::abs(m.massFraction) < 1.0, m.massFraction, "mismatch.massFraction", "mass mismatch",
         "between -1 and 1 (exclusive)", ""},
        {std::abs(m.izFraction) < 1.0, m.izFraction, "mismatch.izFraction", "yaw inertia mismatch",
         "between -1 and 1 (exclusive)", ""},
        {std::abs(m.cAlphaFraction) < 1.0, m.cAlphaFraction, "mismatch.cAlphaFraction",
         "cornering stiffness mismatch", "between -1 and 1 (exclusive)", ""},
        {std::abs(m.muFraction) < 1.0, m.muFraction, "mismatch.muFraction", "friction mismatch",
         "between -1 and 1 (exclusive)", ""},
        {std::abs(c.slope.grade) < 1.0, c.slope.grade, "slope.grade", "slope grade", "between -1 and 1 (exclusive)",
         ""},
        {true, c.slope.downhillRad, "slope.downhillRad", "downhill direction", "a number", "rad"},
        {std::abs(c.initialOffsetM) <= 10.0, c.initialOffsetM, "initialOffsetM", "initial lateral offset",
         "at most 10 in magnitude", "m"},
    };
    for (const Check& k : checks)
        if (auto r = require(k.ok, k.value, k.field, k.what, k.rule, k.unit); !r)
            return r;
    if (auto r = validate(plantParams(c)); !r)
        return nested(r.error(), QStringLiteral("plant."));
    return {};
}

}  // namespace sp
