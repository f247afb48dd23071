#pragma once

#include <QString>

class QWidget;

namespace sp {

class MissionDocument;

/// Waits, without freezing the window, until `doc` has the plan of its current state: what is
/// saved, exported, uploaded or carried over a restart must be the plan of what the user sees,
/// never an older one. Returns at once when the plan is in. Otherwise runs the event loop under
/// a window-modal progress dialog (shown after half a second, so that a quick plan flashes
/// nothing) that says `what` is waiting; the user may cancel. Returns true when the plan is in,
/// false if cancelled.
bool waitForCurrentPlan(MissionDocument& doc, QWidget* parent, const QString& what);

}  // namespace sp
