#include "sim/pose_estimator.h"

#include "control/reference.h"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>

namespace sp {

namespace {

// Floors of the assumed fix noise: a noise-free receiver must not make the innovation covariance
// singular before the first odometry has added any process noise.
constexpr double kMinFixSigmaM = 1e-4;
constexpr double kMinFixHeadingSigmaRad = 1e-5;

}  // namespace

PoseEstimator::PoseEstimator(const EstimatorConfig& config) : config_(config)
{
    const double sigmaP = std::max(config.assumedFixSigmaM, kMinFixSigmaM);
    const double sigmaH = std::max(config.assumedFixHeadingSigmaRad, kMinFixHeadingSigmaRad);
    fixCov_ = Eigen::Vector3d(sigmaP * sigmaP, sigmaP * sigmaP, sigmaH * sigmaH).asDiagonal();
}

void PoseEstimator::reset(double t, const Eigen::Vector3d& pose, const Eigen::Vector3d& nu)
{
    head_ = 0;
    size_ = 1;
    buf_[0] = Entry{t, nu, pose, fixCov_};
    t_ = t;
    pose_ = pose;
    nu_ = nu;
    cov_ = fixCov_;
}

void PoseEstimator::propagate(Eigen::Vector3d& pose, Eigen::Matrix3d& cov, const Eigen::Vector3d& nuA,
                              const Eigen::Vector3d& nuB, double dt) const
{
    // The mean of the two samples, integrated exactly as a constant body twist (the SE(2)
    // exponential): the body moves along an arc of angle dpsi.
    const Eigen::Vector3d w = 0.5 * (nuA + nuB);
    const double dpsi = w.z() * dt;
    double a, b;  // sin(dpsi)/dpsi and (1 - cos(dpsi))/dpsi, by series where dpsi is tiny
    if (std::abs(dpsi) < 1e-4) {
        a = 1.0 - dpsi * dpsi / 6.0;
        b = 0.5 * dpsi;
    } else {
        a = std::sin(dpsi) / dpsi;
        b = (1.0 - std::cos(dpsi)) / dpsi;
    }
    const double bx = (a * w.x() - b * w.y()) * dt;
    const double by = (b * w.x() + a * w.y()) * dt;
    const double c = std::cos(pose.z()), s = std::sin(pose.z());
    const double dX = c * bx - s * by;
    const double dY = s * bx + c * by;
    pose += Eigen::Vector3d(dX, dY, dpsi);

    if (config_.kind != EstimatorKind::Kalman)
        return;
    // Jacobian of the motion with respect to the pose: a heading error swings the displacement.
    Eigen::Matrix3d F = Eigen::Matrix3d::Identity();
    F(0, 2) = -dY;
    F(1, 2) = dX;
    const double speed = std::hypot(w.x(), w.y());
    const double qPos = std::pow(config_.assumedSpeedRelSigma * speed, 2) + std::pow(config_.assumedVelocitySigmaMps, 2);
    const double qPsi = std::pow(config_.assumedYawRateSigmaRadPerS, 2);
    cov = F * cov * F.transpose();
    cov(0, 0) += qPos * dt;
    cov(1, 1) += qPos * dt;
    cov(2, 2) += qPsi * dt;
}

bool PoseEstimator::addOdometry(double t, const Eigen::Vector3d& nu)
{
    if (!(t > t_) || !std::isfinite(t) || !nu.allFinite())
        return false;
    if (size_ == 0)
        reset(t, pose_, nu);
    const Entry& prev = at(size_ - 1);
    Entry e{t, nu, prev.pose, prev.cov};
    propagate(e.pose, e.cov, prev.nu, nu, t - prev.t);
    if (size_ == kCapacity) {  // drop the oldest
        head_ = (head_ + 1) % kCapacity;
        --size_;
    }
    at(size_) = e;
    ++size_;
    t_ = t;
    nu_ = nu;
    if (config_.kind != EstimatorKind::HoldFix) {
        pose_ = e.pose;
        cov_ = e.cov;
    }
    return true;
}

bool PoseEstimator::addFix(double tFix, const Eigen::Vector3d& fix)
{
    if (size_ == 0 || !std::isfinite(tFix) || !fix.allFinite() || tFix < at(0).t || tFix > t_)
        return false;
    if (config_.kind == EstimatorKind::HoldFix) {
        // The fix as it is; the heading continued from the current one so psi stays continuous.
        pose_ = Eigen::Vector3d(fix.x(), fix.y(), pose_.z() + wrapAngle(fix.z() - pose_.z()));
        return true;
    }

    // The last entry at or before tFix (binary search on the ring's ascending times).
    std::size_t lo = 0, hi = size_ - 1;
    while (lo < hi) {
        const std::size_t mid = (lo + hi + 1) / 2;
        if (at(mid).t <= tFix)
            lo = mid;
        else
            hi = mid - 1;
    }
    std::size_t j = lo;
    if (at(j).t < tFix) {
        // The fix falls between two odometry samples: insert an entry at tFix with the odometry
        // interpolated linearly, so the piecewise-linear odometry is integrated exactly as before.
        if (size_ == kCapacity) {
            if (j == 0)
                return false;
            head_ = (head_ + 1) % kCapacity;
            --size_;
            --j;
        }
        for (std::size_t k = size_; k > j + 1; --k)
            at(k) = at(k - 1);
        ++size_;
        const Entry& a = at(j);
        const Entry& b = at(j + 2);
        const double f = (tFix - a.t) / (b.t - a.t);
        Entry e{tFix, a.nu + f * (b.nu - a.nu), a.pose, a.cov};
        propagate(e.pose, e.cov, a.nu, e.nu, tFix - a.t);
        at(j + 1) = e;
        ++j;
    }

    Entry& e = at(j);
    const Eigen::Vector3d innovation(fix.x() - e.pose.x(), fix.y() - e.pose.y(), wrapAngle(fix.z() - e.pose.z()));
    if (config_.kind == EstimatorKind::Kalman) {
        // EKF update with H = I, Joseph form so the covariance stays symmetric positive definite.
        const Eigen::Matrix3d K = e.cov * (e.cov + fixCov_).inverse();
        const Eigen::Matrix3d IK = Eigen::Matrix3d::Identity() - K;
        e.pose += K * innovation;
        e.cov = IK * e.cov * IK.transpose() + K * fixCov_ * K.transpose();
    } else {
        e.pose += innovation;  // PropagatedFix: the fix replaces the estimate at its time
    }
    // Integrate the odometry since the fix again (READING-NOTES §5: compensates the latency).
    for (std::size_t k = j + 1; k < size_; ++k) {
        const Entry& p = at(k - 1);
        Entry& c = at(k);
        c.pose = p.pose;
        c.cov = p.cov;
        propagate(c.pose, c.cov, p.nu, c.nu, c.t - p.t);
    }
    pose_ = at(size_ - 1).pose;
    cov_ = at(size_ - 1).cov;
    return true;
}

}  // namespace sp
