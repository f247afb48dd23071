#pragma once

#include "common/error.h"

#include <Eigen/Core>

namespace sp {

/// The U-turn target points of Table III, in the local frame (metres).
struct UTurnPoints {
    Eigen::Vector2d pc;  ///< centre of the minimum-turning-radius circle
    Eigen::Vector2d p4;
    Eigen::Vector2d p5;  ///< apex of the turn, r_m beyond p_c along the row direction
    Eigen::Vector2d p6;
    double theta = 0.0;  ///< angle p_c p_3 p_7, rad: acos(((w_f + w_p)/2) / r_m)
    bool turnsLeft = false;  ///< true if the next row lies to the left of the direction of travel
};

/// Table III generalised to any row direction and either turning side (READING-NOTES §2).
///
/// `p3` is the end of the row being left, `p7` the start of the next row, `rowHeadingRad` the
/// direction of travel along the row being left (rad, counter-clockwise from +x; pi/2 is the
/// paper's frame, rows along +y). The turn is made beyond p3 in the direction of travel. The
/// side of the turn is the side of the row-frame's lateral axis on which p7 lies; Table III as
/// printed is the case p7 to the right (+x when travelling +y), the other side is its mirror.
///
/// `rowSpacingM` is w_f + w_p and `rmM` the planning turn radius r_m (metres). Fails with
/// Error::Kind::Geometry when (w_f + w_p)/2 > r_m (Table III has no solution: acos undefined),
/// and with Error::Kind::Invalid on non-positive or non-finite inputs or when p7 coincides
/// with p3.
[[nodiscard]] Expected<UTurnPoints> tableIIIUTurn(const Eigen::Vector2d& p3, const Eigen::Vector2d& p7,
                                                  double rowHeadingRad, double rowSpacingM, double rmM);

}  // namespace sp
