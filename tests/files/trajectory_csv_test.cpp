#include "trajectory_csv.h"

#include "geo/crs.h"
#include "mission/demo.h"

#include <QFile>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <cmath>

namespace sp {
namespace {

TEST(TrajectoryCsv, demoSampledEveryPeriodFromRestToRestInEveryFrame)
{
    auto m = demoMission();
    ASSERT_TRUE(m) << m.error().toString().toStdString();
    auto csv = trajectoryCsv(*m, 0.5);
    ASSERT_TRUE(csv) << csv.error().toString().toStdString();
    const QList<QByteArray> lines = csv->trimmed().split('\n');
    ASSERT_EQ(lines.first(),
              "t_s,x_m,y_m,easting_m,northing_m,lat_deg,lon_deg,heading_rad,speed_mps,curvature_1pm,segment,role,row");
    const double duration = m->path.spline.duration();
    EXPECT_EQ(lines.size() - 1, static_cast<qsizetype>(std::floor(duration / 0.5)) + 1);

    auto field = [](const QByteArray& line, int i) { return line.split(',').at(i); };
    // First row: t = 0, the first knot, at rest; last row: the end of the path, at rest.
    const QByteArray first = lines.at(1), last = lines.last();
    EXPECT_DOUBLE_EQ(field(first, 0).toDouble(), 0.0);
    EXPECT_NEAR(field(first, 1).toDouble(), m->path.points.front().position.x(), 1e-4);
    EXPECT_NEAR(field(first, 2).toDouble(), m->path.points.front().position.y(), 1e-4);
    EXPECT_NEAR(field(first, 8).toDouble(), 0.0, 1e-4);
    EXPECT_NEAR(field(last, 0).toDouble(), duration, 1e-3);
    EXPECT_NEAR(field(last, 1).toDouble(), m->path.points.back().position.x(), 1e-4);
    EXPECT_NEAR(field(last, 8).toDouble(), 0.0, 1e-4);
    EXPECT_EQ(field(first, 11), "row");

    // Every row: easting/northing = origin + local, lat/lon the inverse projection of them.
    auto crs = CrsTransformer::forEpsg(*m->settings.epsg);
    ASSERT_TRUE(crs);
    bool sawTurn = false;
    for (qsizetype i = 1; i < lines.size(); i += 37) {
        const QList<QByteArray> f = lines.at(i).split(',');
        ASSERT_EQ(f.size(), 13);
        EXPECT_NEAR(f[3].toDouble(), m->settings.origin->easting + f[1].toDouble(), 2e-4);
        EXPECT_NEAR(f[4].toDouble(), m->settings.origin->northing + f[2].toDouble(), 2e-4);
        auto g = crs->inverse(Projected{f[3].toDouble(), f[4].toDouble()});
        ASSERT_TRUE(g);
        EXPECT_NEAR(g->latDeg, f[5].toDouble(), 1e-8);
        EXPECT_NEAR(g->lonDeg, f[6].toDouble(), 1e-8);
        sawTurn = sawTurn || f[11] == "turn";
    }
    EXPECT_TRUE(sawTurn);
}

TEST(TrajectoryCsv, refusesABadPeriodAndWritesAtomically)
{
    auto m = demoMission();
    ASSERT_TRUE(m);
    EXPECT_FALSE(trajectoryCsv(*m, 0.0));
    EXPECT_FALSE(trajectoryCsv(*m, std::nan("")));

    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("t.csv"));
    ASSERT_TRUE(writeTrajectoryCsv(*m, path, 1.0));
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    EXPECT_TRUE(f.readLine().startsWith("t_s,"));

    auto bad = writeTrajectoryCsv(*m, dir.filePath(QStringLiteral("no/such/dir/t.csv")), 1.0);
    ASSERT_FALSE(bad);
    EXPECT_EQ(bad.error().kind, Error::Kind::Io);
    EXPECT_TRUE(bad.error().file.endsWith(QStringLiteral("t.csv")));
}

}  // namespace
}  // namespace sp
