#pragma once

#include "sim/sim_config.h"

#include <Eigen/Core>

#include <array>
#include <cstddef>

namespace sp {

/// The pose estimate the controller sees (READING-NOTES §5; docs/simulator.md, "Estimator").
///
/// Local frame, X, Y in m and psi in rad, counter-clockwise from +X; psi is continuous (not
/// wrapped), so it can be compared with the plant's heading directly. Odometry is body frame
/// (v_x, v_y in m/s, r in rad/s). Times in s, strictly increasing for odometry.
///
/// Odometry samples are kept in a fixed ring buffer of kCapacity entries, each with the estimate
/// (and, for the Kalman filter, its covariance) after it. A fix measured at t_fix (in the past,
/// because of the latency) is applied at t_fix and the odometry since is integrated again, so the
/// latency is compensated. Between samples the average of the two neighbouring odometry samples
/// is integrated exactly as a constant body twist (an arc). Nothing here allocates.
///
/// Exact is not handled here (the simulator passes the true state); constructed with it, the
/// estimator behaves as PropagatedFix.
class PoseEstimator {
public:
    /// Odometry samples held: 2.56 s at 100 Hz, more than the longest latency validate() allows
    /// plus one fix period at the controller rates it allows.
    static constexpr std::size_t kCapacity = 256;

    explicit PoseEstimator(const EstimatorConfig& config);

    /// Starts afresh at time t (s) with the given pose (m, m, rad) and body velocities (zero: at
    /// rest), forgetting every sample. The Kalman covariance starts at the assumed fix noise.
    void reset(double t, const Eigen::Vector3d& pose, const Eigen::Vector3d& nu = Eigen::Vector3d::Zero());

    /// Adds the odometry measured at time t (s, after the previous sample; a sample at or before
    /// it, or a non-finite one, is ignored and false returned) and integrates the estimate to t.
    bool addOdometry(double t, const Eigen::Vector3d& nu);

    /// Applies a fix of the pose measured at time tFix (s, at most the latest odometry time).
    /// HoldFix sets the estimate to the fix; PropagatedFix replaces the estimate at tFix by the
    /// fix and integrates the odometry since; Kalman fuses it at tFix and integrates again.
    /// Returns false, changing nothing, if tFix is older than the buffer, later than the latest
    /// odometry, or the fix is not finite.
    bool addFix(double tFix, const Eigen::Vector3d& fix);

    /// The estimate at the latest odometry time: X, Y (m), psi (rad, continuous).
    [[nodiscard]] const Eigen::Vector3d& pose() const { return pose_; }
    /// The latest odometry sample (m/s, m/s, rad/s), what the controller uses for nu.
    [[nodiscard]] const Eigen::Vector3d& nu() const { return nu_; }
    /// Time of the latest odometry sample (or of reset()), s.
    [[nodiscard]] double time() const { return t_; }
    /// The Kalman covariance of pose() (m^2, m^2 rad, rad^2); meaningless for the other kinds.
    [[nodiscard]] const Eigen::Matrix3d& covariance() const { return cov_; }
    [[nodiscard]] EstimatorKind kind() const { return config_.kind; }

private:
    struct Entry {
        double t = 0.0;
        Eigen::Vector3d nu = Eigen::Vector3d::Zero();
        Eigen::Vector3d pose = Eigen::Vector3d::Zero();
        Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    };

    /// Integrates pose (and cov) over dt with the average twist of nuA and nuB.
    void propagate(Eigen::Vector3d& pose, Eigen::Matrix3d& cov, const Eigen::Vector3d& nuA,
                   const Eigen::Vector3d& nuB, double dt) const;
    [[nodiscard]] Entry& at(std::size_t i) { return buf_[(head_ + i) % kCapacity]; }
    [[nodiscard]] const Entry& at(std::size_t i) const { return buf_[(head_ + i) % kCapacity]; }

    EstimatorConfig config_;
    Eigen::Matrix3d fixCov_ = Eigen::Matrix3d::Identity();
    std::array<Entry, kCapacity> buf_{};
    std::size_t head_ = 0;   // oldest entry
    std::size_t size_ = 0;   // entries in use
    Eigen::Vector3d pose_ = Eigen::Vector3d::Zero();
    Eigen::Vector3d nu_ = Eigen::Vector3d::Zero();
    Eigen::Matrix3d cov_ = Eigen::Matrix3d::Zero();
    double t_ = 0.0;
};

}  // namespace sp
