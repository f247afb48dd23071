#pragma once

#include <numbers>

namespace sp {

/// Result of inverting the tyre model.
struct SlipForForce {
    double alpha = 0.0;    ///< slip angle, rad, that gives the (possibly limited) force
    double force = 0.0;    ///< the force that alpha gives, N: the request, or its limited value
    bool limited = false;  ///< true if the request exceeded what the tyre can give and was limited
};

/// Brush / Fiala-type lateral tyre force of one axle, eqs. (16)-(17) as corrected in
/// READING-NOTES §4, with the axle's own normal load:
///   F(alpha) = -C alpha                                          for C |alpha| <= mu N / 2,
///   F(alpha) = -mu N sgn(alpha) (1 - mu N / (4 C |alpha|))        otherwise.
/// F is continuous and has a continuous slope at the switch, is odd and strictly decreasing in
/// alpha, and |F| < mu N (approached as |alpha| -> infinity). Units: rad, N, N/rad.
class TyreModel {
public:
    /// The slip angle beyond which the inversion refuses to go by default: 90 deg. A larger angle is
    /// not a slip angle any more (the wheel would roll backwards), and the model's saturated branch
    /// would need |alpha| -> infinity to reach mu N.
    static constexpr double kDefaultMaxSlipRad = std::numbers::pi / 2.0;

    /// C_alpha (N/rad, > 0), mu (> 0), normal load N (N, > 0); not checked here (validate the
    /// VehicleParams they come from).
    TyreModel(double cAlpha, double mu, double normalLoad);

    /// Lateral force at slip angle alpha (rad), N; sign opposite to alpha. Never NaN for finite alpha.
    /// Inline: the plant evaluates it eight times per RK4 step.
    [[nodiscard]] double force(double alpha) const
    {
        const double a = alpha < 0.0 ? -alpha : alpha;
        if (cAlpha_ * a <= 0.5 * muN_)
            return -cAlpha_ * alpha;  // eq. (16), linear range
        // eq. (17) as corrected in READING-NOTES §4; a > mu N / (2 C) > 0 here, no division by zero.
        const double f = muN_ * (1.0 - muN_ / (4.0 * cAlpha_ * a));
        return alpha > 0.0 ? -f : f;
    }
    /// d F / d alpha (N/rad), always < 0: -C in the linear range.
    [[nodiscard]] double slope(double alpha) const;
    /// The slip angle (rad, >= 0) where the linear range ends, mu N / (2 C).
    [[nodiscard]] double switchSlip() const { return 0.5 * muN_ / cAlpha_; }
    /// The supremum of |F|, mu N (N); never reached at a finite slip angle.
    [[nodiscard]] double maxLateralForce() const { return muN_; }

    /// The slip angle that gives the lateral force `force` (N). If |force| exceeds
    /// |F(maxSlipRad)| (maxSlipRad > 0, rad), the force is limited to that value with its sign and
    /// `limited` is set. A NaN request gives alpha = 0, force = 0 and limited = true.
    [[nodiscard]] SlipForForce slipForForce(double force, double maxSlipRad = kDefaultMaxSlipRad) const;

    [[nodiscard]] double cAlpha() const { return cAlpha_; }
    [[nodiscard]] double muN() const { return muN_; }

private:
    double cAlpha_;
    double muN_;
};

}  // namespace sp
