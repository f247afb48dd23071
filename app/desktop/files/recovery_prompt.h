#pragma once

#include <QString>

class QWidget;

namespace sp {

class MissionDocument;

/// At start-up: offers each recovery file left by a StripPilot that did not close (Autosave's
/// orphans, newest first) in a message box: Recover opens it into `doc` (MissionDocument::recover:
/// unsaved, attached to its original file) and deletes the recovery file; Discard deletes it;
/// Later keeps it for the next start. Stops after the first recovered file. A file that cannot be
/// read is reported with the reason and kept. Returns true if a file was recovered.
bool offerRecovery(MissionDocument& doc, QWidget* parent, const QString& dir = {});

}  // namespace sp
