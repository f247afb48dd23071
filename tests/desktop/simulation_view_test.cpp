#include "map_view.h"
#include "metrics_table.h"
#include "mission_document.h"
#include "sim_plot_widget.h"
#include "simulation_view.h"
#include "tuning_panel.h"

#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QImage>
#include <QSignalSpy>
#include <QSlider>
#include <QTemporaryDir>
#include <QTest>
#include <QWheelEvent>

#include <gtest/gtest.h>

#include "vehicle/vehicle_params.h"

#include <cmath>
#include <memory>

namespace sp {
namespace {

constexpr int kWaitMs = 120000;  // a generous bound for a loaded machine, not a performance figure

struct SimFixture {
    MissionDocument doc;
    std::unique_ptr<SimulationView> view;

    explicit SimFixture(bool demo = true)
    {
        if (demo) {
            EXPECT_TRUE(doc.loadDemo().has_value());
        }
        view = std::make_unique<SimulationView>(&doc);
        view->resize(1400, 900);
        view->show();
    }

    /// The current run and every metric (current, baseline) are in.
    bool settle() const
    {
        return QTest::qWaitFor([this] { return view->currentRun() && !view->isBusy(); }, kWaitMs);
    }
    /// A current run newer than `generation` is shown.
    bool newRunAfter(int generation) const
    {
        return QTest::qWaitFor([this, generation] { return view->currentRun() && view->currentRun()->generation > generation; }, kWaitMs);
    }
};

TEST(SimulationView, changingC1ResimulatesAndThePlotsDataChange)
{
    SimFixture f;
    ASSERT_TRUE(f.settle());
    SimPlotWidget* plot = f.view->plot(SimPlotKind::CrossTrack);
    const QVector<QPointF> before = plot->plottedSeries(QStringLiteral("cross_track_cm"));
    ASSERT_GT(before.size(), 100);
    const int generation = f.view->currentRun()->generation;
    QSignalSpy updated(f.view.get(), &SimulationView::plotsUpdated);

    f.view->tuning()->gainSpinBox(QStringLiteral("C1"))->setValue(8.0);
    ASSERT_TRUE(f.newRunAfter(generation));
    EXPECT_EQ(f.view->currentRun()->result->controllerParams.C1, 8.0);
    EXPECT_GE(updated.count(), 1);
    const QVector<QPointF> after = plot->plottedSeries(QStringLiteral("cross_track_cm"));
    ASSERT_GT(after.size(), 100);
    EXPECT_NE(before, after);

    // The slider drives the same gain.
    const int g2 = f.view->currentRun()->generation;
    QSlider* slider = f.view->tuning()->gainSlider(QStringLiteral("C1"));
    slider->setValue(slider->value() / 2);
    ASSERT_TRUE(f.newRunAfter(g2));
    EXPECT_LT(f.view->currentRun()->result->controllerParams.C1, 8.0);
}

// The vehicle model (Table I) is the controller's nominal model: a change re-simulates with it, and
// the plant keeps the mismatch on top (20 % heavier by default).
TEST(SimulationView, changingTheVehicleMassResimulatesWithTheNewModel)
{
    SimFixture f;
    ASSERT_TRUE(f.settle());
    EXPECT_DOUBLE_EQ(f.view->currentRun()->result->config.vehicle.massKg, VehicleParams{}.massKg);
    const int generation = f.view->currentRun()->generation;
    QDoubleSpinBox* mass = f.view->tuning()->vehicleSpinBox(QStringLiteral("mass"));
    ASSERT_NE(mass, nullptr);
    mass->setValue(600.0);
    ASSERT_TRUE(f.newRunAfter(generation));
    EXPECT_DOUBLE_EQ(f.view->currentRun()->result->config.vehicle.massKg, 600.0);
    EXPECT_NEAR(f.view->currentRun()->result->plant.massKg, 720.0, 1e-9);
    ASSERT_NE(f.view->tuning()->vehicleSpinBox(QStringLiteral("mu")), nullptr);
    EXPECT_EQ(f.view->tuning()->vehicleSpinBox(QStringLiteral("nonsense")), nullptr);
}

TEST(SimulationView, aNewerChangeSupersedesARunningOne)
{
    SimFixture f;
    ASSERT_TRUE(f.settle());
    const int generation = f.view->currentRun()->generation;
    QSignalSpy updated(f.view.get(), &SimulationView::plotsUpdated);
    for (double c1 : {3.0, 4.0, 5.0, 6.0})
        f.view->tuning()->gainSpinBox(QStringLiteral("C1"))->setValue(c1);
    ASSERT_TRUE(f.settle());
    // Only the last change is shown; the three before it were dropped as stale.
    EXPECT_EQ(f.view->currentRun()->result->controllerParams.C1, 6.0);
    EXPECT_EQ(updated.count(), 1);
    EXPECT_EQ(f.view->currentRun()->generation, generation + 4);
}

TEST(SimulationView, scrubbingMovesTheRobotAndThePlotCursors)
{
    SimFixture f;
    ASSERT_TRUE(f.settle());
    const auto& samples = f.view->currentRun()->result->samples;
    ASSERT_GT(samples.back().t, 150.0);
    QSlider* slider = f.view->timeSlider();
    slider->setValue(slider->maximum() * 120 / static_cast<int>(std::lround(samples.back().t)));
    const double t = f.view->time();
    EXPECT_NEAR(t, 120.0, 0.05);
    const auto pose = f.view->map()->robotPose();
    ASSERT_TRUE(pose.has_value());
    const auto& s = samples[static_cast<std::size_t>(std::lround(t / f.view->currentRun()->result->controlPeriodS))];
    EXPECT_NEAR((*pose)[0], s.pose.x(), 0.01);
    EXPECT_NEAR((*pose)[1], s.pose.y(), 0.01);
    EXPECT_NEAR(f.view->map()->robotTime(), t, 1e-9);
    for (SimPlotKind k : kAllSimPlotKinds)
        EXPECT_NEAR(f.view->plot(k)->cursorTime(), t, 1e-9) << f.view->plot(k)->title().toStdString();

    slider->setValue(slider->maximum() / 10);
    const auto moved = f.view->map()->robotPose();
    ASSERT_TRUE(moved.has_value());
    EXPECT_GT(std::hypot((*moved)[0] - (*pose)[0], (*moved)[1] - (*pose)[1]), 1.0);
    EXPECT_NEAR(f.view->plot(SimPlotKind::Heading)->cursorTime(), f.view->time(), 1e-9);

    // A click on a plot seeks there.
    SimPlotWidget* heading = f.view->plot(SimPlotKind::Heading);
    emit heading->seekRequested(42.0);
    EXPECT_NEAR(f.view->time(), 42.0, 1e-9);
    EXPECT_NEAR(f.view->plot(SimPlotKind::Steering)->cursorTime(), 42.0, 1e-9);

    // Step is one second forward; playback moves time on and pauses at the end.
    f.view->step();
    EXPECT_NEAR(f.view->time(), 43.0, 1e-9);
    f.view->setPlaybackSpeed(1000.0);
    f.view->play();
    EXPECT_TRUE(f.view->isPlaying());
    EXPECT_TRUE(QTest::qWaitFor([&] { return !f.view->isPlaying(); }, kWaitMs));
    EXPECT_NEAR(f.view->time(), samples.back().t, 1e-9);
}

// Issue 11, item 5: a new document (File > Open Demo Field while the simulation is not shown, as
// from the Plan view) must not compare its first run with the field before: no ghost, no
// "Previous" column, and the map fitted to the new field.
TEST(SimulationView, aNewDocumentDropsTheGhostAndTheComparison)
{
    SimFixture f;
    ASSERT_TRUE(f.settle());
    const auto first = f.view->currentRun();
    f.view->tuning()->gainSpinBox(QStringLiteral("k"))->setValue(2.5);
    ASSERT_TRUE(f.newRunAfter(first->generation));
    ASSERT_TRUE(f.settle());
    ASSERT_NE(f.view->previousRun(), nullptr);
    // The user zooms far into the old field, then leaves for the Plan view.
    MapView* map = f.view->map();
    const double fittedScale = map->pixelsPerMetre();
    for (int notch = 0; notch < 6; ++notch) {
        const QPointF at(map->viewport()->width() / 2.0, map->viewport()->height() / 2.0);
        QWheelEvent wheel(at, map->viewport()->mapToGlobal(at), QPoint(), QPoint(0, 120), Qt::NoButton, Qt::NoModifier,
                          Qt::NoScrollPhase, false);
        QApplication::sendEvent(map->viewport(), &wheel);
    }
    const double zoomedScale = map->pixelsPerMetre();
    ASSERT_GT(zoomedScale, 2.0 * fittedScale);
    f.view->hide();

    ASSERT_TRUE(f.doc.loadDemo().has_value());
    f.doc.waitForPlan();
    f.view->show();
    ASSERT_TRUE(QTest::qWaitFor([&] { return f.view->currentRun() && f.view->currentRun() != first && !f.view->isBusy(); }, kWaitMs));
    EXPECT_EQ(f.view->previousRun(), nullptr);
    EXPECT_TRUE(f.view->plot(SimPlotKind::Heading)->plottedSeries(QStringLiteral("psi_deg"), true).isEmpty());
    EXPECT_EQ(f.view->map()->featureCount(MapView::Layer::SimPath), 1);  // the run, no ghost
    for (int r = 0; r < MetricsTable::kRows; ++r)
        EXPECT_TRUE(f.view->metricsTable()->cellText(r, MetricsTable::Previous).trimmed().isEmpty() ||
                    f.view->metricsTable()->cellText(r, MetricsTable::Previous) == QStringLiteral("–"))
            << r << ": " << f.view->metricsTable()->cellText(r, MetricsTable::Previous).toStdString();
    // Fitted to the new field again, not left zoomed in.
    EXPECT_NEAR(map->pixelsPerMetre(), fittedScale, 0.05 * fittedScale);
}

TEST(SimulationView, theRunBeforeStaysAsAGhostAndTheMetricsTableFills)
{
    SimFixture f;
    ASSERT_TRUE(f.settle());
    EXPECT_EQ(f.view->previousRun(), nullptr);
    EXPECT_TRUE(f.view->plot(SimPlotKind::Heading)->plottedSeries(QStringLiteral("psi_deg"), true).isEmpty());
    const auto first = f.view->currentRun();

    f.view->tuning()->gainSpinBox(QStringLiteral("k"))->setValue(2.5);
    ASSERT_TRUE(f.newRunAfter(first->generation));
    ASSERT_TRUE(f.settle());
    EXPECT_EQ(f.view->previousRun(), first);
    EXPECT_GT(f.view->plot(SimPlotKind::Heading)->plottedSeries(QStringLiteral("psi_deg"), true).size(), 100);
    EXPECT_EQ(f.view->map()->featureCount(MapView::Layer::SimPath), 2);  // the run and its ghost
    EXPECT_EQ(f.view->map()->featureCount(MapView::Layer::SimWheelTracks), 4);
    EXPECT_EQ(f.view->map()->featureCount(MapView::Layer::Robot), 1);

    ASSERT_NE(f.view->baselineRun(), nullptr);
    EXPECT_EQ(f.view->baselineRun()->result->controller, ControllerKind::FeedForward);
    MetricsTable* table = f.view->metricsTable();
    for (int r = 0; r < MetricsTable::kRows; ++r) {
        for (auto c : {MetricsTable::Current, MetricsTable::Previous, MetricsTable::Baseline}) {
            bool ok = false;
            QLocale().toDouble(table->cellText(r, c), &ok);
            EXPECT_TRUE(ok) << "row " << r << " column " << c << ": " << table->cellText(r, c).toStdString();
        }
    }
    // The table shows the runs' own metrics: cross-track RMS in cm.
    EXPECT_NEAR(QLocale().toDouble(table->cellText(0, MetricsTable::Current)),
                f.view->currentRun()->metrics->crossTrackRmsM * 100.0, 0.006);
    EXPECT_NEAR(QLocale().toDouble(table->cellText(0, MetricsTable::Baseline)),
                f.view->baselineRun()->metrics->crossTrackRmsM * 100.0, 0.006);
    // Feed-forward alone tracks far worse than BSMC on the demo (docs/simulator.md).
    EXPECT_GT(f.view->baselineRun()->metrics->crossTrackRmsM, f.view->currentRun()->metrics->crossTrackRmsM);

    // Another baseline runs in the background; the current run stays.
    const auto current = f.view->currentRun();
    f.view->baselineCombo()->setCurrentIndex(f.view->baselineCombo()->findData(static_cast<int>(ControllerKind::Stanley)));
    ASSERT_TRUE(QTest::qWaitFor([&] { return f.view->baselineRun() && f.view->baselineRun()->result->controller == ControllerKind::Stanley
                                             && !f.view->isBusy(); }, kWaitMs));
    EXPECT_EQ(f.view->currentRun(), current);
    EXPECT_TRUE(table->horizontalHeaderItem(MetricsTable::Baseline)->toolTip().contains(QStringLiteral("Stanley")));
}

TEST(SimulationView, exportsCsvWithUnitsAndNonEmptyImages)
{
    SimFixture f;
    ASSERT_TRUE(f.settle());
    QTemporaryDir dir;
    SimPlotWidget* lanes = f.view->plot(SimPlotKind::LaneMargins);
    const QString csv = dir.filePath(QStringLiteral("lanes.csv"));
    ASSERT_TRUE(lanes->exportCsv(csv).has_value());
    QFile file(csv);
    ASSERT_TRUE(file.open(QIODevice::ReadOnly));
    const QList<QByteArray> lines = file.readAll().split('\n');
    EXPECT_EQ(lines.first(), QByteArray("t_s,w_dl_m,w_dr_m"));
    EXPECT_EQ(static_cast<std::size_t>(lines.size()), f.view->currentRun()->result->samples.size() + 2);  // header, trailing newline
    const QList<QByteArray> row = lines[1000].split(',');
    ASSERT_EQ(row.size(), 3);
    EXPECT_NEAR(row[0].toDouble(), f.view->currentRun()->result->samples[999].t, 1e-9);

    const QString png = dir.filePath(QStringLiteral("heading.png"));
    ASSERT_TRUE(f.view->plot(SimPlotKind::Heading)->exportPng(png, QSize(900, 400)).has_value());
    const QImage image(png);
    ASSERT_FALSE(image.isNull());
    EXPECT_EQ(image.size(), QSize(900, 400));
    int coloured = 0;
    for (int y = 0; y < image.height(); y += 4)
        for (int x = 0; x < image.width(); x += 4)
            coloured += image.pixelColor(x, y) != QColor(Qt::white);
    EXPECT_GT(coloured, 200);  // axes, curves and text, not a blank page

    const QString pdf = dir.filePath(QStringLiteral("steering.pdf"));
    ASSERT_TRUE(f.view->plot(SimPlotKind::Steering)->exportPdf(pdf).has_value());
    QFile pdfFile(pdf);
    ASSERT_TRUE(pdfFile.open(QIODevice::ReadOnly));
    EXPECT_TRUE(pdfFile.read(5).startsWith("%PDF"));

    const QString bad = dir.filePath(QStringLiteral("missing-folder/x.csv"));
    const auto failed = lanes->exportCsv(bad);
    ASSERT_FALSE(failed.has_value());
    EXPECT_TRUE(failed.error().toString().contains(QStringLiteral("x.csv")));
}

TEST(SimulationView, saysSoWhenThereIsNoPlanToSimulate)
{
    SimFixture f(false);
    EXPECT_TRUE(f.view->bannerText().contains(QStringLiteral("Nothing to simulate")));
    EXPECT_EQ(f.view->currentRun(), nullptr);
    EXPECT_EQ(f.view->map()->featureCount(MapView::Layer::Robot), 0);

    ASSERT_TRUE(f.doc.loadDemo().has_value());
    ASSERT_TRUE(f.settle());
    EXPECT_TRUE(f.view->bannerText().isEmpty());
    EXPECT_EQ(f.view->map()->featureCount(MapView::Layer::Robot), 1);
}

TEST(SimulationView, aDisturbanceChangeRerunsTheCurrentAndTheBaselineRun)
{
    SimFixture f;
    ASSERT_TRUE(f.settle());
    const auto baseline = f.view->baselineRun();
    ASSERT_NE(baseline, nullptr);
    EXPECT_EQ(baseline->result->config.estimator.kind, EstimatorKind::Kalman);
    auto* ideal = f.view->tuning()->findChild<QCheckBox*>();
    ASSERT_NE(ideal, nullptr);
    ideal->setChecked(true);
    ASSERT_TRUE(QTest::qWaitFor([&] { return f.view->baselineRun() && f.view->baselineRun() != baseline && !f.view->isBusy(); }, kWaitMs));
    EXPECT_EQ(f.view->currentRun()->result->config.estimator.kind, EstimatorKind::Exact);
    EXPECT_EQ(f.view->baselineRun()->result->config.estimator.kind, EstimatorKind::Exact);
    EXPECT_EQ(f.view->currentRun()->result->config.slope.grade, 0.0);
}

// Issue 11, item 2: a gain change is an undoable edit that marks the mission modified, and the
// mission file keeps the controller, its gains, the model and the disturbances.
TEST(SimulationView, aGainChangeIsAnUndoableEditThatIsSavedWithTheMission)
{
    SimFixture f;
    ASSERT_TRUE(f.settle());
    ASSERT_FALSE(f.doc.isDirty());
    QDoubleSpinBox* c1 = f.view->tuning()->gainSpinBox(QStringLiteral("C1"));
    const int generation = f.view->currentRun()->generation;
    c1->setValue(4.0);
    c1->setValue(5.0);  // two changes of one gain in a row (a slider's drag): one undo step
    EXPECT_TRUE(f.doc.isDirty());
    EXPECT_DOUBLE_EQ(f.doc.tuning().gains.C1, 5.0);
    ASSERT_EQ(f.doc.undoStack()->count(), 1);
    EXPECT_EQ(f.doc.undoStack()->undoText(), QStringLiteral("Change C1"));
    ASSERT_TRUE(f.newRunAfter(generation));
    ASSERT_TRUE(f.settle());
    EXPECT_DOUBLE_EQ(f.view->currentRun()->result->controllerParams.C1, 5.0);

    f.view->tuning()->vehicleSpinBox(QStringLiteral("mass"))->setValue(500.0);
    ASSERT_EQ(f.doc.undoStack()->count(), 2);
    f.doc.undoStack()->undo();
    EXPECT_DOUBLE_EQ(f.doc.tuning().simulation.vehicle.massKg, VehicleParams{}.massKg);
    EXPECT_DOUBLE_EQ(f.view->tuning()->vehicleSpinBox(QStringLiteral("mass"))->value(), VehicleParams{}.massKg);
    f.doc.undoStack()->undo();
    EXPECT_DOUBLE_EQ(f.doc.tuning().gains.C1, ControllerParams{}.C1);
    EXPECT_DOUBLE_EQ(c1->value(), ControllerParams{}.C1);  // the panel shows the document's tuning
    EXPECT_FALSE(f.doc.isDirty());
    f.doc.undoStack()->redo();
    EXPECT_DOUBLE_EQ(c1->value(), 5.0);

    // Saved and reopened, the gain and a disturbance are still there (they were reset to 2.00 before).
    qobject_cast<QComboBox*>(f.view->tuning()->findChildren<QComboBox*>().front())->setCurrentIndex(2);  // pure pursuit
    EXPECT_EQ(f.doc.tuning().controller, ControllerKind::PurePursuit);
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("tuned.json"));
    ASSERT_TRUE(f.doc.saveAs(path));
    EXPECT_FALSE(f.doc.isDirty());
    MissionDocument reopened;
    ASSERT_TRUE(reopened.open(path));
    EXPECT_DOUBLE_EQ(reopened.tuning().gains.C1, 5.0);
    EXPECT_EQ(reopened.tuning().controller, ControllerKind::PurePursuit);
    SimulationView view(&reopened);
    EXPECT_DOUBLE_EQ(view.tuning()->gainSpinBox(QStringLiteral("C1"))->value(), 5.0);
    EXPECT_EQ(view.tuning()->tuning(), reopened.tuning());
}

}  // namespace
}  // namespace sp
