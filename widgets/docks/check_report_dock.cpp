#include "check_report_dock.h"

#include "mission_document.h"

#include <QApplication>
#include <QHeaderView>
#include <QLabel>
#include <QStyle>
#include <QTreeWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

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

/// What a kind of finding is, as a group's title says it after its count.
QString kindText(PathFinding::Kind kind)
{
    switch (kind) {
    case PathFinding::Kind::RowDeviation: return CheckReportDock::tr("row off its centre line");
    case PathFinding::Kind::RadiusBelowPhysical: return CheckReportDock::tr("turn tighter than the robot can steer");
    case PathFinding::Kind::RadiusBelowRm: return CheckReportDock::tr("turn radius below r_m");
    case PathFinding::Kind::WheelOnBed: return CheckReportDock::tr("wheel on a bed");
    case PathFinding::Kind::OutsideHeadland: return CheckReportDock::tr("footprint outside the headland");
    case PathFinding::Kind::AnchorNotFixed: return CheckReportDock::tr("anchor not surveyed RTK fixed");
    case PathFinding::Kind::SpeedAboveLimit: return CheckReportDock::tr("faster than the robot may drive");
    case PathFinding::Kind::TurnTooSlow: return CheckReportDock::tr("turn slower than a tenth of its row");
    }
    return {};
}

QVariant positionOf(const PathFinding& f)
{
    return QPointF(f.position.x(), f.position.y());
}

QString findingToolTip(const PathFinding& f)
{
    return CheckReportDock::tr("t = %1 s, local x %2 m, y %3 m; click to show it on the map")
        .arg(f.tS, 0, 'f', 1)
        .arg(f.position.x(), 0, 'f', 2)
        .arg(f.position.y(), 0, 'f', 2);
}

}  // namespace

CheckReportDock::CheckReportDock(MissionDocument* doc, QWidget* parent)
    : QDockWidget(tr("Path checks"), parent)
    , doc_(doc)
    , summary_(new QLabel)
    , planning_(new QLabel)
    , tree_(new QTreeWidget)
{
    setObjectName(QStringLiteral("checkDock"));
    auto* page = new QWidget;
    auto* layout = new QVBoxLayout(page);
    summary_->setWordWrap(true);
    summary_->setTextFormat(Qt::RichText);
    layout->addWidget(summary_);
    planning_->setWordWrap(true);
    planning_->setStyleSheet(QStringLiteral("QLabel { color: #555555; font-style: italic; }"));
    planning_->hide();
    layout->addWidget(planning_);
    tree_->setHeaderHidden(true);
    tree_->setColumnCount(1);
    tree_->setWordWrap(true);
    tree_->setUniformRowHeights(false);
    tree_->setToolTip(tr("Click a finding to show it on the map"));
    layout->addWidget(tree_, 1);
    setWidget(page);
    connect(doc_, &MissionDocument::planChanged, this, &CheckReportDock::refresh);
    connect(doc_, &MissionDocument::planningChanged, this, &CheckReportDock::refreshPlanning);
    connect(tree_, &QTreeWidget::itemClicked, this, [this](QTreeWidgetItem* item) { activate(item); });
    connect(tree_, &QTreeWidget::itemActivated, this, [this](QTreeWidgetItem* item) { activate(item); });
    refresh();
}

void CheckReportDock::activate(QTreeWidgetItem* item)
{
    const QVariant p = item->data(0, kPositionRole);
    if (p.isValid())
        emit findingActivated(p.toPointF());
}

void CheckReportDock::refreshPlanning()
{
    planning_->setVisible(!doc_->planIsCurrent());
    planning_->setText(doc_->mission() || doc_->planError()
                           ? tr("The last edit is being planned; the report below is of the plan before it.")
                           : tr("The path is being planned…"));
}

void CheckReportDock::refresh()
{
    refreshPlanning();
    tree_->clear();
    const QIcon errorIcon = themeIcon("dialog-error", QStyle::SP_MessageBoxCritical);
    const QIcon warningIcon = themeIcon("dialog-warning", QStyle::SP_MessageBoxWarning);
    const QIcon infoIcon = themeIcon("dialog-information", QStyle::SP_MessageBoxInformation);
    if (doc_->planError()) {
        summary_->setText(tr("<b style='color:#c00000'>Not planned.</b> Fix the error below or undo the last edit."));
        auto* item = new QTreeWidgetItem(tree_, {doc_->planErrorText()});
        item->setIcon(0, errorIcon);
        return;
    }
    const Mission* m = doc_->mission();
    if (!m) {
        summary_->setText(doc_->planIsCurrent() ? tr("No mission.") : QString());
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

    // Groups by severity (errors first) and kind; inside a group, the findings by row (their
    // order within a row kept, the first the row's line), and those on no row one line each.
    struct Group {
        std::map<int, std::vector<const PathFinding*>> byRow;  // row -> findings, rows ascending
        std::vector<const PathFinding*> noRow;
        int count = 0;
    };
    std::map<std::pair<int, int>, Group> groups;  // (0 error / 1 warning, kind)
    for (const PathFinding& f : r.findings) {
        Group& g = groups[{f.severity == PathFinding::Severity::Error ? 0 : 1, static_cast<int>(f.kind)}];
        ++g.count;
        if (f.row >= 0)
            g.byRow[f.row].push_back(&f);
        else
            g.noRow.push_back(&f);
    }
    for (const auto& [key, g] : groups) {
        const bool error = key.first == 0;
        const QString what = kindText(static_cast<PathFinding::Kind>(key.second));
        const int rows = static_cast<int>(g.byRow.size());
        QString title;
        if (g.noRow.empty())
            title = rows == g.count ? tr("%n row(s): %1", nullptr, rows).arg(what)
                                    : tr("%n row(s): %1, %2 findings", nullptr, rows).arg(what).arg(g.count);
        else
            title = tr("%n finding(s): %1", nullptr, g.count).arg(what);
        auto* top = new QTreeWidgetItem(tree_, {title});
        top->setIcon(0, error ? errorIcon : warningIcon);
        const PathFinding* first = g.byRow.empty() ? g.noRow.front() : g.byRow.begin()->second.front();
        top->setData(0, kPositionRole, positionOf(*first));
        top->setToolTip(0, tr("Click to show the first on the map; open the group for every row"));
        for (const auto& [row, list] : g.byRow) {
            const PathFinding& f = *list.front();
            const QString text = list.size() == 1
                                     ? tr("Row %1: %2").arg(row + 1).arg(f.message)
                                     : tr("Row %1: %2 (and %n more)", nullptr, static_cast<int>(list.size()) - 1).arg(row + 1).arg(f.message);
            auto* item = new QTreeWidgetItem(top, {text});
            item->setToolTip(0, findingToolTip(f));
            item->setData(0, kPositionRole, positionOf(f));
        }
        for (const PathFinding* f : g.noRow) {
            auto* item = new QTreeWidgetItem(top, {f->message});
            item->setToolTip(0, findingToolTip(*f));
            item->setData(0, kPositionRole, positionOf(*f));
        }
        top->setExpanded(top->childCount() <= kOpenGroupLines);
    }
    // The planning remarks (import and planner warnings; the findings' own are above).
    QStringList remarks = m->anchors.warnings;
    remarks += m->path.warnings;
    if (!remarks.isEmpty()) {
        auto* top = new QTreeWidgetItem(tree_, {tr("%n planning remark(s)", nullptr, static_cast<int>(remarks.size()))});
        top->setIcon(0, infoIcon);
        for (const QString& w : remarks)
            new QTreeWidgetItem(top, {w});
        top->setExpanded(top->childCount() <= kOpenGroupLines);
    }
}

}  // namespace sp
