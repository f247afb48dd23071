#include "parameter_dock.h"

#include "commands.h"
#include "geo/crs.h"
#include "mission_document.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QScrollArea>
#include <QSpinBox>
#include <QVBoxLayout>

#include <numbers>

namespace sp {

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
}

ParameterDock::ParameterDock(MissionDocument* doc, QWidget* parent)
    : QDockWidget(tr("Parameters"), parent)
    , doc_(doc)
    , page_(new QWidget)
{
    setObjectName(QStringLiteral("parameterDock"));
    auto* layout = new QVBoxLayout(page_);

    auto* vehicle = new QGroupBox(tr("Vehicle (Table I)"));
    auto* vf = new QFormLayout(vehicle);
    vf->addRow(tr("Track w"), addSpin(QStringLiteral("track"), 0.1, 10, 0.01, 3, tr(" m"),
                                      tr("Distance between the left and right wheel centre lines, metres")));
    vf->addRow(tr("Body length l"), addSpin(QStringLiteral("body_length"), 0.1, 20, 0.05, 3, tr(" m"),
                                            tr("Length of the body, for the headland footprint check, metres")));
    vf->addRow(tr("Wheelbase L"), addSpin(QStringLiteral("wheelbase"), 0.1, 20, 0.05, 3, tr(" m"),
                                          tr("Distance between the front and rear axles, metres")));
    vf->addRow(tr("Tyre width"), addSpin(QStringLiteral("tyre_width"), 0.0, 2, 0.01, 3, tr(" m"),
                                         tr("Width of a tyre; a wheel is on a bed when its edge crosses the bed edge, metres")));
    vf->addRow(tr("Steering limit δmax"), addSpin(QStringLiteral("steer_limit"), 1, 89, 0.5, 1, tr(" °"),
                                                  tr("Largest steering angle of each axle, degrees")));
    vf->addRow(tr("Max row speed"), addSpin(QStringLiteral("max_row_speed"), 0.05, 10, 0.05, 2, tr(" m/s"),
                                            tr("Fastest the robot may drive along a row (its drive, the crop, a mounted "
                                               "implement), metres per second; a faster row fails the checks")));
    vf->addRow(tr("Max turn speed"), addSpin(QStringLiteral("max_turn_speed"), 0.05, 10, 0.05, 2, tr(" m/s"),
                                             tr("Fastest the robot may drive in a headland turn, metres per second; a "
                                                "faster turn fails the checks")));
    canReverse_ = new QCheckBox(tr("May reverse (K-turns)"));
    canReverse_->setToolTip(tr("On: where no forward turn fits the headland, the planner may use a three-point turn "
                               "with a reverse leg. Off: forward turns only."));
    vf->addRow(canReverse_);
    connect(canReverse_, &QCheckBox::toggled, this, [this] {
        if (!refreshing_)
            applyVehicle();
    });
    layout->addWidget(vehicle);

    auto* field = new QGroupBox(tr("Field (Table II)"));
    auto* ff = new QFormLayout(field);
    ff->addRow(tr("Bed width w_f"), addSpin(QStringLiteral("w_f"), 0.05, 20, 0.01, 3, tr(" m"), tr("Width of a crop bed (strip), metres")));
    ff->addRow(tr("Furrow width w_p"), addSpin(QStringLiteral("w_p"), 0.05, 50, 0.01, 3, tr(" m"), tr("Width of the furrow between two beds, metres")));
    ff->addRow(tr("Wheel clearance w_w"), addSpin(QStringLiteral("w_w"), 0.0, 5, 0.01, 3, tr(" m"), tr("Design clearance of a wheel centre line to the bed edge, metres")));
    ff->addRow(tr("Headland depth w_b"), addSpin(QStringLiteral("w_b"), 0.1, 100, 0.1, 2, tr(" m"), tr("Depth of the headland beyond the bed ends, metres")));
    ff->addRow(tr("Turn radius r_m"), addSpin(QStringLiteral("r_m"), 0.1, 100, 0.05, 3, tr(" m"), tr("Planning radius of the U-turn; must be at least (w_f + w_p)/2, metres")));
    layout->addWidget(field);

    auto* timing = new QGroupBox(tr("Path and timing"));
    auto* tf = new QFormLayout(timing);
    pathStyle_ = new QComboBox;
    pathStyle_->addItem(tr("Straight rows, smooth turns"), static_cast<int>(PathStyle::StraightRows));
    pathStyle_->addItem(tr("Paper's spline (Table III)"), static_cast<int>(PathStyle::PaperSpline));
    pathStyle_->setToolTip(tr("Straight rows: every row exactly on its centre line, turns in the headland as wide as "
                              "fits (at most r_m). Paper's spline: one spline through the Table III points, as in "
                              "the paper; its rows bulge and its turn can be tighter than the robot can steer."));
    tf->addRow(tr("Path style"), pathStyle_);
    connect(pathStyle_, &QComboBox::currentIndexChanged, this, [this] {
        if (refreshing_)
            return;
        const auto style = static_cast<PathStyle>(pathStyle_->currentData().toInt());
        if (auto ok = commands::setPathStyle(*doc_, style); !ok)
            emit message(ok.error().message);
    });
    styleHint_ = new QLabel;
    styleHint_->setObjectName(QStringLiteral("styleHint"));
    styleHint_->setWordWrap(true);
    styleHint_->setTextFormat(Qt::RichText);
    styleHint_->setStyleSheet(QStringLiteral("QLabel { color: #8a0000; }"));
    styleHint_->hide();
    tf->addRow(styleHint_);
    connect(styleHint_, &QLabel::linkActivated, this, [this] {
        if (auto ok = commands::setPathStyle(*doc_, PathStyle::StraightRows); !ok)
            emit message(ok.error().message);
    });

    rowOrder_ = new QComboBox;
    rowOrder_->addItem(tr("Automatic: least time that fits"), static_cast<int>(RowOrder::Kind::Auto));
    rowOrder_->addItem(tr("Serpentine: the next row each time"), static_cast<int>(RowOrder::Kind::Serpentine));
    rowOrder_->addItem(tr("Skip rows"), static_cast<int>(RowOrder::Kind::Skip));
    rowOrder_->addItem(tr("As surveyed"), static_cast<int>(RowOrder::Kind::Survey));
    rowOrder_->setToolTip(tr("The order the rows are driven in. Automatic: the order of least total time whose every "
                             "turn fits the headland. Skip rows: turn into the row K + 1 further and come back later for "
                             "the rows skipped, so that each turn spans more than one row spacing."));
    skip_ = new QSpinBox;
    skip_->setRange(1, 20);
    skip_->setPrefix(tr("K = "));
    skip_->setToolTip(tr("Rows skipped by each turn"));
    skip_->setKeyboardTracking(false);
    auto* orderRow = new QHBoxLayout;
    orderRow->addWidget(rowOrder_, 1);
    orderRow->addWidget(skip_);
    tf->addRow(tr("Row order"), orderRow);
    connect(rowOrder_, &QComboBox::currentIndexChanged, this, [this] {
        if (!refreshing_)
            applyRowOrder();
    });
    connect(skip_, &QSpinBox::valueChanged, this, [this] {
        if (!refreshing_)
            applyRowOrder();
    });
    anchorOrder_ = new QComboBox;
    anchorOrder_->addItem(tr("By their places and names"), static_cast<int>(AnchorOrder::Geometry));
    anchorOrder_->addItem(tr("In driving order, pairs as listed"), static_cast<int>(AnchorOrder::Driving));
    anchorOrder_->setToolTip(tr("How the anchors pair into rows. By their places and names: in any survey order, each "
                                "row's start paired with its end and the rows ordered across the field. In driving order: "
                                "anchors 1 and 2 are the first row as driven, 3 and 4 the second, and so on."));
    tf->addRow(tr("Anchor pairing"), anchorOrder_);
    connect(anchorOrder_, &QComboBox::currentIndexChanged, this, [this] {
        if (refreshing_)
            return;
        if (auto ok = commands::setAnchorOrder(*doc_, static_cast<AnchorOrder>(anchorOrder_->currentData().toInt())); !ok) {
            emit message(ok.error().toString());
            refresh();
        }
    });
    fixedTime_ = new QCheckBox(tr("Same time for every segment"));
    fixedTime_->setToolTip(tr("On: every path segment takes the segment time (the paper: 40 s). Off: times from the speeds."));
    tf->addRow(fixedTime_);
    tf->addRow(tr("Segment time T"), addSpin(QStringLiteral("segment_time"), 0.1, 3600, 1, 1, tr(" s"), tr("Time for each path segment, seconds")));
    tf->addRow(tr("Row speed"), addSpin(QStringLiteral("row_speed"), 0.01, 10, 0.05, 2, tr(" m/s"), tr("Speed along the rows, metres per second")));
    tf->addRow(tr("Turn speed"), addSpin(QStringLiteral("turn_speed"), 0.01, 10, 0.05, 2, tr(" m/s"), tr("Speed in the U-turns, metres per second")));
    connect(fixedTime_, &QCheckBox::toggled, this, [this] {
        if (!refreshing_)
            applyTiming();
    });
    layout->addWidget(timing);

    auto* crs = new QGroupBox(tr("Coordinate reference system"));
    auto* cf = new QFormLayout(crs);
    epsg_ = new QLineEdit;
    epsg_->setPlaceholderText(QStringLiteral("EPSG:3826"));
    epsg_->setToolTip(tr("Plane CRS of the mission as an EPSG code, e.g. EPSG:3826 (TWD97 / TM2 zone 121) or a UTM zone"));
    auto* apply = new QPushButton(tr("Apply"));
    auto* row = new QHBoxLayout;
    row->addWidget(epsg_);
    row->addWidget(apply);
    cf->addRow(tr("EPSG"), row);
    crsName_ = new QLabel;
    crsName_->setWordWrap(true);
    cf->addRow(crsName_);
    connect(apply, &QPushButton::clicked, this, &ParameterDock::applyCrs);
    connect(epsg_, &QLineEdit::returnPressed, this, &ParameterDock::applyCrs);
    layout->addWidget(crs);
    layout->addStretch(1);

    auto* scroll = new QScrollArea;
    scroll->setWidgetResizable(true);
    scroll->setWidget(page_);
    setWidget(scroll);

    connect(doc_, &MissionDocument::stateChanged, this, &ParameterDock::refresh);
    connect(doc_, &MissionDocument::planChanged, this, &ParameterDock::refreshHint);
    refresh();
    refreshHint();
}

QDoubleSpinBox* ParameterDock::addSpin(const QString& key, double min, double max, double step, int decimals,
                                       const QString& suffix, const QString& tip)
{
    auto* spin = new QDoubleSpinBox(page_);
    spin->setObjectName(key);
    spin->setRange(min, max);
    spin->setSingleStep(step);
    spin->setDecimals(decimals);
    spin->setSuffix(suffix);
    spin->setToolTip(tip);
    spin->setKeyboardTracking(false);  // one command per finished value, not per keystroke
    connect(spin, &QDoubleSpinBox::valueChanged, this, [this, key] {
        if (refreshing_)
            return;
        if (key == QLatin1String("track") || key == QLatin1String("body_length") || key == QLatin1String("wheelbase")
            || key == QLatin1String("tyre_width") || key == QLatin1String("steer_limit")
            || key.startsWith(QLatin1String("max_")))
            applyVehicle();
        else if (key.startsWith(QLatin1String("w_")) || key == QLatin1String("r_m"))
            applyField();
        else
            applyTiming();
    });
    return spin;
}

QDoubleSpinBox* ParameterDock::spinBox(const QString& key) const
{
    return page_->findChild<QDoubleSpinBox*>(key);
}

void ParameterDock::refresh()
{
    refreshing_ = true;
    const MissionSettings& s = doc_->settings();
    spinBox(QStringLiteral("track"))->setValue(s.vehicle.track);
    spinBox(QStringLiteral("body_length"))->setValue(s.vehicle.bodyLength);
    spinBox(QStringLiteral("wheelbase"))->setValue(s.vehicle.wheelbase);
    spinBox(QStringLiteral("tyre_width"))->setValue(s.vehicle.tyreWidth);
    spinBox(QStringLiteral("steer_limit"))->setValue(s.vehicle.steerLimitRad / kDeg);
    spinBox(QStringLiteral("max_row_speed"))->setValue(s.vehicle.maxRowSpeedMps);
    spinBox(QStringLiteral("max_turn_speed"))->setValue(s.vehicle.maxTurnSpeedMps);
    spinBox(QStringLiteral("w_f"))->setValue(s.field.wf);
    spinBox(QStringLiteral("w_p"))->setValue(s.field.wp);
    spinBox(QStringLiteral("w_w"))->setValue(s.field.ww);
    spinBox(QStringLiteral("w_b"))->setValue(s.field.wb);
    spinBox(QStringLiteral("r_m"))->setValue(s.field.rm);
    pathStyle_->setCurrentIndex(pathStyle_->findData(static_cast<int>(s.pathStyle)));
    rowOrder_->setCurrentIndex(rowOrder_->findData(static_cast<int>(s.rowOrder.kind)));
    skip_->setValue(s.rowOrder.skip);
    skip_->setEnabled(s.rowOrder.kind == RowOrder::Kind::Skip);
    anchorOrder_->setCurrentIndex(anchorOrder_->findData(static_cast<int>(s.anchorOrder)));
    canReverse_->setChecked(s.vehicle.canReverse);
    fixedTime_->setChecked(s.timing.segmentTimeS.has_value());
    spinBox(QStringLiteral("segment_time"))->setValue(s.timing.segmentTimeS.value_or(40.0));
    spinBox(QStringLiteral("segment_time"))->setEnabled(s.timing.segmentTimeS.has_value());
    spinBox(QStringLiteral("row_speed"))->setValue(s.timing.rowSpeedMps);
    spinBox(QStringLiteral("row_speed"))->setEnabled(!s.timing.segmentTimeS.has_value());
    spinBox(QStringLiteral("turn_speed"))->setValue(s.timing.turnSpeedMps);
    spinBox(QStringLiteral("turn_speed"))->setEnabled(!s.timing.segmentTimeS.has_value());
    epsg_->setText(s.epsg ? QStringLiteral("EPSG:%1").arg(*s.epsg) : QString());
    crsName_->setText(doc_->crsDisplayName());
    refreshing_ = false;
}

void ParameterDock::applyVehicle()
{
    VehicleFootprint v = doc_->settings().vehicle;
    v.track = spinBox(QStringLiteral("track"))->value();
    v.bodyLength = spinBox(QStringLiteral("body_length"))->value();
    v.wheelbase = spinBox(QStringLiteral("wheelbase"))->value();
    v.tyreWidth = spinBox(QStringLiteral("tyre_width"))->value();
    v.steerLimitRad = spinBox(QStringLiteral("steer_limit"))->value() * kDeg;
    v.maxRowSpeedMps = spinBox(QStringLiteral("max_row_speed"))->value();
    v.maxTurnSpeedMps = spinBox(QStringLiteral("max_turn_speed"))->value();
    v.canReverse = canReverse_->isChecked();
    if (auto ok = commands::setVehicleFootprint(*doc_, v); !ok) {
        emit message(ok.error().toString());
        refresh();
    }
}

void ParameterDock::applyRowOrder()
{
    RowOrder order;
    order.kind = static_cast<RowOrder::Kind>(rowOrder_->currentData().toInt());
    order.skip = skip_->value();
    if (auto ok = commands::setRowOrder(*doc_, order); !ok) {
        emit message(ok.error().toString());
        refresh();
    }
}

QString ParameterDock::styleHint() const
{
    return styleHint_->isHidden() ? QString() : styleHint_->text();
}

void ParameterDock::refreshHint()
{
    // The plan shown, not the settings being edited: the hint explains what the map shows.
    const Mission* m = doc_->mission();
    QString text;
    if (m && m->settings.pathStyle == PathStyle::PaperSpline && m->report.hasErrors()) {
        bool byStyle = false;  // what the paper's global spline does: bulging rows, wheels on beds, tight turns
        for (const PathFinding& f : m->report.findings)
            byStyle = byStyle || (f.severity == PathFinding::Severity::Error
                                  && (f.kind == PathFinding::Kind::RowDeviation || f.kind == PathFinding::Kind::WheelOnBed
                                      || f.kind == PathFinding::Kind::RadiusBelowPhysical));
        if (byStyle) {
            const QString why = m->report.rowDeviationMaxM >= 0.005
                                    ? tr("Rows bulge up to %1 m: the straight-rows style keeps them on their centre lines.")
                                          .arg(m->report.rowDeviationMaxM, 0, 'f', 2)
                                    : tr("The paper's spline turns tighter than the robot steers: the straight-rows style "
                                         "keeps its turns within the steering limit.");
            text = why.toHtmlEscaped() + QStringLiteral(" <a href=\"straight-rows\">%1</a>").arg(tr("Use straight rows"));
        }
    }
    styleHint_->setText(text);
    styleHint_->setVisible(!text.isEmpty());
}

void ParameterDock::applyField()
{
    FieldParams f = doc_->settings().field;
    f.wf = spinBox(QStringLiteral("w_f"))->value();
    f.wp = spinBox(QStringLiteral("w_p"))->value();
    f.ww = spinBox(QStringLiteral("w_w"))->value();
    f.wb = spinBox(QStringLiteral("w_b"))->value();
    f.rm = spinBox(QStringLiteral("r_m"))->value();
    if (auto ok = commands::setFieldParams(*doc_, f); !ok) {
        emit message(ok.error().toString());
        refresh();
    }
}

void ParameterDock::applyTiming()
{
    Timing t = doc_->settings().timing;
    if (fixedTime_->isChecked())
        t.segmentTimeS = spinBox(QStringLiteral("segment_time"))->value();
    else
        t.segmentTimeS.reset();
    t.rowSpeedMps = spinBox(QStringLiteral("row_speed"))->value();
    t.turnSpeedMps = spinBox(QStringLiteral("turn_speed"))->value();
    if (auto ok = commands::setTiming(*doc_, t); !ok)
        emit message(ok.error().toString());
    refresh();
}

void ParameterDock::applyCrs()
{
    auto code = parseEpsg(epsg_->text().trimmed());
    if (!code) {
        emit message(code.error().toString());
        refresh();
        return;
    }
    if (auto ok = commands::setCrs(*doc_, *code); !ok) {
        emit message(ok.error().toString());
        refresh();
    }
}

}  // namespace sp
