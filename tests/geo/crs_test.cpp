#include "geo/crs.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>
#include <thread>
#include <vector>

namespace sp {
namespace {

constexpr double kMm = 1e-3;
constexpr double kDegTol = 1e-9;

CrsTransformer transformer(int epsg)
{
    auto t = CrsTransformer::forEpsg(epsg);
    EXPECT_TRUE(t.has_value()) << (t ? "" : t.error().toString().toStdString());
    return *t;
}

/// Seeded points within `halfWidthDeg` of a central meridian, between two latitudes.
std::vector<Geodetic> randomPoints(unsigned seed, std::size_t n, double centralLon, double halfWidthDeg,
                                   double latMin, double latMax)
{
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> lat(latMin, latMax);
    std::uniform_real_distribution<double> lon(centralLon - halfWidthDeg, centralLon + halfWidthDeg);
    std::uniform_real_distribution<double> h(-50.0, 3000.0);
    std::vector<Geodetic> points(n);
    for (Geodetic& p : points)
        p = {lat(rng), lon(rng), h(rng)};
    return points;
}

// READING-NOTES §6: the experiment site in TWD97 / TM2 zone 121.
TEST(CrsTransformer, experimentSiteMatchesTm2GoldenValue)
{
    const CrsTransformer t = transformer(kEpsgTwd97Tm2);
    const auto p = t.forward(Geodetic{22.646490, 120.60611, 0.0});
    ASSERT_TRUE(p.has_value()) << p.error().toString().toStdString();
    EXPECT_NEAR(p->easting, 209516.828, kMm);
    EXPECT_NEAR(p->northing, 2505192.376, kMm);

    const auto g = t.inverse(Projected{209516.828014, 2505192.375927}, 12.5);
    ASSERT_TRUE(g.has_value());
    EXPECT_NEAR(g->latDeg, 22.646490, 1e-8);
    EXPECT_NEAR(g->lonDeg, 120.60611, 1e-8);
    EXPECT_EQ(g->heightM, 12.5);
}

TEST(CrsTransformer, describesItsCrs)
{
    const CrsTransformer t = transformer(3826);
    EXPECT_EQ(t.epsg(), 3826);
    EXPECT_EQ(t.authorityCode(), QStringLiteral("EPSG:3826"));
    EXPECT_EQ(t.name(), QStringLiteral("TWD97 / TM2 zone 121"));
    EXPECT_EQ(transformer(32651).name(), QStringLiteral("WGS 84 / UTM zone 51N"));
}

TEST(CrsTransformer, centralMeridianAndEquatorGiveFalseOrigin)
{
    // A UTM zone's central meridian has easting 500 000 m; the equator has northing 0 in the
    // north zones and 10 000 000 m in the south ones. Swapped axes or degrees would not.
    const auto north = transformer(32651).forward(Geodetic{0.0, 123.0, 0.0});
    ASSERT_TRUE(north.has_value());
    EXPECT_NEAR(north->easting, 500000.0, kMm);
    EXPECT_NEAR(north->northing, 0.0, kMm);
    const auto south = transformer(32756).forward(Geodetic{0.0, 153.0, 0.0});
    ASSERT_TRUE(south.has_value());
    EXPECT_NEAR(south->easting, 500000.0, kMm);
    EXPECT_NEAR(south->northing, 10000000.0, kMm);
    const auto taiwan = transformer(3826).forward(Geodetic{23.5, 121.0, 0.0});
    ASSERT_TRUE(taiwan.has_value());
    EXPECT_NEAR(taiwan->easting, 250000.0, kMm);  // TM2 zone 121: false easting 250 km on 121 E
}

TEST(CrsTransformer, northingFirstCrsStillGivesEastingFirst)
{
    // EPSG:2180 (Poland CS92) declares northing (x) before easting (y). On its central
    // meridian, 19 E, easting is its false easting 500 000 m.
    const CrsTransformer t = transformer(2180);
    const auto p = t.forward(Geodetic{52.0, 19.0, 0.0});
    ASSERT_TRUE(p.has_value()) << p.error().toString().toStdString();
    EXPECT_NEAR(p->easting, 500000.0, kMm);
    EXPECT_NEAR(p->northing, 459309.209, 2 * kMm);

    const auto east = t.forward(Geodetic{52.0, 20.0, 0.0});
    ASSERT_TRUE(east.has_value());
    EXPECT_GT(east->easting, 560000.0);  // 1 degree east at 52 N is about 68.7 km
    EXPECT_LT(east->easting, 570000.0);

    std::vector<Geodetic> in = randomPoints(7, 500, 19.0, 3.0, 49.0, 55.0);
    std::vector<Projected> out(in.size());
    ASSERT_TRUE(t.forward(in, out).has_value());
    std::vector<Geodetic> back(in.size());
    ASSERT_TRUE(t.inverse(out, back).has_value());
    for (std::size_t i = 0; i < in.size(); ++i) {
        const auto single = t.forward(in[i]);
        ASSERT_TRUE(single.has_value());
        EXPECT_EQ(out[i].easting, single->easting);
        EXPECT_EQ(out[i].northing, single->northing);
        EXPECT_NEAR(back[i].latDeg, in[i].latDeg, kDegTol);
        EXPECT_NEAR(back[i].lonDeg, in[i].lonDeg, kDegTol);
    }
}

struct ZoneCase {
    int epsg;
    double centralLon;
    double latMin;
    double latMax;
};

class UtmRoundTrip : public ::testing::TestWithParam<ZoneCase> {};

TEST_P(UtmRoundTrip, forwardThenInverseReturnsThePoint)
{
    const ZoneCase zc = GetParam();
    const CrsTransformer t = transformer(zc.epsg);
    const std::vector<Geodetic> points =
        randomPoints(static_cast<unsigned>(zc.epsg), 2000, zc.centralLon, 3.0, zc.latMin, zc.latMax);
    for (const Geodetic& g : points) {
        ASSERT_EQ(utmEpsgFor(g), zc.epsg) << g.latDeg << " " << g.lonDeg;
        const auto p = t.forward(g);
        ASSERT_TRUE(p.has_value());
        EXPECT_GT(p->easting, 150000.0);
        EXPECT_LT(p->easting, 850000.0);
        const auto back = t.inverse(*p, g.heightM);
        ASSERT_TRUE(back.has_value());
        EXPECT_NEAR(back->latDeg, g.latDeg, kDegTol);
        EXPECT_NEAR(back->lonDeg, g.lonDeg, kDegTol);
        EXPECT_EQ(back->heightM, g.heightM);
    }
}

INSTANTIATE_TEST_SUITE_P(Zones, UtmRoundTrip,
                         ::testing::Values(ZoneCase{32651, 123.0, 0.5, 60.0},    // Taiwan, Philippines
                                           ZoneCase{32633, 15.0, 0.5, 55.5},     // central Europe
                                           ZoneCase{32601, -177.0, 0.5, 70.0},   // next to the antimeridian
                                           ZoneCase{32718, -75.0, -60.0, -0.5},  // Peru, Chile
                                           ZoneCase{32756, 153.0, -45.0, -0.5},  // eastern Australia
                                           ZoneCase{32760, 177.0, -70.0, -0.5}));

TEST(CrsTransformer, norwayExceptionZoneRoundTrips)
{
    // Bergen, 5.3 E, would be zone 31 by longitude; the Norway exception puts it in 32.
    const Geodetic bergen{60.3913, 5.3221, 12.0};
    ASSERT_EQ(utmEpsgFor(bergen), 32632);
    const CrsTransformer t = transformer(32632);
    const auto p = t.forward(bergen);
    ASSERT_TRUE(p.has_value());
    EXPECT_LT(p->easting, 500000.0);  // west of zone 32's central meridian, 9 E
    EXPECT_GT(p->easting, 250000.0);
    const auto back = t.inverse(*p, bergen.heightM);
    ASSERT_TRUE(back.has_value());
    EXPECT_NEAR(back->latDeg, bergen.latDeg, kDegTol);
    EXPECT_NEAR(back->lonDeg, bergen.lonDeg, kDegTol);

    for (const Geodetic& g : randomPoints(32, 1000, 7.5, 4.49, 56.0, 63.99)) {
        ASSERT_EQ(utmEpsgFor(g), 32632);
        const auto q = t.forward(g);
        ASSERT_TRUE(q.has_value());
        const auto r = t.inverse(*q);
        ASSERT_TRUE(r.has_value());
        EXPECT_NEAR(r->latDeg, g.latDeg, kDegTol);
        EXPECT_NEAR(r->lonDeg, g.lonDeg, kDegTol);
    }
}

TEST(CrsTransformer, batchMatchesSinglePointTransforms)
{
    const CrsTransformer t = transformer(3826);
    // Large enough to be split over threads on a multi-core machine, small enough to be quick.
    const std::vector<Geodetic> in = randomPoints(3826, 150000, 121.0, 1.0, 21.9, 25.3);
    std::vector<Projected> out(in.size());
    ASSERT_TRUE(t.forward(in, out).has_value());
    std::vector<double> heights(in.size());
    for (std::size_t i = 0; i < in.size(); ++i)
        heights[i] = in[i].heightM;
    std::vector<Geodetic> back(in.size());
    ASSERT_TRUE(t.inverse(out, back, heights).has_value());
    for (std::size_t i = 0; i < in.size(); i += 7) {
        const auto single = t.forward(in[i]);
        ASSERT_TRUE(single.has_value());
        ASSERT_EQ(out[i].easting, single->easting) << "point " << i;
        ASSERT_EQ(out[i].northing, single->northing) << "point " << i;
        const auto singleBack = t.inverse(*single, in[i].heightM);
        ASSERT_TRUE(singleBack.has_value());
        ASSERT_NEAR(back[i].latDeg, singleBack->latDeg, 1e-12);
        ASSERT_NEAR(back[i].lonDeg, singleBack->lonDeg, 1e-12);
        ASSERT_NEAR(back[i].latDeg, in[i].latDeg, kDegTol);
        ASSERT_NEAR(back[i].lonDeg, in[i].lonDeg, kDegTol);
        ASSERT_EQ(back[i].heightM, in[i].heightM);
    }
    std::vector<Geodetic> flat(in.size());
    ASSERT_TRUE(t.inverse(std::span<const Projected>(out).first(10), std::span<Geodetic>(flat).first(10)));
    for (std::size_t i = 0; i < 10; ++i)
        EXPECT_EQ(flat[i].heightM, 0.0);
}

TEST(CrsTransformer, eachThreadGetsAWorkingTransformer)
{
    const std::vector<Geodetic> in = randomPoints(11, 5000, 121.0, 1.0, 22.0, 25.0);
    std::vector<Projected> expected(in.size());
    ASSERT_TRUE(transformer(3826).forward(in, expected).has_value());
    std::vector<std::vector<Projected>> results(2, std::vector<Projected>(in.size()));
    std::array<bool, 2> ok{};
    {
        std::vector<std::jthread> threads;
        for (std::size_t k = 0; k < 2; ++k)
            threads.emplace_back([&, k] {
                auto t = CrsTransformer::forEpsg(3826);
                ok[k] = t.has_value() && t->forward(in, results[k]).has_value();
            });
    }
    for (std::size_t k = 0; k < 2; ++k) {
        ASSERT_TRUE(ok[k]);
        for (std::size_t i = 0; i < in.size(); ++i) {
            ASSERT_EQ(results[k][i].easting, expected[i].easting);
            ASSERT_EQ(results[k][i].northing, expected[i].northing);
        }
    }
}

TEST(CrsTransformer, rejectsCodesThatAreNotProjectedCrs)
{
    const auto geographic = CrsTransformer::forEpsg(4326);
    ASSERT_FALSE(geographic.has_value());
    EXPECT_EQ(geographic.error().kind, Error::Kind::Crs);
    EXPECT_TRUE(geographic.error().message.contains(QStringLiteral("EPSG:4326")));
    EXPECT_TRUE(geographic.error().message.contains(QStringLiteral("not a projected CRS")));

    const auto unknown = CrsTransformer::forEpsg(999999);
    ASSERT_FALSE(unknown.has_value());
    EXPECT_EQ(unknown.error().kind, Error::Kind::Crs);
    EXPECT_TRUE(unknown.error().message.contains(QStringLiteral("EPSG:999999")));

    const auto negative = CrsTransformer::forEpsg(-3826);
    ASSERT_FALSE(negative.has_value());
    EXPECT_TRUE(negative.error().message.contains(QStringLiteral("EPSG:-3826")));

    const auto feet = CrsTransformer::forEpsg(2227);  // NAD83 / California zone 3 (ftUS)
    ASSERT_FALSE(feet.has_value());
    EXPECT_TRUE(feet.error().message.contains(QStringLiteral("metres")));
    EXPECT_TRUE(feet.error().message.contains(QStringLiteral("EPSG:2227")));

    const auto southOriented = CrsTransformer::forEpsg(2053);  // westing, southing
    ASSERT_FALSE(southOriented.has_value());
    EXPECT_TRUE(southOriented.error().message.contains(QStringLiteral("west")));
}

TEST(CrsTransformer, failsOnPointsThatDoNotTransform)
{
    const CrsTransformer t = transformer(3826);
    const auto beyondPole = t.forward(Geodetic{95.0, 121.0, 0.0});
    ASSERT_FALSE(beyondPole.has_value());
    EXPECT_EQ(beyondPole.error().kind, Error::Kind::Crs);
    EXPECT_TRUE(beyondPole.error().message.contains(QStringLiteral("95")));

    const auto nan = t.forward(Geodetic{std::nan(""), 121.0, 0.0});
    ASSERT_FALSE(nan.has_value());
    EXPECT_TRUE(nan.error().message.contains(QStringLiteral("not a finite number")));

    const auto inf = t.inverse(Projected{HUGE_VAL, 2500000.0});
    ASSERT_FALSE(inf.has_value());
    EXPECT_EQ(inf.error().kind, Error::Kind::Crs);

    std::vector<Geodetic> in = randomPoints(5, 10, 121.0, 1.0, 22.0, 25.0);
    in[3].latDeg = 95.0;
    std::vector<Projected> out(in.size());
    const auto batch = t.forward(in, out);
    ASSERT_FALSE(batch.has_value());
    EXPECT_TRUE(batch.error().message.startsWith(QStringLiteral("Point 3 of 10")))
        << batch.error().message.toStdString();
}

TEST(Utm, zoneFromLongitudeAndHemisphere)
{
    EXPECT_EQ(utmEpsgFor(Geodetic{22.6465, 120.6061, 0.0}), 32651);
    EXPECT_EQ(utmEpsgFor(Geodetic{-33.87, 151.21, 0.0}), 32756);
    EXPECT_EQ(utmEpsgFor(Geodetic{51.48, -0.01, 0.0}), 32630);
    EXPECT_EQ(utmEpsgFor(Geodetic{51.48, 0.0, 0.0}), 32631);
    EXPECT_EQ(utmEpsgFor(Geodetic{0.0, 0.0, 0.0}), 32631);  // the equator counts as north
    EXPECT_EQ(utmEpsgFor(Geodetic{-0.001, -180.0, 0.0}), 32701);
    EXPECT_EQ(utmEpsgFor(Geodetic{10.0, 180.0, 0.0}), 32660);
    EXPECT_EQ(utmEpsgFor(Geodetic{10.0, 179.999, 0.0}), 32660);
}

TEST(Utm, norwayAndSvalbardExceptions)
{
    EXPECT_EQ(utmEpsgFor(Geodetic{60.0, 3.0, 0.0}), 32632);
    EXPECT_EQ(utmEpsgFor(Geodetic{60.0, 2.99, 0.0}), 32631);
    EXPECT_EQ(utmEpsgFor(Geodetic{55.99, 5.0, 0.0}), 32631);  // south of the exception
    EXPECT_EQ(utmEpsgFor(Geodetic{64.0, 5.0, 0.0}), 32631);   // north of it
    EXPECT_EQ(utmEpsgFor(Geodetic{60.0, 11.99, 0.0}), 32632);
    EXPECT_EQ(utmEpsgFor(Geodetic{60.0, 12.0, 0.0}), 32633);

    EXPECT_EQ(utmEpsgFor(Geodetic{78.0, 8.0, 0.0}), 32631);    // by longitude zone 32
    EXPECT_EQ(utmEpsgFor(Geodetic{78.22, 15.65, 0.0}), 32633);  // Longyearbyen
    EXPECT_EQ(utmEpsgFor(Geodetic{78.0, 20.99, 0.0}), 32633);  // by longitude zone 34
    EXPECT_EQ(utmEpsgFor(Geodetic{80.0, 25.0, 0.0}), 32635);
    EXPECT_EQ(utmEpsgFor(Geodetic{80.0, 40.0, 0.0}), 32637);
    EXPECT_EQ(utmEpsgFor(Geodetic{80.0, 42.0, 0.0}), 32638);
    EXPECT_EQ(utmEpsgFor(Geodetic{71.99, 8.0, 0.0}), 32632);  // south of Svalbard's band
}

TEST(Taiwan, mainIslandAndItsIsletsAreZone121)
{
    EXPECT_TRUE(isInTaiwanZone121(Geodetic{22.646490, 120.60611, 0.0}));  // the experiment site
    EXPECT_TRUE(isInTaiwanZone121(Geodetic{25.0330, 121.5654, 0.0}));     // Taipei
    EXPECT_TRUE(isInTaiwanZone121(Geodetic{23.9911, 121.6111, 0.0}));     // Hualien
    EXPECT_TRUE(isInTaiwanZone121(Geodetic{21.9020, 120.8520, 0.0}));     // Eluanbi, the south cape
    EXPECT_TRUE(isInTaiwanZone121(Geodetic{25.2990, 121.5370, 0.0}));     // Fugui Cape, the north cape
    EXPECT_TRUE(isInTaiwanZone121(Geodetic{23.0350, 120.0800, 0.0}));     // Tainan's west coast
    EXPECT_TRUE(isInTaiwanZone121(Geodetic{22.6600, 121.4900, 0.0}));     // Green Island
    EXPECT_TRUE(isInTaiwanZone121(Geodetic{22.0500, 121.5500, 0.0}));     // Orchid Island
    EXPECT_TRUE(isInTaiwanZone121(Geodetic{22.3400, 120.3700, 0.0}));     // Xiaoliuqiu
}

TEST(Taiwan, outlyingIslandsAndNeighboursAreNot)
{
    EXPECT_FALSE(isInTaiwanZone121(Geodetic{23.5650, 119.5790, 0.0}));  // Magong, Penghu
    EXPECT_FALSE(isInTaiwanZone121(Geodetic{23.2070, 119.4300, 0.0}));  // Qimei, Penghu's south
    EXPECT_FALSE(isInTaiwanZone121(Geodetic{23.7600, 119.7200, 0.0}));  // Penghu's easternmost islets
    EXPECT_FALSE(isInTaiwanZone121(Geodetic{24.4360, 118.3180, 0.0}));  // Kinmen
    EXPECT_FALSE(isInTaiwanZone121(Geodetic{26.1600, 119.9500, 0.0}));  // Nangan, Matsu
    EXPECT_FALSE(isInTaiwanZone121(Geodetic{26.3700, 120.4900, 0.0}));  // Dongyin, Matsu
    EXPECT_FALSE(isInTaiwanZone121(Geodetic{24.4700, 123.0000, 0.0}));  // Yonaguni, Japan
    EXPECT_FALSE(isInTaiwanZone121(Geodetic{24.4800, 118.0900, 0.0}));  // Xiamen
    EXPECT_FALSE(isInTaiwanZone121(Geodetic{21.5000, 120.8000, 0.0}));  // sea south of the cape
}

TEST(DefaultEpsg, taiwanGetsTm2AndElsewhereUtm)
{
    const std::vector<Geodetic> demo = {{22.646492796, 120.606151819, 0.0}, {22.646532795, 120.606151705, 0.0},
                                        {22.646532795, 120.606186706, 0.0}, {22.646492796, 120.606186820, 0.0}};
    EXPECT_EQ(defaultEpsgFor(demo), kEpsgTwd97Tm2);
    const std::vector<Geodetic> penghu = {{23.56, 119.57, 0.0}, {23.57, 119.58, 0.0}};
    EXPECT_EQ(defaultEpsgFor(penghu), 32650);
    const std::vector<Geodetic> bergen = {{60.39, 5.32, 0.0}};
    EXPECT_EQ(defaultEpsgFor(bergen), 32632);
    const std::vector<Geodetic> fiji = {{-17.0, 179.9, 0.0}, {-17.0, -179.9, 0.0}};  // straddles 180
    EXPECT_EQ(defaultEpsgFor(fiji), 32760);
    // The centroid decides, not the first point.
    const std::vector<Geodetic> mixed = {{22.0, 119.0, 0.0}, {24.0, 123.0, 0.0}};  // centroid 23 N 121 E
    EXPECT_EQ(defaultEpsgFor(mixed), kEpsgTwd97Tm2);
}

TEST(ParseEpsg, acceptsCodesWithOrWithoutPrefix)
{
    EXPECT_EQ(parseEpsg(QStringLiteral("EPSG:3826")).value_or(-1), 3826);
    EXPECT_EQ(parseEpsg(QStringLiteral("epsg:3826")).value_or(-1), 3826);
    EXPECT_EQ(parseEpsg(QStringLiteral("3826")).value_or(-1), 3826);
    EXPECT_EQ(parseEpsg(QStringLiteral(" EPSG:32651 ")).value_or(-1), 32651);
}

TEST(ParseEpsg, rejectsOtherText)
{
    for (const char* text : {"", "EPSG:", "abc", "EPSG:38x6", "-5", "0", "3826.0", "ESRI:102100", "EPSG:+3826"}) {
        const auto r = parseEpsg(QString::fromLatin1(text));
        ASSERT_FALSE(r.has_value()) << text;
        EXPECT_EQ(r.error().kind, Error::Kind::Parse);
        EXPECT_TRUE(r.error().message.contains(QStringLiteral("\"%1\"").arg(QString::fromLatin1(text)))) << text;
    }
}

}  // namespace
}  // namespace sp
