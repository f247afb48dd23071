#include "plan/path_check.h"

#include "plan/exact_key.h"

#include <QCoreApplication>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <numeric>
#include <numbers>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <utility>

namespace sp {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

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

// A Row segment runs parallel to its bed when the non-constant part of its lateral offset moves
// it by no more than this over the segment, m (rounding: the straight-rows style puts the knots on
// the centre line, and the spline through them leaves it by ~1e-13 m).
constexpr double kParallelToleranceM = 1e-9;

// The bounds of the certificates are computed in floating point: widened by this relative amount
// (far above the rounding of the few operations behind them).
constexpr double kBoundSlack = 1e-9;

// The boundary near a turn enters a piece's cache key to this resolution, m (pieceKey).
constexpr double kBoundaryKeyQuantumM = 1e-6;

// Turn segments grouped for one index query: at most this many, spanning at most this diagonal (m).
constexpr std::size_t kGroupSegments = 64;
constexpr double kGroupDiagonalM = 25.0;

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }
Eigen::Vector2d leftNormal(const Eigen::Vector2d& u) { return {-u.y(), u.x()}; }

// Real roots in (0, T) of A t^2 + B t + C, by the cancellation-free formula; returns their count.
int quadraticRoots(double A, double B, double C, double T, std::array<double, 2>& out)
{
    int k = 0;
    auto keep = [&](double r) {
        if (std::isfinite(r) && r > 0.0 && r < T)
            out[static_cast<std::size_t>(k++)] = r;
    };
    if (A == 0.0) {
        if (B != 0.0)
            keep(-C / B);
        return k;
    }
    const double disc = B * B - 4.0 * A * C;
    if (disc < 0.0)
        return k;
    const double q = -0.5 * (B + std::copysign(std::sqrt(disc), B));
    keep(q / A);
    if (q != 0.0)
        keep(C / q);
    return k;
}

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
    // READING-NOTES §5). lx = 0 gives the path offset sideways by ly. On a reverse segment the body
    // heads against the tangent: callers pass (-lx, -ly) there.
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

    // The footprint's corners at tau (front left, front right, rear left, rear right), the body
    // heading sigma times the tangent (sigma = -1 driven backwards), halfL ahead and halfW aside.
    [[nodiscard]] std::array<Eigen::Vector2d, 4> corners(double tau, double sigma, double halfL, double halfW) const
    {
        const Eigen::Vector2d p = pos(tau), u = sigma * tangent(tau), n = leftNormal(u);
        return {p + halfL * u + halfW * n, p + halfL * u - halfW * n, p - halfL * u + halfW * n, p - halfL * u - halfW * n};
    }

    // How far the segment can move along the unit vector n from its start: a bound on
    // |n . (p(tau) - p(0))| over [0, T] (a segment parallel to a bed moves below kParallelToleranceM).
    [[nodiscard]] double motionAlong(const Eigen::Vector2d& n) const
    {
        return std::abs(n.dot(b)) * T + std::abs(n.dot(c)) * T * T + std::abs(n.dot(d)) * T * T * T;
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

// Minimum over [lo, hi] on the grid of n + 1 equally spaced samples, then Brent on the brackets of
// the lowest sampled local minima. probe(tau) samples (a struct whose member `value` is minimised,
// with whatever else the bound needs); value(tau) is the value alone, for Brent.
//
// Certified sparse sampling: lower(a, b, sample(a), sample(b)) is a lower bound of the value over
// [a, b] (a Lipschitz bound, for example); an interval between grid samples whose bound is not below
// `bound` (a value already reached elsewhere) cannot hold a new minimum and is left out, any other is
// split at its middle sample. A bound of -infinity samples every grid point (plain dense sampling).
// The result is {infinity} when every sample was proven no lower than `bound` and none was.
template <typename P, typename V, typename B>
Extremum boundedMinimum(P&& probe, V&& value, B&& lower, double lo, double hi, int n, double bound)
{
    using Sample = std::decay_t<decltype(probe(lo))>;
    Extremum best;
    if (!(hi > lo)) {
        best.value = value(lo);
        best.tau = lo;
        return best;
    }
    n = std::max(n, 2);
    // The grid points sampled with their values; each is sampled once (the bisection's middles are
    // new points), and its sample is carried with the intervals it bounds, not kept for the grid.
    std::vector<std::pair<int, double>> probed;
    auto tauAt = [&](int k) { return k == n ? hi : lo + (hi - lo) * k / n; };
    auto sampleAt = [&](int k) {
        Sample s = probe(tauAt(k));
        probed.emplace_back(k, s.value);
        if (s.value < best.value || (s.value == best.value && tauAt(k) < best.tau))
            best = {s.value, tauAt(k)};
        return s;
    };
    struct Range {
        int k0, k1;
        Sample s0, s1;
    };
    std::vector<Range> stack;
    {
        Sample first = sampleAt(0);
        stack.push_back({0, n, std::move(first), sampleAt(n)});
    }
    while (!stack.empty()) {
        Range r = std::move(stack.back());
        stack.pop_back();
        if (r.k1 - r.k0 <= 1)
            continue;
        if (lower(tauAt(r.k0), tauAt(r.k1), r.s0, r.s1) >= std::min(bound, best.value))
            continue;
        const int mid = r.k0 + (r.k1 - r.k0) / 2;
        Sample m = sampleAt(mid);
        stack.push_back({mid, r.k1, m, std::move(r.s1)});
        stack.push_back({r.k0, mid, std::move(r.s0), std::move(m)});
    }
    std::sort(probed.begin(), probed.end());
    std::vector<std::pair<int, double>> candidates;  // (grid index, value)
    for (std::size_t j = 0; j < probed.size(); ++j) {
        const auto [k, fk] = probed[j];
        // A neighbour left out was proven no lower than the bound.
        const bool belowLeft = k == 0 || j == 0 || probed[j - 1].first != k - 1 || fk <= probed[j - 1].second;
        const bool belowRight =
            k == n || j + 1 == probed.size() || probed[j + 1].first != k + 1 || fk <= probed[j + 1].second;
        if (belowLeft && belowRight && fk < bound)
            candidates.emplace_back(k, fk);
    }
    std::stable_sort(candidates.begin(), candidates.end(), [](const auto& x, const auto& y) { return x.second < y.second; });
    if (candidates.size() > kMaxRefinements)
        candidates.resize(kMaxRefinements);
    for (const auto& [k, fk] : candidates) {
        const auto [x, fx] = brentMinimize(value, tauAt(std::max(k - 1, 0)), tauAt(std::min(k + 1, n)));
        if (fx < best.value)
            best = {fx, x};
    }
    return best;
}

// Dense sampling (every grid point) then Brent, as boundedMinimum without a bound.
template <typename F>
Extremum sampledMinimum(F&& f, double lo, double hi, int n)
{
    struct Value {
        double value;
    };
    return boundedMinimum([&](double tau) { return Value{f(tau)}; }, f,
                          [](double, double, const Value&, const Value&) { return -kInf; }, lo, hi, n, kInf);
}

// --- Polynomials on [0, 1]: Bernstein bounds and roots ---------------------------------------------

template <std::size_t N>
using Poly = std::array<double, N>;  // monomial or Bernstein coefficients, degree N - 1

constexpr double binomial(std::size_t n, std::size_t k)
{
    double r = 1.0;
    for (std::size_t i = 1; i <= k; ++i)
        r = r * static_cast<double>(n - k + i) / static_cast<double>(i);
    return r;
}

// Bernstein coefficients on [0, 1] of sum m_j x^j: beta_k = sum_{j <= k} C(k, j) / C(n, j) m_j. The
// polynomial lies between the smallest and the largest of them (they are weights of a partition
// of unity), and has no more roots in (0, 1) than they have sign changes.
template <std::size_t N>
constexpr std::array<Poly<N>, N> bernsteinMatrix()
{
    std::array<Poly<N>, N> m{};
    for (std::size_t k = 0; k < N; ++k)
        for (std::size_t j = 0; j <= k; ++j)
            m[k][j] = binomial(k, j) / binomial(N - 1, j);
    return m;
}

template <std::size_t N>
Poly<N> toBernstein(const Poly<N>& m)
{
    static constexpr std::array<Poly<N>, N> matrix = bernsteinMatrix<N>();
    Poly<N> b{};
    for (std::size_t k = 0; k < N; ++k)
        for (std::size_t j = 0; j <= k; ++j)
            b[k] += matrix[k][j] * m[j];
    return b;
}

template <std::size_t N>
double horner(const Poly<N>& m, double x)
{
    double v = 0.0;
    for (std::size_t k = N; k-- > 0;)
        v = v * x + m[k];
    return v;
}

// de Casteljau: the Bernstein coefficients of the two halves [0, 1/2] and [1/2, 1].
template <std::size_t N>
std::pair<Poly<N>, Poly<N>> splitHalf(Poly<N> b)
{
    Poly<N> left{}, right{};
    for (std::size_t level = 0; level < N; ++level) {
        left[level] = b[0];
        right[N - 1 - level] = b[N - 1 - level];
        for (std::size_t k = 0; k + 1 < N - level; ++k)
            b[k] = 0.5 * (b[k] + b[k + 1]);
    }
    return {left, right};
}

template <std::size_t N>
int signChanges(const Poly<N>& b)
{
    int changes = 0;
    double prev = 0.0;
    for (double v : b) {
        if (v == 0.0)
            continue;
        if (prev != 0.0 && (v > 0.0) != (prev > 0.0))
            ++changes;
        prev = v;
    }
    return changes;
}

// The root in (x0, x1) of the monomial polynomial m, given opposite signs s0, s1 at the ends
// (Illinois regula falsi, bisection when it stalls).
template <std::size_t N>
double bracketedRoot(const Poly<N>& m, double x0, double x1, double f0, double f1)
{
    int side = 0;
    for (int iter = 0; iter < 100 && x1 - x0 > 1e-15 * std::max(1.0, std::abs(x0)); ++iter) {
        double x = (x0 * f1 - x1 * f0) / (f1 - f0);
        if (!(x > x0 && x < x1))
            x = 0.5 * (x0 + x1);
        const double fx = horner(m, x);
        if (fx == 0.0)
            return x;
        if ((fx > 0.0) == (f1 > 0.0)) {
            x1 = x, f1 = fx;
            if (side == -1)
                f0 *= 0.5;
            side = -1;
        } else {
            x0 = x, f0 = fx;
            if (side == 1)
                f1 *= 0.5;
            side = 1;
        }
    }
    return 0.5 * (x0 + x1);
}

// Roots in (x0, x1) of the polynomial with Bernstein coefficients b there (monomial m on [0, 1]):
// subdivision until each piece has none or one sign change; at most `budget` splits, after which a
// piece's middle stands for its roots.
template <std::size_t N>
void isolateRoots(const Poly<N>& b, const Poly<N>& m, double x0, double x1, int& budget, std::vector<double>& roots)
{
    const int changes = signChanges(b);
    if (changes == 0)
        return;
    if (changes == 1 && b.front() != 0.0 && b.back() != 0.0 && (b.front() > 0.0) != (b.back() > 0.0)) {
        roots.push_back(bracketedRoot(m, x0, x1, b.front(), b.back()));
        return;
    }
    if (budget <= 0 || x1 - x0 < 1e-12) {
        roots.push_back(0.5 * (x0 + x1));
        return;
    }
    --budget;
    const auto [left, right] = splitHalf(b);
    const double mid = 0.5 * (x0 + x1);
    isolateRoots(left, m, x0, mid, budget, roots);
    isolateRoots(right, m, mid, x1, budget, roots);
}

// The cubic on [lo, lo + h] as a curve in x in [0, 1] (tau = lo + h x): with V = dp/dx and
// A = d^2p/dx^2, the polynomials N = V x A (degree 2) and D = |V|^2 (degree 4), monomial in x.
// Then |v| = sqrt(D) / h, the yaw rate kappa |v| = N / (D h) and the curvature kappa = N / D^(3/2).
struct CurvePolys {
    Poly<3> N{};
    Poly<5> D{};
};

CurvePolys curvePolys(const Cubic& c, double lo, double h)
{
    const Eigen::Vector2d V0 = h * c.vel(lo);
    const Eigen::Vector2d C1 = h * h * (c.c + 3.0 * lo * c.d);  // half the second derivative at lo
    const Eigen::Vector2d D1 = h * h * h * c.d;
    const Eigen::Vector2d W1 = 2.0 * C1, W2 = 3.0 * D1;  // V(x) = V0 + W1 x + W2 x^2
    CurvePolys p;
    p.N = {cross(V0, W1), 6.0 * cross(V0, D1), 6.0 * cross(C1, D1)};
    p.D = {V0.dot(V0), 2.0 * V0.dot(W1), W1.dot(W1) + 2.0 * V0.dot(W2), 2.0 * W1.dot(W2), W2.dot(W2)};
    return p;
}

// Largest |kappa| over tau in [lo, hi] (no rest inside) and where: the ends and the roots of the
// derivative of kappa^2 = N^2 / D^3, i.e. of P = 2 N' D - 3 N D' (degree 5). Exact to rounding.
Extremum maxAbsCurvature(const Cubic& c, double lo, double hi)
{
    const double h = hi - lo;
    Extremum best{std::abs(c.curvature(lo)), lo};
    if (!(h > 0.0))
        return best;
    if (const double k = std::abs(c.curvature(hi)); k > best.value)
        best = {k, hi};
    const CurvePolys q = curvePolys(c, lo, h);
    const Poly<2> dN = {q.N[1], 2.0 * q.N[2]};
    const Poly<4> dD = {q.D[1], 2.0 * q.D[2], 3.0 * q.D[3], 4.0 * q.D[4]};
    Poly<6> P{}, scale{};
    for (std::size_t i = 0; i < 2; ++i)
        for (std::size_t j = 0; j < 5; ++j) {
            P[i + j] += 2.0 * dN[i] * q.D[j];
            scale[i + j] += std::abs(2.0 * dN[i] * q.D[j]);
        }
    for (std::size_t i = 0; i < 3; ++i)
        for (std::size_t j = 0; j < 4; ++j) {
            P[i + j] -= 3.0 * q.N[i] * dD[j];
            scale[i + j] += std::abs(3.0 * q.N[i] * dD[j]);
        }
    // Where P is rounding noise (kappa constant to rounding, e.g. a straight line), the ends do.
    const Poly<6> bP = toBernstein(P);
    double pMax = 0.0, sMax = 0.0;
    for (std::size_t k = 0; k < 6; ++k) {
        pMax = std::max(pMax, std::abs(bP[k]));
        sMax = std::max(sMax, scale[k]);
    }
    if (pMax <= 1e-12 * sMax)
        return best;
    std::vector<double> roots;
    int budget = 32;
    isolateRoots(bP, P, 0.0, 1.0, budget, roots);
    for (double x : roots) {
        const double tau = lo + h * x;
        const double k = std::abs(c.curvature(tau));
        if (k > best.value)
            best = {k, tau};
    }
    return best;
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

// A bed in the form the wheel checks test it, with the same arithmetic as Bed::contains.
struct BedFrame {
    Eigen::Vector2d start, u;
    double length = 0.0, width = 0.0;

    explicit BedFrame(const Bed& b) : start(b.start), u((b.end - b.start).normalized()), length(b.length()), width(b.width) {}

    [[nodiscard]] bool contains(const Eigen::Vector2d& p, double margin) const
    {
        const Eigen::Vector2d q = p - start;
        const double s = u.dot(q);
        return std::abs(cross(u, q)) < width / 2.0 + margin && s >= 0.0 && s <= length;
    }
    // Distance from p to the bed rectangle widened sideways by margin (negative inside); 1-Lipschitz.
    [[nodiscard]] double distance(const Eigen::Vector2d& p, double margin) const
    {
        const Eigen::Vector2d q = p - start;
        const double s = u.dot(q);
        const double along = std::max(-s, s - length);
        const double across = std::abs(cross(u, q)) - (width / 2.0 + margin);
        if (along <= 0.0 && across <= 0.0)
            return std::max(along, across);
        const double a = std::max(along, 0.0), b = std::max(across, 0.0);
        return std::sqrt(a * a + b * b);
    }
    // Exact overlap with a box of the rectangle widened by margin on all four sides.
    [[nodiscard]] bool meets(const Eigen::AlignedBox2d& box, double margin) const
    {
        const Eigen::Vector2d n = leftNormal(u);
        const double hu = length / 2.0 + margin, hn = width / 2.0 + margin;
        const Eigen::Vector2d d = box.center() - (start + 0.5 * length * u);
        const Eigen::Vector2d be = box.sizes() / 2.0;
        return std::abs(d.x()) <= be.x() + hu * std::abs(u.x()) + hn * std::abs(n.x()) &&
               std::abs(d.y()) <= be.y() + hu * std::abs(u.y()) + hn * std::abs(n.y()) &&
               std::abs(d.dot(u)) <= hu + be.x() * std::abs(u.x()) + be.y() * std::abs(u.y()) &&
               std::abs(d.dot(n)) <= hn + be.x() * std::abs(n.x()) + be.y() * std::abs(n.y());
    }
};

// What the checks need to know of one segment beyond its cubic.
struct SegmentInfo {
    Eigen::AlignedBox2d box;    // exact bounding box of the path point over the segment, m
    double speedMin = 0.0;      // bounds on |v| over the segment, m/s
    double speedMax = kInf;
    double yawMin = -kInf;      // bounds on the yaw rate kappa |v| over the segment, rad/s (infinite
    double yawMax = kInf;       // where it may stop)
    double yawRateMax = kInf;   // the larger of -yawMin and yawMax
    double kappaMax = kInf;     // bound on |kappa| over the segment, 1/m (infinite where it may stop)
    double sigma = 1.0;         // +1 driven forwards, -1 backwards (the body heads against the tangent)
    std::size_t group = 0;
    // Row segments parallel to their bed: a constant lateral offset, and monotone along the bed in
    // the direction of travel `travel` (+-1).
    bool parallel = false;
    double travel = 0.0;
};

// Bound on the speed of the body point (bx, by) (signed for the direction of driving) over a segment:
// |q'|^2 = (|v| - w by)^2 + (w bx)^2 (Cubic::bodySpeed) is convex in (|v|, w), so over the box of
// their ranges it is largest at one of the box's corners.
double pointSpeedMax(const SegmentInfo& s, double bx, double by)
{
    if (!std::isfinite(s.yawRateMax))
        return kInf;
    double m = 0.0;
    for (double v : {s.speedMin, s.speedMax})
        for (double w : {s.yawMin, s.yawMax})
            m = std::max(m, (v - w * by) * (v - w * by) + (w * bx) * (w * bx));
    return std::sqrt(m) * (1.0 + kBoundSlack);
}

// Consecutive segments of one role and row, searched in the field's indexes once.
struct Group {
    std::size_t first = 0, last = 0;  // [first, last)
    bool turn = false;
    Eigen::AlignedBox2d box;
    std::vector<int> beds;            // beds a wheel may reach, ascending
    std::optional<BoundaryPatch> patch;  // turns: the boundary near the footprint
};

// A wheel's stretches over the beds within one piece of the path (checkPath's pieces), which may
// run on across knots. The stretch the piece starts on (the head, which may go on from the piece
// before) and the one still open at its end (the tail, which may go on into the next) are kept
// apart from the stretches that begin and end inside it: mergeWheel joins them across pieces.
struct Stretches {
    bool on = false;
    double current = 0.0, currentT = 0.0;
    int currentBed = -1;
    bool knotSeen = false;  // the piece's first knot has been passed
    bool currentIsHead = false;

    bool headOn = false, headClosed = false;
    double headLength = 0.0;
    int headBed = -1;
    double total = 0.0;  // the stretches inside: their total length, and the longest of them
    double longest = 0.0, longestT = 0.0;
    int longestBed = -1;
    bool tailOn = false;
    double tailLength = 0.0, tailT = 0.0;
    int tailBed = -1;

    void open(double t, int bed)
    {
        on = true;
        current = 0.0;
        currentT = t;
        currentBed = bed;
        currentIsHead = false;
    }
    void close()
    {
        if (currentIsHead) {
            headClosed = true;
            headLength = current;
        } else {
            total += current;
            if (current > longest) {
                longest = current;
                longestT = currentT;
                longestBed = currentBed;
            }
        }
        on = currentIsHead = false;
    }
    // The state at a knot: a stretch open at the end of the last segment goes on if the wheel is
    // on a bed at the start of this one (it always is, but for rounding: the path is continuous).
    void atKnot(bool onBed, double t, int bed)
    {
        const bool first = !knotSeen;
        knotSeen = true;
        if (onBed && !on) {
            open(t, bed);
            if (first) {
                currentIsHead = headOn = true;
                headBed = bed;
            }
        } else if (!onBed && on) {
            close();
        }
    }
    // At the piece's end: the head or a tail still on a bed.
    void finish()
    {
        if (!on)
            return;
        if (currentIsHead) {
            headLength = current;
        } else {
            tailOn = true;
            tailLength = current;
            tailT = currentT;
            tailBed = currentBed;
        }
    }
};

// What the checks measured on one wheel track over a piece: its smallest lane margin and its
// stretches over beds. Times from the piece's start, s.
struct WheelMeasure {
    double minMarginM = kInf, minMarginT = 0.0;
    Stretches stretches;
};

// The best values found on the pieces before one (checkPath measures them in order): the smallest
// margin of each wheel track, the largest |kappa| (1/m) and the smallest headland clearance (m). A
// piece's searches leave out what provably cannot beat them, as one search over the whole path did.
struct Bounds {
    std::array<double, 6> margin{kInf, kInf, kInf, kInf, kInf, kInf};
    double kappa = 0.0;
    double headland = kInf;
};

// Everything the checks measure on one piece (times from its start, s): merged over the pieces
// into the PathReport, and kept by PathCheckCache. Each minimum (or maximum) is exact where it beats
// the prior bound it was searched with; otherwise the piece only proves that it does not.
struct PieceMeasure {
    Bounds prior;
    std::vector<RowDeviation> rows;  // the rows it drives, ascending
    double kappa = 0.0, kappaT = 0.0;  // largest |kappa| outside the rest exclusions (0: straight)
    std::array<WheelMeasure, 6> wheels;  // left, right, front-left, front-right, rear-left, rear-right
    double headlandM = kInf, headlandT = 0.0;  // smallest corner clearance on its turn segments
    std::size_t headlandSeg = 0;                // where: the piece's segment and its local time
    double headlandTau = 0.0;
    // Arc around a stop inside the piece that the radius check would leave out beyond the piece's
    // start or end, m: then the piece is checked together with its neighbour (checkPath).
    bool spillsBefore = false, spillsAfter = false;

    // Whether these measures hold under the bounds `now` of the pieces before: each value either
    // beat its prior (exact), or its prior is no weaker than now's (it proves the same or more).
    [[nodiscard]] bool holdsUnder(const Bounds& now) const
    {
        for (std::size_t w = 0; w < 6; ++w)
            if (!(wheels[w].minMarginM < prior.margin[w] || now.margin[w] <= prior.margin[w]))
                return false;
        return (kappa > prior.kappa || now.kappa >= prior.kappa) &&
               (headlandM < prior.headland || now.headland <= prior.headland);
    }
};

// The footprint's wheels and tracks: body offsets (m) ahead and left of the path point.
struct WheelSpot {
    double lx, ly;
    bool isWheel;
};
std::array<WheelSpot, 6> wheelSpots(const VehicleFootprint& v)
{
    const double half = v.track / 2.0, axle = v.wheelbase / 2.0;
    return {{{0.0, +half, false},
             {0.0, -half, false},
             {+axle, +half, true},
             {+axle, -half, true},
             {-axle, +half, true},
             {-axle, -half, true}}};
}

// What every piece's checks share: the path, the field with its beds in the checks' form, the
// vehicle and the options.
struct Shared {
    const PlannedPath& path;
    const FieldModel& field;
    const VehicleFootprint& vehicle;
    const PathCheckOptions& options;
    std::vector<BedFrame> beds;
};

// Measures one piece of the path, segments [first, last), in the piece's own time (from 0 at its
// start): the checks of checkPath without their findings, which are made from the merged measures.
class Checker {
public:
    Checker(const Shared& shared, std::size_t first, std::size_t last, const Bounds& prior)
        : path_(shared.path), field_(shared.field), vehicle_(shared.vehicle), options_(shared.options),
          segs_(std::span<const SplineSegment>(shared.path.spline.segments()).subspan(first, last - first)),
          first_(first), beds_(shared.beds), prior_(prior)
    {
        out_.prior = prior;
        t0_.reserve(segs_.size() + 1);
        t0_.push_back(0.0);
        for (const SplineSegment& s : segs_)
            t0_.push_back(t0_.back() + s.T);
        lengths_.assign(segs_.size(), kNaN);
        describeSegments();
        groupSegments();
    }

    PieceMeasure run()
    {
        checkRows();
        checkRadius();
        checkWheels();
        checkHeadland();
        return std::move(out_);
    }

private:
    [[nodiscard]] Cubic cubic(std::size_t i) const { return Cubic(segs_[i]); }

    [[nodiscard]] double length(std::size_t i) const
    {
        double& len = lengths_[i];
        if (std::isnan(len)) {
            const Cubic c = cubic(i);
            len = integrate([&](double tau) { return c.speed(tau); }, 0.0, c.T, 32);
        }
        return len;
    }

    [[nodiscard]] int samples(std::size_t i, double fraction = 1.0) const
    {
        // The grid is the minimum unless the piece is longer than that many spacings: a bound on its
        // length decides that without integrating it.
        const int fewest = std::max(2, options_.minSamplesPerSegment);
        if (std::ceil(fraction * info_[i].speedMax * segs_[i].T / options_.sampleSpacingM) <= fewest)
            return fewest;
        const double byLength = std::ceil(fraction * length(i) / options_.sampleSpacingM);
        return std::max({2, options_.minSamplesPerSegment, static_cast<int>(std::min(byLength, 1e7))});
    }

    [[nodiscard]] bool isRow(std::size_t i) const { return path_.roles[first_ + i] == SegmentRole::Row; }
    [[nodiscard]] int rowIndex(std::size_t i) const { return path_.segmentRow[first_ + i]; }
    [[nodiscard]] const Row& rowOf(std::size_t i) const { return field_.rows()[static_cast<std::size_t>(rowIndex(i))]; }

    // Bounding box, speed, yaw-rate and curvature bounds (Bernstein coefficients of N and D over the
    // segment, see CurvePolys), direction, and for Row segments whether they run parallel to the bed.
    void describeSegments()
    {
        info_.resize(segs_.size());
        for (std::size_t i = 0; i < segs_.size(); ++i) {
            const Cubic c = cubic(i);
            SegmentInfo& s = info_[i];
            s.sigma = path_.isReverse(first_ + i) ? -1.0 : 1.0;

            // The box of the Bezier control points, which holds the curve (convex hull property).
            const Eigen::Vector2d p1 = c.a + c.b * (c.T / 3.0);
            const Eigen::Vector2d p2 = p1 + (c.b + c.c * c.T) * (c.T / 3.0);
            s.box = Eigen::AlignedBox2d(c.a);
            s.box.extend(p1);
            s.box.extend(p2);
            s.box.extend(c.pos(c.T));

            if (c.T > 0.0) {
                const CurvePolys q = curvePolys(c, 0.0, c.T);
                const Poly<3> bN = toBernstein(q.N);
                const Poly<5> bD = toBernstein(q.D);
                const double nLo = std::min({bN[0], bN[1], bN[2]}), nHi = std::max({bN[0], bN[1], bN[2]});
                const double nMax = std::max(-nLo, nHi);
                const double dMin = *std::min_element(bD.begin(), bD.end());
                const double dMax = *std::max_element(bD.begin(), bD.end());
                const double slack = 1.0 + kBoundSlack;
                s.speedMax = std::sqrt(std::max(dMax, 0.0)) / c.T * slack;
                if (dMin > 0.0) {
                    s.speedMin = std::sqrt(dMin) / c.T / slack;
                    // N / D over N in [nLo, nHi], D in [dMin, dMax] (D > 0).
                    s.yawMin = (nLo < 0.0 ? nLo / dMin : nLo / dMax) / c.T;
                    s.yawMax = (nHi > 0.0 ? nHi / dMin : nHi / dMax) / c.T;
                    s.yawMin -= std::abs(s.yawMin) * kBoundSlack;
                    s.yawMax += std::abs(s.yawMax) * kBoundSlack;
                    s.yawRateMax = std::max(-s.yawMin, s.yawMax);
                    s.kappaMax = nMax / (dMin * std::sqrt(dMin)) * slack;
                }
            }

            if (!isRow(i))
                continue;
            const BedFrame& bed = beds_[static_cast<std::size_t>(rowIndex(i))];
            const Eigen::Vector2d u = bed.u, n = leftNormal(u);
            const bool constantLateral = c.motionAlong(n) <= kParallelToleranceM;
            // Along the bed it must keep one direction: s' has no root inside.
            const std::array<double, 4> along = {u.dot(c.a - bed.start), u.dot(c.b), u.dot(c.c), u.dot(c.d)};
            std::array<double, 2> roots{};
            const bool monotone = quadraticRoots(3.0 * along[3], 2.0 * along[2], along[1], c.T, roots) == 0;
            const double midSpeed = along[1] + c.T * (2.0 * along[2] + 1.5 * c.T * along[3]);  // s'(T/2)
            if (constantLateral && monotone && midSpeed != 0.0) {
                s.parallel = true;
                s.travel = midSpeed > 0.0 ? 1.0 : -1.0;
            }
        }
    }

    void groupSegments()
    {
        const double rWheel = std::hypot(vehicle_.wheelbase / 2.0, vehicle_.track / 2.0) + vehicle_.tyreWidth / 2.0;
        const double halfL = vehicle_.bodyLength / 2.0, halfW = (vehicle_.track + vehicle_.tyreWidth) / 2.0;
        const double rBody = std::hypot(halfL, halfW);
        for (std::size_t i = 0; i < segs_.size(); ++i) {
            const bool turn = !isRow(i);
            bool fresh = groups_.empty() || groups_.back().turn != turn ||
                         rowIndex(i) != rowIndex(groups_.back().first) ||
                         i - groups_.back().first >= kGroupSegments;
            if (!fresh && turn) {
                Eigen::AlignedBox2d grown = groups_.back().box;
                grown.extend(info_[i].box);
                fresh = grown.diagonal().norm() > kGroupDiagonalM;
            }
            if (fresh) {
                Group g;
                g.first = i;
                g.turn = turn;
                g.box = info_[i].box;
                groups_.push_back(std::move(g));
            } else {
                groups_.back().box.extend(info_[i].box);
            }
            groups_.back().last = i + 1;
            info_[i].group = groups_.size() - 1;
        }
        // Beds a wheel may reach, per group and then per segment (exact rectangle tests).
        segBedsBegin_.reserve(segs_.size() + 1);
        segBedsBegin_.push_back(0);
        for (Group& g : groups_) {
            g.beds = field_.bedsNear(g.box, rWheel);
            if (g.turn) {
                Eigen::AlignedBox2d window = g.box;
                window.extend(g.box.min() - Eigen::Vector2d(rBody, rBody));
                window.extend(g.box.max() + Eigen::Vector2d(rBody, rBody));
                g.patch = field_.boundaryNear(window, field_.params().wb + vehicle_.bodyLength);
            }
            for (std::size_t i = g.first; i < g.last; ++i) {
                for (int b : g.beds)
                    if (beds_[static_cast<std::size_t>(b)].meets(info_[i].box, rWheel))
                        segBeds_.push_back(b);
                segBedsBegin_.push_back(segBeds_.size());
            }
        }
    }

    [[nodiscard]] std::span<const int> bedsOf(std::size_t i) const
    {
        return std::span<const int>(segBeds_).subspan(segBedsBegin_[i], segBedsBegin_[i + 1] - segBedsBegin_[i]);
    }

    // Row deviation: the lateral distance from the row's straight line, n . (p(tau) - start), is a
    // cubic in tau, so its extrema over a segment are at the ends or at the real roots of its
    // derivative, a quadratic. Exact.
    void checkRows()
    {
        std::vector<RowDeviation>& perRow = out_.rows;  // a piece drives one row (or a few, merged)
        for (std::size_t i = 0; i < segs_.size(); ++i) {
            if (!isRow(i))
                continue;
            const Cubic c = cubic(i);
            const Row& row = rowOf(i);
            const Eigen::Vector2d n = leftNormal((row.end - row.start).normalized());
            const double e0 = n.dot(c.a - row.start), e1 = n.dot(c.b), e2 = n.dot(c.c), e3 = n.dot(c.d);
            auto lateral = [&](double tau) { return e0 + tau * (e1 + tau * (e2 + tau * e3)); };
            std::array<double, 4> taus{};
            std::array<double, 2> roots{};
            const int k = quadraticRoots(3.0 * e3, 2.0 * e2, e1, c.T, roots);
            std::size_t count = 0;
            for (int r = 0; r < k; ++r)
                taus[count++] = roots[static_cast<std::size_t>(r)];
            taus[count++] = 0.0;
            taus[count++] = c.T;
            const int r = rowIndex(i);
            auto it = std::find_if(perRow.begin(), perRow.end(), [&](const RowDeviation& d) { return d.row == r; });
            if (it == perRow.end())
                it = perRow.insert(perRow.end(), RowDeviation{r, -1.0, t0_[i]});
            for (std::size_t j = 0; j < count; ++j) {
                const double off = std::abs(lateral(taus[j]));
                if (off > it->maxM)
                    *it = RowDeviation{r, off, t0_[i] + taus[j]};
            }
        }
        std::sort(perRow.begin(), perRow.end(), [](const RowDeviation& a, const RowDeviation& b) { return a.row < b.row; });
    }

    // The piece's time `arc` metres of path after (arc > 0) or before (arc < 0) local time tau of
    // segment i, clamped to the piece (noted in out_.spills*: checkPath then checks the piece with
    // its neighbour, unless the neighbour leaves that arc out itself): Gauss-Legendre arc length,
    // bisection in time.
    [[nodiscard]] double timeAtArcFrom(std::size_t i, double tau, double arc)
    {
        double remaining = std::abs(arc);
        const bool forward = arc > 0.0;
        while (true) {
            const Cubic c = cubic(i);
            auto len = [&](double lo, double hi) { return integrate([&](double x) { return c.speed(x); }, lo, hi, 8); };
            const double available = forward ? len(tau, c.T) : len(0.0, tau);
            if (available >= remaining) {
                double lo = forward ? tau : 0.0, hi = forward ? c.T : tau;
                for (int iter = 0; iter < 200 && hi - lo > kCrossingToleranceS; ++iter) {
                    const double mid = 0.5 * (lo + hi);
                    const bool short_ = forward ? len(tau, mid) < remaining : len(mid, tau) > remaining;
                    (short_ ? lo : hi) = mid;
                }
                return t0_[i] + 0.5 * (lo + hi);
            }
            remaining -= available;
            if (forward) {
                if (i + 1 == segs_.size()) {
                    out_.spillsAfter = out_.spillsAfter || remaining > 0.0;
                    return t0_.back();
                }
                ++i;
                tau = 0.0;
            } else {
                if (i == 0) {
                    out_.spillsBefore = out_.spillsBefore || remaining > 0.0;
                    return 0.0;
                }
                --i;
                tau = segs_[i].T;
            }
        }
    }

    // The radius check leaves out restEndExclusionM of arc on either side of every instant where the
    // path is at rest (docs/field-and-checks.md, "Rest ends"): the clamped ends, every knot where it
    // stops (the cusp between a forward and a reverse leg) and any instant inside a segment where
    // both velocity components vanish. The piece's time intervals, sorted.
    [[nodiscard]] std::vector<Interval> restExclusions()
    {
        std::vector<Interval> excluded;
        auto exclude = [&](std::size_t i, double tau) {
            excluded.push_back({timeAtArcFrom(i, tau, -options_.restEndExclusionM),
                                timeAtArcFrom(i, tau, options_.restEndExclusionM)});
        };
        for (std::size_t k = 0; k <= segs_.size(); ++k) {
            const double v = k < segs_.size() ? cubic(k).speed(0.0) : cubic(segs_.size() - 1).speed(segs_.back().T);
            if (v <= kRestSpeedMps)
                k < segs_.size() ? exclude(k, 0.0) : exclude(k - 1, segs_.back().T);
        }
        for (std::size_t i = 0; i < segs_.size(); ++i) {
            if (info_[i].speedMin > kRestSpeedMps)
                continue;  // its speed bound rules a stop out
            const Cubic c = cubic(i);
            for (int axis = 0; axis < 2; ++axis) {
                std::array<double, 2> roots{};
                const int k = quadraticRoots(3.0 * c.d[axis], 2.0 * c.c[axis], c.b[axis], c.T, roots);
                for (int r = 0; r < k; ++r)
                    if (c.speed(roots[static_cast<std::size_t>(r)]) <= kRestSpeedMps)
                        exclude(i, roots[static_cast<std::size_t>(r)]);
            }
        }
        std::sort(excluded.begin(), excluded.end(), [](const Interval& a, const Interval& b) { return a.lo < b.lo; });
        return excluded;
    }

    // The pieces of segment i, in its local time, outside the exclusions (sorted by start).
    [[nodiscard]] std::vector<Interval> radiusDomain(std::size_t i, const std::vector<Interval>& excluded) const
    {
        std::vector<Interval> kept{{t0_[i], t0_[i + 1]}};
        // Exclusions are short (2 cm of arc): only those starting before the segment's end and
        // ending after its start matter.
        for (const Interval& e : excluded) {
            if (e.lo >= t0_[i + 1])
                break;
            if (e.hi <= t0_[i])
                continue;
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
            k = {std::max(0.0, k.lo - t0_[i]), std::min(segs_[i].T, k.hi - t0_[i])};
        return kept;
    }

    // Minimum radius of curvature: the largest |kappa| over the path outside the rest exclusions,
    // exact per segment (maxAbsCurvature), with branch and bound: a segment whose Bernstein bound on
    // |kappa| does not exceed the largest value already found is not searched.
    void checkRadius()
    {
        double bestKappa = 0.0;
        double bestT = 0.0;
        auto consider = [&](double kappa, double t) {
            if (kappa > bestKappa || (kappa == bestKappa && kappa > 0.0 && t < bestT)) {
                bestKappa = kappa;
                bestT = t;
            }
        };
        const std::vector<Interval> excluded = restExclusions();
        // Whole segments, by their bound, searched after every partial one and every segment end.
        std::vector<std::size_t> whole;
        auto firstExclusion = excluded.begin();
        for (std::size_t i = 0; i < segs_.size(); ++i) {
            const Cubic c = cubic(i);
            while (firstExclusion != excluded.end() && firstExclusion->hi <= t0_[i])
                ++firstExclusion;
            const bool touched = firstExclusion != excluded.end() && firstExclusion->lo < t0_[i + 1];
            if (!touched && c.T > 0.0) {
                consider(std::abs(c.curvature(0.0)), t0_[i]);
                consider(std::abs(c.curvature(c.T)), t0_[i] + c.T);
                whole.push_back(i);
                continue;
            }
            for (const Interval& piece : radiusDomain(i, excluded)) {
                const Extremum e = maxAbsCurvature(c, piece.lo, piece.hi);
                consider(e.value, t0_[i] + e.tau);
            }
        }
        std::erase_if(whole, [&](std::size_t i) { return info_[i].kappaMax <= std::max(bestKappa, prior_.kappa); });
        std::sort(whole.begin(), whole.end(), [&](std::size_t a, std::size_t b) {
            return info_[a].kappaMax > info_[b].kappaMax || (info_[a].kappaMax == info_[b].kappaMax && a < b);
        });
        for (std::size_t i : whole) {
            if (info_[i].kappaMax <= std::max(bestKappa, prior_.kappa))
                break;
            const Extremum e = maxAbsCurvature(cubic(i), 0.0, segs_[i].T);
            consider(e.value, t0_[i] + e.tau);
        }
        out_.kappa = bestKappa;
        out_.kappaT = bestT;
    }

    // Wheel tracks: the path offset by +-w/2 along its left normal (the paper's w_dl, w_dr), and
    // the four wheels themselves, +-L/2 ahead and behind: where the body turns off the row's
    // direction (the global spline bends the row ends), the rear wheels cut inside the centre's
    // tracks, so only the wheels tell whether the crop is driven over (docs/field-and-checks.md).
    void checkWheels()
    {
        const double tyreHalf = vehicle_.tyreWidth / 2.0;
        // Lane margin on Row segments, READING-NOTES §3 (the paper's "> w_f" read as w_f/2).
        const double clear = field_.params().wf / 2.0 + tyreHalf;
        struct Wheel {
            double lx, ly;
            WheelMeasure* out;
            Stretches* stretches;
            double prior;  // the smallest margin on the pieces before
        };
        const std::array<WheelSpot, 6> spots = wheelSpots(vehicle_);
        std::array<Wheel, 6> wheels{};
        for (std::size_t k = 0; k < wheels.size(); ++k)
            wheels[k] = {spots[k].lx, spots[k].ly, &out_.wheels[k], &out_.wheels[k].stretches, prior_.margin[k]};
        auto lowerMargin = [](WheelMeasure& out, double margin, double t) {
            if (margin < out.minMarginM) {
                out.minMarginM = margin;
                out.minMarginT = t;
            }
        };

        // The wheels' margin beside their own bed on a Row segment that does not run parallel to it
        // (the paper's style), or kNotAlongside where the wheel is not beside the bed: a front wheel
        // past the bed's end (or a rear one before its start) is in the headland, with no crop beside it.
        auto rowMargin = [&](const Cubic& c, const BedFrame& bed, double bx, double by, double tau) {
            const Eigen::Vector2d q = c.bodyPoint(tau, bx, by) - bed.start;
            const double a = bed.u.dot(q);
            if (a < 0.0 || a > bed.length)
                return kNotAlongside;
            return std::abs(cross(bed.u, q)) - clear;
        };
        // A first, coarse pass over those segments (9 samples each) reaches values near the smallest
        // margin, so that the certified search below can leave out most of every segment from the
        // first one on; the values it finds are real margins, kept as such.
        for (std::size_t i = 0; i < info_.size(); ++i) {
            if (!isRow(i) || info_[i].parallel)
                continue;
            const Cubic c = cubic(i);
            const BedFrame& bed = beds_[static_cast<std::size_t>(rowIndex(i))];
            for (Wheel& w : wheels)
                for (int k = 0; k <= 8; ++k) {
                    const double tau = c.T * k / 8.0;
                    if (const double m = rowMargin(c, bed, info_[i].sigma * w.lx, info_[i].sigma * w.ly, tau);
                        m < kNotAlongside)
                        lowerMargin(*w.out, m, t0_[i] + tau);
                }
        }

        for (std::size_t i = 0; i < info_.size(); ++i) {
            const Cubic c = cubic(i);
            const SegmentInfo& info = info_[i];
            const std::span<const int> near = bedsOf(i);
            const int own = rowIndex(i);
            const bool onlyOwn = std::all_of(near.begin(), near.end(), [&](int b) { return b == own; });

            if (isRow(i) && info.parallel) {
                // In closed form: every body point runs at a constant lateral offset, e + sign ly (e the
                // path's own, sign the body's heading along the bed), and along(tau) = s(tau) + sign lx
                // with s monotone, so it is alongside the bed on one interval of tau, where its margin is
                // constant, and over the bed (if its offset is inside it) on that same interval, for
                // |along(tau_b) - along(tau_a)| of arc.
                const BedFrame& bed = beds_[static_cast<std::size_t>(own)];
                auto along = [&](double tau) { return bed.u.dot(c.pos(tau) - bed.start); };
                const double s0 = along(0.0), s1 = along(c.T);
                const double e = cross(bed.u, c.pos(0.5 * c.T) - bed.start);
                const double sign = info.sigma * info.travel;
                for (Wheel& w : wheels) {
                    const double offset = sign * w.lx;
                    const double a0 = s0 + offset, a1 = s1 + offset;
                    if (std::max(a0, a1) < 0.0 || std::min(a0, a1) > bed.length) {  // not alongside
                        if (onlyOwn)
                            w.stretches->atKnot(false, t0_[i], -1);
                        continue;
                    }
                    // Where along(tau) + offset is 0 and where it is the bed length, inside the segment.
                    const bool up = info.travel > 0.0;
                    auto at = [&](double tau) { return along(tau) + offset; };
                    const double tauA = (up ? a0 < 0.0 : a0 > bed.length) ? crossing(at, up ? 0.0 : bed.length, 0.0, c.T) : 0.0;
                    const double tauB =
                        (up ? a1 > bed.length : a1 < 0.0) ? crossing(at, up ? bed.length : 0.0, tauA, c.T) : c.T;
                    const double lateral = e + sign * w.ly;
                    lowerMargin(*w.out, std::abs(lateral) - clear, t0_[i] + tauA);
                    if (!onlyOwn)
                        continue;
                    // Over the own bed iff the offset is inside it (Bed::contains, widened by the tyre).
                    const bool over = std::abs(lateral) < field_.params().wf / 2.0 + tyreHalf;
                    w.stretches->atKnot(over && tauA == 0.0, t0_[i], own);
                    if (!over)
                        continue;
                    if (tauA > 0.0)
                        w.stretches->open(t0_[i] + tauA, own);
                    w.stretches->current += std::abs(along(tauB) - along(tauA));
                    if (tauB < c.T)
                        w.stretches->close();
                }
                if (onlyOwn)
                    continue;
            } else if (isRow(i)) {
                const BedFrame& bed = beds_[static_cast<std::size_t>(own)];
                for (Wheel& w : wheels) {
                    // On a reverse segment the body heads against the tangent: its front is behind the
                    // path point and its left on the path's right.
                    const double bx = info.sigma * w.lx, by = info.sigma * w.ly;
                    auto margin = [&](double tau) { return rowMargin(c, bed, bx, by, tau); };
                    struct Value {
                        double value;
                    };
                    // Certified sparse sampling: the margin moves no faster than the wheel moves across
                    // the bed (lateralRateMax, and never faster than the wheel itself), so between two
                    // samples alongside the bed it is at least (f(a) + f(b) - L (b - a)) / 2; a stretch
                    // that cannot go below the margin found so far is not sampled. Where a sample is not
                    // alongside the bed nothing is known, and the grid is sampled there.
                    const std::array<int, 1> ownBed{own};
                    const double lipschitz =
                        std::min(pointSpeedMax(info, bx, by), lateralRateMax(c, info, ownBed, bx, by));
                    const Extremum m = boundedMinimum(
                        [&](double tau) { return Value{margin(tau)}; }, margin,
                        [&](double a, double b, const Value& fa, const Value& fb) {
                            if (fa.value >= kNotAlongside || fb.value >= kNotAlongside || !std::isfinite(lipschitz))
                                return -kInf;
                            return 0.5 * (fa.value + fb.value - lipschitz * (b - a));
                        },
                        0.0, c.T, samples(i), std::min(w.out->minMarginM, w.prior));
                    if (m.value < kNotAlongside)
                        lowerMargin(*w.out, m.value, t0_[i] + m.tau);
                }
            }
            for (Wheel& w : wheels) {
                if (near.empty())
                    w.stretches->atKnot(false, t0_[i], -1);
                else
                    scanBeds(i, c, near, info.sigma * w.lx, info.sigma * w.ly, tyreHalf, *w.stretches);
            }
        }

        for (Wheel& w : wheels)
            w.stretches->finish();
    }

    // The local time in [lo, hi] where the monotone f crosses the level (f(lo), f(hi) on either side).
    template <typename F>
    static double crossing(F&& f, double level, double lo, double hi)
    {
        const bool rising = f(hi) > f(lo);
        while (hi - lo > kCrossingToleranceS) {
            const double mid = 0.5 * (lo + hi);
            ((f(mid) < level) == rising ? lo : hi) = mid;
        }
        return 0.5 * (lo + hi);
    }

    // Length over the beds `near` of the body point (bx, by) on segment i: samples, bisection at the
    // bed-edge crossings, and Gauss-Legendre arc length of the offset curve in between, as dense
    // sampling does it, but only where the wheel's distance to the beds and its speed bound
    // (pointSpeedMax) cannot rule a bed out: the distance is 1-Lipschitz in the point, so between
    // samples d0, d1 that the point covers in time h at speed at most L, it stays off every bed if
    // d0 + d1 > L h.
    // A bound on how fast the body point (bx, by) moves across any of the beds `near` on segment
    // c: with q = p + bx t + by n and the yaw rate w, q' = v + w (bx n - by t), so
    // |n_b . q'| <= |n_b . v| + |w| hypot(bx, by), where n_b . v is a quadratic in tau (largest in
    // magnitude at an end or at its vertex) and |w| is bounded by the segment's yaw-rate bound.
    // Infinite where the segment may stop (no yaw-rate bound).
    [[nodiscard]] double lateralRateMax(const Cubic& c, const SegmentInfo& info, std::span<const int> near, double bx,
                                        double by) const
    {
        if (!std::isfinite(info.yawRateMax) || near.empty())
            return kInf;
        double rate = 0.0;
        for (int b : near) {
            const Eigen::Vector2d n = leftNormal(beds_[static_cast<std::size_t>(b)].u);
            const double g1 = n.dot(c.b), g2 = 2.0 * n.dot(c.c), g3 = 3.0 * n.dot(c.d);  // n_b . v = g1 + g2 tau + g3 tau^2
            auto g = [&](double tau) { return std::abs(g1 + tau * (g2 + tau * g3)); };
            double m = std::max(g(0.0), g(c.T));
            if (g3 != 0.0)
                if (const double v = -g2 / (2.0 * g3); v > 0.0 && v < c.T)
                    m = std::max(m, g(v));
            rate = std::max(rate, m);
        }
        return (rate + info.yawRateMax * std::hypot(bx, by)) * (1.0 + kBoundSlack);
    }

    void scanBeds(std::size_t i, const Cubic& c, std::span<const int> near, double bx, double by, double tyreHalf,
                  Stretches& st)
    {
        auto bedOf = [&](double tau) {
            const Eigen::Vector2d q = c.bodyPoint(tau, bx, by);
            for (int b : near)
                if (beds_[static_cast<std::size_t>(b)].contains(q, tyreHalf))
                    return b;
            return -1;
        };
        // Arc length of the wheel's path over [lo, hi]: Gauss-Legendre on up to 64 pieces, about 16
        // over the whole segment (the integrand is smooth within a segment), so that a long stretch on
        // a bed costs one integral, not one per grid step.
        auto arc = [&](double lo, double hi) {
            const int pieces = std::clamp(static_cast<int>(std::ceil(16.0 * (hi - lo) / c.T)), 2, 64);
            return integrate([&](double tau) { return c.bodySpeed(tau, bx, by); }, lo, hi, pieces);
        };
        const double L = pointSpeedMax(info_[i], bx, by);
        // On a Row segment the wheel runs nearly along its beds: its distance across a bed's centre
        // line changes no faster than latRate (lateralRateMax), far slower than the wheel moves, so
        // the clearances across the beds give longer certificates than the distance: beside every
        // bed near (across clearance > 0 for each) over an interval if the two ends' clearances sum
        // to more than latRate h, and inside one bed if its across and along clearances at both
        // ends sum to more than latRate h and L h.
        const double latRate = isRow(i) ? lateralRateMax(c, info_[i], near, bx, by) : kInf;
        const bool lateralKnown = std::isfinite(latRate);
        struct Probe {
            double dist = kInf;     // signed distance to the beds near (negative inside one), m
            double beside = kInf;   // smallest |across| - half width over them, m
            int bed = -1;           // the first that holds the point (bedOf), or -1
            double inAcross = 0.0, inAlong = 0.0;  // its clearances to its sides and to its ends, m
        };
        auto probeAt = [&](double tau) {
            const Eigen::Vector2d q = c.bodyPoint(tau, bx, by);
            Probe p;
            for (int b : near) {
                const BedFrame& f = beds_[static_cast<std::size_t>(b)];
                p.dist = std::min(p.dist, f.distance(q, tyreHalf));
                if (!lateralKnown) {  // a turn: only the distance, and the bed the point is on
                    if (p.bed < 0 && f.contains(q, tyreHalf))
                        p.bed = b;
                    continue;
                }
                const Eigen::Vector2d r = q - f.start;
                const double across = std::abs(cross(f.u, r)), along = f.u.dot(r), half = f.width / 2.0 + tyreHalf;
                p.beside = std::min(p.beside, across - half);
                if (p.bed < 0 && across < half && along >= 0.0 && along <= f.length) {
                    p.bed = b;
                    p.inAcross = half - across;
                    p.inAlong = std::min(along, f.length - along);
                }
            }
            return p;
        };
        auto offAll = [&](const Probe& a, const Probe& b, double h) {
            return (a.dist > 0.0 && b.dist > 0.0 && a.dist + b.dist > L * h) ||
                   (a.beside > 0.0 && b.beside > 0.0 && a.beside + b.beside > latRate * h);
        };
        auto insideOne = [&](const Probe& a, const Probe& b, double h) {
            return (a.dist < 0.0 && b.dist < 0.0 && -(a.dist + b.dist) > L * h) ||
                   (a.bed >= 0 && a.bed == b.bed && a.inAcross + b.inAcross > latRate * h &&
                    a.inAlong + b.inAlong > L * h);
        };
        if (offAll(probeAt(0.0), probeAt(c.T), c.T)) {
            st.atKnot(false, t0_[i], -1);  // off every bed over the whole segment
            return;
        }
        const int n = samples(i);
        auto tauAt = [&](int k) { return k == n ? c.T : c.T * k / n; };

        // Grid intervals in order, each with the probes at its ends; a whole run of them is skipped
        // where the wheel provably stays off (or on one bed).
        struct Range {
            int k0, k1;
            Probe p0, p1;
        };
        std::vector<Range> stack{{0, n, probeAt(0.0), probeAt(c.T)}};
        int prevBed = stack.back().p0.bed;
        st.atKnot(prevBed >= 0, t0_[i], prevBed);
        int done = 0;  // the grid index up to which the state is known: prevBed is the bed there
        double onSince = prevBed >= 0 ? 0.0 : kNaN;  // where the stretch on a bed still to be measured began
        while (!stack.empty()) {
            const Range r = stack.back();
            stack.pop_back();
            const int k0 = r.k0, k1 = r.k1;
            if (k1 - k0 > 1) {
                const Probe& p0 = r.p0;
                const Probe& p1 = r.p1;
                const double h = tauAt(k1) - tauAt(k0);
                if (offAll(p0, p1, h)) {
                    done = k1;
                    prevBed = -1;
                    continue;
                }
                // Provably inside a bed all along (the beds do not overlap): the stretch on it goes
                // on, measured when it ends.
                if (prevBed >= 0 && insideOne(p0, p1, h)) {
                    done = k1;
                    continue;
                }
                const int mid = k0 + (k1 - k0) / 2;
                const Probe pm = probeAt(tauAt(mid));
                stack.push_back({mid, k1, pm, p1});
                stack.push_back({k0, mid, p0, pm});
                continue;
            }
            // One grid step, as dense sampling takes it (intervals come in order: done == k0).
            const double prevTau = tauAt(done), tau = tauAt(k1);
            const int curBed = r.p1.bed;
            const bool prev = prevBed >= 0, cur = curBed >= 0;
            if (cur != prev) {
                double lo = prevTau, hi = tau;
                while (hi - lo > kCrossingToleranceS) {
                    const double mid = 0.5 * (lo + hi);
                    ((bedOf(mid) >= 0) == prev ? lo : hi) = mid;
                }
                const double x = 0.5 * (lo + hi);
                if (prev) {  // leaving a bed
                    st.current += arc(onSince, x);
                    st.close();
                    onSince = kNaN;
                } else {  // entering one
                    st.open(t0_[i] + x, curBed);
                    onSince = x;
                }
            }
            prevBed = curBed;
            done = k1;
        }
        if (!std::isnan(onSince))  // still on a bed at the segment's end: the stretch goes on
            st.current += arc(onSince, c.T);
    }

    // Headland: on Turn segments every corner of the footprint rectangle must lie inside the field
    // boundary; headlandWorstM is the smallest corner clearance over all turns, found by branch and
    // bound (docs/field-and-checks.md, "Headland"):
    //  - the clearance is 1-Lipschitz in the point, the centre moves no faster than speedMax and each
    //    corner no faster than its pointSpeedMax, so between two samples f_a, f_b a time h apart it
    //    cannot fall below (f_a + f_b - speed h) / 2 (first order);
    //  - a corner that covers no more than Lambda = speed h between its positions q_a, q_b stays in
    //    the ellipse |x - q_a| + |x - q_b| <= Lambda, within delta = sqrt(Lambda^2 - |q_b - q_a|^2) / 2
    //    of the chord; if the chord is further than delta from the boundary and q_a inside, so is the
    //    whole corner path, by at least the difference (the capsule bound);
    // segments whose bound is not below the smallest value found are not sampled; the others are
    // sampled where the bounds cannot exclude a new minimum (boundedMinimum) and refined with Brent's
    // method, which makes the value exact to rounding.
    void checkHeadland()
    {
        const double halfL = vehicle_.bodyLength / 2.0;
        const double halfW = (vehicle_.track + vehicle_.tyreWidth) / 2.0;
        // At most rounding apart where a knot's sample is shared by the segments on either side.
        constexpr double kKnotSlackM = 1e-12;

        // Front left, front right, rear left, rear right; on a reverse segment the front is behind.
        struct Probe {
            std::array<Eigen::Vector2d, 4> q;  // corner positions, m
            std::array<double, 4> f;           // their clearances, m
            double value;                      // the smallest
        };
        auto probe = [&](std::size_t i, double tau) {
            const BoundaryPatch& patch = *groups_[info_[i].group].patch;
            Probe pr;
            pr.q = cubic(i).corners(tau, info_[i].sigma, halfL, halfW);
            for (std::size_t k = 0; k < 4; ++k)
                pr.f[k] = patch.clearance(pr.q[k]);
            pr.value = std::min({pr.f[0], pr.f[1], pr.f[2], pr.f[3]});
            return pr;
        };
        auto cornerSpeeds = [&](std::size_t i) {
            const SegmentInfo& info = info_[i];
            std::array<double, 4> speeds{};
            for (std::size_t k = 0; k < 4; ++k)
                speeds[k] = pointSpeedMax(info, info.sigma * (k < 2 ? halfL : -halfL),
                                          info.sigma * (k % 2 == 0 ? halfW : -halfW));
            return speeds;
        };
        // The lower bound over an interval of h seconds of segment i between samples a and b: for each
        // corner first order, and the capsule where first order does not already reach `bound`.
        auto lowerBound = [&](std::size_t i, const std::array<double, 4>& speeds, double h, const Probe& a,
                              const Probe& b, double bound) {
            double lower = kInf;
            for (std::size_t k = 0; k < 4; ++k) {
                double corner = 0.5 * (a.f[k] + b.f[k] - speeds[k] * h) - kKnotSlackM;
                if (corner < bound && a.f[k] > 0.0 && b.f[k] > 0.0 && std::isfinite(speeds[k])) {
                    const double lambda = speeds[k] * h, chord = (b.q[k] - a.q[k]).norm();
                    const double delta = 0.5 * std::sqrt(std::max(lambda * lambda - chord * chord, 0.0));
                    corner = std::max(corner, groups_[info_[i].group].patch->distanceBound(a.q[k], b.q[k]) - delta -
                                                  kKnotSlackM);
                }
                lower = std::min(lower, corner);
            }
            return lower;
        };

        out_.headlandM = kInf;
        // What a sample must beat to matter: the smallest clearance here or on the pieces before.
        auto headlandBound = [&] { return std::min(out_.headlandM, prior_.headland); };
        double worstT = 0.0;
        auto consider = [&](double value, std::size_t i, double tau) {
            const double t = t0_[i] + tau;
            if (value < out_.headlandM || (value == out_.headlandM && t < worstT)) {
                out_.headlandM = value;
                worstT = t;
                out_.headlandSeg = i;
                out_.headlandTau = tau;
            }
        };

        // A knot's sample is shared by the turn segments on either side of it (the path, its tangent
        // and so the footprint are continuous there, to rounding), except where the path stops.
        auto sharesEnd = [&](std::size_t i) {
            return i + 1 < segs_.size() && !isRow(i + 1) && info_[i + 1].sigma == info_[i].sigma &&
                   info_[i + 1].group == info_[i].group && cubic(i + 1).speed(0.0) > kRestSpeedMps;
        };
        // 0. For every turn segment a lower bound from the lines of the boundary edges near it: the
        //    footprint is the rectangle spanned by its corners, each corner stays within delta of its
        //    chord (the capsule bound), so the footprint's distance to an edge's line is at least the
        //    smallest of the corners' end distances less their delta, if they all lie on one side of
        //    it; a footprint that meets no edge line meets no edge, stays on the side it starts on (the
        //    field, checked once per stretch of such segments), and keeps at least that clearance
        //    (or the room to the edge of the patch, beyond which edges were not searched).
        struct Candidate {
            std::size_t seg;
            double lower;  // no corner clearance on the segment below this, m
        };
        struct Line {
            Eigen::Vector2d a, n;  // a point of the edge and its unit normal into the field
        };
        std::vector<std::vector<Line>> lines(groups_.size());
        const std::vector<Eigen::Vector2d>& poly = field_.boundary();
        for (std::size_t g = 0; g < groups_.size(); ++g) {
            if (!groups_[g].patch)
                continue;
            for (int e : groups_[g].patch->edges()) {
                const auto k = static_cast<std::size_t>(e);
                const Eigen::Vector2d& a = poly[k];
                const Eigen::Vector2d& b = poly[k + 1 == poly.size() ? 0 : k + 1];
                lines[g].push_back({a, leftNormal((b - a).normalized())});
            }
        }
        auto cornersAt = [&](std::size_t i, double tau) { return cubic(i).corners(tau, info_[i].sigma, halfL, halfW); };
        std::vector<Candidate> candidates;
        std::array<Eigen::Vector2d, 4> carried{};  // the corners at the start of the next segment, if shared
        bool haveCarried = false;
        bool inside = false;  // the footprint at the start of this segment is known to be in the field
        for (std::size_t i = 0; i < segs_.size(); ++i) {
            if (isRow(i)) {
                haveCarried = inside = false;
                continue;
            }
            const SegmentInfo& info = info_[i];
            const Group& group = groups_[info.group];
            if (i == group.first)
                inside = false;
            const double T = segs_[i].T;
            const std::array<Eigen::Vector2d, 4> qa = haveCarried ? carried : cornersAt(i, 0.0);
            const bool shares = sharesEnd(i);
            const std::array<Eigen::Vector2d, 4> qb = shares ? cornersAt(i + 1, 0.0) : cornersAt(i, T);
            carried = qb;
            haveCarried = shares;

            // The fastest any corner can move: pointSpeedMax over (+-l/2, +-w/2).
            double speed2 = 0.0;
            for (double v : {info.speedMin, info.speedMax})
                for (double w : {info.yawMin, info.yawMax})
                    speed2 = std::max(speed2, (v + std::abs(w) * halfW) * (v + std::abs(w) * halfW) +
                                                  (w * halfL) * (w * halfL));
            const double lambda = std::sqrt(speed2) * (1.0 + kBoundSlack) * T;
            double lower = -kInf;
            if (std::isfinite(lambda)) {
                std::array<double, 4> delta{};
                Eigen::AlignedBox2d swept;
                for (std::size_t k = 0; k < 4; ++k) {
                    const double chord2 = (qb[k] - qa[k]).squaredNorm();
                    delta[k] = 0.5 * std::sqrt(std::max(lambda * lambda - chord2, 0.0)) + kKnotSlackM;
                    swept.extend(qa[k]);
                    swept.extend(qb[k]);
                }
                const double reachOut = *std::max_element(delta.begin(), delta.end());
                const Eigen::AlignedBox2d& covered = group.patch->covered();
                const Eigen::Vector2d lo = swept.min() - covered.min(), hi = covered.max() - swept.max();
                lower = std::max(0.0, std::min({lo.x(), lo.y(), hi.x(), hi.y()}) - reachOut);
                for (const Line& line : lines[info.group]) {
                    double above = kInf, below = kInf;  // clearance if all on the inner side / all outside it
                    for (std::size_t k = 0; k < 4; ++k) {
                        const double da = line.n.dot(qa[k] - line.a), db = line.n.dot(qb[k] - line.a);
                        above = std::min(above, std::min(da, db) - delta[k]);
                        below = std::min(below, -std::max(da, db) - delta[k]);
                    }
                    lower = std::min(lower, std::max({above, below, 0.0}));
                }
                if (lower > 0.0 && !inside)  // on which side: the centre's clearance at the start
                    inside = group.patch->clearance(cubic(i).pos(0.0)) > 0.0;
                if (!(lower > 0.0 && inside)) {
                    // It may cross the boundary, or lies outside: no bound, and the next segment checks
                    // the side again.
                    lower = -kInf;
                    inside = false;
                }
            } else {
                inside = false;
            }
            candidates.push_back({i, lower});
        }
        auto byLower = [](const Candidate& a, const Candidate& b) {
            return a.lower < b.lower || (a.lower == b.lower && a.seg < b.seg);
        };

        // The corner samples at segment i's knots, each taken once.
        std::vector<int> startSlot(segs_.size(), -1), endSlot(segs_.size(), -1);
        std::vector<Probe> probes;
        auto atStart = [&](std::size_t i) -> const Probe& {
            if (startSlot[i] < 0) {
                startSlot[i] = static_cast<int>(probes.size());
                probes.push_back(probe(i, 0.0));
                consider(probes.back().value, i, 0.0);
            }
            return probes[static_cast<std::size_t>(startSlot[i])];
        };
        auto atEnd = [&](std::size_t i) -> const Probe& {
            if (sharesEnd(i))
                return atStart(i + 1);
            if (endSlot[i] < 0) {
                endSlot[i] = static_cast<int>(probes.size());
                probes.push_back(probe(i, segs_[i].T));
                consider(probes.back().value, i, segs_[i].T);
            }
            return probes[static_cast<std::size_t>(endSlot[i])];
        };

        // 1. The corner samples at the knots of every segment whose centre could be near enough,
        //    nearest first: an upper bound on the minimum, close to it (the nearest one first gives a
        //    bound that leaves most out before sorting).
        if (!candidates.empty()) {
            const Candidate nearest = *std::min_element(candidates.begin(), candidates.end(), byLower);
            atStart(nearest.seg);
            atEnd(nearest.seg);
            std::erase_if(candidates, [&](const Candidate& cand) { return cand.lower >= headlandBound(); });
        }
        std::sort(candidates.begin(), candidates.end(), byLower);
        std::size_t reached = 0;
        for (; reached < candidates.size() && candidates[reached].lower < headlandBound(); ++reached) {
            atStart(candidates[reached].seg);
            atEnd(candidates[reached].seg);
        }
        candidates.resize(reached);
        // 2. Their bounds from the knot samples; 3. the segments that can still hold a lower value,
        //    lowest bound first, searched.
        std::vector<Candidate> open;
        for (const Candidate& cand : candidates) {
            if (cand.lower >= headlandBound())
                continue;
            const std::size_t i = cand.seg;
            // atStart and atEnd may grow `probes`: take copies before the next call.
            const Probe a = atStart(i);
            const Probe b = atEnd(i);
            const double lower = lowerBound(i, cornerSpeeds(i), segs_[i].T, a, b, headlandBound());
            if (lower < headlandBound())
                open.push_back({i, lower});
        }
        std::sort(open.begin(), open.end(), byLower);
        for (const Candidate& cand : open) {
            if (cand.lower >= headlandBound())
                break;
            const std::size_t i = cand.seg;
            const std::array<double, 4> speeds = cornerSpeeds(i);
            const Extremum e = boundedMinimum(
                [&](double tau) { return probe(i, tau); }, [&](double tau) { return probe(i, tau).value; },
                [&](double ta, double tb, const Probe& a, const Probe& b) {
                    return lowerBound(i, speeds, tb - ta, a, b, headlandBound());
                },
                0.0, segs_[i].T, samples(i), headlandBound());
            if (std::isfinite(e.value))
                consider(e.value, i, e.tau);
        }
        out_.headlandT = worstT;
    }

    const PlannedPath& path_;
    const FieldModel& field_;
    const VehicleFootprint& vehicle_;
    const PathCheckOptions& options_;
    std::span<const SplineSegment> segs_;  // the piece's segments
    std::size_t first_;                    // the path's index of its first
    std::vector<double> t0_;               // start time of each segment from the piece's start, and its end, s
    mutable std::vector<double> lengths_;  // arc length of each segment, m (NaN until needed)
    const std::vector<BedFrame>& beds_;
    std::vector<SegmentInfo> info_;
    std::vector<Group> groups_;
    std::vector<std::size_t> segBedsBegin_;  // segment i's beds: segBeds_[segBedsBegin_[i], segBedsBegin_[i + 1])
    std::vector<int> segBeds_;
    Bounds prior_;
    PieceMeasure out_;
};

void requireConsistent(const PlannedPath& path, const FieldModel& field)
{
    const std::size_t n = path.spline.segmentCount();
    if (path.roles.size() != n || path.segmentRow.size() != n)
        throw std::invalid_argument("checkPath: the path has " + std::to_string(n) + " spline segments but " +
                                    std::to_string(path.roles.size()) + " roles and " +
                                    std::to_string(path.segmentRow.size()) + " segment rows");
    if (!path.reverse.empty() && path.reverse.size() != n)
        throw std::invalid_argument("checkPath: the path has " + std::to_string(n) + " spline segments but " +
                                    std::to_string(path.reverse.size()) + " reverse flags");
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

struct PathCheckCacheData {
    ExactKey context;  // the vehicle, the options and the field parameters the measures were made with
    std::unordered_map<ExactKey, PieceMeasure, ExactKeyHash> pieces;
    std::size_t hits = 0, misses = 0;
};

PathCheckCache::PathCheckCache() : d_(std::make_unique<PathCheckCacheData>()) {}
PathCheckCache::~PathCheckCache() = default;
std::size_t PathCheckCache::size() const { return d_->pieces.size(); }
std::size_t PathCheckCache::hits() const { return d_->hits; }
std::size_t PathCheckCache::misses() const { return d_->misses; }
void PathCheckCache::clear() { d_->pieces.clear(); }

namespace {

struct Range {
    std::size_t first, last;  // segments [first, last)
};

// The pieces: the longest runs of segments of one role, one row and one direction of driving (a
// row, a turn, a leg of a K-turn).
std::vector<Range> splitPieces(const PlannedPath& path)
{
    std::vector<Range> out;
    const std::size_t n = path.spline.segmentCount();
    for (std::size_t i = 0; i < n; ++i) {
        if (!out.empty() && path.roles[i] == path.roles[i - 1] && path.segmentRow[i] == path.segmentRow[i - 1] &&
            path.isReverse(i) == path.isReverse(i - 1))
            out.back().last = i + 1;
        else
            out.push_back({i, i + 1});
    }
    return out;
}

double wheelReach(const VehicleFootprint& v)
{
    return std::hypot(v.wheelbase / 2.0, v.track / 2.0) + v.tyreWidth / 2.0;
}
double bodyReach(const VehicleFootprint& v)
{
    return std::hypot(v.bodyLength / 2.0, (v.track + v.tyreWidth) / 2.0);
}

ExactKey contextKey(const Shared& sh)
{
    ExactKey k;
    const VehicleFootprint& v = sh.vehicle;
    for (double x : {v.track, v.bodyLength, v.wheelbase, v.tyreWidth, v.steerLimitRad, sh.options.rowDeviationToleranceM,
                     sh.options.restEndExclusionM, sh.options.sampleSpacingM, sh.field.params().wf, sh.field.params().wb})
        k.add(x);
    k.add(static_cast<std::int64_t>(sh.options.minSamplesPerSegment));
    return k;
}

// Everything a piece's measures depend on, exactly: its segments with their roles, rows and
// directions; the rows it drives and their beds; every bed a wheel may reach from it and, on a
// turn, every boundary edge near its footprint with the vertices beside it (the side of a corner).
// The same queries as the checks' own (groupSegments), over the piece's box, which holds theirs.
ExactKey pieceKey(const Shared& sh, const Range& r)
{
    ExactKey k;
    const PlannedPath& path = sh.path;
    const std::vector<SplineSegment>& segs = path.spline.segments();
    k.words.reserve(12 * (r.last - r.first) + 64);
    Eigen::AlignedBox2d box;
    bool turn = false;
    std::vector<int> rows;
    for (std::size_t i = r.first; i < r.last; ++i) {
        const SplineSegment& g = segs[i];
        k.add(g.T);
        for (int j = 0; j < 4; ++j) {
            k.add(g.x[j]);
            k.add(g.y[j]);
        }
        k.add(static_cast<std::int64_t>(path.roles[i]));
        k.add(static_cast<std::int64_t>(path.segmentRow[i]));
        k.add(path.isReverse(i));
        const Cubic c(g);
        const Eigen::Vector2d p1 = c.a + c.b * (c.T / 3.0);
        const Eigen::Vector2d p2 = p1 + (c.b + c.c * c.T) * (c.T / 3.0);
        for (const Eigen::Vector2d& q : {c.a, p1, p2, c.pos(c.T)})
            box.extend(q);
        if (path.roles[i] == SegmentRole::Row) {
            if (std::find(rows.begin(), rows.end(), path.segmentRow[i]) == rows.end())
                rows.push_back(path.segmentRow[i]);
        } else {
            turn = true;
        }
    }
    auto addBed = [&](int b) {
        const Bed& bed = sh.field.beds()[static_cast<std::size_t>(b)];
        k.add(static_cast<std::int64_t>(b));
        k.add(bed.start);
        k.add(bed.end);
        k.add(bed.width);
    };
    for (int row : rows) {
        const Row& rw = sh.field.rows()[static_cast<std::size_t>(row)];
        k.add(rw.start);
        k.add(rw.end);
        addBed(row);
    }
    k.add(std::int64_t{-1});
    for (int b : sh.field.bedsNear(box, wheelReach(sh.vehicle)))
        addBed(b);
    if (turn) {
        // The boundary edges near the footprint, clipped to the patch's reach and to a micrometre,
        // in a canonical order: the boundary polygon merges collinear row ends into one edge
        // (FieldModel), so a moved row end far along the headland splits or tilts an edge here by
        // well under a micrometre, which must not make every turn along it a new piece. A turn's
        // clearance never exceeds the reach (it starts at a row end, less than w_b from the
        // boundary), and within it the clipped edges are all it depends on.
        k.add(std::int64_t{-2});
        const double rBody = bodyReach(sh.vehicle);
        Eigen::AlignedBox2d window = box;
        window.extend(box.min() - Eigen::Vector2d(rBody, rBody));
        window.extend(box.max() + Eigen::Vector2d(rBody, rBody));
        const BoundaryPatch patch = sh.field.boundaryNear(window, sh.field.params().wb + sh.vehicle.bodyLength);
        const std::vector<Eigen::Vector2d>& poly = sh.field.boundary();
        const Eigen::AlignedBox2d& covered = patch.covered();
        std::vector<std::array<std::int64_t, 4>> edges;
        auto q = [](double v) { return static_cast<std::int64_t>(std::llround(v / kBoundaryKeyQuantumM)); };
        for (int e : patch.edges()) {
            const Eigen::Vector2d a = poly[static_cast<std::size_t>(e)];
            const Eigen::Vector2d b = poly[(static_cast<std::size_t>(e) + 1) % poly.size()];
            double t0 = 0.0, t1 = 1.0;  // Liang-Barsky
            const Eigen::Vector2d d = b - a;
            bool inside = true;
            for (int axis = 0; axis < 2 && inside; ++axis)
                for (const auto& [pp, qq] : {std::pair{-d[axis], a[axis] - covered.min()[axis]},
                                             std::pair{d[axis], covered.max()[axis] - a[axis]}}) {
                    if (pp == 0.0) {
                        inside = inside && qq >= 0.0;
                        continue;
                    }
                    const double rr = qq / pp;
                    (pp < 0.0 ? t0 : t1) = pp < 0.0 ? std::max(t0, rr) : std::min(t1, rr);
                }
            if (!inside || t0 > t1)
                continue;
            const Eigen::Vector2d ca = a + t0 * d, cb = a + t1 * d;
            edges.push_back({q(ca.x()), q(ca.y()), q(cb.x()), q(cb.y())});
        }
        std::sort(edges.begin(), edges.end());
        edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
        for (const auto& e : edges)
            for (std::int64_t v : e)
                k.add(v);
    }
    return k;
}

PieceMeasure measure(const Shared& sh, const Range& r, const Bounds& prior, PathCheckCacheData* cache)
{
    if (!cache)
        return Checker(sh, r.first, r.last, prior).run();
    ExactKey key = pieceKey(sh, r);
    auto it = cache->pieces.find(key);
    if (it != cache->pieces.end() && it->second.holdsUnder(prior)) {
        ++cache->hits;
        return it->second;
    }
    ++cache->misses;
    PieceMeasure m = Checker(sh, r.first, r.last, prior).run();
    if (it != cache->pieces.end()) {
        it->second = m;
        return m;
    }
    if (cache->pieces.size() >= PathCheckCache::kMaxPieces)
        cache->pieces.clear();
    cache->pieces.emplace(std::move(key), m);
    return m;
}

// Margins the wheels reach somewhere on the Row segments that do not run parallel to their bed (the
// paper's style), from 9 samples a segment: real margins near the smallest, so that every piece's
// certified search leaves out most of its rows from the first on (the coarse pass of one search
// over the whole path). Segments parallel to their bed (the straight-rows style) are measured in
// closed form and skipped here, at the cost of a parallelism test.
std::array<double, 6> coarseRowMargins(const Shared& sh)
{
    std::array<double, 6> out{kInf, kInf, kInf, kInf, kInf, kInf};
    const std::array<WheelSpot, 6> spots = wheelSpots(sh.vehicle);
    const double clear = sh.field.params().wf / 2.0 + sh.vehicle.tyreWidth / 2.0;
    const std::vector<SplineSegment>& segs = sh.path.spline.segments();
    for (std::size_t i = 0; i < segs.size(); ++i) {
        if (sh.path.roles[i] != SegmentRole::Row)
            continue;
        const Cubic c(segs[i]);
        const BedFrame& bed = sh.beds[static_cast<std::size_t>(sh.path.segmentRow[i])];
        const Eigen::Vector2d n = leftNormal(bed.u);
        if (c.motionAlong(n) <= kParallelToleranceM)
            continue;
        const double sigma = sh.path.isReverse(i) ? -1.0 : 1.0;
        for (int k = 0; k <= 8; ++k) {
            const double tau = c.T * k / 8.0;
            for (std::size_t w = 0; w < 6; ++w) {
                const Eigen::Vector2d q = c.bodyPoint(tau, sigma * spots[w].lx, sigma * spots[w].ly) - bed.start;
                const double a = bed.u.dot(q);
                if (a >= 0.0 && a <= bed.length)
                    out[w] = std::min(out[w], std::abs(cross(bed.u, q)) - clear);
            }
        }
    }
    return out;
}

// The measures of every piece. A stop inside a piece whose left-out arc reaches past the piece's
// end (or start) into a neighbour that does not stop there itself: the two are measured as one
// piece, so that the radius check leaves out exactly the arc of the whole path.
std::vector<PieceMeasure> measureAll(const Shared& sh, std::vector<Range>& pieces, PathCheckCacheData* cache)
{
    const std::vector<SplineSegment>& segs = sh.path.spline.segments();
    auto startsAtRest = [&](const Range& r) { return Cubic(segs[r.first]).speed(0.0) <= kRestSpeedMps; };
    auto endsAtRest = [&](const Range& r) {
        const Cubic c(segs[r.last - 1]);
        return c.speed(c.T) <= kRestSpeedMps;
    };
    std::vector<std::optional<PieceMeasure>> m(pieces.size());
    const std::array<double, 6> coarse = coarseRowMargins(sh);
    while (true) {
        // The turns first: their radius and headland clearance bound those of the rows (which
        // then are mostly left out), whatever the order, since the report merges in path order.
        std::vector<std::size_t> order(pieces.size());
        std::iota(order.begin(), order.end(), std::size_t{0});
        std::stable_partition(order.begin(), order.end(),
                              [&](std::size_t k) { return sh.path.roles[pieces[k].first] == SegmentRole::Turn; });
        Bounds run;  // the best values over the pieces measured so far, and the coarse margins
        run.margin = coarse;
        for (std::size_t k : order) {
            if (!m[k] || !m[k]->holdsUnder(run))
                m[k] = measure(sh, pieces[k], run, cache);
            for (std::size_t w = 0; w < 6; ++w)
                run.margin[w] = std::min(run.margin[w], m[k]->wheels[w].minMarginM);
            run.kappa = std::max(run.kappa, m[k]->kappa);
            run.headland = std::min(run.headland, m[k]->headlandM);
        }
        std::vector<bool> joinNext(pieces.size(), false);  // piece k is measured with piece k + 1
        bool any = false;
        for (std::size_t k = 0; k < pieces.size(); ++k) {
            if (m[k]->spillsAfter && k + 1 < pieces.size() && !startsAtRest(pieces[k + 1]))
                joinNext[k] = any = true;
            if (m[k]->spillsBefore && k > 0 && !endsAtRest(pieces[k - 1]))
                joinNext[k - 1] = any = true;
        }
        if (!any)
            break;
        std::vector<Range> joined;
        std::vector<std::optional<PieceMeasure>> kept;
        for (std::size_t k = 0; k < pieces.size(); ++k) {
            if (k > 0 && joinNext[k - 1]) {
                joined.back().last = pieces[k].last;
                kept.back().reset();
            } else {
                joined.push_back(pieces[k]);
                kept.push_back(std::move(m[k]));
            }
        }
        pieces = std::move(joined);
        m = std::move(kept);
    }
    std::vector<PieceMeasure> out;
    out.reserve(m.size());
    for (auto& x : m)
        out.push_back(std::move(*x));
    return out;
}

// One wheel track's stretches over beds joined across the pieces (Stretches, in the path's time).
struct Joined {
    bool on = false;
    double current = 0.0, currentT = 0.0;
    int currentBed = -1;
    double total = 0.0, longest = 0.0, longestT = 0.0;
    int longestBed = -1;

    void close()
    {
        total += current;
        if (current > longest) {
            longest = current;
            longestT = currentT;
            longestBed = currentBed;
        }
        on = false;
    }
    void add(const Stretches& s, double t0)
    {
        if (s.headOn) {
            if (!on) {  // the piece starts on a bed that the one before did not end on
                on = true;
                current = 0.0;
                currentT = t0;
                currentBed = s.headBed;
            }
            current += s.headLength;
            if (s.headClosed)
                close();
        } else if (on) {
            close();
        }
        total += s.total;
        if (s.longest > longest) {
            longest = s.longest;
            longestT = t0 + s.longestT;
            longestBed = s.longestBed;
        }
        if (s.tailOn) {
            on = true;
            current = s.tailLength;
            currentT = t0 + s.tailT;
            currentBed = s.tailBed;
        }
    }
};

// The report from the pieces' measures, with its findings (docs/field-and-checks.md).
class Reporter {
public:
    Reporter(const Shared& sh) : sh_(sh), segs_(sh.path.spline.segments())
    {
        t0_.reserve(segs_.size() + 1);
        t0_.push_back(0.0);
        for (const SplineSegment& g : segs_)
            t0_.push_back(t0_.back() + g.T);
    }

    PathReport run(const std::vector<Range>& pieces, const std::vector<PieceMeasure>& measures)
    {
        PathReport r;
        r.vehicleMinRadiusM = sh_.vehicle.physicalMinRadius();
        r.rmM = sh_.field.params().rm;
        std::vector<std::optional<RowDeviation>> rows(sh_.field.rows().size());
        double bestKappa = 0.0, bestT = 0.0;
        std::array<double, 6> margin{}, marginT{};
        margin.fill(kInf);
        std::array<Joined, 6> joined{};
        double worst = kInf, worstT = 0.0, worstTau = 0.0;
        std::size_t worstSeg = 0;
        for (std::size_t k = 0; k < pieces.size(); ++k) {
            const PieceMeasure& m = measures[k];
            const double t0 = t0_[pieces[k].first];
            for (const RowDeviation& d : m.rows) {
                std::optional<RowDeviation>& row = rows[static_cast<std::size_t>(d.row)];
                if (!row || d.maxM > row->maxM)
                    row = RowDeviation{d.row, d.maxM, t0 + d.tS};
            }
            if (const double t = t0 + m.kappaT; m.kappa > bestKappa || (m.kappa == bestKappa && m.kappa > 0.0 && t < bestT)) {
                bestKappa = m.kappa;
                bestT = t;
            }
            for (std::size_t w = 0; w < 6; ++w) {
                if (m.wheels[w].minMarginM < margin[w]) {
                    margin[w] = m.wheels[w].minMarginM;
                    marginT[w] = t0 + m.wheels[w].minMarginT;
                }
                joined[w].add(m.wheels[w].stretches, t0);
            }
            if (const double t = t0 + m.headlandT; m.headlandM < worst || (m.headlandM == worst && t < worstT)) {
                worst = m.headlandM;
                worstT = t;
                worstSeg = pieces[k].first + m.headlandSeg;
                worstTau = m.headlandTau;
            }
        }

        for (const std::optional<RowDeviation>& d : rows) {
            if (!d)
                continue;
            r.rows.push_back(*d);
            r.rowDeviationMaxM = std::max(r.rowDeviationMaxM, d->maxM);
            if (d->maxM > sh_.options.rowDeviationToleranceM) {
                const Eigen::Vector2d p = position(d->tS);
                add(r, PathFinding::Severity::Warning, PathFinding::Kind::RowDeviation,
                    QCoreApplication::translate(
                        "sp::PathCheck", "Row %1 bulges %2 off its straight centre line at %3 %4; the tolerance is %5.")
                        .arg(d->row + 1)
                        .arg(cm(d->maxM), atTime(d->tS), where(p), cm(sh_.options.rowDeviationToleranceM)),
                    d->tS, p, d->row);
            }
        }

        r.minRadiusM = bestKappa > 0.0 ? 1.0 / bestKappa : kInf;
        r.minRadiusTS = bestT;
        if (std::isfinite(r.minRadiusM))
            radiusFindings(r);

        const std::array<WheelTrackReport*, 6> tracks = {&r.left,      &r.right,    &r.frontLeft,
                                                         &r.frontRight, &r.rearLeft, &r.rearRight};
        // The tracks' names never reach a message; the wheels' do, so those are translated.
        const std::array<QString, 6> names = {QString(), QString(),
                                              QCoreApplication::translate("sp::PathCheck", "front-left"),
                                              QCoreApplication::translate("sp::PathCheck", "front-right"),
                                              QCoreApplication::translate("sp::PathCheck", "rear-left"),
                                              QCoreApplication::translate("sp::PathCheck", "rear-right")};
        const std::array<WheelSpot, 6> spots = wheelSpots(sh_.vehicle);
        for (std::size_t w = 0; w < 6; ++w) {
            Joined& st = joined[w];
            if (st.on)
                st.close();
            tracks[w]->minMarginM = margin[w];
            tracks[w]->minMarginTS = marginT[w];
            tracks[w]->onBedM = st.total;
            if (!spots[w].isWheel || !(st.total > 0.0))
                continue;
            const std::size_t i = segmentAtTime(st.longestT);
            const Cubic c(segs_[i]);
            const double sigma = sh_.path.isReverse(i) ? -1.0 : 1.0;
            const double tau = std::clamp(st.longestT - t0_[i], 0.0, c.T);
            const Eigen::Vector2d p = c.bodyPoint(tau, sigma * spots[w].lx, sigma * spots[w].ly);
            const QString bedName = st.longestBed >= 0
                                        ? QCoreApplication::translate("sp::PathCheck", "row %1's bed").arg(st.longestBed + 1)
                                        : QCoreApplication::translate("sp::PathCheck", "a bed");
            add(r, PathFinding::Severity::Error, PathFinding::Kind::WheelOnBed,
                QCoreApplication::translate("sp::PathCheck",
                                            "The %1 wheel runs over beds for %2 in all; the longest stretch, %3, "
                                            "starts on %4 at %5 %6.")
                    .arg(names[w], metres(st.total), metres(st.longest), bedName, atTime(st.longestT), where(p)),
                st.longestT, p, st.longestBed);
        }
        r.minLaneMarginM = std::min({r.left.minMarginM, r.right.minMarginM, r.frontLeft.minMarginM, r.frontRight.minMarginM,
                                     r.rearLeft.minMarginM, r.rearRight.minMarginM});
        r.wheelOnBedM = r.frontLeft.onBedM + r.frontRight.onBedM + r.rearLeft.onBedM + r.rearRight.onBedM;

        r.headlandWorstM = worst;
        r.headlandOk = !(worst < 0.0);
        if (!r.headlandOk)
            headlandFinding(r, worstSeg, worstTau, worstT);
        return r;
    }

private:
    static void add(PathReport& r, PathFinding::Severity sev, PathFinding::Kind kind, QString message, double t,
                    Eigen::Vector2d p, int row)
    {
        r.findings.push_back(PathFinding{sev, kind, std::move(message), t, std::move(p), row});
    }

    [[nodiscard]] std::size_t segmentAtTime(double t) const
    {
        const auto it = std::upper_bound(t0_.begin() + 1, t0_.end() - 1, t);
        return static_cast<std::size_t>(it - (t0_.begin() + 1));
    }
    [[nodiscard]] Eigen::Vector2d position(double t) const
    {
        const std::size_t i = segmentAtTime(t);
        return Cubic(segs_[i]).pos(std::clamp(t - t0_[i], 0.0, segs_[i].T));
    }

    void radiusFindings(PathReport& r) const
    {
        const double bestT = r.minRadiusTS;
        const Eigen::Vector2d p = position(bestT);
        const double radius = r.minRadiusM;
        const int row = sh_.path.segmentRow[segmentAtTime(bestT)];
        if (radius < r.vehicleMinRadiusM)
            add(r, PathFinding::Severity::Error, PathFinding::Kind::RadiusBelowPhysical,
                QCoreApplication::translate("sp::PathCheck",
                                            "The path turns with a radius of %1 at %2 %3, tighter than the vehicle "
                                            "can turn: its physical minimum radius is %4 with a steering limit of %5 "
                                            "degrees.")
                    .arg(metres(radius), atTime(bestT), where(p), metres(r.vehicleMinRadiusM))
                    .arg(sh_.vehicle.steerLimitRad * 180.0 / std::numbers::pi, 0, 'f', 1),
                bestT, p, row);
        if (radius < r.rmM)
            add(r, PathFinding::Severity::Warning, PathFinding::Kind::RadiusBelowRm,
                QCoreApplication::translate("sp::PathCheck",
                                            "The path turns with a radius of %1 at %2 %3, tighter than the planning "
                                            "turn radius r_m = %4.")
                    .arg(metres(radius), atTime(bestT), where(p), metres(r.rmM)),
                bestT, p, row);
    }

    void headlandFinding(PathReport& r, std::size_t seg, double tau, double t) const
    {
        // Translated here, not once in a static: the translator is installed after start-up.
        static constexpr std::array<const char*, 4> names = {
            QT_TRANSLATE_NOOP("sp::PathCheck", "front left"), QT_TRANSLATE_NOOP("sp::PathCheck", "front right"),
            QT_TRANSLATE_NOOP("sp::PathCheck", "rear left"), QT_TRANSLATE_NOOP("sp::PathCheck", "rear right")};
        const double halfL = sh_.vehicle.bodyLength / 2.0;
        const double halfW = (sh_.vehicle.track + sh_.vehicle.tyreWidth) / 2.0;
        const std::array<Eigen::Vector2d, 4> cs =
            Cubic(segs_[seg]).corners(tau, sh_.path.isReverse(seg) ? -1.0 : 1.0, halfL, halfW);
        std::size_t worstCorner = 0;
        for (std::size_t k = 1; k < cs.size(); ++k)
            if (sh_.field.boundaryClearance(cs[k]) < sh_.field.boundaryClearance(cs[worstCorner]))
                worstCorner = k;
        add(r, PathFinding::Severity::Error, PathFinding::Kind::OutsideHeadland,
            QCoreApplication::translate("sp::PathCheck",
                                        "During the turn after row %1 the robot's %2 corner leaves the field by %3 "
                                        "at %4 %5.")
                .arg(sh_.path.segmentRow[seg] + 1)
                .arg(QCoreApplication::translate("sp::PathCheck", names[worstCorner]), metres(-r.headlandWorstM),
                     atTime(t), where(cs[worstCorner])),
            t, cs[worstCorner], sh_.path.segmentRow[seg]);
    }

    const Shared& sh_;
    const std::vector<SplineSegment>& segs_;
    std::vector<double> t0_;
};

}  // namespace

PathReport checkPath(const PlannedPath& path, const FieldModel& field, const VehicleFootprint& vehicle,
                     const PathCheckOptions& options, PathCheckCache* cache)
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
    Shared shared{path, field, vehicle, options, {}};
    shared.beds.reserve(field.beds().size());
    for (const Bed& b : field.beds())
        shared.beds.emplace_back(b);
    PathCheckCacheData* data = cache ? cache->d_.get() : nullptr;
    if (data) {
        ExactKey context = contextKey(shared);
        if (context != data->context) {
            data->pieces.clear();
            data->context = std::move(context);
        }
    }
    std::vector<Range> pieces = splitPieces(path);
    const std::vector<PieceMeasure> measures = measureAll(shared, pieces, data);
    PathReport report = Reporter(shared).run(pieces, measures);
    checkSpeeds(path, vehicle, report);
    return report;
}

void checkSpeeds(const PlannedPath& path, const VehicleFootprint& vehicle, PathReport& report)
{
    // A turn slower than this share of the row it leaves is flagged (issue 11, item 3).
    constexpr double kSlowTurnShare = 0.1;
    constexpr int kSpeedSamples = 16;  // intervals per segment where the speed is sampled
    const auto& segments = path.spline.segments();
    const std::vector<double>& knotTimes = path.spline.knotTimes();
    struct Run {
        SegmentRole role = SegmentRole::Row;
        int row = -1;
        double chordM = 0.0, durationS = 0.0;
        double maxSpeed = 0.0, maxT = 0.0;
        Eigen::Vector2d maxAt = Eigen::Vector2d::Zero();
        double midT = 0.0;
        Eigen::Vector2d midAt = Eigen::Vector2d::Zero();
    };
    std::vector<Run> runs;
    for (std::size_t i = 0; i < segments.size(); ++i) {
        const SplineSegment& g = segments[i];
        const SegmentRole role = i < path.roles.size() ? path.roles[i] : SegmentRole::Row;
        const int row = i < path.segmentRow.size() ? path.segmentRow[i] : -1;
        if (runs.empty() || runs.back().role != role || runs.back().row != row)
            runs.push_back(Run{role, row});
        Run& run = runs.back();
        // p'(tau) = b + 2 c tau + 3 d tau^2 per axis (eq. (7)'s cubic).
        const auto speed = [&](double tau) {
            return std::hypot(g.x[1] + (2.0 * g.x[2] + 3.0 * g.x[3] * tau) * tau,
                              g.y[1] + (2.0 * g.y[2] + 3.0 * g.y[3] * tau) * tau);
        };
        const auto position = [&](double tau) {
            return Eigen::Vector2d(g.x[0] + (g.x[1] + (g.x[2] + g.x[3] * tau) * tau) * tau,
                                   g.y[0] + (g.y[1] + (g.y[2] + g.y[3] * tau) * tau) * tau);
        };
        const double h = g.T / kSpeedSamples;
        for (int k = 0; k <= kSpeedSamples; ++k) {
            const double tau = k * h;
            const double v = speed(tau);
            if (v > run.maxSpeed) {
                run.maxSpeed = v;
                run.maxT = knotTimes[i] + tau;
                run.maxAt = position(tau);
            }
        }
        const double before = run.durationS;
        run.chordM += (position(g.T) - position(0.0)).norm();
        run.durationS += g.T;
        // The run's middle in time, where a finding about the whole turn is placed.
        if (before <= run.durationS / 2.0) {
            const double tau = std::clamp(run.durationS / 2.0 - before, 0.0, g.T);
            run.midT = knotTimes[i] + tau;
            run.midAt = position(tau);
        }
    }

    const auto mps = [](double v) { return QString::number(v, 'f', 2); };
    const Run* lastRow = nullptr;
    for (std::size_t r = 0; r < runs.size(); ++r) {
        const Run& run = runs[r];
        const bool isRow = run.role == SegmentRole::Row;
        double& fastest = isRow ? report.rowSpeedMaxMps : report.turnSpeedMaxMps;
        fastest = std::max(fastest, run.maxSpeed);
        const double limit = isRow ? vehicle.maxRowSpeedMps : vehicle.maxTurnSpeedMps;
        if (run.maxSpeed > limit * (1.0 + 1e-9)) {
            PathFinding f;
            f.severity = PathFinding::Severity::Error;
            f.kind = PathFinding::Kind::SpeedAboveLimit;
            f.message = isRow ? QCoreApplication::translate("sp::PathCheck",
                                                            "Row %1 is driven at up to %2 m/s (t = %3 s), faster than the "
                                                            "%4 m/s the robot may drive along a row. Lower the row speed, "
                                                            "or the maximum row speed if the robot and the crop allow it.")
                                    .arg(run.row + 1)
                                    .arg(mps(run.maxSpeed), QString::number(run.maxT, 'f', 1), mps(limit))
                              : QCoreApplication::translate("sp::PathCheck",
                                                            "The turn after row %1 is driven at up to %2 m/s (t = %3 s), "
                                                            "faster than the %4 m/s the robot may drive in a turn. Lower "
                                                            "the turn speed, or the maximum turn speed.")
                                    .arg(run.row + 1)
                                    .arg(mps(run.maxSpeed), QString::number(run.maxT, 'f', 1), mps(limit));
            f.tS = run.maxT;
            f.position = run.maxAt;
            f.row = run.row;
            report.findings.push_back(std::move(f));
        }
        if (isRow) {
            lastRow = &run;
            continue;
        }
        if (lastRow == nullptr || lastRow->durationS <= 0.0 || run.durationS <= 0.0)
            continue;
        // The speeds the timing asks for: the knots' polygon over the time. A spline that loops
        // through a crawling turn drives a longer way, but the turn still crawls.
        const double rowMean = lastRow->chordM / lastRow->durationS;
        const double turnMean = run.chordM / run.durationS;
        if (rowMean <= 0.0)
            continue;
        report.slowestTurnSpeedRatio = std::min(report.slowestTurnSpeedRatio, turnMean / rowMean);
        if (turnMean >= kSlowTurnShare * rowMean)
            continue;
        const Run* next = r + 1 < runs.size() ? &runs[r + 1] : nullptr;
        PathFinding f;
        f.severity = PathFinding::Severity::Warning;
        f.kind = PathFinding::Kind::TurnTooSlow;
        f.message = QCoreApplication::translate("sp::PathCheck",
                                                "The turn from row %1 to row %2 is driven at %3 m/s on average, less than "
                                                "a tenth of row %1's %4 m/s: the robot crawls through the headland. Plan "
                                                "by row and turn speeds rather than one time for every segment.")
                        .arg(run.row + 1)
                        .arg(next ? next->row + 1 : run.row + 1)
                        .arg(QString::number(turnMean, 'f', 3), mps(rowMean));
        f.tS = run.midT;
        f.position = run.midAt;
        f.row = run.row;
        report.findings.push_back(std::move(f));
    }
}

}  // namespace sp
