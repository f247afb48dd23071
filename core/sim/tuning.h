#pragma once

#include "common/error.h"
#include "control/controller.h"
#include "field/field_params.h"
#include "sim/sim_config.h"
#include "vehicle/vehicle_params.h"

#include <cstdint>

namespace sp {

/// The nominal vehicle model the controller is built with (Table I; docs/vehicle.md). The
/// geometry (track, wheelbase, body length, steering limit) comes from the mission's footprint;
/// the plant differs from this by the mismatch.
struct VehicleDynamics {
    double massKg = VehicleParams{}.massKg;     ///< m, kg
    double izKgM2 = VehicleParams{}.izKgM2;     ///< I_z, kg m^2
    double cAlphaF = VehicleParams{}.cAlphaF;   ///< C_alpha of the front axle, N/rad
    double cAlphaR = VehicleParams{}.cAlphaR;   ///< C_alpha of the rear axle, N/rad
    double mu = VehicleParams{}.mu;             ///< tyre-ground friction coefficient

    friend bool operator==(const VehicleDynamics&, const VehicleDynamics&) = default;
};

/// The disturbances a mission is simulated with, as the CLI's flags set them (docs/simulate-cli.md):
/// either the ideal set (everything off) or the default set with these values changed.
struct DisturbanceSettings {
    bool ideal = false;          ///< all disturbances off: exact state, no mismatch, noise, slope or offset
    double gnssNoiseM = 0.01;    ///< 1-sigma GNSS position noise per axis, m; heading noise scales with it
    double latencyS = 0.05;      ///< GNSS latency, s
    double mismatch = 0.2;       ///< plant-model mismatch fraction (MismatchConfig::uniform)
    double slopeGrade = 0.0;     ///< cross slope, rise over run (pushes the robot towards +X)
    double offsetM = 0.0;        ///< initial lateral offset from the path's start, m, positive left
    std::uint64_t seed = 1;      ///< seeds the noise
    VehicleDynamics vehicle;     ///< the nominal model (not a disturbance, but re-runs the baseline alike)

    friend bool operator==(const DisturbanceSettings&, const DisturbanceSettings&) = default;
};

/// What a mission is tuned and simulated with: the controller, its gains, the vehicle model and the
/// disturbances. The mission file keeps it in its "controller" and "simulation" sections
/// (docs/mission-format.md), the desktop app edits it with undo, and `strippilot-cli simulate
/// --mission` starts from it. Default-constructed: BSMC with Table I's gains, the default
/// disturbance set.
struct Tuning {
    ControllerKind controller = ControllerKind::Bsmc;
    ControllerParams gains;
    DisturbanceSettings simulation;

    friend bool operator==(const Tuning&, const Tuning&) = default;
};

/// The SimConfig for `d`, before the footprint: SimConfig's defaults (or SimConfig::ideal()) with
/// d's values. Not validated.
[[nodiscard]] SimConfig simConfigOf(const DisturbanceSettings& d);

/// The SimConfig for `d` on a robot with `footprint` (SimConfig::applyFootprint), validated.
[[nodiscard]] Expected<SimConfig> toSimConfig(const DisturbanceSettings& d, const VehicleFootprint& footprint);

/// Checks the gains (validate(ControllerParams)) and that the disturbances make a valid SimConfig
/// (ranges as the CLI's flags). The error names the field ("gains.C1", "simulation.latencyS").
[[nodiscard]] Expected<void> validate(const Tuning& tuning);

}  // namespace sp
