#pragma once

#include "map_tool.h"

#include <QPoint>

namespace sp::map {

/// Pans the map with the mouse; a press on empty map also clears the selection. It takes every
/// press the other tools leave, so it comes last.
class PanTool final : public MapTool {
public:
    using MapTool::MapTool;

    bool press(const QMouseEvent& event) override;
    void move(const QMouseEvent& event) override;

private:
    QPoint last_;
};

}  // namespace sp::map
