#include "mission/demo.h"
#include "mission/mission_file.h"

#include <gtest/gtest.h>

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>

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

TEST(MissionFile, HoldsWhatTheRobotNeeds)
{
    const QJsonObject j = demoJson();
    EXPECT_EQ(j[QStringLiteral("format")].toString(), QStringLiteral("strippilot-mission"));
    EXPECT_EQ(j[QStringLiteral("version")].toInt(), kMissionFormatVersion);
    EXPECT_EQ(j[QStringLiteral("crs")].toObject()[QStringLiteral("epsg")].toInt(), 3826);
    const QJsonArray points = j[QStringLiteral("points")].toArray();
    ASSERT_EQ(points.size(), 9);
    EXPECT_EQ(points[1].toObject()[QStringLiteral("origin")].toString(), QStringLiteral("row-midpoint"));
    EXPECT_EQ(points[3].toObject()[QStringLiteral("origin")].toString(), QStringLiteral("uturn"));
    EXPECT_EQ(points[4].toObject()[QStringLiteral("label")].toString(), QStringLiteral("p5"));
    const QJsonArray segments = j[QStringLiteral("segments")].toArray();
    ASSERT_EQ(segments.size(), 8);
    EXPECT_EQ(segments[0].toObject()[QStringLiteral("role")].toString(), QStringLiteral("row"));
    EXPECT_EQ(segments[2].toObject()[QStringLiteral("role")].toString(), QStringLiteral("turn"));
    EXPECT_EQ(segments[0].toObject()[QStringLiteral("x")].toArray().size(), 4);
    EXPECT_TRUE(j[QStringLiteral("checks")].toObject().contains(QStringLiteral("min_radius_m")));
    EXPECT_DOUBLE_EQ(j[QStringLiteral("field")].toObject()[QStringLiteral("w_p_m")].toDouble(), 2.797);
}

TEST(MissionFile, EditedPathIsReportedAndReplanned)
{
    QJsonObject j = demoJson();
    QJsonArray segments = j[QStringLiteral("segments")].toArray();
    QJsonObject s0 = segments[0].toObject();
    s0[QStringLiteral("x")] = QJsonArray{4.2990, 0.0, 0.5, 0.0};
    segments[0] = s0;
    j[QStringLiteral("segments")] = segments;
    auto m = missionFromJson(bytes(j), QStringLiteral("edited.json"));
    ASSERT_TRUE(m);
    ASSERT_EQ(m->path.warnings.size(), 1);
    EXPECT_TRUE(m->path.warnings[0].contains(QStringLiteral("edited.json")));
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

    QJsonObject badLat = demoJson();
    QJsonArray anchors = badLat[QStringLiteral("anchors")].toArray();
    QJsonObject a1 = anchors[1].toObject();
    a1[QStringLiteral("lat")] = QStringLiteral("north");
    anchors[1] = a1;
    badLat[QStringLiteral("anchors")] = anchors;
    auto e = missionFromJson(bytes(badLat), QStringLiteral("m.json"));
    ASSERT_FALSE(e);
    EXPECT_EQ(e.error().field, QStringLiteral("anchors[1].lat"));
    EXPECT_TRUE(e.error().toString().startsWith(QStringLiteral("m.json: ")));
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

    // The same file without "path_style" is an old file: it loads as the paper's path.
    QJsonObject json = QJsonDocument::fromJson(missionToJson(*m)).object();
    json.remove(QStringLiteral("path_style"));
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

}  // namespace
}  // namespace sp
