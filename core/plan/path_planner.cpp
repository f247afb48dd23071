#include "plan/path_planner.h"

#include "plan/plan_text.h"
#include "plan/route_planner.h"
#include "plan/straight_rows.h"
#include "plan/uturn.h"

#include <cmath>

#include <QCoreApplication>

namespace sp {

namespace {

/// A next row's start further than this from the U-turn circle is worth a warning: the surveyed
/// row spacing then differs noticeably from w_f + w_p.
constexpr double kOffCircleWarnM = 0.05;

using plan_text::describeRow;
using plan_text::metres;
using plan_text::sentence;

QString sizeMismatch(std::size_t knots, std::size_t got, const QString& what)
{
    return QCoreApplication::translate("sp::Planner", "%1 knots make %2 segments, but %3 %4 were given.")
        .arg(knots)
        .arg(knots == 0 ? 0 : knots - 1)
        .arg(got)
        .arg(what);
}

}  // namespace

namespace plan_text {

QString metres(double v)
{
    return QString::number(v, 'f', 3) + QStringLiteral(" m");
}

QString describeRow(const std::vector<Row>& rows, std::size_t k)
{
    const Row& r = rows[k];
    if (r.startName.isEmpty() && r.endName.isEmpty())
        return QCoreApplication::translate("sp::Planner", "row %1").arg(k + 1);
    return QCoreApplication::translate("sp::Planner", "row %1 (anchors %2 -> %3)")
        .arg(k + 1)
        .arg(r.startName.isEmpty() ? QStringLiteral("?") : r.startName,
             r.endName.isEmpty() ? QStringLiteral("?") : r.endName);
}

QString sentence(QString s)
{
    if (!s.isEmpty())
        s[0] = s[0].toUpper();
    return s;
}

Expected<void> checkRowEnds(const std::vector<Row>& rows) {
    for (std::size_t k = 0; k < rows.size(); ++k) {
        const Row& r = rows[k];
        const QString feature = QCoreApplication::translate("sp::Planner", "row %1").arg(k + 1);
        if (!r.start.allFinite() || !r.end.allFinite())
            return fail(Error::Kind::Invalid,
                        QCoreApplication::translate("sp::Planner", "The end points of %1 are not finite positions.")
                            .arg(describeRow(rows, k)),
                        {}, -1, feature);
        if ((r.end - r.start).norm() <= 1e-9)
            return fail(
                Error::Kind::Invalid,
                sentence(QCoreApplication::translate(
                             "sp::Planner", "%1 has zero length: its start and end coincide, so it has no direction.")
                             .arg(describeRow(rows, k))),
                {}, -1, feature);
    }
    return {};
}

}  // namespace plan_text

QString toString(PathStyle s)
{
    switch (s) {
    case PathStyle::PaperSpline:
        return QStringLiteral("paper-spline");
    case PathStyle::StraightRows:
        return QStringLiteral("straight-rows");
    }
    return QStringLiteral("paper-spline");
}

std::optional<PathStyle> pathStyleFromString(const QString& name)
{
    for (PathStyle s : {PathStyle::PaperSpline, PathStyle::StraightRows})
        if (name == toString(s))
            return s;
    return std::nullopt;
}

QString pathStyleNames()
{
    return toString(PathStyle::PaperSpline) + QStringLiteral(", ") + toString(PathStyle::StraightRows);
}

QString toString(const RowOrder& o)
{
    switch (o.kind) {
    case RowOrder::Kind::Survey:
        return QStringLiteral("survey");
    case RowOrder::Kind::Serpentine:
        return QStringLiteral("serpentine");
    case RowOrder::Kind::Skip:
        return QStringLiteral("skip:%1").arg(o.skip);
    case RowOrder::Kind::Auto:
        return QStringLiteral("auto");
    }
    return QStringLiteral("auto");
}

std::optional<RowOrder> rowOrderFromString(const QString& name)
{
    if (name == QLatin1String("survey"))
        return RowOrder{RowOrder::Kind::Survey, 1};
    if (name == QLatin1String("serpentine"))
        return RowOrder{RowOrder::Kind::Serpentine, 1};
    if (name == QLatin1String("auto"))
        return RowOrder{RowOrder::Kind::Auto, 1};
    if (name == QLatin1String("skip"))
        return RowOrder{RowOrder::Kind::Skip, 1};
    if (name.startsWith(QLatin1String("skip:"))) {
        bool ok = false;
        const int k = name.mid(5).toInt(&ok);
        if (ok && k >= 1 && k <= 64)
            return RowOrder{RowOrder::Kind::Skip, k};
    }
    return std::nullopt;
}

QString rowOrderNames()
{
    return QStringLiteral("survey, serpentine, skip:K, auto");
}

QString toString(TurnType t)
{
    switch (t) {
    case TurnType::U:
        return QStringLiteral("u");
    case TurnType::Omega:
        return QStringLiteral("omega");
    case TurnType::KTurn:
        return QStringLiteral("k-turn");
    }
    return QStringLiteral("u");
}

Expected<PlannedPath> planPath(const std::vector<Row>& rows, const FieldParams& field, const Timing& timing,
                               const PlanOptions& options, PlanCache* cache)
{
    if (options.style == PathStyle::StraightRows)
        return planStraightRows(rows, field, timing, options.vehicle, options.straightRows, options.rowOrder, cache);

    // The paper's style through the rows in the route's order and directions (rows paired by
    // their geometry all run one way; the route alternates them): the Table III turn points join
    // each driven row to the next, and the path's row indices are mapped back to the field's.
    RowOrder used;
    std::vector<RouteStep> route = fixedRoute(rows, options.rowOrder, &used);
    std::vector<Row> driven;
    driven.reserve(route.size());
    for (const RouteStep& step : route) {
        Row r = rows[static_cast<std::size_t>(step.row)];
        if (!step.forward) {
            std::swap(r.start, r.end);
            std::swap(r.startName, r.endName);
            std::swap(r.startSource, r.endSource);
        }
        driven.push_back(std::move(r));
    }
    auto path = planPath(driven, field, timing);
    if (!path)
        return path;
    const auto fieldRow = [&](int k) {
        return k >= 0 && k < static_cast<int>(route.size()) ? route[static_cast<std::size_t>(k)].row : k;
    };
    for (PathPoint& p : path->points)
        p.row = fieldRow(p.row);
    for (int& r : path->segmentRow)
        r = fieldRow(r);
    path->route = std::move(route);
    path->order = used;
    return path;
}

QString toString(PointOrigin o)
{
    switch (o) {
    case PointOrigin::Anchor:
        return QStringLiteral("anchor");
    case PointOrigin::RowMidpoint:
        return QStringLiteral("row-midpoint");
    case PointOrigin::UTurn:
        return QStringLiteral("uturn");
    }
    return QStringLiteral("anchor");
}

QString pointLabel(std::size_t index) { return QLatin1Char('p') + QString::number(index + 1); }

Expected<PlannedPath> pathFromKnots(std::vector<PathPoint> points, std::vector<SegmentRole> roles,
                                    std::vector<int> segmentRow, std::vector<double> segmentTimes,
                                    const Eigen::Vector2d& v0, const Eigen::Vector2d& vN)
{
    if (points.size() < 2)
        return fail(Error::Kind::Invalid,
                    QCoreApplication::translate("sp::Planner", "A path needs at least 2 knots, but %1 were given.")
                        .arg(points.size()));
    const std::size_t n = points.size() - 1;
    if (roles.size() != n)
        return fail(Error::Kind::Invalid, sizeMismatch(points.size(), roles.size(),
                                                       QCoreApplication::translate("sp::Planner", "segment roles")));
    if (segmentRow.size() != n)
        return fail(Error::Kind::Invalid, sizeMismatch(points.size(), segmentRow.size(),
                                                       QCoreApplication::translate("sp::Planner", "segment rows")));
    if (segmentTimes.size() != n)
        return fail(Error::Kind::Invalid, sizeMismatch(points.size(), segmentTimes.size(),
                                                       QCoreApplication::translate("sp::Planner", "segment times")));

    std::vector<Eigen::Vector2d> knots;
    knots.reserve(points.size());
    for (const PathPoint& p : points)
        knots.push_back(p.position);
    auto spline = CubicSpline::fitClamped(knots, segmentTimes, v0, vN);
    if (!spline)
        return std::unexpected(spline.error());

    PlannedPath path;
    path.points = std::move(points);
    path.roles = std::move(roles);
    path.segmentRow = std::move(segmentRow);
    path.segmentTimes = std::move(segmentTimes);
    path.spline = std::move(*spline);
    return path;
}

Expected<PlannedPath> planPath(const std::vector<Row>& rows, const FieldParams& field, const Timing& timing)
{
    if (rows.empty())
        return fail(Error::Kind::Invalid,
                    QCoreApplication::translate("sp::Planner", "There are no rows to plan a path through."));
    if (auto ok = validate(field); !ok)
        return std::unexpected(ok.error());
    if (timing.segmentTimeS && (!std::isfinite(*timing.segmentTimeS) || *timing.segmentTimeS <= 0.0))
        return fail(
            Error::Kind::Invalid,
            QCoreApplication::translate("sp::Planner", "The segment time is %1 s; it must be finite and positive.")
                .arg(*timing.segmentTimeS, 0, 'g', 6),
            {}, -1, {}, QStringLiteral("segmentTime"));
    if (auto ok = plan_text::checkRowEnds(rows); !ok)
        return std::unexpected(ok.error());

    // Per row 3 knots; per turn 3 more (p4, p5, p6). The paper's two rows give p1..p9.
    const std::size_t knotCount = 3 * rows.size() + 3 * (rows.size() - 1);
    std::vector<PathPoint> points;
    std::vector<SegmentRole> roles;
    std::vector<int> segmentRow;
    points.reserve(knotCount);
    roles.reserve(knotCount - 1);
    segmentRow.reserve(knotCount - 1);
    QStringList warnings;

    const auto addPoint = [&](const Eigen::Vector2d& pos, PointOrigin origin, int row, const QString& name) {
        points.push_back(PathPoint{pos, origin, row, name});
    };
    const auto addSegment = [&](SegmentRole role, int row) {
        roles.push_back(role);
        segmentRow.push_back(row);
    };

    for (std::size_t k = 0; k < rows.size(); ++k) {
        const Row& r = rows[k];
        const int row = static_cast<int>(k);
        if (k > 0)
            addSegment(SegmentRole::Turn, row - 1);  // p6 of the previous turn -> this row's start
        addPoint(r.start, PointOrigin::Anchor, row, r.startName);
        addSegment(SegmentRole::Row, row);
        addPoint((r.start + r.end) / 2.0, PointOrigin::RowMidpoint, row, {});
        addSegment(SegmentRole::Row, row);
        addPoint(r.end, PointOrigin::Anchor, row, r.endName);
        if (k + 1 == rows.size())
            break;

        // READING-NOTES §2: Table III with the designed spacing w_f + w_p, not the surveyed one.
        const Row& next = rows[k + 1];
        const double heading = r.heading();
        auto turn = tableIIIUTurn(r.end, next.start, heading, field.rowSpacing(), field.rm);
        if (!turn) {
            Error e = turn.error();
            e.message = QCoreApplication::translate("sp::Planner", "Cannot plan the U-turn from %1 to %2: %3")
                            .arg(describeRow(rows, k), describeRow(rows, k + 1), e.message);
            e.feature = QCoreApplication::translate("sp::Planner", "row %1 -> row %2").arg(k + 1).arg(k + 2);
            return std::unexpected(std::move(e));
        }
        const double offCircle = (next.start - turn->pc).norm() - field.rm;
        if (std::abs(offCircle) > kOffCircleWarnM) {
            const Eigen::Vector2d forward(std::cos(heading), std::sin(heading));
            const Eigen::Vector2d rel = next.start - r.end;
            const double surveyed = std::abs(rel.x() * forward.y() - rel.y() * forward.x());
            const double along = rel.dot(forward);
            warnings << QCoreApplication::translate(
                            "sp::Planner",
                            "The start of %1 lies %2 %3 the U-turn circle (radius r_m = %4) from %5: "
                            "the surveyed row spacing is %6 and the start is %7 %8 the end of the row, "
                            "but the turn is planned for w_f + w_p = %9, so the turn does not end "
                            "on the circle.")
                            .arg(describeRow(rows, k + 1), metres(std::abs(offCircle)),
                                 offCircle > 0.0 ? QCoreApplication::translate("sp::Planner", "outside")
                                                 : QCoreApplication::translate("sp::Planner", "inside"),
                                 metres(field.rm), describeRow(rows, k), metres(surveyed), metres(std::abs(along)),
                                 along >= 0.0 ? QCoreApplication::translate("sp::Planner", "beyond")
                                              : QCoreApplication::translate("sp::Planner", "short of"),
                                 metres(field.rowSpacing()));
        }
        addSegment(SegmentRole::Turn, row);  // end -> p4
        addPoint(turn->p4, PointOrigin::UTurn, row, {});
        addSegment(SegmentRole::Turn, row);  // p4 -> p5
        addPoint(turn->p5, PointOrigin::UTurn, row, {});
        addSegment(SegmentRole::Turn, row);  // p5 -> p6
        addPoint(turn->p6, PointOrigin::UTurn, row, {});
    }

    std::vector<double> times;
    if (timing.segmentTimeS) {
        times.assign(roles.size(), *timing.segmentTimeS);
    } else {
        std::vector<Eigen::Vector2d> knots;
        knots.reserve(points.size());
        for (const PathPoint& p : points)
            knots.push_back(p.position);
        auto t = segmentTimesFromSpeeds(knots, roles, timing.rowSpeedMps, timing.turnSpeedMps);
        if (!t)
            return std::unexpected(t.error());
        times = std::move(*t);
    }

    auto path = pathFromKnots(std::move(points), std::move(roles), std::move(segmentRow), std::move(times));
    if (!path)
        return path;
    path->warnings = std::move(warnings);
    return path;
}

}  // namespace sp
