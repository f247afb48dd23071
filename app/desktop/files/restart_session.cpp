#include "restart_session.h"

#include "mission/mission_file.h"
#include "mission_document.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QSaveFile>

namespace sp {

Expected<QStringList> restartArguments(const MissionDocument& doc, const QString& dir)
{
    if (!doc.isDirty() && !doc.filePath().isEmpty())
        return QStringList{doc.filePath()};
    if (!doc.planIsCurrent())
        return fail(Error::Kind::Invalid,
                    QCoreApplication::translate("sp::Restart",
                                                "The current edits are still being planned; restart once the plan is in."));
    if (!doc.mission())
        return fail(Error::Kind::Invalid,
                    QCoreApplication::translate("sp::Restart",
                                                "The current edits cannot be planned (%1), so they cannot be carried "
                                                "over to the restarted StripPilot. Fix or undo them, or save elsewhere "
                                                "first.")
                        .arg(doc.planError() ? doc.planError()->toString() : QString()));
    if (!QDir().mkpath(dir))
        return fail(Error::Kind::Io,
                    QCoreApplication::translate("sp::Restart", "Cannot create the folder %1 for the restart.").arg(dir));
    const QString path = dir + QStringLiteral("/resume-%1.json").arg(QCoreApplication::applicationPid());
    QSaveFile f(path);
    const QByteArray bytes = doc.missionFileBytes();
    if (!f.open(QIODevice::WriteOnly) || f.write(bytes) != bytes.size() || !f.commit())
        return fail(Error::Kind::Io,
                    QCoreApplication::translate("sp::Restart", "Cannot write the mission for the restart: %1")
                        .arg(f.errorString()),
                    path);
    QStringList args{QStringLiteral("--resume"), path};
    if (!doc.filePath().isEmpty())
        args << QStringLiteral("--resume-original") << doc.filePath();
    if (doc.isDirty())
        args << QStringLiteral("--resume-dirty");
    return args;
}

Expected<void> resumeSession(MissionDocument& doc, const QString& resumePath, const QString& originalPath, bool dirty)
{
    // recover() is exactly "this file's contents, belonging to originalPath, unsaved there".
    if (dirty) {
        if (auto ok = doc.recover(resumePath, originalPath); !ok)
            return ok;
    } else {
        auto loaded = loadMission(resumePath);
        if (!loaded)
            return std::unexpected(loaded.error());
        if (auto ok = doc.reset(std::move(loaded->anchors), loaded->settings, originalPath, loaded->tuning); !ok)
            return ok;
    }
    QFile::remove(resumePath);
    return {};
}

}  // namespace sp
