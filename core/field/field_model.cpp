#include "field/field_model.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <QCoreApplication>

namespace sp {

namespace {

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

Eigen::Vector2d leftNormal(const Eigen::Vector2d& u) { return {-u.y(), u.x()}; }

// True unless c lies clearly to the left of a -> b. Points within a relative 1e-9 of the line
// count as collinear, so a rotated rectangle (whose corners rounding moves by 1e-16 m) stays four
// vertices.
bool notLeftTurn(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c)
{
    return cross(b - a, c - a) <= 1e-9 * (b - a).norm() * (c - a).norm();
}

// Andrew's monotone chain. Counter-clockwise, collinear points dropped, first vertex not repeated.
std::vector<Eigen::Vector2d> convexHull(std::vector<Eigen::Vector2d> pts)
{
    std::sort(pts.begin(), pts.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
        return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
    });
    pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
    if (pts.size() < 3)
        return pts;

    std::vector<Eigen::Vector2d> hull(2 * pts.size());
    std::size_t k = 0;
    for (const auto& p : pts) {  // lower hull
        while (k >= 2 && notLeftTurn(hull[k - 2], hull[k - 1], p))
            --k;
        hull[k++] = p;
    }
    const std::size_t lower = k + 1;
    for (auto it = pts.rbegin() + 1; it != pts.rend(); ++it) {  // upper hull
        while (k >= lower && notLeftTurn(hull[k - 2], hull[k - 1], *it))
            --k;
        hull[k++] = *it;
    }
    hull.resize(k - 1);  // the last point repeats the first
    return hull;
}

double segmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b)
{
    const Eigen::Vector2d ab = b - a;
    const double len2 = ab.squaredNorm();
    const double s = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    return (p - (a + s * ab)).norm();
}

// Even-odd crossing test; points exactly on an edge may go either way, which boundaryClearance
// makes harmless (their distance is 0).
bool insidePolygon(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& p)
{
    bool inside = false;
    for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
        const Eigen::Vector2d& a = poly[i];
        const Eigen::Vector2d& b = poly[j];
        if ((a.y() > p.y()) != (b.y() > p.y())) {
            const double xCross = a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
            if (p.x() < xCross)
                inside = !inside;
        }
    }
    return inside;
}

}  // namespace

double Bed::lateralOffset(const Eigen::Vector2d& p) const
{
    const Eigen::Vector2d u = (end - start).normalized();
    return cross(u, p - start);
}

double Bed::along(const Eigen::Vector2d& p) const
{
    const Eigen::Vector2d u = (end - start).normalized();
    return u.dot(p - start);
}

bool Bed::contains(const Eigen::Vector2d& p, double margin) const
{
    const double s = along(p);
    return std::abs(lateralOffset(p)) < width / 2.0 + margin && s >= 0.0 && s <= length();
}

Expected<FieldModel> FieldModel::fromRows(std::vector<Row> rows, const FieldParams& params)
{
    if (auto ok = validate(params); !ok)
        return std::unexpected(ok.error());
    if (rows.empty())
        return fail(
            Error::Kind::Invalid,
            QCoreApplication::translate("sp::Field", "The field has no rows: give at least one row (two anchors)."));
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const Row& r = rows[i];
        if (!r.start.allFinite() || !r.end.allFinite() || !(r.length() > 0.0))
            return fail(Error::Kind::Invalid,
                        QCoreApplication::translate("sp::Field", "Row %1 (%2 to %3) has no finite, non-zero length.")
                            .arg(i + 1)
                            .arg(r.startName, r.endName),
                        {}, -1, r.startName);
    }

    FieldModel m;
    m.params_ = params;
    m.rows_ = std::move(rows);
    m.beds_.reserve(m.rows_.size());
    for (const Row& r : m.rows_)
        m.beds_.push_back(Bed{r.start, r.end, params.wf});

    // Which rows are outermost: project the row mid-points on the first row's left normal. Every
    // row within 1 mm of the extreme counts, so rows laid end to end are treated alike.
    const Eigen::Vector2d n0 = leftNormal((m.rows_.front().end - m.rows_.front().start).normalized());
    std::vector<double> lateral;
    lateral.reserve(m.rows_.size());
    for (const Row& r : m.rows_)
        lateral.push_back(n0.dot((r.start + r.end) / 2.0));
    const double minLat = *std::min_element(lateral.begin(), lateral.end());
    const double maxLat = *std::max_element(lateral.begin(), lateral.end());
    constexpr double kSameLineM = 1e-3;

    std::vector<Eigen::Vector2d> corners;
    corners.reserve(4 * m.beds_.size());
    const double bedHalf = params.wf / 2.0;
    const double outerHalf = params.wf / 2.0 + params.wp;  // one furrow beyond the outermost bed edge
    for (std::size_t i = 0; i < m.beds_.size(); ++i) {
        const Bed& b = m.beds_[i];
        const Eigen::Vector2d u = (b.end - b.start).normalized();
        const Eigen::Vector2d n = leftNormal(u);
        double left = bedHalf;
        double right = bedHalf;
        // The outward side of an outermost row, in that row's own left/right (rows may run either way).
        if (lateral[i] <= minLat + kSameLineM)
            (n.dot(-n0) >= 0.0 ? left : right) = outerHalf;
        if (lateral[i] >= maxLat - kSameLineM)
            (n.dot(n0) >= 0.0 ? left : right) = outerHalf;
        const Eigen::Vector2d s = b.start - params.wb * u;
        const Eigen::Vector2d e = b.end + params.wb * u;
        corners.push_back(s + left * n);
        corners.push_back(s - right * n);
        corners.push_back(e + left * n);
        corners.push_back(e - right * n);
    }
    m.boundary_ = convexHull(std::move(corners));
    return m;
}

bool FieldModel::insideField(const Eigen::Vector2d& p) const { return boundaryClearance(p) >= 0.0; }

double FieldModel::boundaryClearance(const Eigen::Vector2d& p) const
{
    double d = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0, j = boundary_.size() - 1; i < boundary_.size(); j = i++)
        d = std::min(d, segmentDistance(p, boundary_[j], boundary_[i]));
    return insidePolygon(boundary_, p) ? d : -d;
}

std::vector<int> FieldModel::bedsNear(const Eigen::AlignedBox2d& box, double margin) const
{
    std::vector<int> out;
    for (std::size_t i = 0; i < beds_.size(); ++i) {
        const Bed& b = beds_[i];
        const Eigen::Vector2d u = (b.end - b.start).normalized();
        const Eigen::Vector2d n = leftNormal(u);
        const double hw = b.width / 2.0 + margin;
        Eigen::AlignedBox2d bb;
        for (const Eigen::Vector2d& c : {Eigen::Vector2d(b.start - margin * u + hw * n), Eigen::Vector2d(b.start - margin * u - hw * n),
                                         Eigen::Vector2d(b.end + margin * u + hw * n), Eigen::Vector2d(b.end + margin * u - hw * n)})
            bb.extend(c);
        if (bb.intersects(box))
            out.push_back(static_cast<int>(i));
    }
    return out;
}

int FieldModel::bedAt(const Eigen::Vector2d& p, double margin) const
{
    for (std::size_t i = 0; i < beds_.size(); ++i)
        if (beds_[i].contains(p, margin))
            return static_cast<int>(i);
    return -1;
}

}  // namespace sp
