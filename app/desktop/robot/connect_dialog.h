#pragma once

#include <QDialog>

#include <cstdint>

class QComboBox;
class QDialogButtonBox;
class QLabel;
class QPushButton;
class QSpinBox;
class QToolButton;

namespace sp {

/// Robot > Connect: the serial port (the ports QSerialPortInfo lists, refreshable, or any path
/// typed in, such as a socat pty), the baud rate and our MAVLink system id. The last choices are
/// remembered (QSettings, "robot/...").
class ConnectDialog : public QDialog {
    Q_OBJECT

public:
    explicit ConnectDialog(QWidget* parent = nullptr);

    [[nodiscard]] QString port() const;
    /// The chosen baud rate, or 0 if the text is not a positive whole number.
    [[nodiscard]] std::int32_t baud() const;
    [[nodiscard]] std::uint8_t systemId() const;

    void setPort(const QString& port);
    void setBaud(std::int32_t baud);
    void setSystemId(int id);
    /// Lists the ports again, keeping the typed or chosen one.
    void refreshPorts();
    /// Saves the choices for the next time (what OK does).
    void remember() const;

private:
    void updateState();
    void accept() override;

    QComboBox* port_;
    QToolButton* refresh_;
    QLabel* portInfo_;
    QComboBox* baud_;
    QSpinBox* sysid_;
    QDialogButtonBox* buttons_;
    QPushButton* connectButton_ = nullptr;
};

}  // namespace sp
