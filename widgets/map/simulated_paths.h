#pragma once

#include "lod_polyline.h"

#include <array>
#include <memory>

namespace sp {

struct SimResult;

/// What the map draws of one simulated run (local frame, m): the centre of gravity's path and the
/// tracks of the front-left, front-right, rear-left and rear-right wheels, each thinned to steps
/// of at least 3 cm and kept at the levels of detail of a LodPolyline (a farm's run has a million
/// samples). Made by make(), on any thread (the simulation's worker).
struct SimulatedPaths {
    std::shared_ptr<const map::LodPolyline> centre;
    std::array<std::shared_ptr<const map::LodPolyline>, 4> wheels;

    static constexpr double kStepM = 0.03;

    /// The geometry of `run`. Touches no widget: safe on any thread.
    [[nodiscard]] static std::shared_ptr<const SimulatedPaths> make(const SimResult& run);
};

}  // namespace sp
