#include "autosave.h"
#include "recovery_prompt.h"

#include "commands.h"
#include "mission/mission_file.h"
#include "mission_document.h"
#include "../desktop/plan_wait.h"

#include <QAbstractButton>
#include <QApplication>
#include <QFile>
#include <QMessageBox>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTimer>

#include <gtest/gtest.h>

namespace sp {
namespace {

// Moves the first anchor of the demo 0.5 m east (about 4.9e-6 degrees of longitude).
void editDemo(MissionDocument& doc)
{
    Geodetic g = doc.anchors().anchors.front().position;
    g.lonDeg += 4.9e-6;
    ASSERT_TRUE(commands::moveAnchor(doc, 0, g));
    ASSERT_TRUE(testing::waitForPlan(doc));
}

// Pretends the recovery files were left by a process that has died: pid_max on Linux is at most
// 2^22, so this pid never runs.
void orphan(const Autosave& a, const QString& dir)
{
    ASSERT_TRUE(QFile::rename(a.recoveryFilePath(), dir + QStringLiteral("/recovery-99999999.json")));
    ASSERT_TRUE(QFile::rename(a.metaFilePath(), dir + QStringLiteral("/recovery-99999999.meta.json")));
}

TEST(Autosave, writesOnlyUnsavedPlannedChanges)
{
    QTemporaryDir dir;
    MissionDocument doc;
    ASSERT_TRUE(doc.loadDemo());
    ASSERT_TRUE(testing::waitForPlan(doc));
    Autosave autosave(&doc, dir.path());
    EXPECT_FALSE(autosave.saveNow());  // a clean document has nothing to recover
    EXPECT_FALSE(QFile::exists(autosave.recoveryFilePath()));

    editDemo(doc);
    EXPECT_TRUE(autosave.saveNow());
    EXPECT_TRUE(QFile::exists(autosave.recoveryFilePath()));
    EXPECT_TRUE(QFile::exists(autosave.metaFilePath()));
    EXPECT_FALSE(autosave.saveNow());  // nothing new since
    // The running process's own file is not an orphan.
    EXPECT_TRUE(Autosave::findOrphans(dir.path()).empty());

    // Undo back to the saved state: nothing to recover any more.
    doc.undoStack()->undo();
    EXPECT_FALSE(doc.isDirty());
    EXPECT_FALSE(QFile::exists(autosave.recoveryFilePath()));
}

// A recovery file holds a planned mission: while the plan of the last edit is in flight there is
// nothing to write, and the edit is written once its plan is in.
TEST(Autosave, anEditIsWrittenOnceItsPlanIsIn)
{
    QTemporaryDir dir;
    MissionDocument doc;
    ASSERT_TRUE(doc.loadDemo());
    ASSERT_TRUE(testing::waitForPlan(doc));
    Autosave autosave(&doc, dir.path());
    Geodetic g = doc.anchors().anchors.front().position;
    g.lonDeg += 4.9e-6;
    ASSERT_TRUE(commands::moveAnchor(doc, 0, g));
    ASSERT_FALSE(doc.planIsCurrent());
    EXPECT_FALSE(autosave.saveNow());
    EXPECT_FALSE(QFile::exists(autosave.recoveryFilePath()));
    ASSERT_TRUE(testing::waitForPlan(doc));
    EXPECT_TRUE(autosave.saveNow());
    auto written = loadMission(autosave.recoveryFilePath());
    ASSERT_TRUE(written) << written.error().toString().toStdString();
    EXPECT_EQ(written->anchors.anchors.front().position, g);
}

TEST(Autosave, theTimerWritesAndAnOrphanRecoversTheEdits)
{
    QTemporaryDir dir;
    QTemporaryDir work;
    const QString original = work.filePath(QStringLiteral("field.json"));
    Geodetic moved;
    {
        MissionDocument doc;
        ASSERT_TRUE(doc.loadDemo());
        ASSERT_TRUE(doc.saveAs(original));
        ASSERT_TRUE(testing::waitForPlan(doc));
        Autosave autosave(&doc, dir.path());
        autosave.setIntervalMs(20);
        QSignalSpy spy(&autosave, &Autosave::autosaved);
        editDemo(doc);
        moved = doc.anchors().anchors.front().position;
        ASSERT_TRUE(spy.wait(2000));
        orphan(autosave, dir.path());  // as if the app had crashed here
    }

    const auto orphans = Autosave::findOrphans(dir.path());
    ASSERT_EQ(orphans.size(), 1u);
    EXPECT_EQ(orphans.front().originalPath, original);
    EXPECT_TRUE(orphans.front().savedAt.isValid());

    MissionDocument doc;
    ASSERT_TRUE(doc.recover(orphans.front().recoveryPath, orphans.front().originalPath));
    EXPECT_TRUE(doc.isDirty());  // the recovered edits were never saved to field.json
    EXPECT_EQ(doc.filePath(), original);
    EXPECT_NEAR(doc.anchors().anchors.front().position.lonDeg, moved.lonDeg, 1e-9);
    EXPECT_NEAR(doc.anchors().anchors.front().position.latDeg, moved.latDeg, 1e-9);

    Autosave::remove(orphans.front());
    EXPECT_TRUE(Autosave::findOrphans(dir.path()).empty());
}

TEST(Autosave, savingTheDocumentRemovesTheRecoveryFile)
{
    QTemporaryDir dir, work;
    MissionDocument doc;
    ASSERT_TRUE(doc.loadDemo());
    ASSERT_TRUE(testing::waitForPlan(doc));
    Autosave autosave(&doc, dir.path());
    editDemo(doc);
    ASSERT_TRUE(autosave.saveNow());
    ASSERT_TRUE(doc.saveAs(work.filePath(QStringLiteral("m.json"))));
    EXPECT_FALSE(QFile::exists(autosave.recoveryFilePath()));
    EXPECT_FALSE(QFile::exists(autosave.metaFilePath()));
}

TEST(Autosave, aCorruptRecoveryFileIsReportedNotRecovered)
{
    QTemporaryDir dir;
    {
        QFile f(dir.filePath(QStringLiteral("recovery-99999998.json")));
        ASSERT_TRUE(f.open(QIODevice::WriteOnly));
        f.write("{ not json");
    }
    const auto orphans = Autosave::findOrphans(dir.path());
    ASSERT_EQ(orphans.size(), 1u);
    EXPECT_TRUE(orphans.front().originalPath.isEmpty());
    MissionDocument doc;
    ASSERT_TRUE(doc.loadDemo());
    const auto before = doc.anchors().anchors.front().position;
    auto r = doc.recover(orphans.front().recoveryPath, {});
    ASSERT_FALSE(r);
    EXPECT_FALSE(r.error().message.isEmpty());
    EXPECT_EQ(doc.anchors().anchors.front().position, before);  // unchanged
}

}  // namespace
}  // namespace sp

namespace sp {
namespace {

// Clicks the button with `text` of the recovery prompt as soon as it is shown.
void answerPrompt(const QString& text)
{
    QTimer::singleShot(0, [text] {
        for (QWidget* w : QApplication::topLevelWidgets()) {
            auto* box = qobject_cast<QMessageBox*>(w);
            if (!box || !box->isVisible() || box->objectName() != QStringLiteral("recoveryPrompt"))
                continue;
            for (QAbstractButton* b : box->buttons())
                if (b->text() == text) {
                    b->click();
                    return;
                }
        }
        answerPrompt(text);  // not shown yet
    });
}

void leaveOrphan(const QString& dir, Geodetic* moved)
{
    MissionDocument doc;
    ASSERT_TRUE(doc.loadDemo());
    ASSERT_TRUE(testing::waitForPlan(doc));
    Autosave autosave(&doc, dir);
    editDemo(doc);
    *moved = doc.anchors().anchors.front().position;
    ASSERT_TRUE(autosave.saveNow());
    orphan(autosave, dir);
}

TEST(RecoveryPrompt, recoverOpensTheEditsAndLaterKeepsTheFile)
{
    QTemporaryDir dir;
    Geodetic moved;
    leaveOrphan(dir.path(), &moved);

    MissionDocument later;
    answerPrompt(QStringLiteral("Later"));
    EXPECT_FALSE(offerRecovery(later, nullptr, dir.path()));
    EXPECT_EQ(Autosave::findOrphans(dir.path()).size(), 1u);

    MissionDocument doc;
    answerPrompt(QStringLiteral("Recover"));
    EXPECT_TRUE(offerRecovery(doc, nullptr, dir.path()));
    EXPECT_TRUE(doc.isDirty());
    ASSERT_FALSE(doc.anchors().anchors.empty());
    EXPECT_NEAR(doc.anchors().anchors.front().position.lonDeg, moved.lonDeg, 1e-9);
    EXPECT_TRUE(Autosave::findOrphans(dir.path()).empty());
}

TEST(RecoveryPrompt, discardDeletesTheFile)
{
    QTemporaryDir dir;
    Geodetic moved;
    leaveOrphan(dir.path(), &moved);
    MissionDocument doc;
    answerPrompt(QStringLiteral("Discard"));
    EXPECT_FALSE(offerRecovery(doc, nullptr, dir.path()));
    EXPECT_TRUE(Autosave::findOrphans(dir.path()).empty());
    EXPECT_TRUE(doc.anchors().anchors.empty());
}

}  // namespace
}  // namespace sp
