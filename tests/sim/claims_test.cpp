// The paper's claims (READING-NOTES §6) on the demo mission, with the default disturbances unless a
// test says otherwise. Each test prints the figures it measured ("[figures] ..."); docs/simulator.md
// quotes them. Nothing here tunes the plant or the disturbances to make a claim hold: where a claim
// does not hold, the test asserts what does and the docs say so.
#include "sim_test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

using namespace sp;
using namespace sp::simtest;

namespace {

constexpr int kSeeds = 5;

SimConfig seeded(std::uint64_t seed)
{
    SimConfig c;
    c.seed = seed;
    return c;
}

ControllerParams withC1(double c1)
{
    ControllerParams p;
    p.C1 = c1;
    return p;
}

ControllerParams withH(double h)
{
    ControllerParams p;
    p.h = h;
    return p;
}

double v2(const SimSample& s) { return 0.5 * s.e1.squaredNorm() + 0.5 * s.S.squaredNorm(); }

// Integral of |cross-track| dt over [0, until], m s.
double integratedError(const SimResult& r, double until)
{
    double sum = 0.0;
    const auto& s = r.samples;
    for (std::size_t i = 1; i < s.size() && s[i].t <= until + 1e-9; ++i)
        sum += 0.5 * (std::abs(s[i].crossTrack) + std::abs(s[i - 1].crossTrack)) * (s[i].t - s[i - 1].t);
    return sum;
}

// Cross-track figures of BSMC over seeds 1..seeds, worst and mean, m.
struct SeedSpread {
    double rmsMean = 0.0, rmsWorst = 0.0, maxWorst = 0.0, rowRmsWorst = 0.0, rowMaxWorst = 0.0, turnMaxWorst = 0.0,
           saturatedWorst = 0.0;
};

SeedSpread overSeeds(const PlannedPath& path, int seeds)
{
    SeedSpread w;
    for (std::uint64_t seed = 1; seed <= static_cast<std::uint64_t>(seeds); ++seed) {
        const SimMetrics m = run(path, seeded(seed)).metrics;
        w.rmsMean += m.crossTrackRmsM / seeds;
        w.rmsWorst = std::max(w.rmsWorst, m.crossTrackRmsM);
        w.maxWorst = std::max(w.maxWorst, m.crossTrackMaxM);
        w.rowRmsWorst = std::max(w.rowRmsWorst, m.crossTrackRowRmsM);
        w.rowMaxWorst = std::max(w.rowMaxWorst, m.crossTrackRowMaxM);
        w.turnMaxWorst = std::max(w.turnMaxWorst, m.crossTrackTurnMaxM);
        w.saturatedWorst = std::max(w.saturatedWorst, m.saturatedShare);
    }
    return w;
}

}  // namespace

// Fig. 5/8: with BSMC the wheel tracks stay off the beds. At 0.5 m/s rows and 0.3 m/s turns this
// holds for every seed.
TEST(Claims, bsmcKeepsEveryWheelOffTheBedsAtRowSpeed)
{
    const PlannedPath& path = demoPath(speedTiming());
    for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {
        const SimRun r = run(path, seeded(seed));
        report(("bsmc 0.5/0.3 seed " + std::to_string(seed)).c_str(), r.metrics);
        std::printf("[figures]   footprint to the field boundary in the turn: %.4f m (outside for %.3f m)\n",
                    r.metrics.headlandWorstClearanceM, r.metrics.outsideHeadlandM);
        EXPECT_GT(r.metrics.minLaneMarginM, 0.02) << "seed " << seed;
        EXPECT_EQ(r.metrics.wheelOnBedM, 0.0) << "seed " << seed;
        // Not a claim of the paper: the planned turn leaves only 5 mm between the footprint and
        // the field boundary, and a few centimetres of tracking error in the saturated turn can
        // take a corner a few millimetres outside.
        EXPECT_GT(r.metrics.headlandWorstClearanceM, -0.01) << "seed " << seed;
    }
}

// Fig. 7: with feed-forward only the robot drifts off and a wheel runs onto a bed: the plant differs
// from the model (20 % mismatch) and nothing corrects it.
TEST(Claims, feedForwardRunsAWheelOntoABed)
{
    const PlannedPath& path = demoPath(speedTiming());
    for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {
        const SimRun r = run(path, seeded(seed), ControllerKind::FeedForward);
        report(("feedforward 0.5/0.3 seed " + std::to_string(seed)).c_str(), r.metrics);
        EXPECT_LT(r.metrics.minLaneMarginM, 0.0) << "seed " << seed;
        EXPECT_GT(r.metrics.wheelOnBedM, 1.0) << "seed " << seed;
        EXPECT_GT(r.metrics.crossTrackMaxM, 0.3) << "seed " << seed;
    }
}

// At the paper's T = 40 s the claim does not hold as stated, and not because of the controller:
// the global spline through the nine demo points swings the robot's heading by up to 14 degrees at
// the row ends, so even exact tracking puts a rear wheel onto the bed there (the wheels sit 0.8 m
// ahead of and behind the centre of gravity; checkPath's wheel tracks are the path offset by w/2
// and do not see it). With the default disturbances BSMC stays within a centimetre of that.
TEST(Claims, atThePapersSegmentTimeThePathItselfPutsARearWheelOnTheBed)
{
    const PlannedPath& path = demoPath(paperTiming());
    const SimRun ideal = run(path, SimConfig::ideal());
    report("bsmc T=40 ideal", ideal.metrics);
    EXPECT_LT(ideal.metrics.crossTrackMaxM, 1e-3);  // tracked exactly ...
    EXPECT_LT(ideal.metrics.minLaneMarginM, -0.05);  // ... and still on the bed
    EXPECT_GT(ideal.metrics.wheelOnBedM, 0.5);
    // Where: at a row end (t = 80 s is the end of row 1, 240 s the start of row 2).
    const double t = ideal.metrics.minLaneMarginTS;
    EXPECT_TRUE(std::abs(t - 80.0) < 3.0 || std::abs(t - 240.0) < 3.0) << t;
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
        const SimRun r = run(path, seeded(seed));
        report(("bsmc T=40 seed " + std::to_string(seed)).c_str(), r.metrics);
        EXPECT_NEAR(r.metrics.minLaneMarginM, ideal.metrics.minLaneMarginM, 0.01) << "seed " << seed;
        EXPECT_NEAR(r.metrics.wheelOnBedM, ideal.metrics.wheelOnBedM, 0.3) << "seed " << seed;
    }
    // At 0.02-0.1 m/s the plant is in its kinematic range, where mass and tyres do not matter:
    // feed-forward tracks almost as well as BSMC and does not drift off.
    const SimRun ff = run(path, seeded(1), ControllerKind::FeedForward);
    report("feedforward T=40 seed 1", ff.metrics);
    EXPECT_LT(ff.metrics.crossTrackMaxM, 0.05);
}

// Fig. 9: C1 = 10 chatters more than C1 = 2 — at both speeds.
TEST(Claims, largerC1ChattersMore)
{
    for (const Timing& timing : {speedTiming(), paperTiming()}) {
        const PlannedPath& path = demoPath(timing);
        const SimRun low = run(path, SimConfig{}, ControllerKind::Bsmc, withC1(2.0));
        const SimRun high = run(path, SimConfig{}, ControllerKind::Bsmc, withC1(10.0));
        const char* name = timing.segmentTimeS ? "T=40" : "0.5/0.3";
        report((std::string("bsmc C1=2 ") + name).c_str(), low.metrics);
        report((std::string("bsmc C1=10 ") + name).c_str(), high.metrics);
        EXPECT_GT(high.metrics.steerTvRadPerS, 1.1 * low.metrics.steerTvRadPerS) << name;
        EXPECT_GT(high.metrics.steerHfShare, low.metrics.steerHfShare) << name;
        EXPECT_GT(high.metrics.steerRateRmsRadPerS, low.metrics.steerRateRmsRadPerS) << name;
    }
}

// Fig. 9: C1 = 10 tracks closer, without GNSS noise, at 0.5 m/s rows.
TEST(Claims, largerC1TracksCloserWithoutGnssNoise)
{
    const PlannedPath& path = demoPath(speedTiming());
    SimConfig quiet;
    quiet.gnss.positionSigmaM = 0.0;
    quiet.gnss.headingSigmaRad = 0.0;
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
        quiet.seed = seed;
        const SimRun low = run(path, quiet, ControllerKind::Bsmc, withC1(2.0));
        const SimRun high = run(path, quiet, ControllerKind::Bsmc, withC1(10.0));
        report(("bsmc C1=2 no GNSS noise seed " + std::to_string(seed)).c_str(), low.metrics);
        report(("bsmc C1=10 no GNSS noise seed " + std::to_string(seed)).c_str(), high.metrics);
        EXPECT_LT(high.metrics.crossTrackRmsM, low.metrics.crossTrackRmsM) << "seed " << seed;
    }
    // With 1 cm noise at the paper's speed the larger gain passes more noise to the wheels and
    // tracks worse (READING-NOTES §6): measured, not asserted as a claim of the paper.
    const PlannedPath& slow = demoPath(paperTiming());
    const SimRun low = run(slow, SimConfig{}, ControllerKind::Bsmc, withC1(2.0));
    const SimRun high = run(slow, SimConfig{}, ControllerKind::Bsmc, withC1(10.0));
    report("bsmc C1=2 T=40 default noise", low.metrics);
    report("bsmc C1=10 T=40 default noise", high.metrics);
    EXPECT_GT(high.metrics.crossTrackRmsM, low.metrics.crossTrackRmsM);
}

// Fig. 10: from a 0.2 m lateral offset at 0.5 m/s, h = 7 has a smaller integrated error during the
// reaching phase than h = 1 (over the same window, the first 5 s), and converges sooner.
TEST(Claims, largerHShortensTheReachingPhase)
{
    const PlannedPath& path = demoPath(speedTiming());
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
        SimConfig c = seeded(seed);
        c.initialOffsetM = 0.2;
        const SimRun slow = run(path, c, ControllerKind::Bsmc, withH(1.0));
        const SimRun fast = run(path, c, ControllerKind::Bsmc, withH(7.0));
        const double iSlow = integratedError(slow.result, 5.0), iFast = integratedError(fast.result, 5.0);
        std::printf("[figures] h from 0.2 m, seed %d: integral |e| over 0-5 s %.4f (h=1) vs %.4f (h=7) m s; "
                    "converged at %.2f vs %.2f s\n",
                    static_cast<int>(seed), iSlow, iFast, slow.metrics.convergeTimeS, fast.metrics.convergeTimeS);
        EXPECT_LT(iFast, iSlow) << "seed " << seed;
        EXPECT_LT(fast.metrics.convergeTimeS, slow.metrics.convergeTimeS) << "seed " << seed;
        // Not by much: on S = 0, e1 decays at k + C1 whatever h is (READING-NOTES §6).
        EXPECT_GT(iFast, 0.5 * iSlow) << "seed " << seed;
    }
}

// Eq. (26): with the ideal set (exact state, no mismatch), V2 = 1/2 e1'e1 + 1/2 S'S does not
// increase along the demo run, to 1e-6 per control period (the rounding of the low-speed blend at
// the start); from a 0.2 m offset it falls by three orders of magnitude within the first row.
TEST(Claims, lyapunovFunctionDoesNotIncreaseWithIdealSensing)
{
    const PlannedPath& path = demoPath(paperTiming());
    for (double offset : {0.0, 0.2}) {
        SimConfig c = SimConfig::ideal();
        c.initialOffsetM = offset;
        const SimRun r = run(path, c);
        const auto& s = r.result.samples;
        double worst = 0.0, worstT = 0.0;
        for (std::size_t i = 1; i < s.size(); ++i)
            if (v2(s[i]) - v2(s[i - 1]) > worst) {
                worst = v2(s[i]) - v2(s[i - 1]);
                worstT = s[i].t;
            }
        std::printf("[figures] V2 ideal T=40 offset %.1f m: V2(0) %.3g, largest rise per period %.3g at %.2f s\n",
                    offset, v2(s.front()), worst, worstT);
        EXPECT_LT(worst, 1e-6) << "offset " << offset;
        if (offset > 0.0) {
            const std::size_t at40 = static_cast<std::size_t>(std::lround(40.0 / r.result.controlPeriodS));
            EXPECT_LT(v2(s[at40]), 1e-3 * v2(s.front()));
        }
    }
    // At 0.5/0.3 the demo's turn is tighter (1.20 m) than the robot can steer (1.386 m): the
    // actuators saturate, and V2 rises there; it is measured, not a claim.
    const SimRun fast = run(demoPath(speedTiming()), SimConfig::ideal());
    double worst = 0.0, worstT = 0.0;
    const auto& s = fast.result.samples;
    for (std::size_t i = 1; i < s.size(); ++i)
        if (v2(s[i]) - v2(s[i - 1]) > worst) {
            worst = v2(s[i]) - v2(s[i - 1]);
            worstT = s[i].t;
        }
    std::printf("[figures] V2 ideal 0.5/0.3: largest rise per period %.3g at %.2f s (the saturated turn)\n", worst,
                worstT);
}

// BSMC tracks closer than pure pursuit and Stanley, at T = 40 s and at 0.5/0.3 m/s.
TEST(Claims, bsmcTracksCloserThanPurePursuitAndStanley)
{
    for (const Timing& timing : {paperTiming(), speedTiming()}) {
        const PlannedPath& path = demoPath(timing);
        const char* name = timing.segmentTimeS ? "T=40" : "0.5/0.3";
        const SimRun bsmc = run(path, SimConfig{});
        const SimRun pp = run(path, SimConfig{}, ControllerKind::PurePursuit);
        const SimRun st = run(path, SimConfig{}, ControllerKind::Stanley);
        report((std::string("bsmc ") + name).c_str(), bsmc.metrics);
        report((std::string("pure-pursuit ") + name).c_str(), pp.metrics);
        report((std::string("stanley ") + name).c_str(), st.metrics);
        EXPECT_LT(bsmc.metrics.crossTrackRmsM, pp.metrics.crossTrackRmsM) << name;
        EXPECT_LT(bsmc.metrics.crossTrackRmsM, st.metrics.crossTrackRmsM) << name;
    }
}

// The accuracy target (issue 3): with the default disturbances at 0.5/0.3 m/s, at most 1.0 cm RMS
// and 3 cm max cross-track. On the rows this holds with room to spare; the turn's tightest radius
// (1.20 m) is below the physical minimum (1.386 m at 30 deg), the actuators saturate there and the
// maximum comes from it: even the ideal set (exact state, no mismatch) reaches 3.2 cm there.
TEST(Claims, accuracyAtRowSpeedWithDefaultDisturbances)
{
    const PlannedPath& path = demoPath(speedTiming());
    const SeedSpread w = overSeeds(path, kSeeds);
    const SimRun ideal = run(path, SimConfig::ideal());
    std::printf("[figures] accuracy 0.5/0.3 over %d seeds: RMS mean %.4f worst %.4f m, max worst %.4f m; rows: RMS "
                "worst %.4f m, max worst %.4f m; ideal: RMS %.4f max %.4f m\n",
                kSeeds, w.rmsMean, w.rmsWorst, w.maxWorst, w.rowRmsWorst, w.rowMaxWorst, ideal.metrics.crossTrackRmsM,
                ideal.metrics.crossTrackMaxM);
    EXPECT_LE(w.rmsMean, 0.010);
    EXPECT_LE(w.rowRmsWorst, 0.005);
    EXPECT_LE(w.rowMaxWorst, 0.015);
    // The maximum is set by the infeasible turn, not by sensing: within 2 cm of the ideal run's,
    // which alone is about 3 cm.
    EXPECT_GT(ideal.metrics.crossTrackMaxM, 0.025);
    EXPECT_LT(w.maxWorst, ideal.metrics.crossTrackMaxM + 0.02);
}

// The 0.5/0.3 demo turn is tighter than the robot can steer: every controller saturates, turns at
// its limit and rejoins the path for the second row.
TEST(Claims, everyControllerRejoinsAfterTheInfeasibleTurn)
{
    const PlannedPath& path = demoPath(speedTiming());
    for (ControllerKind k : {ControllerKind::Bsmc, ControllerKind::PurePursuit, ControllerKind::Stanley}) {
        const SimRun r = run(path, SimConfig{}, k);
        double row2Max = 0.0, row2End = 0.0;
        const double row2Start = path.spline.knotTimes()[6] + 2.0;  // 2 s into the second row
        for (const SimSample& s : r.result.samples)
            if (s.bed == 1 && s.closestT > row2Start) {
                row2Max = std::max(row2Max, std::abs(s.crossTrack));
                row2End = std::abs(s.crossTrack);
            }
        std::printf("[figures] %s 0.5/0.3: turn max %.4f m, row 2 (after 2 s) max %.4f m, saturated %.1f %% of "
                    "updates\n",
                    toString(k).toStdString().c_str(), r.metrics.crossTrackTurnMaxM, row2Max,
                    100.0 * r.metrics.saturatedShare);
        EXPECT_LT(row2End, 0.1) << toString(k).toStdString();
    }
}

// READING-NOTES §5: the law needs the pose now. Holding the last fix leaves the controller's pose
// centimetres behind at 0.5 m/s; the propagated fix and the Kalman filter remove that lag.
TEST(Claims, estimatorRemovesTheLatencyLagInTheLoop)
{
    const PlannedPath& path = demoPath(speedTiming());
    double err[3] = {};
    double track[3] = {};
    const EstimatorKind kinds[3] = {EstimatorKind::HoldFix, EstimatorKind::PropagatedFix, EstimatorKind::Kalman};
    for (int i = 0; i < 3; ++i) {
        SimConfig c;
        c.estimator.kind = kinds[i];
        const SimRun r = run(path, c);
        double sum = 0.0;
        for (const SimSample& s : r.result.samples)
            sum += (s.estimate.head<2>() - s.pose.head<2>()).squaredNorm();
        err[i] = std::sqrt(sum / static_cast<double>(r.result.samples.size()));
        track[i] = r.metrics.crossTrackRmsM;
    }
    std::printf("[figures] estimator in the loop at 0.5/0.3: position error RMS hold %.4f, propagated %.4f, kalman "
                "%.4f m; cross-track RMS %.4f, %.4f, %.4f m\n",
                err[0], err[1], err[2], track[0], track[1], track[2]);
    EXPECT_GT(err[0], 2.0 * err[1]);
    EXPECT_LT(err[2], 0.6 * err[1]);
    EXPECT_LT(track[2], track[0]);
}

// ---- The same claims on the straight-rows demo (docs/uturn.md, "Straight-rows turn") ----------
// The demo's anchors and field planned with path_style = straight-rows: the rows exactly straight,
// an omega turn of the largest radius that fits the 5 m headland (1.79 m, above 1.15 x the
// physical minimum 1.386 m), curvature continuous. Same plant, same disturbances as above.

namespace {

constexpr int kStraightSeeds = 10;

const PlannedPath& straightRowsPath(const Timing& timing)
{
    static std::deque<std::pair<Timing, PlannedPath>> cache;
    for (const auto& [t, p] : cache)
        if (t == timing)
            return p;
    PlanOptions options;
    options.style = PathStyle::StraightRows;
    options.vehicle = demo().settings.vehicle;
    auto r = planPath(demo().field.rows(), demo().settings.field, timing, options);
    if (!r)
        throw std::runtime_error(r.error().toString().toStdString());
    cache.emplace_back(timing, *r);
    return cache.back().second;
}

const char* timingName(const Timing& t) { return t.segmentTimeS ? "T=40" : "0.5/0.3"; }

}  // namespace

// The planned path itself: what checkPath says about it at both timings.
TEST(ClaimsStraightRows, thePlannedPathPassesEveryCheck)
{
    for (const Timing& timing : {paperTiming(), speedTiming()}) {
        const PlannedPath& path = straightRowsPath(timing);
        const PathReport rep = checkPath(path, demo().field, demo().settings.vehicle);
        double maxAccel = 0.0;
        for (double t = 0.0; t <= path.spline.duration(); t += 0.01)
            maxAccel = std::max(maxAccel, path.spline.sample(t).acceleration.norm());
        std::printf("[figures] straight-rows %s path: turn radius %.4f m, min radius %.4f m (physical %.4f m), "
                    "row deviation %.2e m, lane margin %.4f m, headland clearance %.4f m, max accel %.4f m/s^2, "
                    "duration %.1f s\n",
                    timingName(timing), path.turns.front().radiusM, rep.minRadiusM, rep.vehicleMinRadiusM,
                    rep.rowDeviationMaxM, rep.minLaneMarginM, rep.headlandWorstM, maxAccel, path.spline.duration());
        EXPECT_FALSE(rep.hasErrors()) << timingName(timing);
        EXPECT_LT(rep.rowDeviationMaxM, 1e-3);
        EXPECT_GE(rep.minRadiusM, 1.15 * rep.vehicleMinRadiusM);
        EXPECT_EQ(rep.wheelOnBedM, 0.0);
        EXPECT_TRUE(rep.headlandOk);
    }
}

// Fig. 5/8 and Fig. 7 on the straight-rows demo: with BSMC every wheel track stays off the beds,
// for every seed, at both timings. With feed-forward only a wheel runs onto a bed at 0.5/0.3 m/s
// for every seed. At T = 40 s it does not: at 0.01-0.1 m/s the plant is in its kinematic range,
// where the 20 % mass and grip mismatch does not act, so the open-loop run stays within a few
// millimetres of the straight rows (as on the paper's path, above). The claim holds there only
// for BSMC's half.
TEST(ClaimsStraightRows, bsmcKeepsEveryWheelOffTheBeds)
{
    for (const Timing& timing : {paperTiming(), speedTiming()}) {
        const PlannedPath& path = straightRowsPath(timing);
        double worstMargin = 1e9, worstFf = 1e9, ffOnBedMin = 1e9, ffOnBedMax = 0.0;
        int ffOnBed = 0;
        for (std::uint64_t seed = 1; seed <= kStraightSeeds; ++seed) {
            const SimRun r = run(path, seeded(seed));
            const SimRun ff = run(path, seeded(seed), ControllerKind::FeedForward);
            report((std::string("straight bsmc ") + timingName(timing) + " seed " + std::to_string(seed)).c_str(),
                   r.metrics);
            report((std::string("straight feedforward ") + timingName(timing) + " seed " + std::to_string(seed)).c_str(),
                   ff.metrics);
            EXPECT_EQ(r.metrics.wheelOnBedM, 0.0) << timingName(timing) << " seed " << seed;
            EXPECT_GT(r.metrics.minLaneMarginM, 0.05) << timingName(timing) << " seed " << seed;
            worstMargin = std::min(worstMargin, r.metrics.minLaneMarginM);
            worstFf = std::min(worstFf, ff.metrics.minLaneMarginM);
            ffOnBedMin = std::min(ffOnBedMin, ff.metrics.wheelOnBedM);
            ffOnBedMax = std::max(ffOnBedMax, ff.metrics.wheelOnBedM);
            ffOnBed += ff.metrics.wheelOnBedM > 0.0 ? 1 : 0;
            if (timing.segmentTimeS) {
                EXPECT_EQ(ff.metrics.wheelOnBedM, 0.0) << "T=40 seed " << seed;
            } else {
                EXPECT_GT(ff.metrics.wheelOnBedM, 1.0) << "0.5/0.3 seed " << seed;
                EXPECT_LT(ff.metrics.minLaneMarginM, 0.0) << "0.5/0.3 seed " << seed;
            }
        }
        std::printf("[figures] straight-rows %s over %d seeds: bsmc worst lane margin %.4f m; feedforward worst "
                    "margin %.4f m, on a bed in %d seeds (%.3f-%.3f m)\n",
                    timingName(timing), kStraightSeeds, worstMargin, worstFf, ffOnBed, ffOnBedMin, ffOnBedMax);
    }
}

// Issue 3's accuracy target on the straight-rows demo: default disturbances, 0.5/0.3 m/s,
// BSMC at most 1.0 cm RMS and 3 cm max cross-track, for every seed.
TEST(ClaimsStraightRows, bsmcMeetsTheAccuracyTargetAtRowSpeed)
{
    const PlannedPath& path = straightRowsPath(speedTiming());
    const SeedSpread w = overSeeds(path, kStraightSeeds);
    const SimRun ideal = run(path, SimConfig::ideal());
    std::printf("[figures] straight-rows accuracy 0.5/0.3 over %d seeds: RMS mean %.4f worst %.4f m, max worst "
                "%.4f m (rows %.4f, turn %.4f), saturated worst %.2f %%; ideal: RMS %.4f max %.4f m\n",
                kStraightSeeds, w.rmsMean, w.rmsWorst, w.maxWorst, w.rowMaxWorst, w.turnMaxWorst,
                100.0 * w.saturatedWorst, ideal.metrics.crossTrackRmsM, ideal.metrics.crossTrackMaxM);
    EXPECT_LE(w.rmsWorst, 0.010);
    EXPECT_LE(w.maxWorst, 0.030);
}

// BSMC tracks closer than pure pursuit and Stanley on the straight-rows demo, at both timings
// (cross-track RMS, mean over seeds 1-3).
TEST(ClaimsStraightRows, bsmcTracksCloserThanPurePursuitAndStanley)
{
    for (const Timing& timing : {paperTiming(), speedTiming()}) {
        const PlannedPath& path = straightRowsPath(timing);
        double rms[3] = {0, 0, 0};
        const ControllerKind kinds[3] = {ControllerKind::Bsmc, ControllerKind::PurePursuit, ControllerKind::Stanley};
        for (std::uint64_t seed = 1; seed <= 3; ++seed)
            for (int k = 0; k < 3; ++k)
                rms[k] += run(path, seeded(seed), kinds[k]).metrics.crossTrackRmsM / 3.0;
        std::printf("[figures] straight-rows %s cross-track RMS (mean of seeds 1-3): bsmc %.4f, pure pursuit %.4f, "
                    "stanley %.4f m\n",
                    timingName(timing), rms[0], rms[1], rms[2]);
        EXPECT_LT(rms[0], rms[1]) << timingName(timing);
        EXPECT_LT(rms[0], rms[2]) << timingName(timing);
    }
}
