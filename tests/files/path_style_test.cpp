// The path-style selector of the parameter dock, and what it means for export: the paper's demo
// path fails its checks, the straight-rows path of the same field passes them.
#include "export_dialog.h"
#include "mission_document.h"
#include "../desktop/plan_wait.h"
#include "parameter_dock.h"

#include <QComboBox>
#include <QTemporaryDir>

#include <gtest/gtest.h>

namespace sp {
namespace {

TEST(PathStyle, theDockSwitchesTheStyleUndoablyAndTheStraightRowsDemoPassesItsChecks)
{
    MissionDocument doc;
    ASSERT_TRUE(doc.loadDemo());
    ASSERT_TRUE(testing::waitForPlan(doc));
    ASSERT_EQ(doc.settings().pathStyle, PathStyle::PaperSpline);
    ASSERT_TRUE(doc.mission()->report.hasErrors());

    ParameterDock dock(&doc);
    QComboBox* box = dock.pathStyleBox();
    ASSERT_NE(box, nullptr);
    EXPECT_EQ(static_cast<PathStyle>(box->currentData().toInt()), PathStyle::PaperSpline);
    box->setCurrentIndex(box->findData(static_cast<int>(PathStyle::StraightRows)));
    EXPECT_EQ(doc.settings().pathStyle, PathStyle::StraightRows);
    ASSERT_TRUE(testing::waitForPlan(doc));
    ASSERT_NE(doc.mission(), nullptr) << (doc.planError() ? doc.planError()->toString().toStdString() : "");
    EXPECT_FALSE(doc.mission()->report.hasErrors());
    EXPECT_LT(doc.mission()->report.rowDeviationMaxM, 1e-3);

    {
        ExportDialog dialog(&doc);
        EXPECT_FALSE(dialog.checksFailed());
        QTemporaryDir dir;
        dialog.setMissionPath(dir.filePath(QStringLiteral("m.json")));
        dialog.setTrajectoryPath(dir.filePath(QStringLiteral("m.csv")));
        EXPECT_TRUE(dialog.exportEnabled());  // no override needed
        EXPECT_TRUE(dialog.exportFiles());
    }

    doc.undoStack()->undo();
    EXPECT_EQ(doc.settings().pathStyle, PathStyle::PaperSpline);
    EXPECT_EQ(static_cast<PathStyle>(box->currentData().toInt()), PathStyle::PaperSpline);
}

}  // namespace
}  // namespace sp
