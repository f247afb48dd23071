#pragma once

// Wording shared by the planners' messages.

#include "common/error.h"
#include "field/row.h"

#include <QString>

#include <vector>

namespace sp::plan_text {

/// "row 2 (anchors C -> D)" for messages; rows are counted from 1 for people.
[[nodiscard]] QString describeRow(const std::vector<Row>& rows, std::size_t k);

/// The first letter in upper case, for a sentence that starts with a row description.
[[nodiscard]] QString sentence(QString s);

/// Every row has finite end points and a non-zero length, so that it has a direction; shared by
/// both planners. The error names the row (rows are counted from 1).
[[nodiscard]] Expected<void> checkRowEnds(const std::vector<Row>& rows);

/// "1.234 m".
[[nodiscard]] QString metres(double v);

}  // namespace sp::plan_text
