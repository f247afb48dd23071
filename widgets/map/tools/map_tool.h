#pragma once

// The map's interaction, as QGIS's map tools (QgsMapTool, QgsMapToolPan): one small class per
// gesture. MapView offers each left-button press to its tools in order (drag an anchor, add an
// anchor, pan); the first that takes it gets the moves and the release of that gesture. A tool
// knows the view only through MapToolHost, what a tool may ask of a map.

#include <QCursor>
#include <QPoint>
#include <QPointF>
#include <QString>

class QMouseEvent;

namespace sp {

class MissionDocument;

namespace map {

/// What the map offers its tools (MapView implements it).
class MapToolHost {
public:
    virtual ~MapToolHost() = default;

    [[nodiscard]] virtual MissionDocument& toolDocument() const = 0;
    /// Viewport pixels -> local frame (m).
    [[nodiscard]] virtual QPointF toLocal(const QPoint& viewportPos) const = 0;
    /// The anchor whose marker is at `viewportPos`, or -1.
    [[nodiscard]] virtual int anchorAt(const QPoint& viewportPos) const = 0;
    virtual void selectAnchor(int index) = 0;
    [[nodiscard]] virtual bool addMode() const = 0;
    /// Moves the view by `delta` viewport pixels.
    virtual void panBy(const QPoint& delta) = 0;
    virtual void setToolCursor(const QCursor& cursor) = 0;
    /// A message for the status bar (a refused edit, an added anchor).
    virtual void toolMessage(const QString& text) = 0;
};

class MapTool {
public:
    explicit MapTool(MapToolHost& host)
        : host_(host)
    {
    }
    virtual ~MapTool() = default;
    MapTool(const MapTool&) = delete;
    MapTool& operator=(const MapTool&) = delete;

    /// A left-button press at event.position() (viewport pixels): true takes the gesture.
    virtual bool press(const QMouseEvent& event) = 0;
    virtual void move(const QMouseEvent&) {}
    virtual void release(const QMouseEvent&) {}

protected:
    MapToolHost& host_;
};

}  // namespace map
}  // namespace sp
