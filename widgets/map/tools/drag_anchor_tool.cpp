#include "drag_anchor_tool.h"

#include "commands.h"
#include "map_view.h"
#include "mission_document.h"

#include <QMouseEvent>

namespace sp::map {

bool DragAnchorTool::press(const QMouseEvent& event)
{
    const int hit = view_.anchorAt(event.position().toPoint());
    if (hit < 0)
        return false;
    view_.selectAnchor(hit);
    index_ = hit;
    beginGesture();
    view_.viewport()->setCursor(Qt::ClosedHandCursor);
    return true;
}

void DragAnchorTool::move(const QMouseEvent& event)
{
    if (index_ >= 0)
        moveAnchor(index_, view_.mapToScene(event.position().toPoint()));
}

void DragAnchorTool::release(const QMouseEvent&)
{
    index_ = -1;
}

void DragAnchorTool::moveAnchor(int index, const QPointF& local)
{
    MissionDocument& doc = *view_.document();
    if (index < 0 || index >= static_cast<int>(doc.anchors().anchors.size()))
        return;
    const double h = doc.anchors().anchors[static_cast<std::size_t>(index)].position.heightM;
    auto g = doc.localToGeodetic({local.x(), local.y()}, h);
    if (!g) {
        emit view_.message(g.error().toString());
        return;
    }
    if (auto ok = commands::moveAnchor(doc, index, *g, gesture_); !ok)
        emit view_.message(ok.error().toString());
}

}  // namespace sp::map
