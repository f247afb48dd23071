#include "plan/speed_law.h"

#include <cmath>

namespace sp {

double SpeedLaw::distance(double t) const
{
    t = std::clamp(t, 0.0, duration);
    if (t < tUp)
        return vIn * t + (vCruise - vIn) * tUp * ramp(t / tUp);
    const double downStart = duration - tDown;
    if (t <= downStart || tDown <= 0.0)
        return upDistance() + vCruise * (t - tUp);
    const double y = (t - downStart) / tDown;
    return upDistance() + vCruise * (t - tUp) + (vOut - vCruise) * tDown * ramp(y);
}

double SpeedLaw::speed(double t) const
{
    t = std::clamp(t, 0.0, duration);
    const auto blend = [](double x) { return 3.0 * x * x - 2.0 * x * x * x; };  // d/dx of ramp
    if (t < tUp)
        return vIn + (vCruise - vIn) * blend(t / tUp);
    const double downStart = duration - tDown;
    if (t <= downStart || tDown <= 0.0)
        return vCruise;
    return vCruise + (vOut - vCruise) * blend((t - downStart) / tDown);
}

double SpeedLaw::timeAt(double s) const
{
    double lo = 0.0, hi = duration;
    const double tol = 1e-12 * std::max(1.0, duration);
    double t = length() > 0.0 ? std::clamp(s / length(), 0.0, 1.0) * duration : 0.0;
    for (int it = 0; it < 100 && hi - lo > tol; ++it) {
        const double f = distance(t) - s;
        if (f == 0.0)
            return t;
        (f < 0.0 ? lo : hi) = t;
        const double v = speed(t);
        double next = v > 0.0 ? t - f / v : 0.5 * (lo + hi);
        if (!(next > lo && next < hi))
            next = 0.5 * (lo + hi);  // Newton left the bracket: bisect
        if (std::abs(next - t) < tol)
            return next;
        t = next;
    }
    return t;
}

SpeedLaw lawBySpeed(double len, double vIn, double vCruise, double vOut, double accel)
{
    const auto make = [&](double vc) {
        SpeedLaw law{vIn, vc, vOut, 1.5 * std::abs(vc - vIn) / accel, 1.5 * std::abs(vc - vOut) / accel, 0.0};
        law.duration = law.tUp + law.tDown + (len - law.upDistance() - law.downDistance()) / vc;
        return law;
    };
    const auto fitsIn = [&](const SpeedLaw& l) { return l.upDistance() + l.downDistance() <= len; };
    SpeedLaw law = make(vCruise);
    if (fitsIn(law))
        return law;
    // Too short for both changes: blend the cruise speed towards the end speeds.
    const double base = std::max(vIn, vOut);
    double lo = 0.0, hi = 1.0;
    for (int it = 0; it < 60; ++it) {
        const double mid = 0.5 * (lo + hi);
        (fitsIn(make(base + mid * (vCruise - base))) ? lo : hi) = mid;
    }
    const double vc = base + lo * (vCruise - base);
    return make(vc > 0.0 ? vc : 0.5 * vCruise);
}

SpeedLaw lawByTime(double len, double vIn, double vOut, double duration)
{
    SpeedLaw law{vIn, 0.0, vOut, duration / 4.0, duration / 4.0, duration};
    law.vCruise = (len - 0.5 * (vIn * law.tUp + vOut * law.tDown)) / (duration - 0.5 * (law.tUp + law.tDown));
    return law;
}

}  // namespace sp
