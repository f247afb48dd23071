#include "control/path_projection.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sp {

namespace {

constexpr double kWindowBackM = 0.3;
constexpr double kWindowAheadM = 0.6;
constexpr double kTinySegment2 = 1e-18;  // m^2: segments of coincident samples (at rest) are skipped

}  // namespace

PathProjection::PathProjection(const CubicSpline& spline, double spacingM)
{
    const PathReference forward(spline);
    build(spline, forward.legs(), spacingM);
}

PathProjection::PathProjection(const PathReference& path, double spacingM)
{
    build(path.spline(), path.legs(), spacingM);
}

void PathProjection::build(const CubicSpline& spline, std::span<const PathLeg> legs, double spacingM)
{
    const auto& segments = spline.segments();
    const auto& knots = spline.knotTimes();
    if (segments.empty()) {
        t_ = {0.0};
        s_ = {0.0};
        p_ = {Eigen::Vector2d::Zero()};
        legs_ = {Leg{}};
        return;
    }
    t_.push_back(0.0);
    p_.push_back(spline.position(0.0));
    s_.push_back(0.0);
    std::vector<std::size_t> knotPoint{0};  // polyline point index of each knot
    knotPoint.reserve(segments.size() + 1);
    for (std::size_t i = 0; i < segments.size(); ++i) {
        const double t0 = knots[i], T = segments[i].T;
        // Length estimate for the sample count; the polyline's own length is what is used after.
        constexpr int kProbe = 32;
        double len = 0.0;
        Eigen::Vector2d prev = spline.position(t0);
        for (int j = 1; j <= kProbe; ++j) {
            const Eigen::Vector2d q = spline.position(t0 + T * j / kProbe);
            len += (q - prev).norm();
            prev = q;
        }
        const auto n = static_cast<std::size_t>(std::clamp(std::ceil(len / spacingM), 4.0, 1e6));
        for (std::size_t j = 1; j <= n; ++j) {
            const double t = j == n ? knots[i + 1] : t0 + T * static_cast<double>(j) / static_cast<double>(n);
            const Eigen::Vector2d q = spline.position(t);
            s_.push_back(s_.back() + (q - p_.back()).norm());
            t_.push_back(t);
            p_.push_back(q);
        }
        knotPoint.push_back(p_.size() - 1);
    }
    // Legs in polyline segments: a leg of spline segments [a, b) spans the points from knot a to
    // knot b, i.e. the polyline segments knotPoint[a] .. knotPoint[b] - 1.
    for (const PathLeg& leg : legs) {
        Leg l;
        l.first = knotPoint[leg.firstSegment];
        l.last = knotPoint[leg.endSegment] - 1;
        for (std::size_t j = l.first; j <= l.last; ++j)
            if ((p_[j + 1] - p_[j]).squaredNorm() > kTinySegment2) {
                l.startTangent = (p_[j + 1] - p_[j]).normalized();
                break;
            }
        for (std::size_t j = l.last + 1; j > l.first; --j)
            if ((p_[j] - p_[j - 1]).squaredNorm() > kTinySegment2) {
                l.endTangent = (p_[j] - p_[j - 1]).normalized();
                break;
            }
        legs_.push_back(l);
    }
    if (legs_.empty())
        legs_.push_back({0, p_.size() - 2, Eigen::Vector2d::UnitX(), Eigen::Vector2d::UnitX()});
}

std::size_t PathProjection::legOfIndex(std::size_t index) const
{
    if (legs_.size() == 1)
        return 0;
    // The last leg whose first segment is <= index.
    const auto it = std::upper_bound(legs_.begin() + 1, legs_.end(), index,
                                     [](std::size_t i, const Leg& l) { return i < l.first; });
    return static_cast<std::size_t>(it - legs_.begin()) - 1;
}

std::size_t PathProjection::indexAtTime(double t) const
{
    const auto it = std::upper_bound(t_.begin(), t_.end(), t);
    const auto i = static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, it - t_.begin() - 1));
    return std::min(i, p_.size() >= 2 ? p_.size() - 2 : 0);
}

double PathProjection::arcLengthAtTime(double t) const
{
    if (p_.size() < 2)
        return 0.0;
    if (t <= t_.front())
        return 0.0;
    if (t >= t_.back())
        return s_.back();
    const std::size_t i = indexAtTime(t);
    const double u = (t - t_[i]) / (t_[i + 1] - t_[i]);
    return s_[i] + u * (s_[i + 1] - s_[i]);
}

PathProjection::Projection PathProjection::closest(const Eigen::Vector2d& q, std::size_t hint) const
{
    Projection best;
    if (p_.size() < 2) {
        best.point = p_.front();
        return best;
    }
    hint = std::min(hint, p_.size() - 2);
    const Leg& leg = legOf(hint);
    const std::size_t first = leg.first, last = leg.last;  // the leg's polyline segments
    double bestD2 = std::numeric_limits<double>::infinity();
    double bestU = 0.0;
    const auto test = [&](std::size_t j) {
        const Eigen::Vector2d a = p_[j], d = p_[j + 1] - a;
        const double len2 = d.squaredNorm();
        const double u = len2 > kTinySegment2 ? std::clamp((q - a).dot(d) / len2, 0.0, 1.0) : 0.0;
        const double d2 = (a + u * d - q).squaredNorm();
        if (d2 < bestD2) {
            bestD2 = d2;
            bestU = u;
            best.index = j;
        }
    };
    std::size_t lo = hint, hi = hint;
    while (lo > first && s_[hint] - s_[lo - 1] <= kWindowBackM)
        --lo;
    while (hi < last && s_[hi + 1] - s_[hint] <= kWindowAheadM)
        ++hi;
    for (std::size_t j = lo; j <= hi; ++j)
        test(j);
    // Follow the distance downhill past the window's edges (after a jump of the query point).
    while (best.index == hi && hi < last) {
        test(++hi);
        if (best.index != hi)
            break;
    }
    while (best.index == lo && lo > first) {
        test(--lo);
        if (best.index != lo)
            break;
    }

    const std::size_t j = best.index;
    const Eigen::Vector2d a = p_[j], d = p_[j + 1] - a;
    const double len = d.norm();
    best.tangent = len * len > kTinySegment2 ? Eigen::Vector2d(d / len)
                                             : (j == first ? leg.startTangent : leg.endTangent);
    best.point = a + bestU * d;
    best.t = t_[j] + bestU * (t_[j + 1] - t_[j]);
    best.s = s_[j] + bestU * (s_[j + 1] - s_[j]);
    // Past the leg's ends the path continues along its end tangents.
    if (j == last && bestU >= 1.0) {
        const double beyond = (q - p_[last + 1]).dot(leg.endTangent);
        if (beyond > 0.0) {
            best.tangent = leg.endTangent;
            best.point = p_[last + 1] + beyond * leg.endTangent;
            best.s = s_[last + 1] + beyond;
        }
    } else if (j == first && bestU <= 0.0) {
        const double before = (q - p_[first]).dot(leg.startTangent);
        if (before < 0.0) {
            best.tangent = leg.startTangent;
            best.point = p_[first] + before * leg.startTangent;
            best.s = s_[first] + before;
        }
    }
    const Eigen::Vector2d off = q - best.point;
    best.lateral = best.tangent.x() * off.y() - best.tangent.y() * off.x();
    return best;
}

Eigen::Vector2d PathProjection::pointAtArcLength(double s, std::size_t hint) const
{
    if (p_.size() < 2)
        return p_.front();
    hint = std::min(hint, p_.size() - 2);
    const Leg& leg = legOf(hint);
    if (s <= s_[leg.first])
        return p_[leg.first] + (s - s_[leg.first]) * leg.startTangent;
    if (s >= s_[leg.last + 1])
        return p_[leg.last + 1] + (s - s_[leg.last + 1]) * leg.endTangent;
    std::size_t j = hint;
    while (j > leg.first && s_[j] > s)
        --j;
    while (j < leg.last && s_[j + 1] < s)
        ++j;
    const double ds = s_[j + 1] - s_[j];
    const double u = ds > 0.0 ? (s - s_[j]) / ds : 0.0;
    return p_[j] + u * (p_[j + 1] - p_[j]);
}

double alongTrackAcceleration(const Eigen::Vector2d& refVelocity, const Eigen::Vector2d& refAccel, double sRef,
                              double s, double vx, double alongTrackGain, double speedGain)
{
    const double vRef = refVelocity.norm();
    const double aRef = vRef > 1e-9 ? refVelocity.dot(refAccel) / vRef : 0.0;  // d|v|/dt
    const double vCmd = std::max(0.0, vRef + alongTrackGain * (sRef - s));  // never asks to reverse
    return aRef + speedGain * (vCmd - vx);
}

}  // namespace sp
