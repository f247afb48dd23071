#include "pan_tool.h"


#include <QMouseEvent>

namespace sp::map {

bool PanTool::press(const QMouseEvent& event)
{
    host_.selectAnchor(-1);
    last_ = event.position().toPoint();
    host_.setToolCursor(Qt::ClosedHandCursor);
    return true;
}

void PanTool::move(const QMouseEvent& event)
{
    const QPoint pos = event.position().toPoint();
    host_.panBy(pos - last_);
    last_ = pos;
}

}  // namespace sp::map
