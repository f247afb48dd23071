#pragma once

#include "sim_plot_widget.h"
#include "sim_runner.h"
#include "sim/tuning.h"

#include <QElapsedTimer>
#include <QWidget>

#include <array>
#include <memory>

class QCheckBox;
class QComboBox;
class QLabel;
class QProgressBar;
class QSlider;
class QSplitter;
class QTimer;
class QToolButton;

namespace sp {

class MapView;
class MetricsTable;
class MissionDocument;
class TuningPanel;

/// The simulation view: the controlled robot driving the planned path, with the tuning panel and
/// the metrics on the left, the map with the robot in the middle, the plots on the right and the
/// playback bar below, all on one time cursor.
///
/// Any change (the plan, a gain, the controller, a disturbance) re-simulates off the GUI thread
/// while the view is shown (a hidden view catches up when shown); the newest change wins and
/// stale results are dropped. The run before the last one stays as a faded ghost. The baseline
/// controller runs, with its default gains, once per plan or disturbance change.
class SimulationView : public QWidget {
    Q_OBJECT

public:
    explicit SimulationView(MissionDocument* doc, QWidget* parent = nullptr);
    ~SimulationView() override;

    [[nodiscard]] MapView* map() const { return map_; }
    [[nodiscard]] TuningPanel* tuning() const { return tuning_; }
    [[nodiscard]] MetricsTable* metricsTable() const { return metrics_; }
    [[nodiscard]] SimPlotWidget* plot(SimPlotKind kind) const { return plots_[static_cast<std::size_t>(kind)]; }
    [[nodiscard]] QSlider* timeSlider() const { return slider_; }
    [[nodiscard]] QComboBox* baselineCombo() const { return baselineCombo_; }

    [[nodiscard]] std::shared_ptr<const SimRun> currentRun() const { return current_; }
    [[nodiscard]] std::shared_ptr<const SimRun> previousRun() const { return previous_; }
    [[nodiscard]] std::shared_ptr<const SimRun> baselineRun() const { return baseline_; }
    /// A current or baseline run (or its metrics) is still being computed.
    [[nodiscard]] bool isBusy() const;
    /// The message shown over the view (no plan, a failed run), empty if none.
    [[nodiscard]] QString bannerText() const;

    /// The playback time, s.
    [[nodiscard]] double time() const { return t_; }
    [[nodiscard]] bool isPlaying() const;
    /// Playback speed: simulated seconds per wall-clock second (1 to 1000).
    [[nodiscard]] double playbackSpeed() const { return speed_; }
    void setPlaybackSpeed(double speed);

public slots:
    /// Moves the robot and every plot's cursor to tS (s, clamped to the run).
    void setTime(double tS);
    void play();
    void pause();
    void togglePlay();
    /// One second of run time forward, paused.
    void step();
    /// Back to t = 0 and play.
    void restart();
    /// The map keeps the robot centred.
    void setFollowRobot(bool on);
    /// Simulates now if anything changed since the last run (also done when the view is shown).
    void refresh();

signals:
    void timeChanged(double tS);
    /// The plots show run `generation` (after a change: the end of change -> new plots).
    void plotsUpdated(int generation);
    /// Metrics of the current run are in the table.
    void metricsUpdated();
    void playingChanged(bool playing);
    void followRobotChanged(bool on);
    /// Something for the status bar.
    void message(const QString& text);

protected:
    void showEvent(QShowEvent* event) override;

private:
    void planChanged();
    /// Forgets every run (current, ghost, baseline) and empties the plots, the map's run and the
    /// metrics; the next refresh simulates anew.
    void dropRuns();
    void startCurrent();
    void startBaseline();
    void showCurrent(const std::shared_ptr<SimRun>& run);
    void showBanner(const QString& text);
    void updateBusy();
    void tick();
    void updateTimeLabel();
    [[nodiscard]] double endTime() const;

    MissionDocument* doc_;
    TuningPanel* tuning_;
    MetricsTable* metrics_;
    QComboBox* baselineCombo_;
    MapView* map_;
    std::array<SimPlotWidget*, 5> plots_{};
    QSplitter* splitter_;
    QLabel* banner_;
    QToolButton* playButton_;
    QComboBox* speedCombo_;
    QCheckBox* follow_;
    QSlider* slider_;
    QLabel* timeLabel_;
    QProgressBar* progress_;
    QLabel* progressLabel_;
    QTimer* playTimer_;
    QTimer* busyTimer_;
    QElapsedTimer wall_;

    SimRunner currentRunner_;
    SimRunner baselineRunner_;
    std::shared_ptr<const Mission> mission_;  // snapshot of the plan the runs use
    Tuning simulatedTuning_;                  // the document's tuning the runs were last marked stale for
    std::shared_ptr<SimRun> current_, previous_, baseline_;
    bool currentStale_ = true;
    bool baselineStale_ = true;
    bool metricsPending_ = false;
    double t_ = 0.0;
    double speed_ = 10.0;
};

}  // namespace sp
