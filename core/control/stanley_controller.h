#pragma once

#include "control/geometric_controller.h"

namespace sp {

/// Stanley on the front axle, counter-phase four-wheel steering (delta_r = -delta_f), with the
/// along-track speed loop of alongTrackAcceleration(). docs/controllers.md.
class StanleyController final : public GeometricController {
public:
    using GeometricController::GeometricController;

private:
    [[nodiscard]] Eigen::Vector2d trackedPoint(const ControlInput& in) const override;
    [[nodiscard]] Steering steer(const ControlInput& in, const PathProjection::Projection& proj) const override;
};

}  // namespace sp
