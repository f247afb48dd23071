#include "plan/turn_planner.h"

#include "plan/exact_key.h"

#include "plan/plan_text.h"
#include "plan/speed_law.h"

#include <QCoreApplication>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <numbers>
#include <unordered_map>

namespace sp {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kInf = std::numeric_limits<double>::infinity();

/// The bends are drawn this much wider than the chosen radius: the spline through their knots dips
/// up to about 0.03 % below a clothoid-arc join (docs/uturn.md), and the path must keep the radius.
constexpr double kSplineRadiusAllowance = 1.001;
/// Sample spacing of the final fit test, m of path: with the footprint's corners moving at most
/// (1 + 1.31 m / r) <= 1.9 m per m of path, a 2 cm spacing misses at most 2 cm of a violation,
/// which the margins (10 cm by default) cover; the path checks then measure the fitted spline
/// exactly.
constexpr double kFineSpacingM = 0.02;
/// Sample spacing while searching a K-turn's angles and a forward turn's radius, m: coarse, then
/// confirmed at kFineSpacingM.
constexpr double kCoarseSpacingM = 0.08;
/// Grid step of the K-turn search over its first legs' angles, rad (6 degrees), and how many of
/// the grid's best points are refined.
constexpr double kGridStepRad = 6.0 * kPi / 180.0;
constexpr std::size_t kKTurnSeeds = 4;
/// Smallest heading change of a K-turn leg, rad (10 degrees): a leg that turns less is no
/// manoeuvre, only a way of using the K-turn's short clothoids in what is really a U.
constexpr double kMinLegTurnRad = 10.0 * kPi / 180.0;
/// The bisection on the forward turn's radius stops at this bracket, m.
constexpr double kRadiusToleranceM = 1e-4;
/// Key rounding: inputs equal to this (m, rad) share a cache entry.
constexpr double kKeyQuantum = 1e-7;
/// Key rounding of the beds and boundary edges near a turn, m: they only decide the fit, tested with
/// 0.10 m margins, so a design found for obstacles within a millimetre of these is kept.
constexpr double kObstacleKeyQuantum = 1e-3;

Eigen::Vector2d dir(double h) { return {std::cos(h), std::sin(h)}; }
double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }
double wrapTwoPi(double a)
{
    a = std::fmod(a, 2.0 * kPi);
    return a < 0.0 ? a + 2.0 * kPi : a;
}

/// The turn's own frame: origin at the row end, x along the row's direction of travel, y to the
/// side of the next row (mirrored for a turn to the right, so that every turn turns left here).
struct Frame {
    Eigen::Vector2d origin;
    double heading = 0.0;
    double mirror = 1.0;  // +1: the next row lies to the left; -1: to the right (y flipped)

    [[nodiscard]] Eigen::Vector2d toLocal(const Eigen::Vector2d& p) const
    {
        const Eigen::Vector2d d = p - origin;
        const double c = std::cos(heading), s = std::sin(heading);
        return {c * d.x() + s * d.y(), mirror * (-s * d.x() + c * d.y())};
    }
    [[nodiscard]] Eigen::Vector2d vectorToLocal(const Eigen::Vector2d& v) const
    {
        const double c = std::cos(heading), s = std::sin(heading);
        return {c * v.x() + s * v.y(), mirror * (-s * v.x() + c * v.y())};
    }
    [[nodiscard]] Eigen::Vector2d toWorld(const Eigen::Vector2d& q) const
    {
        const double c = std::cos(heading), s = std::sin(heading);
        const double y = mirror * q.y();
        return origin + Eigen::Vector2d(c * q.x() - s * y, s * q.x() + c * y);
    }
    [[nodiscard]] double headingToWorld(double h) const { return heading + mirror * h; }
};

/// A bed near the turn, in the turn frame: the part of it within reach (a rectangle).
struct LocalBed {
    Eigen::Vector2d centre, axis;
    double halfLength = 0.0, halfWidth = 0.0;
    int index = -1;  // field bed index
};

/// A boundary edge near the turn, in the turn frame, with the field inside on its left, and
/// whether its end vertices are convex corners of the field (for the sign of the clearance).
struct LocalEdge {
    Eigen::Vector2d a, b;
    bool convexA = true, convexB = true;
    bool cutA = false, cutB = false;  // an end where the edge was cut at the neighbourhood's box, not a vertex
};

struct Environment {
    std::vector<LocalBed> beds;
    std::vector<LocalEdge> edges;
};

/// Signed distance of p to the field boundary from the edges near it: positive inside. The nearest
/// point decides: inside an edge, the side of the edge; at a vertex, convex corners have the
/// outside in their region, reflex corners the inside (exact for a simple polygon).
double clearance(const Environment& env, const Eigen::Vector2d& p)
{
    double best = kInf;
    double sign = 1.0;
    for (const LocalEdge& e : env.edges) {
        const Eigen::Vector2d ab = e.b - e.a;
        const double len2 = ab.squaredNorm();
        const double t = len2 > 0.0 ? std::clamp((p - e.a).dot(ab) / len2, 0.0, 1.0) : 0.0;
        const double d2 = (p - (e.a + t * ab)).squaredNorm();
        if (d2 < best) {
            best = d2;
            const bool atA = t <= 0.0 && !e.cutA, atB = t >= 1.0 && !e.cutB;
            if (!atA && !atB)
                sign = cross(ab, p - e.a) >= 0.0 ? 1.0 : -1.0;
            else
                sign = (atA ? e.convexA : e.convexB) ? -1.0 : 1.0;
        }
    }
    return std::isfinite(best) ? sign * std::sqrt(best) : kInf;
}

/// The vehicle's geometry as the fit test needs it.
struct Body {
    double halfLength = 1.2;  // footprint, m
    double halfWidth = 0.53;
    double axle = 0.8;        // wheels +/- L/2 along the body
    double halfTrack = 0.53;  // and +/- w/2 across
    double tyreHalf = 0.0;
};

struct FitOptions {
    double spacingM = kFineSpacingM;
    double headlandMarginM = 0.1;
    double bedMarginM = 0.1;
    bool ignoreBoundary = false;  // "what would it need": depth only
    bool stopAtViolation = true;
    double depthBound = std::numeric_limits<double>::infinity();  // deeper than this counts as a violation
};

/// Signed distance of q to the bed rectangle widened by `clear` on every side (negative inside);
/// 1-Lipschitz in q. Inside, exactly where the fit test's "a wheel on the bed" holds.
double bedDistance(const LocalBed& bed, const Eigen::Vector2d& q, double clear)
{
    const Eigen::Vector2d d = q - bed.centre;
    const double a = std::abs(d.dot(bed.axis)) - (bed.halfLength + clear);
    const double b = std::abs(cross(bed.axis, d)) - (bed.halfWidth + clear);
    if (a < 0.0 && b < 0.0)
        return std::max(a, b);
    const double pa = std::max(a, 0.0), pb = std::max(b, 0.0);
    return std::sqrt(pa * pa + pb * pb);
}

/// Samples a turn's legs and measures its fit. The wheels are exempt from the bed test on the
/// straight run out of the row (exemptOutM of the first leg) and into the next (exemptInM of the
/// last): there the robot straddles its bed as on the row.
///
/// Every sample's depth is measured; the boundary and bed tests are left out where they cannot
/// fail. A corner moves at most 1 + kappa_max rho per metre of the leg (rho its distance from the
/// path point) and the clearances are 1-Lipschitz, so after a sample whose least corner clearance
/// exceeds the margin by m no corner can come within the margin for m / (1 + kappa_max rho) of
/// arc; likewise for the wheels and the beds. The samples left out would all have passed, so the
/// verdict, the first violation and the depth are those of testing every sample.
TurnFit assess(const std::vector<TurnLeg>& legs, double exemptOutM, double exemptInM, const Environment& env,
               const Body& body, const FitOptions& opt, bool* violated)
{
    TurnFit fit;
    fit.boundaryMin = kInf;
    fit.depth = -kInf;
    *violated = false;
    const double bedClear = opt.bedMarginM + body.tyreHalf;
    const double cornerRho = std::hypot(body.halfLength, body.halfWidth);
    const double wheelRho = std::hypot(body.axle, body.halfTrack);
    for (std::size_t li = 0; li < legs.size(); ++li) {
        const TurnLeg& leg = legs[li];
        const double len = leg.curve.length();
        double kappaMax = 0.0;
        for (const CurvePiece& piece : leg.curve.pieces())
            kappaMax = std::max({kappaMax, std::abs(piece.kappa0), std::abs(piece.kappa1)});
        const double cornerRate = 1.0 + kappaMax * cornerRho, wheelRate = 1.0 + kappaMax * wheelRho;
        double boundarySafeUntil = -kInf, bedsSafeUntil = -kInf;  // arc length up to which a test cannot fail
        const int n = std::max(2, static_cast<int>(std::ceil(len / opt.spacingM)));
        const std::vector<PieceCurve::Sample> samples = leg.curve.samplesEvenly(n);
        for (int k = 0; k <= n; ++k) {
            const PieceCurve::Sample& sample = samples[static_cast<std::size_t>(k)];
            const double s = sample.s;
            const Pose2& p = sample.pose;
            // Reverse: the body heads against the direction of travel.
            const Eigen::Vector2d u = leg.reverse ? Eigen::Vector2d(-sample.direction) : sample.direction;
            const Eigen::Vector2d nrm(-u.y(), u.x());
            const bool testBoundary = !opt.ignoreBoundary && s > boundarySafeUntil;
            double leastClearance = kInf;
            for (const double a : {body.halfLength, -body.halfLength})
                for (const double b : {body.halfWidth, -body.halfWidth}) {
                    const Eigen::Vector2d q = p.position + a * u + b * nrm;
                    fit.depth = std::max(fit.depth, q.x());
                    if (fit.depth > opt.depthBound) {
                        *violated = true;
                        return fit;
                    }
                    if (testBoundary) {
                        const double c = clearance(env, q);
                        leastClearance = std::min(leastClearance, c);
                        fit.boundaryMin = std::min(fit.boundaryMin, c);
                        if (c < opt.headlandMarginM && opt.stopAtViolation) {
                            *violated = true;
                            return fit;
                        }
                    }
                }
            if (testBoundary && leastClearance > opt.headlandMarginM)
                boundarySafeUntil = s + (leastClearance - opt.headlandMarginM) / cornerRate;
            const bool exempt = (li == 0 && s < exemptOutM) || (li + 1 == legs.size() && s > len - exemptInM);
            if (exempt || fit.bedHit >= 0 || s <= bedsSafeUntil)
                continue;
            double leastDistance = kInf;
            for (const double a : {body.axle, -body.axle})
                for (const double b : {body.halfTrack, -body.halfTrack}) {
                    const Eigen::Vector2d q = p.position + a * u + b * nrm;
                    for (const LocalBed& bed : env.beds) {
                        const double d = bedDistance(bed, q, bedClear);
                        leastDistance = std::min(leastDistance, d);
                        if (d < 0.0) {
                            fit.bedHit = bed.index;
                            if (opt.stopAtViolation) {
                                *violated = true;
                                return fit;
                            }
                        }
                    }
                }
            if (leastDistance > 0.0 && std::isfinite(leastDistance))
                bedsSafeUntil = s + leastDistance / wheelRate;
        }
    }
    if (!opt.ignoreBoundary && fit.boundaryMin < opt.headlandMarginM)
        *violated = true;
    if (fit.bedHit >= 0)
        *violated = true;
    return fit;
}

/// A candidate K-turn in the turn frame.
struct KCandidate {
    std::vector<TurnLeg> legs;
    double exemptOut = 0.0, exemptIn = 0.0;
};

/// The K-turn with the leg angles `phis` (3 or 5 legs, summing to theta), joining the origin
/// (heading 0) to `target` (heading theta), or nothing when the straights cannot close it. Every
/// leg turns the body counter-clockwise (forward legs steer left, reverse legs right), so that in
/// the direction of travel every leg bends left; the heading of travel flips by pi at each cusp.
/// Five legs have the straight across the headland halfway round the middle leg.
/// The leg angles of a K-turn from its free parameters: three legs (a, b, theta - a - b); five legs
/// (a, b, theta - a - b - c - d, c, d).
std::vector<double> legAngles(int legCount, const std::array<double, 4>& q, double theta)
{
    if (legCount == 3)
        return {q[0], q[1], theta - q[0] - q[1]};
    return {q[0], q[1], theta - q[0] - q[1] - q[2] - q[3], q[2], q[3]};
}

std::optional<KCandidate> buildKTurn(const std::vector<double>& phis, const Eigen::Vector2d& target, double theta,
                                     double radius, double clothoid, double eMin)
{
    const int legCount = static_cast<int>(phis.size());
    for (double p : phis)
        if (!(p >= kMinLegTurnRad))
            return std::nullopt;
    // Body heading at the start of each leg, and the direction of travel of each leg's straights.
    std::vector<double> bodyStart(phis.size() + 1, 0.0);
    for (std::size_t i = 0; i < phis.size(); ++i)
        bodyStart[i + 1] = bodyStart[i] + phis[i];
    const auto travel = [&](std::size_t leg, double bodyHeading) {
        return leg % 2 == 1 ? bodyHeading + kPi : bodyHeading;
    };
    // Where the straight that closes the turn across the headland sits: after leg 0 or after leg 1
    // (three legs), halfway round the middle leg (five legs).
    struct Layout {
        std::size_t leg;
        double bodyHeading;
        bool middle;
    };
    std::vector<Layout> layouts;
    if (legCount == 3) {
        layouts.push_back({0, bodyStart[1], false});
        layouts.push_back({1, bodyStart[2], false});
    } else {
        layouts.push_back({2, bodyStart[2] + phis[2] / 2.0, true});
    }
    // Displacement of the chain of bends alone.
    const auto chain = [&](const Layout& lay, double c, double eOut, double eIn) {
        std::vector<TurnLeg> legs;
        Pose2 start{Eigen::Vector2d::Zero(), 0.0};
        for (std::size_t i = 0; i < phis.size(); ++i) {
            std::vector<CurvePiece> pieces;
            if (i == 0 && eOut > 0.0)
                pieces.push_back({eOut, 0.0, 0.0});
            if (lay.middle && i == lay.leg) {
                appendBend(pieces, phis[i] / 2.0, radius, clothoid);
                if (c > 0.0)
                    pieces.push_back({c, 0.0, 0.0});
                appendBend(pieces, phis[i] / 2.0, radius, clothoid);
            } else {
                appendBend(pieces, phis[i], radius, clothoid);
                if (!lay.middle && i == lay.leg && c > 0.0)
                    pieces.push_back({c, 0.0, 0.0});
            }
            if (i + 1 == phis.size() && eIn > 0.0)
                pieces.push_back({eIn, 0.0, 0.0});
            const bool reverse = i % 2 == 1;
            start.heading = travel(i, bodyStart[i]);
            PieceCurve curve(start, std::move(pieces));
            const Pose2 end = curve.end();
            legs.push_back(TurnLeg{std::move(curve), reverse});
            start.position = end.position;
        }
        return legs;
    };
    const Eigen::Vector2d uOut = dir(0.0), uIn = dir(theta);
    std::optional<KCandidate> best;
    double bestLength = kInf;
    for (const Layout& lay : layouts) {
        const std::vector<TurnLeg> bare = chain(lay, 0.0, 0.0, 0.0);
        const Eigen::Vector2d rest = target - bare.back().curve.end().position;
        const Eigen::Vector2d uc = dir(travel(lay.leg, lay.bodyHeading));
        // rest = eOut uOut + c uc + eIn uIn, one of eOut and eIn at its minimum.
        for (int fixOut = 1; fixOut >= 0; --fixOut) {
            const Eigen::Vector2d uFree = fixOut ? uIn : uOut;
            const Eigen::Vector2d r = rest - eMin * (fixOut ? uOut : uIn);
            const double det = cross(uc, uFree);
            if (std::abs(det) < 1e-9)
                continue;
            const double c = cross(r, uFree) / det;
            const double e = cross(uc, r) / det;
            if (c < -1e-9 || e < eMin - 1e-9)
                continue;
            const double eOut = fixOut ? eMin : e, eIn = fixOut ? e : eMin;
            const double total = std::max(c, 0.0) + eOut + eIn;
            if (total < bestLength) {
                bestLength = total;
                KCandidate k;
                k.legs = chain(lay, std::max(c, 0.0), eOut, eIn);
                k.exemptOut = eOut;
                k.exemptIn = eIn;
                best = std::move(k);
            }
        }
    }
    return best;
}

/// Key of a turn: its inputs in the turn frame, rounded, as integers.
using Key = std::vector<std::int64_t>;

struct KeyHash {
    std::size_t operator()(const Key& k) const noexcept
    {
        std::uint64_t h = 1469598103934665603ull;  // FNV-1a
        for (std::int64_t v : k) {
            std::uint64_t x = static_cast<std::uint64_t>(v);
            for (int b = 0; b < 8; ++b) {
                h ^= (x >> (8 * b)) & 0xffu;
                h *= 1099511628211ull;
            }
        }
        return static_cast<std::size_t>(h);
    }
};

void pushKey(Key& k, double v, double quantum = kKeyQuantum)
{
    k.push_back(static_cast<std::int64_t>(std::llround(v / quantum)));
}

/// A design in the turn frame, as cached.
}  // namespace

struct LocalDesign {
    bool ok = false;
    TurnDesign design;      // legs in the turn frame
    TurnFailure failure;    // when !ok (rows filled in per request)
    double durationS = 0.0; // estimatedDurationS of the design
};

struct TurnCacheData {
    std::unordered_map<Key, LocalDesign, KeyHash> map;
    // The forward turn's geometry at the largest and smallest radius, by the exact row ends in the
    // turn frame and the shape: it does not depend on the beds and boundary, so a turn designed
    // again because its neighbourhood changed reuses it (only the fit is tested again).
    std::unordered_map<ExactKey, Expected<HeadlandTurn>, ExactKeyHash> shapes;
    std::size_t hits = 0, misses = 0;
};

TurnCache::TurnCache() : d_(std::make_unique<TurnCacheData>()) {}
TurnCache::~TurnCache() = default;
std::size_t TurnCache::size() const { return d_->map.size(); }
std::size_t TurnCache::misses() const { return d_->misses; }
std::size_t TurnCache::hits() const { return d_->hits; }
void TurnCache::clear()
{
    d_->map.clear();
    d_->shapes.clear();
}

double TurnDesign::lengthM() const
{
    double len = 0.0;
    for (const TurnLeg& l : legs)
        len += l.curve.length();
    return len;
}

QString TurnFailure::describe() const
{
    if (!geometryError.isEmpty())
        return geometryError;
    QStringList parts;
    for (const TurnShortfall& s : shortfalls) {
        QString what;
        switch (s.type) {
        case TurnType::U:
            what = QCoreApplication::translate("sp::Planner", "a U-turn");
            break;
        case TurnType::Omega:
            what = QCoreApplication::translate("sp::Planner", "an omega turn");
            break;
        case TurnType::KTurn:
            what = s.legs <= 3 ? QCoreApplication::translate("sp::Planner", "a three-point turn")
                               : QCoreApplication::translate("sp::Planner", "a five-point turn");
            break;
        }
        if (!s.reason.isEmpty())
            parts << QCoreApplication::translate("sp::Planner", "%1 %2").arg(what, s.reason);
        else if (std::isfinite(s.headlandNeededM))
            parts << QCoreApplication::translate("sp::Planner", "%1 needs a headland of %2")
                         .arg(what, plan_text::metres(s.headlandNeededM));
    }
    return parts.join(QStringLiteral("; "));
}

TurnPlanner::TurnPlanner(const FieldModel& field, const VehicleFootprint& vehicle, const StraightRowsParams& params,
                         const Timing& timing, TurnCache* cache)
    : field_(field), vehicle_(vehicle), params_(params), timing_(timing),
      owned_(cache ? nullptr : std::make_unique<TurnCache>()), cache_(cache ? cache : owned_.get())
{
    rMin_ = params.radiusSafetyFactor * vehicle.physicalMinRadius();
    rMax_ = std::max(field.params().rm, rMin_);
}

double TurnPlanner::estimatedDurationS(const TurnDesign& design) const
{
    const double vRow = timing_.rowSpeedMps;
    const double vTurn = timing_.turnSpeedMps;
    double t = 0.0;
    for (std::size_t i = 0; i < design.legs.size(); ++i) {
        const double vIn = i == 0 ? vRow : 0.0;
        const double vOut = i + 1 == design.legs.size() ? vRow : 0.0;
        t += lawBySpeed(design.legs[i].curve.length(), vIn, vTurn, vOut, params_.speedChangeAccelMps2).duration;
    }
    return t;
}

std::expected<TurnDesign, TurnFailure> TurnPlanner::design(const Pose2& from, const Pose2& to, int fromRow, int toRow)
{
    const Eigen::Vector2d u0 = dir(from.heading);
    const double side = cross(u0, to.position - from.position);
    const Frame frame{from.position, from.heading, side >= 0.0 ? 1.0 : -1.0};
    const LocalDesign& local = lookUp(from, to);
    if (!local.ok) {
        TurnFailure f = local.failure;
        f.fromRow = fromRow;
        f.toRow = toRow;
        return std::unexpected(std::move(f));
    }
    TurnDesign d = local.design;
    d.turnsLeft = frame.mirror > 0.0;
    for (TurnLeg& leg : d.legs)
        leg.curve = leg.curve.placed(frame.origin, frame.heading, frame.mirror);
    return d;
}

Eigen::AlignedBox2d TurnPlanner::neighbourhood(const Pose2& from, const Pose2& to) const
{
    // A turn reaches at most two radii and the footprint's half-diagonal beyond its two row ends
    // (an omega's bulb; docs/uturn.md), plus the margins; the box adds a metre to that.
    const double reach = 2.0 * rMax_ + std::hypot(vehicle_.bodyLength / 2.0, (vehicle_.track + vehicle_.tyreWidth) / 2.0) +
                         std::max(params_.headlandMarginM, params_.bedMarginM + vehicle_.tyreWidth / 2.0) + 1.0;
    Eigen::AlignedBox2d box(from.position.cwiseMin(to.position), from.position.cwiseMax(to.position));
    box.min() -= Eigen::Vector2d::Constant(reach);
    box.max() += Eigen::Vector2d::Constant(reach);
    return box;
}

std::uint64_t TurnPlanner::fingerprint() const
{
    Key key;
    for (double v : {rMin_, rMax_, params_.clothoidM, params_.kTurnClothoidM, params_.headlandMarginM, params_.bedMarginM,
                     params_.speedChangeAccelMps2, vehicle_.bodyLength, vehicle_.track, vehicle_.wheelbase, vehicle_.tyreWidth,
                     vehicle_.canReverse ? 1.0 : 0.0, timing_.rowSpeedMps, timing_.turnSpeedMps, field_.params().wb,
                     field_.params().wf})
        pushKey(key, v);
    return KeyHash{}(key);
}

std::optional<double> TurnPlanner::duration(const Pose2& from, const Pose2& to)
{
    const LocalDesign& local = lookUp(from, to);
    return local.ok ? std::optional<double>(local.durationS) : std::nullopt;
}

const LocalDesign& TurnPlanner::lookUp(const Pose2& from, const Pose2& to)
{
    TurnFailure failure;
    failure.headlandM = field_.params().wb;

    const Eigen::Vector2d u0 = dir(from.heading);
    const double side = cross(u0, to.position - from.position);
    const Frame frame{from.position, from.heading, side >= 0.0 ? 1.0 : -1.0};

    const Eigen::AlignedBox2d box = neighbourhood(from, to);

    Environment env;
    for (int b : field_.bedsNear(box, params_.bedMarginM)) {
        const Bed& bed = field_.beds()[static_cast<std::size_t>(b)];
        const double len = bed.length();
        const Eigen::Vector2d ax = (bed.end - bed.start) / len;
        // The part of the bed inside the box: the range of the box's corners along the bed.
        double lo = kInf, hi = -kInf;
        for (const Eigen::Vector2d& c : {box.corner(Eigen::AlignedBox2d::BottomLeft), box.corner(Eigen::AlignedBox2d::BottomRight),
                                         box.corner(Eigen::AlignedBox2d::TopLeft), box.corner(Eigen::AlignedBox2d::TopRight)}) {
            const double s = ax.dot(c - bed.start);
            lo = std::min(lo, s);
            hi = std::max(hi, s);
        }
        lo = std::max(lo, 0.0);
        hi = std::min(hi, len);
        if (!(hi > lo))
            continue;
        LocalBed lb;
        lb.centre = frame.toLocal(bed.start + 0.5 * (lo + hi) * ax);
        // Truncated at the box, a bed has a false end there; keep it beyond the reach.
        const bool cutLo = lo > 0.0, cutHi = hi < len;
        lb.halfLength = 0.5 * (hi - lo);
        lb.axis = frame.vectorToLocal(ax);
        lb.halfWidth = bed.width / 2.0;
        lb.index = b;
        if (cutLo || cutHi) {
            // Extend the cut ends well past the box: no footprint sample lies there.
            const double extra = 10.0;
            lb.centre += lb.axis * 0.5 * ((cutHi ? extra : 0.0) - (cutLo ? extra : 0.0));
            lb.halfLength += 0.5 * ((cutHi ? extra : 0.0) + (cutLo ? extra : 0.0));
        }
        env.beds.push_back(lb);
    }
    {
        const auto& poly = field_.boundary();
        const std::size_t n = poly.size();
        const auto convexAt = [&](std::size_t i) {
            const Eigen::Vector2d& prev = poly[(i + n - 1) % n];
            const Eigen::Vector2d& cur = poly[i];
            const Eigen::Vector2d& next = poly[(i + 1) % n];
            return cross(cur - prev, next - cur) > 0.0;  // counter-clockwise polygon
        };
        for (std::size_t i = 0; i < n; ++i) {
            const Eigen::Vector2d& a = poly[i];
            const Eigen::Vector2d& b = poly[(i + 1) % n];
            // The part of the edge inside the box (Liang-Barsky), so that the neighbourhood of a
            // turn does not depend on how far away a long edge ends.
            double t0 = 0.0, t1 = 1.0;
            const Eigen::Vector2d d = b - a;
            bool inside = true;
            for (int axis = 0; axis < 2 && inside; ++axis) {
                for (const auto& [p, q] : {std::pair{-d[axis], a[axis] - box.min()[axis]},
                                           std::pair{d[axis], box.max()[axis] - a[axis]}}) {
                    if (p == 0.0) {
                        if (q < 0.0)
                            inside = false;
                        continue;
                    }
                    const double r = q / p;
                    if (p < 0.0)
                        t0 = std::max(t0, r);
                    else
                        t1 = std::min(t1, r);
                }
                if (t0 > t1)
                    inside = false;
            }
            if (!inside)
                continue;
            LocalEdge e{frame.toLocal(a + t0 * d), frame.toLocal(a + t1 * d), convexAt(i), convexAt((i + 1) % n),
                        t0 > 0.0, t1 < 1.0};
            if (frame.mirror < 0.0) {  // mirrored: keep the inside on the left
                std::swap(e.a, e.b);
                std::swap(e.convexA, e.convexB);
                std::swap(e.cutA, e.cutB);
            }
            env.edges.push_back(e);
        }
    }

    const Eigen::Vector2d targetLocal = frame.toLocal(to.position);
    const double thetaLocal = wrapTwoPi(frame.mirror * (to.heading - from.heading));

    // The cache key: the turn's inputs in its own frame.
    Key key;
    key.reserve(16 + 6 * env.beds.size() + 6 * env.edges.size());
    for (double v : {targetLocal.x(), targetLocal.y(), thetaLocal, rMin_, rMax_, params_.clothoidM, params_.kTurnClothoidM,
                     params_.headlandMarginM, params_.bedMarginM, vehicle_.bodyLength, vehicle_.track, vehicle_.wheelbase,
                     vehicle_.tyreWidth, vehicle_.canReverse ? 1.0 : 0.0, timing_.rowSpeedMps, timing_.turnSpeedMps,
                     params_.speedChangeAccelMps2, field_.params().wb})
        pushKey(key, v);
    // The obstacles only decide whether a design fits, never where it goes, so they are keyed more
    // coarsely (kObstacleKeyQuantum): a bed turned by a moved anchor at its far end, by a fraction
    // of a millimetre here, keeps the design (the checks test the path itself afterwards).
    for (const LocalBed& b : env.beds) {
        for (double v : {b.centre.x(), b.centre.y(), b.halfLength, b.halfWidth})
            pushKey(key, v, kObstacleKeyQuantum);
        for (double v : {b.axis.x(), b.axis.y()})  // unit vector: a millimetre over the bed's length
            pushKey(key, v * std::max(b.halfLength, 1.0), kObstacleKeyQuantum);
    }
    for (const LocalEdge& e : env.edges)
        for (double v : {e.a.x(), e.a.y(), e.b.x(), e.b.y(), e.convexA ? 1.0 : 0.0, e.convexB ? 1.0 : 0.0,
                         e.cutA ? 1.0 : 0.0, e.cutB ? 1.0 : 0.0})
            pushKey(key, v, kObstacleKeyQuantum);

    if (auto it = cache_->d_->map.find(key); it != cache_->d_->map.end()) {
        ++cache_->d_->hits;
        return it->second;
    }
    ++cache_->d_->misses;

    Body body;
    body.halfLength = vehicle_.bodyLength / 2.0;
    body.halfWidth = (vehicle_.track + vehicle_.tyreWidth) / 2.0;
    body.axle = vehicle_.wheelbase / 2.0;
    body.halfTrack = vehicle_.track / 2.0;
    body.tyreHalf = vehicle_.tyreWidth / 2.0;
    FitOptions fine;
    fine.headlandMarginM = params_.headlandMarginM;
    fine.bedMarginM = params_.bedMarginM;
    FitOptions coarse = fine;
    coarse.spacingM = kCoarseSpacingM;

    // The straight out of the row before the first bend (and into the next row after the last):
    // the rear axle leaves the bed, with the bed margin, before the wheels move sideways.
    const double eMin = vehicle_.wheelbase / 2.0 + params_.bedMarginM;
    const Pose2 fromLocal{Eigen::Vector2d::Zero(), 0.0};
    const Pose2 toLocal{targetLocal, thetaLocal};

    LocalDesign result;
    const auto fitsWithin = [&](const TurnFit&, bool violated) { return !violated; };

    // 1. Forward U or omega turns: the largest radius in [rMin, rMax] that fits.
    struct Forward {
        Expected<HeadlandTurn> turn;
        TurnFit fit;
        bool ok = false;
    };
    const auto shapeAt = [&](double radius) {
        return planHeadlandTurn(fromLocal, toLocal, HeadlandTurnShape{radius * kSplineRadiusAllowance, params_.clothoidM, eMin});
    };
    // At the ends of the radius range: from the shapes kept, by the exact inputs.
    const auto shapeKept = [&](double radius) -> Expected<HeadlandTurn> {
        ExactKey k;
        for (double v : {targetLocal.x(), targetLocal.y(), thetaLocal, radius * kSplineRadiusAllowance, params_.clothoidM, eMin})
            k.add(v);
        auto& shapes = cache_->d_->shapes;
        if (auto it = shapes.find(k); it != shapes.end())
            return it->second;
        return shapes.emplace(std::move(k), shapeAt(radius)).first->second;
    };
    const auto fitOf = [&](Expected<HeadlandTurn> turn, const FitOptions& opt) {
        Forward f{std::move(turn), {}, false};
        if (f.turn) {
            bool violated = false;
            std::vector<TurnLeg> legs{TurnLeg{f.turn->curve, false}};
            f.fit = assess(legs, f.turn->straightOutM, f.turn->straightInM, env, body, opt, &violated);
            f.ok = fitsWithin(f.fit, violated);
        }
        return f;
    };
    const auto accept = [&](Forward&& f, double radius) {
        result.ok = true;
        result.design.type = f.turn->omega ? TurnType::Omega : TurnType::U;
        result.design.radiusM = radius;
        result.design.legs = {TurnLeg{std::move(f.turn->curve), false}};
        result.design.fit = f.fit;
    };
    const auto forward = [&](double radius, const FitOptions& opt) { return fitOf(shapeAt(radius), opt); };
    // A violation the coarse test finds is real; only a pass needs the fine test.
    const auto forwardChecked = [&](double radius) {
        const Expected<HeadlandTurn> shape = shapeKept(radius);
        Forward f = fitOf(shape, coarse);
        return f.ok ? fitOf(shape, fine) : f;
    };
    Forward atMax = forwardChecked(rMax_);
    if (atMax.ok) {
        accept(std::move(atMax), rMax_);
    } else {
        Forward atMin = forwardChecked(rMin_);
        if (!atMin.turn && !atMax.turn) {
            failure.geometryError = atMin.turn.error().message;
        } else if (atMin.ok) {
            // Bisection on the coarse test, then the fine test at the radius found, stepping down
            // where the fine test is stricter.
            double lo = rMin_, hi = rMax_;
            while (hi - lo > kRadiusToleranceM) {
                const double mid = 0.5 * (lo + hi);
                (forward(mid, coarse).ok ? lo : hi) = mid;
            }
            Forward good = forward(lo, fine);
            while (!good.ok && lo > rMin_) {
                lo = std::max(rMin_, lo - 4.0 * kRadiusToleranceM);
                good = lo > rMin_ ? forward(lo, fine) : std::move(atMin);
            }
            accept(std::move(good), lo);
        } else {
            // What the forward turn at the smallest radius would need.
            TurnShortfall s;
            s.type = atMin.turn && atMin.turn->omega ? TurnType::Omega : TurnType::U;
            if (!atMin.turn) {
                s.reason = atMin.turn.error().message;
                s.headlandNeededM = kInf;
            } else if (atMin.fit.bedHit >= 0) {
                FitOptions all = fine;
                all.stopAtViolation = false;
                bool v = false;
                std::vector<TurnLeg> legs{TurnLeg{atMin.turn->curve, false}};
                const TurnFit full = assess(legs, atMin.turn->straightOutM, atMin.turn->straightInM, env, body, all, &v);
                s.headlandNeededM = kInf;
                s.reason = QCoreApplication::translate("sp::Planner", "puts a wheel on the bed of row %1")
                               .arg(full.bedHit + 1);
            } else {
                FitOptions all = fine;
                all.stopAtViolation = false;
                bool v = false;
                std::vector<TurnLeg> legs{TurnLeg{atMin.turn->curve, false}};
                const TurnFit full = assess(legs, atMin.turn->straightOutM, atMin.turn->straightInM, env, body, all, &v);
                s.headlandNeededM = full.depth + params_.headlandMarginM;
            }
            failure.shortfalls.push_back(s);
        }
    }

    // 2. K-turns at the smallest radius, three legs, then five: the quickest that fits.
    if (!result.ok && failure.geometryError.isEmpty() && vehicle_.canReverse) {
        const double r = rMin_ * kSplineRadiusAllowance;
        const double lc = params_.kTurnClothoidM;
        const double theta = thetaLocal;
        // A K-turn's first bend may begin as the rear axle reaches the bed's end; the fit test
        // keeps its wheels off the bed from there.
        const double eMinK = vehicle_.wheelbase / 2.0;
        for (int legCount : {3, 5}) {
            const int dims = legCount == 3 ? 2 : 4;
            struct Best {
                double cost = kInf;
                std::array<double, 4> q{};
            };
            // The two objectives: the depth the footprint reaches with the wheels off the beds
            // (the boundary ignored), and the duration of a turn that fits (else inf).
            double depthBound = kInf;  // the shallowest found so far: deeper candidates stop early
            const auto depthOf = [&](const std::array<double, 4>& q) {
                auto k = buildKTurn(legAngles(legCount, q, theta), targetLocal, theta, r, lc, eMinK);
                if (!k)
                    return kInf;
                FitOptions o = coarse;
                o.ignoreBoundary = true;
                o.depthBound = depthBound;
                bool violated = false;
                const TurnFit fit = assess(k->legs, k->exemptOut, k->exemptIn, env, body, o, &violated);
                return violated ? kInf : fit.depth;
            };
            const auto durationOf = [&](const std::array<double, 4>& q) {
                auto k = buildKTurn(legAngles(legCount, q, theta), targetLocal, theta, r, lc, eMinK);
                if (!k)
                    return kInf;
                bool violated = false;
                assess(k->legs, k->exemptOut, k->exemptIn, env, body, coarse, &violated);
                if (violated)
                    return kInf;
                TurnDesign d;
                d.legs = std::move(k->legs);
                return estimatedDurationS(d);
            };
            std::vector<std::array<double, 4>> moves;
            for (int d = 0; d < dims; ++d) {
                std::array<double, 4> m{};
                m[static_cast<std::size_t>(d)] = 1.0;
                moves.push_back(m);
            }
            if (legCount == 5) {
                moves.push_back({1.0, 0.0, 0.0, 1.0});
                moves.push_back({0.0, 1.0, 1.0, 0.0});
            }
            const auto refine = [&](Best best, double h, const auto& objective) {
                for (; h > 2e-3; h /= 2.0) {
                    bool improved = true;
                    while (improved) {
                        improved = false;
                        // Each angle alone, and (five legs) the mirrored pairs together: the
                        // depth is the larger of the two ends', which one angle alone cannot lower.
                        for (const auto& dir : moves)
                            for (const double sgn : {1.0, -1.0}) {
                                std::array<double, 4> q = best.q;
                                for (std::size_t d = 0; d < 4; ++d)
                                    q[d] += sgn * h * dir[d];
                                const double c = objective(q);
                                if (c < best.cost - 1e-9) {
                                    best = {c, q};
                                    improved = true;
                                }
                            }
                    }
                }
                return best;
            };
            // Phase 1: the least depth, from a grid over the first legs' angles (five legs: the last
            // two mirroring the first two), refined in every angle.
            // The grid's few shallowest points, each refined: the depth has several local minima.
            const double step = kGridStepRad;
            const double top = legCount == 3 ? theta : theta / 2.0;
            std::vector<Best> seeds;
            for (double a = step; a < top; a += step)
                for (double b = step; a + b < top; b += step) {
                    const std::array<double, 4> q{a, b, b, a};
                    const double c = depthOf(q);
                    if (!std::isfinite(c))
                        continue;
                    seeds.push_back({c, q});
                    std::sort(seeds.begin(), seeds.end(), [](const Best& x, const Best& y) { return x.cost < y.cost; });
                    if (seeds.size() > kKTurnSeeds)
                        seeds.pop_back();
                    if (seeds.size() == kKTurnSeeds)
                        depthBound = seeds.back().cost;
                }
            depthBound = kInf;
            Best shallow;
            for (const Best& seed : seeds) {
                const Best b = refine(seed, step / 2.0, depthOf);
                if (b.cost < shallow.cost)
                    shallow = b;
            }
            TurnShortfall s;
            s.type = TurnType::KTurn;
            s.legs = legCount;
            if (!std::isfinite(shallow.cost)) {
                s.headlandNeededM = kInf;
                s.reason = QCoreApplication::translate("sp::Planner", "cannot keep its wheels off the beds");
                failure.shortfalls.push_back(s);
                continue;
            }
            s.headlandNeededM = shallow.cost + params_.headlandMarginM;
            // Phase 2: from the shallowest turn, if it fits, the quickest that still fits.
            Best quick{durationOf(shallow.q), shallow.q};
            if (std::isfinite(quick.cost)) {
                quick = refine(quick, step / 2.0, durationOf);
                auto k = buildKTurn(legAngles(legCount, quick.q, theta), targetLocal, theta, r, lc, eMinK);
                bool violated = false;
                const TurnFit fit = assess(k->legs, k->exemptOut, k->exemptIn, env, body, fine, &violated);
                if (!violated) {
                    result.ok = true;
                    result.design.type = TurnType::KTurn;
                    result.design.radiusM = rMin_;
                    result.design.legs = std::move(k->legs);
                    result.design.fit = fit;
                    break;
                }
            }
            failure.shortfalls.push_back(s);
        }
    } else if (!result.ok && failure.geometryError.isEmpty()) {
        TurnShortfall s;
        s.type = TurnType::KTurn;
        s.legs = 3;
        s.headlandNeededM = kInf;
        s.reason = QCoreApplication::translate("sp::Planner", "is not allowed: the vehicle may not reverse");
        failure.shortfalls.push_back(s);
    }

    if (result.ok)
        result.durationS = estimatedDurationS(result.design);
    else
        result.failure = failure;
    return cache_->d_->map.emplace(std::move(key), std::move(result)).first->second;
}

}  // namespace sp
