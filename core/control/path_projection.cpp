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
    const auto& segments = spline.segments();
    const auto& knots = spline.knotTimes();
    if (segments.empty()) {
        t_ = {0.0};
        s_ = {0.0};
        p_ = {Eigen::Vector2d::Zero()};
        return;
    }
    t_.push_back(0.0);
    p_.push_back(spline.position(0.0));
    s_.push_back(0.0);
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
    }
    for (std::size_t j = 0; j + 1 < p_.size(); ++j)
        if ((p_[j + 1] - p_[j]).squaredNorm() > kTinySegment2) {
            startTangent_ = (p_[j + 1] - p_[j]).normalized();
            break;
        }
    for (std::size_t j = p_.size() - 1; j > 0; --j)
        if ((p_[j] - p_[j - 1]).squaredNorm() > kTinySegment2) {
            endTangent_ = (p_[j] - p_[j - 1]).normalized();
            break;
        }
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
    const std::size_t last = p_.size() - 2;  // index of the last segment
    hint = std::min(hint, last);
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
    while (lo > 0 && s_[hint] - s_[lo - 1] <= kWindowBackM)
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
    while (best.index == lo && lo > 0) {
        test(--lo);
        if (best.index != lo)
            break;
    }

    const std::size_t j = best.index;
    const Eigen::Vector2d a = p_[j], d = p_[j + 1] - a;
    const double len = d.norm();
    best.tangent = len * len > kTinySegment2 ? Eigen::Vector2d(d / len)
                                             : (j == 0 ? startTangent_ : endTangent_);
    best.point = a + bestU * d;
    best.t = t_[j] + bestU * (t_[j + 1] - t_[j]);
    best.s = s_[j] + bestU * (s_[j + 1] - s_[j]);
    // Past the ends the path continues along its end tangents.
    if (j == last && bestU >= 1.0) {
        const double beyond = (q - p_.back()).dot(endTangent_);
        if (beyond > 0.0) {
            best.tangent = endTangent_;
            best.point = p_.back() + beyond * endTangent_;
            best.s = s_.back() + beyond;
        }
    } else if (j == 0 && bestU <= 0.0) {
        const double before = (q - p_.front()).dot(startTangent_);
        if (before < 0.0) {
            best.tangent = startTangent_;
            best.point = p_.front() + before * startTangent_;
            best.s = before;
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
    if (s <= 0.0)
        return p_.front() + s * startTangent_;
    if (s >= s_.back())
        return p_.back() + (s - s_.back()) * endTangent_;
    std::size_t j = std::min(hint, p_.size() - 2);
    while (j > 0 && s_[j] > s)
        --j;
    while (j + 2 < p_.size() && s_[j + 1] < s)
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
