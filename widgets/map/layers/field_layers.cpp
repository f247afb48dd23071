#include "field_layers.h"

#include "map_items.h"
#include "map_palette.h"
#include "mission/mission.h"

#include <QPainter>

#include <algorithm>
#include <cmath>

namespace sp::map {

namespace {

QPointF qp(const Eigen::Vector2d& v)
{
    return {v.x(), v.y()};
}

Eigen::Vector2d ev(const QPointF& p)
{
    return {p.x(), p.y()};
}

// The edge of a bed on one side (+1 left of start -> end, -1 right), offset sideways by `extra`.
std::pair<Eigen::Vector2d, Eigen::Vector2d> bedEdge(const Bed& bed, double side, double extra = 0.0)
{
    const Eigen::Vector2d dir = (bed.end - bed.start).normalized();
    const Eigen::Vector2d n(-dir.y(), dir.x());
    const Eigen::Vector2d off = n * side * (bed.width / 2 + extra);
    return {bed.start + off, bed.end + off};
}

QPolygonF quad(const std::pair<Eigen::Vector2d, Eigen::Vector2d>& a, const std::pair<Eigen::Vector2d, Eigen::Vector2d>& b)
{
    // Order b so that the polygon does not cross itself whatever the beds' driving directions.
    const bool flip = (b.first - a.second).norm() < (b.second - a.second).norm();
    const Eigen::Vector2d b1 = flip ? b.first : b.second;
    const Eigen::Vector2d b2 = flip ? b.second : b.first;
    return QPolygonF({qp(a.first), qp(a.second), qp(b1), qp(b2)});
}

bool sameBeds(const std::vector<Bed>& a, const std::vector<Bed>& b)
{
    if (a.size() != b.size())
        return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (a[i].start != b[i].start || a[i].end != b[i].end || a[i].width != b[i].width)
            return false;
    return true;
}

const std::vector<Bed>& noBeds()
{
    static const std::vector<Bed> none;
    return none;
}

// The furrow between each pair of neighbouring beds, and one beyond each outermost bed, as the
// field boundary has it.
std::vector<QPolygonF> furrowPolygons(const std::vector<Bed>& beds, double wp)
{
    std::vector<QPolygonF> out;
    for (std::size_t i = 0; i < beds.size(); ++i) {
        const Bed& bed = beds[i];
        if (i + 1 < beds.size()) {
            const Bed& next = beds[i + 1];
            const double side = bed.lateralOffset(next.start) >= 0 ? 1.0 : -1.0;
            const double nextSide = next.lateralOffset(bed.start) >= 0 ? 1.0 : -1.0;
            out.push_back(quad(bedEdge(bed, side), bedEdge(next, nextSide)));
        }
        const bool first = i == 0, last = i + 1 == beds.size();
        if (first || last) {
            for (double s : {1.0, -1.0}) {
                bool outer = beds.size() == 1;
                if (!outer && first)
                    outer = (bed.lateralOffset(beds[1].start) >= 0) != (s > 0);
                if (!outer && last && beds.size() > 1)
                    outer = outer || (bed.lateralOffset(beds[i - 1].start) >= 0) != (s > 0);
                if (outer)
                    out.push_back(quad(bedEdge(bed, s), bedEdge(bed, s, wp)));
            }
        }
    }
    return out;
}

}  // namespace

// --- beds ------------------------------------------------------------------------------------

BedsLayer::BedsLayer(QGraphicsScene* scene, double z)
    : MapLayer(scene, z)
    , item_(new PolygonSetItem(mapcolors::bed(), cosmeticPen(mapcolors::bed().darker(120), 1.0), root()))
{
}

void BedsLayer::update(const MapContext& context, Changes changes)
{
    if (!(changes & Change::Plan))
        return;
    const std::vector<Bed>& beds = context.mission ? context.mission->field.beds() : noBeds();
    if (sameBeds(beds, beds_))
        return;
    beds_ = beds;
    std::vector<QPolygonF> polygons;
    polygons.reserve(beds_.size());
    for (const Bed& bed : beds_)
        polygons.push_back(quad(bedEdge(bed, 1.0), bedEdge(bed, -1.0)));
    item_->setPolygons(std::move(polygons));
}

void BedsLayer::drawLegendSymbol(QPainter* painter, const QPointF& s) const
{
    painter->setPen(Qt::NoPen);
    painter->setBrush(mapcolors::bed());
    painter->drawRect(QRectF(s.x() - 10, s.y() - 6, 20, 12));
}

QString BedsLayer::toolTipAt(const QPointF& scenePos, double) const
{
    for (std::size_t i = 0; i < beds_.size(); ++i) {
        const Bed& bed = beds_[i];
        const double along = bed.along(ev(scenePos));
        if (bed.contains(ev(scenePos)) && along >= 0.0 && along <= bed.length())
            return tr("Bed %1: %2 m long, %3 m wide").arg(i + 1).arg(bed.length(), 0, 'f', 2).arg(bed.width, 0, 'f', 2);
    }
    return {};
}

// --- furrows ---------------------------------------------------------------------------------

FurrowsLayer::FurrowsLayer(QGraphicsScene* scene, double z)
    : MapLayer(scene, z)
    , item_(new PolygonSetItem(mapcolors::furrow(), Qt::NoPen, root()))
{
}

void FurrowsLayer::update(const MapContext& context, Changes changes)
{
    if (!(changes & Change::Plan))
        return;
    const std::vector<Bed>& beds = context.mission ? context.mission->field.beds() : noBeds();
    const double wp = context.mission ? context.mission->field.params().wp : 0.0;
    if (sameBeds(beds, beds_) && wp == wp_)
        return;
    beds_ = beds;
    wp_ = wp;
    item_->setPolygons(furrowPolygons(beds_, wp_));
}

int FurrowsLayer::featureCount() const
{
    return static_cast<int>(item_->polygons().size());
}

void FurrowsLayer::drawLegendSymbol(QPainter* painter, const QPointF& s) const
{
    painter->setPen(Qt::NoPen);
    painter->setBrush(mapcolors::furrow().darker(105));
    painter->drawRect(QRectF(s.x() - 10, s.y() - 6, 20, 12));
}

QString FurrowsLayer::toolTipAt(const QPointF& scenePos, double) const
{
    for (const QPolygonF& p : item_->polygons())
        if (p.containsPoint(scenePos, Qt::OddEvenFill))
            return tr("Furrow, %1 m wide").arg(wp_, 0, 'f', 3);
    return {};
}

// --- boundary --------------------------------------------------------------------------------

BoundaryLayer::BoundaryLayer(QGraphicsScene* scene, double z)
    : MapLayer(scene, z)
{
}

void BoundaryLayer::update(const MapContext& context, Changes changes)
{
    if (!(changes & Change::Plan))
        return;
    QPolygonF boundary;
    if (context.mission)
        for (const auto& v : context.mission->field.boundary())
            boundary << qp(v);
    const double wb = context.mission ? context.mission->field.params().wb : 0.0;
    if (boundary == boundary_ && wb == wb_)
        return;
    boundary_ = boundary;
    wb_ = wb;
    delete item_;
    item_ = nullptr;
    if (boundary_.isEmpty())
        return;
    // A closed polyline, drawn as segments (LodPolyline::draw): a dashed polygon outline was
    // the dearest thing on the map, stroked by QDashStroker at every frame.
    QPolygonF ring = boundary_;
    ring << boundary_.front();
    item_ = new LodPolylineItem(std::make_shared<const LodPolyline>(ring), cosmeticPen(mapcolors::boundary(), 1.5, Qt::DashLine), root());
}

void BoundaryLayer::drawLegendSymbol(QPainter* painter, const QPointF& s) const
{
    painter->setPen(QPen(mapcolors::boundary(), 1.5, Qt::DashLine));
    painter->drawLine(s - QPointF(10, 0), s + QPointF(10, 0));
}

QString BoundaryLayer::toolTipAt(const QPointF& scenePos, double pixelsPerMetre) const
{
    if (boundary_.size() < 2 || pixelsPerMetre <= 0.0)
        return {};
    const double near = 5.0 / pixelsPerMetre;  // within 5 px of the dashed line
    for (qsizetype i = 0; i < boundary_.size(); ++i) {
        const QPointF a = boundary_[i], b = boundary_[(i + 1) % boundary_.size()];
        const QPointF ab = b - a, ap = scenePos - a;
        const double len2 = QPointF::dotProduct(ab, ab);
        const double u = len2 > 0.0 ? std::clamp(QPointF::dotProduct(ap, ab) / len2, 0.0, 1.0) : 0.0;
        const QPointF d = ap - ab * u;
        if (std::hypot(d.x(), d.y()) <= near)
            return tr("Field boundary: headland %1 m beyond the bed ends").arg(wb_, 0, 'f', 2);
    }
    return {};
}

}  // namespace sp::map
