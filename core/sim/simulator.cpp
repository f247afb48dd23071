#include "sim/simulator.h"

#include "control/reference.h"
#include "sim/closest_point.h"
#include "sim/gaussian_noise.h"
#include "sim/pose_estimator.h"
#include "vehicle/vehicle_model.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>

#include <QCoreApplication>

namespace sp {

namespace {

// Independent random streams of one seed (GaussianNoise): a sensor switched off leaves the others'
// numbers unchanged.
enum Stream : std::uint64_t { kGnssStream = 1, kOdometryStream = 2 };

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::unexpected<Error> invalid(const QString& field, const QString& sentence)
{
    return fail(Error::Kind::Invalid, sentence, {}, -1, {}, field);
}

QString number(double v) { return QString::number(v, 'g', 6); }

bool same(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(b)); }

Expected<void> checkFootprint(const VehicleFootprint& f, const SimConfig& c)
{
    if (auto r = validate(f); !r) {
        Error e = r.error();
        e.field = QStringLiteral("footprint.") + e.field;
        return std::unexpected(std::move(e));
    }
    struct Pair {
        double footprint, vehicle;
        const char* field;
        const char* what;
        const char* unit;
        double scale;
    };
    const Pair pairs[] = {
        {f.track, c.vehicle.track, "footprint.track", "track", "m", 1.0},
        {f.bodyLength, c.vehicle.bodyLength, "footprint.bodyLength", "body length", "m", 1.0},
        {f.wheelbase, c.vehicle.wheelbase(), "footprint.wheelbase", "wheelbase", "m", 1.0},
        {f.steerLimitRad, c.limits.steerMaxRad, "footprint.steerLimitRad", "steering limit", "deg",
         180.0 / std::numbers::pi},
    };
    for (const Pair& p : pairs)
        if (!same(p.footprint, p.vehicle))
            return invalid(
                QString::fromLatin1(p.field),
                QCoreApplication::translate("sp::Simulator",
                                            "The footprint's %1 (%2 %3) differs from the simulated vehicle's (%4 %3); "
                                            "copy the footprint into the simulation settings first.")
                    .arg(QString::fromLatin1(p.what), number(p.footprint * p.scale), QString::fromLatin1(p.unit),
                         number(p.vehicle * p.scale)));
    return {};
}

Expected<void> checkPath(const PlannedPath& path, const FieldModel& field)
{
    const std::size_t n = path.spline.segmentCount();
    if (n == 0)
        return invalid(QStringLiteral("path"),
                       QCoreApplication::translate("sp::Simulator", "The path has no segments to simulate."));
    if (path.roles.size() != n || path.segmentRow.size() != n)
        return invalid(QStringLiteral("path"),
                       QCoreApplication::translate(
                           "sp::Simulator", "The path has %1 spline segments but %2 segment roles and %3 segment rows.")
                           .arg(n)
                           .arg(path.roles.size())
                           .arg(path.segmentRow.size()));
    if (!path.reverse.empty() && path.reverse.size() != n)
        return invalid(QStringLiteral("path"),
                       QCoreApplication::translate(
                           "sp::Simulator", "The path has %1 spline segments but %2 segment directions (reverse flags).")
                           .arg(n)
                           .arg(path.reverse.size()));
    for (std::size_t i = 0; i < n; ++i)
        if (path.segmentRow[i] < 0 || static_cast<std::size_t>(path.segmentRow[i]) >= field.beds().size())
            return invalid(QStringLiteral("path"),
                           QCoreApplication::translate("sp::Simulator",
                                                       "Path segment %1 refers to row %2, but the field has %3 rows.")
                               .arg(i + 1)
                               .arg(path.segmentRow[i] + 1)
                               .arg(field.beds().size()));
    return {};
}

// A fix waiting for its delivery: the plant step it was measured at and the measured pose.
struct PendingFix {
    long long step = 0;
    Eigen::Vector3d pose = Eigen::Vector3d::Zero();
};

// Fixes in flight: at most latency * rate + 1 (<= 101 with validate()'s bounds).
class FixQueue {
public:
    static constexpr std::size_t kCapacity = 128;
    void push(const PendingFix& f)
    {
        if (size_ == kCapacity)  // cannot happen within validate()'s bounds; keep the newest
            pop();
        q_[(head_ + size_) % kCapacity] = f;
        ++size_;
    }
    [[nodiscard]] bool empty() const { return size_ == 0; }
    [[nodiscard]] const PendingFix& front() const { return q_[head_]; }
    void pop()
    {
        head_ = (head_ + 1) % kCapacity;
        --size_;
    }

private:
    std::array<PendingFix, kCapacity> q_{};
    std::size_t head_ = 0, size_ = 0;
};

}  // namespace

void annotateSeries(std::span<SimSample> samples, const PlannedPath& path, const FieldModel& field,
                    const VehicleFootprint& footprint, double lfM)
{
    const PathReference reference(path.spline, path.reverse);
    ClosestPointSearch search(reference);
    const double lrM = footprint.wheelbase - lfM;
    const double half = footprint.track / 2.0;
    const std::size_t nSeg = path.spline.segmentCount();
    for (SimSample& s : samples) {
        const Eigen::Vector2d q = s.pose.head<2>();
        // On the leg of the time-indexed reference: across a cusp the search follows the leg the
        // robot is meant to drive, never the other branch of the fold.
        const std::size_t leg = reference.legAt(s.t);
        s.reverse = !reference.legs().empty() && reference.legs()[leg].reverse;
        const ClosestPoint cp = search.projectOnLeg(q, leg);
        s.crossTrack = cp.crossTrack;
        s.closestT = cp.t;
        const double psiRef = s.ref.z();  // the body heading
        const double travel = s.reverse ? -1.0 : 1.0;
        s.alongTrack =
            travel * (q - s.ref.head<2>()).dot(Eigen::Vector2d(std::cos(psiRef), std::sin(psiRef)));
        s.headingError = wrapAngle(s.pose.z() - psiRef);

        s.bed = -1;
        s.laneLeft = s.laneRight = kNaN;
        if (nSeg == 0)
            continue;
        const std::size_t seg = path.spline.segmentAt(cp.t);
        if (seg >= path.roles.size() || seg >= path.segmentRow.size() || path.roles[seg] != SegmentRole::Row)
            continue;
        const int row = path.segmentRow[seg];
        if (row < 0 || static_cast<std::size_t>(row) >= field.beds().size())
            continue;
        s.bed = row;
        const Bed& bed = field.beds()[static_cast<std::size_t>(row)];
        const Eigen::Vector2d u(std::cos(s.pose.z()), std::sin(s.pose.z()));
        const Eigen::Vector2d n(-u.y(), u.x());
        // Each side's binding wheel: of its wheels beside the bed (between the bed's ends), the one
        // nearer the centre line (READING-NOTES §3). At a row's end the front wheels have left the
        // bed while the rear ones still run beside it, and the other way round at its start.
        const double bedLength = bed.length();
        auto side = [&](double lateral) {
            double best = kNaN;
            for (const Eigen::Vector2d& w : {Eigen::Vector2d(q + lfM * u + lateral * n),
                                             Eigen::Vector2d(q - lrM * u + lateral * n)}) {
                const double along = bed.along(w);
                if (along < 0.0 || along > bedLength)
                    continue;
                const double d = bed.lateralOffset(w);
                if (!(std::abs(d) >= std::abs(best)))
                    best = d;
            }
            return best;
        };
        s.laneLeft = side(+half);
        s.laneRight = side(-half);
    }
}

Expected<SimResult> simulate(const PlannedPath& path, const FieldModel& field, const VehicleFootprint& footprint,
                             const SimConfig& config, ControllerKind kind, const ControllerParams& params,
                             const std::function<bool()>& stop)
{
    const auto wallStart = std::chrono::steady_clock::now();
    if (auto r = validate(config); !r)
        return std::unexpected(r.error());
    if (auto r = validate(params); !r) {
        Error e = r.error();
        e.field = QStringLiteral("controller.") + e.field;
        return std::unexpected(std::move(e));
    }
    if (auto r = checkFootprint(footprint, config); !r)
        return std::unexpected(r.error());
    if (auto r = checkPath(path, field); !r)
        return std::unexpected(r.error());

    // Rates as whole numbers of plant steps.
    const double dt = 1.0 / config.plantRateHz;
    const double stepsPerControlD = params.controlPeriodS / dt;
    const long long stepsPerControl = std::llround(stepsPerControlD);
    if (stepsPerControl < 1 || std::abs(stepsPerControlD - static_cast<double>(stepsPerControl)) > 1e-6)
        return invalid(QStringLiteral("controller.controlPeriodS"),
                       QCoreApplication::translate(
                           "sp::Simulator", "The control period (%1 s) must be a whole number of plant steps of %2 s.")
                           .arg(number(params.controlPeriodS), number(dt)));
    const long long fixPeriodSteps = std::max(1LL, std::llround(config.plantRateHz / config.gnss.rateHz));
    const long long latencySteps = std::llround(config.gnss.latencyS / dt);
    const double period = static_cast<double>(stepsPerControl) * dt;
    const bool exact = config.estimator.kind == EstimatorKind::Exact;
    if (!exact) {
        const double needed = (config.gnss.latencyS + 1.0 / config.gnss.rateHz) / period + 2.0;
        if (needed > static_cast<double>(PoseEstimator::kCapacity))
            return invalid(
                QStringLiteral("gnss.latencyS"),
                QCoreApplication::translate("sp::Simulator",
                                            "The GNSS latency (%1 s) plus the fix period (%2 s) spans %3 control "
                                            "periods of %4 s, more than the estimator's buffer of %5 odometry samples.")
                    .arg(number(config.gnss.latencyS), number(1.0 / config.gnss.rateHz), number(needed - 2.0),
                         number(period))
                    .arg(PoseEstimator::kCapacity));
    }

    const CubicSpline& spline = path.spline;
    const double runS = spline.duration() + config.settleTimeS;
    const long long nTicks = static_cast<long long>(std::floor(runS / period + 1e-9));

    SimResult result;
    result.config = config;
    result.controller = kind;
    result.controllerParams = params;
    result.plant = plantParams(config);
    result.pathDurationS = spline.duration();
    result.controlPeriodS = period;
    result.samples.reserve(static_cast<std::size_t>(nTicks + 1));

    const VehicleModel plant(result.plant, config.limits);
    const PathReference reference(spline, path.reverse);
    std::unique_ptr<Controller> controller =
        makeController(kind, params, config.vehicle, config.limits, reference);
    controller->reset();
    const Eigen::Vector2d fExt = slopeForce(config);
    GaussianNoise gnssNoise(config.seed, kGnssStream);
    GaussianNoise odoNoise(config.seed, kOdometryStream);
    const GnssConfig& gnss = config.gnss;
    const OdometryConfig& odo = config.odometry;

    auto measureFix = [&](const PlantState& s) {
        const double ex = gnssNoise(gnss.positionSigmaM);
        const double ey = gnssNoise(gnss.positionSigmaM);
        const double eh = gnssNoise(gnss.headingSigmaRad);
        return Eigen::Vector3d(s.pose.x() + ex, s.pose.y() + ey, wrapAngle(s.pose.z() + eh));
    };
    auto measureOdometry = [&](const PlantState& s) {
        const double nx = odoNoise(odo.speedNoiseMps);
        const double ny = odoNoise(odo.speedNoiseMps);
        const double nr = odoNoise(odo.yawRateNoiseRadPerS);
        return Eigen::Vector3d((1.0 + odo.speedScaleError) * s.nu.x() + odo.vxBiasMps + nx,
                               (1.0 + odo.speedScaleError) * s.nu.y() + odo.vyBiasMps + ny,
                               (1.0 + odo.yawRateScaleError) * s.nu.z() + odo.yawRateBiasRadPerS + nr);
    };

    // Start: at rest on the path's start, heading along its start direction (against it if the
    // path starts backwards), offset to the left.
    const Reference ref0 = reference.at(0.0);
    PlantState state;
    const double psi0 = ref0.p.z();
    state.pose = Eigen::Vector3d(ref0.p.x() - config.initialOffsetM * std::sin(psi0),
                                 ref0.p.y() + config.initialOffsetM * std::cos(psi0), psi0);

    PoseEstimator estimator(config.estimator);
    FixQueue fixes;
    if (!exact) {
        // Standing at the start, the robot knows its pose as well as one fix tells it.
        estimator.reset(0.0, measureFix(state), measureOdometry(state));
        fixes.push({0, measureFix(state)});
    }

    // psi_ref continued along the run (Reference wraps it).
    double psiRefPrevRaw = psi0;
    double psiRefCont = psi0;
    long long step = 0;
    std::size_t segment = 0;  // the reference's spline segment, carried from update to update
    for (long long k = 0;; ++k) {
        const double t = static_cast<double>(step) * dt;
        ControlInput in;
        in.t = t;
        in.deltaF = state.deltaF;
        in.deltaR = state.deltaR;
        if (exact) {
            in.pose = state.pose;
            in.nu = state.nu;
        } else {
            if (k > 0)
                estimator.addOdometry(t, measureOdometry(state));
            while (!fixes.empty() && fixes.front().step + latencySteps <= step) {
                estimator.addFix(static_cast<double>(fixes.front().step) * dt, fixes.front().pose);
                fixes.pop();
            }
            in.pose = estimator.pose();
            in.nu = estimator.nu();
        }
        const ControlOutput out = controller->update(in);

        const Reference ref = reference.at(t, segment);
        psiRefCont += wrapAngle(ref.p.z() - psiRefPrevRaw);
        psiRefPrevRaw = ref.p.z();
        const PlantOutputs po = plant.outputs(state, out.cmd.ax);
        SimSample& s = result.samples.emplace_back();
        s.t = t;
        s.ref = Eigen::Vector3d(ref.p.x(), ref.p.y(), psiRefCont);
        s.pose = state.pose;
        s.estimate = in.pose;
        s.nu = state.nu;
        s.e1 = out.e1;
        s.S = out.S;
        s.deltaFCmd = out.cmd.deltaF;
        s.deltaRCmd = out.cmd.deltaR;
        s.axCmd = out.cmd.ax;
        s.deltaF = state.deltaF;
        s.deltaR = state.deltaR;
        s.saturated = out.saturated;
        s.reverse = ref.reverse;
        s.Fyf = po.Fyf;
        s.Fyr = po.Fyr;
        s.alphaF = po.alphaF;
        s.alphaR = po.alphaR;
        if (k == nTicks)
            break;
        // Every 64 updates (0.64 s of run time at 100 Hz, a fraction of a millisecond of wall time):
        // a stale run frees its core at once.
        constexpr long long kStopCheckTicks = 64;
        if (stop && k % kStopCheckTicks == kStopCheckTicks - 1 && stop())
            return fail(Error::Kind::Invalid,
                        QCoreApplication::translate("sp::Simulator",
                                                    "The simulation was stopped at t = %1 s of %2 s, before its end.")
                            .arg(number(t), number(runS)));

        // The command is held up to the next update: the plant advances in runs of steps that end
        // at the next GNSS fix (measured after its step) or at the update.
        for (long long j = 0; j < stepsPerControl;) {
            long long run = stepsPerControl - j;
            if (!exact)
                run = std::min(run, fixPeriodSteps - step % fixPeriodSteps);
            plant.advance(state, out.cmd, fExt, dt, static_cast<int>(run));
            step += run;
            j += run;
            if (!exact && step % fixPeriodSteps == 0)
                fixes.push({step, measureFix(state)});
        }
    }

    const auto loopEnd = std::chrono::steady_clock::now();
    annotateSeries(result.samples, path, field, footprint, config.vehicle.lf);
    const auto wallEnd = std::chrono::steady_clock::now();
    result.wallTimeS = std::chrono::duration<double>(wallEnd - wallStart).count();
    result.loopWallTimeS = std::chrono::duration<double>(loopEnd - wallStart).count();
    result.annotateWallTimeS = std::chrono::duration<double>(wallEnd - loopEnd).count();
    return result;
}

}  // namespace sp
