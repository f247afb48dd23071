#pragma once

#include "common/error.h"
#include "field/field_params.h"
#include "field/row.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <memory>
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

class FieldModel;

/// The field boundary near a window, for many clearance queries inside it (the path checks, a
/// turn's footprint): the boundary edges within `reach` of the window, searched directly.
/// clearance(p) equals FieldModel::boundaryClearance(p) for every p: where the nearest of its edges
/// is further from p than p is from the edge of the widened window, an edge outside might be
/// nearer, and it asks the field's index instead. Refers to the field it came from, which must
/// outlive it.
class BoundaryPatch {
public:
    /// Signed distance from p to the field boundary, m: positive inside, negative outside (local frame).
    [[nodiscard]] double clearance(const Eigen::Vector2d& p) const;
    /// A lower bound on the distance from the segment a-b to the field boundary (m, >= 0; 0 where it
    /// meets it): exact while no larger than the room between the segment and the edge of the
    /// widened window, and that room otherwise (an edge outside the patch might be nearer).
    [[nodiscard]] double distanceBound(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const;
    /// Indices of the edges it holds (edge i joins boundary()[i] to boundary()[(i + 1) % n]).
    [[nodiscard]] const std::vector<int>& edges() const { return edges_; }
    /// The box it covers: the window widened by the reach. Every boundary edge that meets it is held.
    [[nodiscard]] const Eigen::AlignedBox2d& covered() const { return covered_; }

private:
    friend class FieldModel;
    const FieldModel* field_ = nullptr;
    Eigen::AlignedBox2d covered_;  ///< the window widened by the reach: every edge meeting it is held
    std::vector<int> edges_;
};

/// The field: beds along the rows, the furrows between them, and the headlands of depth w_b
/// beyond the bed ends (READING-NOTES §3). Local frame, metres.
///
/// The field boundary follows the row ends (docs/field-and-checks.md, "Boundary"): on each headland
/// side, every bed's end pushed out by w_b along its row is a boundary edge, w_f wide, and
/// neighbouring beds' pushed-out ends are joined by straight edges across the furrow; the outermost
/// rows close it one furrow beyond their outer bed edge (w_f/2 + w_p from the centre line). Rows
/// are sorted across the field by their mid-points projected on the mean row normal; rows within
/// half a row spacing of each other across the field (rows laid end to end) share one place in
/// that order and the outermost of their ends. A rectangular field gives the rectangle; staggered
/// ends give a headland exactly w_b deep beyond every bed. Where that polygon would not be simple
/// (rows more than 45 degrees off the mean direction, or rows whose pushed-out ends cross), the
/// boundary is the convex hull of every bed's pushed-out corners instead.
///
/// Queries are indexed (Boost.Geometry R-trees over the beds' and the boundary edges' bounding
/// boxes, built once in fromRows and shared, read-only, by copies): bedAt, bedsNear and
/// boundaryClearance take O(log n) in the number of rows.
class FieldModel {
public:
    /// Fails if the parameters are invalid (validate) or there are no rows.
    static Expected<FieldModel> fromRows(std::vector<Row> rows, const FieldParams& params);

    [[nodiscard]] const FieldParams& params() const { return params_; }
    [[nodiscard]] const std::vector<Row>& rows() const { return rows_; }
    [[nodiscard]] const std::vector<Bed>& beds() const { return beds_; }
    /// Field boundary polygon, counter-clockwise, not closed (first vertex not repeated), simple;
    /// starting at its lowest-x (then lowest-y) vertex.
    [[nodiscard]] const std::vector<Eigen::Vector2d>& boundary() const { return boundary_; }
    /// Row indices (into rows()) in order across the field, from one side to the other, the side of
    /// row 0 first: mid-points projected on the mean row normal, rows laid end to end (within half
    /// a row spacing across) by their position along the mean row direction.
    [[nodiscard]] const std::vector<int>& acrossOrder() const { return acrossOrder_; }

    /// True if p lies inside the field boundary (beds, furrows or headland).
    [[nodiscard]] bool insideField(const Eigen::Vector2d& p) const;
    /// Signed distance from p to the field boundary, m: positive inside, negative outside; 0 on it.
    /// The side comes from the nearest edge (or vertex), so sign and distance always agree.
    /// -infinity for a default-constructed field.
    [[nodiscard]] double boundaryClearance(const Eigen::Vector2d& p) const;
    /// Index of the first bed (lowest index) containing p (widened by margin, see Bed::contains), or -1.
    [[nodiscard]] int bedAt(const Eigen::Vector2d& p, double margin = 0.0) const;
    /// Indices (ascending) of the beds whose rectangle, widened by margin on all four sides, meets
    /// the box: the index gives the candidates, an exact separating-axis test of the rotated
    /// rectangle against the box keeps them. Conservative for bedAt(p, margin), which widens only
    /// sideways: every bed that bedAt could find for a point of the box is among them.
    [[nodiscard]] std::vector<int> bedsNear(const Eigen::AlignedBox2d& box, double margin = 0.0) const;
    /// The boundary near the box, for repeated clearance queries there: every edge whose bounding
    /// box meets the box widened by reach (m). See BoundaryPatch.
    [[nodiscard]] BoundaryPatch boundaryNear(const Eigen::AlignedBox2d& box, double reach) const;

private:
    friend class BoundaryPatch;
    struct Index;  ///< the spatial indexes (defined in field_model.cpp; Boost stays out of this header)
    /// Signed clearance of p from the nearest of its edge e, the parameter s in [0, 1] of the nearest
    /// point on it and the distance d: the side of the edge, or at a vertex the side of its corner.
    [[nodiscard]] double signedFromNearest(const Eigen::Vector2d& p, int e, double s, double d) const;

    FieldParams params_;
    std::vector<Row> rows_;
    std::vector<Bed> beds_;
    std::vector<Eigen::Vector2d> boundary_;
    std::vector<int> acrossOrder_;
    std::shared_ptr<const Index> index_;  ///< immutable once built: copies share it
};

}  // namespace sp
