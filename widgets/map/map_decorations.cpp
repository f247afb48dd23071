#include "map_decorations.h"

#include "map_palette.h"

#include <QCoreApplication>
#include <QFontMetrics>
#include <QPainter>

#include <cmath>

namespace sp::map::decorations {

namespace {

QString niceLength(double m)
{
    if (m >= 1000.0)
        return QCoreApplication::translate("QObject", "%1 km").arg(m / 1000.0);
    if (m >= 1.0)
        return QCoreApplication::translate("QObject", "%1 m").arg(m);
    return QCoreApplication::translate("QObject", "%1 cm").arg(m * 100.0);
}

constexpr double kTargetPx = 150.0;

}  // namespace

bool scaleBarOnTop(const QFontMetrics& fm, double obstacleLeft)
{
    return obstacleLeft < 20 + kTargetPx + 30 + fm.horizontalAdvance(QStringLiteral("0000 m"));
}

void drawScaleBar(QPainter* painter, const QRect& vp, double ppm, double obstacleLeft)
{
    if (ppm <= 0)
        return;
    const QFontMetrics fm(painter->font());
    const int lineH = fm.height();
    const double target = kTargetPx / ppm;
    const double p10 = std::pow(10.0, std::floor(std::log10(target)));
    double len = p10;
    for (double k : {1.0, 2.0, 5.0, 10.0})
        if (k * p10 <= target)
            len = k * p10;
    const double px = len * ppm;
    // The rule MapView::fitToField reserves room by (the longest bar), not this bar's length: a
    // bar drawn at the bottom where the fit kept the top free would cover the field's end.
    const bool onTop = scaleBarOnTop(fm, obstacleLeft);
    const QPointF o(20, onTop ? lineH + 34 : vp.height() - 24);
    painter->setPen(Qt::NoPen);
    painter->setBrush(QColor(255, 255, 255, 210));
    painter->drawRoundedRect(QRectF(o.x() - 10, o.y() - lineH - 14, px + 20 + fm.horizontalAdvance(QStringLiteral("0000 m")), lineH + 26), 4, 4);
    painter->setPen(QPen(Qt::black, 2));
    painter->drawLine(o, o + QPointF(px, 0));
    painter->drawLine(o, o + QPointF(0, -8));
    painter->drawLine(o + QPointF(px, 0), o + QPointF(px, -8));
    painter->drawLine(o + QPointF(px / 2, 0), o + QPointF(px / 2, -5));
    painter->drawText(QPointF(o.x(), o.y() - 10), QStringLiteral("0"));
    painter->drawText(QPointF(o.x() + px - fm.horizontalAdvance(niceLength(len)) / 2.0, o.y() - 10), niceLength(len));
}

void drawNorthArrow(QPainter* painter, const QRect& vp)
{
    const QFont font = painter->font();
    const int lineH = QFontMetrics(font).height();
    const QPointF c(vp.width() - 40, 60);
    painter->setPen(Qt::NoPen);
    painter->setBrush(QColor(255, 255, 255, 210));
    painter->drawEllipse(c, 28, 28);
    painter->setBrush(Qt::black);
    painter->drawPolygon(QPolygonF({c + QPointF(0, -22), c + QPointF(9, 12), c + QPointF(0, 5), c + QPointF(-9, 12)}));
    painter->setPen(Qt::black);
    QFont bold = font;
    bold.setBold(true);
    painter->setFont(bold);
    const QString n = QCoreApplication::translate("sp::MapView", "N");
    painter->drawText(QPointF(c.x() - QFontMetrics(bold).horizontalAdvance(n) / 2.0, c.y() + 26 + lineH), n);
    painter->setFont(font);
}

}  // namespace sp::map::decorations
