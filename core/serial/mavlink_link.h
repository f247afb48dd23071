#pragma once

#include "common/error.h"
#include "link/mavlink_messages.h"
#include "link/mavlink_parser.h"

#include <QObject>
#include <QSerialPort>
#include <QString>
#include <QTimer>

#include <cstdint>
#include <functional>
#include <vector>

namespace sp::mavlink {

/// A serial port as QSerialPortInfo lists it.
struct SerialPortInfo {
    QString name;            ///< "ttyUSB0"
    QString systemLocation;  ///< "/dev/ttyUSB0", what open() takes
    QString description;
    QString manufacturer;
    QString serialNumber;
};

/// The ports the system reports (QSerialPortInfo::availablePorts), by name. Pseudo-terminals
/// (socat pairs) are not listed; open them by path.
[[nodiscard]] std::vector<SerialPortInfo> availableSerialPorts();
/// Baud rates offered by a port picker: 57600 (SiK telemetry radios) and 115200 (USB) first.
[[nodiscard]] std::vector<std::int32_t> commonBaudRates();

/// MAVLink 2 over a QSerialPort: frames outgoing messages with its system and component ids, feeds
/// whatever arrives to a MavlinkParser and emits every message it can decode. Non-blocking: reads
/// are driven by readyRead, writes are queued by QSerialPort. A port that goes away (cable pulled,
/// pty closed) is reported once by portLost() and the port is closed: QSerialPort's
/// ResourceError, a failed read or write, or the device node disappearing (checked every 200 ms,
/// because a vanished USB adapter does not always produce a read error first).
class MavlinkLink : public QObject {
    Q_OBJECT
public:
    explicit MavlinkLink(QObject* parent = nullptr);
    ~MavlinkLink() override;

    /// Defaults: 255/190, a ground station (MAV_COMP_ID_MISSIONPLANNER).
    void setSystemId(std::uint8_t id) { encoder_.setSystemId(id); }
    void setComponentId(std::uint8_t id) { encoder_.setComponentId(id); }
    [[nodiscard]] std::uint8_t systemId() const { return encoder_.systemId(); }
    [[nodiscard]] std::uint8_t componentId() const { return encoder_.componentId(); }

    /// Opens `port` (a system location such as /dev/ttyUSB0, or a name such as ttyUSB0) at
    /// `baud`, 8N1 without flow control. The error names the port, the baud and why.
    [[nodiscard]] Expected<void> open(const QString& port, std::int32_t baud);
    void close();
    [[nodiscard]] bool isOpen() const;
    [[nodiscard]] QString portName() const { return portPath_; }
    [[nodiscard]] std::int32_t baudRate() const { return baud_; }
    /// Changes the baud rate of the open port (or of the next open()).
    [[nodiscard]] Expected<void> setBaudRate(std::int32_t baud);

    /// Frames `m` and writes it.
    void send(const Message& m);
    /// The frame send() would write for `m` (next sequence number); for callers that tamper with
    /// or delay frames (the emulator's faults) before writeBytes().
    [[nodiscard]] Bytes frame(const Message& m) { return encodeMessage(encoder_, m); }
    /// Writes raw bytes.
    void writeBytes(const Bytes& bytes);
    /// Blocks until QSerialPort has written what it still holds, at most `timeoutMs`; for a program
    /// that ends right after its last message (a cancel's MISSION_ACK), which close() would drop.
    /// True when nothing is left to write.
    bool flush(int timeoutMs = 500);
    /// Called on every chunk read, before the parser sees it (the emulator's inbound faults).
    void setInboundFilter(std::function<void(QByteArray&)> filter) { inboundFilter_ = std::move(filter); }

    [[nodiscard]] const ParserStats& parserStats() const { return parser_.stats(); }
    [[nodiscard]] int crcErrors() const { return static_cast<int>(parser_.stats().crcErrors); }
    [[nodiscard]] std::uint64_t framesSent() const { return framesSent_; }
    /// Why the port was lost, empty while it is fine.
    [[nodiscard]] QString lostReason() const { return lostReason_; }

signals:
    void messageReceived(const sp::mavlink::Message& message, std::uint8_t sysid, std::uint8_t compid);
    /// The port went away; `reason` is one sentence naming the port. The port is closed.
    void portLost(const QString& reason);

private:
    void onReadyRead();
    void onError(QSerialPort::SerialPortError error);
    void checkNode();
    void lose(const QString& why);

    QSerialPort port_;
    QTimer nodeCheck_;
    QString portPath_;
    std::int32_t baud_ = 115200;
    FrameEncoder encoder_;
    MavlinkParser parser_;
    std::function<void(QByteArray&)> inboundFilter_;
    std::uint64_t framesSent_ = 0;
    QString lostReason_;
};

}  // namespace sp::mavlink
