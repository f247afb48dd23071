#include "anchors_layer.h"

#include "label_placer.h"
#include "map_items.h"
#include "map_palette.h"
#include "mission_document.h"

#include <QPainter>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace sp::map {

namespace {

bool sameAnchor(const Anchor& a, const Anchor& b)
{
    return a.position == b.position && a.name == b.name && a.fix == b.fix;
}

}  // namespace

AnchorsLayer::AnchorsLayer(QGraphicsScene* scene, double z)
    : MapLayer(scene, z)
    , item_(new LayerPaintItem([this](QPainter* p, const QRectF& exposed, double ppm) { paint(p, exposed, ppm); }, root()))
{
}

int AnchorsLayer::featureCount() const
{
    return static_cast<int>(std::count_if(local_.begin(), local_.end(), [](const auto& p) { return p.has_value(); }));
}

void AnchorsLayer::update(const MapContext& context, Changes changes)
{
    if (changes & Change::Selection && context.selectedAnchor != selected_) {
        selected_ = context.selectedAnchor;
        item_->update();
    }
    if (!(changes & Change::Anchors) || !context.doc)
        return;
    const MissionDocument& doc = *context.doc;
    const auto& anchors = doc.anchors().anchors;
    const bool newFrame = doc.settings().epsg != epsg_ || doc.settings().origin != origin_;
    const bool sameCount = anchors.size() == anchors_.size();
    epsg_ = doc.settings().epsg;
    origin_ = doc.settings().origin;
    lastReprojected_ = 0;
    local_.resize(anchors.size());
    for (std::size_t i = 0; i < anchors.size(); ++i) {
        if (!newFrame && sameCount && sameAnchor(anchors[i], anchors_[i]))
            continue;
        // After an insertion or a deletion the indices shift: every anchor is looked at again,
        // but one that only moved up or down the list keeps its projection.
        if (!newFrame && !sameCount && i < anchors_.size() && anchors[i].position == anchors_[i].position)
            continue;
        auto l = doc.geodeticToLocal(anchors[i].position);
        local_[i] = l ? std::optional<QPointF>(QPointF(l->x(), l->y())) : std::nullopt;
        ++lastReprojected_;
    }
    anchors_ = anchors;
    if (!sameCount || newFrame)
        measureSpacing();
    bounds_ = {};
    for (const auto& p : local_)
        if (p)
            bounds_ = bounds_.isNull() ? QRectF(*p, QSizeF(0.01, 0.01)) : bounds_.united(QRectF(*p, QSizeF(0.01, 0.01)));
    if (selected_ >= static_cast<int>(anchors_.size()))
        selected_ = -1;
    item_->setBounds(bounds_);
    item_->update();
}

void AnchorsLayer::measureSpacing()
{
    // Median nearest-neighbour distance: sort by x, then look only as far along x as the best
    // distance found so far (a few neighbours each on a field of rows).
    std::vector<QPointF> pts;
    for (const auto& p : local_)
        if (p)
            pts.push_back(*p);
    if (pts.size() < 2) {
        medianSpacingM_ = 1e9;
        return;
    }
    std::sort(pts.begin(), pts.end(), [](const QPointF& a, const QPointF& b) { return a.x() < b.x(); });
    std::vector<double> nearest(pts.size(), 1e18);
    for (std::size_t i = 0; i < pts.size(); ++i)
        for (std::size_t j = i + 1; j < pts.size() && pts[j].x() - pts[i].x() < std::max(nearest[i], 0.0); ++j) {
            const double d = std::hypot(pts[j].x() - pts[i].x(), pts[j].y() - pts[i].y());
            nearest[i] = std::min(nearest[i], d);
            nearest[j] = std::min(nearest[j], d);
        }
    std::nth_element(nearest.begin(), nearest.begin() + static_cast<std::ptrdiff_t>(nearest.size() / 2), nearest.end());
    medianSpacingM_ = std::max(nearest[nearest.size() / 2], 1e-3);
}

double AnchorsLayer::radiusAt(double pixelsPerMetre) const
{
    return std::clamp(0.45 * medianSpacingM_ * pixelsPerMetre, kMinRadiusPx, kRadiusPx);
}

std::optional<QPointF> AnchorsLayer::position(int index) const
{
    if (index < 0 || index >= static_cast<int>(local_.size()))
        return std::nullopt;
    return local_[static_cast<std::size_t>(index)];
}

int AnchorsLayer::anchorAt(const QPointF& scenePos, double pixelsPerMetre) const
{
    if (!isVisible() || pixelsPerMetre <= 0.0)
        return -1;
    const double reach = (radiusAt(pixelsPerMetre) + 3.0) / pixelsPerMetre;
    int best = -1;
    double bestD = reach;
    for (std::size_t i = 0; i < local_.size(); ++i) {
        if (!local_[i])
            continue;
        const double d = std::hypot(local_[i]->x() - scenePos.x(), local_[i]->y() - scenePos.y());
        // The selected anchor wins a tie, so that a crowded one stays grabbable once chosen.
        if (d < bestD || (d <= bestD && static_cast<int>(i) == selected_)) {
            bestD = d;
            best = static_cast<int>(i);
        }
    }
    return best;
}

void AnchorsLayer::paint(QPainter* painter, const QRectF& exposed, double ppm)
{
    labelsDrawn_ = 0;
    const double r = radiusAt(ppm);
    const QRectF area = exposed.adjusted(-80.0 / ppm, -30.0 / ppm, 30.0 / ppm, 30.0 / ppm);
    const QTransform toScreen = painter->worldTransform();
    painter->save();
    painter->resetTransform();
    for (std::size_t i = 0; i < local_.size(); ++i) {
        if (!local_[i] || !area.contains(*local_[i]))
            continue;
        painter->save();
        painter->translate(toScreen.map(*local_[i]));
        paintMarker(painter, MarkerShape::Circle, mapcolors::anchor(), r, static_cast<int>(i) == selected_);
        painter->restore();
    }
    // Names: bold, above right of the marker; the selected anchor's first, then in list order,
    // each only where it overlaps no name placed before it.
    QFont bold = painter->font();
    bold.setBold(true);
    painter->setFont(bold);
    painter->setPen(mapcolors::anchor().darker(130));
    const QFontMetricsF fm(bold);
    LabelPlacer placer;
    std::vector<std::size_t> order(local_.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    if (selected_ >= 0 && selected_ < static_cast<int>(order.size()))
        std::rotate(order.begin(), order.begin() + selected_, order.begin() + selected_ + 1);
    for (std::size_t i : order) {
        if (!labelsShown_)
            break;
        if (!local_[i] || !area.contains(*local_[i]))
            continue;
        const QPointF d = toScreen.map(*local_[i]);
        const QRectF box(d + QPointF(r + 1.5, -r - fm.height()), fm.size(0, anchors_[i].name));
        if (!placer.place(box))
            continue;
        painter->drawText(box.bottomLeft() - QPointF(0, fm.descent()), anchors_[i].name);
        ++labelsDrawn_;
    }
    painter->restore();
}

void AnchorsLayer::drawLegendSymbol(QPainter* painter, const QPointF& s) const
{
    painter->save();
    painter->translate(s);
    paintMarker(painter, MarkerShape::Circle, mapcolors::anchor(), 6.0);
    painter->restore();
}

QString AnchorsLayer::toolTipAt(const QPointF& scenePos, double pixelsPerMetre) const
{
    const int i = anchorAt(scenePos, pixelsPerMetre);
    if (i < 0)
        return {};
    const Anchor& a = anchors_[static_cast<std::size_t>(i)];
    return tr("Surveyed anchor %1 (%2)\nlat %3°, lon %4°\ndrag to move, Delete to remove")
        .arg(a.name, toString(a.fix))
        .arg(a.position.latDeg, 0, 'f', 9)
        .arg(a.position.lonDeg, 0, 'f', 9);
}

}  // namespace sp::map
