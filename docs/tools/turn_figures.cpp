// Draws the figures of docs/row-order.md: one headland turn of each type, planned by the real
// planner on a small generated field, with the beds, the field boundary, the path (forward legs
// solid, reverse legs dashed) and the robot's footprint every half metre. Writes SVG files.
//
//   turn_figures OUTPUT_DIR
//
// Built with the project (target turn_figures, not installed); docs/generate-turn-figures.sh runs it.

#include "field/field_model.h"
#include "field/row.h"
#include "plan/path_check.h"
#include "plan/straight_rows.h"

#include <QDir>
#include <QFile>
#include <QString>
#include <QTextStream>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

using namespace sp;

namespace {

struct Figure {
    const char* file;
    const char* title;
    double spacingM;
    double wbM;
    RowOrder order;
    int rows;
    double rmM = 2.5;
};

QString num(double v) { return QString::number(v, 'f', 3); }

std::vector<Row> fieldRows(int count, double spacing, double length)
{
    std::vector<Row> rows;
    for (int k = 0; k < count; ++k) {
        const double x = k * spacing;
        const Eigen::Vector2d s(x, 0.0), e(x, length);
        const QString a = QStringLiteral("r%1s").arg(k + 1), b = QStringLiteral("r%1e").arg(k + 1);
        rows.push_back(k % 2 == 0 ? Row{s, e, a, b, {}, {}} : Row{e, s, b, a, {}, {}});
    }
    return rows;
}

bool draw(const Figure& f, const QString& dir)
{
    FieldParams field;
    field.wp = f.spacingM - field.wf;
    field.wb = f.wbM;
    field.rm = f.rmM;
    VehicleFootprint vehicle;
    Timing timing;
    timing.rowSpeedMps = 0.5;
    timing.turnSpeedMps = 0.3;
    const std::vector<Row> rows = fieldRows(f.rows, f.spacingM, 12.0);
    auto path = planStraightRows(rows, field, timing, vehicle, StraightRowsParams{}, f.order);
    if (!path) {
        std::fprintf(stderr, "%s: %s\n", f.file, path.error().message.toStdString().c_str());
        return false;
    }
    auto model = FieldModel::fromRows(rows, field);
    const PathReport report = checkPath(*path, *model, vehicle);

    // The view: the top headland and the rows' last 4 m.
    const double xMin = -field.wp - 1.0, xMax = (f.rows - 1) * f.spacingM + field.wp + 1.0;
    const double yMin = 8.0, yMax = 12.0 + f.wbM + 0.8;
    const double scale = 60.0;  // px per m
    const double viewH = (yMax - yMin) * scale;
    const double W = std::max(900.0, (xMax - xMin) * scale), H = viewH + 40.0 + 72.0;  // title above, caption below
    const auto X = [&](double x) { return num((x - xMin) * scale); };
    const auto Y = [&](double y) { return num((yMax - y) * scale + 40.0); };

    QFile out(QDir(dir).filePath(QLatin1String(f.file)));
    if (!out.open(QIODevice::WriteOnly | QIODevice::Text))
        return false;
    QTextStream s(&out);
    s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << num(W) << "\" height=\"" << num(H)
      << "\" font-family=\"sans-serif\" font-size=\"14\">\n";
    s << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
    // Clip to the view.
    s << "<clipPath id=\"view\"><rect x=\"0\" y=\"40\" width=\"" << num(W) << "\" height=\"" << num(viewH) << "\"/></clipPath>\n";
    s << "<g clip-path=\"url(#view)\">\n";
    // Field boundary (Okabe-Ito grey) and beds (bluish green).
    s << "<polygon fill=\"#f4f4ee\" stroke=\"#555555\" stroke-width=\"1.5\" points=\"";
    for (const Eigen::Vector2d& p : model->boundary())
        s << X(p.x()) << ',' << Y(p.y()) << ' ';
    s << "\"/>\n";
    for (const Bed& b : model->beds()) {
        const double x0 = std::min(b.start.x(), b.end.x()) - b.width / 2.0;
        const double y1 = std::max(b.start.y(), b.end.y());
        s << "<rect x=\"" << X(x0) << "\" y=\"" << Y(y1) << "\" width=\"" << num(b.width * scale) << "\" height=\""
          << num((y1 - yMin + 1.0) * scale) << "\" fill=\"#009E73\" fill-opacity=\"0.35\"/>\n";
    }
    // The footprint every 0.5 m of the turns, then the path by segment direction.
    const double hl = vehicle.bodyLength / 2.0, hw = (vehicle.track + vehicle.tyreWidth) / 2.0;
    double lastS = -1.0, sAlong = 0.0;
    Eigen::Vector2d prev = path->spline.position(0.0);
    for (double t = 0.0; t <= path->spline.duration(); t += 0.02) {
        const Eigen::Vector2d p = path->spline.position(t);
        sAlong += (p - prev).norm();
        prev = p;
        const std::size_t seg = path->spline.segmentAt(t);
        if (path->roles[seg] != SegmentRole::Turn || sAlong - lastS < 0.5)
            continue;
        lastS = sAlong;
        const SplineSample smp = path->spline.sample(t);
        const double h = path->isReverse(seg) ? smp.heading + std::numbers::pi : smp.heading;
        const Eigen::Vector2d u(std::cos(h), std::sin(h)), n(-u.y(), u.x());
        s << "<polygon fill=\"none\" stroke=\"#999999\" stroke-width=\"0.6\" points=\"";
        for (const Eigen::Vector2d& c : {Eigen::Vector2d(p + hl * u + hw * n), Eigen::Vector2d(p + hl * u - hw * n),
                                         Eigen::Vector2d(p - hl * u - hw * n), Eigen::Vector2d(p - hl * u + hw * n)})
            s << X(c.x()) << ',' << Y(c.y()) << ' ';
        s << "\"/>\n";
    }
    for (std::size_t i = 0; i < path->spline.segmentCount(); ++i) {
        const double t0 = path->spline.knotTimes()[i], t1 = path->spline.knotTimes()[i + 1];
        const bool rev = path->isReverse(i);
        s << "<polyline fill=\"none\" stroke=\"" << (rev ? "#D55E00" : "#0072B2") << "\" stroke-width=\"2.5\""
          << (rev ? " stroke-dasharray=\"8 5\"" : "") << " points=\"";
        for (int k = 0; k <= 8; ++k) {
            const Eigen::Vector2d p = path->spline.position(t0 + (t1 - t0) * k / 8.0);
            s << X(p.x()) << ',' << Y(p.y()) << ' ';
        }
        s << "\"/>\n";
    }
    s << "</g>\n";
    // Title and legend.
    double turnTime = 0.0;
    for (const TurnSummary& t : path->turns)
        turnTime += t.durationS;
    const TurnSummary& t0 = path->turns.front();
    s << "<text x=\"10\" y=\"24\" font-weight=\"bold\">" << f.title << "</text>\n";
    const QString caption[] = {
        QStringLiteral("Rows %1 m apart, headland w_b = %2 m, row order %3.")
            .arg(f.spacingM, 0, 'f', 3)
            .arg(f.wbM, 0, 'f', 1)
            .arg(toString(path->order)),
        QStringLiteral("Left turn: %1, radius %2 m, reaching %3 m beyond the row end; footprint (grey, every 0.5 m)")
            .arg(toString(t0.type))
            .arg(t0.radiusM, 0, 'f', 3)
            .arg(t0.depthM, 0, 'f', 2),
        QStringLiteral("at least %1 m inside the boundary, wheels off the beds. Blue: forward, orange dashed: reverse.")
            .arg(report.headlandWorstM, 0, 'f', 3)};
    for (int i = 0; i < 3; ++i)
        s << "<text x=\"10\" y=\"" << num(40.0 + viewH + 20.0 + 20.0 * i) << "\">" << caption[i] << "</text>\n";
    s << "</svg>\n";
    std::printf("%s: %s order %s, %zu turns (%s), %.1f s of turns, checks %s\n", f.file, f.title,
                toString(path->order).toStdString().c_str(), path->turns.size(), toString(t0.type).toStdString().c_str(),
                turnTime, report.hasErrors() ? "FAIL" : "pass");
    return !report.hasErrors();
}

}  // namespace

int main(int argc, char** argv)
{
    if (argc != 2) {
        std::fprintf(stderr, "usage: turn_figures OUTPUT_DIR\n");
        return 2;
    }
    const QString dir = QString::fromLocal8Bit(argv[1]);
    QDir().mkpath(dir);
    const Figure figures[] = {
        {"turn-omega.svg", "Omega turn (w_b = 5 m)", 3.597, 5.0, RowOrder{RowOrder::Kind::Serpentine, 1}, 3},
        {"turn-u.svg", "U-turn (w_b = 4 m)", 3.597, 4.0, RowOrder{RowOrder::Kind::Serpentine, 1}, 3},
        {"turn-skip.svg", "Skip-row pattern (rows 2.3 m apart, r_m = 2 m, skip:1)", 2.3, 6.0, RowOrder{RowOrder::Kind::Skip, 1}, 5, 2.0},
        {"turn-k3.svg", "Three-point turn (w_b = 3.5 m)", 3.597, 3.5, RowOrder{RowOrder::Kind::Serpentine, 1}, 3},
        {"turn-k5.svg", "Five-point turn (w_b = 3 m)", 3.597, 3.0, RowOrder{RowOrder::Kind::Serpentine, 1}, 3},
    };
    bool ok = true;
    for (const Figure& f : figures)
        ok = draw(f, dir) && ok;
    return ok ? 0 : 1;
}
