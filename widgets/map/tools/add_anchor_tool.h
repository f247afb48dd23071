#pragma once

#include "map_tool.h"

#include <QPointF>

namespace sp::map {

/// Adds an anchor where the map is clicked: in add mode (MapView::setAddMode) or with Ctrl.
class AddAnchorTool final : public MapTool {
public:
    using MapTool::MapTool;

    bool press(const QMouseEvent& event) override;

    /// Appends an anchor at `local` (m) and selects it.
    void addAt(const QPointF& local);
};

}  // namespace sp::map
