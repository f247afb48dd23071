#include "vehicle/vehicle_params.h"

#include <cmath>

#include <QCoreApplication>

namespace sp {

namespace {

// The error names the parameter twice: in Error::field for programs (a settings dock can
// highlight that input) and in the sentence for people.
std::unexpected<Error> badParameter(const QString& name, const QString& sentence)
{
    return fail(Error::Kind::Invalid, sentence, {}, -1, {}, name);
}

QString number(double v) { return QString::number(v, 'g', 6); }

Expected<void> requirePositive(double value, const char* name, const char* what, const char* unit)
{
    if (!std::isfinite(value) || value <= 0.0) {
        const QString u = *unit ? QStringLiteral(" ") + QString::fromLatin1(unit) : QString();
        return badParameter(
            QString::fromLatin1(name),
            QCoreApplication::translate("sp::Vehicle", "The %1 (%2) must be finite and greater than 0%3; it is %4%3.")
                .arg(QString::fromLatin1(what), QString::fromLatin1(name), u, number(value)));
    }
    return {};
}

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

}  // namespace

Expected<void> validate(const VehicleParams& p)
{
    struct Positive {
        double value;
        const char* name;
        const char* what;
        const char* unit;
    };
    const Positive positives[] = {
        {p.massKg, "massKg", "vehicle mass m", "kg"},
        {p.izKgM2, "izKgM2", "yaw moment of inertia I_z", "kg m^2"},
        {p.lf, "lf", "distance l_f from the centre of gravity to the front axle", "m"},
        {p.lr, "lr", "distance l_r from the centre of gravity to the rear axle", "m"},
        {p.track, "track", "vehicle track w", "m"},
        {p.bodyLength, "bodyLength", "body length l", "m"},
        {p.cAlphaF, "cAlphaF", "front cornering stiffness C_alpha_f", "N/rad"},
        {p.cAlphaR, "cAlphaR", "rear cornering stiffness C_alpha_r", "N/rad"},
        {p.mu, "mu", "friction coefficient mu", ""},
        {p.g, "g", "gravitational acceleration g", "m/s^2"},
    };
    for (const Positive& q : positives)
        if (auto r = requirePositive(q.value, q.name, q.what, q.unit); !r)
            return r;
    if (!std::isfinite(p.lowSpeedBlendStartMps) || p.lowSpeedBlendStartMps < 0.0)
        return badParameter(
            QStringLiteral("lowSpeedBlendStartMps"),
            QCoreApplication::translate("sp::Vehicle",
                                        "The speed where the low-speed blend starts (lowSpeedBlendStartMps) must be "
                                        "finite and at least 0 m/s; it is %1 m/s.")
                .arg(number(p.lowSpeedBlendStartMps)));
    if (!std::isfinite(p.lowSpeedBlendEndMps) || p.lowSpeedBlendEndMps <= p.lowSpeedBlendStartMps)
        return badParameter(
            QStringLiteral("lowSpeedBlendEndMps"),
            QCoreApplication::translate("sp::Vehicle",
                                        "The speed where the low-speed blend ends (lowSpeedBlendEndMps) must be "
                                        "finite and greater than where it starts (%1 m/s); it is %2 m/s.")
                .arg(number(p.lowSpeedBlendStartMps), number(p.lowSpeedBlendEndMps)));
    return {};
}

Expected<void> validate(const ActuatorLimits& a)
{
    if (!std::isfinite(a.steerMaxRad) || a.steerMaxRad <= 0.0 || a.steerMaxRad >= 0.5 * std::numbers::pi)
        return badParameter(
            QStringLiteral("steerMaxRad"),
            QCoreApplication::translate("sp::Vehicle",
                                        "The steering angle limit (steerMaxRad) must lie between 0 and 90 deg; it is "
                                        "%1 deg.")
                .arg(number(a.steerMaxRad * kRadToDeg)));
    if (auto r = requirePositive(a.steerRateMaxRadPerS, "steerRateMaxRadPerS", "steering rate limit", "rad/s"); !r)
        return r;
    if (!std::isfinite(a.steerLagS) || a.steerLagS < 0.0)
        return badParameter(
            QStringLiteral("steerLagS"),
            QCoreApplication::translate("sp::Vehicle",
                                        "The steering lag time constant (steerLagS) must be finite and at least 0 s; "
                                        "it is %1 s.")
                .arg(number(a.steerLagS)));
    if (auto r = requirePositive(a.accelMaxMps2, "accelMaxMps2", "longitudinal acceleration limit", "m/s^2"); !r)
        return r;
    return {};
}

}  // namespace sp
