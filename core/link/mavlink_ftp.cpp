#include "link/mavlink_ftp.h"

#include <algorithm>
#include <cstring>

#include <QCoreApplication>

namespace sp::mavlink::ftp {

namespace {

QString pathOf(const Packet& p)
{
    const std::size_t n = std::min<std::size_t>(p.size, kMaxData);
    const auto* begin = reinterpret_cast<const char*>(p.data.data());
    const auto* end = std::find(begin, begin + n, '\0');
    return QString::fromUtf8(begin, static_cast<qsizetype>(end - begin));
}

Packet nak(const Packet& req, ErrorCode e)
{
    Packet r;
    r.session = req.session;
    r.opcode = Opcode::Nak;
    r.reqOpcode = req.opcode;
    r.size = 1;
    r.data[0] = static_cast<std::uint8_t>(e);
    return r;
}

Packet ack(const Packet& req)
{
    Packet r;
    r.session = req.session;
    r.opcode = Opcode::Ack;
    r.reqOpcode = req.opcode;
    r.offset = req.offset;
    return r;
}

FileTransferProtocol wrap(const Packet& p, std::uint8_t system, std::uint8_t component)
{
    FileTransferProtocol m;
    m.targetNetwork = 0;
    m.targetSystem = system;
    m.targetComponent = component;
    m.payload = p.encode();
    return m;
}

}  // namespace

QString toString(Opcode op)
{
    switch (op) {
    case Opcode::None: return QStringLiteral("None");
    case Opcode::TerminateSession: return QStringLiteral("TerminateSession");
    case Opcode::ResetSessions: return QStringLiteral("ResetSessions");
    case Opcode::ListDirectory: return QStringLiteral("ListDirectory");
    case Opcode::OpenFileRO: return QStringLiteral("OpenFileRO");
    case Opcode::ReadFile: return QStringLiteral("ReadFile");
    case Opcode::CreateFile: return QStringLiteral("CreateFile");
    case Opcode::WriteFile: return QStringLiteral("WriteFile");
    case Opcode::RemoveFile: return QStringLiteral("RemoveFile");
    case Opcode::CreateDirectory: return QStringLiteral("CreateDirectory");
    case Opcode::RemoveDirectory: return QStringLiteral("RemoveDirectory");
    case Opcode::OpenFileWO: return QStringLiteral("OpenFileWO");
    case Opcode::TruncateFile: return QStringLiteral("TruncateFile");
    case Opcode::Rename: return QStringLiteral("Rename");
    case Opcode::CalcFileCRC32: return QStringLiteral("CalcFileCRC32");
    case Opcode::BurstReadFile: return QStringLiteral("BurstReadFile");
    case Opcode::Ack: return QStringLiteral("ACK");
    case Opcode::Nak: return QStringLiteral("NAK");
    }
    return QCoreApplication::translate("sp::RobotLink", "opcode %1").arg(static_cast<int>(op));
}

QString toString(ErrorCode e)
{
    switch (e) {
        case ErrorCode::None:
            return QCoreApplication::translate("sp::RobotLink", "None (no error)");
        case ErrorCode::Fail:
            return QCoreApplication::translate("sp::RobotLink", "Fail (unknown failure)");
        case ErrorCode::FailErrno:
            return QCoreApplication::translate("sp::RobotLink", "FailErrno (a file-system error on the robot)");
        case ErrorCode::InvalidDataSize:
            return QCoreApplication::translate("sp::RobotLink", "InvalidDataSize (payload size is invalid)");
        case ErrorCode::InvalidSession:
            return QCoreApplication::translate("sp::RobotLink", "InvalidSession (session is not currently open)");
        case ErrorCode::NoSessionsAvailable:
            return QCoreApplication::translate("sp::RobotLink",
                                               "NoSessionsAvailable (all available sessions are already in use)");
        case ErrorCode::Eof:
            return QCoreApplication::translate("sp::RobotLink", "EOF (offset past end of file)");
        case ErrorCode::UnknownCommand:
            return QCoreApplication::translate("sp::RobotLink", "UnknownCommand (unknown command / opcode)");
        case ErrorCode::FileExists:
            return QCoreApplication::translate("sp::RobotLink", "FileExists (file/directory already exists)");
        case ErrorCode::FileProtected:
            return QCoreApplication::translate("sp::RobotLink", "FileProtected (file/directory is write protected)");
        case ErrorCode::FileNotFound:
            return QCoreApplication::translate("sp::RobotLink", "FileNotFound (file/directory not found)");
    }
    return QCoreApplication::translate("sp::RobotLink", "error %1").arg(static_cast<int>(e));
}

std::array<std::uint8_t, kPacketLen> Packet::encode() const
{
    std::array<std::uint8_t, kPacketLen> b{};
    b[0] = static_cast<std::uint8_t>(seq & 0xFF);
    b[1] = static_cast<std::uint8_t>(seq >> 8);
    b[2] = session;
    b[3] = static_cast<std::uint8_t>(opcode);
    b[4] = size;
    b[5] = static_cast<std::uint8_t>(reqOpcode);
    b[6] = burstComplete;
    b[7] = 0;  // padding
    for (int i = 0; i < 4; ++i)
        b[static_cast<std::size_t>(8 + i)] = static_cast<std::uint8_t>((offset >> (8 * i)) & 0xFF);
    std::copy(data.begin(), data.end(), b.begin() + kPacketHeaderLen);
    return b;
}

Packet Packet::decode(std::span<const std::uint8_t, kPacketLen> b)
{
    Packet p;
    p.seq = static_cast<std::uint16_t>(b[0] | (b[1] << 8));
    p.session = b[2];
    p.opcode = static_cast<Opcode>(b[3]);
    p.size = b[4];
    p.reqOpcode = static_cast<Opcode>(b[5]);
    p.burstComplete = b[6];
    p.offset = static_cast<std::uint32_t>(b[8]) | (static_cast<std::uint32_t>(b[9]) << 8)
        | (static_cast<std::uint32_t>(b[10]) << 16) | (static_cast<std::uint32_t>(b[11]) << 24);
    std::copy(b.begin() + kPacketHeaderLen, b.end(), p.data.begin());
    return p;
}

void Packet::setData(std::span<const std::uint8_t> bytes)
{
    const std::size_t n = std::min(bytes.size(), kMaxData);
    data.fill(0);
    std::copy_n(bytes.begin(), n, data.begin());
    size = static_cast<std::uint8_t>(n);
}

std::uint32_t crc32(std::span<const std::uint8_t> bytes, std::uint32_t crc)
{
    for (std::uint8_t b : bytes) {
        crc ^= b;
        for (int k = 0; k < 8; ++k)
            crc = (crc & 1U) ? (crc >> 1) ^ 0xEDB88320U : crc >> 1;
    }
    return crc;
}

// --- client -----------------------------------------------------------------------------------------

FtpUploader::FtpUploader(QString remotePath, Bytes content, FtpConfig config, SendFn send, NowFn now)
    : path_(std::move(remotePath)), content_(std::move(content)), config_(config), send_(std::move(send)),
      now_(std::move(now))
{
    crc_ = crc32(content_);
}

void FtpUploader::finish(bool verified, QString reason)
{
    if (result_)
        return;
    FtpResult r;
    r.verified = verified;
    r.reason = std::move(reason);
    r.bytes = static_cast<int>(content_.size());
    r.retries = retries_;
    r.seconds = static_cast<double>(now_() - startMs_) / 1000.0;
    r.crc = crc_;
    result_ = r;
    waiting_ = false;
}

void FtpUploader::sendCommand(Packet p)
{
    p.seq = nextSeq_++;
    pending_ = p;
    waiting_ = true;
    tries_ = 0;
    deadlineMs_ = now_() + config_.timeoutMs;
    send_(wrap(p, config_.targetSystem, config_.targetComponent));
}

void FtpUploader::resend()
{
    deadlineMs_ = now_() + config_.timeoutMs;
    send_(wrap(pending_, config_.targetSystem, config_.targetComponent));
}

void FtpUploader::start()
{
    if (waiting_ || result_)
        return;
    startMs_ = now_();
    const QByteArray utf8 = path_.toUtf8();
    if (utf8.isEmpty() || static_cast<std::size_t>(utf8.size()) > kMaxData) {
        finish(false,
               QCoreApplication::translate("sp::RobotLink", "The path on the robot must be 1 to %1 bytes long, not %2.")
                   .arg(kMaxData)
                   .arg(utf8.size()));
        return;
    }
    Packet p;
    p.opcode = Opcode::CreateFile;
    p.setData(std::span(reinterpret_cast<const std::uint8_t*>(utf8.constData()), static_cast<std::size_t>(utf8.size())));
    sendCommand(p);
}

void FtpUploader::abort(const QString& reason)
{
    if (!waiting_ && !result_)
        startMs_ = now_();
    finish(false, reason);
}

void FtpUploader::cancel()
{
    if (result_)
        return;
    const bool open = sessionOpen_;
    abort(QCoreApplication::translate("sp::RobotLink", "The upload was cancelled."));
    if (open) {
        Packet t;
        t.opcode = Opcode::TerminateSession;
        t.session = session_;
        t.seq = nextSeq_++;
        sessionOpen_ = false;
        send_(wrap(t, config_.targetSystem, config_.targetComponent));
    }
}

void FtpUploader::writeNext()
{
    if (acked_ >= content_.size()) {
        const QByteArray utf8 = path_.toUtf8();
        Packet p;
        p.opcode = Opcode::CalcFileCRC32;
        p.setData(std::span(reinterpret_cast<const std::uint8_t*>(utf8.constData()), static_cast<std::size_t>(utf8.size())));
        sendCommand(p);
        return;
    }
    Packet p;
    p.opcode = Opcode::WriteFile;
    p.session = session_;
    p.offset = static_cast<std::uint32_t>(acked_);
    const std::size_t n = std::min(kMaxData, content_.size() - acked_);
    p.setData(std::span<const std::uint8_t>(content_).subspan(acked_, n));
    sendCommand(p);
}

void FtpUploader::handle(const Message& message, std::uint8_t sysid, std::uint8_t /*compid*/)
{
    if (!waiting_ || result_ || sysid != config_.targetSystem)
        return;
    const auto* m = std::get_if<FileTransferProtocol>(&message);
    if (m == nullptr)
        return;
    const Packet p = Packet::decode(m->payload);
    if (p.seq != static_cast<std::uint16_t>(pending_.seq + 1) || p.reqOpcode != pending_.opcode)
        return;  // a late answer to an earlier command, or not an answer
    if (p.opcode != Opcode::Ack && p.opcode != Opcode::Nak)
        return;
    onResponse(p);
}

void FtpUploader::onResponse(const Packet& p)
{
    waiting_ = false;
    const Opcode op = pending_.opcode;
    if (p.opcode == Opcode::Nak) {
        if (op == Opcode::TerminateSession) {
            finish(true, QCoreApplication::translate(
                             "sp::RobotLink",
                             "%1 (%2 bytes) is on the robot with CRC32 0x%3, checked; closing the session "
                             "was refused.")
                             .arg(path_)
                             .arg(content_.size())
                             .arg(crc_, 8, 16, QLatin1Char('0')));
            return;
        }
        const auto error = static_cast<ErrorCode>(p.data[0]);
        const bool open = sessionOpen_;
        finish(false, QCoreApplication::translate("sp::RobotLink", "The robot refused %1 for %2 at byte %3: %4.")
                          .arg(toString(op), path_)
                          .arg(pending_.offset)
                          .arg(toString(error)));
        if (open) {
            Packet t;
            t.opcode = Opcode::TerminateSession;
            t.session = session_;
            t.seq = nextSeq_++;
            send_(wrap(t, config_.targetSystem, config_.targetComponent));
        }
        return;
    }
    switch (op) {
    case Opcode::CreateFile:
        session_ = p.session;
        sessionOpen_ = true;
        writeNext();
        break;
    case Opcode::WriteFile:
        acked_ += pending_.size;
        writeNext();
        break;
    case Opcode::CalcFileCRC32: {
        const std::uint32_t theirs = static_cast<std::uint32_t>(p.data[0]) | (static_cast<std::uint32_t>(p.data[1]) << 8)
            | (static_cast<std::uint32_t>(p.data[2]) << 16) | (static_cast<std::uint32_t>(p.data[3]) << 24);
        if (p.size != 4 || theirs != crc_) {
            finish(false, QCoreApplication::translate("sp::RobotLink",
                                                      "The robot's copy of %1 has CRC32 0x%2, the file sent has 0x%3.")
                              .arg(path_)
                              .arg(theirs, 8, 16, QLatin1Char('0'))
                              .arg(crc_, 8, 16, QLatin1Char('0')));
            return;
        }
        Packet t;
        t.opcode = Opcode::TerminateSession;
        t.session = session_;
        sendCommand(t);
        break;
    }
    case Opcode::TerminateSession:
        sessionOpen_ = false;
        finish(true,
               QCoreApplication::translate("sp::RobotLink", "%1 (%2 bytes) is on the robot with CRC32 0x%3, checked.")
                   .arg(path_)
                   .arg(content_.size())
                   .arg(crc_, 8, 16, QLatin1Char('0')));
        break;
    default: break;
    }
}

void FtpUploader::poll()
{
    if (!waiting_ || result_ || now_() < deadlineMs_)
        return;
    if (tries_ >= config_.maxRetries) {
        if (pending_.opcode == Opcode::TerminateSession) {
            // ftp.md: the client may ignore a lost TerminateSession answer; the file is checked.
            finish(true, QCoreApplication::translate(
                             "sp::RobotLink",
                             "%1 (%2 bytes) is on the robot with CRC32 0x%3, checked; the robot did not "
                             "confirm closing the session.")
                             .arg(path_)
                             .arg(content_.size())
                             .arg(crc_, 8, 16, QLatin1Char('0')));
            return;
        }
        finish(false, QCoreApplication::translate(
                          "sp::RobotLink", "The robot did not answer %1 for %2 at byte %3: %4 tries, %5 ms apart.")
                          .arg(toString(pending_.opcode), path_)
                          .arg(pending_.offset)
                          .arg(config_.maxRetries + 1)
                          .arg(config_.timeoutMs));
        return;
    }
    ++tries_;
    ++retries_;
    resend();
}

// --- server -----------------------------------------------------------------------------------------

FtpServer::FtpServer(Config config, SendFn send) : config_(config), send_(std::move(send)) {}

void FtpServer::reboot()
{
    sessions_.clear();
    lastRequest_.reset();
}

bool FtpServer::handle(const Message& message, std::uint8_t sysid, std::uint8_t compid)
{
    const auto* m = std::get_if<FileTransferProtocol>(&message);
    if (m == nullptr || (m->targetSystem != config_.systemId && m->targetSystem != 0)
        || (m->targetComponent != config_.componentId && m->targetComponent != 0))
        return false;
    const Packet req = Packet::decode(m->payload);
    if (req.opcode == Opcode::Ack || req.opcode == Opcode::Nak)
        return true;
    Packet resp;
    if (lastRequest_ && lastRequest_->seq == req.seq && lastRequest_->opcode == req.opcode) {
        resp = lastResponse_;  // our answer was lost: the same answer, not a second execution
    } else {
        resp = execute(req);
        resp.seq = static_cast<std::uint16_t>(req.seq + 1);
        lastRequest_ = req;
        lastResponse_ = resp;
    }
    send_(wrap(resp, sysid, compid));
    return true;
}

Packet FtpServer::execute(const Packet& req)
{
    if (req.size > kMaxData)
        return nak(req, ErrorCode::InvalidDataSize);
    switch (req.opcode) {
    case Opcode::None: return ack(req);
    case Opcode::CreateFile:
    case Opcode::OpenFileWO:
    case Opcode::OpenFileRO: {
        const QString path = pathOf(req);
        if (path.isEmpty())
            return nak(req, ErrorCode::Fail);
        if (req.opcode == Opcode::OpenFileRO && !files_.contains(path))
            return nak(req, ErrorCode::FileNotFound);
        if (static_cast<int>(sessions_.size()) >= config_.maxSessions)
            return nak(req, ErrorCode::NoSessionsAvailable);
        if (req.opcode == Opcode::CreateFile)
            files_[path].clear();  // O_CREAT | O_TRUNC
        else if (req.opcode == Opcode::OpenFileWO)
            files_[path];
        while (sessions_.contains(nextSession_))
            ++nextSession_;
        const std::uint8_t id = nextSession_++;
        sessions_[id] = Session{path, req.opcode != Opcode::OpenFileRO};
        Packet r = ack(req);
        r.session = id;
        if (req.opcode == Opcode::OpenFileRO) {
            const auto len = static_cast<std::uint32_t>(files_[path].size());
            const std::array<std::uint8_t, 4> b = {static_cast<std::uint8_t>(len), static_cast<std::uint8_t>(len >> 8),
                                                   static_cast<std::uint8_t>(len >> 16), static_cast<std::uint8_t>(len >> 24)};
            r.setData(b);
        }
        return r;
    }
    case Opcode::WriteFile:
    case Opcode::ReadFile: {
        const auto s = sessions_.find(req.session);
        if (s == sessions_.end())
            return nak(req, ErrorCode::InvalidSession);
        Bytes& file = files_[s->second.path];
        if (req.opcode == Opcode::WriteFile) {
            if (!s->second.write)
                return nak(req, ErrorCode::FileProtected);
            const std::size_t end = static_cast<std::size_t>(req.offset) + req.size;
            if (end > (1U << 24))
                return nak(req, ErrorCode::InvalidDataSize);
            if (file.size() < end)
                file.resize(end, 0);
            std::copy_n(req.data.begin(), req.size, file.begin() + static_cast<std::ptrdiff_t>(req.offset));
            return ack(req);
        }
        if (req.offset >= file.size())
            return nak(req, ErrorCode::Eof);
        Packet r = ack(req);
        const std::size_t n = std::min<std::size_t>({req.size == 0 ? kMaxData : req.size, kMaxData, file.size() - req.offset});
        r.setData(std::span<const std::uint8_t>(file).subspan(req.offset, n));
        return r;
    }
    case Opcode::CalcFileCRC32: {
        const auto f = files_.find(pathOf(req));
        if (f == files_.end())
            return nak(req, ErrorCode::FileNotFound);
        const std::uint32_t c = crc32(f->second);
        Packet r = ack(req);
        const std::array<std::uint8_t, 4> b = {static_cast<std::uint8_t>(c), static_cast<std::uint8_t>(c >> 8),
                                               static_cast<std::uint8_t>(c >> 16), static_cast<std::uint8_t>(c >> 24)};
        r.setData(b);
        return r;
    }
    case Opcode::RemoveFile:
        if (files_.erase(pathOf(req)) == 0)
            return nak(req, ErrorCode::FileNotFound);
        return ack(req);
    case Opcode::TerminateSession:
        if (sessions_.erase(req.session) == 0)
            return nak(req, ErrorCode::InvalidSession);
        return ack(req);
    case Opcode::ResetSessions:
        sessions_.clear();
        return ack(req);
    default: return nak(req, ErrorCode::UnknownCommand);
    }
}

}  // namespace sp::mavlink::ftp
