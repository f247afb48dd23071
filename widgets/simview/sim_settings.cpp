#include "sim_settings.h"

#include <QCoreApplication>

namespace sp {

Expected<SimConfig> toSimConfig(const DisturbanceSettings& d, const VehicleFootprint& footprint)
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
    c.applyFootprint(footprint);
    if (auto ok = validate(c); !ok)
        return std::unexpected(ok.error());
    return c;
}

QString controllerDisplayName(ControllerKind kind)
{
    switch (kind) {
    case ControllerKind::Bsmc: return QCoreApplication::translate("sp::SimulationView", "BSMC");
    case ControllerKind::FeedForward: return QCoreApplication::translate("sp::SimulationView", "Feed-forward only");
    case ControllerKind::PurePursuit: return QCoreApplication::translate("sp::SimulationView", "Pure pursuit");
    case ControllerKind::Stanley: return QCoreApplication::translate("sp::SimulationView", "Stanley");
    }
    return {};
}

}  // namespace sp
