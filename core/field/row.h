#pragma once

#include "common/error.h"

#include <Eigen/Core>
#include <QString>

#include <optional>
#include <span>
#include <vector>

namespace sp {

/// A crop row (bed centre line) in the local frame, given by its two surveyed end points in
/// driving order: the robot enters at `start` and leaves at `end` (p1 -> p3, p7 -> p9 in the paper).
struct Row {
    Eigen::Vector2d start;       ///< m, local frame
    Eigen::Vector2d end;         ///< m, local frame
    QString startName, endName;  ///< anchor names, for messages
    QString startSource, endSource;  ///< anchor sources ("file.csv:3"), for messages

    [[nodiscard]] double length() const { return (end - start).norm(); }
    /// Direction of travel, rad counter-clockwise from +x.
    [[nodiscard]] double heading() const;
};

/// A named point in the local frame, with where it came from (for messages).
struct LocalAnchor {
    Eigen::Vector2d position;  ///< m
    QString name;
    QString source;
    /// Anchors made from one line feature of the survey file (a row drawn as a LineString: its
    /// first and last vertex) share this number, which pairs them into a row; -1 for points.
    int rowFeature = -1;
};

/// How anchors become rows (docs/row-pairing.md).
enum class AnchorOrder {
    /// From the anchors' geometry and names, in any survey order: each start paired with its end,
    /// the rows ordered across the field.
    Geometry,
    /// Consecutive pairs in driving order, (0,1), (2,3), ...: the robot drives them as listed.
    Driving,
};

/// "geometry", "driving".
[[nodiscard]] QString toString(AnchorOrder o);
/// The order named by `name` (exact, as toString), or nullopt.
[[nodiscard]] std::optional<AnchorOrder> anchorOrderFromString(const QString& name);

/// An Error::Kind::Invalid about anchor `a`: Error::file and Error::line from its source
/// ("anchors.csv:3" -> file "anchors.csv", line 3; other sources whole in file), its name as the
/// feature.
[[nodiscard]] Error anchorInputError(const LocalAnchor& a, const QString& message);

/// Groups anchors, in driving order, into rows: (0,1), (2,3), ... Fails if there are fewer than
/// two anchors, an odd number (the last row lacks its end point, named), or a row of zero length.
[[nodiscard]] Expected<std::vector<Row>> rowsFromAnchors(std::span<const LocalAnchor> anchors);

}  // namespace sp
