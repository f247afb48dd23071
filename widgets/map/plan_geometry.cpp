#include "plan_geometry.h"

#include "mission/mission.h"

#include <algorithm>
#include <cmath>

namespace sp::map {

std::shared_ptr<const PlanGeometry> PlanGeometry::sample(const Mission& mission)
{
    auto g = std::make_shared<PlanGeometry>();
    const CubicSpline& spline = mission.path.spline;
    const auto& times = spline.knotTimes();
    const auto& points = mission.path.points;
    g->durationS = spline.duration();
    g->halfTrackM = mission.settings.vehicle.track / 2.0;
    g->halfBaseM = mission.settings.vehicle.wheelbase / 2.0;
    QPolygonF path, left, right;
    std::array<QPolygonF, 4> wheels;
    for (std::size_t s = 0; s + 1 < times.size(); ++s) {
        const double chord = s + 1 < points.size() ? (points[s + 1].position - points[s].position).norm() : 0.0;
        // As many samples as keep every chord's sagitta c^2 kappa / 8 within kSagittaM, from the
        // curvature at the segment's ends and middle: one for a straight row, one every few
        // centimetres in a tight turn.
        double kappa = 0.0;
        for (double u : {0.0, 0.5, 1.0})
            kappa = std::max(kappa, std::abs(spline.sample(times[s] + u * (times[s + 1] - times[s])).curvature));
        const double step = kappa > 0.0 ? std::sqrt(8.0 * kSagittaM / kappa) : chord;
        const int samples = std::clamp(static_cast<int>(std::ceil(chord / std::max(step, 1e-3))), 1, kMaxSamplesPerSegment);
        // A reverse leg (K-turn) drives with the body against the spline's velocity: its left
        // and its front are the other way round.
        const double body = mission.path.isReverse(s) ? -1.0 : 1.0;
        for (int k = (s == 0 ? 0 : 1); k <= samples; ++k) {
            const double t = times[s] + (times[s + 1] - times[s]) * k / samples;
            const SplineSample sm = spline.sample(t);
            const Eigen::Vector2d n = body * Eigen::Vector2d(-std::sin(sm.heading), std::cos(sm.heading));
            const Eigen::Vector2d ahead = body * Eigen::Vector2d(std::cos(sm.heading), std::sin(sm.heading));
            const Eigen::Vector2d& p = sm.position;
            auto q = [](const Eigen::Vector2d& v) { return QPointF(v.x(), v.y()); };
            path << q(p);
            left << q(p + n * g->halfTrackM);
            right << q(p - n * g->halfTrackM);
            wheels[0] << q(p + ahead * g->halfBaseM + n * g->halfTrackM);
            wheels[1] << q(p + ahead * g->halfBaseM - n * g->halfTrackM);
            wheels[2] << q(p - ahead * g->halfBaseM + n * g->halfTrackM);
            wheels[3] << q(p - ahead * g->halfBaseM - n * g->halfTrackM);
        }
    }
    g->path = std::make_shared<const LodPolyline>(path);
    g->left = std::make_shared<const LodPolyline>(left);
    g->right = std::make_shared<const LodPolyline>(right);
    for (std::size_t k = 0; k < 4; ++k)
        g->wheels[k] = std::make_shared<const LodPolyline>(wheels[k]);
    return g;
}

bool operator==(const PlanGeometry& a, const PlanGeometry& b)
{
    auto same = [](const std::shared_ptr<const LodPolyline>& x, const std::shared_ptr<const LodPolyline>& y) {
        return x == y || (x && y && *x == *y);
    };
    if (a.durationS != b.durationS || a.halfTrackM != b.halfTrackM || a.halfBaseM != b.halfBaseM)
        return false;
    if (!same(a.path, b.path) || !same(a.left, b.left) || !same(a.right, b.right))
        return false;
    for (std::size_t k = 0; k < 4; ++k)
        if (!same(a.wheels[k], b.wheels[k]))
            return false;
    return true;
}

}  // namespace sp::map
