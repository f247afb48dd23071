#include "map_layer.h"

#include "map_items.h"

#include <QGraphicsScene>

namespace sp::map {

MapLayer::MapLayer(QGraphicsScene* scene, double z)
    : root_(new LayerItem)
{
    root_->setZValue(z);
    scene->addItem(root_);
}

MapLayer::~MapLayer()
{
    delete root_;  // and every item of the layer with it; the scene forgets them
}

QString MapLayer::toolTipAt(const QPointF&, double) const
{
    return {};
}

void MapLayer::setVisible(bool visible)
{
    root_->setVisible(visible);
}

bool MapLayer::isVisible() const
{
    return root_->isVisible();
}

void MapLayer::setFaded(bool faded)
{
    root_->setOpacity(faded ? 0.4 : 1.0);
}

}  // namespace sp::map
