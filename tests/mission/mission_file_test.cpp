#include "geo/anchor_import.h"
#include "mission/demo.h"
#include "mission/mission_file.h"

#include <gtest/gtest.h>

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>

#include <cmath>

namespace sp {
namespace {

QJsonObject demoJson()
{
    auto m = demoMission();
    EXPECT_TRUE(m);
    return QJsonDocument::fromJson(missionToJson(*m)).object();
}

QByteArray bytes(const QJsonObject& o) { return QJsonDocument(o).toJson(); }

TEST(MissionFile, RoundTripsThroughAFile)
{
    auto m = demoMission();
    ASSERT_TRUE(m);
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("demo.json"));
    ASSERT_TRUE(saveMission(*m, path));

    auto back = loadMission(path);
    ASSERT_TRUE(back) << back.error().toString().toStdString();
    EXPECT_EQ(back->settings, m->settings);
    ASSERT_EQ(back->anchors.anchors.size(), m->anchors.anchors.size());
    for (std::size_t i = 0; i < m->anchors.anchors.size(); ++i) {
        EXPECT_EQ(back->anchors.anchors[i].name, m->anchors.anchors[i].name);
        EXPECT_EQ(back->anchors.anchors[i].position, m->anchors.anchors[i].position);
        EXPECT_EQ(back->anchors.anchors[i].fix, m->anchors.anchors[i].fix);
    }
    const auto& a = m->path.spline.segments();
    const auto& b = back->path.spline.segments();
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        EXPECT_EQ(a[i].x, b[i].x);
        EXPECT_EQ(a[i].y, b[i].y);
    }
    EXPECT_TRUE(back->path.warnings.isEmpty()) << back->path.warnings.join(u'\n').toStdString();
}

TEST(MissionFile, HoldsWhatTheRobotNeedsInColumns)
{
    const QJsonObject j = demoJson();
    EXPECT_EQ(j[QStringLiteral("format")].toString(), QStringLiteral("strippilot-mission"));
    EXPECT_EQ(j[QStringLiteral("version")].toInt(), 2);
    EXPECT_EQ(j[QStringLiteral("crs")].toObject()[QStringLiteral("epsg")].toInt(), 3826);
    const QJsonObject knots = j[QStringLiteral("knots")].toObject();
    ASSERT_EQ(knots[QStringLiteral("x_m")].toArray().size(), 9);
    EXPECT_EQ(knots[QStringLiteral("vy_mps")].toArray().size(), 9);
    // p1 anchor, p2 mid-point, p3 anchor, p4-p6 U-turn points, p7 anchor, p8 mid-point, p9 anchor.
    EXPECT_EQ(knots[QStringLiteral("origin")].toString(), QStringLiteral("amauuuama"));
    EXPECT_EQ(knots[QStringLiteral("name")].toArray(), (QJsonArray{QStringLiteral("p1"), QStringLiteral("p3"),
                                                                   QStringLiteral("p7"), QStringLiteral("p9")}));
    EXPECT_EQ(knots[QStringLiteral("named")].toArray(), (QJsonArray{0, 2, 6, 8}));
    const QJsonObject segments = j[QStringLiteral("segments")].toObject();
    EXPECT_EQ(segments[QStringLiteral("role")].toString(), QStringLiteral("rrttttrr"));
    ASSERT_EQ(segments[QStringLiteral("T_s")].toArray().size(), 8);
    EXPECT_EQ(segments[QStringLiteral("T_s")].toArray()[3].toDouble(), 40.0);
    EXPECT_FALSE(segments.contains(QStringLiteral("reverse")));  // only when a segment is reversed
    // Derived values are left out: labels, the knots' easting/northing, the coefficients.
    EXPECT_FALSE(j.contains(QStringLiteral("points")));
    EXPECT_FALSE(knots.contains(QStringLiteral("label")));
    EXPECT_FALSE(knots.contains(QStringLiteral("easting")));
    const QJsonObject rows = j[QStringLiteral("rows")].toObject();
    EXPECT_EQ(rows[QStringLiteral("start")].toArray(), (QJsonArray{0, 2}));
    EXPECT_EQ(rows[QStringLiteral("end")].toArray(), (QJsonArray{1, 3}));
    const QJsonObject route = j[QStringLiteral("route")].toObject();
    EXPECT_EQ(route[QStringLiteral("order")].toString(), QStringLiteral("survey"));
    EXPECT_EQ(route[QStringLiteral("row")].toArray(), (QJsonArray{1, 2}));
    EXPECT_TRUE(j[QStringLiteral("checks")].toObject().contains(QStringLiteral("min_radius_m")));
    EXPECT_DOUBLE_EQ(j[QStringLiteral("field")].toObject()[QStringLiteral("w_p_m")].toDouble(), 2.797);
    EXPECT_EQ(j[QStringLiteral("anchor_order")].toString(), QStringLiteral("driving"));
    EXPECT_EQ(j[QStringLiteral("anchors")].toObject()[QStringLiteral("lat")].toArray().size(), 4);
}

/// Segment i from the file's columns alone, as docs/mission-format.md tells a reader to: a and b
/// knot i's position and velocity, c and d by eqs. (7)-(8) from knots i and i+1, over T_s[i].
SplineSegment segmentFromColumns(const QJsonObject& j, qsizetype i)
{
    const QJsonObject knots = j[QStringLiteral("knots")].toObject();
    const auto at = [&](const char* key, qsizetype k) { return knots[QLatin1String(key)].toArray()[k].toDouble(); };
    const double T = j[QStringLiteral("segments")].toObject()[QStringLiteral("T_s")].toArray()[i].toDouble();
    SplineSegment g;
    g.T = T;
    for (int axis = 0; axis < 2; ++axis) {
        const double p0 = at(axis == 0 ? "x_m" : "y_m", i), p1 = at(axis == 0 ? "x_m" : "y_m", i + 1);
        const double v0 = at(axis == 0 ? "vx_mps" : "vy_mps", i), v1 = at(axis == 0 ? "vx_mps" : "vy_mps", i + 1);
        const Eigen::Vector4d c(p0, v0, (3.0 * (p1 - p0) / T - 2.0 * v0 - v1) / T,  // eq. (7)
                                (2.0 * (p0 - p1) / T + v0 + v1) / (T * T));       // eq. (8)
        (axis == 0 ? g.x : g.y) = c;
    }
    return g;
}

TEST(MissionFile, theColumnsGiveBackTheSpline)
{
    auto anchors = demoAnchors();
    auto settings = demoSettings();
    ASSERT_TRUE(anchors && settings);
    for (const PathStyle style : {PathStyle::PaperSpline, PathStyle::StraightRows}) {
        settings->pathStyle = style;
        auto m = buildMission(*anchors, *settings);
        ASSERT_TRUE(m) << m.error().toString().toStdString();
        const QJsonObject j = QJsonDocument::fromJson(missionToJson(*m)).object();
        const auto& segs = m->path.spline.segments();
        // Positions along every segment agree to 10 nm (the file rounds to 1 nm).
        double worst = 0.0;
        for (std::size_t i = 0; i < segs.size(); ++i) {
            const SplineSegment g = segmentFromColumns(j, static_cast<qsizetype>(i));
            EXPECT_NEAR(g.T, segs[i].T, 1e-9);
            for (double s : {0.0, 0.25, 0.5, 0.75, 1.0}) {
                const double tau = s * segs[i].T;
                const Eigen::Vector4d powers(1.0, tau, tau * tau, tau * tau * tau);
                worst = std::max({worst, std::abs(powers.dot(g.x) - powers.dot(segs[i].x)),
                                  std::abs(powers.dot(g.y) - powers.dot(segs[i].y))});
            }
        }
        EXPECT_LT(worst, 1e-8) << toString(style).toStdString();
    }
}

TEST(MissionFile, StraightRowsFileHoldsTheTurnsAndTheRoute)
{
    auto anchors = demoAnchors();
    auto settings = demoSettings();
    ASSERT_TRUE(anchors && settings);
    settings->pathStyle = PathStyle::StraightRows;
    auto m = buildMission(*anchors, *settings);
    ASSERT_TRUE(m) << m.error().toString().toStdString();
    const QJsonObject j = QJsonDocument::fromJson(missionToJson(*m)).object();
    const QJsonObject turns = j[QStringLiteral("turns")].toObject();
    ASSERT_EQ(turns[QStringLiteral("type")].toArray().size(), 1);
    EXPECT_EQ(turns[QStringLiteral("type")].toArray()[0].toString(), toString(m->path.turns[0].type));
    EXPECT_EQ(turns[QStringLiteral("from_row")].toArray()[0].toInt(), 1);
    EXPECT_EQ(turns[QStringLiteral("to_row")].toArray()[0].toInt(), 2);
    EXPECT_DOUBLE_EQ(turns[QStringLiteral("radius_m")].toArray()[0].toDouble(), m->path.turns[0].radiusM);
    EXPECT_DOUBLE_EQ(turns[QStringLiteral("duration_s")].toArray()[0].toDouble(), m->path.turns[0].durationS);
    EXPECT_DOUBLE_EQ(turns[QStringLiteral("length_m")].toArray()[0].toDouble(), m->path.turns[0].lengthM);
    EXPECT_EQ(j[QStringLiteral("route")].toObject()[QStringLiteral("forward")].toArray(), (QJsonArray{true, true}));
}

TEST(MissionFile, ReversedSegmentsAreListedOnlyWhenThereAreAny)
{
    auto m = demoMission();
    ASSERT_TRUE(m);
    m->path.reverse.assign(m->path.spline.segmentCount(), false);
    EXPECT_FALSE(QJsonDocument::fromJson(missionToJson(*m)).object()[QStringLiteral("segments")].toObject().contains(
        QStringLiteral("reverse")));
    m->path.reverse[3] = m->path.reverse[4] = true;
    const QJsonObject segments =
        QJsonDocument::fromJson(missionToJson(*m)).object()[QStringLiteral("segments")].toObject();
    EXPECT_EQ(segments[QStringLiteral("reverse")].toArray(), (QJsonArray{3, 4}));
}

TEST(MissionFile, EditedPathIsReportedAndReplanned)
{
    QJsonObject j = demoJson();
    QJsonObject knots = j[QStringLiteral("knots")].toObject();
    QJsonArray x = knots[QStringLiteral("x_m")].toArray();
    x[0] = x[0].toDouble() + 1e-5;  // 10 um
    knots[QStringLiteral("x_m")] = x;
    j[QStringLiteral("knots")] = knots;
    auto m = missionFromJson(bytes(j), QStringLiteral("edited.json"));
    ASSERT_TRUE(m);
    ASSERT_EQ(m->path.warnings.size(), 1);
    EXPECT_TRUE(m->path.warnings[0].contains(QStringLiteral("edited.json")));
    EXPECT_TRUE(m->path.warnings[0].contains(QStringLiteral("stored path differs")));

    // A broken path column is a difference too, not an error: the path is planned again anyway.
    QJsonObject broken = demoJson();
    broken.remove(QStringLiteral("segments"));
    auto b = missionFromJson(bytes(broken), QStringLiteral("broken.json"));
    ASSERT_TRUE(b) << b.error().toString().toStdString();
    EXPECT_EQ(b->path.warnings.size(), 1);

    // Other stored rows than the anchors pair into now are reported.
    QJsonObject swapped = demoJson();
    swapped[QStringLiteral("rows")] = QJsonObject{{QStringLiteral("start"), QJsonArray{2, 0}},
                                                  {QStringLiteral("end"), QJsonArray{3, 1}}};
    auto s = missionFromJson(bytes(swapped), QStringLiteral("swapped.json"));
    ASSERT_TRUE(s);
    ASSERT_EQ(s->path.warnings.size(), 1);
    EXPECT_TRUE(s->path.warnings[0].contains(QStringLiteral("stored rows"))) << s->path.warnings[0].toStdString();
}

TEST(MissionFile, ErrorsNameTheFileAndKey)
{
    auto notJson = missionFromJson("{ not json", QStringLiteral("broken.json"));
    ASSERT_FALSE(notJson);
    EXPECT_EQ(notJson.error().file, QStringLiteral("broken.json"));
    EXPECT_EQ(notJson.error().kind, Error::Kind::Parse);

    auto wrongFormat = missionFromJson(R"({"format": "something-else", "version": 1})", QStringLiteral("x.json"));
    ASSERT_FALSE(wrongFormat);
    EXPECT_EQ(wrongFormat.error().kind, Error::Kind::Format);

    QJsonObject future = demoJson();
    future[QStringLiteral("version")] = kMissionFormatVersion + 1;
    auto tooNew = missionFromJson(bytes(future), QStringLiteral("future.json"));
    ASSERT_FALSE(tooNew);
    EXPECT_TRUE(tooNew.error().message.contains(QStringLiteral("version %1").arg(kMissionFormatVersion + 1)));
    EXPECT_TRUE(tooNew.error().message.contains(QStringLiteral("versions 1 to 2")));

    QJsonObject badLat = demoJson();
    QJsonObject anchors = badLat[QStringLiteral("anchors")].toObject();
    QJsonArray lat = anchors[QStringLiteral("lat")].toArray();
    lat[1] = QStringLiteral("north");
    anchors[QStringLiteral("lat")] = lat;
    badLat[QStringLiteral("anchors")] = anchors;
    auto e = missionFromJson(bytes(badLat), QStringLiteral("m.json"));
    ASSERT_FALSE(e);
    EXPECT_EQ(e.error().field, QStringLiteral("anchors.lat[1]"));
    EXPECT_TRUE(e.error().toString().startsWith(QStringLiteral("m.json: ")));

    QJsonObject shortColumn = demoJson();
    anchors = shortColumn[QStringLiteral("anchors")].toObject();
    QJsonArray fix = anchors[QStringLiteral("fix")].toArray();
    fix.removeLast();
    anchors[QStringLiteral("fix")] = fix;
    shortColumn[QStringLiteral("anchors")] = anchors;
    auto s = missionFromJson(bytes(shortColumn), QStringLiteral("m.json"));
    ASSERT_FALSE(s);
    EXPECT_EQ(s.error().field, QStringLiteral("anchors.fix"));
    EXPECT_TRUE(s.error().message.contains(QStringLiteral("expected 4 entries, found 3")));
}

TEST(MissionFile, RowsDrawnAsLinesKeepTheirFeature)
{
    auto set = importAnchors(QStringLiteral(STRIPPILOT_TEST_DATA_DIR "/anchors/demo-rows-as-lines.kml"));
    ASSERT_TRUE(set) << set.error().toString().toStdString();
    auto settings = demoSettings();
    ASSERT_TRUE(settings);
    settings->anchorOrder = AnchorOrder::Geometry;
    settings->pathStyle = PathStyle::StraightRows;
    settings->rowOrder = RowOrder{RowOrder::Kind::Survey, 1};
    // Row 2 is drawn from its north end: with Survey order the robot drives it that way.
    auto m = buildMission(*set, *settings);
    ASSERT_TRUE(m) << m.error().toString().toStdString();
    const QJsonObject j = QJsonDocument::fromJson(missionToJson(*m)).object();
    EXPECT_EQ(j[QStringLiteral("anchors")].toObject()[QStringLiteral("row_feature")].toArray(), (QJsonArray{0, 0, 1, 1}));
    auto back = missionFromJson(missionToJson(*m), QStringLiteral("lines.json"));
    ASSERT_TRUE(back) << back.error().toString().toStdString();
    EXPECT_EQ(back->anchors.anchors[2].rowFeature, 1);
    EXPECT_EQ(back->pairing.lines, m->pairing.lines);
    for (const QString& w : back->path.warnings)
        EXPECT_FALSE(w.contains(QStringLiteral("differ"))) << w.toStdString();

    QJsonObject bad = j;
    QJsonObject anchors = bad[QStringLiteral("anchors")].toObject();
    anchors[QStringLiteral("row_feature")] = QJsonArray{0, 0, 1.5, 1};
    bad[QStringLiteral("anchors")] = anchors;
    auto e = missionFromJson(bytes(bad), QStringLiteral("bad.json"));
    ASSERT_FALSE(e);
    EXPECT_EQ(e.error().field, QStringLiteral("anchors.row_feature[2]"));
}

// --- version 1 ----------------------------------------------------------------------------------

QByteArray readData(const char* name)
{
    QFile f(QStringLiteral(STRIPPILOT_TEST_DATA_DIR "/mission/") + QLatin1String(name));
    EXPECT_TRUE(f.open(QIODevice::ReadOnly)) << name;
    return f.readAll();
}

void expectSameSpline(const PlannedPath& a, const PlannedPath& b)
{
    ASSERT_EQ(a.spline.segmentCount(), b.spline.segmentCount());
    for (std::size_t i = 0; i < a.spline.segmentCount(); ++i) {
        EXPECT_EQ(a.spline.segments()[i].T, b.spline.segments()[i].T) << "segment " << i;
        EXPECT_EQ(a.spline.segments()[i].x, b.spline.segments()[i].x) << "segment " << i;
        EXPECT_EQ(a.spline.segments()[i].y, b.spline.segments()[i].y) << "segment " << i;
    }
}

TEST(MissionFile, VersionOneFilesLoadWithTheSamePlan)
{
    // Written by the build before format 2 (strippilot-cli plan --demo [--path-style straight-rows]).
    auto demo = demoMission();
    ASSERT_TRUE(demo);
    auto v1 = missionFromJson(readData("demo-v1.json"), QStringLiteral("demo-v1.json"));
    ASSERT_TRUE(v1) << v1.error().toString().toStdString();
    EXPECT_EQ(v1->settings, demo->settings);
    expectSameSpline(v1->path, demo->path);
    EXPECT_TRUE(v1->path.warnings.isEmpty()) << v1->path.warnings.join(u'\n').toStdString();
    EXPECT_EQ(v1->pairing.lines, (QStringList{QStringLiteral("row 1: p1 -> p3"), QStringLiteral("row 2: p7 -> p9")}));

    // The straight-rows file is re-planned by today's planner, which may lay the turn out
    // differently from the build that wrote it: then, and only then, the load says so.
    const QByteArray straightBytes = readData("demo-straight-rows-v1.json");
    auto straight = missionFromJson(straightBytes, QStringLiteral("s.json"));
    ASSERT_TRUE(straight) << straight.error().toString().toStdString();
    EXPECT_EQ(straight->settings.pathStyle, PathStyle::StraightRows);
    auto anchors = demoAnchors();
    auto settings = demoSettings();
    ASSERT_TRUE(anchors && settings);
    settings->pathStyle = PathStyle::StraightRows;
    auto planned = buildMission(*anchors, *settings);
    ASSERT_TRUE(planned);
    expectSameSpline(straight->path, planned->path);
    const QJsonArray stored = QJsonDocument::fromJson(straightBytes).object()[QStringLiteral("segments")].toArray();
    bool same = stored.size() == static_cast<qsizetype>(planned->path.spline.segmentCount());
    for (qsizetype i = 0; same && i < stored.size(); ++i) {
        const auto& g = planned->path.spline.segments()[static_cast<std::size_t>(i)];
        const QJsonObject s = stored[i].toObject();
        same = std::abs(s[QStringLiteral("T")].toDouble() - g.T) <= 1e-6;
        for (int k = 0; k < 4 && same; ++k)
            same = std::abs(s[QStringLiteral("x")].toArray()[k].toDouble() - g.x[k]) <= 1e-6 &&
                   std::abs(s[QStringLiteral("y")].toArray()[k].toDouble() - g.y[k]) <= 1e-6;
    }
    QStringList expected = planned->path.warnings;
    if (!same)
        expected << QStringLiteral("s.json: the stored path differs from the one planned from its anchors and "
                                   "settings; the re-planned path is used.");
    EXPECT_EQ(straight->path.warnings, expected);
}

TEST(MissionFile, VersionOneFilesWithoutTheNewKeysMeanDrivingOrderAsSurveyed)
{
    // Files written before this session's keys: no anchor_order, row_order or can_reverse.
    QJsonObject old = QJsonDocument::fromJson(readData("demo-v1.json")).object();
    old.remove(QStringLiteral("anchor_order"));
    old.remove(QStringLiteral("row_order"));
    QJsonObject vehicle = old[QStringLiteral("vehicle")].toObject();
    vehicle.remove(QStringLiteral("can_reverse"));
    old[QStringLiteral("vehicle")] = vehicle;
    auto m = missionFromJson(bytes(old), QStringLiteral("old.json"));
    ASSERT_TRUE(m) << m.error().toString().toStdString();
    EXPECT_EQ(m->settings.anchorOrder, AnchorOrder::Driving);
    EXPECT_EQ(m->settings.rowOrder.kind, RowOrder::Kind::Survey);
    EXPECT_TRUE(m->path.warnings.isEmpty()) << m->path.warnings.join(u'\n').toStdString();

    // An edited version-1 segment still says so.
    QJsonArray segments = old[QStringLiteral("segments")].toArray();
    QJsonObject s0 = segments[0].toObject();
    s0[QStringLiteral("x")] = QJsonArray{4.2990, 0.0, 0.5, 0.0};
    segments[0] = s0;
    old[QStringLiteral("segments")] = segments;
    auto edited = missionFromJson(bytes(old), QStringLiteral("edited-v1.json"));
    ASSERT_TRUE(edited);
    ASSERT_EQ(edited->path.warnings.size(), 1);
    EXPECT_TRUE(edited->path.warnings[0].contains(QStringLiteral("edited-v1.json")));
}

TEST(MissionFile, ReadingAndReplanningAreSeparate)
{
    auto contents = readMissionFile(missionToJson(*demoMission()), QStringLiteral("m.json"));
    ASSERT_TRUE(contents) << contents.error().toString().toStdString();
    EXPECT_EQ(contents->version, 2);
    EXPECT_EQ(contents->anchors.anchors.size(), 4u);
    EXPECT_EQ(contents->path.knots.size(), 9u);
    EXPECT_EQ(contents->path.times.size(), 8u);
    EXPECT_EQ(contents->path.rows.size(), 2u);
    auto m = replanMission(std::move(*contents), QStringLiteral("m.json"));
    ASSERT_TRUE(m);
    EXPECT_TRUE(m->path.warnings.isEmpty()) << m->path.warnings.join(u'\n').toStdString();
}

TEST(Settings, MergeOverBaseAndRejectTypos)
{
    MissionSettings base;
    auto s = settingsFromJson(QJsonDocument::fromJson(R"({"field": {"w_p_m": 3.0}, "timing": {"segment_time_s": 12}})").object(),
                              base, QStringLiteral("f.json"));
    ASSERT_TRUE(s) << s.error().toString().toStdString();
    EXPECT_DOUBLE_EQ(s->field.wp, 3.0);
    EXPECT_DOUBLE_EQ(s->field.wf, base.field.wf);
    EXPECT_EQ(s->timing.segmentTimeS, 12.0);

    auto typo = settingsFromJson(QJsonDocument::fromJson(R"({"field": {"wp": 3.0}})").object(), base, QStringLiteral("f.json"));
    ASSERT_FALSE(typo);
    EXPECT_EQ(typo.error().field, QStringLiteral("field.wp"));
    EXPECT_TRUE(typo.error().message.contains(QStringLiteral("w_p_m")));

    auto both = settingsFromJson(
        QJsonDocument::fromJson(R"({"timing": {"segment_time_s": 12, "row_speed_mps": 1}})").object(), base,
        QStringLiteral("f.json"));
    EXPECT_FALSE(both);

    auto notNumber = settingsFromJson(QJsonDocument::fromJson(R"({"vehicle": {"track_m": "wide"}})").object(), base,
                                      QStringLiteral("f.json"));
    ASSERT_FALSE(notNumber);
    EXPECT_TRUE(notNumber.error().message.contains(QStringLiteral("metres")));
}

TEST(Settings, RoundTrip)
{
    auto demo = demoSettings();
    ASSERT_TRUE(demo);
    auto back = settingsFromJson(settingsToJson(*demo), MissionSettings{}, QStringLiteral("x"));
    ASSERT_TRUE(back);
    EXPECT_EQ(*back, *demo);
}

TEST(Settings, PathStyleRoundTripsAndVersionOneMeansThePapers)
{
    auto demo = demoSettings();
    ASSERT_TRUE(demo);
    EXPECT_EQ(demo->pathStyle, PathStyle::PaperSpline);  // the embedded demo reproduces the paper
    EXPECT_EQ(settingsToJson(*demo).value(QStringLiteral("path_style")).toString(), QStringLiteral("paper-spline"));
    MissionSettings straight = *demo;
    straight.pathStyle = PathStyle::StraightRows;
    const QJsonObject json = settingsToJson(straight);
    EXPECT_EQ(json.value(QStringLiteral("path_style")).toString(), QStringLiteral("straight-rows"));
    auto back = settingsFromJson(json, MissionSettings{}, QStringLiteral("x"));
    ASSERT_TRUE(back);
    EXPECT_EQ(*back, straight);
    // A file without the key (written before it existed) keeps the base's style: a version 1
    // mission file is read over legacyMissionSettings(), the paper's; a new settings file over
    // the defaults, straight rows.
    QJsonObject old = json;
    old.remove(QStringLiteral("path_style"));
    auto oldBack = settingsFromJson(old, legacyMissionSettings(), QStringLiteral("x"));
    ASSERT_TRUE(oldBack);
    EXPECT_EQ(oldBack->pathStyle, PathStyle::PaperSpline);
    auto fresh = settingsFromJson(old, MissionSettings{}, QStringLiteral("x"));
    ASSERT_TRUE(fresh);
    EXPECT_EQ(fresh->pathStyle, PathStyle::StraightRows);
}

TEST(Settings, UnknownPathStyleNamesTheKeyAndTheChoices)
{
    for (const char* text : {R"({"path_style": "straight"})", R"({"path_style": 3})"}) {
        auto s = settingsFromJson(QJsonDocument::fromJson(text).object(), MissionSettings{}, QStringLiteral("f.json"));
        ASSERT_FALSE(s);
        EXPECT_EQ(s.error().kind, Error::Kind::Parse);
        EXPECT_EQ(s.error().file, QStringLiteral("f.json"));
        EXPECT_EQ(s.error().field, QStringLiteral("path_style"));
        EXPECT_TRUE(s.error().message.contains(QStringLiteral("paper-spline, straight-rows")))
            << s.error().message.toStdString();
    }
}

TEST(MissionFile, StraightRowsMissionRoundTripsAndOldFilesLoadAsThePapers)
{
    auto anchors = demoAnchors();
    auto settings = demoSettings();
    ASSERT_TRUE(anchors && settings);
    settings->pathStyle = PathStyle::StraightRows;
    auto m = buildMission(*anchors, *settings);
    ASSERT_TRUE(m) << m.error().toString().toStdString();
    EXPECT_FALSE(m->report.hasErrors());
    EXPECT_EQ(m->path.turns.size(), 1u);
    auto back = missionFromJson(missionToJson(*m), QStringLiteral("m.json"));
    ASSERT_TRUE(back) << back.error().toString().toStdString();
    EXPECT_EQ(back->settings.pathStyle, PathStyle::StraightRows);
    EXPECT_EQ(back->path.spline.segmentCount(), m->path.spline.segmentCount());
    for (const QString& w : back->allWarnings())
        EXPECT_FALSE(w.contains(QStringLiteral("differs"))) << w.toStdString();

    // The same file without "path_style" (nor the keys added with it) loads as the paper's path,
    // as a version 1 file would.
    QJsonObject json = QJsonDocument::fromJson(missionToJson(*m)).object();
    json.remove(QStringLiteral("path_style"));
    json.remove(QStringLiteral("anchor_order"));
    json.remove(QStringLiteral("row_order"));
    auto old = missionFromJson(bytes(json), QStringLiteral("old.json"));
    ASSERT_TRUE(old) << old.error().toString().toStdString();
    EXPECT_EQ(old->settings.pathStyle, PathStyle::PaperSpline);
    EXPECT_EQ(old->path.spline.segmentCount(), 8u);
}

TEST(MissionFile, SaveIntoMissingDirectoryFails)
{
    auto m = demoMission();
    ASSERT_TRUE(m);
    auto r = saveMission(*m, QStringLiteral("/nonexistent-dir-strippilot/m.json"));
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().kind, Error::Kind::Io);
}

// Issue 11, item 2: what a mission is tuned and simulated with is part of its file.
Tuning tunedTuning()
{
    Tuning t;
    t.controller = ControllerKind::PurePursuit;
    t.gains.C1 = 3.456789;  // more digits than the app's spin box shows
    t.gains.h = 4.5;
    t.gains.phi = 0.07;
    t.gains.lookAheadMinM = 1.25;
    t.gains.stanleyGain = 2.75;
    t.simulation.ideal = false;
    t.simulation.gnssNoiseM = 0.02;
    t.simulation.latencyS = 0.1;
    t.simulation.mismatch = 0.3;
    t.simulation.slopeGrade = 0.04;
    t.simulation.offsetM = -0.25;
    t.simulation.seed = 4242;
    t.simulation.vehicle.massKg = 512.5;
    t.simulation.vehicle.izKgM2 = 140.0;
    t.simulation.vehicle.cAlphaF = 700.0;
    t.simulation.vehicle.cAlphaR = 710.0;
    t.simulation.vehicle.mu = 0.6;
    return t;
}

TEST(MissionFile, TheControllerAndTheSimulationRoundTrip)
{
    auto m = demoMission();
    ASSERT_TRUE(m);
    const Tuning tuning = tunedTuning();
    const QByteArray json = missionToJson(*m, tuning);
    const QJsonObject o = QJsonDocument::fromJson(json).object();
    const QJsonObject controller = o[QStringLiteral("controller")].toObject();
    EXPECT_EQ(controller[QStringLiteral("version")].toInt(), 1);
    EXPECT_EQ(controller[QStringLiteral("name")].toString(), QStringLiteral("pure-pursuit"));
    EXPECT_DOUBLE_EQ(controller[QStringLiteral("gains")].toObject()[QStringLiteral("C1")].toDouble(), 3.456789);
    const QJsonObject simulation = o[QStringLiteral("simulation")].toObject();
    EXPECT_EQ(simulation[QStringLiteral("version")].toInt(), 1);
    EXPECT_DOUBLE_EQ(simulation[QStringLiteral("model")].toObject()[QStringLiteral("mass_kg")].toDouble(), 512.5);
    EXPECT_DOUBLE_EQ(simulation[QStringLiteral("disturbances")].toObject()[QStringLiteral("latency_s")].toDouble(), 0.1);

    auto back = missionFromJson(json, QStringLiteral("tuned.json"));
    ASSERT_TRUE(back) << back.error().toString().toStdString();
    EXPECT_EQ(back->tuning, tuning);
    // Written from the mission's own tuning, and saved through a file alike.
    m->tuning = tuning;
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("tuned.json"));
    ASSERT_TRUE(saveMission(*m, path));
    auto loaded = loadMission(path);
    ASSERT_TRUE(loaded) << loaded.error().toString().toStdString();
    EXPECT_EQ(loaded->tuning, tuning);
}

TEST(MissionFile, AFileWithoutTheSectionsReadsWithTheDefaultTuning)
{
    QJsonObject j = demoJson();
    j.remove(QStringLiteral("controller"));
    j.remove(QStringLiteral("simulation"));
    auto m = missionFromJson(bytes(j), QStringLiteral("older.json"));
    ASSERT_TRUE(m) << m.error().toString().toStdString();
    EXPECT_EQ(m->tuning, Tuning{});
    // A section may give only some keys; the rest keep their defaults.
    j[QStringLiteral("controller")] =
        QJsonObject{{QStringLiteral("version"), 1}, {QStringLiteral("gains"), QJsonObject{{QStringLiteral("k"), 1.5}}}};
    auto partial = missionFromJson(bytes(j), QStringLiteral("partial.json"));
    ASSERT_TRUE(partial) << partial.error().toString().toStdString();
    Tuning expected;
    expected.gains.k = 1.5;
    EXPECT_EQ(partial->tuning, expected);
}

TEST(MissionFile, ABadControllerOrSimulationSectionIsNamedWithItsKey)
{
    const auto errorOf = [](const char* section, const QJsonObject& value) {
        QJsonObject j = demoJson();
        j[QLatin1String(section)] = value;
        auto m = missionFromJson(bytes(j), QStringLiteral("m.json"));
        EXPECT_FALSE(m.has_value()) << section;
        return m ? QString() : m.error().toString();
    };
    const QJsonValue v1 = 1;
    EXPECT_TRUE(errorOf("controller", {{QStringLiteral("version"), v1},
                                       {QStringLiteral("gains"), QJsonObject{{QStringLiteral("Cl"), 2.0}}}})
                    .contains(QStringLiteral("controller.gains.Cl: unknown key")));
    EXPECT_TRUE(errorOf("controller", {{QStringLiteral("version"), v1}, {QStringLiteral("name"), QStringLiteral("lqr")}})
                    .contains(QStringLiteral("controller.name")));
    EXPECT_TRUE(errorOf("controller", {{QStringLiteral("version"), v1},
                                       {QStringLiteral("gains"), QJsonObject{{QStringLiteral("phi"), -1.0}}}})
                    .contains(QStringLiteral("controller.gains")));
    EXPECT_TRUE(errorOf("controller", {{QStringLiteral("version"), 2}}).contains(QStringLiteral("version 2")));
    EXPECT_TRUE(errorOf("controller", {{QStringLiteral("name"), QStringLiteral("bsmc")}})
                    .contains(QStringLiteral("controller.version")));
    EXPECT_TRUE(errorOf("simulation", {{QStringLiteral("version"), v1},
                                       {QStringLiteral("disturbances"), QJsonObject{{QStringLiteral("latency_s"), 5.0}}}})
                    .contains(QStringLiteral("simulation")));
    EXPECT_TRUE(errorOf("simulation", {{QStringLiteral("version"), v1},
                                       {QStringLiteral("model"), QJsonObject{{QStringLiteral("mass_kg"), QStringLiteral("heavy")}}}})
                    .contains(QStringLiteral("simulation.model.mass_kg: expected a number of kg")));
    EXPECT_TRUE(errorOf("simulation", {{QStringLiteral("version"), v1},
                                       {QStringLiteral("disturbances"), QJsonObject{{QStringLiteral("seed"), 1.5}}}})
                    .contains(QStringLiteral("simulation.disturbances.seed")));
}

}  // namespace
}  // namespace sp
