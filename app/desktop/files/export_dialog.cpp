#include "export_dialog.h"

#include "mission/mission_file.h"
#include "mission_document.h"
#include "trajectory_csv.h"

#include <QCheckBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QMessageBox>
#include <QPushButton>
#include <QSaveFile>
#include <QSettings>
#include <QStyle>
#include <QToolButton>
#include <QVBoxLayout>

namespace sp {

namespace {

const QString kDirKey = QStringLiteral("export/lastDirectory");

// Default names beside the document (or in the last export folder): <base>-robot.json and
// <base>-trajectory.csv.
QString defaultBase(const MissionDocument* doc)
{
    QString dir = QSettings().value(kDirKey).toString();
    QString base = QStringLiteral("mission");
    if (!doc->filePath().isEmpty()) {
        const QFileInfo fi(doc->filePath());
        if (dir.isEmpty())
            dir = fi.absolutePath();
        base = fi.completeBaseName();
    }
    if (dir.isEmpty())
        dir = QDir::homePath();
    return dir + QLatin1Char('/') + base;
}

Expected<void> commitBoth(QSaveFile& a, QSaveFile& b, bool second)
{
    if (!a.commit())
        return fail(Error::Kind::Io, a.errorString(), a.fileName());
    if (second && !b.commit())
        return fail(Error::Kind::Io, b.errorString(), b.fileName());
    return {};
}

}  // namespace

ExportDialog::ExportDialog(const MissionDocument* doc, QWidget* parent) : QDialog(parent), doc_(doc)
{
    setWindowTitle(tr("Export robot mission"));
    auto* layout = new QVBoxLayout(this);

    summary_ = new QLabel(this);
    summary_->setWordWrap(true);
    summary_->setTextFormat(Qt::RichText);
    layout->addWidget(summary_);

    findings_ = new QListWidget(this);
    findings_->setToolTip(tr("What the path checks found: errors first, then warnings."));
    findings_->setMinimumHeight(120);
    // Each finding wraps to the list's width: a sentence with its place, not cut off on the right.
    findings_->setWordWrap(true);
    findings_->setTextElideMode(Qt::ElideNone);
    findings_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    findings_->setResizeMode(QListView::Adjust);
    layout->addWidget(findings_);

    override_ = new QCheckBox(tr("Export anyway: I have read the errors above and accept that the robot may "
                                 "drive over the crop or leave the headland."),
                              this);
    override_->setToolTip(tr("Only needed when a check reports an error. The exported file keeps the check "
                             "report, so the override can be seen later."));
    layout->addWidget(override_);

    auto* form = new QFormLayout;
    auto fileRow = [this, form](QLineEdit*& edit, const QString& label, const QString& tip, void (ExportDialog::*browse)()) {
        edit = new QLineEdit(this);
        edit->setToolTip(tip);
        auto* button = new QToolButton(this);
        button->setText(tr("Browse…"));
        connect(button, &QToolButton::clicked, this, browse);
        auto* row = new QHBoxLayout;
        row->addWidget(edit, 1);
        row->addWidget(button);
        form->addRow(label, row);
        connect(edit, &QLineEdit::textChanged, this, &ExportDialog::updateState);
    };
    fileRow(missionPath_, tr("Mission file (JSON):"),
            tr("The mission for the robot: anchors, path points, spline coefficients and check report."),
            &ExportDialog::browseMission);
    writeTrajectory_ = new QCheckBox(tr("Also write the trajectory as CSV"), this);
    writeTrajectory_->setChecked(true);
    form->addRow(QString(), writeTrajectory_);
    fileRow(trajectoryPath_, tr("Trajectory (CSV):"),
            tr("The path sampled in time: t, local x/y, easting/northing, lat/lon, heading, speed, curvature."),
            &ExportDialog::browseTrajectory);
    period_ = new QDoubleSpinBox(this);
    period_->setRange(0.01, 10.0);
    period_->setDecimals(2);
    period_->setSingleStep(0.05);
    period_->setValue(0.1);
    period_->setSuffix(tr(" s"));
    period_->setToolTip(tr("Time between trajectory samples, seconds."));
    form->addRow(tr("Sample period:"), period_);
    layout->addLayout(form);
    connect(writeTrajectory_, &QCheckBox::toggled, this, &ExportDialog::updateState);

    buttons_ = new QDialogButtonBox(QDialogButtonBox::Cancel, this);
    exportButton_ = buttons_->addButton(tr("Export"), QDialogButtonBox::AcceptRole);
    exportButton_->setToolTip(tr("Write the files. Disabled while a check fails, unless you override."));
    connect(buttons_, &QDialogButtonBox::accepted, this, &ExportDialog::accept);
    connect(buttons_, &QDialogButtonBox::rejected, this, &ExportDialog::reject);
    layout->addWidget(buttons_);
    connect(override_, &QCheckBox::toggled, this, &ExportDialog::updateState);

    // The check result as it stands when the dialog opens (the dialog is modal: it cannot change).
    const Mission* m = doc_->mission();
    if (!m) {
        checksFailed_ = true;
        summary_->setText(QStringLiteral("<b style='color:#c00000'>%1</b>")
                              .arg(tr("There is no planned path to export: %1")
                                       .arg(doc_->planError() ? doc_->planError()->message.toHtmlEscaped() : QString())));
        override_->setVisible(false);
    } else {
        int errors = 0, warnings = 0;
        for (const auto& f : m->report.findings) {
            const bool error = f.severity == PathFinding::Severity::Error;
            (error ? errors : warnings) += 1;
            auto* item = new QListWidgetItem(
                style()->standardIcon(error ? QStyle::SP_MessageBoxCritical : QStyle::SP_MessageBoxWarning),
                (error ? tr("Error: %1") : tr("Warning: %1")).arg(f.message));
            item->setToolTip(tr("At t = %1 s, local x = %2 m, y = %3 m")
                                 .arg(f.tS, 0, 'f', 1)
                                 .arg(f.position.x(), 0, 'f', 2)
                                 .arg(f.position.y(), 0, 'f', 2));
            if (error)
                findings_->insertItem(0, item);
            else
                findings_->addItem(item);
        }
        checksFailed_ = errors > 0;
        if (checksFailed_)
            summary_->setText(QStringLiteral("<b style='color:#c00000'>%1</b><br>%2")
                                  .arg(tr("The path checks failed: %n error(s)", nullptr, errors),
                                       tr("Fix the errors in the plan (see the check report), or override below.")));
        else if (warnings > 0)
            summary_->setText(QStringLiteral("<b>%1</b>").arg(tr("The path checks passed with %n warning(s).", nullptr, warnings)));
        else
            summary_->setText(QStringLiteral("<b style='color:#007a3d'>%1</b>").arg(tr("The path checks passed.")));
        override_->setVisible(checksFailed_);
        findings_->setVisible(!m->report.findings.empty());
    }

    const QString base = defaultBase(doc_);
    missionPath_->setText(base + QStringLiteral("-robot.json"));
    trajectoryPath_->setText(base + QStringLiteral("-trajectory.csv"));
    resize(640, sizeHint().height());
    updateState();
}

bool ExportDialog::exportEnabled() const
{
    if (!doc_->mission() || missionPath_->text().trimmed().isEmpty())
        return false;
    if (writeTrajectory_->isChecked() && trajectoryPath_->text().trimmed().isEmpty())
        return false;
    return !checksFailed_ || override_->isChecked();
}

void ExportDialog::setMissionPath(const QString& path) { missionPath_->setText(path); }
void ExportDialog::setTrajectoryPath(const QString& path) { trajectoryPath_->setText(path); }
void ExportDialog::setOverride(bool on) { override_->setChecked(on); }

void ExportDialog::updateState()
{
    trajectoryPath_->setEnabled(writeTrajectory_->isChecked());
    period_->setEnabled(writeTrajectory_->isChecked());
    exportButton_->setEnabled(exportEnabled());
}

void ExportDialog::browseMission()
{
    const QString f = QFileDialog::getSaveFileName(this, tr("Export mission file"), missionPath_->text(),
                                                   tr("Mission files (*.json)"));
    if (!f.isEmpty())
        missionPath_->setText(f);
}

void ExportDialog::browseTrajectory()
{
    const QString f = QFileDialog::getSaveFileName(this, tr("Export trajectory"), trajectoryPath_->text(),
                                                   tr("CSV files (*.csv)"));
    if (!f.isEmpty())
        trajectoryPath_->setText(f);
}

Expected<QStringList> ExportDialog::exportFiles()
{
    if (!exportEnabled())
        return fail(Error::Kind::Invalid, checksFailed_ ? tr("The path checks failed; tick the override to export anyway.")
                                                        : tr("Give a file name for the mission."));
    const Mission& m = *doc_->mission();
    const bool withCsv = writeTrajectory_->isChecked();
    const QString missionPath = missionPath_->text().trimmed();
    const QString csvPath = trajectoryPath_->text().trimmed();
    if (withCsv && QFileInfo(missionPath).absoluteFilePath() == QFileInfo(csvPath).absoluteFilePath())
        return fail(Error::Kind::Invalid, tr("The mission file and the trajectory must be different files."), csvPath);

    // Everything in memory first, so that nothing is written unless both files can be made.
    const QByteArray json = doc_->missionFileBytes();
    QByteArray csv;
    if (withCsv) {
        auto c = trajectoryCsv(m, period_->value());
        if (!c)
            return std::unexpected(c.error());
        csv = std::move(*c);
    }
    QSaveFile jsonFile(missionPath), csvFile(csvPath);
    if (!jsonFile.open(QIODevice::WriteOnly))
        return fail(Error::Kind::Io, jsonFile.errorString(), missionPath);
    if (jsonFile.write(json) != json.size())
        return fail(Error::Kind::Io, jsonFile.errorString(), missionPath);
    if (withCsv) {
        if (!csvFile.open(QIODevice::WriteOnly))
            return fail(Error::Kind::Io, csvFile.errorString(), csvPath);
        if (csvFile.write(csv) != csv.size())
            return fail(Error::Kind::Io, csvFile.errorString(), csvPath);
    }
    if (auto ok = commitBoth(jsonFile, csvFile, withCsv); !ok)
        return std::unexpected(ok.error());
    QSettings().setValue(kDirKey, QFileInfo(missionPath).absolutePath());
    QStringList written{missionPath};
    if (withCsv)
        written << csvPath;
    return written;
}

QStringList ExportDialog::existingTargets() const
{
    QStringList existing;
    for (const QString& path : {missionPath_->text().trimmed(),
                                writeTrajectory_->isChecked() ? trajectoryPath_->text().trimmed() : QString()})
        if (!path.isEmpty() && QFileInfo::exists(path))
            existing << QDir::toNativeSeparators(QFileInfo(path).absoluteFilePath());
    return existing;
}

void ExportDialog::accept()
{
    if (const QStringList existing = existingTargets(); !existing.isEmpty()) {
        const bool replace = askReplace_ ? askReplace_(existing) : [&] {
            QMessageBox box(QMessageBox::Question, tr("Replace existing files?"),
                            tr("%n file(s) to export exist already and would be replaced:", nullptr,
                               static_cast<int>(existing.size())),
                            QMessageBox::NoButton, this);
            box.setInformativeText(existing.join(QLatin1Char('\n')));
            QPushButton* replaceButton = box.addButton(tr("Replace"), QMessageBox::AcceptRole);
            QPushButton* keep = box.addButton(tr("Keep"), QMessageBox::RejectRole);
            box.setDefaultButton(keep);
            box.exec();
            return box.clickedButton() == replaceButton;
        }();
        if (!replace)
            return;  // the dialog stays open to change the names
    }
    auto written = exportFiles();
    if (!written) {
        QMessageBox::critical(this, tr("Export failed"), written.error().toString());
        return;
    }
    written_ = *written;
    QDialog::accept();
}

}  // namespace sp
