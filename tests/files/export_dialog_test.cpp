#include "export_dialog.h"

#include "mission/mission_file.h"
#include "mission_document.h"
#include "../desktop/plan_wait.h"

#include <QCheckBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QFileInfo>
#include <QListWidget>
#include <QFile>
#include <QPushButton>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <algorithm>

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

namespace sp {
namespace {

// Issue 11, item 6: Export asks before it replaces files, names them, and keeps them if the answer
// is no; the findings wrap instead of running off the right edge.
TEST(ExportDialog, exportAsksBeforeReplacingFilesAndNamesThem)
{
    MissionDocument doc;
    ASSERT_TRUE(doc.loadDemo());
    ASSERT_TRUE(testing::waitForPlan(doc));
    QTemporaryDir dir;
    const QString json = dir.filePath(QStringLiteral("m.json"));
    const QString csv = dir.filePath(QStringLiteral("m.csv"));
    {
        QFile f(json);
        ASSERT_TRUE(f.open(QIODevice::WriteOnly));
        f.write("yesterday's export");
    }
    ExportDialog dialog(&doc);
    dialog.show();
    dialog.setOverride(true);
    dialog.setMissionPath(json);
    dialog.setTrajectoryPath(csv);
    EXPECT_EQ(dialog.existingTargets(), QStringList{QDir::toNativeSeparators(QFileInfo(json).absoluteFilePath())});

    QStringList asked;
    dialog.setReplaceQuestion([&](const QStringList& existing) {
        asked = existing;
        return false;
    });
    QPushButton* button = exportButton(dialog);
    ASSERT_NE(button, nullptr);
    ASSERT_TRUE(button->isEnabled());
    button->click();
    EXPECT_EQ(asked, dialog.existingTargets());
    EXPECT_EQ(dialog.result(), QDialog::Rejected);  // still open: nothing written
    EXPECT_FALSE(QFile::exists(csv));
    {
        QFile f(json);
        ASSERT_TRUE(f.open(QIODevice::ReadOnly));
        EXPECT_EQ(f.readAll(), QByteArray("yesterday's export"));
    }

    dialog.setReplaceQuestion([](const QStringList&) { return true; });
    button->click();
    EXPECT_EQ(dialog.result(), QDialog::Accepted);
    EXPECT_EQ(dialog.writtenFiles(), (QStringList{json, csv}));
    EXPECT_TRUE(loadMission(json).has_value());

    // Nothing to replace: no question.
    QTemporaryDir other;
    ExportDialog fresh(&doc);
    fresh.show();
    fresh.setOverride(true);
    fresh.setMissionPath(other.filePath(QStringLiteral("n.json")));
    fresh.setTrajectoryPath(other.filePath(QStringLiteral("n.csv")));
    bool questioned = false;
    fresh.setReplaceQuestion([&](const QStringList&) { return questioned = true; });
    exportButton(fresh)->click();
    EXPECT_FALSE(questioned);
    EXPECT_EQ(fresh.result(), QDialog::Accepted);
}

TEST(ExportDialog, theFindingsWrapToTheListsWidth)
{
    MissionDocument doc;
    ASSERT_TRUE(doc.loadDemo());
    ASSERT_TRUE(testing::waitForPlan(doc));
    ExportDialog dialog(&doc);
    dialog.resize(420, 480);
    dialog.show();
    auto* list = dialog.findChild<QListWidget*>();
    ASSERT_NE(list, nullptr);
    ASSERT_GT(list->count(), 0);
    EXPECT_TRUE(list->wordWrap());
    EXPECT_EQ(list->horizontalScrollBarPolicy(), Qt::ScrollBarAlwaysOff);
    // The longest finding is wider than the list on one line, so it takes several lines.
    int tallest = 0;
    for (int i = 0; i < list->count(); ++i)
        tallest = std::max(tallest, list->visualItemRect(list->item(i)).height());
    EXPECT_GT(tallest, 3 * list->fontMetrics().height() / 2);
    for (int i = 0; i < list->count(); ++i)
        EXPECT_LE(list->visualItemRect(list->item(i)).width(), list->viewport()->width()) << i;
}

}  // namespace
}  // namespace sp
