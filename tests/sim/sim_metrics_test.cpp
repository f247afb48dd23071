#include "sim/sim_metrics.h"
#include "sim/simulator.h"

#include "field/field_model.h"
#include "plan/path_planner.h"

#include <gtest/gtest.h>

#include <QJsonValue>

#include <cmath>
#include <numbers>
#include <set>
#include <vector>

using namespace sp;

namespace {

constexpr double kPi = std::numbers::pi;

// One straight row along +Y from (0, 0) to (0, 10), and a path along it in 20 s.
struct Straight {
    FieldModel field;
    PlannedPath path;
    VehicleFootprint footprint;
};

const Straight& straight()
{
    static const Straight s = [] {
        Row row;
        row.start = {0.0, 0.0};
        row.end = {0.0, 10.0};
        auto field = FieldModel::fromRows({row}, FieldParams{});
        EXPECT_TRUE(field.has_value());
        std::vector<PathPoint> pts(3);
        pts[0].position = {0.0, 0.0};
        pts[1].position = {0.0, 5.0};
        pts[2].position = {0.0, 10.0};
        auto path = pathFromKnots(pts, {SegmentRole::Row, SegmentRole::Row}, {0, 0}, {10.0, 10.0});
        EXPECT_TRUE(path.has_value());
        return Straight{*field, *path, VehicleFootprint{}};
    }();
    return s;
}

// The robot driving the straight path exactly in time, `lateral` m to its left (-X), heading +Y.
SimResult parallelRun(double lateral)
{
    const Straight& s = straight();
    SimResult r;
    for (int k = 0; k <= 2000; ++k) {
        SimSample x;
        x.t = k * 0.01;
        const Eigen::Vector2d p = s.path.spline.position(x.t);
        x.ref = Eigen::Vector3d(p.x(), p.y(), 0.5 * kPi);
        x.pose = Eigen::Vector3d(p.x() - lateral, p.y(), 0.5 * kPi);
        r.samples.push_back(x);
    }
    annotateSeries(r.samples, s.path, s.field, s.footprint, r.config.vehicle.lf);
    return r;
}

std::vector<double> sine(double amplitude, double hz, double dt, int n)
{
    std::vector<double> x(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i)
        x[static_cast<std::size_t>(i)] = amplitude * std::sin(2.0 * kPi * hz * i * dt);
    return x;
}

}  // namespace

TEST(SimMetrics, crossTrackOfAKnownOffset)
{
    const Straight& s = straight();
    const SimResult r = parallelRun(0.05);
    for (const SimSample& x : r.samples) {
        ASSERT_NEAR(x.crossTrack, 0.05, 1e-12) << x.t;  // left positive
        ASSERT_NEAR(x.alongTrack, 0.0, 1e-12);
        ASSERT_EQ(x.headingError, 0.0);
    }
    const SimMetrics m = computeMetrics(r, s.field, s.footprint);
    EXPECT_NEAR(m.crossTrackRmsM, 0.05, 1e-12);
    EXPECT_NEAR(m.crossTrackMaxM, 0.05, 1e-12);
    EXPECT_NEAR(m.crossTrackP95M, 0.05, 1e-12);
    EXPECT_NEAR(m.crossTrackRowRmsM, 0.05, 1e-12);
    EXPECT_TRUE(std::isnan(m.crossTrackTurnRmsM));  // no turn
    EXPECT_EQ(m.headingRmsRad, 0.0);
    EXPECT_NEAR(m.durationS, 20.0, 1e-9);
}

TEST(SimMetrics, laneMarginsOfAKnownOffset)
{
    const Straight& s = straight();
    // 5 cm left: left wheels 0.58 m from the centre line, right ones 0.48 m; w_f/2 = 0.4 m.
    const SimResult r = parallelRun(0.05);
    const SimSample& mid = r.samples[1000];
    EXPECT_EQ(mid.bed, 0);
    EXPECT_NEAR(mid.laneLeft, 0.58, 1e-12);
    EXPECT_NEAR(mid.laneRight, -0.48, 1e-12);
    SimMetrics m = computeMetrics(r, s.field, s.footprint);
    EXPECT_NEAR(m.minLaneMarginLeftM, 0.18, 1e-12);
    EXPECT_NEAR(m.minLaneMarginRightM, 0.08, 1e-12);
    EXPECT_NEAR(m.minLaneMarginM, 0.08, 1e-12);
    EXPECT_EQ(m.wheelOnBedM, 0.0);
    EXPECT_EQ(m.outsideHeadlandM, 0.0);
    EXPECT_TRUE(std::isnan(m.headlandWorstClearanceM));  // no turn segment

    // 20 cm left: the right wheels run 0.33 m from the centre line, 7 cm onto the bed, over its
    // whole 10 m length less the 0.8 m the wheel starts or ends beyond an end of the bed.
    const SimResult onBed = parallelRun(0.2);
    m = computeMetrics(onBed, s.field, s.footprint);
    EXPECT_NEAR(m.minLaneMarginRightM, -0.07, 1e-12);
    EXPECT_NEAR(m.wheelOnBedRightM, 9.2, 0.01);
    EXPECT_EQ(m.wheelOnBedLeftM, 0.0);
    EXPECT_NEAR(m.wheelOnBedM, 9.2, 0.01);

    // A tyre width widens the bed's edges by half of it.
    VehicleFootprint wide = s.footprint;
    wide.tyreWidth = 0.1;
    EXPECT_NEAR(computeMetrics(r, s.field, wide).minLaneMarginM, 0.03, 1e-12);
}

TEST(SimMetrics, totalVariationOfAKnownSignal)
{
    // A sampled sine through its peaks varies by 4 A per period: 4 A f per second.
    const std::vector<double> x = sine(0.1, 1.0, 0.01, 1001);
    EXPECT_NEAR(totalVariationPerSecond(x, 0.01), 0.4, 1e-12);
    const std::vector<double> y = sine(0.1, 5.0, 0.01, 1001);
    EXPECT_NEAR(totalVariationPerSecond(y, 0.01), 2.0, 1e-9);
    EXPECT_EQ(totalVariationPerSecond(std::vector<double>{1.0}, 0.01), 0.0);
    EXPECT_EQ(totalVariationPerSecond(x, 0.0), 0.0);
}

TEST(SimMetrics, highFrequencyShareSeparatesFiveHertzFromHalfAHertz)
{
    const double dt = 0.01;
    EXPECT_GT(highFrequencyShare(sine(0.1, 5.0, dt, 3000), dt, 2.0), 0.99);
    EXPECT_LT(highFrequencyShare(sine(0.1, 0.5, dt, 3000), dt, 2.0), 0.01);
    // Equal amplitudes: half the power each.
    std::vector<double> both = sine(0.1, 5.0, dt, 3000);
    const std::vector<double> low = sine(0.1, 0.5, dt, 3000);
    for (std::size_t i = 0; i < both.size(); ++i)
        both[i] += low[i] + 0.3;  // an offset changes nothing: the mean is removed
    EXPECT_NEAR(highFrequencyShare(both, dt, 2.0), 0.5, 0.02);
    EXPECT_EQ(highFrequencyShare(std::vector<double>(100, 0.2), dt, 2.0), 0.0);
}

TEST(SimMetrics, convergeTimeIsTheStartOfTheFirstLongEnoughStretch)
{
    std::vector<double> t, e;
    for (int i = 0; i <= 1000; ++i) {
        t.push_back(i * 0.01);
        e.push_back(i < 300 ? 0.1 : (i == 400 ? 0.05 : 0.01));
    }
    // In the band from 3.00 s, broken at 4.00 s, in again from 4.01 s for the rest.
    EXPECT_NEAR(convergeTime(t, e, 0.02, 2.0), 4.01, 1e-12);
    EXPECT_NEAR(convergeTime(t, e, 0.02, 0.5), 3.00, 1e-12);
    EXPECT_TRUE(std::isnan(convergeTime(t, e, 0.02, 6.5)));  // the run ends first
    EXPECT_TRUE(std::isnan(convergeTime(t, e, 0.005, 1.0)));
}

TEST(SimMetrics, reachingIntegralRunsToTheConvergeTime)
{
    const Straight& s = straight();
    SimResult r = parallelRun(0.0);
    for (SimSample& x : r.samples)  // 10 cm off for the first 5 s, then on the path
        if (x.t < 5.0 - 1e-9)
            x.pose.x() -= 0.1;
    annotateSeries(r.samples, s.path, s.field, s.footprint, r.config.vehicle.lf);
    const SimMetrics m = computeMetrics(r, s.field, s.footprint);
    EXPECT_NEAR(m.convergeTimeS, 5.0, 1e-9);
    EXPECT_NEAR(m.reachingIntegralMS, 0.1 * 4.99 + 0.5 * 0.1 * 0.01, 1e-9);
}

TEST(SimMetrics, keysAreFlatAndDocumentedOnesPresent)
{
    const SimMetrics m = computeMetrics(parallelRun(0.05), straight().field, straight().footprint);
    const auto kv = toKeyValues(m);
    std::set<QString> keys;
    for (const auto& [k, v] : kv)
        EXPECT_TRUE(keys.insert(k).second) << "duplicate " << k.toStdString();
    for (const char* required :
         {"cross_track_rms_m", "cross_track_max_m", "cross_track_p95_m", "along_track_rms_m", "heading_rms_rad",
          "heading_max_rad", "min_lane_margin_m", "min_lane_margin_left_m", "min_lane_margin_right_m",
          "wheel_on_bed_m", "outside_headland_m", "steer_tv_rad_per_s", "steer_hf_share",
          "control_effort_steer_rate_rms_rad_per_s", "control_effort_ax_rms_mps2", "converge_time_s",
          "sim_wall_time_s"})
        EXPECT_TRUE(keys.count(QString::fromLatin1(required))) << required;

    const QJsonObject json = toJson(m);
    EXPECT_EQ(json.size(), static_cast<qsizetype>(kv.size()));
    EXPECT_DOUBLE_EQ(json.value(QStringLiteral("cross_track_rms_m")).toDouble(), m.crossTrackRmsM);
    EXPECT_TRUE(json.value(QStringLiteral("headland_worst_clearance_m")).isNull());  // NaN -> null
}

TEST(SimMetrics, emptySeriesGivesNaNNotGarbage)
{
    const SimMetrics m = computeMetrics(SimResult{}, straight().field, straight().footprint);
    EXPECT_EQ(m.crossTrackRmsM, 0.0);
    EXPECT_TRUE(std::isnan(m.minLaneMarginM));
    EXPECT_TRUE(std::isnan(m.convergeTimeS));
}
