#pragma once

#include <QDockWidget>
#include <QPointF>

class QLabel;
class QListWidget;

namespace sp {

class MissionDocument;

/// The path-check result: a summary line with the key figures and units, then the planning
/// error (if planning failed), the findings (errors first) and the planning warnings. Activating
/// a finding asks the map to centre on it.
class CheckReportDock : public QDockWidget {
    Q_OBJECT

public:
    explicit CheckReportDock(MissionDocument* doc, QWidget* parent = nullptr);

    [[nodiscard]] QListWidget* list() const { return list_; }

signals:
    /// A finding at `local` (local frame, m) was clicked.
    void findingActivated(const QPointF& local);

private:
    void refresh();

    MissionDocument* doc_;
    QLabel* summary_;
    QListWidget* list_;
};

}  // namespace sp
