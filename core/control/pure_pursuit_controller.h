#pragma once

#include "control/controller.h"
#include "control/force_inversion.h"
#include "control/path_projection.h"

namespace sp {

/// Pure pursuit on the robot's centre, counter-phase four-wheel steering (delta_r = -delta_f), with
/// the along-track speed loop of alongTrackAcceleration(). docs/controllers.md.
class PurePursuitController final : public Controller {
public:
    PurePursuitController(const ControllerParams& params, const VehicleParams& model, const ActuatorLimits& limits,
                          const CubicSpline& path);
    void reset() override;
    ControlOutput update(const ControlInput& in) override;

private:
    ControllerParams gains_;
    VehicleParams model_;
    ActuatorLimits limits_;
    const CubicSpline& path_;
    PathProjection projection_;
    SteeringRateLimiter rate_;
    std::size_t hint_ = 0;
    bool hintValid_ = false;
};

}  // namespace sp
