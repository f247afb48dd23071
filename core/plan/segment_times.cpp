#include "plan/segment_times.h"

#include <cmath>

#include <QCoreApplication>

namespace sp {

namespace {

QString num(double v)
{
    return QString::number(v, 'g', 6);
}

/// Knots closer than this are the same point: a segment needs a length to be driven at a speed.
constexpr double kMinSegmentLengthM = 1e-9;

}  // namespace

Expected<std::vector<double>> segmentTimesFromSpeeds(std::span<const Eigen::Vector2d> knots,
                                                     std::span<const SegmentRole> roles, double rowSpeedMps,
                                                     double turnSpeedMps)
{
    if (!std::isfinite(rowSpeedMps) || rowSpeedMps <= 0.0)
        return fail(
            Error::Kind::Invalid,
            QCoreApplication::translate("sp::Planner", "The row speed is %1 m/s; it must be finite and positive.")
                .arg(num(rowSpeedMps)),
            {}, -1, {}, QStringLiteral("rowSpeed"));
    if (!std::isfinite(turnSpeedMps) || turnSpeedMps <= 0.0)
        return fail(
            Error::Kind::Invalid,
            QCoreApplication::translate("sp::Planner", "The turn speed is %1 m/s; it must be finite and positive.")
                .arg(num(turnSpeedMps)),
            {}, -1, {}, QStringLiteral("turnSpeed"));
    if (knots.size() < 2)
        return fail(Error::Kind::Invalid, QCoreApplication::translate(
                                              "sp::Planner", "Segment times need at least 2 knots, but %1 were given.")
                                              .arg(knots.size()));
    if (roles.size() != knots.size() - 1)
        return fail(
            Error::Kind::Invalid,
            QCoreApplication::translate("sp::Planner", "%1 knots make %2 segments, but %3 segment roles were given.")
                .arg(knots.size())
                .arg(knots.size() - 1)
                .arg(roles.size()));

    std::vector<double> times;
    times.reserve(roles.size());
    for (std::size_t i = 0; i < roles.size(); ++i) {
        const double chord = (knots[i + 1] - knots[i]).norm();
        if (!std::isfinite(chord))
            return fail(Error::Kind::Invalid,
                        QCoreApplication::translate(
                            "sp::Planner", "Segment %1 (knot %1 to knot %2) has a knot that is not a finite position.")
                            .arg(i)
                            .arg(i + 1),
                        {}, -1, QCoreApplication::translate("sp::Planner", "segment %1").arg(i));
        if (chord <= kMinSegmentLengthM)
            return fail(Error::Kind::Invalid,
                        QCoreApplication::translate(
                            "sp::Planner",
                            "Segment %1 has zero length: knots %1 and %2 coincide at (%3 m, %4 m), so no "
                            "segment time follows from a speed.")
                            .arg(i)
                            .arg(i + 1)
                            .arg(num(knots[i].x()), num(knots[i].y())),
                        {}, -1, QCoreApplication::translate("sp::Planner", "segment %1").arg(i));
        const double v = roles[i] == SegmentRole::Row ? rowSpeedMps : turnSpeedMps;
        times.push_back(chord / v);
    }
    return times;
}

}  // namespace sp
