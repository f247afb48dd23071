#include "sim/sim_metrics.h"

#include <QJsonValue>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>
#include <numeric>

namespace sp {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double rms(std::span<const double> x)
{
    if (x.empty())
        return 0.0;
    double s = 0.0;
    for (double v : x)
        s += v * v;
    return std::sqrt(s / static_cast<double>(x.size()));
}

double maxAbs(std::span<const double> x)
{
    double m = 0.0;
    for (double v : x)
        m = std::max(m, std::abs(v));
    return m;
}

// p-th quantile (0..1) of |x|, linear between order statistics (type 7, as numpy's default).
// The two order statistics by selection, O(n): a farm's run has millions of samples.
double quantileAbs(std::span<const double> x, double p)
{
    if (x.empty())
        return 0.0;
    std::vector<double> a(x.size());
    std::transform(x.begin(), x.end(), a.begin(), [](double v) { return std::abs(v); });
    const double h = p * static_cast<double>(a.size() - 1);
    const std::size_t lo = static_cast<std::size_t>(std::floor(h));
    const std::size_t hi = std::min(lo + 1, a.size() - 1);
    const auto at = a.begin() + static_cast<std::ptrdiff_t>(lo);
    std::nth_element(a.begin(), at, a.end());
    const double low = *at;
    // The next order statistic is the smallest of what lies above the lo-th.
    const double high = hi == lo ? low : *std::min_element(at + 1, a.end());
    return low + (h - static_cast<double>(lo)) * (high - low);
}

// In-place iterative radix-2 FFT; a.size() must be a power of two.
void fft(std::vector<std::complex<double>>& a)
{
    const std::size_t n = a.size();
    for (std::size_t i = 1, j = 0; i < n; ++i) {
        std::size_t bit = n >> 1;
        for (; j & bit; bit >>= 1)
            j ^= bit;
        j ^= bit;
        if (i < j)
            std::swap(a[i], a[j]);
    }
    for (std::size_t len = 2; len <= n; len <<= 1) {
        const double ang = -2.0 * std::numbers::pi / static_cast<double>(len);
        const std::complex<double> wl(std::cos(ang), std::sin(ang));
        for (std::size_t i = 0; i < n; i += len) {
            std::complex<double> w(1.0, 0.0);
            for (std::size_t k = 0; k < len / 2; ++k) {
                const std::complex<double> u = a[i + k], v = a[i + k + len / 2] * w;
                a[i + k] = u + v;
                a[i + k + len / 2] = u - v;
                w *= wl;
            }
        }
    }
}

}  // namespace

double totalVariationPerSecond(std::span<const double> x, double dt)
{
    if (x.size() < 2 || !(dt > 0.0))
        return 0.0;
    double tv = 0.0;
    for (std::size_t i = 1; i < x.size(); ++i)
        tv += std::abs(x[i] - x[i - 1]);
    return tv / (static_cast<double>(x.size() - 1) * dt);
}

double highFrequencyShare(std::span<const double> x, double dt, double cutoffHz)
{
    if (x.size() < 2 || !(dt > 0.0))
        return 0.0;
    const double mean = std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(x.size());
    // A constant signal leaves only the rounding of its mean: no spectrum to share out.
    double scale = 0.0, spread = 0.0;
    for (double v : x) {
        scale = std::max(scale, std::abs(v));
        spread = std::max(spread, std::abs(v - mean));
    }
    if (!(spread > 1e-12 * scale))
        return 0.0;
    std::size_t n = 1;
    while (n < x.size())
        n <<= 1;
    std::vector<std::complex<double>> a(n);
    for (std::size_t i = 0; i < x.size(); ++i)
        a[i] = x[i] - mean;
    fft(a);
    // One-sided power: bins 1..n/2-1 stand for a pair of frequencies, 0 and n/2 for one each.
    double total = 0.0, high = 0.0;
    for (std::size_t k = 0; k <= n / 2; ++k) {
        const double w = (k == 0 || k == n / 2) ? 1.0 : 2.0;
        const double p = w * std::norm(a[k]);
        total += p;
        if (static_cast<double>(k) / (static_cast<double>(n) * dt) > cutoffHz)
            high += p;
    }
    return total > 0.0 ? high / total : 0.0;
}

double convergeTime(std::span<const double> t, std::span<const double> e, double band, double hold)
{
    const std::size_t n = std::min(t.size(), e.size());
    std::size_t start = 0;
    bool inside = false;
    for (std::size_t i = 0; i < n; ++i) {
        if (!(std::abs(e[i]) < band)) {
            inside = false;
            continue;
        }
        if (!inside) {
            inside = true;
            start = i;
        }
        if (t[i] - t[start] >= hold)
            return t[start];
    }
    return kNaN;
}

SimMetrics computeMetrics(const SimResult& result, const FieldModel& field,
                          const VehicleFootprint& footprint, const MetricsOptions& options)
{
    SimMetrics m;
    const std::vector<SimSample>& s = result.samples;
    const std::size_t n = s.size();
    m.simWallTimeS = result.wallTimeS;
    if (n == 0) {
        m.minLaneMarginLeftM = m.minLaneMarginRightM = m.minLaneMarginM = m.minLaneMarginTS = kNaN;
        m.headlandWorstClearanceM = m.convergeTimeS = kNaN;
        return m;
    }
    const double dt = n >= 2 ? (s.back().t - s.front().t) / static_cast<double>(n - 1) : 0.0;
    m.durationS = s.back().t - s.front().t;

    auto column = [&](auto f) {
        std::vector<double> v(n);
        for (std::size_t i = 0; i < n; ++i)
            v[i] = f(s[i]);
        return v;
    };
    const std::vector<double> t = column([](const SimSample& x) { return x.t; });
    const std::vector<double> ct = column([](const SimSample& x) { return x.crossTrack; });
    const std::vector<double> at = column([](const SimSample& x) { return x.alongTrack; });
    const std::vector<double> he = column([](const SimSample& x) { return x.headingError; });
    m.crossTrackRmsM = rms(ct);
    m.crossTrackMaxM = maxAbs(ct);
    m.crossTrackP95M = quantileAbs(ct, 0.95);
    {
        std::vector<double> row, turn;
        row.reserve(n);
        turn.reserve(n);
        for (const SimSample& x : s)
            (x.bed >= 0 ? row : turn).push_back(x.crossTrack);
        m.crossTrackRowRmsM = row.empty() ? kNaN : rms(row);
        m.crossTrackRowMaxM = row.empty() ? kNaN : maxAbs(row);
        m.crossTrackTurnRmsM = turn.empty() ? kNaN : rms(turn);
        m.crossTrackTurnMaxM = turn.empty() ? kNaN : maxAbs(turn);
    }
    m.alongTrackRmsM = rms(at);
    m.alongTrackMaxM = maxAbs(at);
    m.headingRmsRad = rms(he);
    m.headingMaxRad = maxAbs(he);

    // Lane margins on Row segments, READING-NOTES §3 (as checkPath: |w_d| - (w_f/2 + tyre/2)).
    const double clear = field.params().wf / 2.0 + footprint.tyreWidth / 2.0;
    m.minLaneMarginLeftM = m.minLaneMarginRightM = std::numeric_limits<double>::infinity();
    m.minLaneMarginTS = kNaN;
    double minMargin = std::numeric_limits<double>::infinity();
    for (const SimSample& x : s) {
        if (x.bed < 0)
            continue;
        // NaN (no wheel of that side beside the bed) compares false and leaves the minimum alone.
        const double l = std::abs(x.laneLeft) - clear, r = std::abs(x.laneRight) - clear;
        if (l < m.minLaneMarginLeftM)
            m.minLaneMarginLeftM = l;
        if (r < m.minLaneMarginRightM)
            m.minLaneMarginRightM = r;
        for (double v : {l, r})
            if (v < minMargin) {
                minMargin = v;
                m.minLaneMarginTS = x.t;
            }
    }
    if (!std::isfinite(m.minLaneMarginLeftM))
        m.minLaneMarginLeftM = kNaN;
    if (!std::isfinite(m.minLaneMarginRightM))
        m.minLaneMarginRightM = kNaN;
    m.minLaneMarginM = std::isfinite(minMargin) ? minMargin : kNaN;

    // Wheels over beds and the footprint in the headland, from the poses between samples.
    const double lf = result.config.vehicle.lf;
    const double lr = footprint.wheelbase - lf;
    const double half = footprint.track / 2.0;
    const double tyreHalf = footprint.tyreWidth / 2.0;
    const double halfL = footprint.bodyLength / 2.0;
    const double halfW = (footprint.track + footprint.tyreWidth) / 2.0;
    // Wheel contact points and body corners: (along, lateral) in the body frame.
    const std::array<Eigen::Vector2d, 4> wheels = {Eigen::Vector2d(lf, half), Eigen::Vector2d(-lr, half),
                                                   Eigen::Vector2d(lf, -half), Eigen::Vector2d(-lr, -half)};
    const std::array<Eigen::Vector2d, 4> corners = {Eigen::Vector2d(halfL, halfW), Eigen::Vector2d(halfL, -halfW),
                                                    Eigen::Vector2d(-halfL, halfW), Eigen::Vector2d(-halfL, -halfW)};
    auto world = [](const Eigen::Vector3d& pose, const Eigen::Vector2d& b) {
        const double c = std::cos(pose.z()), sn = std::sin(pose.z());
        return Eigen::Vector2d(pose.x() + c * b.x() - sn * b.y(), pose.y() + sn * b.x() + c * b.y());
    };
    std::array<double, 4> onBed{};
    m.headlandWorstClearanceM = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < n; ++i) {
        if (s[i].bed < 0) {
            double worst = std::numeric_limits<double>::infinity();
            for (const Eigen::Vector2d& c : corners)
                worst = std::min(worst, field.boundaryClearance(world(s[i].pose, c)));
            m.headlandWorstClearanceM = std::min(m.headlandWorstClearanceM, worst);
            if (worst < 0.0 && i + 1 < n)
                m.outsideHeadlandM += (s[i + 1].pose.head<2>() - s[i].pose.head<2>()).norm();
        }
        if (i + 1 == n)
            break;
        // A wheel's step counts as over a bed if its mid-point lies on one.
        const Eigen::Vector3d mid = 0.5 * (s[i].pose + s[i + 1].pose);
        for (std::size_t w = 0; w < wheels.size(); ++w) {
            if (field.bedAt(world(mid, wheels[w]), tyreHalf) < 0)
                continue;
            onBed[w] += (world(s[i + 1].pose, wheels[w]) - world(s[i].pose, wheels[w])).norm();
        }
    }
    if (!std::isfinite(m.headlandWorstClearanceM))
        m.headlandWorstClearanceM = kNaN;
    m.wheelOnBedLeftM = std::max(onBed[0], onBed[1]);
    m.wheelOnBedRightM = std::max(onBed[2], onBed[3]);
    m.wheelOnBedM = m.wheelOnBedLeftM + m.wheelOnBedRightM;

    // Chattering, of the commanded angles (docs/simulator.md).
    const std::vector<double> dfc = column([](const SimSample& x) { return x.deltaFCmd; });
    const std::vector<double> drc = column([](const SimSample& x) { return x.deltaRCmd; });
    const std::vector<double> df = column([](const SimSample& x) { return x.deltaF; });
    const std::vector<double> dr = column([](const SimSample& x) { return x.deltaR; });
    m.steerTvFrontRadPerS = totalVariationPerSecond(dfc, dt);
    m.steerTvRearRadPerS = totalVariationPerSecond(drc, dt);
    m.steerTvRadPerS = m.steerTvFrontRadPerS + m.steerTvRearRadPerS;
    m.steerTvActualRadPerS = totalVariationPerSecond(df, dt) + totalVariationPerSecond(dr, dt);
    m.steerHfShareFront = highFrequencyShare(dfc, dt, options.hfCutoffHz);
    m.steerHfShareRear = highFrequencyShare(drc, dt, options.hfCutoffHz);
    {
        // Pooled: weight each axle's share by its (mean-removed) power.
        auto power = [](const std::vector<double>& x) {
            const double mean = std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(x.size());
            double p = 0.0;
            for (double v : x)
                p += (v - mean) * (v - mean);
            return p;
        };
        const double pf = power(dfc), pr = power(drc);
        m.steerHfShare = pf + pr > 0.0 ? (m.steerHfShareFront * pf + m.steerHfShareRear * pr) / (pf + pr) : 0.0;
    }

    // Control effort.
    if (n >= 2 && dt > 0.0) {
        double sum = 0.0;
        for (std::size_t i = 1; i < n; ++i) {
            const double rf = (df[i] - df[i - 1]) / dt, rr = (dr[i] - dr[i - 1]) / dt;
            sum += rf * rf + rr * rr;
        }
        m.steerRateRmsRadPerS = std::sqrt(sum / (2.0 * static_cast<double>(n - 1)));
    }
    m.axRmsMps2 = rms(column([](const SimSample& x) { return x.axCmd; }));
    m.saturatedShare = static_cast<double>(std::count_if(s.begin(), s.end(), [](const SimSample& x) {
                           return x.saturated;
                       })) /
                       static_cast<double>(n);

    m.convergeTimeS = convergeTime(t, ct, options.convergeBandM, options.convergeHoldS);
    const double until = std::isfinite(m.convergeTimeS) ? m.convergeTimeS : t.back();
    for (std::size_t i = 1; i < n && t[i] <= until; ++i)
        m.reachingIntegralMS += 0.5 * (std::abs(ct[i]) + std::abs(ct[i - 1])) * (t[i] - t[i - 1]);
    return m;
}

std::vector<std::pair<QString, double>> toKeyValues(const SimMetrics& m)
{
    return {
        {QStringLiteral("cross_track_rms_m"), m.crossTrackRmsM},
        {QStringLiteral("cross_track_max_m"), m.crossTrackMaxM},
        {QStringLiteral("cross_track_p95_m"), m.crossTrackP95M},
        {QStringLiteral("cross_track_row_rms_m"), m.crossTrackRowRmsM},
        {QStringLiteral("cross_track_row_max_m"), m.crossTrackRowMaxM},
        {QStringLiteral("cross_track_turn_rms_m"), m.crossTrackTurnRmsM},
        {QStringLiteral("cross_track_turn_max_m"), m.crossTrackTurnMaxM},
        {QStringLiteral("along_track_rms_m"), m.alongTrackRmsM},
        {QStringLiteral("along_track_max_m"), m.alongTrackMaxM},
        {QStringLiteral("heading_rms_rad"), m.headingRmsRad},
        {QStringLiteral("heading_max_rad"), m.headingMaxRad},
        {QStringLiteral("min_lane_margin_m"), m.minLaneMarginM},
        {QStringLiteral("min_lane_margin_left_m"), m.minLaneMarginLeftM},
        {QStringLiteral("min_lane_margin_right_m"), m.minLaneMarginRightM},
        {QStringLiteral("min_lane_margin_t_s"), m.minLaneMarginTS},
        {QStringLiteral("wheel_on_bed_m"), m.wheelOnBedM},
        {QStringLiteral("wheel_on_bed_left_m"), m.wheelOnBedLeftM},
        {QStringLiteral("wheel_on_bed_right_m"), m.wheelOnBedRightM},
        {QStringLiteral("outside_headland_m"), m.outsideHeadlandM},
        {QStringLiteral("headland_worst_clearance_m"), m.headlandWorstClearanceM},
        {QStringLiteral("steer_tv_rad_per_s"), m.steerTvRadPerS},
        {QStringLiteral("steer_tv_front_rad_per_s"), m.steerTvFrontRadPerS},
        {QStringLiteral("steer_tv_rear_rad_per_s"), m.steerTvRearRadPerS},
        {QStringLiteral("steer_tv_actual_rad_per_s"), m.steerTvActualRadPerS},
        {QStringLiteral("steer_hf_share"), m.steerHfShare},
        {QStringLiteral("steer_hf_share_front"), m.steerHfShareFront},
        {QStringLiteral("steer_hf_share_rear"), m.steerHfShareRear},
        {QStringLiteral("control_effort_steer_rate_rms_rad_per_s"), m.steerRateRmsRadPerS},
        {QStringLiteral("control_effort_ax_rms_mps2"), m.axRmsMps2},
        {QStringLiteral("saturated_share"), m.saturatedShare},
        {QStringLiteral("converge_time_s"), m.convergeTimeS},
        {QStringLiteral("reaching_integral_m_s"), m.reachingIntegralMS},
        {QStringLiteral("duration_s"), m.durationS},
        {QStringLiteral("sim_wall_time_s"), m.simWallTimeS},
    };
}

QJsonObject toJson(const SimMetrics& m)
{
    QJsonObject o;
    for (const auto& [key, value] : toKeyValues(m))
        o.insert(key, std::isfinite(value) ? QJsonValue(value) : QJsonValue(QJsonValue::Null));
    return o;
}

}  // namespace sp
