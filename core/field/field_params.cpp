#include "field/field_params.h"

#include <cmath>
#include <tuple>

#include <QCoreApplication>

namespace sp {

namespace {

// The error names the parameter twice: in Error::field for programs (the settings dock
// highlights that input) and in the sentence for people.
std::unexpected<Error> badParameter(const QString& name, const QString& sentence)
{
    return fail(Error::Kind::Invalid, sentence, {}, -1, {}, name);
}

QString metres(double v) { return QString::number(v, 'g', 6) + QStringLiteral(" m"); }

Expected<void> requirePositive(double value, const QString& name, const QString& display)
{
    if (!std::isfinite(value) || value <= 0.0)
        return badParameter(
            name, QCoreApplication::translate("sp::Field", "The %1 must be a finite length greater than 0 m; it is %2.")
                      .arg(display, metres(value)));
    return {};
}

}  // namespace

double VehicleFootprint::physicalMinRadius() const
{
    // Opposite-phase four-wheel steering: both axles steer by delta_max in opposite senses, so the
    // instantaneous centre lies on the lateral line through the middle of the wheelbase, L/2 from
    // each axle: r = (L/2) / tan(delta_max) (READING-NOTES §3).
    return wheelbase / (2.0 * std::tan(steerLimitRad));
}

Expected<void> validate(const FieldParams& p)
{
    if (auto r =
            requirePositive(p.wf, QStringLiteral("w_f"), QCoreApplication::translate("sp::Field", "bed width w_f"));
        !r)
        return r;
    if (auto r =
            requirePositive(p.wp, QStringLiteral("w_p"), QCoreApplication::translate("sp::Field", "furrow width w_p"));
        !r)
        return r;
    if (!std::isfinite(p.ww) || p.ww < 0.0)
        return badParameter(
            QStringLiteral("w_w"),
            QCoreApplication::translate("sp::Field",
                                        "The wheel clearance w_w must be a finite length of at least 0 m; it is %1.")
                .arg(metres(p.ww)));
    if (auto r = requirePositive(p.wb, QStringLiteral("w_b"),
                                 QCoreApplication::translate("sp::Field", "headland depth w_b"));
        !r)
        return r;
    if (auto r = requirePositive(p.rm, QStringLiteral("r_m"),
                                 QCoreApplication::translate("sp::Field", "planning turn radius r_m"));
        !r)
        return r;
    return {};
}

Expected<void> validate(const VehicleFootprint& v)
{
    if (auto r = requirePositive(v.track, QStringLiteral("track"),
                                 QCoreApplication::translate("sp::Field", "vehicle track w"));
        !r)
        return r;
    if (auto r = requirePositive(v.bodyLength, QStringLiteral("bodyLength"),
                                 QCoreApplication::translate("sp::Field", "body length l"));
        !r)
        return r;
    if (auto r = requirePositive(v.wheelbase, QStringLiteral("wheelbase"),
                                 QCoreApplication::translate("sp::Field", "wheelbase L"));
        !r)
        return r;
    if (!std::isfinite(v.tyreWidth) || v.tyreWidth < 0.0 || v.tyreWidth >= v.track)
        return badParameter(
            QStringLiteral("tyreWidth"),
            QCoreApplication::translate("sp::Field",
                                        "The tyre width must be at least 0 m and less than the track (%1); it is %2.")
                .arg(metres(v.track), metres(v.tyreWidth)));
    if (!std::isfinite(v.steerLimitRad) || v.steerLimitRad <= 0.0 || v.steerLimitRad >= std::numbers::pi / 2.0)
        return badParameter(
            QStringLiteral("steerLimit"),
            QCoreApplication::translate(
                "sp::Field", "The steering limit must lie strictly between 0 and 90 degrees; it is %1 degrees.")
                .arg(v.steerLimitRad * 180.0 / std::numbers::pi, 0, 'g', 6));
    for (const auto& [value, name, display] :
         {std::tuple{v.maxRowSpeedMps, QStringLiteral("maxRowSpeed"), QCoreApplication::translate("sp::Field", "maximum row speed")},
          std::tuple{v.maxTurnSpeedMps, QStringLiteral("maxTurnSpeed"),
                     QCoreApplication::translate("sp::Field", "maximum turn speed")}})
        if (!std::isfinite(value) || value <= 0.0)
            return badParameter(name, QCoreApplication::translate("sp::Field",
                                                                  "The %1 must be a finite speed greater than 0 m/s; it is %2 m/s.")
                                          .arg(display)
                                          .arg(value, 0, 'g', 6));
    return {};
}

double wheelClearance(const FieldParams& field, const VehicleFootprint& vehicle)
{
    return vehicle.track / 2.0 - field.wf / 2.0;  // READING-NOTES §3: w_w = w/2 - w_f/2
}

std::optional<QString> wheelClearanceWarning(const FieldParams& field, const VehicleFootprint& vehicle,
                                             double toleranceM)
{
    const double actual = wheelClearance(field, vehicle);
    if (std::abs(actual - field.ww) <= toleranceM)
        return std::nullopt;
    return QCoreApplication::translate(
               "sp::Field",
               "The wheel clearance w_w = %1 m does not match the vehicle: with track w = %2 m and bed width "
               "w_f = %3 m the wheel centre lines clear the bed edges by w/2 - w_f/2 = %4 m. "
               "The path checks use the vehicle's value.")
        .arg(field.ww, 0, 'f', 3)
        .arg(vehicle.track, 0, 'f', 3)
        .arg(field.wf, 0, 'f', 3)
        .arg(actual, 0, 'f', 3);
}

}  // namespace sp
