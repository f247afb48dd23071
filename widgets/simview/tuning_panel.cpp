#include "tuning_panel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QLabel>
#include <QSignalBlocker>
#include <QSlider>
#include <QSpinBox>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace sp {

namespace {

constexpr int kSliderSteps = 1000;
constexpr ControllerKind kKinds[] = {ControllerKind::Bsmc, ControllerKind::FeedForward, ControllerKind::PurePursuit,
                                     ControllerKind::Stanley};

QDoubleSpinBox* spinBox(double min, double max, double step, int decimals, const QString& suffix, const QString& tip)
{
    auto* s = new QDoubleSpinBox;
    s->setRange(min, max);
    s->setSingleStep(step);
    s->setDecimals(decimals);
    s->setSuffix(suffix);
    s->setToolTip(tip);
    s->setKeyboardTracking(false);  // a typed number counts when complete, not at every digit
    s->setAccelerated(true);
    return s;
}

}  // namespace

TuningPanel::TuningPanel(QWidget* parent)
    : QWidget(parent)
    , controller_(new QComboBox)
    , gainNote_(new QLabel)
    , ideal_(new QCheckBox(tr("Ideal (no disturbances)")))
{
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);

    auto* control = new QGroupBox(tr("Controller"));
    auto* grid = new QGridLayout(control);
    grid->setColumnStretch(2, 1);
    for (ControllerKind k : kKinds)
        controller_->addItem(controllerDisplayName(k), static_cast<int>(k));
    controller_->setToolTip(tr("The path-tracking controller to simulate"));
    grid->addWidget(controller_, 0, 0, 1, 3);
    const ControllerParams defaults;
    addGain(grid, QStringLiteral("C1"), tr("C1"), &ControllerParams::C1, 0.1, 20.0, 2, tr(" 1/s"),
            tr("C1 (1/s): how fast the position error is asked to decay, e2 = e1' + C1 e1 (eq. 21); default %1").arg(defaults.C1));
    addGain(grid, QStringLiteral("h"), tr("h"), &ControllerParams::h, 0.1, 20.0, 2, tr(" 1/s"),
            tr("h (1/s): reaching gain of S' = -h S - rho sat(S/Phi); default %1").arg(defaults.h));
    addGain(grid, QStringLiteral("k"), tr("k"), &ControllerParams::k, 0.1, 20.0, 2, tr(" 1/s"),
            tr("k (1/s): weight of e1 in S = k e1 + e2 (eq. 25); default %1").arg(defaults.k));
    addGain(grid, QStringLiteral("rho_bar"), tr("ρ̄"), &ControllerParams::rhoBar, 0.0, 2.0, 3, tr(" m/s²"),
            tr("rho_bar (m/s², rad/s² for heading): switching gain, above the disturbance it must reject "
               "(a 2 % cross slope gives 0.196 m/s²); default %1").arg(defaults.rhoBar));
    addGain(grid, QStringLiteral("Phi"), tr("Φ"), &ControllerParams::phi, 0.001, 0.5, 3, tr(" m/s"),
            tr("Phi (m/s, rad/s for heading): boundary layer of sat(S/Phi); wider is smoother, narrower "
               "tracks closer; default %1").arg(defaults.phi));
    gainNote_->setWordWrap(true);
    gainNote_->setText(tr("The gains apply to BSMC only."));
    grid->addWidget(gainNote_, grid->rowCount(), 0, 1, 3);
    layout->addWidget(control);

    auto* model = new QGroupBox(tr("Vehicle model (Table I)"));
    model->setToolTip(tr("The nominal model the controller is built with; the plant differs from it by the mismatch. "
                         "Track, wheelbase, body length and steering limit come from the plan's parameters."));
    auto* mf = new QFormLayout(model);
    mf->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    const VehicleDynamics vd;
    mass_ = spinBox(10.0, 10000.0, 10.0, 1, tr(" kg"), tr("Mass m of the robot, kilograms"));
    mass_->setValue(vd.massKg);
    mf->addRow(tr("Mass m"), mass_);
    iz_ = spinBox(1.0, 20000.0, 5.0, 1, tr(" kg·m²"), tr("Yaw moment of inertia I_z about the centre of gravity, kilogram square metres"));
    iz_->setValue(vd.izKgM2);
    mf->addRow(tr("Yaw inertia I_z"), iz_);
    cAlphaF_ = spinBox(10.0, 1.0e6, 10.0, 2, tr(" N/rad"), tr("Cornering stiffness C_α of the front axle, newtons per radian"));
    cAlphaF_->setValue(vd.cAlphaF);
    mf->addRow(tr("C_α front"), cAlphaF_);
    cAlphaR_ = spinBox(10.0, 1.0e6, 10.0, 2, tr(" N/rad"), tr("Cornering stiffness C_α of the rear axle, newtons per radian"));
    cAlphaR_->setValue(vd.cAlphaR);
    mf->addRow(tr("C_α rear"), cAlphaR_);
    mu_ = spinBox(0.05, 2.0, 0.05, 2, QString(), tr("Tyre-ground friction coefficient μ (dimensionless)"));
    mu_->setValue(vd.mu);
    mf->addRow(tr("Friction μ"), mu_);
    layout->addWidget(model);

    auto* dist = new QGroupBox(tr("Disturbances"));
    auto* form = new QFormLayout(dist);
    form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    const DisturbanceSettings d;
    ideal_->setToolTip(tr("Exact state for the controller, no model mismatch, noise, latency, slope or offset"));
    form->addRow(ideal_);
    gnssNoise_ = spinBox(0.0, 0.5, 0.005, 3, tr(" m"), tr("1-sigma GNSS position noise per axis, m (RTK: 0.01 m); the heading noise scales with it"));
    gnssNoise_->setValue(d.gnssNoiseM);
    form->addRow(tr("GNSS noise"), gnssNoise_);
    latency_ = spinBox(0.0, 0.5, 0.01, 3, tr(" s"), tr("Delay from a GNSS fix to the controller, s"));
    latency_->setValue(d.latencyS);
    form->addRow(tr("Latency"), latency_);
    mismatch_ = spinBox(-90.0, 90.0, 5.0, 0, tr(" %"),
                        tr("Plant-model mismatch, %: the plant is this much heavier and grips this much less than the controller believes"));
    mismatch_->setValue(d.mismatch * 100.0);
    form->addRow(tr("Mismatch"), mismatch_);
    slope_ = spinBox(-30.0, 30.0, 0.5, 1, tr(" %"), tr("Cross slope, % (rise over run); positive pushes the robot east (+x)"));
    slope_->setValue(d.slopeGrade * 100.0);
    form->addRow(tr("Slope"), slope_);
    offset_ = spinBox(-2.0, 2.0, 0.05, 2, tr(" m"), tr("Initial lateral offset from the path's start, m, positive to the left"));
    offset_->setValue(d.offsetM);
    form->addRow(tr("Start offset"), offset_);
    seed_ = new QSpinBox;
    seed_->setRange(0, 1'000'000'000);
    seed_->setValue(static_cast<int>(d.seed));
    seed_->setKeyboardTracking(false);
    seed_->setToolTip(tr("Seed of the sensor noise: the same seed gives the same run"));
    form->addRow(tr("Seed"), seed_);
    layout->addWidget(dist);
    layout->addStretch(1);

    connect(controller_, &QComboBox::currentIndexChanged, this, [this] {
        updateEnabled();
        userChanged(tr("the controller"));
    });
    connect(ideal_, &QCheckBox::toggled, this, [this] {
        updateEnabled();
        userChanged(tr("Ideal (no disturbances)"));
    });
    // Each setting's name in the undo history is its label in the panel.
    const std::pair<QDoubleSpinBox*, QString> named[] = {
        {gnssNoise_, tr("GNSS noise")}, {latency_, tr("Latency")},        {mismatch_, tr("Mismatch")},
        {slope_, tr("Slope")},          {offset_, tr("Start offset")},   {mass_, tr("Mass m")},
        {iz_, tr("Yaw inertia I_z")},   {cAlphaF_, tr("C_α front")},      {cAlphaR_, tr("C_α rear")},
        {mu_, tr("Friction μ")}};
    for (const auto& [spin, name] : named)
        connect(spin, &QDoubleSpinBox::valueChanged, this, [this, name] { userChanged(name); });
    connect(seed_, &QSpinBox::valueChanged, this, [this] { userChanged(tr("Seed")); });
    setTuning(Tuning{});
}

void TuningPanel::addGain(QGridLayout* grid, const QString& key, const QString& label, double ControllerParams::*member,
                          double min, double max, int decimals, const QString& unit, const QString& tip)
{
    const int row = grid->rowCount();
    auto* name = new QLabel(label);
    name->setToolTip(tip);
    auto* spin = spinBox(min, max, std::pow(10.0, -decimals + 1) , decimals, unit, tip);
    spin->setKeyboardTracking(false);
    auto* slider = new QSlider(Qt::Horizontal);
    slider->setRange(0, kSliderSteps);
    slider->setToolTip(tip);
    const bool log = min > 0.0;
    gains_.push_back({key, member, min, max, log, spin, slider});
    const Gain g = gains_.back();
    auto toSlider = [g](double v) {
        const double f = g.logarithmic ? std::log(v / g.min) / std::log(g.max / g.min) : (v - g.min) / (g.max - g.min);
        return static_cast<int>(std::lround(std::clamp(f, 0.0, 1.0) * kSliderSteps));
    };
    auto fromSlider = [g](int pos) {
        const double f = static_cast<double>(pos) / kSliderSteps;
        return g.logarithmic ? g.min * std::pow(g.max / g.min, f) : g.min + f * (g.max - g.min);
    };
    spin->setValue(ControllerParams{}.*member);
    slider->setValue(toSlider(spin->value()));
    connect(slider, &QSlider::valueChanged, spin, [spin, fromSlider](int pos) { spin->setValue(fromSlider(pos)); });
    connect(spin, &QDoubleSpinBox::valueChanged, this, [this, slider, toSlider, label](double v) {
        const QSignalBlocker block(slider);
        slider->setValue(toSlider(v));
        userChanged(label);
    });
    grid->addWidget(name, row, 0);
    grid->addWidget(spin, row, 1);
    grid->addWidget(slider, row, 2);
}

void TuningPanel::updateEnabled()
{
    const bool bsmc = static_cast<ControllerKind>(controller_->currentData().toInt()) == ControllerKind::Bsmc;
    for (const Gain& g : gains_) {
        g.spin->setEnabled(bsmc);
        g.slider->setEnabled(bsmc);
    }
    gainNote_->setVisible(!bsmc);
    const bool real = !ideal_->isChecked();
    for (QWidget* w : {static_cast<QWidget*>(gnssNoise_), static_cast<QWidget*>(latency_), static_cast<QWidget*>(mismatch_),
                       static_cast<QWidget*>(slope_), static_cast<QWidget*>(offset_), static_cast<QWidget*>(seed_)})
        w->setEnabled(real);
}

Tuning TuningPanel::tuning() const
{
    // A spin box rounds to its decimals; a value it still shows as set keeps its exact value (a
    // mission file may hold more digits), so that an edit of one setting changes no other.
    const auto value = [](const QDoubleSpinBox* spin, double exact, double scale = 1.0) {
        return spin->textFromValue(spin->value()) == spin->textFromValue(exact * scale) ? exact : spin->value() / scale;
    };
    Tuning t = shown_;
    t.controller = static_cast<ControllerKind>(controller_->currentData().toInt());
    for (const Gain& g : gains_)
        t.gains.*g.member = value(g.spin, shown_.gains.*g.member);
    const DisturbanceSettings& was = shown_.simulation;
    DisturbanceSettings& d = t.simulation;
    d.ideal = ideal_->isChecked();
    d.gnssNoiseM = value(gnssNoise_, was.gnssNoiseM);
    d.latencyS = value(latency_, was.latencyS);
    d.mismatch = value(mismatch_, was.mismatch, 100.0);
    d.slopeGrade = value(slope_, was.slopeGrade, 100.0);
    d.offsetM = value(offset_, was.offsetM);
    if (static_cast<std::uint64_t>(seed_->value()) != std::min<std::uint64_t>(was.seed, static_cast<std::uint64_t>(seed_->maximum())))
        d.seed = static_cast<std::uint64_t>(seed_->value());
    d.vehicle = VehicleDynamics{value(mass_, was.vehicle.massKg), value(iz_, was.vehicle.izKgM2),
                                value(cAlphaF_, was.vehicle.cAlphaF), value(cAlphaR_, was.vehicle.cAlphaR),
                                value(mu_, was.vehicle.mu)};
    return t;
}

void TuningPanel::setTuning(const Tuning& tuning)
{
    setting_ = true;
    shown_ = tuning;
    const DisturbanceSettings& d = tuning.simulation;
    controller_->setCurrentIndex(controller_->findData(static_cast<int>(tuning.controller)));
    for (const Gain& g : gains_)
        g.spin->setValue(tuning.gains.*g.member);  // the slider follows
    ideal_->setChecked(d.ideal);
    gnssNoise_->setValue(d.gnssNoiseM);
    latency_->setValue(d.latencyS);
    mismatch_->setValue(d.mismatch * 100.0);
    slope_->setValue(d.slopeGrade * 100.0);
    offset_->setValue(d.offsetM);
    seed_->setValue(static_cast<int>(std::min<std::uint64_t>(d.seed, static_cast<std::uint64_t>(seed_->maximum()))));
    mass_->setValue(d.vehicle.massKg);
    iz_->setValue(d.vehicle.izKgM2);
    cAlphaF_->setValue(d.vehicle.cAlphaF);
    cAlphaR_->setValue(d.vehicle.cAlphaR);
    mu_->setValue(d.vehicle.mu);
    setting_ = false;
    updateEnabled();
}

void TuningPanel::userChanged(const QString& what)
{
    if (setting_)
        return;
    emit edited(tuning(), what);
}

QDoubleSpinBox* TuningPanel::vehicleSpinBox(const QString& key) const
{
    if (key == QLatin1String("mass"))
        return mass_;
    if (key == QLatin1String("iz"))
        return iz_;
    if (key == QLatin1String("c_alpha_f"))
        return cAlphaF_;
    if (key == QLatin1String("c_alpha_r"))
        return cAlphaR_;
    if (key == QLatin1String("mu"))
        return mu_;
    return nullptr;
}

QDoubleSpinBox* TuningPanel::gainSpinBox(const QString& key) const
{
    for (const Gain& g : gains_)
        if (g.key == key)
            return g.spin;
    return nullptr;
}

QSlider* TuningPanel::gainSlider(const QString& key) const
{
    for (const Gain& g : gains_)
        if (g.key == key)
            return g.slider;
    return nullptr;
}

}  // namespace sp
