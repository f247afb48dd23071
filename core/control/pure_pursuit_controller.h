#pragma once

#include "control/geometric_controller.h"

namespace sp {

/// Pure pursuit on the robot's centre (the look-ahead point behind it on a reverse leg), counter-phase
/// four-wheel steering (delta_r = -delta_f), with
/// the along-track speed loop of alongTrackAcceleration(). docs/controllers.md.
class PurePursuitController final : public GeometricController {
public:
    using GeometricController::GeometricController;

private:
    [[nodiscard]] Eigen::Vector2d trackedPoint(const ControlInput& in, bool reverse) const override;
    [[nodiscard]] Steering steer(const ControlInput& in, const PathProjection::Projection& proj,
                                 bool reverse) const override;
};

}  // namespace sp
