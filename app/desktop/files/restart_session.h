#pragma once

#include "common/error.h"

#include <QString>
#include <QStringList>

namespace sp {

class MissionDocument;

/// Carrying the open document over a restart of the app. A language change takes effect when the
/// app starts (widgets are built translated), so the Language menu offers to restart at once; the
/// new StripPilot must then show the same mission, saved or not.
///
/// The arguments reopen `doc` as it is now: its file when it is saved there; otherwise its anchors
/// and settings are written to a resume file in `dir` (a mission file, through QSaveFile), passed
/// as `--resume FILE`, with `--resume-original PATH` for the file it belongs to and
/// `--resume-dirty` when the edits were unsaved. Fails, writing nothing, when the current edits
/// cannot be planned (a mission file holds the planned path), while their plan is still being
/// made (wait for it first: waitForCurrentPlan), or when the file cannot be written.
[[nodiscard]] Expected<QStringList> restartArguments(const MissionDocument& doc, const QString& dir);

/// Opens a resume file written by restartArguments() into `doc`, with `originalPath` as its file
/// and dirty if `dirty`, then deletes the resume file. On failure the document is unchanged and
/// the file is kept.
Expected<void> resumeSession(MissionDocument& doc, const QString& resumePath, const QString& originalPath,
                             bool dirty);

}  // namespace sp
