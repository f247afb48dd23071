#include "sim/closest_point.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace sp {

namespace {

// First path-time step of the bracketing walk, s; it doubles at every step. One controller
// period of path time is a typical move between consecutive queries.
constexpr double kFirstStepS = 0.01;
constexpr double kTimeToleranceS = 1e-10;
// How far inside a resting end the walk reads the slope, s: there it is of order a * 1e-6 s, far
// above rounding, and the distance differs from the end's by a * 1e-12 s^2, far below it.
constexpr double kEndOffsetS = 1e-6;
constexpr int kMaxIterations = 100;

struct Eval {
    Eigen::Vector2d p, v, a;
};

// Evaluates the spline, remembering the segment of the last call: successive evaluations of one
// search lie close together, mostly in one segment, and the check is cheaper than segmentAt()'s
// binary search. Picks the same segment as segmentAt() (the last one whose start is <= t).
class Evaluator {
public:
    /// `segment`: where the previous search ended, kept by the caller across searches, so that a
    /// search next to the last one needs no binary search at all.
    Evaluator(const CubicSpline& s, std::size_t& segment) : s_(s), seg_(segment) {}

    Eval operator()(double t)
    {
        const std::vector<double>& knots = s_.knotTimes();
        const std::size_t n = s_.segmentCount();
        if (!((seg_ == 0 || knots[seg_] <= t) && (seg_ + 1 == n || t < knots[seg_ + 1])))
            seg_ = s_.segmentAt(t);
        const SplineSegment& g = s_.segments()[seg_];
        const double tau = std::clamp(t - knots[seg_], 0.0, g.T);
        auto at = [&](const Eigen::Vector4d& c) {
            return Eigen::Vector3d(c[0] + tau * (c[1] + tau * (c[2] + tau * c[3])),
                                   c[1] + tau * (2.0 * c[2] + 3.0 * tau * c[3]), 2.0 * c[2] + 6.0 * tau * c[3]);
        };
        const Eigen::Vector3d x = at(g.x), y = at(g.y);
        return {{x[0], y[0]}, {x[1], y[1]}, {x[2], y[2]}};
    }

private:
    const CubicSpline& s_;
    std::size_t& seg_;
};

// d/dt of half the squared distance, (p - q) . p'.
double slope(const Eval& e, const Eigen::Vector2d& q) { return (e.p - q).dot(e.v); }

}  // namespace

ClosestPointSearch::ClosestPointSearch(const CubicSpline& spline) : path_(spline) {}

ClosestPointSearch::ClosestPointSearch(const PathReference& path) : path_(path) {}

ClosestPoint ClosestPointSearch::project(const Eigen::Vector2d& q) { return project(q, tPrev_); }

ClosestPoint ClosestPointSearch::project(const Eigen::Vector2d& q, double tGuess)
{
    return search(q, tGuess, path_.legAt(std::isfinite(tGuess) ? tGuess : 0.0));
}

ClosestPoint ClosestPointSearch::projectOnLeg(const Eigen::Vector2d& q, std::size_t leg)
{
    return search(q, tPrev_, leg);
}

ClosestPoint ClosestPointSearch::search(const Eigen::Vector2d& q, double tGuess, std::size_t leg)
{
    const CubicSpline& spline_ = path_.spline();
    if (spline_.segmentCount() == 0)
        return {0.0, Eigen::Vector2d::Zero(), q.norm(), 0.0, 0};
    // The search runs on [tMin, T] of one leg: its ends are treated as the path's ends.
    const auto legs = path_.legs();
    leg = std::min(leg, legs.size() - 1);
    const double tMin = legs[leg].t0;
    const double T = legs[leg].t1;
    const double t0 = std::isfinite(tGuess) ? std::clamp(tGuess, tMin, T) : tMin;

    segHint_ = std::min(segHint_, spline_.segmentCount() - 1);
    Evaluator evaluate(spline_, segHint_);
    auto distance = [&](double t) { return (evaluate(t).p - q).norm(); };
    // Which way is downhill? At a point of rest (the clamped ends) the slope is 0 whatever q is, up
    // to the rounding of the end velocity; step off it a little if that brings the path closer,
    // and decide from there.
    double tFrom = t0;
    double g0 = slope(evaluate(tFrom), q);
    if (g0 == 0.0 || t0 == tMin || t0 == T) {
        const double d0 = distance(tFrom);
        for (const double cand : {std::min(T, t0 + kFirstStepS), std::max(tMin, t0 - kFirstStepS)})
            if (cand != t0 && distance(cand) < d0) {
                tFrom = cand;
                g0 = slope(evaluate(tFrom), q);
                break;
            }
    }
    const int dir = g0 < 0.0 ? +1 : (g0 > 0.0 ? -1 : 0);

    double tStar = tFrom;
    if (dir != 0) {
        // Walk downhill with doubling steps until the slope changes sign (or the path ends).
        double from = tFrom, h = kFirstStepS, gFrom = g0;
        bool bracketed = false;
        double lo = 0.0, hi = 0.0, gLo = 0.0, gHi = 0.0;
        for (int n = 0; n < kMaxIterations; ++n) {
            double to = std::clamp(from + dir * h, tMin, T);
            const bool atEnd = to == tMin || to == T;
            if (atEnd) {
                // An end may be at rest, where the slope is 0 (or rounding) whatever q is. Read
                // the sign just inside it instead, and keep the bracket off the end so Newton
                // cannot settle on that spurious root.
                to -= dir * kEndOffsetS;
                if ((dir > 0 && to <= from) || (dir < 0 && to >= from)) {
                    tStar = dir > 0 ? T : tMin;
                    break;
                }
            }
            const double g = slope(evaluate(to), q);
            if ((dir > 0 && g > 0.0) || (dir < 0 && g < 0.0)) {
                lo = dir > 0 ? from : to;
                hi = dir > 0 ? to : from;
                gLo = dir > 0 ? gFrom : g;
                gHi = dir > 0 ? g : gFrom;
                bracketed = true;
                break;
            }
            if (g == 0.0 && !atEnd) {
                tStar = to;
                break;
            }
            if (atEnd) {
                tStar = dir > 0 ? T : tMin;
                break;
            }
            from = to;
            gFrom = g;
            h *= 2.0;
        }
        if (bracketed) {
            // Safeguarded Newton on the slope: slope(lo) < 0 <= slope(hi). It starts at the secant
            // point of the bracket, not its middle: over one bracket the slope is nearly linear in
            // t, so that point is already close and Newton needs two or three steps, not five.
            double t = lo - gLo * (hi - lo) / (gHi - gLo);
            if (!(t > lo && t < hi))
                t = 0.5 * (lo + hi);
            for (int n = 0; n < kMaxIterations && hi - lo > kTimeToleranceS; ++n) {
                const Eval e = evaluate(t);
                const double g = slope(e, q);
                if (g == 0.0)
                    break;
                (g < 0.0 ? lo : hi) = t;
                const double dg = e.v.squaredNorm() + (e.p - q).dot(e.a);
                double next = dg > 0.0 ? t - g / dg : lo - 1.0;
                if (!(next > lo && next < hi))
                    next = 0.5 * (lo + hi);
                const double moved = std::abs(next - t);
                t = next;
                if (moved < kTimeToleranceS)
                    break;
            }
            tStar = t;
        }
    }

    tPrev_ = tStar;
    // The body heading there: the spline's, turned by pi on a reverse leg. At a cusp (tStar == T
    // of a leg ending inside the path) the sample is that of the next leg's start, whose limiting
    // direction plus its own pi is the body heading continued through the cusp
    // (PathReference::at).
    const SplineSample smp = spline_.sample(tStar);
    const bool backwards = path_.legs()[path_.legAt(tStar)].reverse;
    const double heading = backwards ? wrapAngle(smp.heading + std::numbers::pi) : smp.heading;
    const Eigen::Vector2d point = smp.position;
    const Eigen::Vector2d d = q - point;
    const Eigen::Vector2d left(-std::sin(heading), std::cos(heading));
    // At a cusp (a leg end inside the path) the leg is continued along its end tangent, as
    // PathProjection does: the cross-track error is the lateral offset from that line, so a
    // robot still short of the cusp when the reference has turned back (or past it) is not
    // charged its along-track gap.
    const bool cusp = (tStar == T && T < spline_.duration()) || (tStar == tMin && tMin > 0.0);
    if (cusp)
        return {tStar, point, left.dot(d), heading, leg};
    const double dist = d.norm();
    return {tStar, point, left.dot(d) < 0.0 ? -dist : dist, heading, leg};
}

}  // namespace sp
