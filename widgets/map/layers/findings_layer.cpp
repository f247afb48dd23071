#include "findings_layer.h"

#include "map_items.h"
#include "map_palette.h"
#include "mission/mission.h"
#include "mission_document.h"

#include <QHash>
#include <QPainter>

#include <algorithm>
#include <cmath>

namespace sp::map {

namespace {

constexpr int kToolTipLines = 6;

}  // namespace

FindingsLayer::FindingsLayer(QGraphicsScene* scene, double z)
    : MapLayer(scene, z)
    , item_(new LayerPaintItem([this](QPainter* p, const QRectF& exposed, double ppm) { paint(p, exposed, ppm); }, root()))
{
}

void FindingsLayer::update(const MapContext& context, Changes changes)
{
    if (!(changes & Change::Plan))
        return;
    std::vector<Finding> findings;
    if (context.mission) {
        for (const PathFinding& f : context.mission->report.findings) {
            const bool error = f.severity == PathFinding::Severity::Error;
            Finding out{QPointF(f.position.x(), f.position.y()), error, f.message, {}};
            const Projected p = context.doc ? context.doc->localToProjected(f.position) : Projected{};
            out.toolTip = tr("%1: %2\nat t = %3 s, local x %4 m, y %5 m (E %6 m, N %7 m)")
                              .arg(error ? tr("Error") : tr("Warning"), f.message)
                              .arg(f.tS, 0, 'f', 2)
                              .arg(f.position.x(), 0, 'f', 2)
                              .arg(f.position.y(), 0, 'f', 2)
                              .arg(p.easting, 0, 'f', 2)
                              .arg(p.northing, 0, 'f', 2);
            findings.push_back(std::move(out));
        }
    }
    const bool same = findings.size() == findings_.size()
                      && std::equal(findings.begin(), findings.end(), findings_.begin(),
                                    [](const Finding& a, const Finding& b) { return a.position == b.position && a.toolTip == b.toolTip; });
    if (same)
        return;
    findings_ = std::move(findings);
    QRectF bounds;
    for (const Finding& f : findings_)
        bounds = bounds.united(QRectF(f.position, QSizeF(1e-3, 1e-3)));
    item_->setBounds(bounds);
    item_->update();
}

std::vector<FindingsLayer::Cluster> FindingsLayer::clusters(const QRectF& area, double ppm) const
{
    const double cell = kClusterPx / ppm;
    QHash<quint64, std::size_t> index;  // cell -> cluster
    std::vector<Cluster> out;
    for (std::size_t i = 0; i < findings_.size(); ++i) {
        const Finding& f = findings_[i];
        if (!area.contains(f.position))
            continue;
        const auto cx = static_cast<qint32>(std::floor(f.position.x() / cell));
        const auto cy = static_cast<qint32>(std::floor(f.position.y() / cell));
        const quint64 key = (static_cast<quint64>(static_cast<quint32>(cx)) << 32) | static_cast<quint32>(cy);
        auto it = index.find(key);
        if (it == index.end()) {
            it = index.insert(key, out.size());
            out.push_back(Cluster{i, 0, 0, {}});
        }
        Cluster& c = out[*it];
        if (f.error && !findings_[c.representative].error)
            c.representative = i;
        ++c.count;
        c.errors += f.error ? 1 : 0;
        c.members.push_back(i);
    }
    return out;
}

void FindingsLayer::paint(QPainter* painter, const QRectF& exposed, double ppm)
{
    const double pad = (kClusterPx + kRadiusPx) / ppm;
    const auto shown = clusters(exposed.adjusted(-pad, -pad, pad, pad), ppm);
    markersDrawn_ = static_cast<int>(shown.size());
    const QTransform toScreen = painter->worldTransform();
    painter->save();
    painter->resetTransform();
    QFont font = painter->font();
    font.setBold(true);
    font.setPointSizeF(font.pointSizeF() * 0.85);
    painter->setFont(font);
    const QFontMetricsF fm(font);
    for (const Cluster& c : shown) {
        const Finding& f = findings_[c.representative];
        const QPointF d = toScreen.map(f.position);
        painter->save();
        painter->translate(d);
        paintMarker(painter, f.error ? MarkerShape::CrossInRing : MarkerShape::Triangle, mapcolors::violation(), kRadiusPx);
        painter->restore();
        if (c.count > 1) {
            // The count on a white badge below right of the marker.
            const QString n = QString::number(c.count);
            const QRectF badge(d + QPointF(kRadiusPx - 2.0, 2.0), QSizeF(fm.horizontalAdvance(n) + 6.0, fm.height()));
            painter->setPen(QPen(mapcolors::violation(), 1.0));
            painter->setBrush(QColor(255, 255, 255, 230));
            painter->drawRoundedRect(badge, 3, 3);
            painter->setPen(mapcolors::violation().darker(130));
            painter->drawText(badge, Qt::AlignCenter, n);
        }
    }
    painter->restore();
}

void FindingsLayer::drawLegendSymbol(QPainter* painter, const QPointF& s) const
{
    painter->save();
    painter->translate(s - QPointF(6, 0));
    paintMarker(painter, MarkerShape::CrossInRing, mapcolors::violation(), 6.0);
    painter->restore();
    painter->save();
    painter->translate(s + QPointF(9, 0));
    paintMarker(painter, MarkerShape::Triangle, mapcolors::violation(), 6.0);
    painter->restore();
}

QString FindingsLayer::toolTipAt(const QPointF& scenePos, double pixelsPerMetre) const
{
    if (findings_.empty() || pixelsPerMetre <= 0.0)
        return {};
    const double cell = kClusterPx / pixelsPerMetre;
    const double reach = (kRadiusPx + 3.0) / pixelsPerMetre;
    // The clusters near the cursor, exactly as painted: whole cells around it.
    const double x0 = (std::floor((scenePos.x() - reach) / cell) - 1) * cell;
    const double y0 = (std::floor((scenePos.y() - reach) / cell) - 1) * cell;
    const double x1 = (std::floor((scenePos.x() + reach) / cell) + 2) * cell;
    const double y1 = (std::floor((scenePos.y() + reach) / cell) + 2) * cell;
    const Cluster* best = nullptr;
    double bestD = reach;
    const auto near = clusters(QRectF(QPointF(x0, y0), QPointF(x1, y1)), pixelsPerMetre);
    for (const Cluster& c : near) {
        const QPointF p = findings_[c.representative].position;
        const double d = std::hypot(p.x() - scenePos.x(), p.y() - scenePos.y());
        if (d <= bestD) {
            bestD = d;
            best = &c;
        }
    }
    if (!best)
        return {};
    if (best->count == 1)
        return findings_[best->representative].toolTip;
    QStringList lines;
    lines << tr("%n findings here (%1 errors); zoom in to tell them apart:", nullptr, best->count).arg(best->errors);
    for (std::size_t k = 0; k < best->members.size() && k < static_cast<std::size_t>(kToolTipLines); ++k) {
        const Finding& f = findings_[best->members[k]];
        lines << (f.error ? tr("Error: %1") : tr("Warning: %1")).arg(f.message);
    }
    if (best->members.size() > static_cast<std::size_t>(kToolTipLines))
        lines << tr("… and %n more", nullptr, static_cast<int>(best->members.size()) - kToolTipLines);
    return lines.join(QLatin1Char('\n'));
}

}  // namespace sp::map
