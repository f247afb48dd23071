#pragma once

// The robot as its telemetry reports it, on the map's "Robot (live)" layer: a marker with its
// heading and a trail of its last positions that fades with age. Private to sp_map.

#include <QColor>
#include <QGraphicsItem>
#include <QPointF>

#include <deque>
#include <optional>

namespace sp::map {

/// The live robot's colour: Okabe-Ito bluish green, apart from the simulated robot's blue and the
/// planned path's black, so that the real robot and the simulated one are never confused.
[[nodiscard]] inline QColor liveRobotColour() { return QColor(0x00, 0x9E, 0x73); }

/// The marker: a circle with an arrow along the heading, of constant size on screen.
class LiveRobotMarker : public QGraphicsItem {
public:
    explicit LiveRobotMarker(QGraphicsItem* parent = nullptr);

    /// Heading, rad counter-clockwise from the local +x (east) axis; empty draws no arrow.
    void setHeading(std::optional<double> psi);
    /// A stale marker (no telemetry any more: heartbeat or port lost) is drawn hollow and dashed.
    void setStale(bool stale);
    [[nodiscard]] bool isStale() const { return stale_; }

    [[nodiscard]] QRectF boundingRect() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

private:
    bool hasHeading_ = false;
    bool stale_ = false;
};

/// The trail and the marker, in the local frame (m). The trail keeps the last `maxPoints`
/// positions at least `minStepM` apart; older segments are drawn fainter.
class LiveRobotItem : public QGraphicsItem {
public:
    static constexpr int kDefaultMaxPoints = 600;    // a minute at 10 Hz
    static constexpr double kDefaultMinStepM = 0.02;  // finer than the map resolves at field scale

    explicit LiveRobotItem(QGraphicsItem* parent = nullptr);

    /// The robot is at `local` (m, local frame) heading `psi` (rad from +x, counter-clockwise).
    void addFix(const QPointF& local, std::optional<double> psi);
    void clearTrail();
    void setStale(bool stale) { marker_->setStale(stale); }
    [[nodiscard]] bool isStale() const { return marker_->isStale(); }
    void setMaxPoints(int n);

    [[nodiscard]] QPointF position() const { return marker_->pos(); }
    [[nodiscard]] std::optional<double> heading() const { return psi_; }
    [[nodiscard]] int trailPoints() const { return static_cast<int>(trail_.size()); }

    [[nodiscard]] QRectF boundingRect() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

private:
    void updateBounds();

    LiveRobotMarker* marker_;
    std::deque<QPointF> trail_;
    std::optional<double> psi_;
    int maxPoints_ = kDefaultMaxPoints;
    double minStepM_ = kDefaultMinStepM;
    QRectF bounds_;
};

}  // namespace sp::map
