#pragma once

#include "geo/anchor.h"
#include "geo/coordinates.h"

#include <QDockWidget>

#include <optional>
#include <vector>

class QTableWidget;

namespace sp {

class MissionDocument;

/// The anchors as a table (name, lat, lon, E, N, fix). Name, latitude and longitude are editable,
/// each edit a command; the selected row follows the map's selection and the other way round.
/// It follows the document's state at once, and rewrites only the rows whose anchor changed (a
/// drag on a farm of 600 anchors changes one row per move).
class AnchorTableDock : public QDockWidget {
    Q_OBJECT

public:
    explicit AnchorTableDock(MissionDocument* doc, QWidget* parent = nullptr);

    /// Selects row `index` (0-based anchor index; -1 clears) without emitting anchorSelected.
    void selectAnchor(int index);
    [[nodiscard]] QTableWidget* table() const { return table_; }

signals:
    void anchorSelected(int index);
    void message(const QString& text);

private:
    void refresh();
    void fillRow(int row, const Anchor& anchor);
    void onItemChanged(int row, int column);

    MissionDocument* doc_;
    QTableWidget* table_;
    bool refreshing_ = false;
    std::vector<Anchor> shown_;  // what the rows show
    std::optional<int> shownEpsg_;
    std::optional<Projected> shownOrigin_;
};

}  // namespace sp
