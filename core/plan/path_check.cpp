#include "plan/path_check.h"

#include <QCoreApplication>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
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
    std::vector<std::optional<Sample>> samples(static_cast<std::size_t>(n) + 1);
    std::vector<int> probed;  // the grid points sampled, so that the candidates need not scan the grid
    auto tauAt = [&](int k) { return k == n ? hi : lo + (hi - lo) * k / n; };
    auto at = [&](int k) -> const Sample& {
        std::optional<Sample>& s = samples[static_cast<std::size_t>(k)];
        if (!s) {
            probed.push_back(k);
            s = probe(tauAt(k));
            if (s->value < best.value || (s->value == best.value && tauAt(k) < best.tau))
                best = {s->value, tauAt(k)};
        }
        return *s;
    };
    std::vector<std::pair<int, int>> stack{{0, n}};
    while (!stack.empty()) {
        const auto [k0, k1] = stack.back();
        stack.pop_back();
        const Sample& s0 = at(k0);
        const Sample& s1 = at(k1);
        if (k1 - k0 <= 1)
            continue;
        if (lower(tauAt(k0), tauAt(k1), s0, s1) >= std::min(bound, best.value))
            continue;
        const int mid = k0 + (k1 - k0) / 2;
        stack.push_back({mid, k1});
        stack.push_back({k0, mid});
    }
    auto sampled = [&](int k) {
        const std::optional<Sample>& s = samples[static_cast<std::size_t>(k)];
        return s ? s->value : kNaN;
    };
    std::vector<int> candidates;
    std::sort(probed.begin(), probed.end());
    for (int k : probed) {
        const double fk = sampled(k);
        // A neighbour left out was proven no lower than the bound.
        const bool belowLeft = k == 0 || std::isnan(sampled(k - 1)) || fk <= sampled(k - 1);
        const bool belowRight = k == n || std::isnan(sampled(k + 1)) || fk <= sampled(k + 1);
        if (belowLeft && belowRight && fk < bound)
            candidates.push_back(k);
    }
    std::sort(candidates.begin(), candidates.end(), [&](int i, int j) { return sampled(i) < sampled(j); });
    if (candidates.size() > kMaxRefinements)
        candidates.resize(kMaxRefinements);
    for (int k : candidates) {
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

// A wheel's stretches over the beds, which may run on across knots.
struct Stretches {
    double total = 0.0;
    bool on = false;
    double current = 0.0, currentT = 0.0;
    int currentBed = -1;
    double longest = 0.0, longestT = 0.0;
    int longestBed = -1;

    void open(double t, int bed)
    {
        on = true;
        current = 0.0;
        currentT = t;
        currentBed = bed;
    }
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
    // The state at a knot: a stretch open at the end of the last segment goes on if the wheel is
    // on a bed at the start of this one (it always is, but for rounding: the path is continuous).
    void atKnot(bool onBed, double t, int bed)
    {
        if (onBed && !on)
            open(t, bed);
        else if (!onBed && on)
            close();
    }
};

class Checker {
public:
    Checker(const PlannedPath& path, const FieldModel& field, const VehicleFootprint& vehicle,
            const PathCheckOptions& options)
        : path_(path), field_(field), vehicle_(vehicle), options_(options), segs_(path.spline.segments())
    {
        t0_.reserve(segs_.size() + 1);
        t0_.push_back(0.0);
        for (const SplineSegment& s : segs_)
            t0_.push_back(t0_.back() + s.T);
        lengths_.assign(segs_.size(), kNaN);
        for (const Bed& b : field.beds())
            beds_.emplace_back(b);
        describeSegments();
        groupSegments();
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

    [[nodiscard]] bool isRow(std::size_t i) const { return path_.roles[i] == SegmentRole::Row; }
    [[nodiscard]] const Row& rowOf(std::size_t i) const
    {
        return field_.rows()[static_cast<std::size_t>(path_.segmentRow[i])];
    }

    void add(PathFinding::Severity sev, PathFinding::Kind kind, QString message, double t, Eigen::Vector2d p, int row)
    {
        report_.findings.push_back(PathFinding{sev, kind, std::move(message), t, std::move(p), row});
    }

    // Bounding box, speed, yaw-rate and curvature bounds (Bernstein coefficients of N and D over the
    // segment, see CurvePolys), direction, and for Row segments whether they run parallel to the bed.
    void describeSegments()
    {
        info_.resize(segs_.size());
        for (std::size_t i = 0; i < segs_.size(); ++i) {
            const Cubic c = cubic(i);
            SegmentInfo& s = info_[i];
            s.sigma = path_.isReverse(i) ? -1.0 : 1.0;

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
            const BedFrame& bed = beds_[static_cast<std::size_t>(path_.segmentRow[i])];
            const Eigen::Vector2d u = bed.u, n = leftNormal(u);
            const double e1 = n.dot(c.b), e2 = n.dot(c.c), e3 = n.dot(c.d);
            const bool constantLateral =
                std::abs(e1) * c.T + std::abs(e2) * c.T * c.T + std::abs(e3) * c.T * c.T * c.T <= kParallelToleranceM;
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
                         path_.segmentRow[i] != path_.segmentRow[groups_.back().first] ||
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
        std::vector<RowDeviation> perRow(field_.rows().size());
        std::vector<bool> seen(field_.rows().size(), false);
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
            const auto r = static_cast<std::size_t>(path_.segmentRow[i]);
            RowDeviation& dev = perRow[r];
            if (!seen[r]) {
                seen[r] = true;
                dev = RowDeviation{static_cast<int>(r), -1.0, t0_[i]};
            }
            for (std::size_t j = 0; j < count; ++j) {
                const double off = std::abs(lateral(taus[j]));
                if (off > dev.maxM)
                    dev = RowDeviation{static_cast<int>(r), off, t0_[i] + taus[j]};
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
                    dev.tS, p, static_cast<int>(r));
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
        return cubic(i).pos(std::clamp(t - t0_[i], 0.0, segs_[i].T));
    }

    // Global time `arc` metres of path after (arc > 0) or before (arc < 0) local time tau of
    // segment i, clamped to the path: Gauss-Legendre arc length, bisection in time.
    [[nodiscard]] double timeAtArcFrom(std::size_t i, double tau, double arc) const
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
                if (i + 1 == segs_.size())
                    return t0_.back();
                ++i;
                tau = 0.0;
            } else {
                if (i == 0)
                    return 0.0;
                --i;
                tau = segs_[i].T;
            }
        }
    }

    // The radius check leaves out restEndExclusionM of arc on either side of every instant where the
    // path is at rest (docs/field-and-checks.md, "Rest ends"): the clamped ends, every knot where it
    // stops (the cusp between a forward and a reverse leg) and any instant inside a segment where
    // both velocity components vanish. Global time intervals, sorted.
    [[nodiscard]] std::vector<Interval> restExclusions() const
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
        std::erase_if(whole, [&](std::size_t i) { return info_[i].kappaMax <= bestKappa; });
        std::sort(whole.begin(), whole.end(), [&](std::size_t a, std::size_t b) {
            return info_[a].kappaMax > info_[b].kappaMax || (info_[a].kappaMax == info_[b].kappaMax && a < b);
        });
        for (std::size_t i : whole) {
            if (info_[i].kappaMax <= bestKappa)
                break;
            const Extremum e = maxAbsCurvature(cubic(i), 0.0, segs_[i].T);
            consider(e.value, t0_[i] + e.tau);
        }
        report_.minRadiusM = bestKappa > 0.0 ? 1.0 / bestKappa : kInf;
        report_.minRadiusTS = bestT;
        if (!std::isfinite(report_.minRadiusM))
            return;
        const Eigen::Vector2d p = position(bestT);
        const double r = report_.minRadiusM;
        const int row = path_.segmentRow[segmentAtTime(bestT)];
        if (r < report_.vehicleMinRadiusM)
            add(PathFinding::Severity::Error, PathFinding::Kind::RadiusBelowPhysical,
                QCoreApplication::translate("sp::PathCheck",
                                            "The path turns with a radius of %1 at %2 %3, tighter than the vehicle "
                                            "can turn: its physical minimum radius is %4 with a steering limit of %5 "
                                            "degrees.")
                    .arg(metres(r), atTime(bestT), where(p), metres(report_.vehicleMinRadiusM))
                    .arg(vehicle_.steerLimitRad * 180.0 / std::numbers::pi, 0, 'f', 1),
                bestT, p, row);
        if (r < report_.rmM)
            add(PathFinding::Severity::Warning, PathFinding::Kind::RadiusBelowRm,
                QCoreApplication::translate("sp::PathCheck",
                                            "The path turns with a radius of %1 at %2 %3, tighter than the planning "
                                            "turn radius r_m = %4.")
                    .arg(metres(r), atTime(bestT), where(p), metres(report_.rmM)),
                bestT, p, row);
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
        // Lane margin on Row segments, READING-NOTES §3 (the paper's "> w_f" read as w_f/2).
        const double clear = field_.params().wf / 2.0 + tyreHalf;
        struct Wheel {
            double lx, ly;
            WheelTrackReport* out;
            QString name;  // the tracks' names never reach a message; the wheels' do, so those are translated
            bool isWheel;
            Stretches st{};
        };
        std::array<Wheel, 6> wheels = {{
            {0.0, +half, &report_.left, QStringLiteral("left"), false},
            {0.0, -half, &report_.right, QStringLiteral("right"), false},
            {+axle, +half, &report_.frontLeft, QCoreApplication::translate("sp::PathCheck", "front-left"), true},
            {+axle, -half, &report_.frontRight, QCoreApplication::translate("sp::PathCheck", "front-right"), true},
            {-axle, +half, &report_.rearLeft, QCoreApplication::translate("sp::PathCheck", "rear-left"), true},
            {-axle, -half, &report_.rearRight, QCoreApplication::translate("sp::PathCheck", "rear-right"), true},
        }};
        for (Wheel& w : wheels)
            w.out->minMarginM = kInf;
        auto lowerMargin = [](WheelTrackReport& out, double margin, double t) {
            if (margin < out.minMarginM) {
                out.minMarginM = margin;
                out.minMarginTS = t;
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
            const BedFrame& bed = beds_[static_cast<std::size_t>(path_.segmentRow[i])];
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
            const int own = path_.segmentRow[i];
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
                            w.st.atKnot(false, t0_[i], -1);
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
                    w.st.atKnot(over && tauA == 0.0, t0_[i], own);
                    if (!over)
                        continue;
                    if (tauA > 0.0)
                        w.st.open(t0_[i] + tauA, own);
                    w.st.current += std::abs(along(tauB) - along(tauA));
                    if (tauB < c.T)
                        w.st.close();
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
                    // Certified sparse sampling: the margin moves no faster than the wheel, so between
                    // two samples alongside the bed it is at least (f(a) + f(b) - L (b - a)) / 2; a stretch
                    // that cannot go below the margin found so far is not sampled. Where a sample is not
                    // alongside the bed nothing is known, and the grid is sampled there.
                    const double lipschitz = pointSpeedMax(info, bx, by);
                    const Extremum m = boundedMinimum(
                        [&](double tau) { return Value{margin(tau)}; }, margin,
                        [&](double a, double b, const Value& fa, const Value& fb) {
                            if (fa.value >= kNotAlongside || fb.value >= kNotAlongside || !std::isfinite(lipschitz))
                                return -kInf;
                            return 0.5 * (fa.value + fb.value - lipschitz * (b - a));
                        },
                        0.0, c.T, samples(i), w.out->minMarginM);
                    if (m.value < kNotAlongside)
                        lowerMargin(*w.out, m.value, t0_[i] + m.tau);
                }
            }
            for (Wheel& w : wheels) {
                if (near.empty())
                    w.st.atKnot(false, t0_[i], -1);
                else
                    scanBeds(i, c, near, info.sigma * w.lx, info.sigma * w.ly, tyreHalf, w.st);
            }
        }

        for (Wheel& w : wheels) {
            Stretches& st = w.st;
            if (st.on)
                st.close();
            w.out->onBedM = st.total;
            if (!w.isWheel || !(w.out->onBedM > 0.0))
                continue;
            const std::size_t i = segmentAtTime(st.longestT);
            const Cubic c = cubic(i);
            const double tau = std::clamp(st.longestT - t0_[i], 0.0, c.T);
            const Eigen::Vector2d p = c.bodyPoint(tau, info_[i].sigma * w.lx, info_[i].sigma * w.ly);
            const QString bedName = st.longestBed >= 0
                                        ? QCoreApplication::translate("sp::PathCheck", "row %1's bed").arg(st.longestBed + 1)
                                        : QCoreApplication::translate("sp::PathCheck", "a bed");
            add(PathFinding::Severity::Error, PathFinding::Kind::WheelOnBed,
                QCoreApplication::translate("sp::PathCheck",
                                            "The %1 wheel runs over beds for %2 in all; the longest stretch, %3, "
                                            "starts on %4 at %5 %6.")
                    .arg(w.name, metres(w.out->onBedM), metres(st.longest), bedName, atTime(st.longestT), where(p)),
                st.longestT, p, st.longestBed);
        }
        report_.minLaneMarginM = std::min({report_.left.minMarginM, report_.right.minMarginM, report_.frontLeft.minMarginM,
                                           report_.frontRight.minMarginM, report_.rearLeft.minMarginM,
                                           report_.rearRight.minMarginM});
        report_.wheelOnBedM =
            report_.frontLeft.onBedM + report_.frontRight.onBedM + report_.rearLeft.onBedM + report_.rearRight.onBedM;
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
        auto distance = [&](double tau) {
            const Eigen::Vector2d q = c.bodyPoint(tau, bx, by);
            double d = kInf;
            for (int b : near)
                d = std::min(d, beds_[static_cast<std::size_t>(b)].distance(q, tyreHalf));
            return d;
        };
        // Arc length of the wheel's path over [lo, hi]: Gauss-Legendre on up to 64 pieces, about 16
        // over the whole segment (the integrand is smooth within a segment), so that a long stretch on
        // a bed costs one integral, not one per grid step.
        auto arc = [&](double lo, double hi) {
            const int pieces = std::clamp(static_cast<int>(std::ceil(16.0 * (hi - lo) / c.T)), 2, 64);
            return integrate([&](double tau) { return c.bodySpeed(tau, bx, by); }, lo, hi, pieces);
        };
        const double L = pointSpeedMax(info_[i], bx, by);
        if (const double d0 = distance(0.0), d1 = distance(c.T); d0 > 0.0 && d1 > 0.0 && d0 + d1 > L * c.T) {
            st.atKnot(false, t0_[i], -1);  // off every bed over the whole segment
            return;
        }
        const int n = samples(i);
        auto tauAt = [&](int k) { return k == n ? c.T : c.T * k / n; };

        int prevBed = bedOf(0.0);
        st.atKnot(prevBed >= 0, t0_[i], prevBed);
        // Grid intervals in order; a whole run of them is skipped where the wheel provably stays off.
        std::vector<std::pair<int, int>> stack{{0, n}};
        std::vector<double> dist(static_cast<std::size_t>(n) + 1, kNaN);
        auto distAt = [&](int k) {
            double& v = dist[static_cast<std::size_t>(k)];
            if (std::isnan(v))
                v = distance(tauAt(k));
            return v;
        };
        int done = 0;  // the grid index up to which the state is known: prevBed is the bed there
        double onSince = prevBed >= 0 ? 0.0 : kNaN;  // where the stretch on a bed still to be measured began
        while (!stack.empty()) {
            const auto [k0, k1] = stack.back();
            stack.pop_back();
            if (k1 - k0 > 1) {
                const double d0 = distAt(k0), d1 = distAt(k1);
                if (d0 > 0.0 && d1 > 0.0 && d0 + d1 > L * (tauAt(k1) - tauAt(k0))) {
                    done = k1;
                    prevBed = -1;
                    continue;
                }
                // Provably inside a bed all along (the signed distance is 1-Lipschitz and the beds do
                // not overlap): the stretch on it goes on, measured when it ends.
                if (d0 < 0.0 && d1 < 0.0 && -(d0 + d1) > L * (tauAt(k1) - tauAt(k0)) && prevBed >= 0) {
                    done = k1;
                    continue;
                }
                const int mid = k0 + (k1 - k0) / 2;
                stack.push_back({mid, k1});
                stack.push_back({k0, mid});
                continue;
            }
            // One grid step, as dense sampling takes it (intervals come in order: done == k0).
            const double prevTau = tauAt(done), tau = tauAt(k1);
            const int curBed = bedOf(tau);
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
            const Cubic c = cubic(i);
            const Eigen::Vector2d p = c.pos(tau), u = info_[i].sigma * c.tangent(tau), n = leftNormal(u);
            const BoundaryPatch& patch = *groups_[info_[i].group].patch;
            Probe pr;
            pr.q = {p + halfL * u + halfW * n, p + halfL * u - halfW * n, p - halfL * u + halfW * n,
                    p - halfL * u - halfW * n};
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

        report_.headlandWorstM = kInf;
        double worstT = 0.0;
        std::size_t worstSeg = 0;
        double worstTau = 0.0;
        auto consider = [&](double value, std::size_t i, double tau) {
            const double t = t0_[i] + tau;
            if (value < report_.headlandWorstM || (value == report_.headlandWorstM && t < worstT)) {
                report_.headlandWorstM = value;
                worstT = t;
                worstSeg = i;
                worstTau = tau;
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
        auto cornersAt = [&](std::size_t i, double tau) {
            const Cubic c = cubic(i);
            const Eigen::Vector2d p = c.pos(tau), u = info_[i].sigma * c.tangent(tau), n = leftNormal(u);
            return std::array<Eigen::Vector2d, 4>{p + halfL * u + halfW * n, p + halfL * u - halfW * n,
                                                  p - halfL * u + halfW * n, p - halfL * u - halfW * n};
        };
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
            std::erase_if(candidates, [&](const Candidate& cand) { return cand.lower >= report_.headlandWorstM; });
        }
        std::sort(candidates.begin(), candidates.end(), byLower);
        std::size_t reached = 0;
        for (; reached < candidates.size() && candidates[reached].lower < report_.headlandWorstM; ++reached) {
            atStart(candidates[reached].seg);
            atEnd(candidates[reached].seg);
        }
        candidates.resize(reached);
        // 2. Their bounds from the knot samples; 3. the segments that can still hold a lower value,
        //    lowest bound first, searched.
        std::vector<Candidate> open;
        for (const Candidate& cand : candidates) {
            if (cand.lower >= report_.headlandWorstM)
                continue;
            const std::size_t i = cand.seg;
            // atStart and atEnd may grow `probes`: take copies before the next call.
            const Probe a = atStart(i);
            const Probe b = atEnd(i);
            const double lower = lowerBound(i, cornerSpeeds(i), segs_[i].T, a, b, report_.headlandWorstM);
            if (lower < report_.headlandWorstM)
                open.push_back({i, lower});
        }
        std::sort(open.begin(), open.end(), byLower);
        for (const Candidate& cand : open) {
            if (cand.lower >= report_.headlandWorstM)
                break;
            const std::size_t i = cand.seg;
            const std::array<double, 4> speeds = cornerSpeeds(i);
            const Extremum e = boundedMinimum(
                [&](double tau) { return probe(i, tau); }, [&](double tau) { return probe(i, tau).value; },
                [&](double ta, double tb, const Probe& a, const Probe& b) {
                    return lowerBound(i, speeds, tb - ta, a, b, report_.headlandWorstM);
                },
                0.0, segs_[i].T, samples(i), report_.headlandWorstM);
            if (std::isfinite(e.value))
                consider(e.value, i, e.tau);
        }
        report_.headlandOk = !(report_.headlandWorstM < 0.0);
        if (report_.headlandOk)
            return;
        // Translated here, not once in a static: the translator is installed after start-up.
        static constexpr std::array<const char*, 4> names = {
            QT_TRANSLATE_NOOP("sp::PathCheck", "front left"), QT_TRANSLATE_NOOP("sp::PathCheck", "front right"),
            QT_TRANSLATE_NOOP("sp::PathCheck", "rear left"), QT_TRANSLATE_NOOP("sp::PathCheck", "rear right")};
        const auto cs = probe(worstSeg, worstTau).q;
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
            worstT, cs[worstCorner], path_.segmentRow[worstSeg]);
    }

    const PlannedPath& path_;
    const FieldModel& field_;
    const VehicleFootprint& vehicle_;
    const PathCheckOptions& options_;
    const std::vector<SplineSegment>& segs_;
    std::vector<double> t0_;               // start time of each segment, and the end time, s
    mutable std::vector<double> lengths_;  // arc length of each segment, m (NaN until needed)
    std::vector<BedFrame> beds_;
    std::vector<SegmentInfo> info_;
    std::vector<Group> groups_;
    std::vector<std::size_t> segBedsBegin_;  // segment i's beds: segBeds_[segBedsBegin_[i], segBedsBegin_[i + 1])
    std::vector<int> segBeds_;
    PathReport report_;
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
