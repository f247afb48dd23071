#include "add_anchor_tool.h"

#include "commands.h"
#include "map_view.h"
#include "mission_document.h"

#include <QMouseEvent>

namespace sp::map {

bool AddAnchorTool::press(const QMouseEvent& event)
{
    if (!view_.addMode() && !(event.modifiers() & Qt::ControlModifier))
        return false;
    addAt(view_.mapToScene(event.position().toPoint()));
    return true;
}

void AddAnchorTool::addAt(const QPointF& local)
{
    MissionDocument& doc = *view_.document();
    auto g = doc.localToGeodetic({local.x(), local.y()});
    if (!g) {
        emit view_.message(g.error().toString());
        return;
    }
    Anchor a;
    a.position = *g;
    a.fix = FixQuality::Unknown;
    if (auto ok = commands::addAnchor(doc, -1, a); !ok) {
        emit view_.message(ok.error().toString());
        return;
    }
    view_.selectAnchor(static_cast<int>(doc.anchors().anchors.size()) - 1);
    emit view_.message(MapView::tr("Added anchor %1 at local x %2 m, y %3 m.")
                           .arg(doc.anchors().anchors.back().name)
                           .arg(local.x(), 0, 'f', 2)
                           .arg(local.y(), 0, 'f', 2));
}

}  // namespace sp::map
