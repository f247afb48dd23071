#include "serial/mavlink_link.h"

#include <QCoreApplication>
#include <QDeadlineTimer>
#include <QFileInfo>
#include <QSerialPortInfo>

#include <algorithm>
#include <tuple>

#include <span>

namespace sp::mavlink {

std::vector<SerialPortInfo> availableSerialPorts()
{
    std::vector<SerialPortInfo> out;
    for (const QSerialPortInfo& p : QSerialPortInfo::availablePorts())
        out.push_back({p.portName(), p.systemLocation(), p.description(), p.manufacturer(), p.serialNumber()});
    std::sort(out.begin(), out.end(), [](const SerialPortInfo& a, const SerialPortInfo& b) { return a.name < b.name; });
    return out;
}

std::vector<std::int32_t> commonBaudRates()
{
    return {57600, 115200, 9600, 19200, 38400, 230400, 460800, 921600};
}

MavlinkLink::MavlinkLink(QObject* parent) : QObject(parent)
{
    connect(&port_, &QSerialPort::readyRead, this, &MavlinkLink::onReadyRead);
    connect(&port_, &QSerialPort::errorOccurred, this, &MavlinkLink::onError);
    nodeCheck_.setInterval(200);
    connect(&nodeCheck_, &QTimer::timeout, this, &MavlinkLink::checkNode);
}

MavlinkLink::~MavlinkLink() = default;

Expected<void> MavlinkLink::open(const QString& port, std::int32_t baud)
{
    close();
    lostReason_.clear();
    parser_.reset();
    // QSerialPort reads a bare name as /dev/NAME; a path that exists from here (a pty link in the
    // current directory) is taken as that path.
    const QFileInfo local(port);
    if (port.startsWith(QLatin1Char('/')))
        portPath_ = port;
    else if (local.exists())
        portPath_ = local.absoluteFilePath();
    else
        portPath_ = QStringLiteral("/dev/") + port;
    port_.setPortName(portPath_);
    baud_ = baud;
    if (!port_.open(QIODevice::ReadWrite))
        return fail(Error::Kind::Io,
                    QCoreApplication::translate("sp::RobotLink", "Could not open the serial port %1: %2.")
                        .arg(portPath_, port_.errorString()));
    if (!port_.setBaudRate(baud) || !port_.setDataBits(QSerialPort::Data8) || !port_.setParity(QSerialPort::NoParity)
        || !port_.setStopBits(QSerialPort::OneStop) || !port_.setFlowControl(QSerialPort::NoFlowControl)) {
        const QString why = port_.errorString();
        port_.close();
        return fail(Error::Kind::Io, QCoreApplication::translate(
                                         "sp::RobotLink", "Could not set %1 baud, 8N1 on the serial port %2: %3.")
                                         .arg(baud)
                                         .arg(portPath_, why));
    }
    nodeCheck_.start();
    return {};
}

void MavlinkLink::close()
{
    nodeCheck_.stop();
    if (port_.isOpen())
        port_.close();
}

bool MavlinkLink::isOpen() const
{
    return port_.isOpen();
}

Expected<void> MavlinkLink::setBaudRate(std::int32_t baud)
{
    baud_ = baud;
    if (port_.isOpen() && !port_.setBaudRate(baud))
        return fail(Error::Kind::Io,
                    QCoreApplication::translate("sp::RobotLink", "Could not set %1 baud on the serial port %2: %3.")
                        .arg(baud)
                        .arg(portPath_, port_.errorString()));
    return {};
}

void MavlinkLink::send(const Message& m)
{
    writeBytes(frame(m));
}

void MavlinkLink::writeBytes(const Bytes& bytes)
{
    if (!port_.isOpen())
        return;
    const qint64 n = port_.write(reinterpret_cast<const char*>(bytes.data()), static_cast<qint64>(bytes.size()));
    if (n != static_cast<qint64>(bytes.size())) {
        lose(QCoreApplication::translate("sp::RobotLink", "writing to it failed (%1)").arg(port_.errorString()));
        return;
    }
    ++framesSent_;
}

bool MavlinkLink::flush(int timeoutMs)
{
    if (!port_.isOpen())
        return false;
    const QDeadlineTimer deadline(timeoutMs);
    while (port_.bytesToWrite() > 0 && !deadline.hasExpired())
        if (!port_.waitForBytesWritten(static_cast<int>(std::max<qint64>(1, deadline.remainingTime()))))
            break;
    return port_.bytesToWrite() == 0;
}

void MavlinkLink::onReadyRead()
{
    QByteArray chunk = port_.readAll();
    if (chunk.isEmpty())
        return;
    if (inboundFilter_)
        inboundFilter_(chunk);
    const std::span<const std::uint8_t> bytes(reinterpret_cast<const std::uint8_t*>(chunk.constData()),
                                              static_cast<std::size_t>(chunk.size()));
    // The parser calls back synchronously; a handler may close the link, so decode first, then emit.
    std::vector<std::tuple<Message, std::uint8_t, std::uint8_t>> received;
    parser_.feed(bytes, [&](const Frame& f) {
        if (auto m = decodeMessage(f))
            received.emplace_back(std::move(*m), f.sysid, f.compid);
    });
    for (const auto& [m, sysid, compid] : received)
        emit messageReceived(m, sysid, compid);
}

void MavlinkLink::onError(QSerialPort::SerialPortError error)
{
    switch (error) {
    case QSerialPort::NoError:
    case QSerialPort::TimeoutError:  // only from the blocking waitFor* calls, which we do not use
        return;
    case QSerialPort::ResourceError:
        lose(QCoreApplication::translate("sp::RobotLink", "it disappeared (%1)").arg(port_.errorString()));
        return;
    case QSerialPort::ReadError:
        lose(QCoreApplication::translate("sp::RobotLink", "reading from it failed (%1)").arg(port_.errorString()));
        return;
    case QSerialPort::WriteError:
        lose(QCoreApplication::translate("sp::RobotLink", "writing to it failed (%1)").arg(port_.errorString()));
        return;
    default:
        if (port_.isOpen())
            lose(QCoreApplication::translate("sp::RobotLink", "it reported an error (%1)").arg(port_.errorString()));
        return;
    }
}

void MavlinkLink::checkNode()
{
    if (port_.isOpen() && !QFileInfo::exists(portPath_))
        lose(QCoreApplication::translate("sp::RobotLink", "its device node is gone"));
}

void MavlinkLink::lose(const QString& why)
{
    if (!lostReason_.isEmpty())
        return;
    lostReason_ = QCoreApplication::translate("sp::RobotLink", "The serial port %1 was lost: %2.").arg(portPath_, why);
    close();
    emit portLost(lostReason_);
}

}  // namespace sp::mavlink
