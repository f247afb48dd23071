#include "field/row.h"

#include <cmath>

#include <QCoreApplication>

namespace sp {

namespace {

// Rows shorter than this have coinciding end points: the same anchor surveyed twice, or a
// start/end pair swapped with its neighbour. A real bed is metres long.
constexpr double kMinRowLengthM = 1e-3;

// Anchor sources look like "anchors.csv:3" (file and 1-based line) or "track.gpx: waypoint 2".
// Split off a trailing line number so Error::file and Error::line carry it; keep anything else
// whole in Error::file.
std::pair<QString, int> splitSource(const QString& source)
{
    const auto colon = source.lastIndexOf(QLatin1Char(':'));
    if (colon > 0) {
        bool ok = false;
        const int line = source.mid(colon + 1).toInt(&ok);
        if (ok && line > 0)
            return {source.left(colon), line};
    }
    return {source, -1};
}

std::unexpected<Error> anchorError(const LocalAnchor& a, const QString& message)
{
    return std::unexpected(anchorInputError(a, message));
}

QString display(const LocalAnchor& a)
{
    return a.name.isEmpty() ? QStringLiteral("(unnamed)") : a.name;
}

}  // namespace

Error anchorInputError(const LocalAnchor& a, const QString& message)
{
    const auto [file, line] = splitSource(a.source);
    return Error{Error::Kind::Invalid, message, file, line, a.name, {}, {}};
}

QString toString(AnchorOrder o)
{
    return o == AnchorOrder::Driving ? QStringLiteral("driving") : QStringLiteral("geometry");
}

std::optional<AnchorOrder> anchorOrderFromString(const QString& name)
{
    for (AnchorOrder o : {AnchorOrder::Geometry, AnchorOrder::Driving})
        if (name == toString(o))
            return o;
    return std::nullopt;
}

double Row::heading() const
{
    const Eigen::Vector2d d = end - start;
    return std::atan2(d.y(), d.x());
}

Expected<std::vector<Row>> rowsFromAnchors(std::span<const LocalAnchor> anchors)
{
    if (anchors.size() < 2)
        return fail(Error::Kind::Invalid,
                    QCoreApplication::translate(
                        "sp::Field",
                        "A field needs at least one row, that is two anchors (its start and end point in "
                        "driving order); %1 given.")
                        .arg(anchors.size()));

    for (const LocalAnchor& a : anchors)
        if (!a.position.allFinite())
            return anchorError(
                a, QCoreApplication::translate("sp::Field", "Anchor %1 has no finite local position.").arg(display(a)));

    if (anchors.size() % 2 != 0) {
        const LocalAnchor& lone = anchors.back();
        return anchorError(
            lone, QCoreApplication::translate("sp::Field",
                                              "Anchor %1 starts row %2 but no anchor ends it: rows need pairs of "
                                              "start and end points in driving order, and %3 anchors were given.")
                      .arg(display(lone))
                      .arg(anchors.size() / 2 + 1)
                      .arg(anchors.size()));
    }

    std::vector<Row> rows;
    rows.reserve(anchors.size() / 2);
    for (std::size_t i = 0; i + 1 < anchors.size(); i += 2) {
        const LocalAnchor& s = anchors[i];
        const LocalAnchor& e = anchors[i + 1];
        Row row{s.position, e.position, s.name, e.name, s.source, e.source};
        if (row.length() < kMinRowLengthM)
            return anchorError(
                e, QCoreApplication::translate("sp::Field",
                                               "Row %1 has zero length: its end point %2 lies %3 mm from its start "
                                               "point %4.")
                       .arg(rows.size() + 1)
                       .arg(display(e))
                       .arg(row.length() * 1e3, 0, 'f', 1)
                       .arg(display(s)));
        rows.push_back(std::move(row));
    }
    return rows;
}

}  // namespace sp
