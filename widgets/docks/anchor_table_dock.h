#pragma once

#include <QDockWidget>

class QTableWidget;

namespace sp {

class MissionDocument;

/// The anchors as a table (name, lat, lon, E, N, fix). Name, latitude and longitude are editable,
/// each edit a command; the selected row follows the map's selection and the other way round.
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
    void onItemChanged(int row, int column);

    MissionDocument* doc_;
    QTableWidget* table_;
    bool refreshing_ = false;
};

}  // namespace sp
