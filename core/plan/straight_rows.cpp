#include "plan/straight_rows.h"

#include "field/field_model.h"
#include "plan/plan_text.h"
#include "plan/route_planner.h"
#include "plan/speed_law.h"
#include "plan/turn_geometry.h"
#include "plan/turn_planner.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include <QCoreApplication>

namespace sp {

namespace {

using plan_text::describeRow;
using plan_text::metres;
using plan_text::sentence;

constexpr double kInf = std::numeric_limits<double>::infinity();
/// A row of the fitted spline further than this off its straight line is a planner bug, m.
constexpr double kRowStraightToleranceM = 1e-3;
/// Rows are cut into spline segments of at most this length where they run at constant speed, m:
/// the cubics are exact there (a straight line at constant speed), so the cut only bounds how far
/// apart the knots the map and the robot link see are.
constexpr double kRowCruiseKnotM = 10.0;
/// Knots per speed change: the spline reproduces the smoothstep's quartic distance closely.
constexpr int kKnotsPerSpeedChange = 4;
/// Arc lengths from a cusp at which a K-turn leg gets extra knots, m (geometric, to 8 cm).
constexpr std::array<double, 7> kRestKnotArcsM = {0.0005, 0.0015, 0.004, 0.01, 0.02, 0.04, 0.08};
/// At most this many turns are named in one planning remark; the rest are counted.
constexpr int kTurnsNamed = 4;

Eigen::Vector2d dir(double h) { return {std::cos(h), std::sin(h)}; }

/// Knot times of a row: start and end, the speed changes in kKnotsPerSpeedChange steps, the
/// cruise in pieces of at most kRowCruiseKnotM (at least two, so the row keeps a mid-point).
std::vector<double> rowKnotTimes(const SpeedLaw& law, double len)
{
    std::vector<double> t{0.0};
    const auto push = [&](double v) {
        if (v > t.back() + 1e-9 && v < law.duration - 1e-9)
            t.push_back(v);
    };
    for (int k = 1; k <= kKnotsPerSpeedChange && law.tUp > 0.0; ++k)
        push(law.tUp * k / kKnotsPerSpeedChange);
    const double cruiseT = law.duration - law.tUp - law.tDown;
    const double cruiseLen = law.vCruise * cruiseT;
    const int pieces = std::max(law.tUp > 0.0 || law.tDown > 0.0 ? 1 : 2,
                                static_cast<int>(std::ceil(cruiseLen / kRowCruiseKnotM)));
    for (int k = 1; k <= pieces && cruiseT > 1e-9; ++k)
        push(law.tUp + cruiseT * k / pieces);
    for (int k = 1; k < kKnotsPerSpeedChange && law.tDown > 0.0; ++k)
        push(law.duration - law.tDown + law.tDown * k / kKnotsPerSpeedChange);
    if (t.size() < 2 && len > 0.0)
        push(law.duration / 2.0);
    t.push_back(law.duration);
    return t;
}

/// One piece of the path, fitted as its own clamped spline: a row driven one way, or one leg of
/// a turn (a U or omega is one leg; a K-turn three or five, at rest at every cusp).
struct Piece {
    bool isRow = true;
    int row = 0;            // field row driven (a row piece) or left (a turn leg)
    int turn = -1;          // the turn a leg belongs to (index into the route's turns)
    bool reverse = false;   // a reverse leg
    bool lastLeg = false;   // the last leg of its turn: it ends at the next row's start
    bool forward = true;    // a row piece driven from its start to its end
    const PieceCurve* curve = nullptr;  // a turn leg's curve
    Eigen::Vector2d entry, exit;        // a row piece's ends in the direction driven
    double length = 0.0, duration = 0.0;
    double vIn = 0.0, vOut = 0.0;
    SpeedLaw law;
    std::vector<double> times;             // knot times within the piece, s
    std::vector<Eigen::Vector2d> knots;    // m
    Eigen::Vector2d vStart, vEnd;          // m/s
    LegLayout* layout = nullptr;           // a turn leg's entry in the plan cache, if there is one
};

QString turnList(const std::vector<Row>& rows, const std::vector<int>& from, const std::vector<int>& to)
{
    QStringList names;
    for (std::size_t i = 0; i < from.size() && static_cast<int>(i) < kTurnsNamed; ++i)
        names << QCoreApplication::translate("sp::Planner", "row %1 -> row %2").arg(from[i] + 1).arg(to[i] + 1);
    QString list = names.join(QStringLiteral(", "));
    // lupdate misses a translate() whose count is a cast expression: name the count first.
    if (const int more = static_cast<int>(from.size()) - kTurnsNamed; more > 0)
        list += QCoreApplication::translate("sp::Planner", " and %n more", nullptr, more);
    Q_UNUSED(rows);
    return list;
}

}  // namespace

Expected<PlannedPath> planStraightRows(const std::vector<Row>& rows, const FieldParams& field, const Timing& timing,
                                       const VehicleFootprint& vehicle, const StraightRowsParams& params,
                                       const RowOrder& order, PlanCache* cache)
{
    if (cache)
        cache->trim();
    if (rows.empty())
        return fail(Error::Kind::Invalid,
                    QCoreApplication::translate("sp::Planner", "There are no rows to plan a path through."));
    if (auto ok = validate(field); !ok)
        return std::unexpected(ok.error());
    if (auto ok = validate(vehicle); !ok)
        return std::unexpected(ok.error());
    if (timing.segmentTimeS && (!std::isfinite(*timing.segmentTimeS) || *timing.segmentTimeS <= 0.0))
        return fail(
            Error::Kind::Invalid,
            QCoreApplication::translate("sp::Planner", "The segment time is %1 s; it must be finite and positive.")
                .arg(*timing.segmentTimeS, 0, 'g', 6),
            {}, -1, {}, QStringLiteral("segmentTime"));
    if (!timing.segmentTimeS) {
        for (const auto& [v, name, key] : {std::tuple{timing.rowSpeedMps, "row", "rowSpeed"},
                                           std::tuple{timing.turnSpeedMps, "turn", "turnSpeed"}})
            if (!std::isfinite(v) || v <= 0.0)
                return fail(Error::Kind::Invalid,
                            QCoreApplication::translate("sp::Planner",
                                                        "The %1 speed is %2 m/s; it must be finite and positive.")
                                .arg(QLatin1String(name))
                                .arg(v, 0, 'g', 6),
                            {}, -1, {}, QLatin1String(key));
    }
    for (const auto& [v, name] : {std::pair{params.radiusSafetyFactor, "radius safety factor"},
                                  std::pair{params.clothoidM, "clothoid length (m)"},
                                  std::pair{params.speedChangeAccelMps2, "speed-change acceleration (m/s^2)"},
                                  std::pair{params.turnKnotSpacingM, "turn knot spacing (m)"},
                                  std::pair{params.kTurnClothoidM, "K-turn clothoid length (m)"}})
        if (!std::isfinite(v) || v <= 0.0)
            return fail(Error::Kind::Invalid,
                        QCoreApplication::translate("sp::Planner",
                                                    "The straight-rows %1 is %2; it must be finite and positive.")
                            .arg(QLatin1String(name))
                            .arg(v, 0, 'g', 6));
    if (!std::isfinite(params.headlandMarginM) || !std::isfinite(params.bedMarginM) || params.headlandMarginM < 0.0 ||
        params.bedMarginM < 0.0)
        return fail(Error::Kind::Invalid,
                    QCoreApplication::translate(
                        "sp::Planner",
                        "The straight-rows headland margin (%1 m) and bed margin (%2 m) must be finite and "
                        "not negative.")
                        .arg(params.headlandMarginM)
                        .arg(params.bedMarginM));
    if (auto ok = plan_text::checkRowEnds(rows); !ok)
        return std::unexpected(ok.error());
    auto model = FieldModel::fromRows(rows, field);
    if (!model)
        return std::unexpected(model.error());

    TurnPlanner planner(*model, vehicle, params, timing, cache ? &cache->turns : nullptr);
    auto choice = planRoute(rows, order, planner, cache ? &cache->routes : nullptr);
    if (!choice)
        return std::unexpected(choice.error());

    PlannedPath path;
    path.route = choice->route;
    path.order = choice->order;

    // The pieces in driving order: a row, then the legs of the turn after it, then the next row.
    std::vector<Piece> pieces;
    for (std::size_t k = 0; k < path.route.size(); ++k) {
        const RouteStep& step = path.route[k];
        const Row& r = rows[static_cast<std::size_t>(step.row)];
        Piece row;
        row.isRow = true;
        row.row = step.row;
        row.entry = step.forward ? r.start : r.end;
        row.exit = step.forward ? r.end : r.start;
        row.length = r.length();
        row.forward = step.forward;
        pieces.push_back(row);
        if (k + 1 == path.route.size())
            break;
        const TurnDesign& turn = choice->turns[k];
        for (std::size_t l = 0; l < turn.legs.size(); ++l) {
            Piece leg;
            leg.isRow = false;
            leg.row = step.row;
            leg.turn = static_cast<int>(k);
            leg.reverse = turn.legs[l].reverse;
            leg.lastLeg = l + 1 == turn.legs.size();
            leg.curve = &turn.legs[l].curve;
            leg.length = turn.legs[l].curve.length();
            pieces.push_back(leg);
        }
    }

    // Speed laws. Rows and turns meet at the row speed (by speeds) or at the slowest piece's mean
    // speed (fixed segment time), so that no piece has to speed up beyond its mean to keep its time;
    // the legs of a K-turn meet at rest. With a segment time T a row takes 2 T and a turn 4 T, shared
    // by its legs in proportion to their lengths.
    double vJoin = timing.rowSpeedMps;
    if (timing.segmentTimeS) {
        const double T = *timing.segmentTimeS;
        std::vector<double> turnLength(choice->turns.size(), 0.0);
        for (const Piece& pc : pieces)
            if (!pc.isRow)
                turnLength[static_cast<std::size_t>(pc.turn)] += pc.length;
        vJoin = kInf;
        for (Piece& pc : pieces) {
            pc.duration = pc.isRow ? 2.0 * T : 4.0 * T * pc.length / turnLength[static_cast<std::size_t>(pc.turn)];
            vJoin = std::min(vJoin, pc.length / pc.duration);
        }
    }
    for (std::size_t i = 0; i < pieces.size(); ++i) {
        Piece& pc = pieces[i];
        const bool atRowStart = pc.isRow || (i > 0 && pieces[i - 1].isRow);
        const bool atRowEnd = pc.isRow || pc.lastLeg;
        pc.vIn = i == 0 ? 0.0 : (atRowStart ? vJoin : 0.0);
        pc.vOut = i + 1 == pieces.size() ? 0.0 : (atRowEnd ? vJoin : 0.0);
        if (timing.segmentTimeS)
            pc.law = lawByTime(pc.length, pc.vIn, pc.vOut, pc.duration);
        else
            pc.law = lawBySpeed(pc.length, pc.vIn, pc.isRow ? timing.rowSpeedMps : timing.turnSpeedMps, pc.vOut,
                                params.speedChangeAccelMps2);
        if (pc.isRow) {
            const Eigen::Vector2d u = (pc.exit - pc.entry) / pc.length;
            pc.times = rowKnotTimes(pc.law, pc.length);
            for (double t : pc.times)
                pc.knots.push_back(pc.entry + pc.law.distance(t) * u);
            pc.knots.back() = pc.exit;
            pc.vStart = pc.vIn * u;
            pc.vEnd = pc.vOut * u;
        } else {
            const PieceCurve& curve = *pc.curve;
            // The same leg with the same law and knot rules as in a plan before: its layout.
            const double spacing = choice->turns[static_cast<std::size_t>(pc.turn)].type == TurnType::KTurn
                                       ? std::min(params.turnKnotSpacingM, params.kTurnClothoidM / 4.0)
                                       : params.turnKnotSpacingM;
            const bool restIn = pc.vIn == 0.0 && i > 0, restOut = pc.vOut == 0.0 && i + 1 < pieces.size();
            if (cache) {
                ExactKey key;
                const Pose2 start = curve.pose(0.0);
                key.add(start.position);
                key.add(start.heading);
                for (const CurvePiece& cp : curve.pieces())
                    for (double v : {cp.lengthM, cp.kappa0, cp.kappa1})
                        key.add(v);
                for (double v : {pc.vIn, pc.vOut, pc.law.vIn, pc.law.vCruise, pc.law.vOut, pc.law.tUp, pc.law.tDown, pc.law.duration,
                                 spacing})
                    key.add(v);
                key.add(restIn);
                key.add(restOut);
                bool found = false;
                pc.layout = &cache->legs.at(key, found);
                if (found) {
                    pc.times = pc.layout->times;
                    pc.knots = pc.layout->knots;
                    pc.vStart = pc.layout->vStart;
                    pc.vEnd = pc.layout->vEnd;
                    continue;
                }
            }
            // Knots at every piece boundary of the curve (where the curvature's slope jumps) and
            // where the speed changes begin and end (where the jerk jumps): a cubic spline's
            // third derivative may jump at its knots, so there the fit stays close. In between,
            // knots at most turnKnotSpacingM apart.
            // A K-turn's short clothoids change the curvature four times as fast: knots closer
            // (`spacing` above).
            std::vector<double> arcs;
            const std::vector<double>& starts = curve.pieceStarts();
            for (std::size_t q = 0; q + 1 < starts.size(); ++q) {
                const double len = starts[q + 1] - starts[q];
                const int n = std::max(1, static_cast<int>(std::ceil(len / spacing)));
                for (int k = 0; k < n; ++k)
                    arcs.push_back(starts[q] + len * k / n);
            }
            for (double tb : {pc.law.tUp, pc.law.duration - pc.law.tDown})
                if (tb > 0.0 && tb < pc.law.duration)
                    arcs.push_back(pc.law.distance(tb));
            // Knots close to a cusp, where the leg starts or ends at rest: there the distance grows
            // like t^3 (the smoothstep), which a clamped cubic follows only with knots close by;
            // with the knots every turnKnotSpacingM it would bend the first centimetres of the leg
            // off its clothoid (docs/uturn.md, "K-turns").
            for (double a : kRestKnotArcsM) {
                if (restIn)
                    arcs.push_back(a);
                if (restOut)
                    arcs.push_back(pc.length - a);
            }
            std::sort(arcs.begin(), arcs.end());
            std::vector<double> kept;
            for (double a : arcs)
                if (a > 1e-6 && a < pc.length - 1e-6 && (kept.empty() || a - kept.back() > 2e-4))
                    kept.push_back(a);
            pc.times.push_back(0.0);
            pc.knots.push_back(curve.pose(0.0).position);
            for (double a : kept) {
                pc.times.push_back(pc.law.timeAt(a));
                pc.knots.push_back(curve.pose(a).position);
            }
            pc.times.push_back(pc.law.duration);
            pc.knots.push_back(curve.end().position);
            pc.vStart = pc.vIn * dir(curve.pose(0.0).heading);
            pc.vEnd = pc.vOut * dir(curve.end().heading);
            if (pc.layout) {
                pc.layout->times = pc.times;
                pc.layout->knots = pc.knots;
                pc.layout->vStart = pc.vStart;
                pc.layout->vEnd = pc.vEnd;
            }
        }
    }
    // Pieces share their end knots exactly: a turn starts at the row's end and ends at the next
    // row's start, and a K-turn's legs meet at their cusps. The rows' knots stay their anchors, so
    // that a row's fit never depends on the turns beside it.
    for (std::size_t i = 0; i + 1 < pieces.size(); ++i)
        if (pieces[i + 1].isRow)
            pieces[i].knots.back() = pieces[i + 1].entry;
    for (std::size_t i = 1; i < pieces.size(); ++i)
        pieces[i].knots.front() = pieces[i - 1].knots.back();

    std::vector<SplineSegment> segments;
    {
        std::size_t n = 0;  // the path's segments: a 300-row field has 35 000, so grow them once
        for (const Piece& pc : pieces)
            n += pc.times.size() - 1;
        segments.reserve(n);
        path.roles.reserve(n);
        path.segmentRow.reserve(n);
        path.segmentTimes.reserve(n);
        path.reverse.reserve(n);
        path.points.reserve(n + 1);
    }
    bool anyReverse = false;
    for (std::size_t i = 0; i < pieces.size(); ++i) {
        Piece& pc = pieces[i];
        // A leg fitted before between the same end knots keeps its fit.
        LegLayout* layout = pc.layout;
        const bool refit = !layout || !layout->fitted || layout->fittedFront != pc.knots.front() ||
                           layout->fittedBack != pc.knots.back();
        std::vector<SplineSegment> fitted;
        if (refit) {
            std::vector<double> dt;
            for (std::size_t k = 1; k < pc.times.size(); ++k)
                dt.push_back(pc.times[k] - pc.times[k - 1]);
            auto spline = CubicSpline::fitClamped(pc.knots, dt, pc.vStart, pc.vEnd);
            if (!spline)
                return std::unexpected(spline.error());
            fitted = spline->segments();
            if (layout) {
                layout->fitted = true;
                layout->fittedFront = pc.knots.front();
                layout->fittedBack = pc.knots.back();
                layout->segments = fitted;
            }
        }
        const std::vector<SplineSegment>& pieceSegments = refit ? fitted : layout->segments;
        const SegmentRole role = pc.isRow ? SegmentRole::Row : SegmentRole::Turn;
        for (const SplineSegment& g : pieceSegments) {
            segments.push_back(g);
            path.roles.push_back(role);
            path.segmentRow.push_back(pc.row);
            path.segmentTimes.push_back(g.T);
            path.reverse.push_back(pc.reverse);
            anyReverse = anyReverse || pc.reverse;
        }
        if (pc.isRow) {
            // The row's knots and end velocities lie on its line, so the fitted cubics do too, up
            // to rounding: the lateral offset n . (p(tau) - start) is bounded by its coefficients.
            const Eigen::Vector2d u = (pc.exit - pc.entry) / pc.length;
            const Eigen::Vector2d nrm(-u.y(), u.x());
            for (const SplineSegment& g : pieceSegments) {
                const double T = g.T;
                const double bound = std::abs(nrm.x() * g.x[0] + nrm.y() * g.y[0] - nrm.dot(pc.entry)) +
                                     std::abs(nrm.x() * g.x[1] + nrm.y() * g.y[1]) * T +
                                     std::abs(nrm.x() * g.x[2] + nrm.y() * g.y[2]) * T * T +
                                     std::abs(nrm.x() * g.x[3] + nrm.y() * g.y[3]) * T * T * T;
                if (bound > kRowStraightToleranceM)
                    return fail(Error::Kind::Numeric,
                                sentence(QCoreApplication::translate(
                                             "sp::Planner",
                                             "%1 of the straight-rows path leaves its centre line by up to "
                                             "%2, more than %3: the spline fit lost its straightness.")
                                             .arg(describeRow(rows, static_cast<std::size_t>(pc.row)), metres(bound),
                                                  metres(kRowStraightToleranceM))));
            }
        }
        // Pieces share their end knots: every piece after the first adds its knots from its second.
        const Row& r = rows[static_cast<std::size_t>(pc.row)];
        for (std::size_t k = i == 0 ? 0 : 1; k < pc.knots.size(); ++k) {
            const bool first = k == 0, last = k + 1 == pc.knots.size();
            PathPoint p;
            p.position = pc.knots[k];
            p.row = pc.row;
            if (pc.isRow && (first || last)) {
                p.origin = PointOrigin::Anchor;
                const bool atStart = first == pc.forward;
                p.name = atStart ? r.startName : r.endName;
            } else if (pc.isRow) {
                p.origin = PointOrigin::RowMidpoint;
            } else if (last && pc.lastLeg) {
                // The next row's first knot: added here, named by the next row's entry anchor.
                const RouteStep& next = path.route[static_cast<std::size_t>(pc.turn) + 1];
                const Row& nr = rows[static_cast<std::size_t>(next.row)];
                p.origin = PointOrigin::Anchor;
                p.row = next.row;
                p.name = next.forward ? nr.startName : nr.endName;
            } else {
                p.origin = PointOrigin::UTurn;
            }
            path.points.push_back(std::move(p));
        }
    }
    if (!anyReverse)
        path.reverse.clear();

    // The turn summaries, with their real durations, and one remark per kind of compromise.
    std::vector<double> turnDuration(choice->turns.size(), 0.0);
    for (const Piece& pc : pieces)
        if (!pc.isRow)
            turnDuration[static_cast<std::size_t>(pc.turn)] += pc.law.duration;
    std::vector<int> narrowFrom, narrowTo, kFrom, kTo;
    double narrowMin = kInf, narrowMax = 0.0;
    for (std::size_t k = 0; k < choice->turns.size(); ++k) {
        const TurnDesign& d = choice->turns[k];
        TurnSummary t;
        t.fromRow = path.route[k].row;
        t.toRow = path.route[k + 1].row;
        t.type = d.type;
        t.radiusM = d.radiusM;
        t.turnsLeft = d.turnsLeft;
        t.depthM = d.fit.depth;
        t.boundaryClearanceM = d.fit.boundaryMin;
        t.lengthM = d.lengthM();
        t.durationS = turnDuration[k];
        path.turns.push_back(t);
        if (d.type == TurnType::KTurn) {
            kFrom.push_back(t.fromRow);
            kTo.push_back(t.toRow);
        } else if (d.radiusM < field.rm - 1e-9) {
            narrowFrom.push_back(t.fromRow);
            narrowTo.push_back(t.toRow);
            narrowMin = std::min(narrowMin, d.radiusM);
            narrowMax = std::max(narrowMax, d.radiusM);
        }
    }
    if (!narrowFrom.empty()) {
        const QString radius = narrowMax - narrowMin < 5e-4
                                   ? metres(narrowMin)
                                   : QCoreApplication::translate("sp::Planner", "%1 to %2").arg(metres(narrowMin), metres(narrowMax));
        const int narrow = static_cast<int>(narrowFrom.size());
        path.warnings << QCoreApplication::translate(
                             "sp::Planner",
                             "%n turn(s) bend with a radius of %1, less than r_m = %2: a turn of radius r_m would "
                             "not fit the headland of w_b = %3, and this is the largest that fits (%4).",
                             nullptr, narrow)
                             .arg(radius, metres(field.rm), metres(field.wb), turnList(rows, narrowFrom, narrowTo));
    }
    if (const int kTurns = static_cast<int>(kFrom.size()); kTurns > 0)
        path.warnings << QCoreApplication::translate(
                             "sp::Planner",
                             "%n turn(s) are K-turns with reverse legs, since no forward turn fits the headland of "
                             "w_b = %1 (%2).",
                             nullptr, kTurns)
                             .arg(metres(field.wb), turnList(rows, kFrom, kTo));

    auto spline = CubicSpline::fromSegments(std::move(segments));
    if (!spline)
        return std::unexpected(spline.error());
    path.spline = std::move(*spline);
    return path;
}

}  // namespace sp
