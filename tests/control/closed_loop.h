#pragma once

// Test helpers: paths and a closed loop with exact state feedback (1 kHz plant, 100 Hz controller).

#include "control/controller.h"
#include "control/path_projection.h"
#include "control/reference.h"
#include "field/field_params.h"
#include "field/row.h"
#include "plan/path_planner.h"
#include "vehicle/vehicle_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <functional>
#include <numbers>
#include <vector>

namespace sp::test {

/// The paper's demo: rows p1 -> p3 and p7 -> p9 (READING-NOTES §1), Table II, one U-turn.
inline PlannedPath demoPath(const Timing& timing)
{
    std::vector<Row> rows(2);
    rows[0].start = {4.2990, 0.2982};
    rows[0].end = {4.2990, 4.7273};
    rows[1].start = {7.8963, 4.7178};
    rows[1].end = {7.8963, 0.2886};
    auto path = planPath(rows, FieldParams{}, timing);
    EXPECT_TRUE(path.has_value()) << (path ? std::string() : path.error().toString().toStdString());
    return path ? *path : PlannedPath{};
}

inline Timing paperTiming()
{
    Timing t;
    t.segmentTimeS = 40.0;
    return t;
}

inline Timing speedTiming()
{
    Timing t;
    t.rowSpeedMps = 0.5;
    t.turnSpeedMps = 0.3;
    return t;
}

/// A straight line along +X from the origin at constant speed (clamped with that end velocity).
inline CubicSpline straightLine(double speed, double lengthM)
{
    const std::vector<Eigen::Vector2d> knots{{0.0, 0.0}, {0.5 * lengthM, 0.0}, {lengthM, 0.0}};
    const std::vector<double> times{0.5 * lengthM / speed, 0.5 * lengthM / speed};
    return *CubicSpline::fitClamped(knots, times, {speed, 0.0}, {speed, 0.0});
}

/// A circle of the given radius about the origin, counter-clockwise from (radius, 0), `turns` times
/// round, at constant speed; knots every 15 deg.
inline CubicSpline circle(double radius, double speed, double turns)
{
    std::vector<Eigen::Vector2d> knots;
    std::vector<double> times;
    const int n = static_cast<int>(std::round(24 * turns));
    const double dTheta = 2.0 * std::numbers::pi / 24.0;
    for (int i = 0; i <= n; ++i)
        knots.emplace_back(radius * std::cos(i * dTheta), radius * std::sin(i * dTheta));
    for (int i = 0; i < n; ++i)
        times.push_back(radius * dTheta / speed);
    const Eigen::Vector2d v0(0.0, speed);
    const Eigen::Vector2d vN(-speed * std::sin(n * dTheta), speed * std::cos(n * dTheta));
    return *CubicSpline::fitClamped(knots, times, v0, vN);
}

/// Speed below which the curvature of a clamped spline is left out: leaving rest the curvature of
/// a cubic diverges like 1/t while the robot barely moves (m/s).
constexpr double kCurvatureMinSpeed = 0.05;

/// Tightest radius of curvature of a spline where it moves (speed > kCurvatureMinSpeed), m.
inline double tightestRadius(const CubicSpline& s, double step = 0.01)
{
    double kMax = 0.0;
    for (double t = 0.0; t <= s.duration(); t += step) {
        const SplineSample q = s.sample(t);
        if (q.speed > kCurvatureMinSpeed)
            kMax = std::max(kMax, std::abs(q.curvature));
    }
    return 1.0 / kMax;
}

/// The initial plant state on the reference at time t0 (pose and nominal velocity).
inline PlantState stateOnReference(const CubicSpline& path, double t0)
{
    const Reference r = referenceAt(path, t0);
    PlantState s;
    s.pose = r.p;
    s.nu << r.speed, 0.0, r.dp.z();
    return s;
}

/// "1.23e-05": figures for RecordProperty that survive being small.
inline std::string sci(double v)
{
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g", v);
    return buf;
}

struct LoopSample {
    double t;
    PlantState plant;
    ControlOutput out;
};

/// Runs the loop from t0 to t1: plant at 1 kHz, controller at 100 Hz with the exact state.
/// `onControl` sees every controller update.
inline void runLoop(Controller& c, const VehicleModel& plant, PlantState& s, double t0, double t1,
                    const std::function<void(const LoopSample&)>& onControl = {},
                    const Eigen::Vector2d& force = Eigen::Vector2d::Zero())
{
    constexpr double kDt = 1e-3;
    constexpr int kPerControl = 10;
    const auto steps = static_cast<long>(std::llround((t1 - t0) / kDt));
    ActuatorCommand u;
    for (long i = 0; i < steps; ++i) {
        const double t = t0 + static_cast<double>(i) * kDt;
        if (i % kPerControl == 0) {
            ControlInput in{t, s.pose, s.nu, s.deltaF, s.deltaR};
            const ControlOutput out = c.update(in);
            u = out.cmd;
            if (onControl)
                onControl({t, s, out});
        }
        plant.step(s, u, force, kDt);
    }
}

}  // namespace sp::test
