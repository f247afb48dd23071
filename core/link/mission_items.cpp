#include "link/mission_items.h"

#include "geo/crs.h"

#include <algorithm>
#include <cmath>

#include <QCoreApplication>

namespace sp::mavlink {

namespace {

// Check points are this fraction of the tolerance apart, and the check is against the tolerance
// less half that spacing, so a point between two checks cannot exceed the tolerance.
constexpr double kStepFraction = 0.1;
constexpr double kInternalFraction = 1.0 - kStepFraction / 2.0;

double distanceToSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b)
{
    const Eigen::Vector2d ab = b - a;
    const double len2 = ab.squaredNorm();
    if (len2 <= 0.0)
        return (p - a).norm();
    const double s = std::clamp((p - a).dot(ab) / len2, 0.0, 1.0);
    return (p - (a + s * ab)).norm();
}

double deviation(const CubicSpline& spline, double t0, double t1, double stepM, double stopAboveM, double vmax)
{
    if (t1 <= t0)
        return 0.0;
    const Eigen::Vector2d a = spline.position(t0);
    const Eigen::Vector2d b = spline.position(t1);
    const double span = t1 - t0;
    const auto n = static_cast<long>(std::ceil(span * vmax / stepM));
    double worst = 0.0;
    for (long i = 1; i < n; ++i) {
        const double t = t0 + span * static_cast<double>(i) / static_cast<double>(n);
        worst = std::max(worst, distanceToSegment(spline.position(t), a, b));
        if (worst > stopAboveM)
            return worst;
    }
    return worst;
}

struct Sampler {
    const CubicSpline& spline;
    double stepM;
    double limitM;
    double vmax;

    bool admissible(double t0, double t1) const { return deviation(spline, t0, t1, stepM, limitM, vmax) <= limitM; }
};

double arcLength(const CubicSpline& spline, double t0, double t1)
{
    constexpr int kSteps = 64;
    double len = 0.0;
    Eigen::Vector2d prev = spline.position(t0);
    for (int i = 1; i <= kSteps; ++i) {
        const Eigen::Vector2d p = spline.position(t0 + (t1 - t0) * i / kSteps);
        len += (p - prev).norm();
        prev = p;
    }
    return len;
}

MissionItemInt item(MavCmd command, MavFrame frame)
{
    MissionItemInt it;
    it.command = command;
    it.frame = frame;
    it.autocontinue = 1;
    it.current = 0;
    it.missionType = MavMissionType::Mission;
    return it;
}

Expected<std::pair<std::int32_t, std::int32_t>> latLonE7(const CrsTransformer& crs, const LocalFrame& frame,
                                                         const Eigen::Vector2d& local)
{
    auto g = crs.inverse(frame.toProjected(local));
    if (!g)
        return std::unexpected(g.error());
    return std::pair{static_cast<std::int32_t>(std::lround(g->latDeg * 1e7)),
                     static_cast<std::int32_t>(std::lround(g->lonDeg * 1e7))};
}

// Item count for a sampling without building the items (the limit search runs this many times).
struct Layout {
    PathSampling sampling;
    std::vector<float> legSpeed;    // per leg, the commanded speed, or negative for "no change"
    int count = 0;
};

// Whether the leg starting at each sample is driven backwards, and the DO_SET_REVERSE items that
// follow: after sample i when its leg's direction differs from the one in force (forward at the
// start), and after the last one if the path ends backwards.
struct Directions {
    std::vector<bool> reverse;  // per sample
    std::vector<int> setAfter;  // per sample: -1 none, 0 forward, 1 reverse
    int count = 0;
};

Directions directions(const CubicSpline& spline, const std::vector<double>& t, const std::vector<bool>& reverse)
{
    Directions d;
    d.reverse.assign(t.size(), false);
    d.setAfter.assign(t.size(), -1);
    if (reverse.empty())
        return d;
    const std::size_t n = spline.segmentCount();
    bool current = false;
    for (std::size_t i = 0; i < t.size(); ++i) {
        const std::size_t seg = spline.segmentAt(t[i]);
        // The leg that starts here; the last sample has none, so it keeps the previous one's.
        const bool r = i + 1 < t.size() ? (seg < n && seg < reverse.size() && reverse[seg]) : current;
        d.reverse[i] = r;
        if (r != current) {
            d.setAfter[i] = r ? 1 : 0;
            current = r;
            ++d.count;
        }
    }
    if (current && !t.empty()) {
        d.setAfter.back() = 0;
        ++d.count;
    }
    return d;
}

Layout layout(const CubicSpline& spline, double toleranceM, const MissionItemsOptions& o,
              const std::vector<bool>& reverse)
{
    Layout l;
    l.sampling = samplePath(spline, toleranceM, directionChangeTimes(spline, reverse));
    const auto& t = l.sampling.times;
    l.count = 1 + static_cast<int>(t.size()) + directions(spline, t, reverse).count;
    double last = -1.0;
    for (std::size_t i = 0; i + 1 < t.size(); ++i) {
        const double v = std::max(o.minSpeedMps, arcLength(spline, t[i], t[i + 1]) / (t[i + 1] - t[i]));
        if (last < 0.0 || std::abs(v - last) > o.speedStepMps) {
            l.legSpeed.push_back(static_cast<float>(v));
            last = v;
            ++l.count;
        } else {
            l.legSpeed.push_back(-1.0F);
        }
    }
    return l;
}

}  // namespace

double speedBound(const CubicSpline& spline)
{
    double vmax = 0.0;
    for (const SplineSegment& s : spline.segments()) {
        const auto axis = [&](const Eigen::Vector4d& c) {
            return std::abs(c[1]) + 2.0 * std::abs(c[2]) * s.T + 3.0 * std::abs(c[3]) * s.T * s.T;
        };
        vmax = std::max(vmax, std::hypot(axis(s.x), axis(s.y)));
    }
    return vmax;
}

double chordDeviation(const CubicSpline& spline, double t0, double t1, double stepM, double stopAboveM)
{
    return deviation(spline, t0, t1, stepM, stopAboveM, std::max(speedBound(spline), 1e-9));
}

std::vector<double> directionChangeTimes(const CubicSpline& spline, const std::vector<bool>& reverse)
{
    std::vector<double> out;
    const std::size_t n = std::min(spline.segmentCount(), reverse.size());
    for (std::size_t i = 1; i < n; ++i)
        if (reverse[i] != reverse[i - 1])
            out.push_back(spline.knotTimes()[i]);
    return out;
}

PathSampling samplePath(const CubicSpline& spline, double toleranceM, const std::vector<double>& breaks)
{
    PathSampling out;
    out.toleranceM = toleranceM;
    const double duration = spline.duration();
    if (spline.segmentCount() == 0 || !(duration > 0.0))
        return out;
    const double stepM = toleranceM * kStepFraction;
    const double limitM = toleranceM * kInternalFraction;
    const double vmax = std::max(speedBound(spline), 1e-9);
    // Bisection stops when the bracket spans less than 1 mm of arc (or the check spacing if finer).
    const double timeEps = std::min(1e-3, stepM) / vmax;
    const Sampler s{spline, stepM, limitM, vmax};

    std::vector<double> ends;
    for (const double b : breaks)
        if (b > 0.0 && b < duration && (ends.empty() || b > ends.back()))
            ends.push_back(b);
    ends.push_back(duration);

    double t = 0.0;
    out.times.push_back(0.0);
    // Each piece up to the next break on its own: the break itself is always a sample.
    for (const double T : ends) {
        while (t < T) {
            double next = T;
            if (!s.admissible(t, T)) {
                // Exponential search for a bracket [lo admissible, hi not], then bisection.
                double step = std::min(T - t, 1.0);
                double lo = t;
                double hi = T;
                if (s.admissible(t, t + step)) {
                    lo = t + step;
                    for (step *= 2.0; t + step < T; step *= 2.0) {
                        if (!s.admissible(t, t + step)) {
                            hi = t + step;
                            break;
                        }
                        lo = t + step;
                    }
                } else {
                    hi = t + step;
                    while (hi - t > timeEps) {
                        step /= 2.0;
                        if (s.admissible(t, t + step)) {
                            lo = t + step;
                            break;
                        }
                        hi = t + step;
                    }
                }
                while (hi - lo > timeEps) {
                    const double mid = 0.5 * (lo + hi);
                    (s.admissible(t, mid) ? lo : hi) = mid;
                }
                // A step is never shorter than timeEps, so the loop ends even on a pathological spline.
                next = std::max(lo, std::min(T, t + timeEps));
            }
            out.maxDeviationM = std::max(out.maxDeviationM, deviation(spline, t, next, stepM, 1e300, vmax));
            out.times.push_back(next);
            t = next;
        }
    }
    return out;
}

Expected<MissionItems> itemsFromSpline(const CubicSpline& spline, const LocalFrame& frame, int epsg,
                                       const MissionItemsOptions& o, const std::vector<bool>& reverse)
{
    if (!(o.chordToleranceM > 0.0) || !std::isfinite(o.chordToleranceM))
        return fail(Error::Kind::Invalid,
                    QCoreApplication::translate("sp::RobotLink",
                                                "The chord tolerance must be a positive number of metres, not %1.")
                        .arg(o.chordToleranceM));
    if (o.itemLimit < 3)
        return fail(Error::Kind::Invalid,
                    QCoreApplication::translate(
                        "sp::RobotLink", "The item limit must allow at least 3 items (home and two waypoints), not %1.")
                        .arg(o.itemLimit));
    if (!(o.speedStepMps >= 0.0) || !(o.minSpeedMps > 0.0))
        return fail(Error::Kind::Invalid,
                    QCoreApplication::translate(
                        "sp::RobotLink",
                        "The speed step (%1 m/s) must not be negative and the minimum speed (%2 m/s) must be positive.")
                        .arg(o.speedStepMps)
                        .arg(o.minSpeedMps));
    if (spline.segmentCount() == 0 || !(spline.duration() > 0.0))
        return fail(Error::Kind::Invalid,
                    QCoreApplication::translate("sp::RobotLink", "The mission has no path to send to the robot."));

    Layout l = layout(spline, o.chordToleranceM, o, reverse);
    if (l.count > o.itemLimit) {
        // Search the tolerance that fits: grow by 25 % until it does, then bisect, then round up
        // to the millimetre and report the count at that rounded tolerance.
        double bad = o.chordToleranceM;
        double good = bad;
        int goodCount = l.count;
        for (int i = 0; i < 60 && goodCount > o.itemLimit; ++i) {
            bad = good;
            good *= 1.25;
            goodCount = layout(spline, good, o, reverse).count;
        }
        for (int i = 0; i < 12 && goodCount <= o.itemLimit; ++i) {
            const double mid = 0.5 * (bad + good);
            if (good - bad < 5e-4)
                break;
            const int c = layout(spline, mid, o, reverse).count;
            if (c <= o.itemLimit)
                good = mid;
            else
                bad = mid;
        }
        double suggested = std::ceil(good * 1000.0) / 1000.0;
        int suggestedCount = layout(spline, suggested, o, reverse).count;
        while (suggestedCount > o.itemLimit && suggested < 1e3) {
            suggested += 0.001;
            suggestedCount = layout(spline, suggested, o, reverse).count;
        }
        return fail(Error::Kind::Invalid,
                    QCoreApplication::translate(
                        "sp::RobotLink",
                        "The mission needs %1 items at a chord tolerance of %2 m, more than the robot's "
                        "limit of %3 items; a tolerance of %4 m would fit (%5 items).")
                        .arg(l.count)
                        .arg(o.chordToleranceM, 0, 'f', 3)
                        .arg(o.itemLimit)
                        .arg(suggested, 0, 'f', 3)
                        .arg(suggestedCount));
    }

    auto crs = CrsTransformer::forEpsg(epsg);
    if (!crs)
        return std::unexpected(crs.error());

    MissionItems out;
    out.sampling = l.sampling;
    const auto& t = l.sampling.times;
    const Directions dirs = directions(spline, t, reverse);
    auto home = latLonE7(*crs, frame, spline.position(0.0));
    if (!home)
        return std::unexpected(home.error());
    MissionItemInt h = item(MavCmd::NavWaypoint, MavFrame::GlobalRelativeAltInt);
    h.x = home->first;
    h.y = home->second;
    out.items.push_back(h);
    for (std::size_t i = 0; i < t.size(); ++i) {
        auto ll = latLonE7(*crs, frame, spline.position(t[i]));
        if (!ll)
            return std::unexpected(ll.error());
        MissionItemInt wp = item(MavCmd::NavWaypoint, MavFrame::GlobalRelativeAltInt);
        wp.x = ll->first;
        wp.y = ll->second;
        out.items.push_back(wp);
        ++out.waypoints;
        if (dirs.setAfter[i] >= 0) {
            MissionItemInt rev = item(MavCmd::DoSetReverse, MavFrame::Mission);
            rev.param1 = static_cast<float>(dirs.setAfter[i]);  // 1 = reverse, 0 = forward
            out.items.push_back(rev);
            ++out.directionChanges;
        }
        if (i < l.legSpeed.size() && l.legSpeed[i] >= 0.0F) {
            MissionItemInt sp = item(MavCmd::DoChangeSpeed, MavFrame::Mission);
            sp.param1 = static_cast<float>(SpeedType::Groundspeed);
            sp.param2 = l.legSpeed[i];
            sp.param3 = -1.0F;
            out.items.push_back(sp);
            ++out.speedChanges;
        }
    }
    for (std::size_t i = 0; i < out.items.size(); ++i)
        out.items[i].seq = static_cast<std::uint16_t>(i);
    return out;
}

Expected<MissionItems> missionToItems(const Mission& mission, const MissionItemsOptions& options)
{
    if (!mission.settings.epsg || !mission.settings.origin)
        return fail(Error::Kind::Invalid,
                    QCoreApplication::translate("sp::RobotLink", "The mission has no resolved CRS or local origin."));
    return itemsFromSpline(mission.path.spline, mission.frame(), *mission.settings.epsg, options, mission.path.reverse);
}

}  // namespace sp::mavlink
