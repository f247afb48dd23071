#include "autosave.h"

#include "mission/mission_file.h"
#include "mission_document.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>
#include <QSaveFile>
#include <QStandardPaths>

#include <algorithm>

#include <signal.h>
#include <unistd.h>

namespace sp {

namespace {

// kill(pid, 0) succeeds for a live process we may signal and fails with EPERM for a live process
// of another user; only ESRCH means gone. A reused pid reads as alive: the file is then kept, not
// lost.
bool processAlive(qint64 pid)
{
    if (pid <= 0)
        return false;
    if (::kill(static_cast<pid_t>(pid), 0) == 0)
        return true;
    return errno != ESRCH;
}

Expected<void> writeAtomically(const QString& path, const QByteArray& bytes)
{
    QSaveFile f(path);
    if (!f.open(QIODevice::WriteOnly))
        return fail(Error::Kind::Io, f.errorString(), path);
    if (f.write(bytes) != bytes.size() || !f.commit())
        return fail(Error::Kind::Io, f.errorString(), path);
    return {};
}

}  // namespace

Autosave::Autosave(MissionDocument* doc, QString dir, QObject* parent)
    : QObject(parent), doc_(doc), dir_(dir.isEmpty() ? defaultDirectory() : std::move(dir))
{
    timer_.setInterval(60 * 1000);
    connect(&timer_, &QTimer::timeout, this, &Autosave::saveNow);
    connect(doc_, &MissionDocument::planChanged, this, &Autosave::onChanged);
    connect(doc_, &MissionDocument::tuningChanged, this, &Autosave::onChanged);
    connect(doc_, &MissionDocument::dirtyChanged, this, [this](bool dirty) {
        if (!dirty)
            discard();  // saved, or undone back to the saved state: nothing to recover
    });
    timer_.start();
}

Autosave::~Autosave() = default;

QString Autosave::defaultDirectory()
{
    return QStandardPaths::writableLocation(QStandardPaths::AppLocalDataLocation) + QStringLiteral("/recovery");
}

QString Autosave::recoveryFilePath() const
{
    return dir_ + QStringLiteral("/recovery-%1.json").arg(QCoreApplication::applicationPid());
}

QString Autosave::metaFilePath() const
{
    return dir_ + QStringLiteral("/recovery-%1.meta.json").arg(QCoreApplication::applicationPid());
}

void Autosave::onChanged() { pending_ = true; }

bool Autosave::saveNow()
{
    // Only the plan of the current edits; while one is in flight the next minute tries again.
    if (!pending_ || !doc_->isDirty() || !doc_->planIsCurrent() || !doc_->mission())
        return false;
    if (!QDir().mkpath(dir_)) {
        lastError_ = tr("Cannot create the recovery folder %1.").arg(dir_);
        emit failed(lastError_);
        return false;
    }
    const QJsonObject meta{{QStringLiteral("format"), QStringLiteral("strippilot-recovery")},
                           {QStringLiteral("version"), 1},
                           {QStringLiteral("original_path"), doc_->filePath()},
                           {QStringLiteral("saved_at"), QDateTime::currentDateTime().toString(Qt::ISODateWithMs)},
                           {QStringLiteral("pid"), QCoreApplication::applicationPid()}};
    // Mission first, sidecar second: a sidecar always describes a complete recovery file.
    auto ok = writeAtomically(recoveryFilePath(), doc_->missionFileBytes());
    if (ok)
        ok = writeAtomically(metaFilePath(), QJsonDocument(meta).toJson());
    if (!ok) {
        lastError_ = tr("Autosave failed: %1 (%2).").arg(ok.error().message, ok.error().file);
        emit failed(lastError_);
        return false;
    }
    lastError_.clear();
    pending_ = false;
    emit autosaved(recoveryFilePath());
    return true;
}

void Autosave::discard()
{
    QFile::remove(recoveryFilePath());
    QFile::remove(metaFilePath());
    pending_ = doc_->isDirty();
}

std::vector<RecoveryCandidate> Autosave::findOrphans(const QString& dirIn)
{
    const QString dir = dirIn.isEmpty() ? defaultDirectory() : dirIn;
    static const QRegularExpression name(QStringLiteral("^recovery-(\\d+)\\.json$"));
    std::vector<RecoveryCandidate> out;
    const QFileInfoList files = QDir(dir).entryInfoList({QStringLiteral("recovery-*.json")}, QDir::Files);
    for (const QFileInfo& fi : files) {
        const auto m = name.match(fi.fileName());
        if (!m.hasMatch())
            continue;  // a sidecar
        const qint64 pid = m.captured(1).toLongLong();
        if (pid == QCoreApplication::applicationPid() || processAlive(pid))
            continue;
        RecoveryCandidate c;
        c.recoveryPath = fi.absoluteFilePath();
        c.metaPath = dir + QStringLiteral("/recovery-%1.meta.json").arg(pid);
        c.savedAt = fi.lastModified();
        QFile meta(c.metaPath);
        if (meta.open(QIODevice::ReadOnly)) {
            const QJsonObject o = QJsonDocument::fromJson(meta.readAll()).object();
            c.originalPath = o.value(QStringLiteral("original_path")).toString();
            const QDateTime at = QDateTime::fromString(o.value(QStringLiteral("saved_at")).toString(), Qt::ISODateWithMs);
            if (at.isValid())
                c.savedAt = at;
        }
        out.push_back(std::move(c));
    }
    std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.savedAt > b.savedAt; });
    return out;
}

void Autosave::remove(const RecoveryCandidate& candidate)
{
    QFile::remove(candidate.recoveryPath);
    QFile::remove(candidate.metaPath);
}

}  // namespace sp
