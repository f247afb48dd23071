#include "check_report_dock.h"

#include "mission_document.h"

#include <QApplication>
#include <QLabel>
#include <QListWidget>
#include <QStyle>
#include <QVBoxLayout>

#include <cmath>

namespace sp {

namespace {

QIcon themeIcon(const char* name, QStyle::StandardPixmap fallback)
{
    return QIcon::fromTheme(QString::fromLatin1(name), QApplication::style()->standardIcon(fallback));
}

QString metres(double m)
{
    return std::isfinite(m) ? QObject::tr("%1 m").arg(m, 0, 'f', 3) : QObject::tr("none");
}

enum Role { kPositionRole = Qt::UserRole + 1 };

}  // namespace

CheckReportDock::CheckReportDock(MissionDocument* doc, QWidget* parent)
    : QDockWidget(tr("Path checks"), parent)
    , doc_(doc)
    , summary_(new QLabel)
    , list_(new QListWidget)
{
    setObjectName(QStringLiteral("checkDock"));
    auto* page = new QWidget;
    auto* layout = new QVBoxLayout(page);
    summary_->setWordWrap(true);
    summary_->setTextFormat(Qt::RichText);
    layout->addWidget(summary_);
    list_->setWordWrap(true);
    list_->setToolTip(tr("Click a finding to show it on the map"));
    layout->addWidget(list_, 1);
    setWidget(page);
    connect(doc_, &MissionDocument::changed, this, &CheckReportDock::refresh);
    connect(list_, &QListWidget::itemClicked, this, [this](QListWidgetItem* item) {
        const QVariant p = item->data(kPositionRole);
        if (p.isValid())
            emit findingActivated(p.toPointF());
    });
    connect(list_, &QListWidget::itemActivated, this, [this](QListWidgetItem* item) {
        const QVariant p = item->data(kPositionRole);
        if (p.isValid())
            emit findingActivated(p.toPointF());
    });
    refresh();
}

void CheckReportDock::refresh()
{
    list_->clear();
    const QIcon errorIcon = themeIcon("dialog-error", QStyle::SP_MessageBoxCritical);
    const QIcon warningIcon = themeIcon("dialog-warning", QStyle::SP_MessageBoxWarning);
    if (const auto& err = doc_->planError()) {
        summary_->setText(tr("<b style='color:#c00000'>Not planned.</b> Fix the error below or undo the last edit."));
        list_->addItem(new QListWidgetItem(errorIcon, err->toString()));
        return;
    }
    const Mission* m = doc_->mission();
    if (!m) {
        summary_->setText(tr("No mission."));
        return;
    }
    const PathReport& r = m->report;
    int errors = 0, warnings = 0;
    for (const PathFinding& f : r.findings)
        (f.severity == PathFinding::Severity::Error ? errors : warnings) += 1;
    const QString verdict = errors > 0 ? tr("<b style='color:#c00000'>Checks failed</b> (errors: %1, warnings: %2).").arg(errors).arg(warnings)
                                       : tr("<b>Checks passed</b> (warnings: %1).").arg(warnings);
    summary_->setText(verdict + QStringLiteral("<br>")
                      + tr("Path %1 s; row deviation max %2; min radius %3 (vehicle %4, r_m %5); "
                           "min lane margin %6; wheels on beds %7; headland %8.")
                            .arg(m->path.spline.duration(), 0, 'f', 1)
                            .arg(metres(r.rowDeviationMaxM), metres(r.minRadiusM), metres(r.vehicleMinRadiusM),
                                 metres(r.rmM), metres(r.minLaneMarginM), metres(r.wheelOnBedM),
                                 r.headlandOk ? tr("clear") : tr("footprint outside by %1").arg(metres(-r.headlandWorstM))));
    for (int pass = 0; pass < 2; ++pass) {
        for (const PathFinding& f : r.findings) {
            const bool error = f.severity == PathFinding::Severity::Error;
            if (error != (pass == 0))
                continue;
            auto* item = new QListWidgetItem(error ? errorIcon : warningIcon, f.message);
            item->setToolTip(tr("t = %1 s, local x %2 m, y %3 m; click to show it on the map")
                                 .arg(f.tS, 0, 'f', 1)
                                 .arg(f.position.x(), 0, 'f', 2)
                                 .arg(f.position.y(), 0, 'f', 2));
            item->setData(kPositionRole, QPointF(f.position.x(), f.position.y()));
            list_->addItem(item);
        }
    }
    const QIcon infoIcon = themeIcon("dialog-information", QStyle::SP_MessageBoxInformation);
    for (const QString& w : m->allWarnings()) {
        bool isFinding = false;  // the findings' warnings are listed above already
        for (const PathFinding& f : r.findings)
            isFinding = isFinding || w.contains(f.message);
        if (!isFinding)
            list_->addItem(new QListWidgetItem(infoIcon, w));
    }
}

}  // namespace sp
