#pragma once

#include "control/controller.h"
#include "control/force_inversion.h"
#include "control/reference.h"

#include <Eigen/Core>

namespace sp {

/// The terms of the backstepping sliding-mode law at one instant (READING-NOTES §5).
struct BsmcTerms {
    Eigen::Vector3d e1 = Eigen::Vector3d::Zero();     ///< p - p_ref, heading wrapped
    Eigen::Vector3d e1dot = Eigen::Vector3d::Zero();  ///< R(psi) nu - p_ref'
    Eigen::Vector3d S = Eigen::Vector3d::Zero();      ///< k e1 + e2, e2 = e1' + C1 e1, eqs. (21), (25)
    Eigen::Vector3d bodyAccel = Eigen::Vector3d::Zero();  ///< B u = R^T (...), eq. (28) corrected
    Eigen::Vector3d nuKinematic = Eigen::Vector3d::Zero();  ///< R^T (p_ref' - (k + C1) e1), low-speed target
};

/// Evaluates the law for a pose p = [X, Y, psi] and body velocity nu = [v_x, v_y, r]:
///   R B u = p_ref'' - R' nu - R f - (k + C1) e1' - h S - rho_bar sat(S / Phi).
/// With `feedback` false, the gains are dropped (C1 = k = h = rho_bar = 0): the feed-forward part.
[[nodiscard]] BsmcTerms bsmcLaw(const Reference& ref, const Eigen::Vector3d& pose, const Eigen::Vector3d& nu,
                                const ControllerParams& gains, bool feedback = true);

/// Backstepping sliding-mode controller, READING-NOTES §5 and docs/controllers.md.
class BsmcController final : public Controller {
public:
    BsmcController(const ControllerParams& params, const VehicleParams& model, const ActuatorLimits& limits,
                   const PathReference& path);
    void reset() override;
    ControlOutput update(const ControlInput& in) override;

private:
    ControllerParams gains_;
    ForceInversion inversion_;
    SteeringRateLimiter rate_;
    PathReference path_;
    std::size_t segment_ = 0;  // spline segment of the last update (PathReference::at)
};

/// The reference's nominal inputs without any feedback: the BSMC inversion evaluated on the
/// reference itself (pose p_ref, nu_ref = R(psi_ref)^T p_ref', so e1 = e1' = S = 0; v_x < 0 on a
/// reverse leg). The paper's "without BSMC" case (Fig. 7).
class FeedForwardController final : public Controller {
public:
    FeedForwardController(const ControllerParams& params, const VehicleParams& model, const ActuatorLimits& limits,
                          const PathReference& path);
    void reset() override;
    ControlOutput update(const ControlInput& in) override;

private:
    ControllerParams gains_;
    ForceInversion inversion_;
    SteeringRateLimiter rate_;
    PathReference path_;
    std::size_t segment_ = 0;  // spline segment of the last update (PathReference::at)
};

}  // namespace sp
