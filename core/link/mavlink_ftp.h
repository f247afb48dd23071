#pragma once

#include "link/mavlink_messages.h"
#include "link/mission_transfer.h"

#include <QString>

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <span>

// MAVLink FTP: the payload of FILE_TRANSFER_PROTOCOL and the upload sequence, as specified in the
// MAVLink developer guide, en/services/ftp.md (mavlink.io/en/services/ftp.html): "Payload Format",
// "OpCodes/Command", "NAK Error Information", "Timeouts/Resending", "Uploading a File"; and the CRC32
// of en/guide/crc.md.

namespace sp::mavlink::ftp {

/// FTP opcodes (ftp.md, "OpCodes/Command").
enum class Opcode : std::uint8_t {
    None = 0, TerminateSession = 1, ResetSessions = 2, ListDirectory = 3, OpenFileRO = 4, ReadFile = 5,
    CreateFile = 6, WriteFile = 7, RemoveFile = 8, CreateDirectory = 9, RemoveDirectory = 10, OpenFileWO = 11,
    TruncateFile = 12, Rename = 13, CalcFileCRC32 = 14, BurstReadFile = 15, Ack = 128, Nak = 129,
};

/// NAK error codes, in data[0] of a NAK (ftp.md, "NAK Error Information").
enum class ErrorCode : std::uint8_t {
    None = 0, Fail = 1, FailErrno = 2, InvalidDataSize = 3, InvalidSession = 4, NoSessionsAvailable = 5, Eof = 6,
    UnknownCommand = 7, FileExists = 8, FileProtected = 9, FileNotFound = 10,
};

/// "CreateFile".
[[nodiscard]] QString toString(Opcode op);
/// "FileProtected (File/directory is write protected)".
[[nodiscard]] QString toString(ErrorCode e);

inline constexpr std::size_t kPacketLen = 251;  ///< FILE_TRANSFER_PROTOCOL.payload
inline constexpr std::size_t kPacketHeaderLen = 12;
inline constexpr std::size_t kMaxData = kPacketLen - kPacketHeaderLen;  ///< 239 bytes per packet

/// One FTP packet (ftp.md, "Payload Format"): bytes 0-1 seq_number, 2 session, 3 opcode, 4 size,
/// 5 req_opcode, 6 burst_complete, 7 padding, 8-11 offset (little endian), 12.. data.
struct Packet {
    std::uint16_t seq = 0;
    std::uint8_t session = 0;
    Opcode opcode = Opcode::None;
    std::uint8_t size = 0;  ///< bytes used in data
    Opcode reqOpcode = Opcode::None;
    std::uint8_t burstComplete = 0;
    std::uint32_t offset = 0;
    std::array<std::uint8_t, kMaxData> data{};

    [[nodiscard]] std::array<std::uint8_t, kPacketLen> encode() const;
    [[nodiscard]] static Packet decode(std::span<const std::uint8_t, kPacketLen> bytes);
    /// Sets data to `bytes` (at most kMaxData) and size to their length.
    void setData(std::span<const std::uint8_t> bytes);
    friend bool operator==(const Packet&, const Packet&) = default;
};

/// MAVLink's CRC32 (crc.md): the reflected 0xEDB88320 polynomial of ISO 3309, but starting at 0
/// and without the final xor. Continue a running CRC by passing it as `crc`.
[[nodiscard]] std::uint32_t crc32(std::span<const std::uint8_t> bytes, std::uint32_t crc = 0);

/// Timeouts of the FTP client. ftp.md recommends 50 ms and 6 retries for a fast link; on a
/// 57600 baud radio one full FTP frame alone takes 46 ms, so the default here is 1000 ms.
struct FtpConfig {
    std::int64_t timeoutMs = 1000;
    int maxRetries = 5;
    std::uint8_t targetSystem = 1;
    std::uint8_t targetComponent = 1;
};

struct FtpResult {
    bool verified = false;  ///< every chunk acknowledged and the robot's CRC32 equals ours
    QString reason;         ///< one sentence either way
    int bytes = 0;
    int retries = 0;
    double seconds = 0.0;
    std::uint32_t crc = 0;  ///< CRC32 of the file sent
};

/// Uploads one file: CreateFile(path) -> session; WriteFile per 239-byte chunk at its offset;
/// CalcFileCRC32(path) compared with the local CRC32; TerminateSession. Each command is resent
/// with the same sequence number after timeoutMs, at most maxRetries times; a response counts only
/// if its seq is the command's + 1 and its req_opcode matches. A NAK fails the upload, naming the
/// command, the path and the error, and closes the session.
class FtpUploader {
public:
    FtpUploader(QString remotePath, Bytes content, FtpConfig config, SendFn send, NowFn now);

    void start();
    void handle(const Message& message, std::uint8_t sysid, std::uint8_t compid);
    void poll();
    void abort(const QString& reason);
    /// Ends it failed with "The upload was cancelled."; an open session is closed on the robot
    /// (TerminateSession, not waited for).
    void cancel();

    [[nodiscard]] bool finished() const { return result_.has_value(); }
    [[nodiscard]] const std::optional<FtpResult>& result() const { return result_; }
    /// Bytes acknowledged so far.
    [[nodiscard]] int bytesDone() const { return static_cast<int>(acked_); }

private:
    void sendCommand(Packet p);
    void resend();
    void onResponse(const Packet& p);
    void writeNext();
    void finish(bool verified, QString reason);

    QString path_;
    Bytes content_;
    FtpConfig config_;
    SendFn send_;
    NowFn now_;
    std::uint32_t crc_ = 0;

    Packet pending_;  // the command awaiting its response
    bool waiting_ = false;
    std::uint16_t nextSeq_ = 0;
    std::uint8_t session_ = 0;
    bool sessionOpen_ = false;
    std::size_t acked_ = 0;
    std::int64_t startMs_ = 0;
    std::int64_t deadlineMs_ = 0;
    int tries_ = 0;
    int retries_ = 0;
    std::optional<FtpResult> result_;
};

/// The robot side, with an in-memory file store: CreateFile, OpenFileWO, OpenFileRO, ReadFile,
/// WriteFile, CalcFileCRC32, RemoveFile, TerminateSession, ResetSessions; anything else is
/// NAKed UnknownCommand. A request repeating the last one's seq and opcode gets the last response
/// again without being executed a second time (ftp.md, "Timeouts/Resending").
class FtpServer {
public:
    struct Config {
        std::uint8_t systemId = 1;
        std::uint8_t componentId = 1;
        int maxSessions = 4;
    };

    FtpServer(Config config, SendFn send);
    /// Handles a FILE_TRANSFER_PROTOCOL for us; false for anything else.
    bool handle(const Message& message, std::uint8_t sysid, std::uint8_t compid);
    [[nodiscard]] const std::map<QString, Bytes>& files() const { return files_; }
    /// Open sessions are lost; files survive (they are on the robot's storage).
    void reboot();

private:
    Packet execute(const Packet& req);

    Config config_;
    SendFn send_;
    std::map<QString, Bytes> files_;
    struct Session {
        QString path;
        bool write = false;
    };
    std::map<std::uint8_t, Session> sessions_;
    std::uint8_t nextSession_ = 0;
    std::optional<Packet> lastRequest_;
    Packet lastResponse_;
};

}  // namespace sp::mavlink::ftp
