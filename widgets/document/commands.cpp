#include "commands.h"

#include "geo/crs.h"
#include "mission_document.h"

#include <QCoreApplication>
#include <QUndoCommand>

#include <cmath>
#include <utility>

namespace sp::commands {

namespace {

QString tr(const char* text)
{
    return QCoreApplication::translate("sp::commands", text);
}

enum MergeId { kMoveAnchorId = 1, kTuningId = 2 };

// Every edit stores the whole state before and after: undo then restores exactly what was there,
// bit for bit, whatever the edit did. Cheap even for a farm of 600 anchors: their names and
// sources are implicitly shared QStrings, so a copy is a few hundred small structs.
class StateCommand : public QUndoCommand {
public:
    StateCommand(MissionDocument& doc, const QString& text, AnchorSet after, MissionSettings afterSettings,
                 int mergeId = -1, std::pair<int, int> mergeKey = {-1, -1})
        : QUndoCommand(text)
        , doc_(doc)
        , before_(doc.anchors())
        , beforeSettings_(doc.settings())
        , after_(std::move(after))
        , afterSettings_(std::move(afterSettings))
        , mergeId_(mergeId)
        , mergeKey_(mergeKey)
    {
    }

    void redo() override { doc_.applyState(after_, afterSettings_); }
    void undo() override { doc_.applyState(before_, beforeSettings_); }
    [[nodiscard]] int id() const override { return mergeId_; }
    bool mergeWith(const QUndoCommand* other) override
    {
        const auto* o = static_cast<const StateCommand*>(other);
        if (o->mergeKey_ != mergeKey_)
            return false;
        after_ = o->after_;
        afterSettings_ = o->afterSettings_;
        return true;
    }

private:
    MissionDocument& doc_;
    AnchorSet before_;
    MissionSettings beforeSettings_;
    AnchorSet after_;
    MissionSettings afterSettings_;
    int mergeId_;
    std::pair<int, int> mergeKey_;  // (anchor, gesture)
};

// A change of what the mission is simulated with: no re-plan, only the tuning before and after.
class TuningCommand : public QUndoCommand {
public:
    TuningCommand(MissionDocument& doc, const QString& text, Tuning after, QString mergeKey)
        : QUndoCommand(text), doc_(doc), before_(doc.tuning()), after_(std::move(after)), mergeKey_(std::move(mergeKey))
    {
    }

    void redo() override { doc_.applyTuning(after_); }
    void undo() override { doc_.applyTuning(before_); }
    [[nodiscard]] int id() const override { return mergeKey_.isEmpty() ? -1 : kTuningId; }
    bool mergeWith(const QUndoCommand* other) override
    {
        const auto* o = static_cast<const TuningCommand*>(other);
        if (o->mergeKey_ != mergeKey_)
            return false;
        after_ = o->after_;
        // A drag that ends where it began is no edit at all (QUndoStack drops an obsolete command).
        setObsolete(after_ == before_);
        return true;
    }

private:
    MissionDocument& doc_;
    Tuning before_;
    Tuning after_;
    QString mergeKey_;
};

Expected<void> checkIndex(const MissionDocument& doc, int index)
{
    const auto count = static_cast<int>(doc.anchors().anchors.size());
    if (index < 0 || index >= count)
        return fail(Error::Kind::Invalid,
                    tr("There is no anchor number %1; the mission has %2 anchors.").arg(index + 1).arg(count));
    return {};
}

Expected<void> checkPosition(const Geodetic& g)
{
    if (!std::isfinite(g.latDeg) || g.latDeg < -90.0 || g.latDeg > 90.0)
        return fail(Error::Kind::Invalid, tr("Latitude %1° is outside [-90°, 90°].").arg(g.latDeg));
    if (!std::isfinite(g.lonDeg) || g.lonDeg < -180.0 || g.lonDeg > 180.0)
        return fail(Error::Kind::Invalid, tr("Longitude %1° is outside [-180°, 180°].").arg(g.lonDeg));
    if (!std::isfinite(g.heightM))
        return fail(Error::Kind::Invalid, tr("The anchor height is not a number of metres."));
    return {};
}

void push(MissionDocument& doc, StateCommand* command)
{
    doc.undoStack()->push(command);
}

}  // namespace

QString freshAnchorName(const MissionDocument& doc)
{
    for (int n = static_cast<int>(doc.anchors().anchors.size()) + 1;; ++n) {
        const QString name = QStringLiteral("a%1").arg(n);
        bool used = false;
        for (const Anchor& a : doc.anchors().anchors)
            used = used || a.name == name;
        if (!used)
            return name;
    }
}

Expected<void> moveAnchor(MissionDocument& doc, int index, const Geodetic& position, int gesture)
{
    if (auto ok = checkIndex(doc, index); !ok)
        return ok;
    if (auto ok = checkPosition(position); !ok)
        return ok;
    AnchorSet after = doc.anchors();
    Anchor& a = after.anchors[static_cast<std::size_t>(index)];
    a.position = position;
    push(doc, new StateCommand(doc, tr("Move anchor %1").arg(a.name), std::move(after), doc.settings(),
                               kMoveAnchorId, std::pair{index, gesture}));
    return {};
}

Expected<void> addAnchor(MissionDocument& doc, int index, Anchor anchor)
{
    const auto count = static_cast<int>(doc.anchors().anchors.size());
    if (index < 0)
        index = count;
    if (index > count)
        return fail(Error::Kind::Invalid,
                    tr("An anchor cannot be inserted at position %1; the mission has %2 anchors.").arg(index + 1).arg(count));
    if (auto ok = checkPosition(anchor.position); !ok)
        return ok;
    if (anchor.name.isEmpty())
        anchor.name = freshAnchorName(doc);
    for (const Anchor& a : doc.anchors().anchors) {
        if (a.name == anchor.name)
            return fail(Error::Kind::Invalid, tr("An anchor named %1 already exists.").arg(anchor.name));
    }
    if (anchor.source.isEmpty())
        anchor.source = tr("added on the map");
    AnchorSet after = doc.anchors();
    const QString name = anchor.name;
    after.anchors.insert(after.anchors.begin() + index, std::move(anchor));
    push(doc, new StateCommand(doc, tr("Add anchor %1").arg(name), std::move(after), doc.settings()));
    return {};
}

Expected<void> deleteAnchor(MissionDocument& doc, int index)
{
    if (auto ok = checkIndex(doc, index); !ok)
        return ok;
    AnchorSet after = doc.anchors();
    const QString name = after.anchors[static_cast<std::size_t>(index)].name;
    after.anchors.erase(after.anchors.begin() + index);
    push(doc, new StateCommand(doc, tr("Delete anchor %1").arg(name), std::move(after), doc.settings()));
    return {};
}

Expected<void> renameAnchor(MissionDocument& doc, int index, const QString& name)
{
    if (auto ok = checkIndex(doc, index); !ok)
        return ok;
    const QString trimmed = name.trimmed();
    if (trimmed.isEmpty())
        return fail(Error::Kind::Invalid, tr("An anchor needs a name."));
    const auto& anchors = doc.anchors().anchors;
    for (std::size_t i = 0; i < anchors.size(); ++i) {
        if (static_cast<int>(i) != index && anchors[i].name == trimmed)
            return fail(Error::Kind::Invalid, tr("An anchor named %1 already exists.").arg(trimmed));
    }
    AnchorSet after = doc.anchors();
    Anchor& a = after.anchors[static_cast<std::size_t>(index)];
    const QString old = a.name;
    if (old == trimmed)
        return {};
    a.name = trimmed;
    push(doc, new StateCommand(doc, tr("Rename anchor %1 to %2").arg(old, trimmed), std::move(after), doc.settings()));
    return {};
}

Expected<void> setFieldParams(MissionDocument& doc, const FieldParams& params)
{
    if (auto ok = validate(params); !ok)
        return ok;
    if (params == doc.settings().field)
        return {};
    MissionSettings s = doc.settings();
    s.field = params;
    push(doc, new StateCommand(doc, tr("Change field parameters"), doc.anchors(), std::move(s)));
    return {};
}

Expected<void> setVehicleFootprint(MissionDocument& doc, const VehicleFootprint& vehicle)
{
    if (auto ok = validate(vehicle); !ok)
        return ok;
    if (vehicle == doc.settings().vehicle)
        return {};
    MissionSettings s = doc.settings();
    s.vehicle = vehicle;
    push(doc, new StateCommand(doc, tr("Change vehicle parameters"), doc.anchors(), std::move(s)));
    return {};
}

Expected<void> setTiming(MissionDocument& doc, const Timing& timing)
{
    if (timing.segmentTimeS && (!std::isfinite(*timing.segmentTimeS) || *timing.segmentTimeS <= 0.0))
        return fail(Error::Kind::Invalid,
                    tr("The segment time must be a positive number of seconds, not %1 s.").arg(*timing.segmentTimeS),
                    {}, -1, {}, QStringLiteral("segment_time_s"));
    if (!timing.segmentTimeS) {
        if (!std::isfinite(timing.rowSpeedMps) || timing.rowSpeedMps <= 0.0)
            return fail(Error::Kind::Invalid,
                        tr("The row speed must be a positive number of m/s, not %1 m/s.").arg(timing.rowSpeedMps),
                        {}, -1, {}, QStringLiteral("row_speed_mps"));
        if (!std::isfinite(timing.turnSpeedMps) || timing.turnSpeedMps <= 0.0)
            return fail(Error::Kind::Invalid,
                        tr("The turn speed must be a positive number of m/s, not %1 m/s.").arg(timing.turnSpeedMps),
                        {}, -1, {}, QStringLiteral("turn_speed_mps"));
    }
    if (timing == doc.settings().timing)
        return {};
    MissionSettings s = doc.settings();
    s.timing = timing;
    push(doc, new StateCommand(doc, tr("Change timing"), doc.anchors(), std::move(s)));
    return {};
}

Expected<void> setPathStyle(MissionDocument& doc, PathStyle style)
{
    if (style == doc.settings().pathStyle)
        return {};
    MissionSettings s = doc.settings();
    s.pathStyle = style;
    push(doc, new StateCommand(doc, tr("Change path style"), doc.anchors(), std::move(s)));
    return {};
}

Expected<void> setRowOrder(MissionDocument& doc, const RowOrder& order)
{
    if (order.kind == RowOrder::Kind::Skip && order.skip < 1)
        return fail(Error::Kind::Invalid, tr("A skip pattern skips at least one row, not %1.").arg(order.skip), {}, -1, {},
                    QStringLiteral("row_order"));
    if (order == doc.settings().rowOrder)
        return {};
    MissionSettings s = doc.settings();
    s.rowOrder = order;
    push(doc, new StateCommand(doc, tr("Change row order to %1").arg(toString(order)), doc.anchors(), std::move(s)));
    return {};
}

Expected<void> setAnchorOrder(MissionDocument& doc, AnchorOrder order)
{
    if (order == doc.settings().anchorOrder)
        return {};
    MissionSettings s = doc.settings();
    s.anchorOrder = order;
    push(doc, new StateCommand(doc, tr("Change anchor order to %1").arg(toString(order)), doc.anchors(), std::move(s)));
    return {};
}

Expected<void> setCrs(MissionDocument& doc, int epsg)
{
    auto crs = CrsTransformer::forEpsg(epsg);
    if (!crs)
        return std::unexpected(crs.error());
    if (doc.settings().epsg == epsg)
        return {};
    MissionSettings s = doc.settings();
    s.epsg = epsg;
    s.origin.reset();
    if (doc.settings().epsg && doc.settings().origin) {
        auto oldOrigin = doc.localToGeodetic(Eigen::Vector2d::Zero());
        if (!oldOrigin)
            return std::unexpected(oldOrigin.error());
        auto p = crs->forward(*oldOrigin);
        if (!p)
            return std::unexpected(p.error());
        s.origin = Projected{std::round(p->easting), std::round(p->northing)};
    } else {
        return fail(Error::Kind::Crs, tr("The mission has no map frame to change the CRS of."));
    }
    push(doc, new StateCommand(doc, tr("Change CRS to %1").arg(crs->authorityCode()), doc.anchors(), std::move(s)));
    return {};
}

Expected<void> setTuning(MissionDocument& doc, const Tuning& tuning, const QString& what)
{
    if (auto ok = validate(tuning); !ok)
        return ok;
    if (tuning == doc.tuning())
        return {};
    const QString text = what.isEmpty() ? tr("Change the simulation settings") : tr("Change %1").arg(what);
    doc.undoStack()->push(new TuningCommand(doc, text, tuning, what));
    return {};
}

}  // namespace sp::commands
