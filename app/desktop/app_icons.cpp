#include "app_icons.h"

#include <QPainter>
#include <QPainterPath>
#include <QPixmap>

#include <functional>
#include <tuple>

namespace sp::icons {

namespace {

const QColor kInk(40, 40, 40);
const QColor kAnchor(0, 114, 178);  // the map's anchor blue (map_palette.h)

/// An icon from `paint`, which draws into a 24 x 24 box; scaled to each size.
QIcon drawn(const std::function<void(QPainter&)>& paint)
{
    QIcon icon;
    for (int size : {16, 22, 32, 48}) {
        QPixmap pm(size, size);
        pm.fill(Qt::transparent);
        QPainter p(&pm);
        p.setRenderHint(QPainter::Antialiasing);
        p.scale(size / 24.0, size / 24.0);
        paint(p);
        p.end();
        icon.addPixmap(pm);
    }
    return icon;
}

}  // namespace

QIcon importAnchors()
{
    return drawn([](QPainter& p) {
        p.setPen(QPen(kInk, 2.0, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
        p.setBrush(Qt::NoBrush);
        p.drawPolyline(QPolygonF({QPointF(3, 14), QPointF(3, 21), QPointF(21, 21), QPointF(21, 14)}));
        p.drawLine(QPointF(12, 2), QPointF(12, 14));
        p.drawPolyline(QPolygonF({QPointF(7.5, 9.5), QPointF(12, 14), QPointF(16.5, 9.5)}));
        p.setPen(Qt::NoPen);
        p.setBrush(kAnchor);
        p.drawEllipse(QPointF(18.5, 4.5), 3.0, 3.0);
    });
}

QIcon addAnchor()
{
    return drawn([](QPainter& p) {
        p.setPen(QPen(Qt::white, 1.5));
        p.setBrush(kAnchor);
        p.drawEllipse(QPointF(10, 14), 7.0, 7.0);
        p.setPen(QPen(QColor(0, 140, 60), 2.6, Qt::SolidLine, Qt::RoundCap));
        p.drawLine(QPointF(19, 2.5), QPointF(19, 10.5));
        p.drawLine(QPointF(15, 6.5), QPointF(23, 6.5));
    });
}

QIcon fitToField()
{
    return drawn([](QPainter& p) {
        p.setPen(Qt::NoPen);
        p.setBrush(QColor(200, 190, 160));
        p.drawRect(QRectF(7, 7, 10, 10));
        p.setPen(QPen(kInk, 2.0, Qt::SolidLine, Qt::SquareCap, Qt::MiterJoin));
        p.setBrush(Qt::NoBrush);
        for (const auto& [x, y, dx, dy] : {std::tuple{2.0, 2.0, 1.0, 1.0}, std::tuple{22.0, 2.0, -1.0, 1.0},
                                           std::tuple{2.0, 22.0, 1.0, -1.0}, std::tuple{22.0, 22.0, -1.0, -1.0}})
            p.drawPolyline(QPolygonF({QPointF(x, y + 5 * dy), QPointF(x, y), QPointF(x + 5 * dx, y)}));
    });
}

QIcon measure()
{
    return drawn([](QPainter& p) {
        p.translate(12, 12);
        p.rotate(-45);
        p.setPen(QPen(kInk, 1.5));
        p.setBrush(QColor(250, 215, 90));
        p.drawRect(QRectF(-11, -4, 22, 8));
        for (int i = -8; i <= 8; i += 4)
            p.drawLine(QPointF(i, -4), QPointF(i, i % 8 == 0 ? 1 : -1));
    });
}

QIcon themed(const char* name, const QIcon& fallback)
{
    return QIcon::fromTheme(QString::fromLatin1(name), fallback);
}

}  // namespace sp::icons
