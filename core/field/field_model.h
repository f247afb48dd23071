#pragma once

#include "common/error.h"
#include "field/field_params.h"
#include "field/row.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <vector>

namespace sp {

/// A bed: the crop strip of width w_f centred on a row's centre line, between the row's end points.
struct Bed {
    Eigen::Vector2d start;  ///< centre line start, m
    Eigen::Vector2d end;    ///< centre line end, m
    double width = 0.0;     ///< w_f, m

    /// Signed lateral offset of p from the centre line, m: positive to the left of start -> end.
    [[nodiscard]] double lateralOffset(const Eigen::Vector2d& p) const;
    /// Position of p along the centre line from start, m (may be < 0 or > length).
    [[nodiscard]] double along(const Eigen::Vector2d& p) const;
    [[nodiscard]] double length() const { return (end - start).norm(); }
    /// True if p lies on the bed, widened by `margin` on each side (e.g. half a tyre width).
    [[nodiscard]] bool contains(const Eigen::Vector2d& p, double margin = 0.0) const;
};

/// The field: beds along the rows, the furrows between them, and the headlands of depth w_b
/// beyond the bed ends (READING-NOTES §3). Local frame, metres.
///
/// The field boundary is the convex hull of every bed's corners pushed out by w_b along its row
/// at both ends and, for the outermost rows, by w_f/2 + w_p sideways (one furrow beyond the last
/// bed). The headland is the part of the field beyond the bed ends.
class FieldModel {
public:
    /// Fails if the parameters are invalid (validate) or there are no rows.
    static Expected<FieldModel> fromRows(std::vector<Row> rows, const FieldParams& params);

    [[nodiscard]] const FieldParams& params() const { return params_; }
    [[nodiscard]] const std::vector<Row>& rows() const { return rows_; }
    [[nodiscard]] const std::vector<Bed>& beds() const { return beds_; }
    /// Field boundary polygon, counter-clockwise, not closed (first vertex not repeated).
    [[nodiscard]] const std::vector<Eigen::Vector2d>& boundary() const { return boundary_; }

    /// True if p lies inside the field boundary (beds, furrows or headland).
    [[nodiscard]] bool insideField(const Eigen::Vector2d& p) const;
    /// Signed distance from p to the field boundary, m: positive inside, negative outside.
    [[nodiscard]] double boundaryClearance(const Eigen::Vector2d& p) const;
    /// Index of the bed containing p (widened by margin), or -1.
    [[nodiscard]] int bedAt(const Eigen::Vector2d& p, double margin = 0.0) const;
    /// The beds whose rectangle, widened by `margin` on every side, has a bounding box that meets
    /// `box` (a superset of the beds that meet it), in index order.
    [[nodiscard]] std::vector<int> bedsNear(const Eigen::AlignedBox2d& box, double margin = 0.0) const;

private:
    FieldParams params_;
    std::vector<Row> rows_;
    std::vector<Bed> beds_;
    std::vector<Eigen::Vector2d> boundary_;
};

}  // namespace sp
