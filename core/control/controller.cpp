#include "control/controller.h"

#include "control/bsmc_controller.h"
#include "control/pure_pursuit_controller.h"
#include "control/stanley_controller.h"

#include <cmath>

#include <QCoreApplication>

namespace sp {

Controller::~Controller() = default;
void Controller::reset() {}

namespace {

struct KindName {
    ControllerKind kind;
    const char* name;
};
constexpr KindName kKindNames[] = {
    {ControllerKind::Bsmc, "bsmc"},
    {ControllerKind::FeedForward, "feedforward"},
    {ControllerKind::PurePursuit, "pure-pursuit"},
    {ControllerKind::Stanley, "stanley"},
};

std::unexpected<Error> badParameter(const char* name, const QString& sentence)
{
    return fail(Error::Kind::Invalid, sentence, {}, -1, {}, QString::fromLatin1(name));
}

QString number(double v) { return QString::number(v, 'g', 6); }

Expected<void> require(bool ok, double value, const char* name, const char* what, const char* rule, const char* unit)
{
    if (ok && std::isfinite(value))
        return {};
    const QString u = *unit ? QStringLiteral(" ") + QString::fromLatin1(unit) : QString();
    return badParameter(
        name,
        QCoreApplication::translate("sp::Controller", "The %1 (%2) must be finite and %3%4; it is %5%4.")
            .arg(QString::fromLatin1(what), QString::fromLatin1(name), QString::fromLatin1(rule), u, number(value)));
}

}  // namespace

QString toString(ControllerKind kind)
{
    for (const KindName& k : kKindNames)
        if (k.kind == kind)
            return QString::fromLatin1(k.name);
    return {};
}

Expected<ControllerKind> parseControllerKind(QStringView name)
{
    const QStringView trimmed = name.trimmed();
    for (const KindName& k : kKindNames)
        if (trimmed.compare(QLatin1StringView(k.name), Qt::CaseInsensitive) == 0)
            return k.kind;
    return fail(
        Error::Kind::Parse,
        QCoreApplication::translate(
            "sp::Controller", "Unknown controller \"%1\"; expected one of bsmc, feedforward, pure-pursuit, stanley.")
            .arg(name.toString()),
        {}, -1, {}, QStringLiteral("controller"));
}

Expected<void> validate(const ControllerParams& p)
{
    const auto checks = {
        require(p.C1 > 0.0, p.C1, "C1", "BSMC gain C1", "greater than 0", "1/s"),
        require(p.h > 0.0, p.h, "h", "BSMC reaching gain h", "greater than 0", "1/s"),
        require(p.k > 0.0, p.k, "k", "BSMC gain k", "greater than 0", "1/s"),
        require(p.rhoBar >= 0.0, p.rhoBar, "rhoBar", "BSMC switching gain rho_bar", "at least 0", "m/s^2"),
        require(p.phi > 0.0, p.phi, "phi", "BSMC boundary layer Phi", "greater than 0", "m/s"),
        require(p.lowSpeedStartMps >= 0.0, p.lowSpeedStartMps, "lowSpeedStartMps",
                "speed where the controller's low-speed range ends", "at least 0", "m/s"),
        require(p.lowSpeedEndMps > p.lowSpeedStartMps, p.lowSpeedEndMps, "lowSpeedEndMps",
                "speed above which the controller inverts the tyre model", "greater than lowSpeedStartMps", "m/s"),
        require(p.controlPeriodS > 0.0, p.controlPeriodS, "controlPeriodS", "control period", "greater than 0", "s"),
        require(p.lookAheadMinM > 0.0, p.lookAheadMinM, "lookAheadMinM", "minimum look-ahead distance",
                "greater than 0", "m"),
        require(p.lookAheadTimeS >= 0.0, p.lookAheadTimeS, "lookAheadTimeS", "look-ahead time", "at least 0", "s"),
        require(p.stanleyGain > 0.0, p.stanleyGain, "stanleyGain", "Stanley gain", "greater than 0", "1/s"),
        require(p.stanleySofteningMps > 0.0, p.stanleySofteningMps, "stanleySofteningMps", "Stanley softening speed",
                "greater than 0", "m/s"),
        require(p.alongTrackGain > 0.0, p.alongTrackGain, "alongTrackGain", "along-track gain", "greater than 0",
                "1/s"),
        require(p.speedGain > 0.0, p.speedGain, "speedGain", "speed-loop gain", "greater than 0", "1/s"),
    };
    for (const auto& c : checks)
        if (!c)
            return c;
    return {};
}

std::unique_ptr<Controller> makeController(ControllerKind kind, const ControllerParams& params,
                                           const VehicleParams& model, const ActuatorLimits& limits,
                                           const CubicSpline& path)
{
    return makeController(kind, params, model, limits, PathReference(path));
}

std::unique_ptr<Controller> makeController(ControllerKind kind, const ControllerParams& params,
                                           const VehicleParams& model, const ActuatorLimits& limits,
                                           const PathReference& path)
{
    switch (kind) {
    case ControllerKind::Bsmc:
        return std::make_unique<BsmcController>(params, model, limits, path);
    case ControllerKind::FeedForward:
        return std::make_unique<FeedForwardController>(params, model, limits, path);
    case ControllerKind::PurePursuit:
        return std::make_unique<PurePursuitController>(params, model, limits, path);
    case ControllerKind::Stanley:
        return std::make_unique<StanleyController>(params, model, limits, path);
    }
    return std::make_unique<BsmcController>(params, model, limits, path);
}

}  // namespace sp
