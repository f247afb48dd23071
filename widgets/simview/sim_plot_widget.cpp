#include "sim_plot_widget.h"

#include "plot_palette.h"
#include "sim_runner.h"

#include <qcustomplot.h>

#include <QFileDialog>
#include <QHBoxLayout>
#include <QLabel>
#include <QMenu>
#include <QMessageBox>
#include <QPdfWriter>
#include <QSaveFile>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace sp {

namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// One curve of a plot: its CSV column (with unit), legend label, panel, look and value.
struct SeriesDef {
    QString column;
    QString label;
    int panel = 0;
    QColor colour;
    Qt::PenStyle style = Qt::SolidLine;
    double width = 1.4;
    double (*value)(const SimSample&) = nullptr;
};

/// A horizontal reference line of a panel (a limit or the nominal position).
struct LevelDef {
    int panel = 0;
    double value = 0.0;
    QColor colour;
    Qt::PenStyle style = Qt::DashLine;
};

struct PanelDef {
    QString yLabel;
    double minHalfRange = 1.0;  ///< the default value range is at least +/- this around its middle
};

QPen makePen(const QColor& c, double width, Qt::PenStyle style = Qt::SolidLine)
{
    QPen p(c, width, style);
    p.setCapStyle(Qt::FlatCap);
    return p;
}

QString hex(const QColor& c)
{
    return c.name(QColor::HexRgb);
}

/// What a kind of plot shows: its title, panels and series.
struct Definitions {
    QString title;
    std::vector<PanelDef> panels;
    std::vector<SeriesDef> series;
};

Definitions definitions(SimPlotKind kind)
{
    Definitions defs;
    switch (kind) {
    case SimPlotKind::Heading:
        defs.title = SimPlotWidget::tr("Heading (deg)");
        defs.panels = {{SimPlotWidget::tr("ψ (deg)"), 5.0}};
        defs.series = {{QStringLiteral("psi_ref_deg"), SimPlotWidget::tr("target ψ_ref"), 0, palette::planned(), Qt::DashLine, 1.4,
                     [](const SimSample& s) { return s.ref.z() * kDeg; }},
                    {QStringLiteral("psi_deg"), SimPlotWidget::tr("actual ψ"), 0, palette::actual(), Qt::SolidLine, 1.4,
                     [](const SimSample& s) { return s.pose.z() * kDeg; }}};
        break;
    case SimPlotKind::LaneMargins:
        defs.title = SimPlotWidget::tr("Lane margins (m)");
        defs.panels = {{SimPlotWidget::tr("w_dl (m)"), 0.05}, {SimPlotWidget::tr("w_dr (m)"), 0.05}};
        defs.series = {{QStringLiteral("w_dl_m"), SimPlotWidget::tr("left track w_dl"), 0, palette::leftWheel(), Qt::SolidLine, 1.4,
                     [](const SimSample& s) { return s.bed >= 0 ? s.laneLeft : kNaN; }},
                    {QStringLiteral("w_dr_m"), SimPlotWidget::tr("right track w_dr"), 1, palette::rightWheel(), Qt::SolidLine, 1.4,
                     [](const SimSample& s) { return s.bed >= 0 ? s.laneRight : kNaN; }}};
        break;
    case SimPlotKind::CrossTrack:
        defs.title = SimPlotWidget::tr("Cross-track error (cm, + left)");
        defs.panels = {{SimPlotWidget::tr("e (cm)"), 1.0}};
        defs.series = {{QStringLiteral("cross_track_cm"), SimPlotWidget::tr("cross-track error"), 0, palette::actual(), Qt::SolidLine, 1.2,
                     [](const SimSample& s) { return s.crossTrack * 100.0; }}};
        break;
    case SimPlotKind::Steering:
        defs.title = SimPlotWidget::tr("Steering angles (deg)");
        defs.panels = {{SimPlotWidget::tr("δ (deg)"), 5.0}};
        defs.series = {{QStringLiteral("delta_f_deg"), SimPlotWidget::tr("front δ_f"), 0, palette::frontAxle(), Qt::SolidLine, 1.2,
                     [](const SimSample& s) { return s.deltaF * kDeg; }},
                    {QStringLiteral("delta_r_deg"), SimPlotWidget::tr("rear δ_r"), 0, palette::rearAxle(), Qt::SolidLine, 1.2,
                     [](const SimSample& s) { return s.deltaR * kDeg; }}};
        break;
    case SimPlotKind::SlidingSurface:
        defs.title = SimPlotWidget::tr("Sliding variable S (eq. 25)");
        defs.panels = {{SimPlotWidget::tr("S"), 0.01}};
        defs.series = {{QStringLiteral("s_x_mps"), SimPlotWidget::tr("S_x (m/s)"), 0, palette::componentX(), Qt::SolidLine, 1.0,
                     [](const SimSample& s) { return s.S.x(); }},
                    {QStringLiteral("s_y_mps"), SimPlotWidget::tr("S_y (m/s)"), 0, palette::componentY(), Qt::SolidLine, 1.0,
                     [](const SimSample& s) { return s.S.y(); }},
                    {QStringLiteral("s_psi_radps"), SimPlotWidget::tr("S_ψ (rad/s)"), 0, palette::componentHeading(), Qt::SolidLine, 1.0,
                     [](const SimSample& s) { return s.S.z(); }}};
        break;
    }

    return defs;
}

/// The curve thinned to at most two points (the minimum and the maximum, in time order) per
/// bucket of [t0, t1], with one point beyond each end so that lines leave the axis rect. A bucket
/// containing a NaN gets a NaN, so gaps (e.g. lane margins in the headland) stay gaps.
QVector<QCPGraphData> thinToPixels(const QVector<double>& t, const QVector<double>& v, double t0, double t1, int buckets)
{
    QVector<QCPGraphData> out;
    if (t.isEmpty())
        return out;
    auto lo = std::lower_bound(t.begin(), t.end(), t0);
    auto hi = std::upper_bound(t.begin(), t.end(), t1);
    qsizetype i0 = std::max<qsizetype>(0, (lo - t.begin()) - 1);
    qsizetype i1 = std::min<qsizetype>(t.size(), (hi - t.begin()) + 1);
    const qsizetype n = i1 - i0;
    if (n <= 0)
        return out;
    buckets = std::max(buckets, 16);
    if (n <= 2 * buckets) {
        out.reserve(n);
        for (qsizetype i = i0; i < i1; ++i)
            out.append(QCPGraphData(t[i], v[i]));
        return out;
    }
    out.reserve(2 * buckets + 4);
    const double width = (t1 - t0) / buckets;
    qsizetype i = i0;
    while (i < i1) {
        const auto bucket = static_cast<long long>(std::floor((t[i] - t0) / width));
        qsizetype minI = -1, maxI = -1;
        bool gap = false;
        qsizetype j = i;
        for (; j < i1 && static_cast<long long>(std::floor((t[j] - t0) / width)) == bucket; ++j) {
            if (!std::isfinite(v[j])) {
                gap = true;
                continue;
            }
            if (minI < 0 || v[j] < v[minI])
                minI = j;
            if (maxI < 0 || v[j] > v[maxI])
                maxI = j;
        }
        if (minI >= 0) {
            const qsizetype a = std::min(minI, maxI), b = std::max(minI, maxI);
            out.append(QCPGraphData(t[a], v[a]));
            if (b != a)
                out.append(QCPGraphData(t[b], v[b]));
        }
        if (gap)
            out.append(QCPGraphData(t[std::min(j, i1) - 1], kNaN));
        i = j;
    }
    return out;
}

}  // namespace

/// A run's columns for one kind of plot, at full rate (the cursor readout, CSV, zooming in) and
/// thinned over the whole run for a plot `columns` pixels wide (what is drawn after a change).
/// Immutable once made, so that it is made on a worker thread and shared by the GUI.
struct SimPlotData {
    QVector<double> t;                   ///< s, one per sample
    std::vector<QVector<double>> values;  ///< per series, in the units drawn
    double endT = 1.0;                   ///< the time axis of the whole run is [0, endT]
    int columns = 0;                     ///< `thinned` was made for this many buckets over [0, endT]
    std::vector<QSharedPointer<QCPGraphDataContainer>> thinned;  ///< per series
    std::vector<std::pair<double, double>> span;                  ///< per panel: finite min and max (min > max: none)
};

namespace {

std::shared_ptr<const SimPlotData> prepareData(SimPlotKind kind, const SimResult& result, int columns, const QVector<double>& t)
{
    const Definitions defs = definitions(kind);
    auto data = std::make_shared<SimPlotData>();
    const auto& samples = result.samples;
    const auto n = static_cast<qsizetype>(samples.size());
    data->t = t;  // shared, not copied
    data->endT = samples.empty() ? 1.0 : std::max(samples.back().t, 1e-3);
    data->columns = std::max(16, columns);
    data->span.assign(defs.panels.size(), {std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()});
    for (const SeriesDef& def : defs.series) {
        QVector<double> v(n);
        double* out = v.data();
        auto& [lo, hi] = data->span[static_cast<std::size_t>(def.panel)];
        for (qsizetype k = 0; k < n; ++k) {
            const double x = def.value(samples[static_cast<std::size_t>(k)]);
            out[k] = x;
            if (std::isfinite(x)) {
                lo = std::min(lo, x);
                hi = std::max(hi, x);
            }
        }
        auto container = QSharedPointer<QCPGraphDataContainer>::create();
        container->set(thinToPixels(data->t, v, 0.0, data->endT, data->columns), true);
        data->thinned.push_back(std::move(container));
        data->values.push_back(std::move(v));
    }
    return data;
}

QVector<double> timeColumn(const SimResult& result)
{
    QVector<double> t(static_cast<qsizetype>(result.samples.size()));
    for (std::size_t k = 0; k < result.samples.size(); ++k)
        t[static_cast<qsizetype>(k)] = result.samples[k].t;
    return t;
}

}  // namespace

std::shared_ptr<const SimPlotData> SimPlotWidget::prepare(SimPlotKind kind, const SimResult& result, int columns)
{
    return prepareData(kind, result, columns, timeColumn(result));
}

std::array<std::shared_ptr<const SimPlotData>, 5> SimPlotWidget::prepareAll(const SimResult& result, const std::array<int, 5>& columns)
{
    const QVector<double> t = timeColumn(result);
    std::array<std::shared_ptr<const SimPlotData>, 5> out;
    for (SimPlotKind k : kAllSimPlotKinds) {
        const auto i = static_cast<std::size_t>(k);
        out[i] = prepareData(k, result, columns[i], t);
    }
    return out;
}

struct SimPlotWidget::Impl {
    QCustomPlot* plot = nullptr;
    QLabel* titleLabel = nullptr;
    QLabel* legendLabel = nullptr;
    SimPlotKind kind = SimPlotKind::Heading;
    std::vector<PanelDef> panels;
    std::vector<QCPAxisRect*> rects;
    std::vector<SeriesDef> series;
    std::vector<QCPGraph*> graphs;       // current run, one per series
    std::vector<QCPGraph*> ghostGraphs;  // previous run, one per series
    std::vector<QCPItemStraightLine*> cursors;
    std::vector<QCPItemStraightLine*> levelItems;  // limits and reference levels of the current run
    std::vector<QCPAbstractItem*> shadeItems;      // the headland shading of `shadedMission`'s path
    std::shared_ptr<const Mission> shadedMission;
    std::shared_ptr<const SimRun> current, ghost;
    std::shared_ptr<const SimPlotData> data, ghostData;
    double cursorT = 0.0;
    double endT = 1.0;
    bool userZoomed = false;
    bool syncing = false;
    QPoint pressPos;
    QString title;

    [[nodiscard]] int columns() const { return rects.empty() ? 16 : std::max(16, rects[0]->width()); }

    /// The run's prepared columns (made by the worker, or kept from when it was shown), or made now.
    [[nodiscard]] std::shared_ptr<const SimPlotData> dataFor(const std::shared_ptr<const SimRun>& run) const
    {
        if (!run || !run->result)
            return nullptr;
        if (const auto& prepared = run->plots[static_cast<std::size_t>(kind)])
            return prepared;
        if (run == current && data)
            return data;
        if (run == ghost && ghostData)
            return ghostData;
        return SimPlotWidget::prepare(kind, *run->result, columns());
    }

    void rethin()
    {
        if (rects.empty())
            return;
        const QCPRange r = rects[0]->axis(QCPAxis::atBottom)->range();
        const int buckets = columns();
        // The whole run at the plot's width is what the worker thinned already: shared, not redone.
        auto thinned = [&](const std::shared_ptr<const SimPlotData>& d, std::size_t i) {
            if (!d || i >= d->values.size())
                return QSharedPointer<QCPGraphDataContainer>::create();
            if (d->columns == buckets && std::abs(r.lower) < 1e-12 && std::abs(r.upper - d->endT) < 1e-12)
                return d->thinned[i];
            auto c = QSharedPointer<QCPGraphDataContainer>::create();
            c->set(thinToPixels(d->t, d->values[i], r.lower, r.upper, buckets), true);
            return c;
        };
        for (std::size_t i = 0; i < series.size(); ++i) {
            graphs[i]->setData(thinned(data, i));
            ghostGraphs[i]->setData(thinned(ghostData, i));
        }
    }

    /// Sets each panel's value range to its data, padded. With `keepIfFits` a range that still
    /// holds the data, and is not more than half empty, stays: after a small gain change the axes
    /// stand still, which makes the run easier to compare with its ghost and lets the plot redraw
    /// only its curves.
    void fitValues(bool keepIfFits = false)
    {
        for (std::size_t p = 0; p < rects.size(); ++p) {
            double lo = std::numeric_limits<double>::infinity(), hi = -lo;
            for (const auto* d : {data.get(), ghostData.get()}) {
                if (d && p < d->span.size()) {
                    lo = std::min(lo, d->span[p].first);
                    hi = std::max(hi, d->span[p].second);
                }
            }
            for (QCPItemStraightLine* line : levelItems) {
                if (line->clipAxisRect() == rects[p]) {
                    lo = std::min(lo, line->point1->coords().y());
                    hi = std::max(hi, line->point1->coords().y());
                }
            }
            const double minHalf = panels[p].minHalfRange;
            if (lo > hi) {
                lo = -minHalf;
                hi = minHalf;
            }
            const double mid = 0.5 * (lo + hi);
            const double half = std::max(0.5 * (hi - lo) * 1.1, minHalf);
            const QCPRange now = rects[p]->axis(QCPAxis::atLeft)->range();
            if (keepIfFits && lo >= now.lower && hi <= now.upper && 2.0 * half >= 0.5 * now.size())
                continue;
            rects[p]->axis(QCPAxis::atLeft)->setRange(mid - half, mid + half);
        }
    }
};

SimPlotWidget::SimPlotWidget(SimPlotKind kind, QWidget* parent)
    : QWidget(parent)
    , kind_(kind)
    , d_(std::make_unique<Impl>())
{
    auto& d = *d_;
    d.kind = kind;
    Definitions defs = definitions(kind);
    d.title = std::move(defs.title);
    d.panels = std::move(defs.panels);
    d.series = std::move(defs.series);

    d.plot = new QCustomPlot(this);
    d.plot->setMinimumHeight(90);
    d.plot->setBackground(Qt::white);
    d.plot->setNoAntialiasingOnDrag(true);
    // Curves are drawn without antialiasing: a noisy run thinned to the pixels is a dense zigzag,
    // and antialiasing it cost three quarters of a redraw (tests/benchmarks/gui_bench).
    d.plot->setNotAntialiasedElements(QCP::aePlottables);
    d.plot->setPlottingHint(QCP::phFastPolylines, true);
    d.plot->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
    d.plot->addLayer(QStringLiteral("cursor"), d.plot->layer(QStringLiteral("main")), QCustomPlot::limAbove);
    d.plot->layer(QStringLiteral("cursor"))->setMode(QCPLayer::lmBuffered);
    // The curves have a buffer of their own: when a new run leaves the axes as they were, only
    // they are drawn again (setRuns).
    d.plot->layer(QStringLiteral("main"))->setMode(QCPLayer::lmBuffered);
    QFont tickFont = font();
    tickFont.setPointSizeF(std::max(7.0, tickFont.pointSizeF() - 1.0));

    auto* margins = new QCPMarginGroup(d.plot);
    for (std::size_t p = 0; p < d.panels.size(); ++p) {
        QCPAxisRect* rect = p == 0 ? d.plot->axisRect() : new QCPAxisRect(d.plot);
        if (p > 0)
            d.plot->plotLayout()->addElement(static_cast<int>(p), 0, rect);
        rect->setMarginGroup(QCP::msLeft | QCP::msRight, margins);
        rect->setRangeDrag(Qt::Horizontal | Qt::Vertical);
        rect->setRangeZoom(Qt::Horizontal | Qt::Vertical);
        for (QCPAxis* axis : {rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft)}) {
            axis->setTickLabelFont(tickFont);
            axis->setLabelFont(tickFont);
            axis->grid()->setPen(makePen(QColor(0xD8, 0xD8, 0xD8), 1.0, Qt::DotLine));
        }
        rect->axis(QCPAxis::atLeft)->setLabel(d.panels[p].yLabel);
        rect->axis(QCPAxis::atLeft)->setPadding(2);
        rect->axis(QCPAxis::atBottom)->setPadding(0);
        // Panels of one plot share the time axis: only the lowest one numbers it.
        rect->axis(QCPAxis::atBottom)->setTickLabels(p + 1 == d.panels.size());
        // Room on the right for the last time label ("1000" centred on its tick) at every width.
        rect->setMinimumMargins(QMargins(0, 2, 18, 0));
        auto* cursor = new QCPItemStraightLine(d.plot);
        cursor->setLayer(QStringLiteral("cursor"));
        cursor->setClipAxisRect(rect);
        for (QCPItemPosition* pos : {cursor->point1, cursor->point2}) {
            pos->setAxisRect(rect);
            pos->setAxes(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
            pos->setTypeY(QCPItemPosition::ptAxisRectRatio);
        }
        cursor->point1->setCoords(0.0, 0.0);
        cursor->point2->setCoords(0.0, 1.0);
        cursor->setPen(makePen(QColor(0x20, 0x20, 0x20), 1.5));
        d.cursors.push_back(cursor);
        d.rects.push_back(rect);
        connect(rect->axis(QCPAxis::atBottom), qOverload<const QCPRange&>(&QCPAxis::rangeChanged), this,
                [this, p](const QCPRange& r) {
                    auto& dd = *d_;
                    if (dd.syncing)
                        return;
                    dd.syncing = true;
                    for (std::size_t q = 0; q < dd.rects.size(); ++q)
                        if (q != p)
                            dd.rects[q]->axis(QCPAxis::atBottom)->setRange(r);
                    dd.syncing = false;
                    dd.rethin();
                    emit timeRangeChanged(r.lower, r.upper);
                });
    }
    for (const SeriesDef& s : d.series) {
        QCPAxisRect* rect = d.rects[static_cast<std::size_t>(s.panel)];
        QCPGraph* ghost = d.plot->addGraph(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
        ghost->setPen(makePen(palette::ghost(s.colour), s.width + 0.6, s.style));
        ghost->setAdaptiveSampling(false);  // thinned already
        d.ghostGraphs.push_back(ghost);
    }
    for (const SeriesDef& s : d.series) {
        QCPAxisRect* rect = d.rects[static_cast<std::size_t>(s.panel)];
        QCPGraph* g = d.plot->addGraph(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
        g->setPen(makePen(s.colour, s.width, s.style));
        g->setAdaptiveSampling(false);
        d.graphs.push_back(g);
    }
    d.plot->legend->setVisible(false);  // the legend is the header line: it never covers data

    connect(d.plot, &QCustomPlot::mousePress, this, [this](QMouseEvent* e) { d_->pressPos = e->pos(); });
    connect(d.plot, &QCustomPlot::mouseRelease, this, [this](QMouseEvent* e) {
        auto& dd = *d_;
        if (e->button() != Qt::LeftButton || (e->pos() - dd.pressPos).manhattanLength() > 3)
            return;
        for (QCPAxisRect* rect : dd.rects)
            if (rect->rect().contains(e->pos())) {
                emit seekRequested(rect->axis(QCPAxis::atBottom)->pixelToCoord(e->pos().x()));
                return;
            }
    });
    connect(d.plot, &QCustomPlot::mouseWheel, this, [this] { d_->userZoomed = true; });
    connect(d.plot, &QCustomPlot::mouseMove, this, [this](QMouseEvent* e) {
        if (e->buttons() & Qt::LeftButton)
            d_->userZoomed = true;
    });
    connect(d.plot, &QCustomPlot::mouseDoubleClick, this, [this] { resetView(); });

    // Header: title, the legend as coloured text, and the export menu.
    auto* header = new QHBoxLayout;
    header->setContentsMargins(4, 0, 2, 0);
    header->setSpacing(8);
    d.titleLabel = new QLabel(QStringLiteral("<b>%1</b>").arg(d.title.toHtmlEscaped()));
    d.legendLabel = new QLabel;
    d.legendLabel->setTextFormat(Qt::RichText);
    header->addWidget(d.titleLabel);
    header->addWidget(d.legendLabel, 1);
    auto* menuButton = new QToolButton;
    menuButton->setText(tr("Export"));
    menuButton->setToolTip(tr("Save this plot as PNG or PDF, or its data as CSV (also on the right-click menu)"));
    menuButton->setPopupMode(QToolButton::InstantPopup);
    menuButton->setAutoRaise(true);
    auto* menu = new QMenu(menuButton);
    menu->addAction(tr("Save as PNG..."), this, [this] { exportWithDialog(0); });
    menu->addAction(tr("Save as PDF..."), this, [this] { exportWithDialog(1); });
    menu->addAction(tr("Save data as CSV..."), this, [this] { exportWithDialog(2); });
    menu->addSeparator();
    menu->addAction(tr("Reset zoom"), this, &SimPlotWidget::resetView);
    menuButton->setMenu(menu);
    header->addWidget(menuButton);
    d.plot->setContextMenuPolicy(Qt::CustomContextMenu);
    connect(d.plot, &QWidget::customContextMenuRequested, this, [this, menu](const QPoint& pos) { menu->popup(d_->plot->mapToGlobal(pos)); });
    d.plot->setToolTip(tr("Time t in s. Wheel: zoom; drag: pan; click: go to that time; double-click: whole run"));

    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(0);
    layout->addLayout(header);
    layout->addWidget(d.plot, 1);
    setRuns(nullptr, nullptr);
}

SimPlotWidget::~SimPlotWidget() = default;

QString SimPlotWidget::title() const
{
    return d_->title;
}

void SimPlotWidget::setTimeAxisLabelVisible(bool visible)
{
    d_->rects.back()->axis(QCPAxis::atBottom)->setLabel(visible ? tr("t (s)") : QString());
    d_->plot->replot(QCustomPlot::rpQueuedReplot);
}

void SimPlotWidget::setRuns(std::shared_ptr<const SimRun> current, std::shared_ptr<const SimRun> ghost)
{
    auto& d = *d_;
    // After a change the ghost is the run shown until now: its columns are kept, not made again.
    auto data = d.dataFor(current);
    auto ghostData = d.dataFor(ghost);
    d.current = std::move(current);
    d.ghost = std::move(ghost);
    d.data = std::move(data);
    d.ghostData = std::move(ghostData);

    // Reference levels from the current run (below); the headland shading only when the path
    // changed (a gain change keeps the plan).
    QList<QCPRange> rangesBefore;
    for (QCPAxisRect* rect : d.rects)
        rangesBefore << rect->axis(QCPAxis::atBottom)->range() << rect->axis(QCPAxis::atLeft)->range();
    const std::shared_ptr<const Mission> mission = d.current && d.current->result ? d.current->mission : nullptr;
    if (mission != d.shadedMission) {
        for (QCPAbstractItem* item : d.shadeItems)
            d.plot->removeItem(item);
        d.shadeItems.clear();
        d.shadedMission = mission;
        // U-turns in the headland, shaded, so that the rows and the turns tell apart at a glance.
        if (mission) {
            const auto& knots = mission->path.spline.knotTimes();
            for (std::size_t i = 0; i < mission->path.roles.size() && i + 1 < knots.size(); ++i) {
                if (mission->path.roles[i] != SegmentRole::Turn)
                    continue;
                for (QCPAxisRect* rect : d.rects) {
                    auto* shade = new QCPItemRect(d.plot);
                    shade->setLayer(QStringLiteral("background"));
                    shade->setClipAxisRect(rect);
                    for (QCPItemPosition* corner : {shade->topLeft, shade->bottomRight}) {
                        corner->setAxisRect(rect);
                        corner->setAxes(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
                        corner->setTypeY(QCPItemPosition::ptAxisRectRatio);
                    }
                    shade->topLeft->setCoords(knots[i], 0.0);
                    shade->bottomRight->setCoords(knots[i + 1], 1.0);
                    shade->setPen(Qt::NoPen);
                    shade->setBrush(palette::headlandShade());
                    d.shadeItems.push_back(shade);
                }
            }
        }
    }
    std::vector<LevelDef> levels;
    QStringList legendExtra;
    if (d.current && d.current->result) {
        const SimResult& r = *d.current->result;
        const Mission& m = *d.current->mission;
        switch (kind_) {
        case SimPlotKind::LaneMargins: {
            const double edge = 0.5 * m.field.params().wf + 0.5 * m.settings.vehicle.tyreWidth;  // READING-NOTES §3
            const double nominal = 0.5 * m.settings.vehicle.track;
            levels = {{0, edge, palette::limit()}, {1, -edge, palette::limit()},
                      {0, nominal, QColor(0x80, 0x80, 0x80), Qt::DotLine}, {1, -nominal, QColor(0x80, 0x80, 0x80), Qt::DotLine}};
            legendExtra << tr("<span style='color:%1'>- -</span> bed edge ±%2").arg(hex(palette::limit())).arg(edge, 0, 'f', 3)
                        << tr("<span style='color:#808080'>···</span> ±w/2 = %1").arg(nominal, 0, 'f', 3);
            break;
        }
        case SimPlotKind::CrossTrack:
            levels = {{0, 0.0, QColor(0x80, 0x80, 0x80), Qt::DotLine}};
            break;
        case SimPlotKind::Steering: {
            const double lim = r.config.limits.steerMaxRad * kDeg;
            levels = {{0, lim, palette::limit()}, {0, -lim, palette::limit()}};
            legendExtra << tr("<span style='color:%1'>- -</span> limit ±%2°").arg(hex(palette::limit())).arg(lim, 0, 'f', 1);
            break;
        }
        case SimPlotKind::SlidingSurface:
            if (r.controller == ControllerKind::Bsmc) {
                const double phi = r.controllerParams.phi;
                levels = {{0, phi, palette::limit()}, {0, -phi, palette::limit()}};
                legendExtra << tr("<span style='color:%1'>- -</span> ±Φ = %2").arg(hex(palette::limit())).arg(phi, 0, 'g', 3);
            } else {
                legendExtra << tr("(S is 0: not a sliding-mode controller)");
            }
            break;
        case SimPlotKind::Heading: break;
        }
        d.endT = d.data ? d.data->endT : 1.0;
    }
    // The same levels as before are moved, not made again: a new item would make the plot
    // redraw every layer.
    if (levels.size() != d.levelItems.size()) {
        for (QCPItemStraightLine* item : d.levelItems)
            d.plot->removeItem(item);
        d.levelItems.clear();
        for (std::size_t i = 0; i < levels.size(); ++i)
            d.levelItems.push_back(new QCPItemStraightLine(d.plot));
    }
    for (std::size_t i = 0; i < levels.size(); ++i) {
        const LevelDef& l = levels[i];
        QCPAxisRect* rect = d.rects[static_cast<std::size_t>(l.panel)];
        QCPItemStraightLine* line = d.levelItems[i];
        line->setClipAxisRect(rect);
        for (QCPItemPosition* pos : {line->point1, line->point2})
            pos->setAxes(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
        line->point1->setCoords(0.0, l.value);
        line->point2->setCoords(1.0, l.value);
        line->setPen(makePen(l.colour, 1.2, l.style));
    }

    QStringList legend;
    for (const SeriesDef& s : d.series)
        legend << QStringLiteral("<span style='color:%1'>%2</span>&nbsp;%3")
                      .arg(hex(s.colour), s.style == Qt::SolidLine ? QStringLiteral("━━") : QStringLiteral("- -"), s.label.toHtmlEscaped());
    legend << legendExtra;
    if (d.ghost)
        legend << tr("<span style='color:#a8c8e0'>━━</span> faded: previous run");
    // The shading means the same in every plot; the top one (heading) names it.
    if (kind_ == SimPlotKind::Heading && d.current && d.current->mission && !d.current->mission->path.roles.empty())
        legend << tr("<span style='background:#e4e4e4'>&nbsp;&nbsp;&nbsp;</span> U-turn (headland)");
    d.legendLabel->setText(QStringLiteral("<small>%1</small>").arg(legend.join(QStringLiteral(" &nbsp; "))));

    if (!d.userZoomed) {
        d.syncing = true;
        for (QCPAxisRect* rect : d.rects)
            rect->axis(QCPAxis::atBottom)->setRange(0.0, d.endT);
        d.syncing = false;
        d.fitValues(true);
    }
    d.rethin();
    setCursorTime(d.cursorT);
    QList<QCPRange> rangesAfter;
    for (QCPAxisRect* rect : d.rects)
        rangesAfter << rect->axis(QCPAxis::atBottom)->range() << rect->axis(QCPAxis::atLeft)->range();
    // Same axes: only the curves' layer (QCPLayer::replot falls back to the whole plot when an
    // item was added or removed since the last full replot).
    if (rangesAfter == rangesBefore)
        d.plot->layer(QStringLiteral("main"))->replot();
    else
        d.plot->replot();
}

int SimPlotWidget::thinningColumns() const
{
    return d_->columns();
}

void SimPlotWidget::setCursorTime(double tS)
{
    auto& d = *d_;
    d.cursorT = tS;
    for (QCPItemStraightLine* c : d.cursors) {
        c->point1->setCoords(tS, 0.0);
        c->point2->setCoords(tS, 1.0);
        c->setVisible(d.current != nullptr);
    }
    // Only the cursor's layer is redrawn: the curves' buffers stay as they are.
    d.plot->layer(QStringLiteral("cursor"))->replot();
}

double SimPlotWidget::cursorTime() const
{
    return d_->cursors.empty() ? 0.0 : d_->cursors.front()->point1->coords().x();
}

void SimPlotWidget::setTimeRange(double t0S, double t1S)
{
    auto& d = *d_;
    if (d.rects.empty() || !(t1S > t0S))
        return;
    const QCPRange now = d.rects[0]->axis(QCPAxis::atBottom)->range();
    if (std::abs(now.lower - t0S) < 1e-9 && std::abs(now.upper - t1S) < 1e-9)
        return;
    d.syncing = true;
    for (QCPAxisRect* rect : d.rects)
        rect->axis(QCPAxis::atBottom)->setRange(t0S, t1S);
    d.syncing = false;
    d.userZoomed = std::abs(t0S) > 1e-9 || std::abs(t1S - d.endT) > 1e-9;
    d.rethin();
    d.plot->replot(QCustomPlot::rpQueuedReplot);
}

void SimPlotWidget::resetView()
{
    auto& d = *d_;
    d.userZoomed = false;
    d.syncing = true;
    for (QCPAxisRect* rect : d.rects)
        rect->axis(QCPAxis::atBottom)->setRange(0.0, d.endT);
    d.syncing = false;
    d.fitValues();
    d.rethin();
    emit timeRangeChanged(0.0, d.endT);
    d.plot->replot();
}

QStringList SimPlotWidget::csvColumns() const
{
    QStringList c{QStringLiteral("t_s")};
    for (const SeriesDef& s : d_->series)
        c << s.column;
    return c;
}

QVector<QPointF> SimPlotWidget::plottedSeries(const QString& column, bool ghost) const
{
    QVector<QPointF> out;
    for (std::size_t i = 0; i < d_->series.size(); ++i) {
        if (d_->series[i].column != column)
            continue;
        const QCPGraph* g = ghost ? d_->ghostGraphs[i] : d_->graphs[i];
        for (auto it = g->data()->constBegin(); it != g->data()->constEnd(); ++it)
            out.append(QPointF(it->key, it->value));
    }
    return out;
}

namespace {

Expected<void> commitFile(QSaveFile& file, const QString& path)
{
    if (!file.commit())
        return fail(Error::Kind::Io, QCoreApplication::translate("sp::SimPlotWidget", "Cannot write %1: %2.").arg(path, file.errorString()), path);
    return {};
}

}  // namespace

Expected<void> SimPlotWidget::exportPng(const QString& path, QSize size) const
{
    if (!size.isValid() || size.isEmpty())
        size = QSize(std::max(1200, d_->plot->width()), std::max(400, d_->plot->height()));
    const QPixmap image = d_->plot->toPixmap(size.width(), size.height(), 1.0);
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly))
        return fail(Error::Kind::Io, tr("Cannot write %1: %2.").arg(path, file.errorString()), path);
    if (image.isNull() || !image.save(&file, "PNG")) {
        file.cancelWriting();
        return fail(Error::Kind::Io, tr("Cannot encode the plot as PNG (%1 x %2 pixels).").arg(size.width()).arg(size.height()), path);
    }
    return commitFile(file, path);
}

Expected<void> SimPlotWidget::exportPdf(const QString& path) const
{
    const int w = std::max(1200, d_->plot->width());
    const int h = std::max(400, d_->plot->height());
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly))
        return fail(Error::Kind::Io, tr("Cannot write %1: %2.").arg(path, file.errorString()), path);
    {
        QPdfWriter writer(&file);
        writer.setCreator(QStringLiteral("StripPilot"));
        writer.setTitle(d_->title);
        writer.setPageMargins(QMarginsF(0, 0, 0, 0));
        writer.setPageSize(QPageSize(QSizeF(w * 0.75, h * 0.75), QPageSize::Point));  // 96 px per inch
        QCPPainter painter;
        if (!painter.begin(&writer)) {
            file.cancelWriting();
            return fail(Error::Kind::Io, tr("Cannot start a PDF page for the plot."), path);
        }
        painter.setMode(QCPPainter::pmVectorized);
        painter.setMode(QCPPainter::pmNoCaching);
        painter.setWindow(0, 0, w, h);
        d_->plot->toPainter(&painter, w, h);
        painter.end();
    }
    return commitFile(file, path);
}

Expected<void> SimPlotWidget::exportCsv(const QString& path) const
{
    if (!d_->data || d_->data->t.isEmpty())
        return fail(Error::Kind::Invalid, tr("There is no simulated run to export yet."), path);
    QByteArray out = csvColumns().join(QLatin1Char(',')).toUtf8() + '\n';
    const SimPlotData& d = *d_->data;
    out.reserve(out.size() + d.t.size() * static_cast<qsizetype>(12 * (d.values.size() + 1)));
    for (qsizetype k = 0; k < d.t.size(); ++k) {
        out += QByteArray::number(d.t[k], 'g', 10);
        for (const QVector<double>& column : d.values) {
            out += ',';
            const double v = column[k];
            out += std::isfinite(v) ? QByteArray::number(v, 'g', 10) : QByteArray("NaN");
        }
        out += '\n';
    }
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly) || file.write(out) != out.size()) {
        file.cancelWriting();
        return fail(Error::Kind::Io, tr("Cannot write %1: %2.").arg(path, file.errorString()), path);
    }
    return commitFile(file, path);
}

void SimPlotWidget::exportWithDialog(int format)
{
    static const char* const kFilters[] = {QT_TR_NOOP("PNG images (*.png)"), QT_TR_NOOP("PDF documents (*.pdf)"),
                                           QT_TR_NOOP("CSV tables (*.csv)")};
    static const char* const kSuffixes[] = {".png", ".pdf", ".csv"};
    const QString base = csvColumns().size() > 1 ? csvColumns().at(1).section(QLatin1Char('_'), 0, 0) : QStringLiteral("plot");
    QString path = QFileDialog::getSaveFileName(this, tr("Export plot"), QStringLiteral("%1%2").arg(base, QLatin1String(kSuffixes[format])),
                                                tr(kFilters[format]));
    if (path.isEmpty())
        return;
    if (!path.endsWith(QLatin1String(kSuffixes[format]), Qt::CaseInsensitive))
        path += QLatin1String(kSuffixes[format]);
    const Expected<void> ok = format == 0 ? exportPng(path) : format == 1 ? exportPdf(path) : exportCsv(path);
    if (!ok) {
        QMessageBox::warning(this, tr("Export plot"), ok.error().toString());
        return;
    }
    emit message(tr("Saved %1.").arg(path));
}

}  // namespace sp
