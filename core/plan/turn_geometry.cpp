#include "plan/turn_geometry.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <optional>

#include <QCoreApplication>

namespace sp {

namespace {

constexpr double kPi = std::numbers::pi;

Eigen::Vector2d dir(double h) { return {std::cos(h), std::sin(h)}; }
double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

double wrapPi(double a)
{
    a = std::remainder(a, 2.0 * kPi);
    return a <= -kPi ? a + 2.0 * kPi : a;
}

/// Position reached after sigma metres of a piece starting at `start`: closed form on lines and
/// arcs; on clothoids (heading quadratic in arc length, Fresnel integrals) 8-point Gauss-Legendre
/// on sub-intervals of at most 1 m over which the heading changes by at most 1 rad. The rule's
/// error term is h^17 (8!)^4 / (17 (16!)^3) |f^(16)| <= 2e-23 h (h |kappa|_max)^16 for
/// f = cos or sin of the heading: far below rounding (docs/uturn.md, "Curvature-continuous bends").
Eigen::Vector2d advance(const Pose2& start, const CurvePiece& piece, double sigma)
{
    const double k0 = piece.kappa0;
    if (piece.kappa1 == k0) {
        if (std::abs(k0) < 1e-12)
            return start.position + sigma * dir(start.heading);
        const double h1 = start.heading + k0 * sigma;
        return start.position +
               Eigen::Vector2d(std::sin(h1) - std::sin(start.heading), std::cos(start.heading) - std::cos(h1)) / k0;
    }
    static constexpr std::array<double, 8> x = {-0.9602898564975363, -0.7966664774136267, -0.5255324099163290,
                                                -0.1834346424956498, 0.1834346424956498,  0.5255324099163290,
                                                0.7966664774136267,  0.9602898564975363};
    static constexpr std::array<double, 8> w = {0.1012285362903763, 0.2223810344533745, 0.3137066458778873,
                                                0.3626837833783620, 0.3626837833783620, 0.3137066458778873,
                                                0.2223810344533745, 0.1012285362903763};
    const double rate = (piece.kappa1 - k0) / piece.lengthM;
    const double kMax = std::max(std::abs(k0), std::abs(k0 + rate * sigma));
    const int n = std::max({1, static_cast<int>(std::ceil(sigma)), static_cast<int>(std::ceil(kMax * sigma))});
    const double h = sigma / n;
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    for (int p = 0; p < n; ++p) {
        const double mid = (p + 0.5) * h;
        for (std::size_t k = 0; k < x.size(); ++k) {
            const double s = mid + 0.5 * h * x[k];
            sum += w[k] * dir(start.heading + k0 * s + 0.5 * rate * s * s);
        }
    }
    return start.position + sum * 0.5 * h;
}

double headingAfter(const Pose2& start, const CurvePiece& piece, double sigma)
{
    const double rate = piece.lengthM > 0.0 ? (piece.kappa1 - piece.kappa0) / piece.lengthM : 0.0;
    return start.heading + piece.kappa0 * sigma + 0.5 * rate * sigma * sigma;
}

/// Displacement of a chain of bends started at heading h0, and the heading it ends with.
Pose2 chainEnd(double h0, const std::vector<double>& phis, const HeadlandTurnShape& shape)
{
    std::vector<CurvePiece> pieces;
    for (double phi : phis)
        appendBend(pieces, phi, shape.radiusM, shape.clothoidM);
    return PieceCurve(Pose2{Eigen::Vector2d::Zero(), h0}, std::move(pieces)).end();
}

/// Solves a u + b v = r for (a, b); nullopt-like NaNs when u and v are parallel.
std::pair<double, double> solve2(const Eigen::Vector2d& u, const Eigen::Vector2d& v, const Eigen::Vector2d& r)
{
    const double det = cross(u, v);
    if (std::abs(det) < 1e-9)
        return {std::nan(""), std::nan("")};
    return {cross(r, v) / det, cross(u, r) / det};
}

}  // namespace

PieceCurve::PieceCurve(const Pose2& start, std::vector<CurvePiece> pieces) : pieces_(std::move(pieces))
{
    pieceStartPose_.reserve(pieces_.size() + 1);
    pieceStartS_.reserve(pieces_.size() + 1);
    pieceStartPose_.push_back(start);
    pieceStartS_.push_back(0.0);
    for (const CurvePiece& p : pieces_) {
        const Pose2& s = pieceStartPose_.back();
        pieceStartPose_.push_back(Pose2{advance(s, p, p.lengthM), headingAfter(s, p, p.lengthM)});
        pieceStartS_.push_back(pieceStartS_.back() + p.lengthM);
    }
}

PieceCurve PieceCurve::placed(const Eigen::Vector2d& origin, double heading, double mirror) const
{
    const double m = mirror < 0.0 ? -1.0 : 1.0;
    const double c = std::cos(heading), sn = std::sin(heading);
    PieceCurve out;
    out.pieces_ = pieces_;
    for (CurvePiece& p : out.pieces_) {
        p.kappa0 *= m;
        p.kappa1 *= m;
    }
    out.pieceStartS_ = pieceStartS_;
    out.pieceStartPose_.reserve(pieceStartPose_.size());
    for (const Pose2& q : pieceStartPose_) {
        const double y = m * q.position.y();
        out.pieceStartPose_.push_back(
            Pose2{origin + Eigen::Vector2d(c * q.position.x() - sn * y, sn * q.position.x() + c * y), heading + m * q.heading});
    }
    return out;
}

std::size_t PieceCurve::pieceAt(double s) const
{
    if (pieces_.size() <= 1)
        return 0;
    const auto it = std::upper_bound(pieceStartS_.begin() + 1, pieceStartS_.end() - 1, s);
    return static_cast<std::size_t>(it - (pieceStartS_.begin() + 1));
}

Pose2 PieceCurve::pose(double s) const
{
    if (pieces_.empty())
        return pieceStartPose_.empty() ? Pose2{} : pieceStartPose_.front();
    s = std::clamp(s, 0.0, length());
    const std::size_t i = pieceAt(s);
    const double sigma = std::clamp(s - pieceStartS_[i], 0.0, pieces_[i].lengthM);
    if (sigma >= pieces_[i].lengthM)
        return pieceStartPose_[i + 1];
    return Pose2{advance(pieceStartPose_[i], pieces_[i], sigma), headingAfter(pieceStartPose_[i], pieces_[i], sigma)};
}

std::vector<PieceCurve::Sample> PieceCurve::samplesEvenly(int n) const
{
    n = std::max(n, 1);
    std::vector<Sample> out;
    out.reserve(static_cast<std::size_t>(n) + 1);
    if (pieces_.empty()) {
        const Pose2 p = pieceStartPose_.empty() ? Pose2{} : pieceStartPose_.front();
        for (int k = 0; k <= n; ++k)
            out.push_back(Sample{0.0, p, dir(p.heading)});
        return out;
    }
    const double len = length();
    std::size_t i = 0;
    std::size_t cached = pieces_.size();  // the piece whose start direction is in c0
    Eigen::Vector2d c0 = Eigen::Vector2d::Zero();
    std::size_t last = pieces_.size();  // the clothoid piece of the sample before
    double lastSigma = 0.0;
    Eigen::Vector2d lastPos = Eigen::Vector2d::Zero();
    for (int k = 0; k <= n; ++k) {
        const double s = k == n ? len : len * k / n;
        // The piece pose(s) takes: the last whose start is at most s.
        while (i + 1 < pieces_.size() && s >= pieceStartS_[i + 1])
            ++i;
        const CurvePiece& p = pieces_[i];
        const Pose2& start = pieceStartPose_[i];
        const double sigma = std::clamp(s - pieceStartS_[i], 0.0, p.lengthM);
        if (sigma >= p.lengthM) {
            const Pose2& e = pieceStartPose_[i + 1];
            out.push_back(Sample{s, e, dir(e.heading)});
            continue;
        }
        if (cached != i) {
            c0 = dir(start.heading);
            cached = i;
        }
        const double k0 = p.kappa0;
        if (p.kappa1 == k0) {
            if (std::abs(k0) < 1e-12) {
                out.push_back(Sample{s, Pose2{start.position + sigma * c0, start.heading}, c0});
            } else {
                const double h = start.heading + k0 * sigma;
                const Eigen::Vector2d d = dir(h);
                const Eigen::Vector2d pos = start.position + Eigen::Vector2d(d.y() - c0.y(), c0.x() - d.x()) / k0;
                out.push_back(Sample{s, Pose2{pos, h}, d});
            }
            continue;
        }
        const double heading = headingAfter(start, p, sigma);
        Eigen::Vector2d pos;
        if (last == i && sigma - lastSigma <= 0.1) {
            // d/dsigma position = dir(theta(sigma)), theta quadratic: 3-point Gauss-Legendre on the step.
            const double rate = (p.kappa1 - k0) / p.lengthM;
            const auto theta = [&](double x) { return start.heading + k0 * x + 0.5 * rate * x * x; };
            const double h = sigma - lastSigma, mid = lastSigma + 0.5 * h, off = 0.5 * h * 0.7745966692414834;
            pos = lastPos + 0.5 * h * ((5.0 / 9.0) * dir(theta(mid - off)) + (8.0 / 9.0) * dir(theta(mid)) +
                                       (5.0 / 9.0) * dir(theta(mid + off)));
        } else {
            pos = advance(start, p, sigma);
        }
        last = i;
        lastSigma = sigma;
        lastPos = pos;
        out.push_back(Sample{s, Pose2{pos, heading}, dir(heading)});
    }
    return out;
}

double PieceCurve::curvature(double s) const
{
    if (pieces_.empty())
        return 0.0;
    s = std::clamp(s, 0.0, length());
    const std::size_t i = pieceAt(s);
    const CurvePiece& p = pieces_[i];
    const double f = p.lengthM > 0.0 ? std::clamp((s - pieceStartS_[i]) / p.lengthM, 0.0, 1.0) : 0.0;
    return p.kappa0 + f * (p.kappa1 - p.kappa0);
}

void appendBend(std::vector<CurvePiece>& pieces, double phiRad, double radiusM, double clothoidM)
{
    const double a = std::abs(phiRad);
    if (a < 1e-12)
        return;
    const double sign = phiRad > 0.0 ? 1.0 : -1.0;
    const double kappa = sign / radiusM;
    // Each full clothoid turns the heading by clothoidM / (2 r).
    if (a >= clothoidM / radiusM) {
        pieces.push_back({clothoidM, 0.0, kappa});
        const double arc = (a - clothoidM / radiusM) * radiusM;
        if (arc > 1e-12)
            pieces.push_back({arc, kappa, kappa});
        pieces.push_back({clothoidM, kappa, 0.0});
        return;
    }
    // Sharpness 1/(r c): a clothoid of length l turns l^2 / (2 r c); two of them turn a.
    const double l = std::sqrt(a * radiusM * clothoidM);
    const double peak = sign * l / (radiusM * clothoidM);
    pieces.push_back({l, 0.0, peak});
    pieces.push_back({l, peak, 0.0});
}

Expected<HeadlandTurn> planHeadlandTurn(const Pose2& from, const Pose2& to, const HeadlandTurnShape& shape)
{
    if (!(shape.radiusM > 0.0) || !(shape.clothoidM > 0.0) || !(shape.minStraightM >= 0.0) ||
        !std::isfinite(shape.radiusM) || !std::isfinite(shape.clothoidM) || !std::isfinite(shape.minStraightM))
        return fail(Error::Kind::Invalid,
                    QCoreApplication::translate(
                        "sp::Planner",
                        "A headland turn needs a finite positive radius (%1 m) and clothoid length (%2 m) "
                        "and a finite non-negative straight run (%3 m).")
                        .arg(shape.radiusM)
                        .arg(shape.clothoidM)
                        .arg(shape.minStraightM));
    const Eigen::Vector2d A = from.position, B = to.position;
    const Eigen::Vector2d u0 = dir(from.heading), u2 = dir(to.heading);
    const double side = cross(u0, B - A);
    if (std::abs(side) < 1e-6)
        return fail(Error::Kind::Geometry,
                    QCoreApplication::translate(
                        "sp::Planner",
                        "The next row starts on the line of the row being left (%1 m off it), so there is "
                        "no side to turn to.")
                        .arg(side, 0, 'g', 3));
    const double sigma = side > 0.0 ? 1.0 : -1.0;  // +1: turn left (counter-clockwise)
    double delta = wrapPi(to.heading - from.heading);
    if (sigma > 0.0 && delta < 0.0)
        delta += 2.0 * kPi;
    if (sigma < 0.0 && delta > 0.0)
        delta -= 2.0 * kPi;
    if (std::abs(delta - sigma * kPi) > kPi / 4.0)
        return fail(Error::Kind::Geometry,
                    QCoreApplication::translate(
                        "sp::Planner",
                        "The next row runs %1 degrees off the direction back along the row being left; a "
                        "headland turn needs it within 45 degrees of antiparallel.")
                        .arg(std::abs(delta - sigma * kPi) * 180.0 / kPi, 0, 'f', 1));

    const double eMin = shape.minStraightM;
    HeadlandTurn turn;
    turn.turnsLeft = sigma > 0.0;
    const auto build = [&](double eOut, const std::vector<double>& phis, double across, double eIn) {
        std::vector<CurvePiece> pieces;
        if (eOut > 0.0)
            pieces.push_back({eOut, 0.0, 0.0});
        appendBend(pieces, phis[0], shape.radiusM, shape.clothoidM);
        if (across > 0.0)
            pieces.push_back({across, 0.0, 0.0});
        for (std::size_t k = 1; k < phis.size(); ++k)
            appendBend(pieces, phis[k], shape.radiusM, shape.clothoidM);
        if (eIn > 0.0)
            pieces.push_back({eIn, 0.0, 0.0});
        return PieceCurve(from, std::move(pieces));
    };

    // Plain U: straight, quarter bend, straight across, the rest of the half turn, straight.
    // The end position is linear in the three straights: e_out u0 + c u1 + e_in u2 = B - A - D1 - D2.
    {
        const double phi1 = sigma * kPi / 2.0, phi2 = delta - phi1;
        const Eigen::Vector2d d1 = chainEnd(from.heading, {phi1}, shape).position;
        const Eigen::Vector2d d2 = chainEnd(from.heading + phi1, {phi2}, shape).position;
        const Eigen::Vector2d u1 = dir(from.heading + phi1);
        const Eigen::Vector2d rest = B - A - d1 - d2;
        auto [c, eIn] = solve2(u1, u2, rest - eMin * u0);
        double eOut = eMin;
        if (eIn < eMin - 1e-9) {
            eIn = eMin;
            std::tie(eOut, c) = solve2(u0, u1, rest - eMin * u2);
        }
        if (std::isfinite(c) && c >= -1e-9 && eOut >= eMin - 1e-9 && eIn >= eMin - 1e-9) {
            turn.straightOutM = std::max(eOut, eMin);
            turn.straightInM = std::max(eIn, eMin);
            turn.acrossM = std::max(c, 0.0);
            turn.curve = build(turn.straightOutM, {phi1, phi2}, turn.acrossM, turn.straightInM);
            return turn;
        }
    }

    // For a family of bend chains with one parameter (the chain alone, without the straights),
    // the straights are linear in the end position and the parameter is the root of the lateral
    // residual (the reach across the rows falls monotonically with it: docs/uturn.md). First with the minimum straight out of the row, else into the next row.
    struct Solved {
        double param, eOut, eIn;
    };
    const auto solveFamily = [&](const auto& chainFor, double lo0, double hi0) -> std::optional<Solved> {
        const auto rest = [&](double q) {
            return Eigen::Vector2d(B - A - PieceCurve(Pose2{Eigen::Vector2d::Zero(), from.heading}, chainFor(q)).end().position);
        };
        for (int fixOut = 1; fixOut >= 0; --fixOut) {
            const auto residual = [&](double q) {
                const Eigen::Vector2d r = rest(q);
                return fixOut ? cross(u2, Eigen::Vector2d(r - eMin * u0)) : cross(u0, Eigen::Vector2d(r - eMin * u2));
            };
            // The root in [lo0, hi0] by the Illinois variant of regula falsi (Dowell and Jarratt,
            // BIT 11, 1971): superlinear, and it keeps the bracket, so it cannot leave the family.
            double a = lo0, b = hi0;
            double fa = residual(a), fb = residual(b);
            if (!(fa * fb <= 0.0))
                continue;
            double q = fa == 0.0 ? a : b;
            int kept = 0;  // which end was kept last: -1 a, +1 b
            for (int it = 0; it < 100 && fa != 0.0 && fb != 0.0 && std::abs(b - a) > 1e-13; ++it) {
                double c = (a * fb - b * fa) / (fb - fa);
                if (!(c > std::min(a, b) && c < std::max(a, b)))
                    c = 0.5 * (a + b);
                const double fc = residual(c);
                q = c;
                if (fc == 0.0)
                    break;
                if ((fc < 0.0) == (fb < 0.0)) {
                    b = c;
                    fb = fc;
                    if (kept == -1)
                        fa *= 0.5;
                    kept = -1;
                } else {
                    a = c;
                    fa = fc;
                    if (kept == +1)
                        fb *= 0.5;
                    kept = +1;
                }
                if (std::abs(fc) < 1e-15)
                    break;
            }
            const Eigen::Vector2d r = rest(q);
            const double eOut = fixOut ? eMin : u0.dot(r - eMin * u2);
            const double eIn = fixOut ? u2.dot(r - eMin * u0) : eMin;
            if (eOut >= eMin - 1e-9 && eIn >= eMin - 1e-9)
                return Solved{q, std::max(eOut, eMin), std::max(eIn, eMin)};
        }
        return std::nullopt;
    };
    const auto withStraights = [&](const Solved& sol, std::vector<CurvePiece> chain) {
        std::vector<CurvePiece> pieces;
        pieces.push_back({sol.eOut, 0.0, 0.0});
        pieces.insert(pieces.end(), chain.begin(), chain.end());
        pieces.push_back({sol.eIn, 0.0, 0.0});
        turn.straightOutM = sol.eOut;
        turn.straightInM = sol.eIn;
        turn.curve = PieceCurve(from, std::move(pieces));
        return turn;
    };

    // U without the straight across, for rows closer than two quarter bends reach: the two
    // quarter bends merge, the curvature dipping from 1/r to (1 - lambda)/r between their arcs
    // (lambda = 1: two full quarter bends touching; lambda = 0: one half-turn bend).
    const double kappa = sigma / shape.radiusM;
    const auto dipChain = [&](double lambda) {
        const double lc = shape.clothoidM;
        const double km = kappa * (1.0 - lambda);
        const double ld = lc * lambda;
        const double clothoidTurn = lc * std::abs(kappa) + ld * (std::abs(kappa) + std::abs(km));
        const double arcTurn = std::max(0.0, kPi - clothoidTurn);
        const double arc1 = arcTurn / 2.0, arc2 = std::max(0.0, std::abs(delta) - clothoidTurn - arc1);
        std::vector<CurvePiece> pieces{{lc, 0.0, kappa}};
        if (arc1 > 0.0)
            pieces.push_back({arc1 * shape.radiusM, kappa, kappa});
        if (ld > 0.0) {
            pieces.push_back({ld, kappa, km});
            pieces.push_back({ld, km, kappa});
        }
        if (arc2 > 0.0)
            pieces.push_back({arc2 * shape.radiusM, kappa, kappa});
        pieces.push_back({lc, kappa, 0.0});
        return pieces;
    };
    if (2.0 * shape.clothoidM / shape.radiusM < std::abs(delta)) {
        if (auto sol = solveFamily(dipChain, 0.0, 1.0))
            return withStraights(*sol, dipChain(sol->param));
    }

    // Omega: bend away from the next row by beta, the big bend sigma (pi + 2 beta) (adjusted for
    // rows not exactly antiparallel), bend away by beta again.
    const auto omegaChain = [&](double beta) {
        std::vector<CurvePiece> pieces;
        for (double phi : {-sigma * beta, delta + 2.0 * sigma * beta, -sigma * beta})
            appendBend(pieces, phi, shape.radiusM, shape.clothoidM);
        return pieces;
    };
    if (auto sol = solveFamily(omegaChain, 0.0, kPi / 2.0 - 1e-6)) {
        turn.omega = true;
        turn.bulbRad = sol->param;
        return withStraights(*sol, omegaChain(sol->param));
    }
    return fail(Error::Kind::Geometry,
                QCoreApplication::translate(
                    "sp::Planner",
                    "Neither a U nor an omega turn of radius %1 m with %2 m clothoids and at least %3 m "
                    "straight at each end joins the row end to the next row's start.")
                    .arg(shape.radiusM, 0, 'f', 3)
                    .arg(shape.clothoidM, 0, 'f', 2)
                    .arg(eMin, 0, 'f', 2));
}

}  // namespace sp
