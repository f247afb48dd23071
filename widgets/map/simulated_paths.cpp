#include "simulated_paths.h"

#include "sim/sim_result.h"

#include <cmath>
#include <vector>

namespace sp {

namespace {

/// A polyline through the points, skipping those closer than minStepM (m) to the last one kept:
/// a run has tens of thousands of samples, far more than the map's pixels resolve, and the map
/// repaints at every playback frame.
template <typename PointOf>
QPolygonF thinnedPolyline(std::size_t n, PointOf pointOf, double minStepM)
{
    QPolygonF line;
    if (n == 0)
        return line;
    QPointF last = pointOf(0);
    line << last;
    for (std::size_t i = 1; i < n; ++i) {
        const QPointF p = pointOf(i);
        const QPointF d = p - last;
        if (d.x() * d.x() + d.y() * d.y() >= minStepM * minStepM || i + 1 == n) {
            line << p;
            last = p;
        }
    }
    return line;
}

}  // namespace

std::shared_ptr<const SimulatedPaths> SimulatedPaths::make(const SimResult& run)
{
    auto out = std::make_shared<SimulatedPaths>();
    const auto& smp = run.samples;
    out->centre = std::make_shared<const map::LodPolyline>(
        thinnedPolyline(smp.size(), [&](std::size_t i) { return QPointF(smp[i].pose.x(), smp[i].pose.y()); }, kStepM));
    // The wheels' contact points sit lf ahead of and L - lf behind the centre of gravity, w/2 to
    // either side, as simulate() annotates the lane margins.
    std::vector<double> c(smp.size()), sn(smp.size());
    for (std::size_t i = 0; i < smp.size(); ++i) {
        c[i] = std::cos(smp[i].pose.z());
        sn[i] = std::sin(smp[i].pose.z());
    }
    const VehicleParams& v = run.config.vehicle;
    const double offsets[2] = {v.lf, -v.lr};
    for (int axle = 0; axle < 2; ++axle) {
        for (int side = 0; side < 2; ++side) {
            const double lateral = side == 0 ? 0.5 * v.track : -0.5 * v.track;
            const double ahead = offsets[axle];
            out->wheels[static_cast<std::size_t>(2 * axle + side)] = std::make_shared<const map::LodPolyline>(thinnedPolyline(
                smp.size(),
                [&](std::size_t i) {
                    return QPointF(smp[i].pose.x() + c[i] * ahead - sn[i] * lateral, smp[i].pose.y() + sn[i] * ahead + c[i] * lateral);
                },
                kStepM));
        }
    }
    return out;
}

}  // namespace sp
