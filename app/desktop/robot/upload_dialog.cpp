#include "upload_dialog.h"

#include "link/mission_items.h"
#include "mission/mission_file.h"
#include "mission_document.h"
#include "robot_connection.h"
#include "serial/upload_session.h"

#include <QCheckBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QSpinBox>
#include <QVBoxLayout>

namespace sp {

namespace {

const QString kToleranceKey = QStringLiteral("robot/upload/toleranceM");
const QString kLimitKey = QStringLiteral("robot/upload/itemLimit");
const QString kFtpKey = QStringLiteral("robot/upload/ftp");
const QString kIgnoreHomeKey = QStringLiteral("robot/upload/ignoreHome");

QString red(const QString& text)
{
    return QStringLiteral("<b style='color:#c00000'>%1</b>").arg(text.toHtmlEscaped());
}

QString green(const QString& text)
{
    return QStringLiteral("<b style='color:#007a3d'>%1</b>").arg(text.toHtmlEscaped());
}

}  // namespace

UploadDialog::UploadDialog(const MissionDocument* doc, RobotConnection* robot, QWidget* parent)
    : QDialog(parent), doc_(doc), robot_(robot)
{
    setWindowTitle(tr("Upload mission to robot"));
    auto* layout = new QVBoxLayout(this);

    checks_ = new QLabel(this);
    checks_->setWordWrap(true);
    checks_->setTextFormat(Qt::RichText);
    layout->addWidget(checks_);
    override_ = new QCheckBox(tr("Upload &anyway: I have read the errors in the check report and accept\n"
                                 "that the robot may drive over the crop or leave the headland."),
                              this);
    override_->setToolTip(tr("Only needed when a check reports an error."));
    layout->addWidget(override_);

    auto* form = new QFormLayout;
    tolerance_ = new QDoubleSpinBox(this);
    tolerance_->setRange(0.001, 1.0);
    tolerance_->setDecimals(3);
    tolerance_->setSingleStep(0.005);
    tolerance_->setSuffix(tr(" m"));
    tolerance_->setToolTip(tr("Chord tolerance, metres: the largest distance the straight legs between waypoints may "
                              "have from the planned spline. Smaller means more items."));
    form->addRow(tr("Chord &tolerance:"), tolerance_);
    itemLimit_ = new QSpinBox(this);
    itemLimit_->setRange(2, 65535);
    itemLimit_->setSuffix(tr(" items"));
    itemLimit_->setToolTip(tr("The most mission items the robot takes, home included (ArduPilot: about 700)."));
    form->addRow(tr("Item &limit:"), itemLimit_);
    ftp_ = new QCheckBox(tr("Also send the mission file by MAVLink FTP (%1)").arg(QLatin1String(mavlink::kMissionFtpPath)), this);
    ftp_->setToolTip(tr("After the items are verified, write the mission JSON (with the spline coefficients) to the "
                        "robot and compare its CRC32. A robot running StripPilot's controller then drives the exact path."));
    form->addRow(QString(), ftp_);
    ignoreHome_ = new QCheckBox(tr("Do not compare item 0's position on read-back (ArduPilot returns its own home)"), this);
    ignoreHome_->setToolTip(tr("ArduPilot answers item 0 with its home position, not the uploaded one; its other fields "
                               "are still compared."));
    form->addRow(QString(), ignoreHome_);
    itemsLabel_ = new QLabel(this);
    itemsLabel_->setWordWrap(true);
    itemsLabel_->setTextFormat(Qt::RichText);
    // Room for three wrapped lines (the item-limit sentence): a top-level layout does not grow a
    // dialog for a label's height-for-width, so a longer text would be clipped.
    itemsLabel_->setMinimumHeight(3 * itemsLabel_->fontMetrics().lineSpacing() + 4);
    form->addRow(tr("Mission:"), itemsLabel_);
    robotLabel_ = new QLabel(this);
    robotLabel_->setWordWrap(true);
    robotLabel_->setTextFormat(Qt::RichText);
    form->addRow(tr("Robot:"), robotLabel_);
    layout->addLayout(form);

    phase_ = new QLabel(this);
    phase_->setWordWrap(true);
    phase_->setTextFormat(Qt::RichText);
    layout->addWidget(phase_);
    itemsBar_ = new QProgressBar(this);
    itemsBar_->setFormat(tr("%v / %m items"));
    itemsBar_->setToolTip(tr("Items sent, then items read back and matching"));
    itemsBar_->setRange(0, 1);
    itemsBar_->setValue(0);
    layout->addWidget(itemsBar_);
    bytesBar_ = new QProgressBar(this);
    bytesBar_->setFormat(tr("%v / %m bytes"));
    bytesBar_->setToolTip(tr("Bytes of the mission file the robot has acknowledged (MAVLink FTP)"));
    bytesBar_->setRange(0, 1);
    bytesBar_->setValue(0);
    layout->addWidget(bytesBar_);
    result_ = new QLabel(this);
    result_->setWordWrap(true);
    result_->setTextFormat(Qt::RichText);
    result_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    result_->setMinimumHeight(4 * result_->fontMetrics().lineSpacing() + 4);
    layout->addWidget(result_);

    auto* buttons = new QDialogButtonBox(this);
    uploadButton_ = buttons->addButton(tr("&Upload"), QDialogButtonBox::ActionRole);
    uploadButton_->setToolTip(tr("Send the items, read them back and compare them"));
    uploadButton_->setDefault(true);
    cancelButton_ = buttons->addButton(tr("Cancel Upload"), QDialogButtonBox::ActionRole);
    cancelButton_->setToolTip(tr("Stop the upload; the robot is told, and the result is \"failed\""));
    closeButton_ = buttons->addButton(QDialogButtonBox::Close);
    closeButton_->setToolTip(tr("Close this window (an upload still running is cancelled)"));
    connect(uploadButton_, &QPushButton::clicked, this, [this] {
        if (auto ok = upload(); !ok)
            result_->setText(red(ok.error().message));
    });
    connect(cancelButton_, &QPushButton::clicked, this, &UploadDialog::cancelUpload);
    connect(closeButton_, &QPushButton::clicked, this, &UploadDialog::reject);
    layout->addWidget(buttons);

    // The check result as it stands when the dialog opens: the dialog is window-modal, the plan
    // cannot change under it.
    const Mission* m = doc_->mission();
    if (!m) {
        checks_->setText(red(tr("There is no planned path to upload: %1")
                                 .arg(doc_->planError() ? doc_->planError()->message : tr("open or plan a mission first."))));
        override_->setVisible(false);
    } else {
        int errors = 0, warnings = 0;
        for (const auto& f : m->report.findings)
            (f.severity == PathFinding::Severity::Error ? errors : warnings) += 1;
        checksFailed_ = errors > 0;
        if (checksFailed_)
            checks_->setText(red(tr("The path checks failed: %n error(s). Fix the plan (see the check report), or "
                                    "override below.", nullptr, errors)));
        else if (warnings > 0)
            checks_->setText(QStringLiteral("<b>%1</b>").arg(tr("The path checks passed with %n warning(s).", nullptr, warnings)));
        else
            checks_->setText(green(tr("The path checks passed.")));
        override_->setVisible(checksFailed_);
    }

    const QSettings s;
    tolerance_->setValue(s.value(kToleranceKey, mavlink::MissionItemsOptions{}.chordToleranceM).toDouble());
    itemLimit_->setValue(s.value(kLimitKey, mavlink::MissionItemsOptions{}.itemLimit).toInt());
    ftp_->setChecked(s.value(kFtpKey, false).toBool());
    ignoreHome_->setChecked(s.value(kIgnoreHomeKey, false).toBool());

    // Sampling at a fine tolerance takes a moment: redo it once the user stops typing.
    remake_.setSingleShot(true);
    remake_.setInterval(250);
    connect(&remake_, &QTimer::timeout, this, &UploadDialog::makeItems);
    for (auto* spin : {static_cast<QAbstractSpinBox*>(tolerance_), static_cast<QAbstractSpinBox*>(itemLimit_)})
        connect(spin, &QAbstractSpinBox::editingFinished, &remake_, qOverload<>(&QTimer::start));
    connect(tolerance_, &QDoubleSpinBox::valueChanged, this, [this] {
        stale_ = true;
        remake_.start();
        updateState();
    });
    connect(itemLimit_, &QSpinBox::valueChanged, this, [this] {
        stale_ = true;
        remake_.start();
        updateState();
    });
    connect(override_, &QCheckBox::toggled, this, &UploadDialog::updateState);
    connect(ftp_, &QCheckBox::toggled, this, &UploadDialog::updateState);

    connect(robot_, &RobotConnection::stateChanged, this, &UploadDialog::updateState);
    connect(robot_, &RobotConnection::uploadProgress, this, &UploadDialog::onProgress);
    connect(robot_, &RobotConnection::uploadFileProgress, this, &UploadDialog::onFileProgress);
    connect(robot_, &RobotConnection::uploadFinished, this, &UploadDialog::onFinished);

    makeItems();
    // Wrapped labels change height with their text: the dialog grows with them, never clips them.
    layout->setSizeConstraint(QLayout::SetMinimumSize);
}

UploadDialog::~UploadDialog()
{
    if (uploading_ && robot_)
        robot_->cancelUpload();
}

int UploadDialog::itemCount() const
{
    return static_cast<int>(items_.size());
}

void UploadDialog::setTolerance(double metres) { tolerance_->setValue(metres); makeItems(); }
void UploadDialog::setItemLimit(int items) { itemLimit_->setValue(items); makeItems(); }
void UploadDialog::setFtp(bool on) { ftp_->setChecked(on); }
void UploadDialog::setOverride(bool on) { override_->setChecked(on); }

void UploadDialog::makeItems()
{
    remake_.stop();
    stale_ = false;
    items_.clear();
    itemsError_.clear();
    if (const Mission* m = doc_->mission()) {
        mavlink::MissionItemsOptions o;
        o.chordToleranceM = tolerance_->value();
        o.itemLimit = itemLimit_->value();
        auto made = mavlink::missionToItems(*m, o);
        if (made) {
            items_ = std::move(made->items);
            if (!uploading_) {
                itemsBar_->setRange(0, itemCount());
                itemsBar_->setValue(0);
            }
            itemsLabel_->setText(tr("%n item(s): home, %1 NAV_WAYPOINT and %2 DO_CHANGE_SPEED; the legs stay within %3 m "
                                    "of the spline (largest deviation %4 m).",
                                    nullptr, itemCount())
                                     .arg(made->waypoints)
                                     .arg(made->speedChanges)
                                     .arg(o.chordToleranceM, 0, 'f', 3)
                                     .arg(made->sampling.maxDeviationM, 0, 'f', 4));
        } else {
            itemsError_ = made.error().message;
            itemsLabel_->setText(red(itemsError_));
        }
    } else {
        itemsError_ = tr("There is no planned path to upload.");
        itemsLabel_->setText(red(itemsError_));
    }
    updateState();
}

QString UploadDialog::refusal() const
{
    if (uploading_)
        return tr("An upload is running.");
    if (!doc_->mission())
        return tr("There is no planned path to upload: %1")
            .arg(doc_->planError() ? doc_->planError()->message : tr("open or plan a mission first."));
    if (!stale_ && !itemsError_.isEmpty())
        return itemsError_;
    if (checksFailed_ && !override_->isChecked())
        return tr("The path checks failed; tick the override to upload anyway.");
    if (!robot_)
        return tr("Not connected to a robot: use Robot > Connect first.");
    return robot_->cannotCommandReason();
}

bool UploadDialog::uploadEnabled() const
{
    return refusal().isEmpty() && (stale_ || !items_.empty());
}

void UploadDialog::updateState()
{
    if (!robot_)
        return;
    const QString why = robot_->cannotCommandReason();
    if (robot_->hasRobot()) {
        const RobotIdentity& r = *robot_->robot();
        robotLabel_->setText(tr("system %1, component %2 (%3) on %4")
                                 .arg(r.sysid)
                                 .arg(r.compid)
                                 .arg(RobotConnection::typeName(r.type), robot_->portName().toHtmlEscaped()));
    } else {
        robotLabel_->setText(red(why));
    }
    uploadButton_->setEnabled(uploadEnabled());
    const QString refused = refusal();
    uploadButton_->setToolTip(refused.isEmpty() ? tr("Send the items, read them back and compare them") : refused);
    if (!uploading_) {
        // Say why Upload is off where the progress would be, not only in its tooltip.
        if (!refused.isEmpty())
            phase_->setText(QStringLiteral("<span style='color:#c00000'>%1</span>").arg(tr("Cannot upload: %1").arg(refused).toHtmlEscaped()));
        else if (resultText_.isEmpty() && !stale_)
            phase_->setText(tr("Ready to upload %n item(s).", nullptr, itemCount()));
    }
    cancelButton_->setEnabled(uploading_);
    tolerance_->setEnabled(!uploading_);
    itemLimit_->setEnabled(!uploading_);
    ftp_->setEnabled(!uploading_);
    ignoreHome_->setEnabled(!uploading_);
    override_->setEnabled(!uploading_);
    bytesBar_->setVisible(ftp_->isChecked());
}

Expected<void> UploadDialog::upload()
{
    if (stale_)
        makeItems();
    if (const QString why = refusal(); !why.isEmpty())
        return fail(Error::Kind::Invalid, why);
    if (items_.empty())
        return fail(Error::Kind::Invalid, itemsError_.isEmpty() ? tr("The mission has no items to upload.") : itemsError_);
    std::optional<mavlink::FtpUpload> ftp;
    if (ftp_->isChecked()) {
        const QByteArray json = doc_->missionFileBytes();
        ftp = mavlink::FtpUpload{QLatin1String(mavlink::kMissionFtpPath), mavlink::Bytes(json.begin(), json.end()), {}};
        bytesBar_->setRange(0, static_cast<int>(json.size()));
        bytesBar_->setValue(0);
    }
    QSettings s;
    s.setValue(kToleranceKey, tolerance_->value());
    s.setValue(kLimitKey, itemLimit_->value());
    s.setValue(kFtpKey, ftp_->isChecked());
    s.setValue(kIgnoreHomeKey, ignoreHome_->isChecked());

    itemsBar_->setRange(0, itemCount());
    itemsBar_->setValue(0);
    result_->clear();
    phase_->setText(tr("Starting the upload…"));
    uploading_ = true;
    updateState();
    if (auto ok = robot_->startUpload(items_, !ignoreHome_->isChecked(), std::move(ftp)); !ok) {
        uploading_ = false;
        phase_->clear();
        updateState();
        return ok;
    }
    if (uploading_)
        phase_->setText(tr("Uploading %n item(s); at most %1 s.", nullptr, itemCount()).arg(robot_->uploadBudgetSeconds(), 0, 'f', 0));
    return {};
}

void UploadDialog::cancelUpload()
{
    if (uploading_ && robot_)
        robot_->cancelUpload();
}

void UploadDialog::onProgress(const mavlink::TransferProgress& p)
{
    if (!uploading_)
        return;
    itemsBar_->setRange(0, std::max(1, p.total));
    itemsBar_->setValue(p.done);
    switch (p.phase) {
    case mavlink::TransferPhase::Uploading:
        phase_->setText(tr("Sending items: %1 of %2").arg(p.done).arg(p.total));
        break;
    case mavlink::TransferPhase::ReadingBack:
        phase_->setText(tr("Reading back and comparing: %1 of %2").arg(p.done).arg(p.total));
        break;
    case mavlink::TransferPhase::NotStarted:
    case mavlink::TransferPhase::Finished:
        break;
    }
}

void UploadDialog::onFileProgress(int done, int total)
{
    if (!uploading_)
        return;
    bytesBar_->setRange(0, std::max(1, total));
    bytesBar_->setValue(done);
    phase_->setText(tr("Sending the mission file by MAVLink FTP: %1 of %2 bytes").arg(done).arg(total));
}

void UploadDialog::onFinished(const mavlink::TransferResult& r)
{
    if (!uploading_)
        return;
    uploading_ = false;
    lastVerified_ = r.verified;
    resultText_ = r.verified ? tr("Verified: %n item(s)", nullptr, r.items) : tr("Failed: %1").arg(r.reason);
    const QString details = tr("%1 retries, %2 CRC errors, %3 s").arg(r.retries).arg(r.crcErrors).arg(r.seconds, 0, 'f', 2);
    result_->setText(QStringLiteral("%1<br>%2<br><small>%3</small>")
                         .arg(r.verified ? green(resultText_) : red(resultText_), r.verified ? r.reason.toHtmlEscaped() : QString(),
                              details.toHtmlEscaped()));
    updateState();
    phase_->setText(r.verified ? tr("Done.") : tr("The upload failed."));
    emit uploadEnded(r.verified, resultText_);
}

QString UploadDialog::resultText() const
{
    return resultText_;
}

void UploadDialog::reject()
{
    cancelUpload();
    QDialog::reject();
}

}  // namespace sp
