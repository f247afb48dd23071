#pragma once

// The map's interaction, as QGIS's map tools (QgsMapTool, QgsMapToolPan): one small class per
// gesture. MapView offers each left-button press to its tools in order (drag an anchor, add an
// anchor, pan); the first that takes it gets the moves and the release of that gesture.

class QMouseEvent;

namespace sp {

class MapView;

namespace map {

class MapTool {
public:
    explicit MapTool(MapView& view)
        : view_(view)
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
    MapView& view_;
};

}  // namespace map
}  // namespace sp
