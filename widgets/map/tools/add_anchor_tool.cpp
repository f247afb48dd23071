#include "add_anchor_tool.h"

#include "commands.h"
#include "mission_document.h"

#include <QCoreApplication>

#include <QMouseEvent>

namespace sp::map {

bool AddAnchorTool::press(const QMouseEvent& event)
{
    if (!host_.addMode() && !(event.modifiers() & Qt::ControlModifier))
        return false;
    addAt(host_.toLocal(event.position().toPoint()));
    return true;
}

void AddAnchorTool::addAt(const QPointF& local)
{
    MissionDocument& doc = host_.toolDocument();
    auto g = doc.localToGeodetic({local.x(), local.y()});
    if (!g) {
        host_.toolMessage(g.error().toString());
        return;
    }
    Anchor a;
    a.position = *g;
    a.fix = FixQuality::Unknown;
    if (auto ok = commands::addAnchor(doc, -1, a); !ok) {
        host_.toolMessage(ok.error().toString());
        return;
    }
    host_.selectAnchor(static_cast<int>(doc.anchors().anchors.size()) - 1);
    host_.toolMessage(QCoreApplication::translate("sp::MapView", "Added anchor %1 at local x %2 m, y %3 m.")
                           .arg(doc.anchors().anchors.back().name)
                           .arg(local.x(), 0, 'f', 2)
                           .arg(local.y(), 0, 'f', 2));
}

}  // namespace sp::map
