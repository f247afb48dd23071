#pragma once

#include "control/controller.h"
#include "control/force_inversion.h"
#include "control/path_projection.h"

#include <Eigen/Core>

namespace sp {

/// What pure pursuit and Stanley share: a steering law on the closest point of the path to one
/// point of the robot, counter-phase four-wheel steering (delta_r = -delta_f), the along-track
/// speed loop of alongTrackAcceleration(), the actuator limits and the non-finite-input guard.
/// Subclasses give only the tracked point and the law (docs/controllers.md).
///
/// On a reverse leg (the leg of the time-indexed reference, PathReference::legAt) the closest
/// point is searched on that leg only, the speed loop asks for v_x < 0, and the law is told that
/// the robot drives backwards (docs/controllers.md, "Reverse legs").
class GeometricController : public Controller {
public:
    /// The class is abstract; subclasses inherit this constructor. `path`'s spline must outlive it.
    GeometricController(const ControllerParams& params, const VehicleParams& model, const ActuatorLimits& limits,
                        const PathReference& path);
    void reset() override;
    ControlOutput update(const ControlInput& in) final;

protected:

    /// The law's result: the front steering angle it wants (rad, before the limits) and the arc
    /// length of the robot's centre along the path (m), for the speed loop.
    struct Steering {
        double deltaWanted = 0.0;
        double centreArcLengthM = 0.0;
    };

    /// The point of the robot the law tracks (local frame, m), given the estimated pose and whether
    /// the robot drives backwards.
    [[nodiscard]] virtual Eigen::Vector2d trackedPoint(const ControlInput& in, bool reverse) const = 0;
    /// The law, given the closest point of the path to trackedPoint() (on the current leg; its
    /// tangent points along the direction of travel, backwards from the body on a reverse leg).
    [[nodiscard]] virtual Steering steer(const ControlInput& in, const PathProjection::Projection& proj,
                                         bool reverse) const = 0;

    ControllerParams gains_;
    VehicleParams model_;
    ActuatorLimits limits_;
    PathReference path_;
    PathProjection projection_;

private:
    SteeringRateLimiter rate_;
    std::size_t hint_ = 0;
    std::size_t leg_ = 0;
    std::size_t segment_ = 0;  // spline segment of the last update (PathReference::at)
    bool hintValid_ = false;
};

}  // namespace sp
