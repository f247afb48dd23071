#include "pan_tool.h"

#include "map_view.h"

#include <QMouseEvent>

namespace sp::map {

bool PanTool::press(const QMouseEvent& event)
{
    view_.selectAnchor(-1);
    last_ = event.position().toPoint();
    view_.viewport()->setCursor(Qt::ClosedHandCursor);
    return true;
}

void PanTool::move(const QMouseEvent& event)
{
    const QPoint pos = event.position().toPoint();
    view_.panBy(pos - last_);
    last_ = pos;
}

}  // namespace sp::map
