#include "plan/path_check.h"

#include <QCoreApplication>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>

namespace sp {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Lane margin of a wheel that is not alongside its bed (m): large and finite, so that the
// minimum search can still bracket the bed's ends.
constexpr double kNotAlongside = 1e9;

// Below this speed the path is at rest. The clamped ends have exactly zero velocity at tau = 0 and
// rounding-level velocity (1e-16 m/s) at tau = T; any moving robot is many orders faster.
constexpr double kRestSpeedMps = 1e-9;

// Bed-edge crossings are bisected down to this bracket width, s.
constexpr double kCrossingToleranceS = 1e-10;

// Sampled local extrema refined per interval; the lowest few suffice because dense sampling puts
// the true extremum next to one of the best samples.
constexpr std::size_t kMaxRefinements = 8;

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }
Eigen::Vector2d leftNormal(const Eigen::Vector2d& u) { return {-u.y(), u.x()}; }

// One cubic segment of the spline, p(tau) = a + b tau + c tau^2 + d tau^3, eq. (7)-(8).
struct Cubic {
    Eigen::Vector2d a, b, c, d;
    double T = 0.0;

    explicit Cubic(const SplineSegment& s)
        : a(s.x[0], s.y[0]), b(s.x[1], s.y[1]), c(s.x[2], s.y[2]), d(s.x[3], s.y[3]), T(s.T)
    {
    }

    [[nodiscard]] Eigen::Vector2d pos(double tau) const { return a + tau * (b + tau * (c + tau * d)); }
    [[nodiscard]] Eigen::Vector2d vel(double tau) const { return b + tau * (2.0 * c + 3.0 * tau * d); }
    [[nodiscard]] Eigen::Vector2d acc(double tau) const { return 2.0 * c + 6.0 * tau * d; }
    [[nodiscard]] double speed(double tau) const { return vel(tau).norm(); }

    // Unit tangent. At rest the velocity's direction is the limit of v(tau +- s) ~ +-a s (or d s^2
    // when the acceleration vanishes too): leaving rest (tau near 0) along +a, arriving at rest
    // (tau near T) along -a.
    [[nodiscard]] Eigen::Vector2d tangent(double tau) const
    {
        const Eigen::Vector2d v = vel(tau);
        const double s = v.norm();
        if (s > kRestSpeedMps)
            return v / s;
        const Eigen::Vector2d ac = acc(tau);
        if (ac.norm() > 1e-12)
            return (tau < T / 2.0 ? ac : Eigen::Vector2d(-ac)).normalized();
        return d.norm() > 0.0 ? d.normalized() : Eigen::Vector2d(1.0, 0.0);
    }

    // Signed curvature (left positive), 1/m; +-infinity at rest.
    [[nodiscard]] double curvature(double tau) const
    {
        const Eigen::Vector2d v = vel(tau);
        const double s = v.norm();
        if (s == 0.0)
            return kInf;
        return cross(v, acc(tau)) / (s * s * s);
    }

    // A point fixed to the body, `lx` ahead of and `ly` left of the path point (m), the body
    // heading along the path tangent as the controllers steer it (psi_ref = atan2(y', x'),
    // READING-NOTES §5). lx = 0 gives the path offset sideways by ly.
    [[nodiscard]] Eigen::Vector2d bodyPoint(double tau, double lx, double ly) const
    {
        const Eigen::Vector2d u = tangent(tau);
        return pos(tau) + lx * u + ly * leftNormal(u);
    }

    // Speed of that body point: with the yaw rate w = kappa |v| = (v x a) / |v|^2,
    // q' = (|v| - w ly) u + w lx n, so |q'| = hypot(|v| - w ly, w lx); finite at rest.
    [[nodiscard]] double bodySpeed(double tau, double lx, double ly) const
    {
        const Eigen::Vector2d v = vel(tau);
        const double s2 = v.squaredNorm();
        if (s2 == 0.0)
            return 0.0;
        const double w = cross(v, acc(tau)) / s2;
        return std::hypot(std::sqrt(s2) - w * ly, w * lx);
    }
};

// Integral of f over [lo, hi]: composite 5-point Gauss-Legendre on `pieces` equal sub-intervals.
// The integrands (speeds of cubics and their offsets) are smooth, so this is exact to rounding
// for sample-sized intervals.
template <typename F>
double integrate(F&& f, double lo, double hi, int pieces = 1)
{
    static constexpr std::array<double, 5> x = {0.0, -0.5384693101056831, 0.5384693101056831, -0.9061798459386640,
                                                0.9061798459386640};
    static constexpr std::array<double, 5> w = {0.5688888888888889, 0.4786286704993665, 0.4786286704993665,
                                                0.2369268850561891, 0.2369268850561891};
    double sum = 0.0;
    const double h = (hi - lo) / pieces;
    for (int p = 0; p < pieces; ++p) {
        const double mid = lo + (p + 0.5) * h;
        for (std::size_t k = 0; k < x.size(); ++k)
            sum += w[k] * f(mid + 0.5 * h * x[k]);
    }
    return sum * 0.5 * h;
}

// Brent's minimisation (golden section with parabolic interpolation, R. P. Brent, "Algorithms for
// Minimization without Derivatives", 1973, ch. 5) of f on [lo, hi]. The location is found to the
// sqrt(machine epsilon) limit that minimisation has; the value is then exact to rounding.
template <typename F>
std::pair<double, double> brentMinimize(F&& f, double lo, double hi)
{
    constexpr double golden = 0.3819660112501051;  // (3 - sqrt 5) / 2
    constexpr double relTol = 1.5e-8;               // ~ sqrt(machine epsilon)
    constexpr double absTol = 1e-12;
    double x = lo + golden * (hi - lo);
    double w = x, v = x;
    double fx = f(x), fw = fx, fv = fx;
    double step = 0.0, prevStep = 0.0;
    for (int iter = 0; iter < 200; ++iter) {
        const double mid = 0.5 * (lo + hi);
        const double tol = relTol * std::abs(x) + absTol;
        if (std::abs(x - mid) <= 2.0 * tol - 0.5 * (hi - lo))
            break;
        bool parabolic = false;
        if (std::abs(prevStep) > tol) {
            double r = (x - w) * (fx - fv);
            double q = (x - v) * (fx - fw);
            double p = (x - v) * q - (x - w) * r;
            q = 2.0 * (q - r);
            if (q > 0.0)
                p = -p;
            else
                q = -q;
            const double older = prevStep;
            prevStep = step;
            if (std::abs(p) < std::abs(0.5 * q * older) && p > q * (lo - x) && p < q * (hi - x)) {
                step = p / q;
                const double u = x + step;
                if (u - lo < 2.0 * tol || hi - u < 2.0 * tol)
                    step = x < mid ? tol : -tol;
                parabolic = true;
            }
        }
        if (!parabolic) {
            prevStep = (x < mid ? hi : lo) - x;
            step = golden * prevStep;
        }
        const double u = x + (std::abs(step) >= tol ? step : (step > 0.0 ? tol : -tol));
        const double fu = f(u);
        if (fu <= fx) {
            (u < x ? hi : lo) = x;
            v = w, fv = fw;
            w = x, fw = fx;
            x = u, fx = fu;
        } else {
            (u < x ? lo : hi) = u;
            if (fu <= fw || w == x) {
                v = w, fv = fw;
                w = u, fw = fu;
            } else if (fu <= fv || v == x || v == w) {
                v = u, fv = fu;
            }
        }
    }
    return {x, fx};
}

struct Extremum {
    double value = kInf;
    double tau = 0.0;
};

// Minimum of f over [lo, hi]: n + 1 equally spaced samples, then Brent on the brackets of the
// lowest sampled local minima.
template <typename F>
Extremum sampledMinimum(F&& f, double lo, double hi, int n)
{
    Extremum best;
    if (!(hi > lo)) {
        best.value = f(lo);
        best.tau = lo;
        return best;
    }
    n = std::max(n, 2);
    std::vector<double> fs(static_cast<std::size_t>(n) + 1);
    auto tauAt = [&](int k) { return k == n ? hi : lo + (hi - lo) * k / n; };
    for (int k = 0; k <= n; ++k) {
        fs[static_cast<std::size_t>(k)] = f(tauAt(k));
        if (fs[static_cast<std::size_t>(k)] < best.value)
            best = {fs[static_cast<std::size_t>(k)], tauAt(k)};
    }
    std::vector<int> candidates;
    for (int k = 0; k <= n; ++k) {
        const double fk = fs[static_cast<std::size_t>(k)];
        if ((k == 0 || fk <= fs[static_cast<std::size_t>(k - 1)]) && (k == n || fk <= fs[static_cast<std::size_t>(k + 1)]))
            candidates.push_back(k);
    }
    std::sort(candidates.begin(), candidates.end(),
              [&](int i, int j) { return fs[static_cast<std::size_t>(i)] < fs[static_cast<std::size_t>(j)]; });
    if (candidates.size() > kMaxRefinements)
        candidates.resize(kMaxRefinements);
    for (int k : candidates) {
        const auto [x, fx] = brentMinimize(f, tauAt(std::max(k - 1, 0)), tauAt(std::min(k + 1, n)));
        if (fx < best.value)
            best = {fx, x};
    }
    return best;
}

// Real roots in (0, T) of A t^2 + B t + C, by the cancellation-free formula.
std::vector<double> quadraticRootsIn(double A, double B, double C, double T)
{
    std::vector<double> roots;
    auto keep = [&](double r) {
        if (std::isfinite(r) && r > 0.0 && r < T)
            roots.push_back(r);
    };
    if (A == 0.0) {
        if (B != 0.0)
            keep(-C / B);
        return roots;
    }
    const double disc = B * B - 4.0 * A * C;
    if (disc < 0.0)
        return roots;
    const double q = -0.5 * (B + std::copysign(std::sqrt(disc), B));
    keep(q / A);
    if (q != 0.0)
        keep(C / q);
    return roots;
}

QString cm(double m) { return QString::number(m * 100.0, 'f', 1) + QStringLiteral(" cm"); }
QString metres(double m) { return QString::number(m, 'f', 2) + QStringLiteral(" m"); }
QString atTime(double t) { return QStringLiteral("t = %1 s").arg(t, 0, 'f', 1); }
// Rounded to the printed centimetre first, so that -0.001 reads "0.00", not "-0.00".
double centimetres(double v) { return std::round(v * 100.0) / 100.0 + 0.0; }
QString where(const Eigen::Vector2d& p)
{
    return QStringLiteral("(x = %1 m, y = %2 m)").arg(centimetres(p.x()), 0, 'f', 2).arg(centimetres(p.y()), 0, 'f', 2);
}

struct Interval {
    double lo, hi;
};

class Checker {
public:
    Checker(const PlannedPath& path, const FieldModel& field, const VehicleFootprint& vehicle,
            const PathCheckOptions& options)
        : path_(path), field_(field), vehicle_(vehicle), options_(options)
    {
        const auto& segs = path.spline.segments();
        cubics_.reserve(segs.size());
        t0_.reserve(segs.size() + 1);
        s0_.reserve(segs.size() + 1);
        t0_.push_back(0.0);
        s0_.push_back(0.0);
        for (const SplineSegment& s : segs) {
            cubics_.emplace_back(s);
            const Cubic& c = cubics_.back();
            const double len = integrate([&](double tau) { return c.speed(tau); }, 0.0, c.T, 32);
            lengths_.push_back(len);
            t0_.push_back(t0_.back() + c.T);
            s0_.push_back(s0_.back() + len);
        }
    }

    PathReport run()
    {
        report_.vehicleMinRadiusM = vehicle_.physicalMinRadius();
        report_.rmM = field_.params().rm;
        checkRows();
        checkRadius();
        checkWheels();
        checkHeadland();
        return std::move(report_);
    }

private:
    [[nodiscard]] int samples(std::size_t i, double fraction = 1.0) const
    {
        const double byLength = std::ceil(fraction * lengths_[i] / options_.sampleSpacingM);
        return std::max({2, options_.minSamplesPerSegment, static_cast<int>(std::min(byLength, 1e7))});
    }

    [[nodiscard]] bool isRow(std::size_t i) const { return path_.roles[i] == SegmentRole::Row; }
    [[nodiscard]] const Row& rowOf(std::size_t i) const
    {
        return field_.rows()[static_cast<std::size_t>(path_.segmentRow[i])];
    }

    void add(PathFinding::Severity sev, PathFinding::Kind kind, QString message, double t, Eigen::Vector2d p)
    {
        report_.findings.push_back(PathFinding{sev, kind, std::move(message), t, std::move(p)});
    }

    // Row deviation: the lateral distance from the row's straight line, n . (p(tau) - start), is a
    // cubic in tau, so its extrema over a segment are at the ends or at the real roots of its
    // derivative, a quadratic. Exact.
    void checkRows()
    {
        std::vector<RowDeviation> perRow(field_.rows().size());
        std::vector<bool> seen(field_.rows().size(), false);
        for (std::size_t i = 0; i < cubics_.size(); ++i) {
            if (!isRow(i))
                continue;
            const Cubic& c = cubics_[i];
            const Row& row = rowOf(i);
            const Eigen::Vector2d n = leftNormal((row.end - row.start).normalized());
            const double e0 = n.dot(c.a - row.start), e1 = n.dot(c.b), e2 = n.dot(c.c), e3 = n.dot(c.d);
            auto lateral = [&](double tau) { return e0 + tau * (e1 + tau * (e2 + tau * e3)); };
            std::vector<double> taus = quadraticRootsIn(3.0 * e3, 2.0 * e2, e1, c.T);
            taus.push_back(0.0);
            taus.push_back(c.T);
            const auto r = static_cast<std::size_t>(path_.segmentRow[i]);
            RowDeviation& dev = perRow[r];
            if (!seen[r]) {
                seen[r] = true;
                dev = RowDeviation{static_cast<int>(r), -1.0, t0_[i]};
            }
            for (double tau : taus) {
                const double off = std::abs(lateral(tau));
                if (off > dev.maxM)
                    dev = RowDeviation{static_cast<int>(r), off, t0_[i] + tau};
            }
        }
        for (std::size_t r = 0; r < perRow.size(); ++r) {
            if (!seen[r])
                continue;
            const RowDeviation& dev = perRow[r];
            report_.rows.push_back(dev);
            report_.rowDeviationMaxM = std::max(report_.rowDeviationMaxM, dev.maxM);
            if (dev.maxM > options_.rowDeviationToleranceM) {
                const Eigen::Vector2d p = path_.spline.segments().empty() ? Eigen::Vector2d::Zero() : position(dev.tS);
                add(PathFinding::Severity::Warning, PathFinding::Kind::RowDeviation,
                    QCoreApplication::translate(
                        "sp::PathCheck", "Row %1 bulges %2 off its straight centre line at %3 %4; the tolerance is %5.")
                        .arg(r + 1)
                        .arg(cm(dev.maxM), atTime(dev.tS), where(p), cm(options_.rowDeviationToleranceM)),
                    dev.tS, p);
            }
        }
    }

    [[nodiscard]] std::size_t segmentAtTime(double t) const
    {
        const auto it = std::upper_bound(t0_.begin() + 1, t0_.end() - 1, t);
        return static_cast<std::size_t>(it - (t0_.begin() + 1));
    }
    [[nodiscard]] Eigen::Vector2d position(double t) const
    {
        const std::size_t i = segmentAtTime(t);
        return cubics_[i].pos(std::clamp(t - t0_[i], 0.0, cubics_[i].T));
    }

    // Global time at which the path has covered arc length s (clamped to the path).
    [[nodiscard]] double timeAtArcLength(double s) const
    {
        if (s <= 0.0)
            return 0.0;
        if (s >= s0_.back())
            return t0_.back();
        const std::size_t i =
            std::min(static_cast<std::size_t>(std::upper_bound(s0_.begin(), s0_.end(), s) - s0_.begin()) - 1,
                     cubics_.size() - 1);
        const Cubic& c = cubics_[i];
        double lo = 0.0, hi = c.T;
        for (int iter = 0; iter < 200 && hi - lo > kCrossingToleranceS; ++iter) {
            const double mid = 0.5 * (lo + hi);
            const double len = integrate([&](double tau) { return c.speed(tau); }, 0.0, mid, 8);
            (s0_[i] + len < s ? lo : hi) = mid;
        }
        return t0_[i] + 0.5 * (lo + hi);
    }

    // The radius check leaves out restEndExclusionM of arc on either side of every knot where the
    // path is at rest (docs/field-and-checks.md, "Rest ends"): those time intervals, globally, and
    // then the kept pieces of segment i in its local time.
    [[nodiscard]] std::vector<Interval> restExclusions() const
    {
        std::vector<Interval> excluded;
        for (std::size_t k = 0; k <= cubics_.size(); ++k) {
            const double v = k < cubics_.size() ? cubics_[k].speed(0.0) : cubics_.back().speed(cubics_.back().T);
            if (v > kRestSpeedMps)
                continue;
            excluded.push_back({timeAtArcLength(s0_[k] - options_.restEndExclusionM),
                                timeAtArcLength(s0_[k] + options_.restEndExclusionM)});
        }
        return excluded;
    }

    [[nodiscard]] std::vector<Interval> radiusDomain(std::size_t i, const std::vector<Interval>& excluded) const
    {
        std::vector<Interval> kept{{t0_[i], t0_[i + 1]}};
        for (const Interval& e : excluded) {
            std::vector<Interval> next;
            for (const Interval& k : kept) {
                if (e.hi <= k.lo || e.lo >= k.hi) {
                    next.push_back(k);
                    continue;
                }
                if (e.lo > k.lo)
                    next.push_back({k.lo, e.lo});
                if (e.hi < k.hi)
                    next.push_back({e.hi, k.hi});
            }
            kept = std::move(next);
        }
        for (Interval& k : kept)
            k = {std::max(0.0, k.lo - t0_[i]), std::min(cubics_[i].T, k.hi - t0_[i])};
        return kept;
    }

    // Minimum radius of curvature: max |kappa| by dense sampling and Brent refinement.
    void checkRadius()
    {
        double bestKappa = 0.0;
        double bestT = 0.0;
        const std::vector<Interval> excluded = restExclusions();
        for (std::size_t i = 0; i < cubics_.size(); ++i) {
            const Cubic& c = cubics_[i];
            for (const Interval& piece : radiusDomain(i, excluded)) {
                const int n = samples(i, (piece.hi - piece.lo) / c.T);
                const Extremum e =
                    sampledMinimum([&](double tau) { return -std::abs(c.curvature(tau)); }, piece.lo, piece.hi, n);
                if (-e.value > bestKappa) {
                    bestKappa = -e.value;
                    bestT = t0_[i] + e.tau;
                }
            }
        }
        report_.minRadiusM = bestKappa > 0.0 ? 1.0 / bestKappa : kInf;
        report_.minRadiusTS = bestT;
        if (!std::isfinite(report_.minRadiusM))
            return;
        const Eigen::Vector2d p = position(bestT);
        const double r = report_.minRadiusM;
        if (r < report_.vehicleMinRadiusM)
            add(PathFinding::Severity::Error, PathFinding::Kind::RadiusBelowPhysical,
                QCoreApplication::translate("sp::PathCheck",
                                            "The path turns with a radius of %1 at %2 %3, tighter than the vehicle "
                                            "can turn: its physical minimum radius is %4 with a steering limit of %5 "
                                            "degrees.")
                    .arg(metres(r), atTime(bestT), where(p), metres(report_.vehicleMinRadiusM))
                    .arg(vehicle_.steerLimitRad * 180.0 / std::numbers::pi, 0, 'f', 1),
                bestT, p);
        if (r < report_.rmM)
            add(PathFinding::Severity::Warning, PathFinding::Kind::RadiusBelowRm,
                QCoreApplication::translate("sp::PathCheck",
                                            "The path turns with a radius of %1 at %2 %3, tighter than the planning "
                                            "turn radius r_m = %4.")
                    .arg(metres(r), atTime(bestT), where(p), metres(report_.rmM)),
                bestT, p);
    }

    // Wheel tracks: the path offset by +-w/2 along its left normal (the paper's w_dl, w_dr), and
    // the four wheels themselves, +-L/2 ahead and behind: where the body turns off the row's
    // direction (the global spline bends the row ends), the rear wheels cut inside the centre's
    // tracks, so only the wheels tell whether the crop is driven over (docs/field-and-checks.md).
    void checkWheels()
    {
        const double half = vehicle_.track / 2.0;
        const double axle = vehicle_.wheelbase / 2.0;
        const double tyreHalf = vehicle_.tyreWidth / 2.0;
        wheel(0.0, +half, tyreHalf, report_.left, QStringLiteral("left"), false);
        wheel(0.0, -half, tyreHalf, report_.right, QStringLiteral("right"), false);
        // The tracks' names never reach a message; the wheels' do, so those are translated.
        wheel(+axle, +half, tyreHalf, report_.frontLeft, QCoreApplication::translate("sp::PathCheck", "front-left"),
              true);
        wheel(+axle, -half, tyreHalf, report_.frontRight, QCoreApplication::translate("sp::PathCheck", "front-right"),
              true);
        wheel(-axle, +half, tyreHalf, report_.rearLeft, QCoreApplication::translate("sp::PathCheck", "rear-left"),
              true);
        wheel(-axle, -half, tyreHalf, report_.rearRight, QCoreApplication::translate("sp::PathCheck", "rear-right"),
              true);
        report_.minLaneMarginM = std::min({report_.left.minMarginM, report_.right.minMarginM, report_.frontLeft.minMarginM,
                                           report_.frontRight.minMarginM, report_.rearLeft.minMarginM,
                                           report_.rearRight.minMarginM});
        report_.wheelOnBedM =
            report_.frontLeft.onBedM + report_.frontRight.onBedM + report_.rearLeft.onBedM + report_.rearRight.onBedM;
    }

    void wheel(double lx, double ly, double tyreHalf, WheelTrackReport& out, const QString& name, bool isWheel)
    {
        // Lane margin on Row segments, READING-NOTES §3 (the paper's "> w_f" read as w_f/2).
        const double clear = field_.params().wf / 2.0 + tyreHalf;
        out.minMarginM = kInf;
        for (std::size_t i = 0; i < cubics_.size(); ++i) {
            if (!isRow(i))
                continue;
            const Cubic& c = cubics_[i];
            const Bed& bed = field_.beds()[static_cast<std::size_t>(path_.segmentRow[i])];
            const Extremum e = sampledMinimum(
                [&](double tau) {
                    // Only where the wheel runs alongside the bed: a front wheel past the bed's end
                    // (or a rear one before its start) is in the headland, with no crop beside it.
                    const Eigen::Vector2d q = c.bodyPoint(tau, lx, ly);
                    const double along = bed.along(q);
                    if (along < 0.0 || along > bed.length())
                        return kNotAlongside;
                    return std::abs(bed.lateralOffset(q)) - clear;
                }, 0.0, c.T,
                samples(i));
            if (e.value < kNotAlongside && e.value < out.minMarginM) {
                out.minMarginM = e.value;
                out.minMarginTS = t0_[i] + e.tau;
            }
        }

        // Length over any bed, whole path: samples, bisection at the bed-edge crossings, and
        // Gauss-Legendre arc length of the offset curve in between.
        out.onBedM = 0.0;
        double stretch = 0.0, stretchT = 0.0;
        int stretchBed = -1;
        double longest = 0.0, longestT = 0.0;
        int longestBed = -1;
        bool on = false;  // inside a stretch over a bed, which may run on across knots
        auto bedOf = [&](const Cubic& c, double tau) { return field_.bedAt(c.bodyPoint(tau, lx, ly), tyreHalf); };
        auto onBed = [&](const Cubic& c, double tau) { return bedOf(c, tau) >= 0; };
        // A stretch opens at t; the bed it starts on is read at tauOn, a sample known to be on it
        // (the crossing itself lies on the edge, where either answer is rounding).
        auto open = [&](double t, const Cubic& c, double tauOn) {
            on = true;
            stretch = 0.0;
            stretchT = t;
            stretchBed = bedOf(c, tauOn);
        };
        auto close = [&] {
            out.onBedM += stretch;
            if (stretch > longest) {
                longest = stretch;
                longestT = stretchT;
                longestBed = stretchBed;
            }
            on = false;
        };
        for (std::size_t i = 0; i < cubics_.size(); ++i) {
            const Cubic& c = cubics_[i];
            auto arc = [&](double lo, double hi) {
                return integrate([&](double tau) { return c.bodySpeed(tau, lx, ly); }, lo, hi, 2);
            };
            bool prev = onBed(c, 0.0);
            if (prev && !on)
                open(t0_[i], c, 0.0);
            else if (!prev && on)  // only by rounding at a knot: the path is continuous
                close();
            const int n = samples(i);
            double prevTau = 0.0;
            for (int k = 1; k <= n; ++k) {
                const double tau = k == n ? c.T : c.T * k / n;
                const bool cur = onBed(c, tau);
                if (cur == prev) {
                    if (cur)
                        stretch += arc(prevTau, tau);
                } else {
                    double lo = prevTau, hi = tau;
                    while (hi - lo > kCrossingToleranceS) {
                        const double mid = 0.5 * (lo + hi);
                        (onBed(c, mid) == prev ? lo : hi) = mid;
                    }
                    const double x = 0.5 * (lo + hi);
                    if (prev) {  // leaving a bed
                        stretch += arc(prevTau, x);
                        close();
                    } else {  // entering one
                        open(t0_[i] + x, c, tau);
                        stretch += arc(x, tau);
                    }
                }
                prev = cur;
                prevTau = tau;
            }
        }
        if (on)
            close();
        if (isWheel && out.onBedM > 0.0) {
            const std::size_t i = segmentAtTime(longestT);
            const double tau = std::clamp(longestT - t0_[i], 0.0, cubics_[i].T);
            const Eigen::Vector2d p = cubics_[i].bodyPoint(tau, lx, ly);
            const QString bedName = longestBed >= 0
                                        ? QCoreApplication::translate("sp::PathCheck", "row %1's bed").arg(longestBed + 1)
                                        : QCoreApplication::translate("sp::PathCheck", "a bed");
            add(PathFinding::Severity::Error, PathFinding::Kind::WheelOnBed,
                QCoreApplication::translate("sp::PathCheck",
                                            "The %1 wheel runs over beds for %2 in all; the longest stretch, %3, "
                                            "starts on %4 at %5 %6.")
                    .arg(name, metres(out.onBedM), metres(longest), bedName, atTime(longestT), where(p)),
                longestT, p);
        }
    }

    // Headland: on Turn segments every corner of the footprint rectangle must lie inside the
    // field boundary.
    void checkHeadland()
    {
        const double halfL = vehicle_.bodyLength / 2.0;
        const double halfW = (vehicle_.track + vehicle_.tyreWidth) / 2.0;
        auto corners = [&](const Cubic& c, double tau) {
            const Eigen::Vector2d p = c.pos(tau), u = c.tangent(tau), n = leftNormal(u);
            return std::array<Eigen::Vector2d, 4>{p + halfL * u + halfW * n, p + halfL * u - halfW * n,
                                                  p - halfL * u + halfW * n, p - halfL * u - halfW * n};
        };
        auto clearance = [&](const Cubic& c, double tau) {
            double m = kInf;
            for (const Eigen::Vector2d& q : corners(c, tau))
                m = std::min(m, field_.boundaryClearance(q));
            return m;
        };
        report_.headlandWorstM = kInf;
        double worstT = 0.0;
        std::size_t worstSeg = 0;
        double worstTau = 0.0;
        for (std::size_t i = 0; i < cubics_.size(); ++i) {
            if (isRow(i))
                continue;
            const Cubic& c = cubics_[i];
            const Extremum e = sampledMinimum([&](double tau) { return clearance(c, tau); }, 0.0, c.T, samples(i));
            if (e.value < report_.headlandWorstM) {
                report_.headlandWorstM = e.value;
                worstT = t0_[i] + e.tau;
                worstSeg = i;
                worstTau = e.tau;
            }
        }
        report_.headlandOk = !(report_.headlandWorstM < 0.0);
        if (report_.headlandOk)
            return;
        // Translated here, not once in a static: the translator is installed after start-up.
        static constexpr std::array<const char*, 4> names = {
            QT_TRANSLATE_NOOP("sp::PathCheck", "front left"), QT_TRANSLATE_NOOP("sp::PathCheck", "front right"),
            QT_TRANSLATE_NOOP("sp::PathCheck", "rear left"), QT_TRANSLATE_NOOP("sp::PathCheck", "rear right")};
        const auto cs = corners(cubics_[worstSeg], worstTau);
        std::size_t worstCorner = 0;
        for (std::size_t k = 1; k < cs.size(); ++k)
            if (field_.boundaryClearance(cs[k]) < field_.boundaryClearance(cs[worstCorner]))
                worstCorner = k;
        add(PathFinding::Severity::Error, PathFinding::Kind::OutsideHeadland,
            QCoreApplication::translate("sp::PathCheck",
                                        "During the turn after row %1 the robot's %2 corner leaves the field by %3 "
                                        "at %4 %5.")
                .arg(path_.segmentRow[worstSeg] + 1)
                .arg(QCoreApplication::translate("sp::PathCheck", names[worstCorner]), metres(-report_.headlandWorstM),
                     atTime(worstT), where(cs[worstCorner])),
            worstT, cs[worstCorner]);
    }

    const PlannedPath& path_;
    const FieldModel& field_;
    const VehicleFootprint& vehicle_;
    const PathCheckOptions& options_;
    std::vector<Cubic> cubics_;
    std::vector<double> lengths_;  // arc length of each segment, m
    std::vector<double> t0_;       // start time of each segment, and the end time, s
    std::vector<double> s0_;       // arc length at each knot, m
    PathReport report_;
};

void requireConsistent(const PlannedPath& path, const FieldModel& field)
{
    const std::size_t n = path.spline.segmentCount();
    if (path.roles.size() != n || path.segmentRow.size() != n)
        throw std::invalid_argument("checkPath: the path has " + std::to_string(n) + " spline segments but " +
                                    std::to_string(path.roles.size()) + " roles and " +
                                    std::to_string(path.segmentRow.size()) + " segment rows");
    for (std::size_t i = 0; i < n; ++i)
        if (path.segmentRow[i] < 0 || static_cast<std::size_t>(path.segmentRow[i]) >= field.rows().size())
            throw std::invalid_argument("checkPath: segment " + std::to_string(i) + " refers to row " +
                                        std::to_string(path.segmentRow[i]) + " but the field has " +
                                        std::to_string(field.rows().size()) + " rows");
}

}  // namespace

bool PathReport::hasErrors() const
{
    return std::any_of(findings.begin(), findings.end(),
                       [](const PathFinding& f) { return f.severity == PathFinding::Severity::Error; });
}

PathReport checkPath(const PlannedPath& path, const FieldModel& field, const VehicleFootprint& vehicle,
                     const PathCheckOptions& options)
{
    requireConsistent(path, field);
    if (path.spline.segmentCount() == 0) {
        PathReport empty;
        empty.minRadiusM = kInf;
        empty.left.minMarginM = empty.right.minMarginM = empty.minLaneMarginM = kInf;
        empty.headlandWorstM = kInf;
        empty.vehicleMinRadiusM = vehicle.physicalMinRadius();
        empty.rmM = field.params().rm;
        return empty;
    }
    return Checker(path, field, vehicle, options).run();
}

}  // namespace sp
