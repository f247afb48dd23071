#pragma once

#include "link/mavlink_ftp.h"
#include "link/mission_transfer.h"
#include "serial/mavlink_link.h"

#include <QElapsedTimer>
#include <QObject>
#include <QString>
#include <QTimer>

#include <memory>
#include <optional>
#include <vector>

namespace sp::mavlink {

/// Where StripPilot puts the mission file on the robot (a robot that runs StripPilot's own
/// controller reads the exact spline from it); the CLI's `upload --ftp` and the Robot menu use it.
inline constexpr const char* kMissionFtpPath = "/strippilot/mission.json";

/// A file to send by MAVLink FTP after the mission has been verified.
struct FtpUpload {
    QString remotePath;  ///< e.g. kMissionFtpPath
    Bytes content;
    ftp::FtpConfig config;
};

/// One mission upload over a MavlinkLink: drives MissionUploader (and then, if asked, an
/// FtpUploader for the mission file) with a QElapsedTimer clock, polling every 10 ms. It ends
/// exactly once, with finished(): verified, or failed with a reason. A lost port ends it failed at
/// once; the uploader's own budget (MissionUploader::budgetSeconds, plus the FTP retries) bounds
/// everything else, so it never hangs.
class UploadSession : public QObject {
    Q_OBJECT
public:
    UploadSession(MavlinkLink& link, std::vector<MissionItemInt> items, TransferConfig config,
                  std::optional<FtpUpload> ftp = std::nullopt, QObject* parent = nullptr);
    ~UploadSession() override;

    /// Starts the transfer (the link must be open; if it is not, the session fails at once).
    void start();
    /// Ends it failed with "The upload was cancelled.", in either phase: the robot is told, as the
    /// protocols ask (MISSION_ACK MAV_MISSION_OPERATION_CANCELLED; FTP TerminateSession). Before
    /// start() nothing is sent. finished() is emitted once, from inside this call.
    void cancel();

    [[nodiscard]] bool isFinished() const { return result_.has_value(); }
    /// The mission transfer's result, with the FTP outcome folded in (failed if the FTP failed).
    [[nodiscard]] const std::optional<TransferResult>& result() const { return result_; }
    [[nodiscard]] const std::optional<ftp::FtpResult>& ftpResult() const { return ftpResult_; }
    /// Longest the session can take, s: the mission budget plus, with FTP, its retries.
    [[nodiscard]] double budgetSeconds() const;

signals:
    /// The mission transfer's phase, item count and restarts, at every change.
    void progress(const sp::mavlink::TransferProgress& progress);
    /// The mission file's bytes acknowledged by the robot (FTP), at every change.
    void fileProgress(int bytesDone, int bytesTotal);
    void finished(const sp::mavlink::TransferResult& result);

private:
    void onMessage(const Message& m, std::uint8_t sysid, std::uint8_t compid);
    void onPoll();
    void onPortLost(const QString& reason);
    void checkDone();
    void finish(TransferResult result);
    [[nodiscard]] std::int64_t nowMs() const { return clock_.elapsed(); }

    MavlinkLink& link_;
    TransferConfig config_;
    std::optional<FtpUpload> ftp_;
    int items_ = 0;
    QElapsedTimer clock_;
    QTimer poll_;
    std::unique_ptr<MissionUploader> uploader_;
    std::unique_ptr<ftp::FtpUploader> ftpUploader_;
    std::optional<TransferResult> missionResult_;
    std::optional<TransferResult> result_;
    std::optional<ftp::FtpResult> ftpResult_;
    int crcAtStart_ = 0;
    bool cancelled_ = false;
    int lastDone_ = -1;
    TransferPhase lastPhase_ = TransferPhase::NotStarted;
    int lastRestarts_ = 0;
};

}  // namespace sp::mavlink
