#pragma once

// Planning runs off the GUI thread (MissionDocument, PlanRunner): a test that edits the document
// and then looks at the plan waits for it here, through the event loop as the app does (the
// queued delivery, planChanged()), not through MissionDocument::waitForPlan(), which would take
// the result on another path.

#include "mission_document.h"

#include <QTest>

namespace sp::testing {

/// A bound for a loaded machine, not a performance figure.
inline constexpr int kPlanWaitMs = 120000;

/// Runs the event loop until `doc` has the plan of its current state; false on time-out.
[[nodiscard]] inline bool waitForPlan(const MissionDocument& doc, int timeoutMs = kPlanWaitMs)
{
    return doc.planIsCurrent() || QTest::qWaitFor([&doc] { return doc.planIsCurrent(); }, timeoutMs);
}

}  // namespace sp::testing
