#pragma once

#include "control/geometric_controller.h"

namespace sp {

/// Stanley on the front axle (on the rear axle with the reversed heading on a reverse leg),
/// counter-phase four-wheel steering (delta_r = -delta_f), with the
/// along-track speed loop of alongTrackAcceleration(). docs/controllers.md.
class StanleyController final : public GeometricController {
public:
    using GeometricController::GeometricController;

private:
    [[nodiscard]] Eigen::Vector2d trackedPoint(const ControlInput& in, bool reverse) const override;
    [[nodiscard]] Steering steer(const ControlInput& in, const PathProjection::Projection& proj,
                                 bool reverse) const override;
};

}  // namespace sp
