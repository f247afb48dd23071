#include "plan/straight_rows.h"

#include "field/field_model.h"
#include "plan/plan_text.h"
#include "plan/turn_geometry.h"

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

/// The footprint is tested against the field every this much arc length of a turn, m.
constexpr double kFitSampleM = 0.02;
/// A row of the fitted spline further than this off its straight line is a planner bug, m.
constexpr double kRowStraightToleranceM = 1e-3;
/// Rows are cut into spline segments of at most this length where they run at constant speed, m.
constexpr double kRowCruiseKnotM = 2.5;
/// The bends are drawn this much wider than the chosen radius: the spline through their knots dips
/// up to about 0.03 % below a clothoid-arc join (docs/uturn.md), and the path must keep the radius.
constexpr double kSplineRadiusAllowance = 1.001;
/// Knots per speed change: the spline reproduces the smoothstep's quartic distance closely.
constexpr int kKnotsPerSpeedChange = 4;

Eigen::Vector2d dir(double h) { return {std::cos(h), std::sin(h)}; }

/// A rectangle: centre, unit axis and half extents along and across it.
struct Box {
    Eigen::Vector2d centre, axis;
    double halfLength = 0.0, halfWidth = 0.0;
};

/// Separating-axis test of two rectangles (strict: touching is not overlapping).
bool overlaps(const Box& a, const Box& b)
{
    const Eigen::Vector2d an(-a.axis.y(), a.axis.x()), bn(-b.axis.y(), b.axis.x());
    const Eigen::Vector2d d = b.centre - a.centre;
    for (const Eigen::Vector2d& ax : {a.axis, an, b.axis, bn}) {
        const double ra = a.halfLength * std::abs(a.axis.dot(ax)) + a.halfWidth * std::abs(an.dot(ax));
        const double rb = b.halfLength * std::abs(b.axis.dot(ax)) + b.halfWidth * std::abs(bn.dot(ax));
        if (std::abs(d.dot(ax)) >= ra + rb)
            return false;
    }
    return true;
}

/// How a candidate turn sits in the field.
struct TurnFit {
    double boundaryMin = kInf;  ///< smallest clearance of a footprint corner to the field boundary, m
    double depth = 0.0;         ///< furthest reach of the footprint beyond the row end along the row, m
    int bedHit = -1;            ///< a bed the footprint (with margin) crosses while bending, or -1
    [[nodiscard]] bool fits(const StraightRowsParams& p) const { return bedHit < 0 && boundaryMin >= p.headlandMarginM; }
};

TurnFit assess(const HeadlandTurn& turn, const Pose2& from, const FieldModel& field, const VehicleFootprint& vehicle,
               const StraightRowsParams& params)
{
    const double hl = vehicle.bodyLength / 2.0;
    const double hw = (vehicle.track + vehicle.tyreWidth) / 2.0;
    std::vector<Box> beds;
    for (const Bed& b : field.beds()) {
        const double len = b.length();
        beds.push_back(Box{(b.start + b.end) / 2.0, (b.end - b.start) / len, len / 2.0 + params.bedMarginM,
                           b.width / 2.0 + params.bedMarginM});
    }
    const Eigen::Vector2d u0 = dir(from.heading);
    TurnFit fit;
    const double length = turn.curve.length();
    const int n = std::max(2, static_cast<int>(std::ceil(length / kFitSampleM)));
    for (int k = 0; k <= n; ++k) {
        const double s = length * k / n;
        const Pose2 p = turn.curve.pose(s);
        const Eigen::Vector2d u = dir(p.heading), nrm(-u.y(), u.x());
        for (const Eigen::Vector2d& q : {Eigen::Vector2d(p.position + hl * u + hw * nrm), Eigen::Vector2d(p.position + hl * u - hw * nrm),
                                         Eigen::Vector2d(p.position - hl * u + hw * nrm), Eigen::Vector2d(p.position - hl * u - hw * nrm)}) {
            fit.boundaryMin = std::min(fit.boundaryMin, field.boundaryClearance(q));
            fit.depth = std::max(fit.depth, u0.dot(q - from.position));
        }
        // On the straights the robot straddles its bed as on the row; only the bends must keep
        // the footprint off every bed.
        if (fit.bedHit < 0 && s > turn.straightOutM && s < length - turn.straightInM) {
            const Box body{p.position, u, hl, hw};
            for (std::size_t b = 0; b < beds.size(); ++b)
                if (overlaps(body, beds[b])) {
                    fit.bedHit = static_cast<int>(b);
                    break;
                }
        }
    }
    return fit;
}

/// A piece's speed over time: a smoothstep change from vIn to vCruise over tUp, cruise, and a
/// smoothstep change to vOut over tDown. v = v0 + (v1 - v0) (3x^2 - 2x^3): the acceleration is
/// continuous and zero at both ends of a change, peaking at 1.5 (v1 - v0) / t_change.
struct SpeedLaw {
    double vIn = 0.0, vCruise = 0.0, vOut = 0.0;
    double tUp = 0.0, tDown = 0.0, duration = 0.0;

    [[nodiscard]] static double ramp(double x) { return x * x * x - 0.5 * x * x * x * x; }  // integral of 3x^2 - 2x^3

    [[nodiscard]] double upDistance() const { return 0.5 * (vIn + vCruise) * tUp; }
    [[nodiscard]] double downDistance() const { return 0.5 * (vCruise + vOut) * tDown; }
    [[nodiscard]] double length() const
    {
        return upDistance() + vCruise * (duration - tUp - tDown) + downDistance();
    }
    [[nodiscard]] double distance(double t) const
    {
        t = std::clamp(t, 0.0, duration);
        if (t < tUp)
            return vIn * t + (vCruise - vIn) * tUp * ramp(t / tUp);
        const double downStart = duration - tDown;
        if (t <= downStart || tDown <= 0.0)
            return upDistance() + vCruise * (t - tUp);
        const double y = (t - downStart) / tDown;
        return upDistance() + vCruise * (t - tUp) + (vOut - vCruise) * tDown * ramp(y);
    }
    /// The time at which the distance s is reached (bisection: distance is non-decreasing).
    [[nodiscard]] double timeAt(double s) const
    {
        double lo = 0.0, hi = duration;
        for (int it = 0; it < 200 && hi - lo > 1e-12 * std::max(1.0, duration); ++it) {
            const double mid = 0.5 * (lo + hi);
            (distance(mid) < s ? lo : hi) = mid;
        }
        return 0.5 * (lo + hi);
    }
};

/// The law for a piece of length `len` at speeds: cruise at `vCruise`, changes of peak
/// acceleration `accel`; if the changes do not fit in the piece, a lower cruise speed.
SpeedLaw lawBySpeed(double len, double vIn, double vCruise, double vOut, double accel)
{
    const auto make = [&](double vc) {
        SpeedLaw law{vIn, vc, vOut, 1.5 * std::abs(vc - vIn) / accel, 1.5 * std::abs(vc - vOut) / accel, 0.0};
        law.duration = law.tUp + law.tDown + (len - law.upDistance() - law.downDistance()) / vc;
        return law;
    };
    const auto fitsIn = [&](const SpeedLaw& l) { return l.upDistance() + l.downDistance() <= len; };
    SpeedLaw law = make(vCruise);
    if (fitsIn(law))
        return law;
    // Too short for both changes: blend the cruise speed towards the end speeds.
    const double base = std::max(vIn, vOut);
    double lo = 0.0, hi = 1.0;
    for (int it = 0; it < 60; ++it) {
        const double mid = 0.5 * (lo + hi);
        (fitsIn(make(base + mid * (vCruise - base))) ? lo : hi) = mid;
    }
    const double vc = base + lo * (vCruise - base);
    return make(vc > 0.0 ? vc : 0.5 * vCruise);
}

/// The law for a piece of length `len` in the fixed time `duration`: changes over a quarter of
/// the time each, cruise speed from len = vC (tau - tUp/2 - tDown/2) + (vIn tUp + vOut tDown)/2.
SpeedLaw lawByTime(double len, double vIn, double vOut, double duration)
{
    SpeedLaw law{vIn, 0.0, vOut, duration / 4.0, duration / 4.0, duration};
    law.vCruise = (len - 0.5 * (vIn * law.tUp + vOut * law.tDown)) / (duration - 0.5 * (law.tUp + law.tDown));
    return law;
}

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

struct Piece {
    bool isRow = true;
    int row = 0;
    SpeedLaw law;
    std::vector<double> times;             // knot times within the piece, s
    std::vector<Eigen::Vector2d> knots;    // m
    Eigen::Vector2d vStart, vEnd;          // m/s
};

QString cmText(double m) { return QString::number(m * 100.0, 'f', 1) + QStringLiteral(" cm"); }

}  // namespace

Expected<PlannedPath> planStraightRows(const std::vector<Row>& rows, const FieldParams& field, const Timing& timing,
                                       const VehicleFootprint& vehicle, const StraightRowsParams& params)
{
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
                                  std::pair{params.turnKnotSpacingM, "turn knot spacing (m)"}})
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

    PlannedPath path;

    // The turns: r_m if it fits, else the largest radius that fits (bisection; a larger radius
    // reaches further into the headland), never below the safety factor x the physical minimum.
    const double rMin = params.radiusSafetyFactor * vehicle.physicalMinRadius();
    const double rMax = std::max(field.rm, rMin);
    std::vector<HeadlandTurn> turns;
    for (std::size_t k = 0; k + 1 < rows.size(); ++k) {
        const Row& r = rows[k];
        const Row& next = rows[k + 1];
        const Pose2 from{r.end, r.heading()};
        const Pose2 to{next.start, next.heading()};
        const auto turnName = [&] {
            return QCoreApplication::translate("sp::Planner", "the turn from %1 to %2")
                .arg(describeRow(rows, k), describeRow(rows, k + 1));
        };
        const auto shapeFor = [&](double radius) {
            return HeadlandTurnShape{radius * kSplineRadiusAllowance, params.clothoidM,
                                     std::hypot(vehicle.bodyLength / 2.0, (vehicle.track + vehicle.tyreWidth) / 2.0) +
                                         params.bedMarginM};
        };
        struct Candidate {
            Expected<HeadlandTurn> turn;
            TurnFit fit;
        };
        const auto candidate = [&](double radius) {
            Candidate c{planHeadlandTurn(from, to, shapeFor(radius)), {}};
            if (c.turn)
                c.fit = assess(*c.turn, from, *model, vehicle, params);
            return c;
        };
        Candidate best = candidate(rMax);
        double radius = rMax;
        const Candidate atRm = best;
        if (!best.turn || !best.fit.fits(params)) {
            Candidate low = candidate(rMin);
            if (!low.turn) {
                Error e = low.turn.error();
                e.message = sentence(
                    QCoreApplication::translate("sp::Planner", "Cannot plan %1: %2").arg(turnName(), e.message));
                e.feature = QCoreApplication::translate("sp::Planner", "row %1 -> row %2").arg(k + 1).arg(k + 2);
                return std::unexpected(std::move(e));
            }
            if (!low.fit.fits(params)) {
                const TurnFit& f = low.fit;
                QString why;
                const double depthNeeded = f.depth + params.headlandMarginM;
                if (depthNeeded > field.wb)
                    why = QCoreApplication::translate(
                              "sp::Planner",
                              "the robot's footprint reaches %1 beyond the end of %2, %3 with the %4 margin "
                              "to the field boundary, but the headland is only w_b = %5 deep")
                              .arg(metres(f.depth), QCoreApplication::translate("sp::Planner", "row %1").arg(k + 1),
                                   metres(depthNeeded), cmText(params.headlandMarginM), metres(field.wb));
                else if (f.boundaryMin < params.headlandMarginM)
                    why = QCoreApplication::translate(
                              "sp::Planner",
                              "the robot's footprint comes within %1 of the field boundary (it needs %2 of "
                              "clearance) although it reaches only %3 beyond the row end of the headland's "
                              "w_b = %4")
                              .arg(metres(f.boundaryMin), cmText(params.headlandMarginM), metres(f.depth),
                                   metres(field.wb));
                else
                    why = QCoreApplication::translate(
                              "sp::Planner",
                              "the robot's footprint crosses the bed of row %1 (with a %2 margin) while "
                              "it bends")
                              .arg(f.bedHit + 1)
                              .arg(cmText(params.bedMarginM));
                return fail(Error::Kind::Geometry,
                            sentence(QCoreApplication::translate(
                                         "sp::Planner",
                                         "Cannot fit %1 into the headland: even with the smallest allowed "
                                         "turn radius, %2 (%3 x the vehicle's physical minimum %4), %5. "
                                         "A deeper headland (w_b), a smaller steering-limited radius or "
                                         "another row order is needed.")
                                         .arg(turnName(), metres(rMin))
                                         .arg(params.radiusSafetyFactor, 0, 'f', 2)
                                         .arg(metres(vehicle.physicalMinRadius()), why)),
                            {}, -1,
                            QCoreApplication::translate("sp::Planner", "row %1 -> row %2").arg(k + 1).arg(k + 2));
            }
            double lo = rMin, hi = rMax;
            Candidate good = std::move(low);
            for (int it = 0; it < 40 && hi - lo > 1e-4; ++it) {
                const double mid = 0.5 * (lo + hi);
                Candidate c = candidate(mid);
                if (c.turn && c.fit.fits(params)) {
                    lo = mid;
                    good = std::move(c);
                } else {
                    hi = mid;
                }
            }
            radius = lo;
            best = std::move(good);
            if (radius < field.rm) {
                QString reason;
                if (!atRm.turn)
                    reason = atRm.turn.error().message;
                else if (atRm.fit.boundaryMin < 0.0)
                    reason = QCoreApplication::translate(
                                 "sp::Planner",
                                 "with r_m its footprint would reach %1 beyond the row end and leave the "
                                 "field by %2 (w_b = %3)")
                                 .arg(metres(atRm.fit.depth), metres(-atRm.fit.boundaryMin), metres(field.wb));
                else if (atRm.fit.boundaryMin < params.headlandMarginM)
                    reason = QCoreApplication::translate(
                                 "sp::Planner",
                                 "with r_m its footprint would reach %1 beyond the row end and come within "
                                 "%2 of the field boundary, less than the %3 margin (w_b = %4)")
                                 .arg(metres(atRm.fit.depth), metres(atRm.fit.boundaryMin),
                                      cmText(params.headlandMarginM), metres(field.wb));
                else
                    reason = QCoreApplication::translate(
                                 "sp::Planner", "with r_m its footprint would cross the bed of row %1 while it bends")
                                 .arg(atRm.fit.bedHit + 1);
                path.warnings << sentence(
                    QCoreApplication::translate("sp::Planner",
                                                "%1 bends with a radius of %2, less than r_m = %3, because "
                                                "%4; %2 is the largest radius that fits.")
                        .arg(turnName(), metres(radius), metres(field.rm), reason));
            }
        }
        TurnSummary summary;
        summary.fromRow = static_cast<int>(k);
        summary.toRow = static_cast<int>(k) + 1;
        summary.radiusM = radius;
        summary.type = best.turn->omega ? TurnType::Omega : TurnType::U;
        summary.lengthM = best.turn->curve.length();
        summary.turnsLeft = best.turn->turnsLeft;
        summary.depthM = best.fit.depth;
        summary.boundaryClearanceM = best.fit.boundaryMin;
        path.turns.push_back(summary);
        turns.push_back(std::move(*best.turn));
    }

    // Speed laws: rows and turns alternate; the speed where they meet is the row speed (by
    // speeds) or the slowest piece's mean speed (fixed segment time), so that no piece has to
    // speed up beyond its mean to keep its time.
    const std::size_t pieceCount = 2 * rows.size() - 1;
    std::vector<double> lengths(pieceCount), durations(pieceCount, 0.0);
    for (std::size_t i = 0; i < pieceCount; ++i)
        lengths[i] = i % 2 == 0 ? rows[i / 2].length() : turns[i / 2].curve.length();
    double vJoin = 0.0;
    if (timing.segmentTimeS) {
        vJoin = kInf;
        for (std::size_t i = 0; i < pieceCount; ++i) {
            durations[i] = (i % 2 == 0 ? 2.0 : 4.0) * *timing.segmentTimeS;
            vJoin = std::min(vJoin, lengths[i] / durations[i]);
        }
    } else {
        vJoin = timing.rowSpeedMps;
    }

    std::vector<Piece> pieces(pieceCount);
    for (std::size_t i = 0; i < pieceCount; ++i) {
        Piece& pc = pieces[i];
        pc.isRow = i % 2 == 0;
        pc.row = static_cast<int>(i / 2);
        const double vIn = i == 0 ? 0.0 : vJoin;
        const double vOut = i + 1 == pieceCount ? 0.0 : vJoin;
        if (timing.segmentTimeS)
            pc.law = lawByTime(lengths[i], vIn, vOut, durations[i]);
        else
            pc.law = lawBySpeed(lengths[i], vIn, pc.isRow ? timing.rowSpeedMps : timing.turnSpeedMps, vOut,
                                params.speedChangeAccelMps2);
        if (pc.isRow) {
            const Row& r = rows[static_cast<std::size_t>(pc.row)];
            const Eigen::Vector2d u = (r.end - r.start) / r.length();
            pc.times = rowKnotTimes(pc.law, lengths[i]);
            for (double t : pc.times)
                pc.knots.push_back(r.start + pc.law.distance(t) * u);
            pc.knots.back() = r.end;
            pc.vStart = vIn * u;
            pc.vEnd = vOut * u;
        } else {
            const HeadlandTurn& turn = turns[static_cast<std::size_t>(pc.row)];
            // Knots at every piece boundary of the curve (where the curvature's slope jumps) and
            // where the speed changes begin and end (where the jerk jumps): a cubic spline's
            // third derivative may jump at its knots, so there the fit stays close. In between,
            // knots at most turnKnotSpacingM apart.
            std::vector<double> arcs;
            const std::vector<double>& starts = turn.curve.pieceStarts();
            for (std::size_t q = 0; q + 1 < starts.size(); ++q) {
                const double len = starts[q + 1] - starts[q];
                const int n = std::max(1, static_cast<int>(std::ceil(len / params.turnKnotSpacingM)));
                for (int k = 0; k < n; ++k)
                    arcs.push_back(starts[q] + len * k / n);
            }
            for (double tb : {pc.law.tUp, pc.law.duration - pc.law.tDown})
                if (tb > 0.0 && tb < pc.law.duration)
                    arcs.push_back(pc.law.distance(tb));
            std::sort(arcs.begin(), arcs.end());
            std::vector<double> kept;
            for (double a : arcs)
                if (a > 1e-6 && a < lengths[i] - 1e-6 && (kept.empty() || a - kept.back() > 1e-3))
                    kept.push_back(a);
            pc.times.push_back(0.0);
            pc.knots.push_back(turn.curve.pose(0.0).position);
            for (double a : kept) {
                pc.times.push_back(pc.law.timeAt(a));
                pc.knots.push_back(turn.curve.pose(a).position);
            }
            pc.times.push_back(pc.law.duration);
            pc.knots.push_back(turn.curve.end().position);
            pc.knots.front() = rows[static_cast<std::size_t>(pc.row)].end;
            pc.knots.back() = rows[static_cast<std::size_t>(pc.row) + 1].start;
            pc.vStart = vIn * dir(turn.curve.pose(0.0).heading);
            pc.vEnd = vOut * dir(turn.curve.end().heading);
        }
    }

    std::vector<SplineSegment> segments;
    for (std::size_t i = 0; i < pieceCount; ++i) {
        Piece& pc = pieces[i];
        std::vector<double> dt;
        for (std::size_t k = 1; k < pc.times.size(); ++k)
            dt.push_back(pc.times[k] - pc.times[k - 1]);
        auto spline = CubicSpline::fitClamped(pc.knots, dt, pc.vStart, pc.vEnd);
        if (!spline)
            return std::unexpected(spline.error());
        const SegmentRole role = pc.isRow ? SegmentRole::Row : SegmentRole::Turn;
        for (const SplineSegment& g : spline->segments()) {
            segments.push_back(g);
            path.roles.push_back(role);
            path.segmentRow.push_back(pc.row);
            path.segmentTimes.push_back(g.T);
        }
        if (pc.isRow) {
            // The row's knots and end velocities lie on its line, so the fitted cubics do too, up
            // to rounding: the lateral offset n . (p(tau) - start) is bounded by its coefficients.
            const Row& r = rows[static_cast<std::size_t>(pc.row)];
            const Eigen::Vector2d u = (r.end - r.start) / r.length();
            const Eigen::Vector2d nrm(-u.y(), u.x());
            for (const SplineSegment& g : spline->segments()) {
                const double T = g.T;
                const double bound = std::abs(nrm.x() * g.x[0] + nrm.y() * g.y[0] - nrm.dot(r.start)) +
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
        for (std::size_t k = i == 0 ? 0 : 1; k < pc.knots.size(); ++k) {
            const bool first = k == 0, last = k + 1 == pc.knots.size();
            const Row& r = rows[static_cast<std::size_t>(pc.row)];
            PathPoint p;
            p.position = pc.knots[k];
            p.row = pc.row;
            if (pc.isRow && (first || last)) {
                p.origin = PointOrigin::Anchor;
                p.name = first ? r.startName : r.endName;
            } else if (pc.isRow) {
                p.origin = PointOrigin::RowMidpoint;
            } else if (last) {
                const Row& nextRow = rows[static_cast<std::size_t>(pc.row) + 1];
                p.origin = PointOrigin::Anchor;
                p.row = pc.row + 1;
                p.name = nextRow.startName;
            } else {
                p.origin = PointOrigin::UTurn;
            }
            p.label = QStringLiteral("p%1").arg(path.points.size() + 1);
            path.points.push_back(std::move(p));
        }
    }
    auto spline = CubicSpline::fromSegments(std::move(segments));
    if (!spline)
        return std::unexpected(spline.error());
    path.spline = std::move(*spline);
    return path;
}

}  // namespace sp
