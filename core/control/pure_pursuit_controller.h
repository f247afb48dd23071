#pragma once

#include "control/geometric_controller.h"

namespace sp {

/// Pure pursuit on the robot's centre, counter-phase four-wheel steering (delta_r = -delta_f), with
/// the along-track speed loop of alongTrackAcceleration(). docs/controllers.md.
class PurePursuitController final : public GeometricController {
public:
    using GeometricController::GeometricController;

private:
    [[nodiscard]] Eigen::Vector2d trackedPoint(const ControlInput& in) const override;
    [[nodiscard]] Steering steer(const ControlInput& in, const PathProjection::Projection& proj) const override;
};

}  // namespace sp
