#include "metrics_table.h"

#include <QHeaderView>
#include <QLocale>

#include <algorithm>
#include <cmath>

namespace sp {

namespace {

struct Row {
    const char* label;
    const char* tip;
    double (*value)(const SimMetrics&);
    int decimals;
};

// Lengths in cm: the differences that matter between runs are millimetres.
constexpr Row kRowDefs[MetricsTable::kRows] = {
    {QT_TRANSLATE_NOOP("sp::MetricsTable", "Cross-track RMS (cm)"),
     QT_TRANSLATE_NOOP("sp::MetricsTable", "Root mean square of the distance to the closest point of the path, whole run, cm"),
     [](const SimMetrics& m) { return m.crossTrackRmsM * 100.0; }, 2},
    {QT_TRANSLATE_NOOP("sp::MetricsTable", "Cross-track max (cm)"),
     QT_TRANSLATE_NOOP("sp::MetricsTable", "Largest distance to the closest point of the path, whole run, cm"),
     [](const SimMetrics& m) { return m.crossTrackMaxM * 100.0; }, 2},
    {QT_TRANSLATE_NOOP("sp::MetricsTable", "Min. lane margin (cm)"),
     QT_TRANSLATE_NOOP("sp::MetricsTable", "Closest a wheel track came to a bed edge on the rows, cm; below 0 a wheel ran onto the bed"),
     [](const SimMetrics& m) { return m.minLaneMarginM * 100.0; }, 2},
    {QT_TRANSLATE_NOOP("sp::MetricsTable", "Steering TV (rad/s)"),
     QT_TRANSLATE_NOOP("sp::MetricsTable", "Chattering: total variation of the commanded steering angles per second, front + rear, rad/s"),
     [](const SimMetrics& m) { return m.steerTvRadPerS; }, 3},
    {QT_TRANSLATE_NOOP("sp::MetricsTable", "Steering > 2 Hz (%)"),
     QT_TRANSLATE_NOOP("sp::MetricsTable", "Chattering: share of the commanded steering power above 2 Hz, %"),
     [](const SimMetrics& m) { return m.steerHfShare * 100.0; }, 1},
};

}  // namespace

MetricsTable::MetricsTable(QWidget* parent)
    : QTableWidget(kRows, 3, parent)
{
    setHorizontalHeaderLabels({tr("Current"), tr("Previous"), tr("Baseline")});
    for (int r = 0; r < kRows; ++r) {
        auto* header = new QTableWidgetItem(tr(kRowDefs[r].label));
        header->setToolTip(tr(kRowDefs[r].tip));
        setVerticalHeaderItem(r, header);
        for (int c = 0; c < 3; ++c) {
            auto* item = new QTableWidgetItem(QStringLiteral("–"));
            item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
            item->setFlags(Qt::ItemIsEnabled);
            item->setToolTip(tr(kRowDefs[r].tip));
            setItem(r, c, item);
        }
    }
    horizontalHeaderItem(Current)->setToolTip(tr("The run with the gains and disturbances set now"));
    horizontalHeaderItem(Previous)->setToolTip(tr("The run before the last change (drawn faded)"));
    horizontalHeaderItem(Baseline)->setToolTip(tr("The baseline controller with its default gains, same path and disturbances"));
    horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    setEditTriggers(NoEditTriggers);
    setWordWrap(false);
    QFont small = font();
    small.setPointSizeF(std::max(7.0, small.pointSizeF() - 0.5));
    setFont(small);
    setSelectionMode(NoSelection);
    setFocusPolicy(Qt::NoFocus);
    setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Fixed);
}

QSize MetricsTable::sizeHint() const
{
    int h = horizontalHeader()->sizeHint().height() + 2 * frameWidth();
    for (int r = 0; r < kRows; ++r)
        h += verticalHeader()->sectionSizeHint(r);
    return {QTableWidget::sizeHint().width(), h};
}

void MetricsTable::setColumn(Column column, const std::optional<SimMetrics>& metrics, bool pending)
{
    // No thousands separator: a narrow column keeps "2820.41" whole where "2,820.41" is cut.
    QLocale locale;
    locale.setNumberOptions(QLocale::OmitGroupSeparator);
    for (int r = 0; r < kRows; ++r) {
        QString text = pending ? tr("…") : QStringLiteral("–");
        if (metrics) {
            const double v = kRowDefs[r].value(*metrics);
            text = std::isfinite(v) ? locale.toString(v, 'f', kRowDefs[r].decimals) : tr("none");
        }
        item(r, column)->setText(text);
    }
}

void MetricsTable::setBaselineName(const QString& name)
{
    horizontalHeaderItem(Baseline)->setToolTip(tr("Baseline: %1 with its default gains, same path and disturbances").arg(name));
}

QString MetricsTable::cellText(int row, Column column) const
{
    const QTableWidgetItem* i = item(row, column);
    return i ? i->text() : QString();
}

}  // namespace sp
