#pragma once

#include "common/error.h"
#include "control/reference.h"
#include "plan/cubic_spline.h"
#include "vehicle/vehicle_model.h"
#include "vehicle/vehicle_params.h"

#include <Eigen/Core>
#include <QString>
#include <QStringView>

#include <memory>

namespace sp {

/// What a controller sees at one update: the time and the *estimated* state (never the truth).
struct ControlInput {
    double t = 0.0;                                  ///< time since the start of the path, s
    Eigen::Vector3d pose = Eigen::Vector3d::Zero();  ///< estimated X, Y (m, local frame), psi (rad)
    Eigen::Vector3d nu = Eigen::Vector3d::Zero();    ///< estimated v_x, v_y (m/s, body), r (rad/s)
    double deltaF = 0.0;                             ///< current front steering angle, rad
    double deltaR = 0.0;                             ///< current rear steering angle, rad
};

/// What a controller returns at one update.
struct ControlOutput {
    ActuatorCommand cmd;                           ///< within the steering angle, rate and a_x limits
    Eigen::Vector3d e1 = Eigen::Vector3d::Zero();  ///< p - p_ref(t) (m, m, rad; heading wrapped), every controller
    Eigen::Vector3d S = Eigen::Vector3d::Zero();   ///< sliding variable, eq. (25) (m/s, m/s, rad/s); zeros for non-SMC
    bool saturated = false;  ///< a limit (steering angle, tyre force, a_x) cut the controller's demand
};

/// One interface for all path-tracking controllers. update() is called at the controller rate
/// (ControllerParams::controlPeriodS, 100 Hz by default) with monotonically increasing t.
class Controller {
public:
    virtual ~Controller();
    /// Forgets all internal state (previous command, closest-point index); the next update starts afresh.
    virtual void reset();
    /// Computes the actuator command. Never allocates, never throws; a non-finite input gives a
    /// finite command (the previous steering command, a_x = 0) with saturated = true.
    virtual ControlOutput update(const ControlInput& in) = 0;
};

enum class ControllerKind {
    Bsmc,         ///< backstepping sliding-mode control, READING-NOTES §5
    FeedForward,  ///< the reference's nominal inputs, no feedback (the paper's "without BSMC")
    PurePursuit,  ///< geometric look-ahead law, counter-phase 4WS, speed loop on the reference
    Stanley,      ///< front-axle heading + cross-track law, counter-phase 4WS, speed loop
};

/// Gains of all controllers (docs/controllers.md explains each default).
struct ControllerParams {
    // BSMC, Table I and READING-NOTES §5.
    double C1 = 2.0;        ///< 1/s: e2 = e1' + C1 e1, eq. (21)
    double h = 3.0;         ///< 1/s: reaching gain, S' = -h S - rho_bar sat(S/Phi)
    double k = 1.0;         ///< 1/s: S = k e1 + e2, eq. (25)
    /// m/s^2 (rad/s^2 for heading): switching gain, above the disturbance acceleration it must
    /// reject (a 2 % cross slope gives 0.196 m/s^2). docs/controllers.md.
    double rhoBar = 0.2;
    /// m/s (rad/s for heading): boundary layer of sat(S/Phi). Inside it |e1| settles below
    /// Phi / (k + C1) = 1.3 cm (13 mrad) when rhoBar exceeds the disturbance.
    double phi = 0.04;

    /// Below this |v_x| (m/s) the BSMC and feed-forward steer by the kinematic inversion, above
    /// lowSpeedEndMps by the tyre-force inversion, smoothly blended between (docs/controllers.md).
    double lowSpeedStartMps = 0.05;
    double lowSpeedEndMps = 0.10;

    /// Nominal update period, s, used for the steering-rate limit of the command when consecutive
    /// update times do not give a usable one (first call, after reset()).
    double controlPeriodS = 0.01;

    // Pure pursuit: look-ahead distance L_d = max(lookAheadMinM, lookAheadTimeS * v).
    double lookAheadMinM = 0.8;     ///< m
    double lookAheadTimeS = 1.5;    ///< s

    // Stanley at the front axle: delta_f = psi_e - atan(k e_fa / (v + v_soft)), delta_r = -delta_f.
    double stanleyGain = 1.5;          ///< k, 1/s
    double stanleySofteningMps = 0.3;  ///< v_soft, m/s, keeps the law finite at rest

    // Speed loop of pure pursuit and Stanley, on the time-parameterized reference.
    double alongTrackGain = 0.5;  ///< 1/s: v_cmd = v_ref + gain (s_ref - s)
    double speedGain = 2.0;       ///< 1/s: a_x = a_ref + gain (v_cmd - v_x)

    friend bool operator==(const ControllerParams&, const ControllerParams&) = default;
};

/// Checks that every gain is finite and in range (C1, h, k, phi, period, look-ahead, Stanley and
/// speed-loop gains > 0; rhoBar, lookAheadTimeS >= 0; 0 <= low-speed start < end). The error
/// names the parameter ("C1", "phi", ...) in Error::field and in its sentence.
[[nodiscard]] Expected<void> validate(const ControllerParams& p);

/// "bsmc", "feedforward", "pure-pursuit", "stanley".
[[nodiscard]] QString toString(ControllerKind kind);
/// Parses one of the names toString() gives (case-insensitive). The error lists the valid names.
[[nodiscard]] Expected<ControllerKind> parseControllerKind(QStringView name);

/// Builds a controller. `model` is the controller's model of the vehicle (it may differ from the
/// plant's), `limits` the actuator limits it must respect. `path`'s spline must outlive the
/// controller; its reverse legs are driven backwards (docs/controllers.md, "Reverse legs").
/// All parameters must be valid (validate() them first); building allocates, updating does not.
[[nodiscard]] std::unique_ptr<Controller> makeController(ControllerKind kind, const ControllerParams& params,
                                                         const VehicleParams& model, const ActuatorLimits& limits,
                                                         const PathReference& path);
/// The same for a path driven forwards throughout.
[[nodiscard]] std::unique_ptr<Controller> makeController(ControllerKind kind, const ControllerParams& params,
                                                         const VehicleParams& model, const ActuatorLimits& limits,
                                                         const CubicSpline& path);

}  // namespace sp
