#include "geo/anchor_import.h"

#include <cpl_string.h>
#include <cpl_vsi.h>
#include <gtest/gtest.h>

#include <QFile>

#include <array>
#include <cmath>
#include <numbers>
#include <optional>
#include <random>
#include <thread>

namespace sp {
namespace {

QString dataPath(const QString& name)
{
    return QStringLiteral(STRIPPILOT_TEST_DATA_DIR "/anchors/") + name;
}

QByteArray readBytes(const QString& name)
{
    QFile f(dataPath(name));
    EXPECT_TRUE(f.open(QIODevice::ReadOnly)) << name.toStdString();
    return f.readAll();
}

struct Expect {
    const char* name;
    double lat;
    double lon;
    double alt;
};

// /work/shared/data/pingtung-demo-anchors.csv
constexpr std::array<Expect, 4> kDemo = {{{"p1", 22.646492796, 120.606151819, 23.51},
                                          {"p3", 22.646532795, 120.606151705, 23.49},
                                          {"p7", 22.646532795, 120.606186706, 23.52},
                                          {"p9", 22.646492796, 120.606186820, 23.50}}};

void expectDemoAnchors(const AnchorSet& set)
{
    ASSERT_EQ(set.anchors.size(), kDemo.size());
    for (std::size_t i = 0; i < kDemo.size(); ++i) {
        const Anchor& a = set.anchors[i];
        EXPECT_EQ(a.name, QString::fromLatin1(kDemo[i].name));
        EXPECT_NEAR(a.position.latDeg, kDemo[i].lat, 1e-9) << kDemo[i].name;
        EXPECT_NEAR(a.position.lonDeg, kDemo[i].lon, 1e-9) << kDemo[i].name;
        EXPECT_NEAR(a.position.heightM, kDemo[i].alt, 1e-9) << kDemo[i].name;
    }
}

Expected<AnchorSet> import(const QString& name, AnchorImportOptions options = {})
{
    return importAnchors(dataPath(name), options);
}

struct FormatCase {
    const char* file;
    std::optional<int> epsg;
    FixQuality fix;
    const char* secondSource;
    int warnings;
};

class DemoFormats : public ::testing::TestWithParam<FormatCase> {};

TEST_P(DemoFormats, importTheSameFourAnchors)
{
    const FormatCase fc = GetParam();
    AnchorImportOptions options;
    options.csvEpsg = fc.epsg;
    const auto set = import(QString::fromLatin1(fc.file), options);
    ASSERT_TRUE(set.has_value()) << set.error().toString().toStdString();
    expectDemoAnchors(*set);
    EXPECT_EQ(set->sourceFile, dataPath(QString::fromLatin1(fc.file)));
    EXPECT_EQ(set->sourceEpsg, fc.epsg);
    EXPECT_EQ(set->anchors[1].source, QString::fromLatin1(fc.secondSource));
    for (const Anchor& a : set->anchors)
        EXPECT_EQ(a.fix, fc.fix) << a.name.toStdString();
    EXPECT_EQ(set->warnings.size(), fc.warnings) << set->warnings.join(QLatin1Char('\n')).toStdString();
}

INSTANTIATE_TEST_SUITE_P(
    Anchors, DemoFormats,
    ::testing::Values(FormatCase{"demo.csv", std::nullopt, FixQuality::RtkFixed, "demo.csv:3", 0},
                      FormatCase{"demo-tm2.csv", 3826, FixQuality::RtkFixed, "demo-tm2.csv:3", 0},
                      FormatCase{"demo.geojson", std::nullopt, FixQuality::RtkFixed, "demo.geojson: feature 2 (p3)", 0},
                      FormatCase{"demo.gpx", std::nullopt, FixQuality::Unknown, "demo.gpx: waypoint 2 (p3)", 1},
                      FormatCase{"demo.kml", std::nullopt, FixQuality::RtkFixed, "demo.kml: placemark 2 (p3)", 0}));

TEST(AnchorImport, fileWithoutFixInformationGetsOneWarning)
{
    const auto set = import(QStringLiteral("demo.gpx"));
    ASSERT_TRUE(set.has_value());
    ASSERT_EQ(set->warnings.size(), 1);
    EXPECT_TRUE(set->warnings[0].startsWith(QStringLiteral("demo.gpx: ")));
    EXPECT_TRUE(set->warnings[0].contains(QStringLiteral("could not be checked")));
}

TEST(AnchorImport, anchorsThatAreNotRtkFixedGetAWarningEach)
{
    const auto set = import(QStringLiteral("demo-float.csv"));
    ASSERT_TRUE(set.has_value()) << set.error().toString().toStdString();
    EXPECT_EQ(set->anchors[2].fix, FixQuality::RtkFloat);
    EXPECT_EQ(set->anchors[3].fix, FixQuality::Unknown);
    // The known fixes that are not RTK fixed are the import's fix notes (a planned mission makes
    // them warnings of its checks); an unknown one stays a warning of the import.
    ASSERT_EQ(set->fixNotes.size(), 1);
    EXPECT_EQ(set->fixNotes[0], QStringLiteral("demo-float.csv:4: p7 is rtk-float, not rtk-fixed"));
    ASSERT_EQ(set->warnings.size(), 1);
    EXPECT_EQ(set->warnings[0],
              QStringLiteral("demo-float.csv:5: p9 has no fix quality, so it could not be checked to be rtk-fixed"));
}

TEST(AnchorImport, gpxFixValuesMapToQualities)
{
    const auto set = import(QStringLiteral("demo-dgps.gpx"));
    ASSERT_TRUE(set.has_value()) << set.error().toString().toStdString();
    ASSERT_EQ(set->anchors.size(), 4U);
    EXPECT_EQ(set->anchors[0].fix, FixQuality::Dgps);    // dgps
    EXPECT_EQ(set->anchors[1].fix, FixQuality::Single);  // 3d
    EXPECT_EQ(set->anchors[2].fix, FixQuality::Dgps);    // pps
    EXPECT_EQ(set->anchors[3].fix, FixQuality::Unknown);  // none
    EXPECT_EQ(set->anchors[3].name, QStringLiteral("A4"));
    ASSERT_EQ(set->fixNotes.size(), 3);
    EXPECT_EQ(set->fixNotes[0], QStringLiteral("demo-dgps.gpx: waypoint 1 (p1) is dgps, not rtk-fixed"));
    EXPECT_EQ(set->fixNotes[1], QStringLiteral("demo-dgps.gpx: waypoint 2 (p3) is single, not rtk-fixed"));
    ASSERT_EQ(set->warnings.size(), 1);
    EXPECT_TRUE(set->warnings[0].startsWith(QStringLiteral("demo-dgps.gpx: waypoint 4: A4 has GPX fix \"none\"")))
        << set->warnings[0].toStdString();
}

TEST(AnchorImport, missingNamesAreGeneratedAndHeadersAreCaseInsensitive)
{
    const auto set = import(QStringLiteral("unnamed.csv"));
    ASSERT_TRUE(set.has_value()) << set.error().toString().toStdString();
    ASSERT_EQ(set->anchors.size(), 2U);
    EXPECT_EQ(set->anchors[0].name, QStringLiteral("A1"));
    EXPECT_EQ(set->anchors[1].name, QStringLiteral("A2"));
    EXPECT_NEAR(set->anchors[1].position.heightM, 23.49, 1e-12);  // column "Height"
    EXPECT_EQ(set->warnings.size(), 1);                            // no fix column at all
}

TEST(AnchorImport, bytesInMemoryImportLikeTheFile)
{
    const auto set = importAnchorsFromBytes(readBytes(QStringLiteral("demo.csv")), QStringLiteral(":/demo/anchors.csv"));
    ASSERT_TRUE(set.has_value()) << set.error().toString().toStdString();
    expectDemoAnchors(*set);
    EXPECT_EQ(set->anchors[0].source, QStringLiteral("anchors.csv:2"));
    EXPECT_EQ(set->sourceFile, QStringLiteral(":/demo/anchors.csv"));

    // Without an extension the content decides: GeoJSON starts with '{', KML and GPX are XML.
    for (const char* file : {"demo.geojson", "demo.kml", "demo.gpx"}) {
        const auto sniffed = importAnchorsFromBytes(readBytes(QString::fromLatin1(file)), QStringLiteral("resource"));
        ASSERT_TRUE(sniffed.has_value()) << file << ": " << sniffed.error().toString().toStdString();
        expectDemoAnchors(*sniffed);
    }
}

TEST(AnchorImport, memoryFilesAreAlwaysRemoved)
{
    for (const char* file : {"demo.csv", "demo.gpx", "demo.kml", "demo.geojson", "bad/truncated.geojson",
                             "bad/not-a-number.csv", "bad/closed-line.kml", "demo-rows-as-lines.kml"})
        (void)import(QString::fromLatin1(file));
    char** left = VSIReadDirRecursive("/vsimem/");
    const int count = CSLCount(left);
    CSLDestroy(left);
    EXPECT_EQ(count, 0);
}

TEST(AnchorImport, gdalStaysQuietOnStderr)
{
    testing::internal::CaptureStderr();
    const auto broken = import(QStringLiteral("bad/truncated.geojson"));
    const auto kml = import(QStringLiteral("bad/closed-line.kml"));
    const std::string printed = testing::internal::GetCapturedStderr();
    EXPECT_FALSE(broken.has_value());
    EXPECT_FALSE(kml.has_value());
    EXPECT_EQ(printed, "");
}

TEST(AnchorImport, importsFromSeveralThreadsAtOnce)
{
    std::array<bool, 4> ok{};
    {
        std::array<std::jthread, 4> threads;
        for (std::size_t k = 0; k < threads.size(); ++k)
            threads[k] = std::jthread([&ok, k] {
                const char* files[] = {"demo.csv", "demo.gpx", "demo.kml", "demo.geojson"};
                bool good = true;
                for (int round = 0; round < 10; ++round) {
                    const auto set = importAnchors(dataPath(QString::fromLatin1(files[k])));
                    good = good && set.has_value() && set->anchors.size() == 4;
                }
                ok[k] = good;
            });
    }
    for (bool b : ok)
        EXPECT_TRUE(b);
}

// --- errors: each names the file, the line or feature, the field and what was expected -------

struct ErrorCase {
    const char* file;
    Error::Kind kind;
    int line;
    const char* feature;
    const char* field;
    std::vector<const char*> phrases;
};

void PrintTo(const ErrorCase& c, std::ostream* os)
{
    *os << c.file;
}

class BadFiles : public ::testing::TestWithParam<ErrorCase> {};

TEST_P(BadFiles, giveAPreciseError)
{
    const ErrorCase ec = GetParam();
    const QString path = dataPath(QStringLiteral("bad/") + QString::fromLatin1(ec.file));
    const auto set = importAnchors(path);
    ASSERT_FALSE(set.has_value()) << ec.file << " imported " << set->anchors.size() << " anchors";
    const Error& e = set.error();
    const std::string text = e.toString().toStdString();
    EXPECT_EQ(e.kind, ec.kind) << text;
    EXPECT_EQ(e.file, path) << text;
    EXPECT_EQ(e.line, ec.line) << text;
    EXPECT_EQ(e.feature, QString::fromLatin1(ec.feature)) << text;
    EXPECT_EQ(e.field, QString::fromLatin1(ec.field)) << text;
    for (const char* phrase : ec.phrases)
        EXPECT_TRUE(e.message.contains(QString::fromUtf8(phrase))) << "missing \"" << phrase << "\" in: " << text;
    // GDAL reads a copy in its memory file system: its path is no concern of the user's.
    EXPECT_FALSE(e.toString().contains(QLatin1String("vsimem"))) << text;
}

INSTANTIATE_TEST_SUITE_P(
    Anchors, BadFiles,
    ::testing::Values(
        ErrorCase{"missing-lon.csv", Error::Kind::Format, 1, "", "longitude",
                  {"no longitude column", "lon, lng, long or longitude"}},
        ErrorCase{"missing-lat.csv", Error::Kind::Format, 1, "", "latitude", {"no latitude column", "lat or latitude"}},
        ErrorCase{"ambiguous-columns.csv", Error::Kind::Format, 1, "", "latitude",
                  {"\"lat\" and \"latitude\" both give the latitude"}},
        ErrorCase{"not-a-number.csv", Error::Kind::Parse, 4, "p7", "lat",
                  {"latitude \"22.64653279x\" in column \"lat\" is not a number", "decimal degrees"}},
        ErrorCase{"latitude-range.csv", Error::Kind::Parse, 3, "p3", "lat",
                  {"latitude 95 in column \"lat\" is outside [-90, 90] degrees"}},
        ErrorCase{"longitude-range.csv", Error::Kind::Parse, 4, "p7", "lon",
                  {"longitude 200.606186706 in column \"lon\" is outside [-180, 180] degrees"}},
        ErrorCase{"bad-fix.csv", Error::Kind::Parse, 3, "p3", "fix", {"fix quality \"bogus\" in column \"fix\" is not recognised", "rtk-fixed"}},
        ErrorCase{"blank-lines.csv", Error::Kind::Parse, 8, "p7", "alt_m",
                  {"altitude in column \"alt_m\" is empty", "metres"}},
        ErrorCase{"duplicate-name.csv", Error::Kind::Invalid, 4, "p3", "name",
                  {"\"p3\" is used twice", "duplicate-name.csv:3"}},
        ErrorCase{"duplicate-position.csv", Error::Kind::Invalid, 5, "p9", "position",
                  {"p9 lies 0.44 mm from p7 (duplicate-position.csv:4)"}},
        ErrorCase{"too-few.csv", Error::Kind::Invalid, -1, "", "", {"only 1 anchor", "at least 2"}},
        ErrorCase{"empty.csv", Error::Kind::Format, -1, "", "", {"is empty"}},
        ErrorCase{"unknown-format.txt", Error::Kind::Format, -1, "", "",
                  {"unknown format (extension \".txt\")", "GeoJSON (.geojson, .json)"}},
        ErrorCase{"multilinestring.geojson", Error::Kind::Invalid, -1, "feature 2 (rows 2 and 3)", "geometry",
                  {"is a MultiLineString", "one LineString"}},
        ErrorCase{"line-one-vertex.geojson", Error::Kind::Invalid, -1, "feature 2 (row 2)", "geometry",
                  {"fewer than two distinct vertices"}},
        ErrorCase{"polygon.geojson", Error::Kind::Invalid, -1, "feature 1 (field)", "geometry",
                  {"is a Polygon, not a Point or a LineString"}},
        ErrorCase{"no-geometry.geojson", Error::Kind::Invalid, -1, "feature 2 (p3)", "geometry",
                  {"has no geometry; expected a Point, or a LineString"}},
        ErrorCase{"truncated.geojson", Error::Kind::Format, 4, "", "", {"could not be read as GeoJSON", "Unterminated array"}},
        ErrorCase{"malformed.kml", Error::Kind::Format, 5, "", "", {"could not be read as KML", "line 5"}},
        ErrorCase{"latitude-range.gpx", Error::Kind::Parse, -1, "waypoint 2 (p3)", "latitude",
                  {"latitude -91.5 is outside [-90, 90] degrees"}},
        ErrorCase{"tracks-only.gpx", Error::Kind::Invalid, -1, "", "", {"no anchors", "waypoints"}},
        ErrorCase{"closed-line.kml", Error::Kind::Invalid, -1, "placemark 2 (bed 2)", "geometry",
                  {"is a closed LineString"}}));

// --- rows drawn as lines ----------------------------------------------------------------------

/// The demo's four anchors, with the names and sources of a file that drew some rows as lines.
struct LineExpect {
    const char* name;
    int rowFeature;
    const char* source;
};

void expectDemoWithLines(const AnchorSet& set, const std::array<LineExpect, 4>& expect)
{
    ASSERT_EQ(set.anchors.size(), 4U);
    for (std::size_t i = 0; i < 4; ++i) {
        const Anchor& a = set.anchors[i];
        EXPECT_EQ(a.name, QString::fromLatin1(expect[i].name));
        EXPECT_EQ(a.rowFeature, expect[i].rowFeature) << expect[i].name;
        EXPECT_EQ(a.source, QString::fromLatin1(expect[i].source));
        EXPECT_NEAR(a.position.latDeg, kDemo[i].lat, 1e-9) << expect[i].name;
        EXPECT_NEAR(a.position.lonDeg, kDemo[i].lon, 1e-9) << expect[i].name;
    }
}

TEST(AnchorImport, aGeoJsonLineStringIsARowFromItsFirstToItsLastVertex)
{
    const auto set = import(QStringLiteral("demo-row-as-line.geojson"));
    ASSERT_TRUE(set.has_value()) << set.error().toString().toStdString();
    expectDemoWithLines(*set, {{{"p1", -1, "demo-row-as-line.geojson: feature 1 (p1)"},
                                {"p3", -1, "demo-row-as-line.geojson: feature 2 (p3)"},
                                {"row 2 start", 0, "demo-row-as-line.geojson: feature 3 (row 2), first vertex"},
                                {"row 2 end", 0, "demo-row-as-line.geojson: feature 3 (row 2), last vertex"}}});
}

TEST(AnchorImport, kmlLineStringsAreRowsWithTheirVertexHeightsAndFix)
{
    const auto set = import(QStringLiteral("demo-rows-as-lines.kml"));
    ASSERT_TRUE(set.has_value()) << set.error().toString().toStdString();
    expectDemoWithLines(*set, {{{"row 1 start", 0, "demo-rows-as-lines.kml: placemark 1 (row 1), first vertex"},
                                {"row 1 end", 0, "demo-rows-as-lines.kml: placemark 1 (row 1), last vertex"},
                                {"row 2 start", 1, "demo-rows-as-lines.kml: placemark 2 (row 2), first vertex"},
                                {"row 2 end", 1, "demo-rows-as-lines.kml: placemark 2 (row 2), last vertex"}}});
    for (std::size_t i = 0; i < 4; ++i) {
        EXPECT_NEAR(set->anchors[i].position.heightM, kDemo[i].alt, 1e-9);
        EXPECT_EQ(set->anchors[i].fix, FixQuality::RtkFixed);
    }
    EXPECT_TRUE(set->warnings.isEmpty()) << set->warnings.join(u'\n').toStdString();
}

TEST(AnchorImport, gpxRoutesAreRowsAndTracksAreIgnored)
{
    const auto set = import(QStringLiteral("demo-rows-as-routes.gpx"));
    ASSERT_TRUE(set.has_value()) << set.error().toString().toStdString();
    // Waypoints first (p7, p9), then the route; GPX numbers waypoints and routes apart.
    ASSERT_EQ(set->anchors.size(), 4U);
    EXPECT_EQ(set->anchors[0].name, QStringLiteral("p7"));
    EXPECT_EQ(set->anchors[2].name, QStringLiteral("row 1 start"));
    EXPECT_EQ(set->anchors[3].name, QStringLiteral("row 1 end"));
    EXPECT_EQ(set->anchors[3].source, QStringLiteral("demo-rows-as-routes.gpx: route 1 (row 1), last vertex"));
    EXPECT_EQ(set->anchors[2].rowFeature, 0);
    EXPECT_EQ(set->anchors[0].rowFeature, -1);
    EXPECT_NEAR(set->anchors[2].position.latDeg, kDemo[0].lat, 1e-9);
    EXPECT_NEAR(set->anchors[3].position.lonDeg, kDemo[1].lon, 1e-9);
    EXPECT_NEAR(set->anchors[3].position.heightM, kDemo[1].alt, 1e-9);
}

TEST(AnchorImport, unnamedLinesAreNamedAfterTheirPlaceAmongTheLines)
{
    const QByteArray json = R"({"type": "FeatureCollection", "features": [
        {"type": "Feature", "properties": {}, "geometry": {"type": "Point", "coordinates": [120.6061, 22.6465]}},
        {"type": "Feature", "properties": {}, "geometry": {"type": "LineString",
            "coordinates": [[120.6062, 22.6465], [120.6062, 22.6470]]}}]})";
    const auto set = importAnchorsFromBytes(json, QStringLiteral("lines.geojson"));
    ASSERT_TRUE(set.has_value()) << set.error().toString().toStdString();
    ASSERT_EQ(set->anchors.size(), 3U);
    EXPECT_EQ(set->anchors[0].name, QStringLiteral("A1"));
    EXPECT_EQ(set->anchors[1].name, QStringLiteral("line1 start"));
    EXPECT_EQ(set->anchors[2].name, QStringLiteral("line1 end"));
}

TEST(AnchorImport, anOddNumberOfAnchorsIsLeftToThePairing)
{
    // The import cannot tell which anchor lacks its partner; the row pairing can.
    const auto set = import(QStringLiteral("odd-count.csv"));
    ASSERT_TRUE(set.has_value()) << set.error().toString().toStdString();
    EXPECT_EQ(set->anchors.size(), 3U);
}

// --- duplicates -----------------------------------------------------------------------------

/// A CSV of lat/lon points with nine decimals (0.1 mm).
QByteArray csvOf(const std::vector<Geodetic>& points)
{
    QByteArray csv = "lat,lon\n";
    for (const Geodetic& g : points)
        csv += QByteArray::number(g.latDeg, 'f', 10) + ',' + QByteArray::number(g.lonDeg, 'f', 10) + '\n';
    return csv;
}

/// The duplicate check's definition, pairwise: the first anchor (in file order) lying within
/// 1 mm of an earlier one, and the first such earlier one (local radii of curvature).
std::optional<std::pair<std::size_t, std::size_t>> firstDuplicate(const std::vector<Geodetic>& points)
{
    const auto distance = [](const Geodetic& a, const Geodetic& b) {
        constexpr double kA = 6378137.0, kE2 = 6.69437999014e-3;
        const double phi = 0.5 * (a.latDeg + b.latDeg) * std::numbers::pi / 180.0;
        const double w = std::sqrt(1.0 - kE2 * std::sin(phi) * std::sin(phi));
        double dLon = b.lonDeg - a.lonDeg;
        dLon += dLon > 180.0 ? -360.0 : dLon < -180.0 ? 360.0 : 0.0;
        const double dn = (b.latDeg - a.latDeg) * std::numbers::pi / 180.0 * kA * (1.0 - kE2) / (w * w * w);
        const double de = dLon * std::numbers::pi / 180.0 * kA / w * std::cos(phi);
        return std::hypot(dn, de);
    };
    for (std::size_t i = 0; i < points.size(); ++i)
        for (std::size_t j = 0; j < i; ++j)
            if (distance(points[j], points[i]) <= 1e-3)
                return std::pair{i, j};
    return std::nullopt;
}

TEST(AnchorImport, duplicatePositionsAreFoundExactlyAsByAPairwiseScan)
{
    // Seeded random clouds of points 0 to 3 mm apart, around grid-cell faces by chance, near
    // the paper's site and across the antimeridian: the hash grid must find exactly what the
    // pairwise definition finds, and name the same two anchors.
    for (unsigned seed = 1; seed <= 60; ++seed) {
        std::mt19937 rng(seed);
        const double lat0 = seed % 3 == 0 ? -45.123456 : 22.6465;
        const double lon0 = seed % 3 == 0 ? 179.9999999 : 120.6061;
        std::uniform_real_distribution<double> mm(-2.0, 2.0);
        std::vector<Geodetic> points;
        for (int k = 0; k < 12; ++k) {
            const double dn = mm(rng) * 1e-3, de = mm(rng) * 1e-3;
            double lon = lon0 + de / (111320.0 * std::cos(lat0 * std::numbers::pi / 180.0));
            if (lon > 180.0)
                lon -= 360.0;
            points.push_back({lat0 + dn / 110574.0, lon, 0.0});
        }
        // What the CSV's ten decimals hold.
        for (Geodetic& g : points) {
            g.latDeg = QByteArray::number(g.latDeg, 'f', 10).toDouble();
            g.lonDeg = QByteArray::number(g.lonDeg, 'f', 10).toDouble();
        }
        const auto expected = firstDuplicate(points);
        const auto set = importAnchorsFromBytes(csvOf(points), QStringLiteral("cloud.csv"));
        if (!expected) {
            EXPECT_TRUE(set.has_value()) << "seed " << seed << ": " << set.error().toString().toStdString();
            continue;
        }
        ASSERT_FALSE(set.has_value()) << "seed " << seed;
        EXPECT_EQ(set.error().line, static_cast<int>(expected->first) + 2) << "seed " << seed;
        EXPECT_TRUE(set.error().message.contains(QStringLiteral("(cloud.csv:%1)").arg(expected->second + 2)))
            << "seed " << seed << ": " << set.error().toString().toStdString();
    }
}

TEST(AnchorImport, aLargeFileWithOneDuplicateAtTheEndNamesIt)
{
    std::vector<Geodetic> points;
    for (int k = 0; k < 20000; ++k)
        points.push_back({22.6465 + (k / 200) * 1e-5, 120.6061 + (k % 200) * 1e-5, 0.0});
    points.push_back({points[12345].latDeg + 4e-9, points[12345].lonDeg, 0.0});  // 0.44 mm north
    const auto set = importAnchorsFromBytes(csvOf(points), QStringLiteral("big.csv"));
    ASSERT_FALSE(set.has_value());
    EXPECT_EQ(set.error().line, 20002);
    EXPECT_TRUE(set.error().message.contains(QStringLiteral("A20001 lies 0.44 mm from A12346 (big.csv:12347)")))
        << set.error().toString().toStdString();
}

TEST(AnchorImport, errorTextReadsFileLineFeatureMessage)
{
    const QString path = dataPath(QStringLiteral("bad/not-a-number.csv"));
    const auto set = importAnchors(path);
    ASSERT_FALSE(set.has_value());
    EXPECT_EQ(set.error().toString(),
              path + QStringLiteral(":4: p7: latitude \"22.64653279x\" in column \"lat\" is not a number; expected "
                                    "decimal degrees between -90 and 90"));
}

TEST(AnchorImport, missingFileIsAnIoError)
{
    const QString path = dataPath(QStringLiteral("no-such-file.csv"));
    const auto set = importAnchors(path);
    ASSERT_FALSE(set.has_value());
    EXPECT_EQ(set.error().kind, Error::Kind::Io);
    EXPECT_EQ(set.error().file, path);
    EXPECT_TRUE(set.error().message.contains(QStringLiteral("does not exist")));

    const auto dir = importAnchors(dataPath(QStringLiteral("bad")));
    ASSERT_FALSE(dir.has_value());
    EXPECT_EQ(dir.error().kind, Error::Kind::Io);
}

TEST(AnchorImport, eastingNorthingNeedsACrs)
{
    const auto noCrs = import(QStringLiteral("demo-tm2.csv"));
    ASSERT_FALSE(noCrs.has_value());
    EXPECT_EQ(noCrs.error().line, 1);
    EXPECT_TRUE(noCrs.error().message.contains(QStringLiteral("--crs EPSG:N"))) << noCrs.error().toString().toStdString();

    AnchorImportOptions geographic;
    geographic.csvEpsg = 4326;
    const auto wrongCrs = import(QStringLiteral("demo-tm2.csv"), geographic);
    ASSERT_FALSE(wrongCrs.has_value());
    EXPECT_EQ(wrongCrs.error().kind, Error::Kind::Crs);
    EXPECT_TRUE(wrongCrs.error().message.contains(QStringLiteral("EPSG:4326")));
    EXPECT_EQ(wrongCrs.error().file, dataPath(QStringLiteral("demo-tm2.csv")));

    // A CRS for a file that has lat/lon anyway is ignored.
    AnchorImportOptions tm2;
    tm2.csvEpsg = 3826;
    const auto ignored = import(QStringLiteral("demo.csv"), tm2);
    ASSERT_TRUE(ignored.has_value());
    EXPECT_FALSE(ignored->sourceEpsg.has_value());
    expectDemoAnchors(*ignored);
}

TEST(AnchorImport, eastingNorthingOutsideTheCrsIsReportedWithItsLine)
{
    QByteArray csv = "name,x,y\na,209521.1,2505192.6\nb,1e30,2505197.1\n";
    AnchorImportOptions tm2;
    tm2.csvEpsg = 3826;
    const auto set = importAnchorsFromBytes(csv, QStringLiteral("plane.csv"), tm2);
    ASSERT_FALSE(set.has_value());
    EXPECT_EQ(set.error().line, 3);
    EXPECT_EQ(set.error().feature, QStringLiteral("b"));
    EXPECT_TRUE(set.error().message.contains(QStringLiteral("EPSG:3826"))) << set.error().toString().toStdString();
}

TEST(FixQuality, namesAndAliasesParse)
{
    EXPECT_EQ(parseFixQuality(QStringLiteral("rtk-fixed")), FixQuality::RtkFixed);
    EXPECT_EQ(parseFixQuality(QStringLiteral("RTK Fixed")), FixQuality::RtkFixed);
    EXPECT_EQ(parseFixQuality(QStringLiteral("fixed")), FixQuality::RtkFixed);
    EXPECT_EQ(parseFixQuality(QStringLiteral("rtk")), FixQuality::RtkFixed);
    EXPECT_EQ(parseFixQuality(QStringLiteral("4")), FixQuality::RtkFixed);
    EXPECT_EQ(parseFixQuality(QStringLiteral("RTK_FLOAT")), FixQuality::RtkFloat);
    EXPECT_EQ(parseFixQuality(QStringLiteral("float")), FixQuality::RtkFloat);
    EXPECT_EQ(parseFixQuality(QStringLiteral(" 5 ")), FixQuality::RtkFloat);
    EXPECT_EQ(parseFixQuality(QStringLiteral("DGNSS")), FixQuality::Dgps);
    EXPECT_EQ(parseFixQuality(QStringLiteral("2")), FixQuality::Dgps);
    EXPECT_EQ(parseFixQuality(QStringLiteral("autonomous")), FixQuality::Single);
    EXPECT_EQ(parseFixQuality(QStringLiteral("GPS")), FixQuality::Single);
    EXPECT_EQ(parseFixQuality(QStringLiteral("1")), FixQuality::Single);
    EXPECT_FALSE(parseFixQuality(QStringLiteral("bogus")).has_value());
    EXPECT_FALSE(parseFixQuality(QStringLiteral("3")).has_value());
    EXPECT_FALSE(parseFixQuality(QString()).has_value());
}

TEST(FixQuality, toStringRoundTrips)
{
    for (FixQuality q : {FixQuality::Unknown, FixQuality::RtkFixed, FixQuality::RtkFloat, FixQuality::Dgps,
                         FixQuality::Single})
        EXPECT_EQ(parseFixQuality(toString(q)), q) << toString(q).toStdString();
    EXPECT_EQ(toString(FixQuality::RtkFloat), QStringLiteral("rtk-float"));
}

}  // namespace
}  // namespace sp
