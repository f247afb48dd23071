#include "geo/anchor.h"

#include <QCoreApplication>

namespace sp {

QString fixDisplayName(FixQuality q)
{
    switch (q) {
    case FixQuality::RtkFixed:
        return QCoreApplication::translate("sp::Anchor", "RTK fixed");
    case FixQuality::RtkFloat:
        return QCoreApplication::translate("sp::Anchor", "RTK float");
    case FixQuality::Dgps:
        return QCoreApplication::translate("sp::Anchor", "DGPS");
    case FixQuality::Single:
        return QCoreApplication::translate("sp::Anchor", "single");
    case FixQuality::Unknown:
        break;
    }
    return QCoreApplication::translate("sp::Anchor", "unknown");
}

QString toString(FixQuality q)
{
    switch (q) {
    case FixQuality::RtkFixed:
        return QStringLiteral("rtk-fixed");
    case FixQuality::RtkFloat:
        return QStringLiteral("rtk-float");
    case FixQuality::Dgps:
        return QStringLiteral("dgps");
    case FixQuality::Single:
        return QStringLiteral("single");
    case FixQuality::Unknown:
        break;
    }
    return QStringLiteral("unknown");
}

std::optional<FixQuality> parseFixQuality(const QString& text)
{
    // Survey exports spell the same thing "RTK-Fixed", "rtk_fixed" or "RTK fixed": compare
    // without case and without separators so they all match.
    QString key = text.trimmed().toLower();
    key.remove(QLatin1Char('-'));
    key.remove(QLatin1Char('_'));
    key.remove(QLatin1Char(' '));

    // The digits are NMEA GGA fix qualities.
    if (key == u"rtkfixed" || key == u"fixed" || key == u"rtk" || key == u"4")
        return FixQuality::RtkFixed;
    if (key == u"rtkfloat" || key == u"float" || key == u"5")
        return FixQuality::RtkFloat;
    if (key == u"dgps" || key == u"dgnss" || key == u"2")
        return FixQuality::Dgps;
    if (key == u"single" || key == u"gps" || key == u"autonomous" || key == u"1")
        return FixQuality::Single;
    if (key == u"unknown")
        return FixQuality::Unknown;
    return std::nullopt;
}

}  // namespace sp
