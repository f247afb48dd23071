#pragma once

#include "map_tool.h"

#include <QPointF>

namespace sp::map {

/// Drags the anchor under the press. Every move is a commands::moveAnchor with this drag's
/// gesture number, so that one drag is one undo step and two drags are two; the anchor moves at
/// once and its plan follows (MissionDocument).
class DragAnchorTool final : public MapTool {
public:
    using MapTool::MapTool;

    bool press(const QMouseEvent& event) override;
    void move(const QMouseEvent& event) override;
    void release(const QMouseEvent& event) override;

    /// Moves anchor `index` to `local` (m) as a drag's move does.
    void moveAnchor(int index, const QPointF& local);
    /// The next moveAnchor starts a new undo step.
    void beginGesture() { ++gesture_; }

private:
    int index_ = -1;
    int gesture_ = 0;
};

}  // namespace sp::map
