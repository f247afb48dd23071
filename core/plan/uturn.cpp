#include "plan/uturn.h"

#include <cmath>
#include <numbers>

#include <QCoreApplication>

namespace sp {

namespace {

QString metres(double v)
{
    return QString::number(v, 'f', 3) + QStringLiteral(" m");
}

/// p7 closer than this to p3, or to the line of the row being left, leaves the turn undefined.
constexpr double kMinOffsetM = 1e-9;

}  // namespace

Expected<UTurnPoints> tableIIIUTurn(const Eigen::Vector2d& p3, const Eigen::Vector2d& p7, double rowHeadingRad,
                                    double rowSpacingM, double rmM)
{
    if (!p3.allFinite())
        return fail(Error::Kind::Invalid,
                    QCoreApplication::translate("sp::Planner", "The end of the row (p3) is not a finite position."), {},
                    -1, QStringLiteral("p3"));
    if (!p7.allFinite())
        return fail(
            Error::Kind::Invalid,
            QCoreApplication::translate("sp::Planner", "The start of the next row (p7) is not a finite position."), {},
            -1, QStringLiteral("p7"));
    if (!std::isfinite(rowHeadingRad))
        return fail(Error::Kind::Invalid,
                    QCoreApplication::translate("sp::Planner", "The row heading is not a finite angle."));
    if (!std::isfinite(rowSpacingM) || rowSpacingM <= 0.0)
        return fail(Error::Kind::Invalid,
                    QCoreApplication::translate("sp::Planner",
                                                "The row spacing w_f + w_p is %1; it must be finite and positive.")
                        .arg(metres(rowSpacingM)),
                    {}, -1, {}, QStringLiteral("w_f + w_p"));
    if (!std::isfinite(rmM) || rmM <= 0.0)
        return fail(
            Error::Kind::Invalid,
            QCoreApplication::translate("sp::Planner", "The turn radius r_m is %1; it must be finite and positive.")
                .arg(metres(rmM)),
            {}, -1, {}, QStringLiteral("r_m"));

    const Eigen::Vector2d forward(std::cos(rowHeadingRad), std::sin(rowHeadingRad));
    const Eigen::Vector2d right(forward.y(), -forward.x());
    const Eigen::Vector2d rel = p7 - p3;
    if (rel.norm() <= kMinOffsetM)
        return fail(Error::Kind::Invalid,
                    QCoreApplication::translate(
                        "sp::Planner",
                        "The start of the next row (p7) coincides with the end of this row (p3), so there "
                        "is no U-turn to plan."),
                    {}, -1, QStringLiteral("p7"));
    const double lateral = rel.dot(right);
    if (std::abs(lateral) <= kMinOffsetM)
        return fail(Error::Kind::Invalid,
                    QCoreApplication::translate(
                        "sp::Planner",
                        "The start of the next row (p7) lies on the line of the row being left, %1 %2 p3, "
                        "so the side of the U-turn is undefined.")
                        .arg(metres(std::abs(rel.dot(forward))),
                             rel.dot(forward) >= 0.0 ? QCoreApplication::translate("sp::Planner", "ahead of")
                                                     : QCoreApplication::translate("sp::Planner", "behind")),
                    {}, -1, QStringLiteral("p7"));

    const double halfSpacing = rowSpacingM / 2.0;
    if (halfSpacing > rmM)
        return fail(Error::Kind::Geometry,
                    QCoreApplication::translate(
                        "sp::Planner",
                        "Table III has no solution: half the row spacing, (w_f + w_p)/2 = %1, exceeds the "
                        "turn radius r_m = %2, so the U-turn circle cannot reach the next row; this row "
                        "spacing needs another turn shape (for example two arcs joined by a straight "
                        "piece).")
                        .arg(metres(halfSpacing), metres(rmM)));

    // Table III in the row frame (READING-NOTES §2): origin p3, y' along the direction of travel,
    // x' across the rows towards p7. The paper's frame (rows along +y, next row at +x) is the
    // case p7 to the right of travel; a turn to the left is its mirror image x' -> -x'.
    const bool turnsLeft = lateral < 0.0;
    const Eigen::Vector2d across = turnsLeft ? Eigen::Vector2d(-right) : right;
    const auto toLocal = [&](const Eigen::Vector2d& q) -> Eigen::Vector2d {
        return p3 + q.x() * across + q.y() * forward;
    };

    constexpr double quarter = std::numbers::pi / 2.0;
    const double theta = std::acos(halfSpacing / rmM);          // angle p_c p_3 p_7
    const double theta2 = (theta + quarter) / 2.0 + quarter;    // angle of p4 about p_c
    const double theta3 = quarter - (theta + quarter) / 2.0;    // angle of p6 about p_c
    const Eigen::Vector2d pc(rmM * std::cos(theta), rmM * std::sin(theta));
    const Eigen::Vector2d p4 = pc + rmM * Eigen::Vector2d(std::cos(theta2), std::sin(theta2));
    const Eigen::Vector2d p5 = pc + Eigen::Vector2d(0.0, rmM);
    const Eigen::Vector2d p6 = pc + rmM * Eigen::Vector2d(std::cos(theta3), std::sin(theta3));

    UTurnPoints out;
    out.pc = toLocal(pc);
    out.p4 = toLocal(p4);
    out.p5 = toLocal(p5);
    out.p6 = toLocal(p6);
    out.theta = theta;
    out.turnsLeft = turnsLeft;
    return out;
}

}  // namespace sp
