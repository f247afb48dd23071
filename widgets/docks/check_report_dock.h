#pragma once

#include <QDockWidget>
#include <QPointF>

class QLabel;
class QTreeWidget;
class QTreeWidgetItem;

namespace sp {

class MissionDocument;

/// The path-check result: a summary line with the key figures and units, then the planning
/// error (if planning failed), or the findings grouped by kind (errors first) and, inside each
/// kind, by row, with counts: "8 rows: turn radius below r_m", each row one line under it with
/// its worst finding. A farm's hundreds of findings are so a handful of lines, whose groups open
/// on demand. The planning remarks follow as one more group. Activating a finding (or a group:
/// its first finding) asks the map to centre on it. While the plan of the last edit is being made,
/// a line says that the report is of the plan before it.
class CheckReportDock : public QDockWidget {
    Q_OBJECT

public:
    /// A group with at most this many lines is shown open.
    static constexpr int kOpenGroupLines = 10;

    explicit CheckReportDock(MissionDocument* doc, QWidget* parent = nullptr);

    [[nodiscard]] QTreeWidget* tree() const { return tree_; }
    [[nodiscard]] QLabel* summary() const { return summary_; }

signals:
    /// A finding at `local` (local frame, m) was clicked.
    void findingActivated(const QPointF& local);

private:
    void refresh();
    void refreshPlanning();
    void activate(QTreeWidgetItem* item);

    MissionDocument* doc_;
    QLabel* summary_;
    QLabel* planning_;  // says so while the plan of the last edit is being made
    QTreeWidget* tree_;
};

}  // namespace sp
