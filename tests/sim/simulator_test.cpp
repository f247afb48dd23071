#include "sim_test_support.h"

#include "../control/reverse_path.h"
#include "control/reference.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <new>
#include <set>
#include <string>

using namespace sp;
using namespace sp::simtest;

// Counts heap allocations while enabled, to show that the step loop allocates nothing: a run
// three times as long must make exactly as many allocations.
namespace {
std::atomic<bool> gCounting{false};
std::atomic<long> gAllocations{0};
}  // namespace

void* operator new(std::size_t n)
{
    if (gCounting.load(std::memory_order_relaxed))
        gAllocations.fetch_add(1, std::memory_order_relaxed);
    if (void* p = std::malloc(n ? n : 1))
        return p;
    throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace {

const Mission& m() { return demo(); }

Expected<SimResult> simulateDemo(const PlannedPath& path, const SimConfig& c,
                                 ControllerKind kind = ControllerKind::Bsmc, const ControllerParams& p = {})
{
    return simulate(path, m().field, m().settings.vehicle, c, kind, p);
}

// Every double of a series, for a bitwise comparison.
bool identical(const SimResult& a, const SimResult& b)
{
    if (a.samples.size() != b.samples.size())
        return false;
    for (std::size_t i = 0; i < a.samples.size(); ++i)
        for (const SeriesColumn& c : seriesColumns()) {
            const double x = c.value(a.samples[i]), y = c.value(b.samples[i]);
            if (std::memcmp(&x, &y, sizeof x) != 0)
                return false;
        }
    return true;
}

}  // namespace

TEST(Simulator, seriesRunsAtTheControlRateForThePathPlusTheSettleTime)
{
    const PlannedPath& path = demoPath(speedTiming());
    SimConfig c;
    c.settleTimeS = 2.0;
    auto r = simulateDemo(path, c);
    ASSERT_TRUE(r.has_value()) << r.error().toString().toStdString();
    const double T = path.spline.duration();
    EXPECT_EQ(r->pathDurationS, T);
    EXPECT_DOUBLE_EQ(r->controlPeriodS, 0.01);
    ASSERT_EQ(r->samples.size(), static_cast<std::size_t>(std::floor((T + 2.0) / 0.01 + 1e-9)) + 1);
    for (std::size_t i = 0; i < r->samples.size(); ++i)
        ASSERT_NEAR(r->samples[i].t, 0.01 * static_cast<double>(i), 1e-9);
    EXPECT_GT(r->wallTimeS, 0.0);
    EXPECT_EQ(r->plant, plantParams(c));
    EXPECT_EQ(r->config, c);
}

TEST(Simulator, startsAtRestOnThePathStartOffsetToTheLeft)
{
    const PlannedPath& path = demoPath(speedTiming());
    SimConfig c = SimConfig::ideal();
    c.initialOffsetM = 0.2;
    auto r = simulateDemo(path, c);
    ASSERT_TRUE(r.has_value());
    const SimSample& s0 = r->samples.front();
    const Reference ref = referenceAt(path.spline, 0.0);
    EXPECT_EQ(s0.nu, Eigen::Vector3d::Zero());
    EXPECT_EQ(s0.pose.z(), ref.p.z());
    EXPECT_NEAR((s0.pose.head<2>() - ref.p.head<2>()).norm(), 0.2, 1e-12);
    EXPECT_NEAR(s0.crossTrack, 0.2, 1e-12);  // positive: to the left
    // The demo's first row runs along +Y, so its left is -X.
    EXPECT_LT(s0.pose.x(), ref.p.x());
}

TEST(Simulator, idealGivesTheControllerTheTrueState)
{
    auto r = simulateDemo(demoPath(speedTiming()), SimConfig::ideal());
    ASSERT_TRUE(r.has_value());
    for (const SimSample& s : r->samples)
        ASSERT_EQ(s.estimate, s.pose) << s.t;
}

TEST(Simulator, defaultsGiveTheControllerAnEstimateNotTheTruth)
{
    auto r = simulateDemo(demoPath(speedTiming()), SimConfig{});
    ASSERT_TRUE(r.has_value());
    double sum = 0.0;
    for (const SimSample& s : r->samples)
        sum += (s.estimate.head<2>() - s.pose.head<2>()).squaredNorm();
    const double rms = std::sqrt(sum / static_cast<double>(r->samples.size()));
    EXPECT_GT(rms, 1e-3);  // it is an estimate ...
    EXPECT_LT(rms, 0.01);  // ... better than one raw 1 cm fix
}

TEST(Simulator, sameSeedSameResultBitForBitOtherSeedDiffers)
{
    const PlannedPath& path = demoPath(speedTiming());
    SimConfig c;
    c.seed = 7;
    auto a = simulateDemo(path, c);
    auto b = simulateDemo(path, c);
    c.seed = 8;
    auto d = simulateDemo(path, c);
    ASSERT_TRUE(a && b && d);
    EXPECT_TRUE(identical(*a, *b));
    EXPECT_FALSE(identical(*a, *d));
    // The same through a fresh controller kind in between (no hidden state between runs).
    auto e = simulateDemo(path, c, ControllerKind::Stanley);
    ASSERT_TRUE(e.has_value());
    c.seed = 7;
    auto f = simulateDemo(path, c);
    ASSERT_TRUE(f.has_value());
    EXPECT_TRUE(identical(*a, *f));
}

TEST(Simulator, stopEndsTheRunEarlyAndANeverStopLeavesItAsItWas)
{
    const PlannedPath& path = demoPath(speedTiming());
    const SimConfig c;
    int asked = 0;
    // Wanted for the first ten questions, then no longer.
    auto stopped = simulate(path, m().field, m().settings.vehicle, c, ControllerKind::Bsmc, {}, [&asked] { return ++asked > 10; });
    ASSERT_FALSE(stopped.has_value());
    EXPECT_EQ(stopped.error().kind, Error::Kind::Invalid);
    EXPECT_TRUE(stopped.error().message.contains(QStringLiteral("stopped at t =")));
    EXPECT_EQ(asked, 11);

    asked = 0;
    auto full = simulate(path, m().field, m().settings.vehicle, c, ControllerKind::Bsmc, {}, [&asked] {
        ++asked;
        return false;
    });
    auto plain = simulateDemo(path, c);
    ASSERT_TRUE(full && plain);
    EXPECT_TRUE(identical(*full, *plain));
    // Asked about every 64 updates, so that a stale run ends within a fraction of a millisecond.
    EXPECT_EQ(asked, static_cast<int>((full->samples.size() - 1) / 64));
}

TEST(Simulator, slopePushesTheRobotDownhill)
{
    // Rows run along +Y; the default downhill direction +X is to the right of row 1.
    const PlannedPath& path = demoPath(speedTiming());
    const double endOfRow1 = path.spline.knotTimes()[2];
    auto meanRow1 = [&](const SimResult& r) {
        double sum = 0.0;
        int n = 0;
        for (const SimSample& s : r.samples)
            if (s.t < endOfRow1) {
                sum += s.crossTrack;
                ++n;
            }
        return sum / n;
    };
    SimConfig flat = SimConfig::ideal();
    SimConfig slope = flat;
    slope.slope.grade = 0.05;
    const SimRun a = run(path, flat, ControllerKind::FeedForward);
    const SimRun b = run(path, slope, ControllerKind::FeedForward);
    EXPECT_LT(std::abs(meanRow1(a.result)), 0.005);
    EXPECT_LT(meanRow1(b.result), meanRow1(a.result) - 0.01);  // pushed to the right, by centimetres
    // BSMC holds the row against it. The law has no integral action: a slope force beyond what
    // rho_bar covers leaves an offset of about (d - rho_bar) / (h (k + C1)) while it lasts.
    const SimRun c = run(path, slope);
    std::printf("[figures] slope 5 %%: feed-forward row 1 mean %.4f m, max %.4f m; bsmc row max %.4f m\n",
                meanRow1(b.result), b.metrics.crossTrackRowMaxM, c.metrics.crossTrackRowMaxM);
    EXPECT_LT(c.metrics.crossTrackRowMaxM, 0.3 * b.metrics.crossTrackRowMaxM);
    EXPECT_LT(meanRow1(c.result), 0.0);
}

TEST(Simulator, theStepLoopAllocatesNothing)
{
    const PlannedPath& path = demoPath(speedTiming());
    auto count = [&](double settle) {
        SimConfig c;
        c.settleTimeS = settle;
        gAllocations = 0;
        gCounting = true;
        auto r = simulateDemo(path, c);
        gCounting = false;
        EXPECT_TRUE(r.has_value());
        return gAllocations.load();
    };
    const long shortRun = count(1.0);
    const long longRun = count(120.0);  // 3 times as many steps
    EXPECT_EQ(shortRun, longRun);
    EXPECT_LT(shortRun, 100);
}

TEST(Simulator, refusesBadInputNamingWhat)
{
    const PlannedPath& path = demoPath(speedTiming());
    {
        SimConfig c;
        c.gnss.latencyS = -1.0;
        auto r = simulateDemo(path, c);
        ASSERT_FALSE(r.has_value());
        EXPECT_EQ(r.error().field, QStringLiteral("gnss.latencyS"));
    }
    {
        ControllerParams p;
        p.C1 = 0.0;
        auto r = simulateDemo(path, SimConfig{}, ControllerKind::Bsmc, p);
        ASSERT_FALSE(r.has_value());
        EXPECT_EQ(r.error().field, QStringLiteral("controller.C1"));
    }
    {
        ControllerParams p;
        p.controlPeriodS = 0.0105;  // 10.5 plant steps
        auto r = simulateDemo(path, SimConfig{}, ControllerKind::Bsmc, p);
        ASSERT_FALSE(r.has_value());
        EXPECT_EQ(r.error().field, QStringLiteral("controller.controlPeriodS"));
        EXPECT_TRUE(r.error().message.contains(QStringLiteral("plant steps")));
    }
    {
        ControllerParams p;
        p.controlPeriodS = 0.001;  // 1 kHz control: 1 s latency no longer fits the buffer
        SimConfig c;
        c.gnss.latencyS = 1.0;
        auto r = simulateDemo(path, c, ControllerKind::Bsmc, p);
        ASSERT_FALSE(r.has_value());
        EXPECT_EQ(r.error().field, QStringLiteral("gnss.latencyS"));
    }
    {
        VehicleFootprint f = m().settings.vehicle;
        f.track = 1.2;
        auto r = simulate(path, m().field, f, SimConfig{}, ControllerKind::Bsmc, {});
        ASSERT_FALSE(r.has_value());
        EXPECT_EQ(r.error().field, QStringLiteral("footprint.track"));
        EXPECT_TRUE(r.error().message.contains(QStringLiteral("1.06")));
        SimConfig c;
        c.applyFootprint(f);  // the remedy the message suggests
        EXPECT_TRUE(simulate(path, m().field, f, c, ControllerKind::Bsmc, {}).has_value());
    }
    {
        PlannedPath empty;
        auto r = simulateDemo(empty, SimConfig{});
        ASSERT_FALSE(r.has_value());
        EXPECT_EQ(r.error().field, QStringLiteral("path"));
    }
    {
        PlannedPath broken = path;
        broken.segmentRow.back() = 5;
        auto r = simulateDemo(broken, SimConfig{});
        ASSERT_FALSE(r.has_value());
        EXPECT_TRUE(r.error().message.contains(QStringLiteral("row 6")));
    }
}

TEST(Simulator, seriesColumnsAreUniqueAndStartWithTime)
{
    const auto cols = seriesColumns();
    ASSERT_FALSE(cols.empty());
    EXPECT_STREQ(cols[0].name, "t_s");
    std::set<std::string> names;
    for (const SeriesColumn& c : cols)
        EXPECT_TRUE(names.insert(c.name).second) << c.name;
    SimSample s;
    s.t = 1.5;
    s.crossTrack = -0.02;
    EXPECT_EQ(cols[0].value(s), 1.5);
    bool found = false;
    for (const SeriesColumn& c : cols)
        if (std::string(c.name) == "cross_track_m")
            found = c.value(s) == -0.02;
    EXPECT_TRUE(found);
}

// Reverse legs (docs/simulator.md, "Reverse legs"): the forward-reverse-forward path of
// tests/control/reverse_path.h, placed in the demo field's headland beyond the row ends (all Turn
// segments), driven by every controller with the default disturbances and with --ideal.
namespace {

PlannedPath reversePlannedPath()
{
    // Heading +X from above the rows' north ends (y = 4.73 m), where the headland is.
    const test::ReversePath rp = test::reversePath(0.3, Eigen::Vector2d(1.5, 5.6), 0.0);
    PlannedPath p;
    p.spline = rp.spline;
    const std::size_t n = rp.spline.segmentCount();
    p.roles.assign(n, SegmentRole::Turn);
    p.segmentRow.assign(n, 0);
    p.segmentTimes.clear();
    for (const SplineSegment& g : rp.spline.segments())
        p.segmentTimes.push_back(g.T);
    p.reverse = rp.reverse;
    return p;
}

}  // namespace

TEST(Simulator, everyControllerDrivesAReverseLeg)
{
    const PlannedPath path = reversePlannedPath();
    const PathReference ref(path.spline, path.reverse);
    for (const bool ideal : {false, true}) {
        for (const ControllerKind kind : {ControllerKind::Bsmc, ControllerKind::FeedForward,
                                          ControllerKind::PurePursuit, ControllerKind::Stanley}) {
            SimConfig c = ideal ? SimConfig::ideal() : SimConfig{};
            c.applyFootprint(m().settings.vehicle);
            auto r = simulateDemo(path, c, kind);
            ASSERT_TRUE(r.has_value()) << r.error().toString().toStdString();
            double worst = 0.0, worstHeading = 0.0, slowest = 0.0, settled = 0.0;
            int reverse = 0;
            for (const SimSample& s : r->samples) {
                const std::size_t leg = ref.legAt(s.t);
                ASSERT_EQ(s.reverse, ref.legs()[leg].reverse) << s.t;
                ASSERT_GE(s.closestT, ref.legs()[leg].t0) << s.t;  // on the leg the robot drives
                ASSERT_LE(s.closestT, ref.legs()[leg].t1) << s.t;
                ASSERT_EQ(s.bed, -1);
                // Feed-forward has no feedback and lags along the path; where the closest point is
                // the path's end point that lag counts as cross-track (ClosestPoint), so it is held
                // to the bound until 3 s before the end.
                const double until = path.spline.duration() - (kind == ControllerKind::FeedForward ? 3.0 : 0.0);
                (s.t <= until ? worst : settled) = std::max(s.t <= until ? worst : settled, std::abs(s.crossTrack));
                worstHeading = std::max(worstHeading, std::abs(s.headingError));
                slowest = std::min(slowest, s.nu.x());
                reverse += s.reverse ? 1 : 0;
            }
            const SimMetrics metrics = computeMetrics(*r, m().field, m().settings.vehicle);
            std::printf("[figures] reverse leg, %-12s %-7s ct max %.4f m (%.4f m after) rms %.4f m, "
                        "heading max %.4f rad, along rms %.4f m\n",
                        qPrintable(toString(kind)), ideal ? "ideal" : "default", worst, settled,
                        metrics.crossTrackRmsM, worstHeading, metrics.alongTrackRmsM);
            EXPECT_GT(reverse, 800);     // the 3 m reverse leg lasts about 10 s
            EXPECT_LT(slowest, -0.25);   // driven backwards
            // Stanley steers its leading axle onto the path; its centre runs l^2 / (2 R) = 8 cm
            // inside the 4 m reverse arc (docs/controllers.md).
            EXPECT_LT(worst, kind == ControllerKind::Stanley ? 0.10 : 0.04) << qPrintable(toString(kind));
            EXPECT_LT(worstHeading, 0.1) << qPrintable(toString(kind));
            EXPECT_NEAR(metrics.headingRmsRad, 0.0, 0.05);
        }
    }
}

TEST(Simulator, alongTrackErrorIsAlongTheDirectionOfTravelOnAReverseLeg)
{
    const PlannedPath path = reversePlannedPath();
    const PathReference ref(path.spline, path.reverse);
    const double t = 0.5 * (ref.legs()[1].t0 + ref.legs()[1].t1);  // mid reverse leg
    const Reference r = ref.at(t);
    const Eigen::Vector2d travel = r.dp.head<2>().normalized();  // backwards from the body
    std::vector<SimSample> samples(1);
    samples[0].t = t;
    samples[0].ref = r.p;
    samples[0].pose = r.p;
    samples[0].pose.head<2>() += 0.1 * travel;  // 10 cm further along the path than the reference
    annotateSeries(samples, path, m().field, m().settings.vehicle, SimConfig{}.vehicle.lf);
    EXPECT_TRUE(samples[0].reverse);
    EXPECT_NEAR(samples[0].alongTrack, 0.1, 1e-9);
    EXPECT_NEAR(samples[0].headingError, 0.0, 1e-12);
    EXPECT_NEAR(samples[0].crossTrack, 0.0, 2e-3);
}

TEST(Simulator, refusesReverseFlagsThatDoNotMatchTheSegments)
{
    PlannedPath path = reversePlannedPath();
    path.reverse.pop_back();
    SimConfig c;
    c.applyFootprint(m().settings.vehicle);
    const auto r = simulateDemo(path, c);
    ASSERT_FALSE(r.has_value());
    EXPECT_EQ(r.error().field, QStringLiteral("path"));
    EXPECT_TRUE(r.error().message.contains(QStringLiteral("reverse"))) << r.error().message.toStdString();
}
