#include "connect_dialog.h"

#include "serial/mavlink_link.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QIntValidator>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSettings>
#include <QSpinBox>
#include <QStyle>
#include <QToolButton>
#include <QVBoxLayout>

namespace sp {

namespace {

const QString kPortKey = QStringLiteral("robot/port");
const QString kBaudKey = QStringLiteral("robot/baud");
const QString kSysidKey = QStringLiteral("robot/systemId");

}  // namespace

ConnectDialog::ConnectDialog(QWidget* parent) : QDialog(parent)
{
    setWindowTitle(tr("Connect to robot"));
    auto* layout = new QVBoxLayout(this);
    auto* intro = new QLabel(tr("StripPilot talks to the robot in MAVLink 2 over a serial port: a USB autopilot, "
                                "a USB-serial adapter or a telemetry radio."),
                             this);
    intro->setWordWrap(true);
    layout->addWidget(intro);

    auto* form = new QFormLayout;
    port_ = new QComboBox(this);
    port_->setEditable(true);
    port_->setInsertPolicy(QComboBox::NoInsert);
    port_->setMinimumContentsLength(24);
    port_->setToolTip(tr("The robot's serial port. Pick one the system lists, or type a path: "
                         "/dev/ttyUSB0, /dev/ttyACM0, or a pseudo-terminal such as /tmp/robot (socat)."));
    port_->lineEdit()->setPlaceholderText(tr("/dev/ttyUSB0 or a path"));
    refresh_ = new QToolButton(this);
    refresh_->setIcon(QIcon::fromTheme(QStringLiteral("view-refresh"), style()->standardIcon(QStyle::SP_BrowserReload)));
    refresh_->setToolTip(tr("List the serial ports again (after plugging in an adapter)"));
    connect(refresh_, &QToolButton::clicked, this, &ConnectDialog::refreshPorts);
    auto* portRow = new QHBoxLayout;
    portRow->addWidget(port_, 1);
    portRow->addWidget(refresh_);
    auto* portLabel = new QLabel(tr("&Port:"), this);
    portLabel->setBuddy(port_);
    form->addRow(portLabel, portRow);
    portInfo_ = new QLabel(this);
    portInfo_->setWordWrap(true);
    form->addRow(QString(), portInfo_);

    baud_ = new QComboBox(this);
    baud_->setEditable(true);
    baud_->setInsertPolicy(QComboBox::NoInsert);
    baud_->setValidator(new QIntValidator(1, 100000000, baud_));
    for (const std::int32_t b : mavlink::commonBaudRates())
        baud_->addItem(QString::number(b), b);
    baud_->setToolTip(tr("Serial speed, bits per second (baud). 57600 for SiK telemetry radios, 115200 for USB; "
                         "it must match the robot's serial port setting."));
    form->addRow(tr("&Baud rate:"), baud_);

    sysid_ = new QSpinBox(this);
    sysid_->setRange(1, 255);
    sysid_->setToolTip(tr("Our MAVLink system id, 1 to 255 (ground stations usually use 255). Two ground "
                          "stations on one link need different ids."));
    form->addRow(tr("Our &system id:"), sysid_);
    layout->addLayout(form);

    buttons_ = new QDialogButtonBox(QDialogButtonBox::Cancel, this);
    connectButton_ = buttons_->addButton(tr("&Connect"), QDialogButtonBox::AcceptRole);
    connectButton_->setToolTip(tr("Open the port and wait for the robot's heartbeat"));
    connectButton_->setDefault(true);
    connect(buttons_, &QDialogButtonBox::accepted, this, &ConnectDialog::accept);
    connect(buttons_, &QDialogButtonBox::rejected, this, &ConnectDialog::reject);
    layout->addWidget(buttons_);

    connect(port_, &QComboBox::currentTextChanged, this, &ConnectDialog::updateState);
    connect(baud_, &QComboBox::currentTextChanged, this, &ConnectDialog::updateState);

    const QSettings s;
    refreshPorts();
    const QString lastPort = s.value(kPortKey).toString();
    if (!lastPort.isEmpty())
        setPort(lastPort);
    setBaud(s.value(kBaudKey, 115200).toInt());
    setSystemId(s.value(kSysidKey, 255).toInt());
    updateState();
}

QString ConnectDialog::port() const
{
    // A listed port shows its description; what open() takes is in the item data.
    const int i = port_->findText(port_->currentText());
    if (i >= 0 && port_->itemData(i).isValid())
        return port_->itemData(i).toString();
    return port_->currentText().trimmed();
}

std::int32_t ConnectDialog::baud() const
{
    bool ok = false;
    const int b = baud_->currentText().trimmed().toInt(&ok);
    return ok && b > 0 ? b : 0;
}

std::uint8_t ConnectDialog::systemId() const
{
    return static_cast<std::uint8_t>(sysid_->value());
}

void ConnectDialog::setPort(const QString& port)
{
    for (int i = 0; i < port_->count(); ++i) {
        if (port_->itemData(i).toString() == port) {
            port_->setCurrentIndex(i);
            return;
        }
    }
    port_->setEditText(port);
}

void ConnectDialog::setBaud(std::int32_t baud)
{
    baud_->setEditText(QString::number(baud));
}

void ConnectDialog::setSystemId(int id)
{
    sysid_->setValue(id);
}

void ConnectDialog::refreshPorts()
{
    const QString keep = port();
    port_->clear();
    const auto ports = mavlink::availableSerialPorts();
    for (const auto& p : ports) {
        QString label = p.systemLocation;
        if (!p.description.isEmpty())
            label += QStringLiteral(" — ") + p.description;
        port_->addItem(label, p.systemLocation);
        port_->setItemData(port_->count() - 1,
                           tr("%1\nmanufacturer: %2\nserial number: %3")
                               .arg(p.systemLocation, p.manufacturer.isEmpty() ? tr("unknown") : p.manufacturer,
                                    p.serialNumber.isEmpty() ? tr("unknown") : p.serialNumber),
                           Qt::ToolTipRole);
    }
    portInfo_->setText(ports.empty() ? tr("The system lists no serial ports. Pseudo-terminals are never listed: type their path.")
                                     : tr("%n serial port(s) found. Pseudo-terminals are not listed: type their path.",
                                          nullptr, static_cast<int>(ports.size())));
    if (!keep.isEmpty())
        setPort(keep);
    else if (ports.empty())
        port_->setEditText(QString());
    updateState();
}

void ConnectDialog::remember() const
{
    QSettings s;
    s.setValue(kPortKey, port());
    s.setValue(kBaudKey, baud());
    s.setValue(kSysidKey, sysid_->value());
}

void ConnectDialog::updateState()
{
    if (connectButton_)
        connectButton_->setEnabled(!port().isEmpty() && baud() > 0);
}

void ConnectDialog::accept()
{
    if (port().isEmpty() || baud() <= 0)
        return;
    remember();
    QDialog::accept();
}

}  // namespace sp
