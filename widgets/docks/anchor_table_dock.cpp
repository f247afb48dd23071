#include "anchor_table_dock.h"

#include "commands.h"
#include "mission_document.h"

#include <QBrush>
#include <QColor>
#include <QHeaderView>
#include <QIcon>
#include <QSignalBlocker>
#include <QStyle>
#include <QTableWidget>

namespace sp {

namespace {
enum Column { kName, kLat, kLon, kEasting, kNorthing, kFix, kColumnCount };
/// More changed rows than this in one refresh size the columns to their contents again.
constexpr int kRowsChangedForResize = 8;
}

AnchorTableDock::AnchorTableDock(MissionDocument* doc, QWidget* parent)
    : QDockWidget(tr("Anchors"), parent)
    , doc_(doc)
    , table_(new QTableWidget(this))
{
    setObjectName(QStringLiteral("anchorDock"));
    table_->setColumnCount(kColumnCount);
    table_->setHorizontalHeaderLabels(
        {tr("Name"), tr("Latitude (°)"), tr("Longitude (°)"), tr("E (m)"), tr("N (m)"), tr("Fix")});
    table_->horizontalHeaderItem(kLat)->setToolTip(tr("WGS-84 latitude in degrees, positive north; editable"));
    table_->horizontalHeaderItem(kLon)->setToolTip(tr("WGS-84 longitude in degrees, positive east; editable"));
    table_->horizontalHeaderItem(kEasting)->setToolTip(tr("Easting in the mission CRS, metres"));
    table_->horizontalHeaderItem(kNorthing)->setToolTip(tr("Northing in the mission CRS, metres"));
    table_->horizontalHeaderItem(kFix)->setToolTip(tr("GNSS solution quality of the survey"));
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setSelectionMode(QAbstractItemView::SingleSelection);
    table_->verticalHeader()->setVisible(false);
    // Columns sized to their contents when many rows change (refresh), not on every cell: in
    // ResizeToContents mode each changed text measured every row again, 30 ms per frame of a drag
    // on a 300-row field.
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Interactive);
    table_->horizontalHeader()->setStretchLastSection(true);
    setWidget(table_);

    connect(doc_, &MissionDocument::stateChanged, this, &AnchorTableDock::refresh);
    connect(table_, &QTableWidget::cellChanged, this, &AnchorTableDock::onItemChanged);
    connect(table_, &QTableWidget::currentCellChanged, this, [this](int row, int, int previousRow, int) {
        if (!refreshing_ && row != previousRow)
            emit anchorSelected(row);
    });
    refresh();
}

void AnchorTableDock::refresh()
{
    refreshing_ = true;
    const QSignalBlocker block(table_);
    const int current = table_->currentRow();
    const auto& anchors = doc_->anchors().anchors;
    // E and N are in the document's frame: a new CRS rewrites every row.
    const bool newFrame = doc_->settings().epsg != shownEpsg_ || doc_->settings().origin != shownOrigin_;
    shownEpsg_ = doc_->settings().epsg;
    shownOrigin_ = doc_->settings().origin;
    const bool newRows = table_->rowCount() != static_cast<int>(anchors.size());
    table_->setRowCount(static_cast<int>(anchors.size()));
    int changed = 0;
    for (std::size_t i = 0; i < anchors.size(); ++i) {
        const Anchor& a = anchors[i];
        const bool same = !newFrame && i < shown_.size() && shown_[i].name == a.name && shown_[i].position == a.position
                          && shown_[i].fix == a.fix && shown_[i].source == a.source;
        if (!same) {
            fillRow(static_cast<int>(i), a);
            ++changed;
        }
    }
    shown_ = anchors;
    // A new field, frame or set of rows: the columns fit their contents again. A drag or an edit
    // of a few rows keeps the widths (same formats, same widths).
    if (newFrame || newRows || changed > kRowsChangedForResize)
        table_->resizeColumnsToContents();
    if (current >= 0 && current < table_->rowCount())
        table_->selectRow(current);
    refreshing_ = false;
}

void AnchorTableDock::fillRow(int row, const Anchor& a)
{
    std::optional<Projected> p;
    if (auto l = doc_->geodeticToLocal(a.position))
        p = doc_->localToProjected(*l);
    auto set = [&](int column, const QString& text, bool editable) {
        QTableWidgetItem* item = table_->item(row, column);
        if (!item) {
            item = new QTableWidgetItem;
            if (!editable)
                item->setFlags(item->flags() & ~Qt::ItemIsEditable);
            if (column != kName && column != kFix)
                item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
            table_->setItem(row, column, item);
        }
        if (item->text() != text)
            item->setText(text);
        if (item->toolTip() != a.source)
            item->setToolTip(a.source);
    };
    set(kName, a.name, true);
    set(kLat, QString::number(a.position.latDeg, 'f', 8), true);
    set(kLon, QString::number(a.position.lonDeg, 'f', 8), true);
    set(kEasting, p ? QString::number(p->easting, 'f', 3) : tr("n/a"), false);
    set(kNorthing, p ? QString::number(p->northing, 'f', 3) : tr("n/a"), false);
    set(kFix, fixDisplayName(a.fix), false);
    // An anchor surveyed without an RTK fixed solution is marked: its position may be decimetres off.
    QTableWidgetItem* fix = table_->item(row, kFix);
    const bool notFixed = a.fix == FixQuality::RtkFloat || a.fix == FixQuality::Dgps || a.fix == FixQuality::Single;
    const QString tip = notFixed ? tr("%1: surveyed as %2, not RTK fixed; its position may be decimetres off. Survey it "
                                      "again with an RTK fixed solution.")
                                       .arg(a.source, fixDisplayName(a.fix))
                                 : a.source;
    if (fix->toolTip() != tip)
        fix->setToolTip(tip);
    if (notFixed != fix->data(Qt::UserRole).toBool()) {
        fix->setData(Qt::UserRole, notFixed);
        fix->setIcon(notFixed ? style()->standardIcon(QStyle::SP_MessageBoxWarning) : QIcon());
        fix->setForeground(notFixed ? QBrush(QColor(0x8a, 0x50, 0x00)) : QBrush());
    }
}

void AnchorTableDock::selectAnchor(int index)
{
    refreshing_ = true;
    if (index < 0 || index >= table_->rowCount())
        table_->clearSelection();
    else
        table_->selectRow(index);
    refreshing_ = false;
}

void AnchorTableDock::onItemChanged(int row, int column)
{
    if (refreshing_ || row < 0 || row >= static_cast<int>(doc_->anchors().anchors.size()))
        return;
    const QString text = table_->item(row, column)->text().trimmed();
    Expected<void> result;
    if (column == kName) {
        result = commands::renameAnchor(*doc_, row, text);
    } else if (column == kLat || column == kLon) {
        bool ok = false;
        const double value = QLocale().toDouble(text, &ok);
        const double value2 = ok ? value : text.toDouble(&ok);
        if (!ok) {
            result = fail(Error::Kind::Parse, tr("“%1” is not a number of degrees.").arg(text));
        } else {
            Geodetic g = doc_->anchors().anchors[static_cast<std::size_t>(row)].position;
            (column == kLat ? g.latDeg : g.lonDeg) = value2;
            result = commands::moveAnchor(*doc_, row, g);
        }
    }
    if (!result) {
        emit message(tr("Anchor %1: %2").arg(row + 1).arg(result.error().toString()));
        // The cell shows the refused text: the row again as the anchor is.
        refreshing_ = true;
        {
            const QSignalBlocker block(table_);
            fillRow(row, doc_->anchors().anchors[static_cast<std::size_t>(row)]);
        }
        refreshing_ = false;
    }
}

}  // namespace sp
