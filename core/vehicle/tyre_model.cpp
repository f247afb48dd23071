#include "vehicle/tyre_model.h"

#include <cmath>

namespace sp {

TyreModel::TyreModel(double cAlpha, double mu, double normalLoad)
    : cAlpha_(cAlpha)
    , muN_(mu * normalLoad)
{
}

double TyreModel::slope(double alpha) const
{
    const double a = std::abs(alpha);
    if (cAlpha_ * a <= 0.5 * muN_)
        return -cAlpha_;
    return -muN_ * muN_ / (4.0 * cAlpha_ * a * a);
}

SlipForForce TyreModel::slipForForce(double force, double maxSlipRad) const
{
    SlipForForce r;
    if (!std::isfinite(force)) {
        r.limited = true;
        return r;
    }
    const double fMax = std::abs(this->force(maxSlipRad));
    const double f = std::abs(force);
    if (f > fMax) {
        r.limited = true;
        r.alpha = -std::copysign(maxSlipRad, force);
        r.force = std::copysign(fMax, force);
        return r;
    }
    r.force = force;
    if (f <= 0.5 * muN_) {
        r.alpha = -force / cAlpha_;
        return r;
    }
    // Inverse of eq. (17): |F| = mu N (1 - mu N / (4 C |alpha|))  =>  |alpha| = (mu N)^2 / (4 C (mu N - |F|)).
    // f <= fMax < mu N, so the denominator is positive.
    r.alpha = -std::copysign(muN_ * muN_ / (4.0 * cAlpha_ * (muN_ - f)), force);
    return r;
}

}  // namespace sp
