#include "export_dialog.h"

#include "mission/mission_file.h"
#include "mission_document.h"
#include "../desktop/plan_wait.h"

#include <QCheckBox>
#include <QDialogButtonBox>
#include <QFile>
#include <QPushButton>
#include <QTemporaryDir>

#include <gtest/gtest.h>

namespace sp {
namespace {

QPushButton* exportButton(ExportDialog& dialog)
{
    auto* box = dialog.findChild<QDialogButtonBox*>();
    if (!box)
        return nullptr;
    for (QAbstractButton* b : box->buttons())
        if (box->buttonRole(b) == QDialogButtonBox::AcceptRole)
            return qobject_cast<QPushButton*>(b);
    return nullptr;
}

// The demo at the paper's T = 40 s puts two wheels on the beds: its checks fail (an error).
TEST(ExportDialog, aFailedCheckDisablesExportUntilTheUserOverrides)
{
    MissionDocument doc;
    ASSERT_TRUE(doc.loadDemo());
    ASSERT_TRUE(testing::waitForPlan(doc));
    ASSERT_NE(doc.mission(), nullptr);
    ASSERT_TRUE(doc.mission()->report.hasErrors());

    QTemporaryDir dir;
    ExportDialog dialog(&doc);
    dialog.setMissionPath(dir.filePath(QStringLiteral("m.json")));
    dialog.setTrajectoryPath(dir.filePath(QStringLiteral("m.csv")));
    EXPECT_TRUE(dialog.checksFailed());
    EXPECT_FALSE(dialog.exportEnabled());
    QPushButton* button = exportButton(dialog);
    ASSERT_NE(button, nullptr);
    EXPECT_FALSE(button->isEnabled());
    auto refused = dialog.exportFiles();
    ASSERT_FALSE(refused);
    EXPECT_FALSE(QFile::exists(dir.filePath(QStringLiteral("m.json"))));

    // The override is visible, says what it accepts, and enables Export.
    QCheckBox* override = nullptr;
    for (auto* c : dialog.findChildren<QCheckBox*>())
        if (c->text().contains(QStringLiteral("Export anyway")))
            override = c;
    ASSERT_NE(override, nullptr);
    override->setChecked(true);
    EXPECT_TRUE(dialog.exportEnabled());
    EXPECT_TRUE(button->isEnabled());

    auto written = dialog.exportFiles();
    ASSERT_TRUE(written) << written.error().toString().toStdString();
    EXPECT_EQ(written->size(), 2);
    auto back = loadMission(dir.filePath(QStringLiteral("m.json")));
    ASSERT_TRUE(back) << back.error().toString().toStdString();
    EXPECT_EQ(back->path.points.size(), doc.mission()->path.points.size());
    QFile csv(dir.filePath(QStringLiteral("m.csv")));
    ASSERT_TRUE(csv.open(QIODevice::ReadOnly));
    EXPECT_TRUE(csv.readLine().startsWith("t_s,"));
}

TEST(ExportDialog, aFailedWriteLeavesTheExistingFilesAlone)
{
    MissionDocument doc;
    ASSERT_TRUE(doc.loadDemo());
    ASSERT_TRUE(testing::waitForPlan(doc));
    QTemporaryDir dir;
    const QString json = dir.filePath(QStringLiteral("m.json"));
    {
        QFile f(json);
        ASSERT_TRUE(f.open(QIODevice::WriteOnly));
        f.write("previous export");
    }
    ExportDialog dialog(&doc);
    dialog.setOverride(true);
    dialog.setMissionPath(json);
    dialog.setTrajectoryPath(dir.filePath(QStringLiteral("missing/dir/m.csv")));
    auto r = dialog.exportFiles();
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().kind, Error::Kind::Io);
    QFile f(json);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    EXPECT_EQ(f.readAll(), QByteArray("previous export"));
}

TEST(ExportDialog, missionAndTrajectoryMustBeDifferentFiles)
{
    MissionDocument doc;
    ASSERT_TRUE(doc.loadDemo());
    ASSERT_TRUE(testing::waitForPlan(doc));
    QTemporaryDir dir;
    ExportDialog dialog(&doc);
    dialog.setOverride(true);
    dialog.setMissionPath(dir.filePath(QStringLiteral("same")));
    dialog.setTrajectoryPath(dir.filePath(QStringLiteral("same")));
    EXPECT_FALSE(dialog.exportFiles());
}

}  // namespace
}  // namespace sp
