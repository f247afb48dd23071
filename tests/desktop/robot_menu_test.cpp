// The Robot menu against the emulator over real serial ports: a socat pty pair, strippilot-cli
// robot-sim on one end, the app's RobotConnection on the other (docs/robot-link.md, "Connecting
// from the desktop app").

#include "../serial/serial_harness.h"

#include "live_pose.h"
#include "main_window.h"
#include "map_view.h"
#include "mission/demo.h"
#include "mission_document.h"
#include "plan_wait.h"
#include "robot_connection.h"
#include "robot_menu.h"
#include "upload_dialog.h"

#include <QAction>
#include <QLabel>
#include <QMenuBar>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QStatusBar>

#include <gtest/gtest.h>

#include <cmath>

namespace sp {
namespace {

using serialtest::PtyPair;
using serialtest::RobotSim;
using serialtest::spinUntil;

bool haveSocat()
{
    return !QStandardPaths::findExecutable(QStringLiteral("socat")).isEmpty();
}

/// The demo field in the straight-rows style, whose path checks pass.
Expected<void> loadStraightRowsDemo(MissionDocument& doc)
{
    auto anchors = demoAnchors();
    auto settings = demoSettings();
    if (!anchors || !settings)
        return std::unexpected(anchors ? settings.error() : anchors.error());
    settings->pathStyle = PathStyle::StraightRows;
    return doc.reset(*anchors, *settings);
}

/// A main window on the straight-rows demo, a pty pair and the emulator on its end A.
class RobotMenuTest : public ::testing::Test {
protected:
    void SetUp() override
    {
        if (!haveSocat())
            GTEST_SKIP() << "socat is not installed (packaging/deps.sh installs it)";
        QStandardPaths::setTestModeEnabled(true);
        QSettings().remove(QStringLiteral("robot"));
        ASSERT_TRUE(loadStraightRowsDemo(doc_).has_value());
        ASSERT_TRUE(testing::waitForPlan(doc_));
        ASSERT_NE(doc_.mission(), nullptr);
        ASSERT_FALSE(doc_.mission()->report.hasErrors());
        window_ = std::make_unique<MainWindow>(&doc_);
        window_->resize(1200, 800);
        menu_ = window_->robotMenu();
        ASSERT_NE(menu_, nullptr);
        robot_ = menu_->connection();
        pty_ = std::make_unique<PtyPair>();
        ASSERT_TRUE(pty_->waitReady());
    }

    void TearDown() override
    {
        window_.reset();
        sim_.reset();
        pty_.reset();
    }

    void startSim(const QStringList& extra = {})
    {
        sim_ = std::make_unique<RobotSim>(pty_->a(), pty_->path(QStringLiteral("dump.json")), extra);
        ASSERT_TRUE(sim_->waitReady()) << sim_->stderrText().toStdString();
    }

    /// Connects to end B and waits for the robot's heartbeat.
    void connectRobot()
    {
        ASSERT_TRUE(menu_->connectTo(pty_->b(), 115200, 255).has_value());
        ASSERT_TRUE(spinUntil([&] { return robot_->state() == RobotConnection::State::Connected; }, 5000))
            << menu_->statusLabel()->text().toStdString();
    }

    /// Uploads the current plan and waits for the result; returns the dialog.
    UploadDialog* uploadAndWait()
    {
        UploadDialog* d = menu_->openUploadDialog();
        EXPECT_TRUE(d->uploadEnabled()) << d->refusal().toStdString();
        EXPECT_TRUE(d->upload().has_value());
        EXPECT_TRUE(spinUntil([&] { return !d->isUploading(); }, 30000));
        return d;
    }

    MissionDocument doc_;
    std::unique_ptr<MainWindow> window_;
    RobotMenu* menu_ = nullptr;
    RobotConnection* robot_ = nullptr;
    std::unique_ptr<PtyPair> pty_;
    std::unique_ptr<RobotSim> sim_;
};

QAction* findMenuAction(QMenu* menu, const QString& text)
{
    for (QAction* a : menu->actions()) {
        QString t = a->text();
        t.remove(QLatin1Char('&'));
        if (t == text)
            return a;
    }
    return nullptr;
}

TEST_F(RobotMenuTest, theMenuIsInTheMenuBarAndItsActionsWaitForARobot)
{
    bool found = false;
    for (QAction* a : window_->menuBar()->actions())
        found = found || a->menu() == menu_->menu();
    EXPECT_TRUE(found);
    ASSERT_NE(findMenuAction(menu_->menu(), QStringLiteral("Connect...")), nullptr);
    QAction* upload = findMenuAction(menu_->menu(), QStringLiteral("Upload Mission..."));
    ASSERT_NE(upload, nullptr);
    EXPECT_EQ(upload->shortcut(), QKeySequence(Qt::CTRL | Qt::Key_U));
    EXPECT_FALSE(menu_->uploadAction()->isEnabled());
    EXPECT_FALSE(menu_->startAction()->isEnabled());
    EXPECT_FALSE(menu_->disconnectAction()->isEnabled());
    EXPECT_TRUE(menu_->connectAction()->isEnabled());
    EXPECT_TRUE(menu_->statusLabel()->text().contains(QStringLiteral("not connected")));
    EXPECT_EQ(window_->map()->layerName(MapView::Layer::LiveRobot), QStringLiteral("Robot (live)"));
    EXPECT_EQ(window_->map()->featureCount(MapView::Layer::LiveRobot), 0);
}

TEST_F(RobotMenuTest, aPortThatCannotBeOpenedIsNamed)
{
    const QString missing = pty_->path(QStringLiteral("no-such-port"));
    auto ok = menu_->connectTo(missing, 57600);
    ASSERT_FALSE(ok.has_value());
    EXPECT_TRUE(ok.error().message.contains(missing)) << ok.error().message.toStdString();
    EXPECT_EQ(robot_->state(), RobotConnection::State::Disconnected);
    EXPECT_FALSE(menu_->uploadAction()->isEnabled());
}

TEST_F(RobotMenuTest, connectingWaitsForTheHeartbeatThenShowsTheRobot)
{
    // The port is open before the emulator runs: nothing answers yet.
    ASSERT_TRUE(menu_->connectTo(pty_->b(), 115200, 250).has_value());
    EXPECT_EQ(robot_->state(), RobotConnection::State::WaitingForHeartbeat);
    EXPECT_TRUE(menu_->statusLabel()->text().contains(QStringLiteral("waiting for heartbeat")))
        << menu_->statusLabel()->text().toStdString();
    EXPECT_FALSE(menu_->uploadAction()->isEnabled());
    EXPECT_TRUE(menu_->disconnectAction()->isEnabled());
    startSim({QStringLiteral("--sysid"), QStringLiteral("7")});
    ASSERT_TRUE(spinUntil([&] { return robot_->state() == RobotConnection::State::Connected; }, 5000));
    ASSERT_TRUE(robot_->robot().has_value());
    EXPECT_EQ(robot_->robot()->sysid, 7);
    EXPECT_EQ(robot_->robot()->type, mavlink::MavType::GroundRover);
    const QString label = menu_->statusLabel()->text();
    EXPECT_TRUE(label.contains(QStringLiteral("Robot 7"))) << label.toStdString();
    EXPECT_TRUE(label.contains(QStringLiteral("ground rover"))) << label.toStdString();
    EXPECT_TRUE(menu_->uploadAction()->isEnabled());
    EXPECT_TRUE(menu_->startAction()->isEnabled());

    menu_->disconnectAction()->trigger();
    EXPECT_EQ(robot_->state(), RobotConnection::State::Disconnected);
    EXPECT_FALSE(menu_->uploadAction()->isEnabled());
}

TEST_F(RobotMenuTest, aSilentRobotIsShownAsLost)
{
    startSim();
    connectRobot();
    robot_->setHeartbeatTimeoutMs(1500);
    sim_->stop();  // the pty stays: only the heartbeat stops
    ASSERT_TRUE(spinUntil([&] { return robot_->state() == RobotConnection::State::HeartbeatLost; }, 5000));
    EXPECT_TRUE(menu_->statusLabel()->text().contains(QStringLiteral("heartbeat lost"))) << menu_->statusLabel()->text().toStdString();
    EXPECT_GT(robot_->msSinceHeartbeat(), 1500);
}

TEST_F(RobotMenuTest, theUploadIsVerifiedAndTheRobotKeepsTheItems)
{
    startSim();
    connectRobot();
    UploadDialog* d = menu_->openUploadDialog();
    ASSERT_NE(d, nullptr);
    EXPECT_FALSE(d->checksFailed());
    const int n = d->itemCount();
    ASSERT_GT(n, 2);
    QSignalSpy progress(robot_, &RobotConnection::uploadProgress);
    QSignalSpy ended(d, &UploadDialog::uploadEnded);
    ASSERT_TRUE(d->upload().has_value());
    EXPECT_TRUE(d->isUploading());
    EXPECT_FALSE(menu_->uploadAction()->isEnabled());  // one upload at a time
    ASSERT_TRUE(spinUntil([&] { return !d->isUploading(); }, 30000));
    ASSERT_EQ(ended.count(), 1);
    EXPECT_TRUE(ended.at(0).at(0).toBool());
    EXPECT_TRUE(d->resultText().startsWith(QStringLiteral("Verified: %1 ").arg(n))) << d->resultText().toStdString();
    EXPECT_GE(progress.count(), 2);
    const auto kept = sim_->keptMission();
    ASSERT_TRUE(kept.has_value());
    EXPECT_EQ(static_cast<int>(kept->size()), n);
    EXPECT_TRUE(menu_->uploadAction()->isEnabled());
    EXPECT_TRUE(window_->statusBar()->currentMessage().contains(QStringLiteral("verified"))) << window_->statusBar()->currentMessage().toStdString();
}

TEST_F(RobotMenuTest, theMissionFileGoesByFtpWhenAsked)
{
    startSim();
    connectRobot();
    UploadDialog* d = menu_->openUploadDialog();
    d->setFtp(true);
    QSignalSpy bytes(robot_, &RobotConnection::uploadFileProgress);
    ASSERT_TRUE(d->upload().has_value());
    ASSERT_TRUE(spinUntil([&] { return !d->isUploading(); }, 60000));
    EXPECT_TRUE(d->lastVerified().value_or(false)) << d->resultText().toStdString();
    ASSERT_GE(bytes.count(), 2);
    EXPECT_EQ(bytes.last().at(0).toInt(), bytes.last().at(1).toInt());  // every byte acknowledged
}

TEST_F(RobotMenuTest, aCancelledUploadFailsAndNeverReportsSuccess)
{
    startSim({QStringLiteral("--delay-ms"), QStringLiteral("60")});  // slow enough to cancel in the middle
    connectRobot();
    UploadDialog* d = menu_->openUploadDialog();
    QSignalSpy ended(d, &UploadDialog::uploadEnded);
    int done = 0;
    QObject::connect(robot_, &RobotConnection::uploadProgress, d, [&](const mavlink::TransferProgress& p) { done = p.done; });
    ASSERT_TRUE(d->upload().has_value());
    ASSERT_TRUE(spinUntil([&] { return done >= 3; }, 10000));
    ASSERT_TRUE(d->isUploading());
    d->cancelUpload();
    EXPECT_FALSE(d->isUploading());
    ASSERT_EQ(ended.count(), 1);
    EXPECT_FALSE(ended.at(0).at(0).toBool());
    EXPECT_TRUE(d->resultText().startsWith(QStringLiteral("Failed: "))) << d->resultText().toStdString();
    EXPECT_TRUE(d->resultText().contains(QStringLiteral("cancelled"))) << d->resultText().toStdString();
    // Nothing arrives later that turns it into a success.
    spinUntil([] { return false; }, 800);
    EXPECT_EQ(ended.count(), 1);
    EXPECT_FALSE(d->lastVerified().value_or(true));
    EXPECT_TRUE(menu_->uploadAction()->isEnabled());
}

TEST_F(RobotMenuTest, theDialogRefusesWithoutARobotAndNamesTheToleranceThatFits)
{
    UploadDialog* d = menu_->openUploadDialog();
    EXPECT_FALSE(d->uploadEnabled());
    EXPECT_TRUE(d->refusal().contains(QStringLiteral("Not connected"))) << d->refusal().toStdString();
    auto refused = d->upload();
    ASSERT_FALSE(refused.has_value());
    EXPECT_EQ(refused.error().message, d->refusal());

    d->setItemLimit(5);
    EXPECT_EQ(d->itemCount(), 0);
    EXPECT_TRUE(d->refusal().contains(QStringLiteral("tolerance of"))) << d->refusal().toStdString();
    EXPECT_TRUE(d->refusal().contains(QStringLiteral("would fit"))) << d->refusal().toStdString();
    d->close();
}

TEST_F(RobotMenuTest, failedChecksNeedTheOverride)
{
    // The paper's style of the demo at a track width its turns cannot give clearance for.
    MissionSettings s = doc_.settings();
    s.pathStyle = PathStyle::PaperSpline;
    s.vehicle.track = 1.5;
    doc_.applyState(doc_.anchors(), s);
    ASSERT_TRUE(testing::waitForPlan(doc_));
    ASSERT_NE(doc_.mission(), nullptr);
    if (!doc_.mission()->report.hasErrors())
        GTEST_SKIP() << "this variant of the demo passes its checks";
    startSim();
    connectRobot();
    UploadDialog* d = menu_->openUploadDialog();
    EXPECT_TRUE(d->checksFailed());
    EXPECT_FALSE(d->uploadEnabled());
    EXPECT_TRUE(d->refusal().contains(QStringLiteral("override"))) << d->refusal().toStdString();
    d->setOverride(true);
    EXPECT_TRUE(d->uploadEnabled()) << d->refusal().toStdString();
    d->close();
}

TEST_F(RobotMenuTest, startWithoutAMissionIsDeniedWithTheRobotsReason)
{
    startSim();
    connectRobot();
    QSignalSpy answered(robot_, &RobotConnection::missionStartAnswered);
    menu_->startAction()->trigger();
    EXPECT_FALSE(menu_->startAction()->isEnabled());  // waiting for the COMMAND_ACK
    ASSERT_TRUE(spinUntil([&] { return answered.count() == 1; }, 5000));
    EXPECT_FALSE(answered.at(0).at(0).toBool());
    EXPECT_TRUE(answered.at(0).at(1).toString().contains(QStringLiteral("MAV_RESULT_DENIED")));
    // The emulator's STATUSTEXT says why; it reaches the log.
    ASSERT_TRUE(spinUntil([&] { return !menu_->log().isEmpty() && menu_->log().join(QString()).contains(QStringLiteral("No mission")); }, 3000))
        << menu_->log().join(QLatin1Char('\n')).toStdString();
    EXPECT_TRUE(menu_->startAction()->isEnabled());
}

TEST_F(RobotMenuTest, startDrivesTheLiveRobotOnTheMap)
{
    startSim();
    connectRobot();
    UploadDialog* d = uploadAndWait();
    ASSERT_TRUE(d->lastVerified().value_or(false)) << d->resultText().toStdString();
    d->close();

    QSignalSpy answered(robot_, &RobotConnection::missionStartAnswered);
    QSignalSpy reached(robot_, &RobotConnection::itemReached);
    menu_->startMission();
    ASSERT_TRUE(spinUntil([&] { return answered.count() == 1; }, 5000));
    EXPECT_TRUE(answered.at(0).at(0).toBool()) << answered.at(0).at(1).toString().toStdString();

    MapView* map = window_->map();
    ASSERT_TRUE(spinUntil([&] { return map->liveRobotPosition().has_value(); }, 3000));
    EXPECT_EQ(map->featureCount(MapView::Layer::LiveRobot), 1);
    // The first fix is home, the start of the planned path, in the map's local frame.
    const Eigen::Vector2d start = doc_.mission()->path.spline.sample(0.0).position;
    const QPointF first = *map->liveRobotPosition();
    EXPECT_LT(std::hypot(first.x() - start.x(), first.y() - start.y()), 0.5);
    ASSERT_TRUE(spinUntil([&] { return map->liveTrailPoints() >= 5; }, 5000));
    const QPointF later = *map->liveRobotPosition();
    EXPECT_GT(std::hypot(later.x() - first.x(), later.y() - first.y()), 0.05);
    ASSERT_TRUE(spinUntil([&] { return reached.count() >= 1; }, 15000));
    EXPECT_TRUE(menu_->statusLabel()->text().contains(QStringLiteral("item"))) << menu_->statusLabel()->text().toStdString();

    // The layer switches off and on like the others.
    map->setLayerVisible(MapView::Layer::LiveRobot, false);
    EXPECT_FALSE(map->isLayerVisible(MapView::Layer::LiveRobot));
    map->setLayerVisible(MapView::Layer::LiveRobot, true);
}

TEST_F(RobotMenuTest, pullingThePortEndsTheUploadFailedAndSaysSo)
{
    startSim({QStringLiteral("--delay-ms"), QStringLiteral("60")});
    connectRobot();
    UploadDialog* d = menu_->openUploadDialog();
    int done = 0;
    QObject::connect(robot_, &RobotConnection::uploadProgress, d, [&](const mavlink::TransferProgress& p) { done = p.done; });
    ASSERT_TRUE(d->upload().has_value());
    ASSERT_TRUE(spinUntil([&] { return done >= 2; }, 10000));
    pty_->kill();
    ASSERT_TRUE(spinUntil([&] { return !d->isUploading(); }, 3000));
    EXPECT_FALSE(d->lastVerified().value_or(true));
    EXPECT_TRUE(d->resultText().startsWith(QStringLiteral("Failed: "))) << d->resultText().toStdString();
    EXPECT_TRUE(d->resultText().contains(QStringLiteral("lost"))) << d->resultText().toStdString();
    EXPECT_EQ(robot_->state(), RobotConnection::State::PortLost);
    EXPECT_TRUE(menu_->statusLabel()->text().contains(QStringLiteral("port lost"))) << menu_->statusLabel()->text().toStdString();
    EXPECT_FALSE(robot_->lostReason().isEmpty());
    EXPECT_FALSE(menu_->uploadAction()->isEnabled());
    EXPECT_FALSE(menu_->startAction()->isEnabled());
    EXPECT_TRUE(menu_->disconnectAction()->isEnabled());
}

TEST(LivePose, headingTurnsFromTrueToGridNorth)
{
    MissionDocument doc;
    ASSERT_TRUE(loadStraightRowsDemo(doc).has_value());
    const Eigen::Vector2d p0(3.0, 4.0);
    auto g = doc.localToGeodetic(p0);
    ASSERT_TRUE(g.has_value());
    RobotFix fix;
    fix.position = *g;
    fix.headingRad = 0.0;  // true north
    auto pose = livePose(doc, fix);
    ASSERT_TRUE(pose.has_value());
    EXPECT_NEAR(pose->local.x(), p0.x(), 1e-3);
    EXPECT_NEAR(pose->local.y(), p0.y(), 1e-3);
    ASSERT_TRUE(pose->psi.has_value());
    // North is +y, within the meridian convergence of the CRS (well under 2 degrees here).
    EXPECT_NEAR(*pose->psi, M_PI / 2.0, 0.035);
    fix.headingRad = M_PI / 2.0;  // east
    pose = livePose(doc, fix);
    ASSERT_TRUE(pose.has_value());
    EXPECT_NEAR(*pose->psi, 0.0, 0.035);
    fix.headingRad.reset();
    pose = livePose(doc, fix);
    ASSERT_TRUE(pose.has_value());
    EXPECT_FALSE(pose->psi.has_value());
}

}  // namespace
}  // namespace sp
