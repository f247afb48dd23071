#pragma once

#include "common/error.h"

#include <Eigen/Core>

#include <vector>

namespace sp {

/// A position with a direction of travel, local frame: metres, heading in rad counter-clockwise from +x.
struct Pose2 {
    Eigen::Vector2d position = Eigen::Vector2d::Zero();
    double heading = 0.0;
};

/// A piece of a plane curve whose curvature changes linearly with arc length: a straight line
/// (0 -> 0), a circular arc (k -> k) or a clothoid (k0 -> k1). 1/m, signed, left turns positive.
struct CurvePiece {
    double lengthM = 0.0;
    double kappa0 = 0.0;
    double kappa1 = 0.0;
};

/// A curve made of CurvePieces, arc-length parameterised, from a start pose. Where consecutive
/// pieces meet with the same curvature the curvature is continuous: no steering step
/// (docs/uturn.md, "Straight-rows turn").
class PieceCurve {
public:
    PieceCurve() = default;
    PieceCurve(const Pose2& start, std::vector<CurvePiece> pieces);

    [[nodiscard]] double length() const { return pieceStartS_.empty() ? 0.0 : pieceStartS_.back(); }
    [[nodiscard]] const std::vector<CurvePiece>& pieces() const { return pieces_; }
    /// Arc length at the start of each piece and the total length, size pieces().size() + 1.
    [[nodiscard]] const std::vector<double>& pieceStarts() const { return pieceStartS_; }
    /// Pose at arc length s (clamped to [0, length()]).
    [[nodiscard]] Pose2 pose(double s) const;
    /// Curvature at arc length s, 1/m.
    [[nodiscard]] double curvature(double s) const;
    [[nodiscard]] Pose2 end() const { return pose(length()); }

    /// The curve moved rigidly: mirrored across its x axis first if `mirror` < 0 (curvatures
    /// negated), then turned by `heading` and moved by `origin`. Its piece start poses are mapped,
    /// not integrated again: a turn designed in its own frame is placed in the field for a fraction
    /// of the cost of building it there (they agree to rounding, about 1e-15 m).
    [[nodiscard]] PieceCurve placed(const Eigen::Vector2d& origin, double heading, double mirror) const;

    /// A pose on the curve with the unit vector of its heading.
    struct Sample {
        double s = 0.0;  ///< arc length, m
        Pose2 pose;
        Eigen::Vector2d direction;  ///< (cos, sin) of pose.heading
    };
    /// The poses at s = length() k / n, k = 0 ... n, as pose(s) gives them to rounding but for a
    /// fraction of the cost (the fit tests sample every turn they try): lines and arcs in closed
    /// form from their piece's start, a clothoid from the sample before by 3-point Gauss-Legendre
    /// while the step is at most 0.1 m (rounding-level differences, 1e-11 m, from pose(s)), otherwise from the piece's
    /// start as pose(s) does.
    [[nodiscard]] std::vector<Sample> samplesEvenly(int n) const;

private:
    [[nodiscard]] std::size_t pieceAt(double s) const;

    std::vector<CurvePiece> pieces_;
    std::vector<Pose2> pieceStartPose_;
    std::vector<double> pieceStartS_;
};

/// Appends a bend turning the heading by `phiRad` (signed, left positive) with the tightest radius
/// `radiusM`: clothoid 0 -> 1/r over `clothoidM`, arc, clothoid back to 0 (curvature continuous at
/// both ends). A bend too small for two full clothoids is two shorter clothoids with the same
/// sharpness 1/(r clothoidM), peaking below 1/r.
void appendBend(std::vector<CurvePiece>& pieces, double phiRad, double radiusM, double clothoidM);

/// Shape parameters of a headland turn.
struct HeadlandTurnShape {
    double radiusM = 2.5;        ///< tightest radius of every bend, m
    double clothoidM = 1.0;      ///< length of each clothoid from straight to 1/radius, m
    double minStraightM = 1.3;   ///< shortest straight run out of the row end and into the next row's start, m
};

/// A turn from the end of one row to the start of the next, curvature continuous.
struct HeadlandTurn {
    PieceCurve curve;
    bool omega = false;         ///< bulb turn (rows closer than a half-turn bend reaches); otherwise a U
    bool turnsLeft = false;     ///< the next row lies left of the direction of travel
    double straightOutM = 0.0;  ///< straight run beyond the row end, m
    double straightInM = 0.0;   ///< straight run into the next row's start, m
    double acrossM = 0.0;       ///< U only: straight piece across the headland between the two quarter bends, m (0 for a dipped U)
    double bulbRad = 0.0;       ///< omega only: angle turned away from the next row at either side, rad
};

/// Plans the turn from `from` (the row end, heading along the row) to `to` (the next row's start,
/// heading along the next row), in the first shape that joins them (docs/uturn.md): a U,
/// straight - quarter bend - straight across - quarter bend - straight; for closer rows a U whose
/// two quarter bends merge, the curvature dipping between their arcs; for rows closer still an
/// omega, straight - bend away - big bend - bend away - straight. Solves the straights (and the
/// dip or the bulb angle) so that the curve ends exactly at `to`. Fails with Error::Kind::Geometry when the next row is not roughly antiparallel (within
/// 45 degrees) or lies on the row's own line, or the shape has no solution.
[[nodiscard]] Expected<HeadlandTurn> planHeadlandTurn(const Pose2& from, const Pose2& to, const HeadlandTurnShape& shape);

}  // namespace sp
