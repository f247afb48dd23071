// Throughput of the WGS-84 -> plane CRS transforms. Target: 10^6 geodetic points to EPSG:3826
// at 4 million points per second or more (wall clock, hence UseRealTime: large batches are split
// over threads, whose CPU time the main thread's clock would not see).
//
// Anchor import (issue 10): linear in the file. Target: 100 000 CSV points in at most 1 s
// (BM_ImportCsv/100000); the other formats at 10 000 points for comparison.
#include "geo/anchor_import.h"
#include "geo/crs.h"

#include <benchmark/benchmark.h>

#include <QByteArray>

#include <cmath>
#include <numbers>
#include <optional>
#include <random>
#include <vector>

namespace {

std::vector<sp::Geodetic> taiwanPoints(std::size_t n)
{
    std::mt19937_64 rng(3826);
    std::uniform_real_distribution<double> lat(21.9, 25.3);
    std::uniform_real_distribution<double> lon(120.0, 122.0);
    std::vector<sp::Geodetic> points(n);
    for (sp::Geodetic& p : points)
        p = {lat(rng), lon(rng), 20.0};
    return points;
}

std::optional<sp::CrsTransformer> tm2(benchmark::State& state)
{
    auto t = sp::CrsTransformer::forEpsg(sp::kEpsgTwd97Tm2);
    if (!t) {
        state.SkipWithError(t.error().toString().toStdString().c_str());
        return std::nullopt;
    }
    return *t;
}

void BM_ForwardBatchTm2(benchmark::State& state)
{
    const auto n = static_cast<std::size_t>(state.range(0));
    const std::vector<sp::Geodetic> in = taiwanPoints(n);
    std::vector<sp::Projected> out(n);
    const auto t = tm2(state);
    if (!t)
        return;
    for (auto _ : state) {
        const auto ok = t->forward(in, out);
        benchmark::DoNotOptimize(ok);
        benchmark::DoNotOptimize(out.data());
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * state.range(0));
}
// 10^4 stays on one thread (below the split threshold); 10^6 is the target case.
BENCHMARK(BM_ForwardBatchTm2)->Arg(10000)->Arg(1000000)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_InverseBatchTm2(benchmark::State& state)
{
    const auto n = static_cast<std::size_t>(state.range(0));
    const std::vector<sp::Geodetic> geo = taiwanPoints(n);
    std::vector<sp::Projected> in(n);
    const auto t = tm2(state);
    if (!t)
        return;
    if (!t->forward(geo, in)) {
        state.SkipWithError("forward failed");
        return;
    }
    std::vector<sp::Geodetic> out(n);
    for (auto _ : state) {
        const auto ok = t->inverse(in, out);
        benchmark::DoNotOptimize(ok);
        benchmark::DoNotOptimize(out.data());
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * state.range(0));
}
BENCHMARK(BM_InverseBatchTm2)->Arg(1000000)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_ForwardSingleTm2(benchmark::State& state)
{
    const std::vector<sp::Geodetic> in = taiwanPoints(1024);
    const auto t = tm2(state);
    if (!t)
        return;
    std::size_t i = 0;
    for (auto _ : state) {
        auto p = t->forward(in[i++ & 1023U]);
        benchmark::DoNotOptimize(p);
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(BM_ForwardSingleTm2);

void BM_ForEpsgCached(benchmark::State& state)
{
    for (auto _ : state) {
        auto t = sp::CrsTransformer::forEpsg(sp::kEpsgTwd97Tm2);
        benchmark::DoNotOptimize(t);
    }
}
BENCHMARK(BM_ForEpsgCached);

void BM_ImportDemoCsv(benchmark::State& state)
{
    // tests/data/anchors/demo.csv
    const QByteArray bytes = "name,lat,lon,alt_m,fix,hdop\n"
                             "p1,22.646492796,120.606151819,23.51,rtk-fixed,0.6\n"
                             "p3,22.646532795,120.606151705,23.49,rtk-fixed,0.6\n"
                             "p7,22.646532795,120.606186706,23.52,rtk-fixed,0.7\n"
                             "p9,22.646492796,120.606186820,23.50,rtk-fixed,0.6\n";
    for (auto _ : state) {
        auto set = sp::importAnchorsFromBytes(bytes, QStringLiteral("demo.csv"));
        benchmark::DoNotOptimize(set);
    }
}
BENCHMARK(BM_ImportDemoCsv)->Unit(benchmark::kMicrosecond);

// --- anchor import at scale ------------------------------------------------------------------

/// n anchors of a farm near the paper's site: rows 100 m long, 3.597 m apart, 300 to a block and
/// blocks 110 m apart northwards; row k's ends are "r<k>s" and "r<k>e". WGS-84 degrees.
struct FarmPoint {
    QByteArray name;
    double lat = 0.0, lon = 0.0, alt = 23.5;
};

std::vector<FarmPoint> farmPoints(std::size_t n)
{
    constexpr double kLat0 = 22.6465, kLon0 = 120.6061;
    constexpr double kMPerDegLat = 110574.0;
    const double mPerDegLon = 111320.0 * std::cos(kLat0 * std::numbers::pi / 180.0);
    std::vector<FarmPoint> out;
    out.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t row = i / 2;
        const bool end = i % 2 == 1;
        const double e = static_cast<double>(row % 300) * 3.597;
        const double north = static_cast<double>(row / 300) * 110.0 + (end ? 100.0 : 0.0);
        out.push_back({"r" + QByteArray::number(static_cast<qulonglong>(row + 1)) + (end ? "e" : "s"),
                       kLat0 + north / kMPerDegLat, kLon0 + e / mPerDegLon});
    }
    return out;
}

QByteArray deg(double v) { return QByteArray::number(v, 'f', 9); }

QByteArray farmFile(const QByteArray& ext, std::size_t n)
{
    const std::vector<FarmPoint> pts = farmPoints(n);
    QByteArray out;
    out.reserve(static_cast<qsizetype>(n) * (ext == "kml" ? 200 : 110));
    if (ext == "csv") {
        out += "name,lat,lon,alt_m,fix\n";
        for (const FarmPoint& p : pts)
            out += p.name + ',' + deg(p.lat) + ',' + deg(p.lon) + ",23.50,rtk-fixed\n";
    } else if (ext == "geojson") {
        out += "{\"type\": \"FeatureCollection\", \"features\": [\n";
        for (std::size_t i = 0; i < pts.size(); ++i)
            out += QByteArray(i == 0 ? "" : ",\n") + "{\"type\": \"Feature\", \"properties\": {\"name\": \"" + pts[i].name +
                   "\", \"fix\": \"rtk-fixed\"}, \"geometry\": {\"type\": \"Point\", \"coordinates\": [" +
                   deg(pts[i].lon) + ", " + deg(pts[i].lat) + ", 23.5]}}";
        out += "\n]}\n";
    } else if (ext == "gpx") {
        out += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<gpx version=\"1.1\" creator=\"geo_bench\" "
               "xmlns=\"http://www.topografix.com/GPX/1/1\">\n";
        for (const FarmPoint& p : pts)
            out += "<wpt lat=\"" + deg(p.lat) + "\" lon=\"" + deg(p.lon) + "\"><ele>23.5</ele><name>" + p.name +
                   "</name></wpt>\n";
        out += "</gpx>\n";
    } else if (ext == "kml") {
        out += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<kml xmlns=\"http://www.opengis.net/kml/2.2\"><Document>\n";
        for (const FarmPoint& p : pts)
            out += "<Placemark><name>" + p.name +
                   "</name><ExtendedData><Data name=\"fix\"><value>rtk-fixed</value></Data></ExtendedData><Point>"
                   "<coordinates>" +
                   deg(p.lon) + "," + deg(p.lat) + ",23.5</coordinates></Point></Placemark>\n";
        out += "</Document></kml>\n";
    }
    return out;
}

void importBench(benchmark::State& state, const QByteArray& ext)
{
    const auto n = static_cast<std::size_t>(state.range(0));
    const QByteArray bytes = farmFile(ext, n);
    const QString name = QStringLiteral("farm.") + QString::fromLatin1(ext);
    for (auto _ : state) {
        auto set = sp::importAnchorsFromBytes(bytes, name);
        if (!set || set->anchors.size() != n) {
            state.SkipWithError(set ? "wrong anchor count" : qPrintable(set.error().toString()));
            return;
        }
        benchmark::DoNotOptimize(set);
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * state.range(0));
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) * bytes.size());
    state.counters["file_MB"] = static_cast<double>(bytes.size()) / 1e6;
}

void BM_ImportCsv(benchmark::State& state) { importBench(state, "csv"); }
BENCHMARK(BM_ImportCsv)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);

void BM_ImportGeoJson(benchmark::State& state) { importBench(state, "geojson"); }
BENCHMARK(BM_ImportGeoJson)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);

void BM_ImportGpx(benchmark::State& state) { importBench(state, "gpx"); }
BENCHMARK(BM_ImportGpx)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);

void BM_ImportKml(benchmark::State& state) { importBench(state, "kml"); }
BENCHMARK(BM_ImportKml)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
