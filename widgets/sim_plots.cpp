#include "sim_plots.h"

#include "plot_palette.h"

#include <qcustomplot.h>

#include <QApplication>
#include <QDir>
#include <QFileInfo>
#include <QPixmap>
#include <QSaveFile>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>
#include <vector>

namespace sp::plots {

namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
/// Finest step of a curve on the map, m: about a third of a pixel at the default size.
constexpr double kMapStepM = 0.005;

QPen pen(const QColor& colour, double width, Qt::PenStyle style = Qt::SolidLine)
{
    QPen p(colour, width, style);
    p.setCapStyle(Qt::FlatCap);
    p.setJoinStyle(Qt::RoundJoin);
    return p;
}

QColor faded(QColor c, int alpha)
{
    c.setAlpha(alpha);
    return c;
}

/// The points of a polyline thinned to steps of at least minStep (m), first and last kept: the
/// map draws tens of thousands of samples per curve, far more than its pixels resolve.
void thin(QVector<double>& xs, QVector<double>& ys, double minStep)
{
    if (xs.size() < 3)
        return;
    qsizetype kept = 1;
    for (qsizetype i = 1; i < xs.size(); ++i) {
        const double dx = xs[i] - xs[kept - 1];
        const double dy = ys[i] - ys[kept - 1];
        if (dx * dx + dy * dy >= minStep * minStep || i == xs.size() - 1) {
            xs[kept] = xs[i];
            ys[kept] = ys[i];
            ++kept;
        }
    }
    xs.resize(kept);
    ys.resize(kept);
}

/// A closed interval of time in which the robot is on a Turn segment (in the headland).
using Interval = std::pair<double, double>;

std::vector<Interval> headlandIntervals(const PlannedPath& path)
{
    std::vector<Interval> out;
    const std::vector<double>& knots = path.spline.knotTimes();
    for (std::size_t i = 0; i < path.roles.size() && i + 1 < knots.size(); ++i) {
        if (path.roles[i] != SegmentRole::Turn)
            continue;
        if (!out.empty() && out.back().second >= knots[i])
            out.back().second = knots[i + 1];
        else
            out.emplace_back(knots[i], knots[i + 1]);
    }
    return out;
}

/// The value range of the finite entries of the series, or nullopt if none is finite.
struct Span {
    double lo = std::numeric_limits<double>::infinity();
    double hi = -std::numeric_limits<double>::infinity();

    void add(double v)
    {
        if (std::isfinite(v)) {
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        }
    }
    void add(const QVector<double>& v)
    {
        for (double x : v)
            add(x);
    }
    [[nodiscard]] bool empty() const { return lo > hi; }
    /// The span widened by `fraction` of its size on each side, at least `minHalf` around its middle.
    [[nodiscard]] QCPRange padded(double fraction, double minHalf) const
    {
        if (empty())
            return QCPRange(-minHalf, minHalf);
        const double mid = 0.5 * (lo + hi);
        const double half = std::max(0.5 * (hi - lo) * (1.0 + 2.0 * fraction), minHalf);
        return QCPRange(mid - half, mid + half);
    }
};

/// One figure: a title and a subtitle on top, `panels` axis rects stacked below sharing their
/// left and right margins, and the legend in a row of its own at the bottom, so it never hides data.
class Figure {
public:
    Figure(const QString& title, const QString& context, int panels)
    {
        plot_.setAntialiasedElements(QCP::aeAll);
        plot_.setBackground(Qt::white);
        QCPLayoutGrid* layout = plot_.plotLayout();
        layout->setRowSpacing(4);

        layout->insertRow(0);
        layout->insertRow(0);
        QFont titleFont = plot_.font();
        titleFont.setPointSizeF(14.0);
        titleFont.setBold(true);
        layout->addElement(0, 0, new QCPTextElement(&plot_, title, titleFont));
        QFont contextFont = plot_.font();
        contextFont.setPointSizeF(10.0);
        auto* subtitle = new QCPTextElement(&plot_, context, contextFont);
        subtitle->setTextColor(QColor(0x40, 0x40, 0x40));
        layout->addElement(1, 0, subtitle);

        auto* margins = new QCPMarginGroup(&plot_);
        panels_.push_back(plot_.axisRect());
        for (int i = 1; i < panels; ++i) {
            auto* rect = new QCPAxisRect(&plot_);
            layout->addElement(2 + i, 0, rect);
            panels_.push_back(rect);
        }
        for (QCPAxisRect* rect : panels_) {
            rect->setMarginGroup(QCP::msLeft | QCP::msRight, margins);
            styleAxis(rect->axis(QCPAxis::atBottom));
            styleAxis(rect->axis(QCPAxis::atLeft));
        }

        auto* legendRow = new QCPLayoutGrid;
        layout->addElement(2 + panels, 0, legendRow);
        legendRow->setMargins(QMargins(8, 0, 8, 6));
        legendRow->addElement(0, 0, plot_.legend);
        plot_.legend->setVisible(true);
        plot_.legend->setFillOrder(QCPLayoutGrid::foColumnsFirst);
        plot_.legend->setWrap(3);
        plot_.legend->setBorderPen(pen(QColor(0xA0, 0xA0, 0xA0), 1.0));
        QFont legendFont = plot_.font();
        legendFont.setPointSizeF(10.0);
        plot_.legend->setFont(legendFont);
        plot_.legend->setIconSize(32, 18);  // taller than a text line, or the legend clips underscores
        plot_.legend->setColumnSpacing(16);

        layout->setRowStretchFactor(0, 0.001);
        layout->setRowStretchFactor(1, 0.001);
        layout->setRowStretchFactor(2 + panels, 0.001);
    }

    [[nodiscard]] QCustomPlot& plot() { return plot_; }
    [[nodiscard]] QCPAxisRect* panel(int i) const { return panels_[static_cast<std::size_t>(i)]; }
    [[nodiscard]] QCPAxis* x(int i) const { return panel(i)->axis(QCPAxis::atBottom); }
    [[nodiscard]] QCPAxis* y(int i) const { return panel(i)->axis(QCPAxis::atLeft); }

    /// A line against the panel's axes; a NaN value leaves a gap.
    QCPGraph* line(int i, const QString& name, const QVector<double>& xs, const QVector<double>& ys, const QPen& p,
                   bool inLegend = true)
    {
        QCPGraph* g = plot_.addGraph(x(i), y(i));
        g->setData(xs, ys, true);
        g->setName(name);
        g->setPen(p);
        if (!inLegend)
            g->removeFromLegend();
        return g;
    }

    /// A horizontal line at `value` over [x0, x1].
    QCPGraph* level(int i, const QString& name, double value, double x0, double x1, const QPen& p, bool inLegend = true)
    {
        return line(i, name, {x0, x1}, {value, value}, p, inLegend);
    }

    /// Crosses at the given points, for violations.
    QCPGraph* crosses(int i, const QString& name, const QVector<double>& xs, const QVector<double>& ys)
    {
        QCPGraph* g = plot_.addGraph(x(i), y(i));
        g->setData(xs, ys, true);
        g->setName(name);
        g->setLineStyle(QCPGraph::lsNone);
        g->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCross, pen(palette::violation(), 1.5), Qt::NoBrush, 7));
        if (xs.isEmpty())
            g->removeFromLegend();
        return g;
    }

    /// Shades the headland (U-turn) phases of a panel over its whole height, behind the grid; the
    /// legend gets one entry for them.
    void shadeHeadland(int i, const std::vector<Interval>& intervals, bool inLegend)
    {
        for (const auto& [t0, t1] : intervals) {
            auto* rect = new QCPItemRect(&plot_);
            rect->setLayer(QStringLiteral("background"));
            rect->setClipAxisRect(panel(i));
            for (QCPItemPosition* corner : {rect->topLeft, rect->bottomRight}) {
                corner->setAxisRect(panel(i));
                corner->setAxes(x(i), y(i));
                corner->setTypeX(QCPItemPosition::ptPlotCoords);
                corner->setTypeY(QCPItemPosition::ptAxisRectRatio);
            }
            rect->topLeft->setCoords(t0, 0.0);
            rect->bottomRight->setCoords(t1, 1.0);
            rect->setPen(Qt::NoPen);
            rect->setBrush(palette::headlandShade());
        }
        if (inLegend && !intervals.empty()) {
            // An empty graph only for its legend entry.
            QCPGraph* g = plot_.addGraph(x(i), y(i));
            g->setName(QStringLiteral("U-turn in the headland"));
            g->setPen(Qt::NoPen);
            g->setBrush(QColor(0xD8, 0xD8, 0xD8));
        }
    }

    /// Legend entries per row.
    void setLegendColumns(int n) { plot_.legend->setWrap(n); }

    /// Height of panel i relative to the others (1 by default).
    void setPanelStretch(int i, double factor) { plot_.plotLayout()->setRowStretchFactor(2 + i, factor); }

    /// Lays the figure out at `size` (pixels), so that axis rects have their final size.
    void layOut(QSize size)
    {
        plot_.setViewport(QRect(QPoint(0, 0), size));
        plot_.replot();
    }

    [[nodiscard]] Expected<void> save(const QString& filePath, QSize size)
    {
        layOut(size);
        const QPixmap image = plot_.toPixmap(size.width(), size.height(), 1.0);
        QSaveFile file(filePath);
        if (!file.open(QIODevice::WriteOnly))
            return fail(Error::Kind::Io, QStringLiteral("Cannot write the plot: %1.").arg(file.errorString()), filePath);
        if (image.isNull() || !image.save(&file, "PNG")) {
            file.cancelWriting();
            return fail(Error::Kind::Io, QStringLiteral("Cannot encode the plot as PNG (%1 x %2 pixels).")
                                             .arg(size.width())
                                             .arg(size.height()),
                        filePath);
        }
        if (!file.commit())
            return fail(Error::Kind::Io, QStringLiteral("Cannot write the plot: %1.").arg(file.errorString()), filePath);
        return {};
    }

private:
    void styleAxis(QCPAxis* axis)
    {
        QFont labelFont = plot_.font();
        labelFont.setPointSizeF(11.0);
        QFont tickFont = plot_.font();
        tickFont.setPointSizeF(10.0);
        axis->setLabelFont(labelFont);
        axis->setTickLabelFont(tickFont);
        axis->grid()->setPen(pen(QColor(0xD0, 0xD0, 0xD0), 1.0, Qt::DotLine));
        axis->grid()->setSubGridVisible(false);
    }

    QCustomPlot plot_;
    std::vector<QCPAxisRect*> panels_;
};

/// The columns of a run the plots draw from, as QVectors.
struct Series {
    QVector<double> t, x, y, psiDeg, xRef, yRef, psiRefDeg, headingErrorDeg;
    QVector<double> laneLeft, laneRight;
    QVector<double> deltaFDeg, deltaRDeg, deltaFCmdDeg, deltaRCmdDeg;
    QVector<double> sx, sy, spsi;

    explicit Series(const std::vector<SimSample>& samples)
    {
        for (const SimSample& s : samples) {
            t << s.t;
            x << s.pose.x();
            y << s.pose.y();
            psiDeg << s.pose.z() * kDeg;
            xRef << s.ref.x();
            yRef << s.ref.y();
            psiRefDeg << s.ref.z() * kDeg;
            headingErrorDeg << s.headingError * kDeg;
            laneLeft << (s.bed >= 0 ? s.laneLeft : kNaN);
            laneRight << (s.bed >= 0 ? s.laneRight : kNaN);
            deltaFDeg << s.deltaF * kDeg;
            deltaRDeg << s.deltaR * kDeg;
            deltaFCmdDeg << s.deltaFCmd * kDeg;
            deltaRCmdDeg << s.deltaRCmd * kDeg;
            sx << s.S.x();
            sy << s.S.y();
            spsi << s.S.z();
        }
    }
};

QString controllerName(ControllerKind kind)
{
    switch (kind) {
    case ControllerKind::Bsmc: return QStringLiteral("BSMC");
    case ControllerKind::FeedForward: return QStringLiteral("feed-forward only");
    case ControllerKind::PurePursuit: return QStringLiteral("pure pursuit");
    case ControllerKind::Stanley: return QStringLiteral("Stanley");
    }
    return {};
}

QString number(double v, int decimals) { return QString::number(v, 'f', decimals); }

// --- Fig. 5/7: the map ----------------------------------------------------------------------------

Expected<void> drawPath(const SimResult& result, const PlannedPath& path, const FieldModel& field,
                        const VehicleFootprint& footprint, const QString& file, const SimPlotOptions& options)
{
    Figure fig(QStringLiteral("Path, wheel tracks and beds (Figs. 5 and 7)"), options.context, 1);
    fig.x(0)->setLabel(QStringLiteral("x, east (m)"));
    fig.y(0)->setLabel(QStringLiteral("y, north (m)"));
    Span xs, ys;

    // Beds: filled gray strips, w_f wide, along each row's centre line.
    bool first = true;
    for (const Bed& bed : field.beds()) {
        const Eigen::Vector2d along = (bed.end - bed.start).normalized();
        const Eigen::Vector2d side = Eigen::Vector2d(-along.y(), along.x()) * (0.5 * bed.width);
        const Eigen::Vector2d corners[] = {bed.start + side, bed.end + side, bed.end - side, bed.start - side,
                                           bed.start + side};
        auto* strip = new QCPCurve(fig.x(0), fig.y(0));
        QVector<double> cx, cy;
        for (const Eigen::Vector2d& c : corners) {
            cx << c.x();
            cy << c.y();
            xs.add(c.x());
            ys.add(c.y());
        }
        strip->setData(cx, cy);
        strip->setPen(Qt::NoPen);
        strip->setBrush(palette::bed());
        strip->setName(QStringLiteral("bed (crop strip, w_f = %1 m)").arg(number(bed.width, 2)));
        if (!first)
            strip->removeFromLegend();
        first = false;
    }

    // The field boundary: the headland's outer edge.
    if (!field.boundary().empty()) {
        auto* boundary = new QCPCurve(fig.x(0), fig.y(0));
        QVector<double> bx, by;
        for (const Eigen::Vector2d& p : field.boundary()) {
            bx << p.x();
            by << p.y();
            xs.add(p.x());
            ys.add(p.y());
        }
        bx << field.boundary().front().x();
        by << field.boundary().front().y();
        boundary->setData(bx, by);
        boundary->setPen(pen(palette::fieldBoundary(), 1.2, Qt::DashDotLine));
        boundary->setName(QStringLiteral("field boundary (headland edge, w_b = %1 m)").arg(number(field.params().wb, 1)));
    }

    // Wheel tracks: each wheel's contact point, lf ahead of and L - lf behind the centre of gravity.
    const double lf = result.config.vehicle.lf;
    const double offsets[2] = {lf, lf - footprint.wheelbase};  // front, rear
    const double halfTrack = 0.5 * footprint.track;
    const double onBedMargin = 0.5 * footprint.tyreWidth;
    QVector<double> badX, badY;
    for (int side = 0; side < 2; ++side) {  // left, right
        const double lateral = side == 0 ? halfTrack : -halfTrack;
        for (int axle = 0; axle < 2; ++axle) {
            QVector<double> wx, wy;
            wx.reserve(static_cast<qsizetype>(result.samples.size()));
            wy.reserve(static_cast<qsizetype>(result.samples.size()));
            for (const SimSample& s : result.samples) {
                const double c = std::cos(s.pose.z());
                const double sn = std::sin(s.pose.z());
                const Eigen::Vector2d w(s.pose.x() + c * offsets[axle] - sn * lateral,
                                        s.pose.y() + sn * offsets[axle] + c * lateral);
                wx << w.x();
                wy << w.y();
                xs.add(w.x());
                ys.add(w.y());
                if (field.bedAt(w, onBedMargin) >= 0) {
                    badX << w.x();
                    badY << w.y();
                }
            }
            thin(wx, wy, kMapStepM);
            auto* track = new QCPCurve(fig.x(0), fig.y(0));
            track->setData(wx, wy);
            track->setPen(pen(side == 0 ? palette::leftWheel() : palette::rightWheel(), 1.2));
            track->setName(side == 0 ? QStringLiteral("left wheel tracks (front, rear)")
                                     : QStringLiteral("right wheel tracks (front, rear)"));
            if (axle == 1)
                track->removeFromLegend();
        }
    }

    // The actual path of the centre of gravity over the wheel tracks, and the planned path dashed on
    // top of it: the two lie within millimetres of each other, and the dashes let both show.
    {
        QVector<double> ax, ay;
        for (const SimSample& s : result.samples) {
            ax << s.pose.x();
            ay << s.pose.y();
        }
        xs.add(ax);
        ys.add(ay);
        thin(ax, ay, kMapStepM);
        auto* actual = new QCPCurve(fig.x(0), fig.y(0));
        actual->setData(ax, ay);
        actual->setPen(pen(palette::actual(), 2.0));
        actual->setName(QStringLiteral("actual path (centre of gravity)"));
    }

    // Planned path from the spline itself, every 50 ms of path time.
    {
        QVector<double> px, py;
        const double duration = path.spline.duration();
        const int n = std::max(2, static_cast<int>(std::ceil(duration / 0.05)) + 1);
        for (int i = 0; i < n; ++i) {
            const Eigen::Vector2d p = path.spline.position(duration * i / (n - 1));
            px << p.x();
            py << p.y();
        }
        auto* planned = new QCPCurve(fig.x(0), fig.y(0));
        planned->setData(px, py);
        planned->setPen(pen(palette::planned(), 1.6, Qt::DashLine));
        planned->setName(QStringLiteral("planned path"));
    }

    if (!badX.isEmpty()) {
        auto* bad = new QCPCurve(fig.x(0), fig.y(0));
        bad->setData(badX, badY);
        bad->setLineStyle(QCPCurve::lsNone);
        bad->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCross, pen(palette::violation(), 1.5), Qt::NoBrush, 7));
        bad->setScatterSkip(9);
        bad->setName(QStringLiteral("wheel on a bed"));
    }

    // Equal aspect ratio: one metre is as long on x as on y. The axis rect's size is only known
    // once the figure is laid out, and the tick labels that come with the new ranges can move the
    // margins a little, so settle it twice.
    const QSize size = options.mapSizePx;
    const double xMid = 0.5 * (xs.lo + xs.hi);
    const double yMid = 0.5 * (ys.lo + ys.hi);
    const double pad = 0.5;  // m
    const double xHalf = 0.5 * (xs.hi - xs.lo) + pad;
    const double yHalf = 0.5 * (ys.hi - ys.lo) + pad;
    for (int pass = 0; pass < 3; ++pass) {
        fig.layOut(size);
        const double w = std::max(1, fig.panel(0)->width());
        const double h = std::max(1, fig.panel(0)->height());
        const double metresPerPixel = std::max(2.0 * xHalf / w, 2.0 * yHalf / h);
        fig.x(0)->setRange(xMid - 0.5 * w * metresPerPixel, xMid + 0.5 * w * metresPerPixel);
        fig.y(0)->setRange(yMid - 0.5 * h * metresPerPixel, yMid + 0.5 * h * metresPerPixel);
    }
    return fig.save(file, size);
}

// --- Fig. 6: heading --------------------------------------------------------------------------------

Expected<void> drawHeading(const SimResult& result, const PlannedPath& path, const QString& file,
                           const SimPlotOptions& options)
{
    const Series s(result.samples);
    const double t1 = s.t.back();
    Figure fig(QStringLiteral("Target and actual heading (Fig. 6)"), options.context, 2);
    const auto headland = headlandIntervals(path);
    fig.shadeHeadland(0, headland, true);
    fig.shadeHeadland(1, headland, false);
    fig.line(0, QStringLiteral("target heading psi_ref"), s.t, s.psiRefDeg, pen(palette::planned(), 1.6, Qt::DashLine));
    fig.line(0, QStringLiteral("actual heading psi"), s.t, s.psiDeg, pen(palette::actual(), 1.4));
    fig.line(1, QStringLiteral("heading error psi - psi_ref"), s.t, s.headingErrorDeg, pen(palette::actual(), 1.0),
             false);
    fig.level(1, QString(), 0.0, 0.0, t1, pen(palette::planned(), 1.0, Qt::DashLine), false);

    Span a, e;
    a.add(s.psiRefDeg);
    a.add(s.psiDeg);
    e.add(s.headingErrorDeg);
    for (int i = 0; i < 2; ++i) {
        fig.x(i)->setLabel(QStringLiteral("t (s)"));
        fig.x(i)->setRange(0.0, t1);
    }
    fig.y(0)->setLabel(QStringLiteral("heading (deg, counter-clockwise from east)"));
    fig.y(0)->setRange(a.padded(0.05, 5.0));
    fig.y(1)->setLabel(QStringLiteral("psi - psi_ref (deg)"));
    fig.y(1)->setRange(e.padded(0.1, 0.1));
    fig.setPanelStretch(1, 0.5);
    return fig.save(file, options.timeSizePx);
}

// --- Fig. 8: lane margins ---------------------------------------------------------------------------

Expected<void> drawLaneMargins(const SimResult& result, const PlannedPath& path, const FieldModel& field,
                               const VehicleFootprint& footprint, const QString& file, const SimPlotOptions& options)
{
    const Series s(result.samples);
    const double t1 = s.t.back();
    const double edge = 0.5 * field.params().wf + 0.5 * footprint.tyreWidth;  // READING-NOTES §3
    const double nominal = 0.5 * footprint.track;
    Figure fig(QStringLiteral("Lane margins: wheel tracks against the bed edges (Fig. 8)"), options.context, 2);
    fig.setLegendColumns(2);
    const auto headland = headlandIntervals(path);
    fig.shadeHeadland(0, headland, true);
    fig.shadeHeadland(1, headland, false);

    const QVector<double>* lanes[2] = {&s.laneLeft, &s.laneRight};
    const QColor colours[2] = {palette::leftWheel(), palette::rightWheel()};
    const QString names[2] = {QStringLiteral("left wheel track w_dl"), QStringLiteral("right wheel track w_dr")};
    const double sign[2] = {1.0, -1.0};
    bool violationInLegend = false;
    for (int i = 0; i < 2; ++i) {
        const QVector<double>& lane = *lanes[i];
        fig.level(i, QStringLiteral("robot centred on the bed: +/- w/2 = %1 m").arg(number(nominal, 3)),
                  sign[i] * nominal, 0.0, t1, pen(QColor(0x80, 0x80, 0x80), 1.0, Qt::DotLine), i == 0);
        fig.level(i, QStringLiteral("bed edge +/- w_f/2 = %1 m").arg(number(edge, 3)), sign[i] * edge, 0.0, t1,
                  pen(palette::limit(), 1.6, Qt::DashLine), i == 0);
        QCPGraph* track = fig.line(i, names[i], s.t, lane, pen(colours[i], 1.4));

        // Violations, and where the track came closest to the bed edge.
        QVector<double> badT, badV;
        double worst = std::numeric_limits<double>::infinity();
        double worstT = kNaN;
        Span span;
        span.add(sign[i] * edge);
        span.add(sign[i] * nominal);
        for (qsizetype k = 0; k < lane.size(); ++k) {
            if (!std::isfinite(lane[k]))
                continue;
            span.add(lane[k]);
            const double margin = std::abs(lane[k]) - edge;
            if (margin < worst) {
                worst = margin;
                worstT = s.t[k];
            }
            if (margin < 0.0) {
                badT << s.t[k];
                badV << lane[k];
            }
        }
        QCPGraph* bad = fig.crosses(i, QStringLiteral("wheel on the bed"), badT, badV);
        if (!badT.isEmpty()) {
            bad->setScatterSkip(9);
            if (violationInLegend)
                bad->removeFromLegend();
            violationInLegend = true;
        }
        // The closest approach goes into the legend, where it can cover no data.
        if (std::isfinite(worst))
            track->setName(QStringLiteral("%1 (closest to the bed edge: %2 m at t = %3 s)")
                               .arg(names[i], number(worst, 3), number(worstT, 1)));
        fig.x(i)->setLabel(QStringLiteral("t (s)"));
        fig.x(i)->setRange(0.0, t1);
        fig.y(i)->setLabel(i == 0 ? QStringLiteral("w_dl (m, left of the bed centre line)")
                                  : QStringLiteral("w_dr (m, left of the bed centre line)"));
        fig.y(i)->setRange(span.padded(0.12, 0.02));
    }
    return fig.save(file, options.timeSizePx);
}

// --- Fig. 9: steering angles ------------------------------------------------------------------------

Expected<void> drawSteering(const SimResult& result, const PlannedPath& path, const QString& file,
                            const SimPlotOptions& options)
{
    const Series s(result.samples);
    const double t1 = s.t.back();
    const double limitDeg = result.config.limits.steerMaxRad * kDeg;
    Figure fig(QStringLiteral("Steering angles (Fig. 9)"), options.context, 2);
    fig.setLegendColumns(2);
    const auto headland = headlandIntervals(path);
    const QVector<double>* actual[2] = {&s.deltaFDeg, &s.deltaRDeg};
    const QVector<double>* commanded[2] = {&s.deltaFCmdDeg, &s.deltaRCmdDeg};
    const QColor colours[2] = {palette::frontAxle(), palette::rearAxle()};
    const QString axle[2] = {QStringLiteral("front"), QStringLiteral("rear")};
    const QString symbol[2] = {QStringLiteral("delta_f"), QStringLiteral("delta_r")};
    for (int i = 0; i < 2; ++i) {
        fig.shadeHeadland(i, headland, i == 0);
        fig.level(i, QStringLiteral("steering limit +/- %1 deg").arg(number(limitDeg, 1)), limitDeg, 0.0, t1,
                  pen(palette::limit(), 1.6, Qt::DashLine), i == 0);
        fig.level(i, QString(), -limitDeg, 0.0, t1, pen(palette::limit(), 1.6, Qt::DashLine), false);
        fig.line(i, QStringLiteral("%1 commanded").arg(symbol[i]), s.t, *commanded[i], pen(faded(colours[i], 110), 1.0));
        fig.line(i, QStringLiteral("%1 actual (lagged, rate-limited)").arg(symbol[i]), s.t, *actual[i],
                 pen(colours[i], 1.6));
        fig.x(i)->setLabel(QStringLiteral("t (s)"));
        fig.x(i)->setRange(0.0, t1);
        fig.y(i)->setLabel(QStringLiteral("%1 %2 (deg)").arg(axle[i], symbol[i]));
        fig.y(i)->setRange(-1.12 * limitDeg, 1.12 * limitDeg);
    }
    return fig.save(file, options.timeSizePx);
}

// --- S against time ---------------------------------------------------------------------------------

Expected<void> drawSlidingSurface(const SimResult& result, const PlannedPath& path, const QString& file,
                                  const SimPlotOptions& options)
{
    const Series s(result.samples);
    const double t1 = s.t.back();
    const bool smc = result.controller == ControllerKind::Bsmc;
    const double phi = result.controllerParams.phi;
    const QString title = smc ? QStringLiteral("Sliding variable S = k e1 + e2 (eq. 25)")
                              : QStringLiteral("Sliding variable S (eq. 25): not defined for %1, drawn as 0")
                                    .arg(controllerName(result.controller));
    Figure fig(title, options.context, 2);
    const auto headland = headlandIntervals(path);
    fig.shadeHeadland(0, headland, true);
    fig.shadeHeadland(1, headland, false);
    Span pos, hdg;
    if (smc) {
        fig.level(0, QStringLiteral("boundary layer +/- Phi = %1 m/s (rad/s for S_psi)").arg(number(phi, 3)), phi, 0.0, t1,
                  pen(palette::limit(), 1.4, Qt::DashLine));
        fig.level(0, QString(), -phi, 0.0, t1, pen(palette::limit(), 1.4, Qt::DashLine), false);
        fig.level(1, QString(), phi, 0.0, t1, pen(palette::limit(), 1.4, Qt::DashLine), false);
        fig.level(1, QString(), -phi, 0.0, t1, pen(palette::limit(), 1.4, Qt::DashLine), false);
    }
    // Thin pens: S carries the estimator's noise, and wide antialiased strokes of a noisy signal
    // take seconds to render.
    fig.line(0, QStringLiteral("S_x"), s.t, s.sx, pen(palette::componentX(), 1.0));
    fig.line(0, QStringLiteral("S_y"), s.t, s.sy, pen(palette::componentY(), 1.0));
    fig.line(1, QStringLiteral("S_psi"), s.t, s.spsi, pen(palette::componentHeading(), 1.0));
    pos.add(s.sx);
    pos.add(s.sy);
    hdg.add(s.spsi);
    if (smc) {
        for (Span* span : {&pos, &hdg}) {
            span->add(phi);
            span->add(-phi);
        }
    }
    for (int i = 0; i < 2; ++i) {
        fig.x(i)->setLabel(QStringLiteral("t (s)"));
        fig.x(i)->setRange(0.0, t1);
    }
    fig.y(0)->setLabel(QStringLiteral("S_x, S_y (m/s)"));
    fig.y(0)->setRange(pos.padded(0.08, 1e-3));
    fig.y(1)->setLabel(QStringLiteral("S_psi (rad/s)"));
    fig.y(1)->setRange(hdg.padded(0.08, 1e-3));
    return fig.save(file, options.timeSizePx);
}

}  // namespace

QString fileName(SimPlot plot)
{
    switch (plot) {
    case SimPlot::Path: return QStringLiteral("path.png");
    case SimPlot::Heading: return QStringLiteral("heading.png");
    case SimPlot::LaneMargins: return QStringLiteral("lane-margins.png");
    case SimPlot::Steering: return QStringLiteral("steering.png");
    case SimPlot::SlidingSurface: return QStringLiteral("sliding-surface.png");
    }
    return {};
}

QSize imageSize(SimPlot plot, const SimPlotOptions& options)
{
    return plot == SimPlot::Path ? options.mapSizePx : options.timeSizePx;
}

Expected<void> writeSimPlot(SimPlot plot, const SimResult& result, const PlannedPath& path, const FieldModel& field,
                            const VehicleFootprint& footprint, const QString& filePath, const SimPlotOptions& options)
{
    if (qobject_cast<QApplication*>(QCoreApplication::instance()) == nullptr)
        return fail(Error::Kind::Invalid,
                    QStringLiteral("Plots need a QApplication (QCustomPlot is a widget); none was created."), filePath);
    if (result.samples.size() < 2)
        return fail(Error::Kind::Invalid,
                    QStringLiteral("A plot needs at least two samples of the run; it has %1.").arg(result.samples.size()),
                    filePath);
    for (const QSize& size : {options.mapSizePx, options.timeSizePx})
        if (size.width() < 200 || size.height() < 200 || size.width() > 10000 || size.height() > 10000)
            return fail(Error::Kind::Invalid,
                        QStringLiteral("A plot must be 200 to 10000 pixels wide and high; %1 x %2 pixels was asked for.")
                            .arg(size.width())
                            .arg(size.height()),
                        filePath);
    switch (plot) {
    case SimPlot::Path: return drawPath(result, path, field, footprint, filePath, options);
    case SimPlot::Heading: return drawHeading(result, path, filePath, options);
    case SimPlot::LaneMargins: return drawLaneMargins(result, path, field, footprint, filePath, options);
    case SimPlot::Steering: return drawSteering(result, path, filePath, options);
    case SimPlot::SlidingSurface: return drawSlidingSurface(result, path, filePath, options);
    }
    return {};
}

Expected<QStringList> writeSimPlots(const SimResult& result, const PlannedPath& path, const FieldModel& field,
                                    const VehicleFootprint& footprint, const QString& dir,
                                    const SimPlotOptions& options)
{
    if (!QDir().mkpath(dir))
        return fail(Error::Kind::Io, QStringLiteral("Cannot create the plot directory."), dir);
    QStringList written;
    for (SimPlot plot : kAllSimPlots) {
        const QString filePath = QDir(dir).filePath(options.filePrefix + fileName(plot));
        if (auto r = writeSimPlot(plot, result, path, field, footprint, filePath, options); !r)
            return std::unexpected(r.error());
        written << filePath;
    }
    return written;
}

}  // namespace sp::plots
