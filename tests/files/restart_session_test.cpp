#include "restart_session.h"

#include "commands.h"
#include "mission_document.h"
#include "../desktop/plan_wait.h"

#include <QFile>
#include <QTemporaryDir>

#include <gtest/gtest.h>

namespace sp {
namespace {

// Moves the first anchor of the demo 0.5 m east (about 4.9e-6 degrees of longitude).
Geodetic moveFirstAnchor(MissionDocument& doc, double dLonDeg = 4.9e-6)
{
    Geodetic g = doc.anchors().anchors.front().position;
    g.lonDeg += dLonDeg;
    EXPECT_TRUE(commands::moveAnchor(doc, 0, g));
    EXPECT_TRUE(testing::waitForPlan(doc));
    return g;
}

QString argAfter(const QStringList& args, const QString& option)
{
    const qsizetype i = args.indexOf(option);
    return i >= 0 && i + 1 < args.size() ? args[i + 1] : QString();
}

TEST(RestartSession, aSavedDocumentReopensItsFile)
{
    QTemporaryDir dir;
    MissionDocument doc;
    ASSERT_TRUE(doc.loadDemo());
    const QString path = dir.filePath(QStringLiteral("field.json"));
    ASSERT_TRUE(doc.saveAs(path));
    const auto args = restartArguments(doc, dir.filePath(QStringLiteral("restart")));
    ASSERT_TRUE(args) << args.error().toString().toStdString();
    EXPECT_EQ(*args, QStringList{path});
    EXPECT_FALSE(QFile::exists(dir.filePath(QStringLiteral("restart"))));  // nothing written
}

TEST(RestartSession, unsavedEditsComeAlongAndStayUnsaved)
{
    QTemporaryDir dir;
    const QString original = dir.filePath(QStringLiteral("field.json"));
    MissionDocument doc;
    ASSERT_TRUE(doc.loadDemo());
    ASSERT_TRUE(doc.saveAs(original));
    const Geodetic moved = moveFirstAnchor(doc);
    ASSERT_TRUE(doc.isDirty());

    const auto args = restartArguments(doc, dir.filePath(QStringLiteral("restart")));
    ASSERT_TRUE(args) << args.error().toString().toStdString();
    const QString resume = argAfter(*args, QStringLiteral("--resume"));
    ASSERT_FALSE(resume.isEmpty());
    EXPECT_TRUE(QFile::exists(resume));
    EXPECT_EQ(argAfter(*args, QStringLiteral("--resume-original")), original);
    EXPECT_TRUE(args->contains(QStringLiteral("--resume-dirty")));

    MissionDocument next;  // the restarted app's document
    ASSERT_TRUE(resumeSession(next, resume, original, true));
    ASSERT_TRUE(testing::waitForPlan(next));
    EXPECT_TRUE(next.isDirty());
    EXPECT_EQ(next.filePath(), original);
    ASSERT_EQ(next.anchors().anchors.size(), doc.anchors().anchors.size());
    EXPECT_NEAR(next.anchors().anchors.front().position.lonDeg, moved.lonDeg, 1e-12);
    ASSERT_NE(next.mission(), nullptr);
    EXPECT_EQ(next.mission()->path.points.size(), doc.mission()->path.points.size());
    EXPECT_FALSE(QFile::exists(resume));  // used up
}

TEST(RestartSession, theUntouchedDemoStaysClean)
{
    QTemporaryDir dir;
    MissionDocument doc;
    ASSERT_TRUE(doc.loadDemo());
    ASSERT_TRUE(testing::waitForPlan(doc));
    ASSERT_FALSE(doc.isDirty());
    const auto args = restartArguments(doc, dir.path());
    ASSERT_TRUE(args);
    EXPECT_FALSE(args->contains(QStringLiteral("--resume-dirty")));
    EXPECT_FALSE(args->contains(QStringLiteral("--resume-original")));
    MissionDocument next;
    ASSERT_TRUE(resumeSession(next, argAfter(*args, QStringLiteral("--resume")), {}, false));
    EXPECT_FALSE(next.isDirty());
    EXPECT_TRUE(next.filePath().isEmpty());
    EXPECT_EQ(next.anchors().anchors.size(), doc.anchors().anchors.size());
}

TEST(RestartSession, editsThatCannotBePlannedAreRefusedAndNothingIsWritten)
{
    QTemporaryDir dir;
    MissionDocument doc;
    ASSERT_TRUE(doc.loadDemo());
    ASSERT_TRUE(testing::waitForPlan(doc));
    // Drag the first anchor onto the second: row 1 has no length, so nothing can be planned.
    const Geodetic second = doc.anchors().anchors[1].position;
    ASSERT_TRUE(commands::moveAnchor(doc, 0, second));
    ASSERT_TRUE(testing::waitForPlan(doc));
    ASSERT_EQ(doc.mission(), nullptr);
    const QString restartDir = dir.filePath(QStringLiteral("restart"));
    const auto args = restartArguments(doc, restartDir);
    ASSERT_FALSE(args);
    EXPECT_TRUE(args.error().message.contains(QStringLiteral("cannot be planned"))) << args.error().message.toStdString();
    EXPECT_FALSE(QFile::exists(restartDir));
}

// The restarted app must get the plan of the current edits: while it is being made, a restart is
// refused (the app waits for it first, waitForCurrentPlan) rather than carrying an older plan.
TEST(RestartSession, editsStillBeingPlannedAreNotCarriedOverWithAnOlderPlan)
{
    QTemporaryDir dir;
    MissionDocument doc;
    ASSERT_TRUE(doc.loadDemo());
    ASSERT_TRUE(testing::waitForPlan(doc));
    Geodetic g = doc.anchors().anchors.front().position;
    g.lonDeg += 4.9e-6;
    ASSERT_TRUE(commands::moveAnchor(doc, 0, g));
    ASSERT_FALSE(doc.planIsCurrent());
    const auto refused = restartArguments(doc, dir.path());
    ASSERT_FALSE(refused);
    EXPECT_TRUE(refused.error().message.contains(QStringLiteral("still being planned"))) << refused.error().message.toStdString();
    ASSERT_TRUE(testing::waitForPlan(doc));
    const auto args = restartArguments(doc, dir.path());
    ASSERT_TRUE(args) << args.error().toString().toStdString();
}

TEST(RestartSession, aMissingResumeFileLeavesTheDocumentAsItWas)
{
    QTemporaryDir dir;
    MissionDocument doc;
    ASSERT_TRUE(doc.loadDemo());
    const auto before = doc.anchors().anchors.size();
    const auto ok = resumeSession(doc, dir.filePath(QStringLiteral("gone.json")), {}, true);
    ASSERT_FALSE(ok);
    EXPECT_FALSE(ok.error().message.isEmpty());
    EXPECT_EQ(doc.anchors().anchors.size(), before);
    EXPECT_FALSE(doc.isDirty());
}

}  // namespace
}  // namespace sp
