#include "sim/tuning.h"

namespace sp {

SimConfig simConfigOf(const DisturbanceSettings& d)
{
    SimConfig c = d.ideal ? SimConfig::ideal() : SimConfig{};
    if (!d.ideal) {
        const SimConfig defaults;
        c.gnss.positionSigmaM = d.gnssNoiseM;
        // As the CLI's --gnss-noise: the heading noise keeps its default ratio to the position noise.
        c.gnss.headingSigmaRad = d.gnssNoiseM * (defaults.gnss.headingSigmaRad / defaults.gnss.positionSigmaM);
        c.gnss.latencyS = d.latencyS;
        c.mismatch = MismatchConfig::uniform(d.mismatch);
        c.slope.grade = d.slopeGrade;
        c.initialOffsetM = d.offsetM;
        c.seed = d.seed;
    }
    c.vehicle.massKg = d.vehicle.massKg;
    c.vehicle.izKgM2 = d.vehicle.izKgM2;
    c.vehicle.cAlphaF = d.vehicle.cAlphaF;
    c.vehicle.cAlphaR = d.vehicle.cAlphaR;
    c.vehicle.mu = d.vehicle.mu;
    return c;
}

Expected<SimConfig> toSimConfig(const DisturbanceSettings& d, const VehicleFootprint& footprint)
{
    SimConfig c = simConfigOf(d);
    c.applyFootprint(footprint);
    if (auto ok = validate(c); !ok)
        return std::unexpected(ok.error());
    return c;
}

Expected<void> validate(const Tuning& tuning)
{
    if (auto ok = validate(tuning.gains); !ok) {
        Error e = ok.error();
        e.field = QStringLiteral("gains.") + e.field;
        return std::unexpected(e);
    }
    if (auto ok = validate(simConfigOf(tuning.simulation)); !ok) {
        Error e = ok.error();
        e.field = QStringLiteral("simulation.") + e.field;
        return std::unexpected(e);
    }
    return {};
}

}  // namespace sp
