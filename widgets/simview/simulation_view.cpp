#include "simulation_view.h"

#include "commands.h"
#include "map_view.h"
#include "metrics_table.h"
#include "mission_document.h"
#include "sim_settings.h"
#include "tuning_panel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QScrollArea>
#include <QShowEvent>
#include <QSignalBlocker>
#include <QSlider>
#include <QSplitter>
#include <QStyle>
#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <future>

namespace sp {

namespace {

constexpr double kSliderResolutionS = 0.01;  // one slider step
constexpr int kFrameMs = 33;                 // about 30 playback frames per second
constexpr double kStepS = 1.0;
constexpr ControllerKind kBaselineKinds[] = {ControllerKind::FeedForward, ControllerKind::PurePursuit,
                                             ControllerKind::Stanley, ControllerKind::Bsmc};

QToolButton* toolButton(const QString& text, QStyle::StandardPixmap icon, const QString& tip, QWidget* parent)
{
    auto* b = new QToolButton(parent);
    b->setText(text);
    b->setIcon(parent->style()->standardIcon(icon));
    b->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    b->setToolTip(tip);
    b->setAutoRaise(true);
    return b;
}

}  // namespace

SimulationView::SimulationView(MissionDocument* doc, QWidget* parent)
    : QWidget(parent)
    , doc_(doc)
    , tuning_(new TuningPanel)
    , metrics_(new MetricsTable)
    , baselineCombo_(new QComboBox)
    , map_(new MapView(doc))
    , splitter_(new QSplitter(Qt::Horizontal))
    , banner_(new QLabel)
    , speedCombo_(new QComboBox)
    , follow_(new QCheckBox(tr("Follow robot")))
    , slider_(new QSlider(Qt::Horizontal))
    , timeLabel_(new QLabel)
    , progress_(new QProgressBar)
    , progressLabel_(new QLabel(tr("Simulating...")))
    , playTimer_(new QTimer(this))
    , busyTimer_(new QTimer(this))
{
    // Left: tuning and metrics.
    auto* left = new QWidget;
    auto* leftLayout = new QVBoxLayout(left);
    leftLayout->setContentsMargins(4, 4, 4, 4);
    auto* metricsBox = new QGroupBox(tr("Metrics"));
    auto* metricsLayout = new QVBoxLayout(metricsBox);
    auto* baselineRow = new QHBoxLayout;
    baselineRow->addWidget(new QLabel(tr("Baseline:")));
    for (ControllerKind k : kBaselineKinds)
        baselineCombo_->addItem(controllerDisplayName(k), static_cast<int>(k));
    baselineCombo_->setToolTip(tr("A controller with its default gains to compare with, on the same path and disturbances"));
    baselineRow->addWidget(baselineCombo_, 1);
    metricsLayout->addLayout(baselineRow);
    metricsLayout->addWidget(metrics_);
    auto* scroll = new QScrollArea;
    scroll->setWidget(tuning_);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    leftLayout->addWidget(scroll, 1);
    leftLayout->addWidget(metricsBox);
    left->setMinimumWidth(300);

    // Right: the plots, one above the other, on one time axis.
    auto* plotSplitter = new QSplitter(Qt::Vertical);
    plotSplitter->setChildrenCollapsible(false);
    for (SimPlotKind k : kAllSimPlotKinds) {
        auto* p = new SimPlotWidget(k);
        plots_[static_cast<std::size_t>(k)] = p;
        plotSplitter->addWidget(p);
        plotSplitter->setStretchFactor(plotSplitter->count() - 1, k == SimPlotKind::LaneMargins ? 2 : 1);
        p->setTimeAxisLabelVisible(k == kAllSimPlotKinds.back());
        connect(p, &SimPlotWidget::seekRequested, this, [this](double t) {
            pause();
            setTime(t);
        });
        connect(p, &SimPlotWidget::message, this, &SimulationView::message);
        connect(p, &SimPlotWidget::timeRangeChanged, this, [this, p](double t0, double t1) {
            for (SimPlotWidget* other : plots_)
                if (other != p)
                    other->setTimeRange(t0, t1);
        });
    }

    splitter_->addWidget(left);
    splitter_->addWidget(map_);
    splitter_->addWidget(plotSplitter);
    splitter_->setChildrenCollapsible(false);
    splitter_->setStretchFactor(0, 0);
    splitter_->setStretchFactor(1, 2);
    splitter_->setStretchFactor(2, 3);
    splitter_->setSizes({340, 480, 780});
    map_->setMinimumWidth(240);
    // The run is what matters here: the plan's own tracks and construction points are off by
    // default (View > Layers brings them back), which also keeps the legend clear of the field.
    for (MapView::Layer l : {MapView::Layer::Furrows, MapView::Layer::WheelTracks, MapView::Layer::Wheels, MapView::Layer::Generated})
        map_->setLayerVisible(l, false);
    plotSplitter->setMinimumWidth(360);

    // The banner says why nothing is simulated, over the whole view.
    banner_->setWordWrap(true);
    banner_->setStyleSheet(QStringLiteral("QLabel { background: #fff0f0; color: #8a0000; border: 2px solid #c00000; "
                                          "border-radius: 4px; padding: 6px; }"));
    banner_->hide();

    // Playback bar.
    auto* bar = new QHBoxLayout;
    bar->setContentsMargins(4, 2, 4, 2);
    playButton_ = toolButton(tr("Run"), QStyle::SP_MediaPlay, tr("Play the run (Space)"), this);
    auto* pauseButton = toolButton(tr("Pause"), QStyle::SP_MediaPause, tr("Pause the playback (Space)"), this);
    auto* stepButton = toolButton(tr("Step"), QStyle::SP_MediaSeekForward, tr("Forward %1 s of run time, paused").arg(kStepS), this);
    auto* restartButton = toolButton(tr("Restart"), QStyle::SP_MediaSkipBackward, tr("Back to t = 0 s and play"), this);
    connect(playButton_, &QToolButton::clicked, this, &SimulationView::play);
    connect(pauseButton, &QToolButton::clicked, this, &SimulationView::pause);
    connect(stepButton, &QToolButton::clicked, this, &SimulationView::step);
    connect(restartButton, &QToolButton::clicked, this, &SimulationView::restart);
    for (int s : {1, 2, 5, 10, 20, 50, 100, 200, 500, 1000})
        speedCombo_->addItem(tr("%1×").arg(s), s);
    speedCombo_->setCurrentIndex(speedCombo_->findData(10));
    speedCombo_->setToolTip(tr("Playback speed: seconds of run time per second"));
    connect(speedCombo_, &QComboBox::currentIndexChanged, this, [this] { speed_ = speedCombo_->currentData().toDouble(); });
    follow_->setToolTip(tr("Keep the robot in the middle of the map"));
    connect(follow_, &QCheckBox::toggled, map_, &MapView::setFollowRobot);
    connect(follow_, &QCheckBox::toggled, this, &SimulationView::followRobotChanged);
    slider_->setToolTip(tr("Time in the run: drag to scrub"));
    slider_->setRange(0, 0);
    connect(slider_, &QSlider::valueChanged, this, [this](int v) { setTime(v * kSliderResolutionS); });
    connect(slider_, &QSlider::sliderPressed, this, &SimulationView::pause);
    timeLabel_->setMinimumWidth(timeLabel_->fontMetrics().horizontalAdvance(tr("t = 0000.0 s / 0000.0 s")));
    timeLabel_->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
    progress_->setRange(0, 0);  // busy indicator: a run's length is not known in advance
    progress_->setMaximumWidth(120);
    progress_->setMaximumHeight(14);
    progress_->setTextVisible(false);
    progress_->hide();
    progressLabel_->hide();
    for (QWidget* w : {static_cast<QWidget*>(playButton_), static_cast<QWidget*>(pauseButton), static_cast<QWidget*>(stepButton),
                       static_cast<QWidget*>(restartButton)})
        bar->addWidget(w);
    bar->addSpacing(8);
    bar->addWidget(new QLabel(tr("Speed")));
    bar->addWidget(speedCombo_);
    bar->addWidget(follow_);
    bar->addSpacing(8);
    bar->addWidget(slider_, 1);
    bar->addWidget(timeLabel_);
    bar->addWidget(progressLabel_);
    bar->addWidget(progress_);

    auto* layout = new QVBoxLayout(this);
    // An explicit minimum, below what the panels add up to: as a tab next to the plan view, the
    // view's minimum would otherwise squeeze the plan docks even while it is hidden.
    setMinimumSize(480, 320);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(2);
    layout->addWidget(banner_);
    layout->addWidget(splitter_, 1);
    layout->addLayout(bar);

    playTimer_->setInterval(kFrameMs);
    playTimer_->setTimerType(Qt::PreciseTimer);
    connect(playTimer_, &QTimer::timeout, this, &SimulationView::tick);
    // Anything that takes longer than half a second gets the busy indicator.
    busyTimer_->setSingleShot(true);
    busyTimer_->setInterval(500);
    connect(busyTimer_, &QTimer::timeout, this, &SimulationView::updateBusy);

    connect(doc_, &MissionDocument::planChanged, this, &SimulationView::planChanged);
    // A new document: its runs compare with nothing of the field before (its map refits itself).
    connect(doc_, &MissionDocument::replaced, this, &SimulationView::dropRuns);
    // The document's tuning is the truth: the panel's edits become undoable commands, and the
    // panel shows whatever the document has (an undo, a mission opened with its own tuning).
    tuning_->setTuning(doc_->tuning());
    simulatedTuning_ = doc_->tuning();
    connect(tuning_, &TuningPanel::edited, this, [this](const Tuning& tuning, const QString& what) {
        if (auto ok = commands::setTuning(*doc_, tuning, what); !ok) {
            tuning_->setTuning(doc_->tuning());
            emit message(ok.error().toString());
        }
    });
    connect(doc_, &MissionDocument::tuningChanged, this, [this] {
        const Tuning& now = doc_->tuning();
        if (tuning_->tuning() != now)
            tuning_->setTuning(now);
        // The baseline runs with its own default gains: only the model and disturbances touch it.
        if (now.simulation != simulatedTuning_.simulation)
            baselineStale_ = true;
        currentStale_ = true;
        simulatedTuning_ = now;
        refresh();
    });
    metrics_->setBaselineName(baselineCombo_->currentText());  // in the column header's tooltip
    connect(baselineCombo_, &QComboBox::currentIndexChanged, this, [this] {
        metrics_->setBaselineName(baselineCombo_->currentText());
        baselineStale_ = true;
        refresh();
    });

    connect(&currentRunner_, &SimRunner::finished, this, &SimulationView::showCurrent);
    connect(&currentRunner_, &SimRunner::metricsReady, this, [this](int generation, const SimMetrics& m) {
        if (!current_ || current_->generation != generation)
            return;
        current_->metrics = m;
        metricsPending_ = false;
        metrics_->setColumn(MetricsTable::Current, m);
        updateBusy();
        emit metricsUpdated();
    });
    connect(&currentRunner_, &SimRunner::failed, this, [this](int, const QString& why) {
        metricsPending_ = false;
        showBanner(tr("The simulation failed: %1").arg(why));
        emit message(tr("The simulation failed."));
        updateBusy();
    });
    connect(&baselineRunner_, &SimRunner::finished, this, [this](const std::shared_ptr<SimRun>& run) {
        baseline_ = run;
        metrics_->setColumn(MetricsTable::Baseline, std::nullopt, true);
        updateBusy();
    });
    connect(&baselineRunner_, &SimRunner::metricsReady, this, [this](int generation, const SimMetrics& m) {
        if (!baseline_ || baseline_->generation != generation)
            return;
        baseline_->metrics = m;
        metrics_->setColumn(MetricsTable::Baseline, m);
        updateBusy();
        emit metricsUpdated();
    });
    connect(&baselineRunner_, &SimRunner::failed, this, [this](int, const QString& why) {
        metrics_->setColumn(MetricsTable::Baseline, std::nullopt);
        emit message(tr("The baseline run failed: %1").arg(why));
        updateBusy();
    });

    planChanged();
    updateTimeLabel();
}

SimulationView::~SimulationView()
{
    currentRunner_.cancel();
    baselineRunner_.cancel();
    currentRunner_.waitForDone();
    baselineRunner_.waitForDone();
}

bool SimulationView::isBusy() const
{
    return currentRunner_.isBusy() || baselineRunner_.isBusy() || metricsPending_
           || (baseline_ && !baseline_->metrics && baseline_->generation == baselineRunner_.generation());
}

QString SimulationView::bannerText() const
{
    return banner_->isHidden() ? QString() : banner_->text();
}

void SimulationView::showBanner(const QString& text)
{
    banner_->setText(text);
    banner_->setVisible(!text.isEmpty());
}

void SimulationView::planChanged()
{
    mission_ = doc_->sharedMission();  // shared, not copied: a farm's plan is megabytes
    if (mission_)
        showBanner(QString());  // what it said (no plan yet, a failed run) was of the plan before
    currentStale_ = baselineStale_ = true;
    if (isVisible())
        refresh();
}

void SimulationView::dropRuns()
{
    currentRunner_.cancel();
    baselineRunner_.cancel();
    current_.reset();
    previous_.reset();
    baseline_.reset();
    metricsPending_ = false;
    pause();
    map_->setSimulatedRun(nullptr, nullptr);
    for (SimPlotWidget* p : plots_)
        p->setRuns(nullptr, nullptr);
    for (auto c : {MetricsTable::Current, MetricsTable::Previous, MetricsTable::Baseline})
        metrics_->setColumn(c, std::nullopt);
    currentStale_ = baselineStale_ = true;
}

void SimulationView::showEvent(QShowEvent* event)
{
    QWidget::showEvent(event);
    refresh();
}

void SimulationView::refresh()
{
    if (!mission_) {
        dropRuns();
        const auto& err = doc_->planError();
        if (!doc_->planIsCurrent())
            showBanner(tr("The path is being planned; the simulation follows when it is in."));
        else
            showBanner(err ? tr("Nothing to simulate: the path could not be planned. %1 Fix it in the Plan view.").arg(doc_->planErrorText())
                           : tr("Nothing to simulate: there is no planned path yet. Import or add anchors in the Plan view."));
        currentStale_ = baselineStale_ = false;
        updateBusy();
        updateTimeLabel();
        return;
    }
    if (currentStale_)
        startCurrent();
    if (baselineStale_)
        startBaseline();
}

void SimulationView::startCurrent()
{
    currentStale_ = false;
    const Tuning& tuning = doc_->tuning();
    auto config = toSimConfig(tuning.simulation, mission_->settings.vehicle);
    if (!config) {
        showBanner(tr("The disturbances are not valid: %1").arg(config.error().toString()));
        return;
    }
    const ControllerParams params = tuning.gains;
    if (auto ok = validate(params); !ok) {
        showBanner(tr("The controller gains are not valid: %1").arg(ok.error().toString()));
        return;
    }
    // The worker makes what the map and the plots draw, the plots thinned to their widths now,
    // so that showing the run on the GUI thread only swaps it in; the map's share runs beside the
    // plots' on the other core.
    std::array<int, 5> columns{};
    for (SimPlotKind k : kAllSimPlotKinds)
        columns[static_cast<std::size_t>(k)] = plot(k)->thinningColumns();
    auto prepare = [columns](SimRun& run) {
        auto mapPaths = std::async(std::launch::async, [&run] { return MapView::prepareSimulatedPaths(*run.result); });
        run.plots = SimPlotWidget::prepareAll(*run.result, columns);
        run.mapPaths = mapPaths.get();
    };
    currentRunner_.start({mission_, *config, tuning.controller, params, prepare});
    metricsPending_ = true;
    metrics_->setColumn(MetricsTable::Current, current_ && current_->metrics ? current_->metrics : std::nullopt, true);
    if (!busyTimer_->isActive())
        busyTimer_->start();
}

void SimulationView::startBaseline()
{
    baselineStale_ = false;
    auto config = toSimConfig(doc_->tuning().simulation, mission_->settings.vehicle);
    if (!config)
        return;  // the current run says why
    baseline_.reset();
    metrics_->setColumn(MetricsTable::Baseline, std::nullopt, true);
    baselineRunner_.start({mission_, *config, static_cast<ControllerKind>(baselineCombo_->currentData().toInt()), ControllerParams{}, {}});
    if (!busyTimer_->isActive())
        busyTimer_->start();
}

void SimulationView::showCurrent(const std::shared_ptr<SimRun>& run)
{
    if (current_)
        previous_ = current_;
    current_ = run;
    showBanner(QString());
    map_->setSimulatedRun(current_->result, previous_ ? previous_->result : nullptr, current_->mapPaths,
                          previous_ ? previous_->mapPaths : nullptr);
    const std::shared_ptr<const SimRun> ghost = previous_;
    for (SimPlotWidget* p : plots_)
        p->setRuns(current_, ghost);
    metrics_->setColumn(MetricsTable::Previous, previous_ ? previous_->metrics : std::nullopt, previous_ && !previous_->metrics);
    {
        const QSignalBlocker block(slider_);
        slider_->setRange(0, static_cast<int>(std::lround(endTime() / kSliderResolutionS)));
    }
    setTime(std::min(t_, endTime()));
    updateBusy();
    emit plotsUpdated(run->generation);
}

void SimulationView::updateBusy()
{
    const bool busy = isBusy();
    // Shown only once a run has taken half a second (busyTimer_), hidden as soon as all is done.
    const bool show = busy && !busyTimer_->isActive();
    progress_->setVisible(show);
    progressLabel_->setVisible(show);
    if (!busy)
        busyTimer_->stop();
}

double SimulationView::endTime() const
{
    if (!current_ || !current_->result || current_->result->samples.empty())
        return 0.0;
    return current_->result->samples.back().t;
}

void SimulationView::setTime(double tS)
{
    t_ = std::clamp(tS, 0.0, std::max(0.0, endTime()));
    map_->setRobotTime(t_);
    for (SimPlotWidget* p : plots_)
        p->setCursorTime(t_);
    {
        const QSignalBlocker block(slider_);
        slider_->setValue(static_cast<int>(std::lround(t_ / kSliderResolutionS)));
    }
    updateTimeLabel();
    emit timeChanged(t_);
}

void SimulationView::updateTimeLabel()
{
    timeLabel_->setText(tr("t = %1 s / %2 s").arg(t_, 0, 'f', 1).arg(endTime(), 0, 'f', 1));
}

bool SimulationView::isPlaying() const
{
    return playTimer_->isActive();
}

void SimulationView::setPlaybackSpeed(double speed)
{
    speed_ = std::clamp(speed, 1.0, 1000.0);
    const int i = speedCombo_->findData(static_cast<int>(std::lround(speed_)));
    if (i >= 0) {
        const QSignalBlocker block(speedCombo_);
        speedCombo_->setCurrentIndex(i);
    }
}

void SimulationView::play()
{
    refresh();
    if (isPlaying())
        return;
    if (t_ >= endTime() - 1e-9)
        setTime(0.0);
    wall_.start();
    playTimer_->start();
    emit playingChanged(true);
}

void SimulationView::pause()
{
    if (!isPlaying())
        return;
    playTimer_->stop();
    emit playingChanged(false);
}

void SimulationView::togglePlay()
{
    if (isPlaying())
        pause();
    else
        play();
}

void SimulationView::step()
{
    pause();
    setTime(t_ + kStepS);
}

void SimulationView::restart()
{
    pause();
    setTime(0.0);
    play();
}

void SimulationView::setFollowRobot(bool on)
{
    follow_->setChecked(on);
}

void SimulationView::tick()
{
    const double dt = wall_.restart() / 1000.0;
    const double end = endTime();
    if (end <= 0.0)
        return;
    const double t = t_ + dt * speed_;
    setTime(t);
    if (t >= end)
        pause();
}

}  // namespace sp
