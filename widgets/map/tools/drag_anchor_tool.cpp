#include "drag_anchor_tool.h"

#include "commands.h"
#include "mission_document.h"

#include <QMouseEvent>

namespace sp::map {

bool DragAnchorTool::press(const QMouseEvent& event)
{
    const int hit = host_.anchorAt(event.position().toPoint());
    if (hit < 0)
        return false;
    host_.selectAnchor(hit);
    index_ = hit;
    beginGesture();
    host_.setToolCursor(Qt::ClosedHandCursor);
    return true;
}

void DragAnchorTool::move(const QMouseEvent& event)
{
    if (index_ >= 0)
        moveAnchor(index_, host_.toLocal(event.position().toPoint()));
}

void DragAnchorTool::release(const QMouseEvent&)
{
    index_ = -1;
}

void DragAnchorTool::moveAnchor(int index, const QPointF& local)
{
    MissionDocument& doc = host_.toolDocument();
    if (index < 0 || index >= static_cast<int>(doc.anchors().anchors.size()))
        return;
    const double h = doc.anchors().anchors[static_cast<std::size_t>(index)].position.heightM;
    auto g = doc.localToGeodetic({local.x(), local.y()}, h);
    if (!g) {
        host_.toolMessage(g.error().toString());
        return;
    }
    if (auto ok = commands::moveAnchor(doc, index, *g, gesture_); !ok)
        host_.toolMessage(ok.error().toString());
}

}  // namespace sp::map
