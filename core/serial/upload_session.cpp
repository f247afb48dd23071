#include "serial/upload_session.h"

#include <QCoreApplication>

namespace sp::mavlink {

UploadSession::UploadSession(MavlinkLink& link, std::vector<MissionItemInt> items, TransferConfig config,
                             std::optional<FtpUpload> ftp, QObject* parent)
    : QObject(parent), link_(link), config_(config), ftp_(std::move(ftp)), items_(static_cast<int>(items.size()))
{
    const auto send = [this](const Message& m) { link_.send(m); };
    const auto now = [this] { return nowMs(); };
    uploader_ = std::make_unique<MissionUploader>(std::move(items), config_, send, now);
    clock_.start();  // restarted by start(); valid before it for a cancel
    poll_.setInterval(10);
    connect(&poll_, &QTimer::timeout, this, &UploadSession::onPoll);
    connect(&link_, &MavlinkLink::messageReceived, this, &UploadSession::onMessage);
    connect(&link_, &MavlinkLink::portLost, this, &UploadSession::onPortLost);
}

UploadSession::~UploadSession() = default;

double UploadSession::budgetSeconds() const
{
    double s = MissionUploader::budgetSeconds(items_, config_);
    if (ftp_) {
        // Every command (create, each chunk, CRC, terminate) waiting out all its retries.
        const double commands = 3.0 + static_cast<double>((ftp_->content.size() + ftp::kMaxData - 1) / ftp::kMaxData);
        s += commands * (ftp_->config.maxRetries + 1.0) * static_cast<double>(ftp_->config.timeoutMs) / 1000.0;
    }
    return s;
}

void UploadSession::start()
{
    if (isFinished())
        return;  // cancelled before it started
    clock_.start();
    crcAtStart_ = link_.crcErrors();
    if (!link_.isOpen()) {
        TransferResult r;
        r.items = items_;
        r.reason = link_.lostReason().isEmpty()
                       ? QCoreApplication::translate("sp::RobotLink", "The serial port is not open.")
                       : link_.lostReason();
        finish(std::move(r));
        return;
    }
    uploader_->start();
    poll_.start();
    checkDone();
}

void UploadSession::cancel()
{
    if (isFinished())
        return;
    cancelled_ = true;
    if (ftpUploader_ && !ftpUploader_->finished())
        ftpUploader_->cancel();
    else if (uploader_->progress().phase == TransferPhase::NotStarted)
        uploader_->abort(QCoreApplication::translate("sp::RobotLink",
                                                     "The upload was cancelled."));  // nothing was sent to the robot
    else
        uploader_->cancel();
    checkDone();
}

void UploadSession::onMessage(const Message& m, std::uint8_t sysid, std::uint8_t compid)
{
    if (isFinished())
        return;
    if (ftpUploader_)
        ftpUploader_->handle(m, sysid, compid);
    else
        uploader_->handle(m, sysid, compid);
    checkDone();
}

void UploadSession::onPoll()
{
    if (isFinished())
        return;
    uploader_->setCrcErrors(link_.crcErrors() - crcAtStart_);
    if (ftpUploader_)
        ftpUploader_->poll();
    else
        uploader_->poll();
    checkDone();
}

void UploadSession::onPortLost(const QString& reason)
{
    if (isFinished())
        return;
    if (ftpUploader_)
        ftpUploader_->abort(reason);
    else
        uploader_->abort(reason);
    checkDone();
}

void UploadSession::checkDone()
{
    if (isFinished())
        return;
    if (!ftpUploader_) {
        const TransferProgress p = uploader_->progress();
        if (p.done != lastDone_ || p.phase != lastPhase_ || p.restarts != lastRestarts_) {
            lastDone_ = p.done;
            lastPhase_ = p.phase;
            lastRestarts_ = p.restarts;
            emit progress(p);
        }
        if (!uploader_->finished())
            return;
        missionResult_ = *uploader_->result();
        missionResult_->crcErrors = link_.crcErrors() - crcAtStart_;
        if (!missionResult_->verified || !ftp_) {
            finish(*missionResult_);
            return;
        }
        const auto send = [this](const Message& m) { link_.send(m); };
        const auto now = [this] { return nowMs(); };
        ftp::FtpConfig fc = ftp_->config;
        fc.targetSystem = config_.targetSystem;
        fc.targetComponent = config_.targetComponent;
        ftpUploader_ = std::make_unique<ftp::FtpUploader>(ftp_->remotePath, ftp_->content, fc, send, now);
        ftpUploader_->start();
        lastDone_ = -1;
    }
    const int done = ftpUploader_->bytesDone();
    if (done != lastDone_) {
        lastDone_ = done;
        emit fileProgress(done, static_cast<int>(ftp_->content.size()));
    }
    if (!ftpUploader_->finished())
        return;
    ftpResult_ = *ftpUploader_->result();
    TransferResult r = *missionResult_;
    r.retries += ftpResult_->retries;
    r.crcErrors = link_.crcErrors() - crcAtStart_;
    r.seconds = static_cast<double>(nowMs()) / 1000.0;
    if (ftpResult_->verified) {
        r.reason = QCoreApplication::translate(
                       "sp::RobotLink",
                       "%1 The mission file (%2 bytes) was written to %3 by MAVLink FTP and its CRC32 matches.")
                       .arg(r.reason)
                       .arg(ftpResult_->bytes)
                       .arg(ftp_->remotePath);
    } else if (cancelled_) {
        r.verified = false;
        r.reason = ftpResult_->reason;  // "The upload was cancelled.", as in the mission phase
    } else {
        r.verified = false;
        r.reason = QCoreApplication::translate("sp::RobotLink",
                                               "The mission was verified, but sending the mission file failed: %1")
                       .arg(ftpResult_->reason);
    }
    finish(std::move(r));
}

void UploadSession::finish(TransferResult result)
{
    poll_.stop();
    if (result.seconds <= 0.0)
        result.seconds = static_cast<double>(nowMs()) / 1000.0;
    result_ = std::move(result);
    emit finished(*result_);
}

}  // namespace sp::mavlink
