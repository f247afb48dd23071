#pragma once

#include "common/error.h"
#include "field/row.h"

#include <QStringList>

#include <array>
#include <optional>
#include <span>
#include <vector>

namespace sp {

/// Which anchors make which row, and the rows in field order (docs/row-pairing.md).
struct RowPairing {
    /// AnchorOrder::Geometry: across the field, row 1 the outer row nearest to the first anchor
    /// given; AnchorOrder::Driving: as listed. Local frame, m.
    std::vector<Row> rows;
    /// Per row: the input index of its start anchor and of its end anchor.
    std::vector<std::array<int, 2>> anchorIndex;
    /// "row 3: r3s -> r3e", one per row, for display (translatable).
    QStringList lines;
};

/// Pairs anchors into rows (docs/row-pairing.md).
///
/// - AnchorOrder::Driving: consecutive pairs (0,1), (2,3), ... as rowsFromAnchors, with its errors.
/// - AnchorOrder::Geometry: in any survey order. First the anchors of one line feature
///   (LocalAnchor::rowFeature: first vertex start, last vertex end); then names that mark a row and
///   an end ("r3s"/"r3e", "row3-start"/"row3-end", "3a"/"3b", "R03 S"/"R03 E", "3-1"/"3-2"); then
///   the geometry of the rest: they must lie on two headland edges, which are split apart,
///   ordered along themselves and paired in order. Every row is checked: non-zero length,
///   neighbouring rows roughly parallel (at most 20 degrees apart) and not crossing, each end's
///   partner unambiguous. Rows are then numbered across the field; a row's start and end follow
///   its names where they say start and end (s/start/begin, e/end) or its line's direction,
///   otherwise its start is on the headland of row 1's start, and row 1's start (if its names do
///   not say) is its end nearest the first anchor given.
///
/// Errors (Error::Kind::Invalid) name the anchors involved, with the file and line of the first
/// in Error::file/line/feature: a missing end, two candidates for one end, two anchors marking the
/// same end of a row, rows that cross or are far from parallel, a row of zero length.
/// O(n log n), for anchors paired by geometry too (a nearest-neighbour forest; the O(n^2) spanning
/// tree only when that cannot prove its split: small or unusual fields).
[[nodiscard]] Expected<RowPairing> pairRows(std::span<const LocalAnchor> anchors, AnchorOrder order);

/// What a row-end name says (docs/row-pairing.md, "Names"): the row it belongs to and which end.
struct RowEndName {
    /// The row's key: the text before the row number with its ASCII letters in lower case and
    /// trailing separators removed, '#', the number without leading zeros ("r3s", "R03 S" -> "r#3").
    QString row;
    int end = 0;                  ///< 0: the first end (s, start, begin, a, 1), 1: the second (e, end, b, 2)
    bool marksDirection = false;  ///< s/start/begin or e/end: the name says which end is the start
};

/// Parses a row-end name, or nullopt if the name does not mark a row and an end.
[[nodiscard]] std::optional<RowEndName> parseRowEndName(const QString& name);

}  // namespace sp
