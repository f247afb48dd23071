// The mission file at farm scale (issue 10): "A 300-row mission file is at most 5 MB and loads in
// at most 300 ms." Generated fields (tests/support/farm_field.h) of 8 rows (60 m long), 50 and 300
// rows (100 m), planned once per process in the straight-rows style.
//
// - BM_SaveMission/<rows>: missionToJson, the bytes written (counter file_MB: the file's size).
// - BM_LoadMissionParse/<rows>: loading without the re-plan: the JSON parse and reading the
//   anchors, the settings and the stored path (the mission file's own share).
// - BM_LoadMissionReplan/<rows>: the re-plan a load does (buildMission: the planner's and the
//   checks' share; it gets faster with the planner, not with the file format).
// - BM_LoadMission/<rows>: the whole load, missionFromJson: parse, re-plan, compare.
#include "../support/farm_field.h"
#include "geo/anchor_import.h"
#include "mission/mission_file.h"

#include <benchmark/benchmark.h>

#include <QJsonDocument>

#include <cstdio>
#include <cstdlib>
#include <map>

namespace {

struct Fixture {
    sp::Mission mission;
    QByteArray file;
};

const Fixture& fixture(int rows)
{
    static std::map<int, Fixture> cache;
    if (auto it = cache.find(rows); it != cache.end())
        return it->second;
    sp::testing::FarmFieldSpec spec;
    spec.rows = rows;
    spec.rowLengthM = rows <= 8 ? 60.0 : 100.0;
    auto anchors = sp::importAnchorsFromBytes(sp::testing::farmCsv(spec), QStringLiteral("farm.csv"),
                                              sp::AnchorImportOptions{3826});
    if (!anchors) {
        std::fprintf(stderr, "%s\n", qPrintable(anchors.error().toString()));
        std::abort();
    }
    sp::MissionSettings settings;
    settings.pathStyle = sp::PathStyle::StraightRows;
    settings.anchorOrder = sp::AnchorOrder::Driving;
    settings.rowOrder = sp::RowOrder{sp::RowOrder::Kind::Survey, 1};
    auto m = sp::buildMission(std::move(*anchors), settings);
    if (!m) {
        std::fprintf(stderr, "%s\n", qPrintable(m.error().toString()));
        std::abort();
    }
    Fixture f{std::move(*m), {}};
    f.file = sp::missionToJson(f.mission);
    return cache.emplace(rows, std::move(f)).first->second;
}

void BM_SaveMission(benchmark::State& state)
{
    const Fixture& f = fixture(static_cast<int>(state.range(0)));
    qsizetype size = 0;
    for (auto _ : state) {
        const QByteArray bytes = sp::missionToJson(f.mission);
        size = bytes.size();
        benchmark::DoNotOptimize(bytes.data());
    }
    state.counters["file_MB"] = static_cast<double>(size) / 1e6;
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) * size);
}
BENCHMARK(BM_SaveMission)->Arg(8)->Arg(50)->Arg(300)->Unit(benchmark::kMillisecond);

void BM_LoadMissionParse(benchmark::State& state)
{
    const Fixture& f = fixture(static_cast<int>(state.range(0)));
    for (auto _ : state) {
        auto doc = QJsonDocument::fromJson(f.file);
        benchmark::DoNotOptimize(doc);
    }
    state.counters["file_MB"] = static_cast<double>(f.file.size()) / 1e6;
}
BENCHMARK(BM_LoadMissionParse)->Arg(8)->Arg(50)->Arg(300)->Unit(benchmark::kMillisecond);

void BM_LoadMissionReplan(benchmark::State& state)
{
    const Fixture& f = fixture(static_cast<int>(state.range(0)));
    for (auto _ : state) {
        auto m = sp::buildMission(f.mission.anchors, f.mission.settings);
        if (!m) {
            state.SkipWithError(qPrintable(m.error().toString()));
            return;
        }
        benchmark::DoNotOptimize(m);
    }
}
BENCHMARK(BM_LoadMissionReplan)->Arg(8)->Arg(50)->Arg(300)->Unit(benchmark::kMillisecond);

void BM_LoadMission(benchmark::State& state)
{
    const Fixture& f = fixture(static_cast<int>(state.range(0)));
    for (auto _ : state) {
        auto m = sp::missionFromJson(f.file, QStringLiteral("farm.json"));
        if (!m) {
            state.SkipWithError(qPrintable(m.error().toString()));
            return;
        }
        benchmark::DoNotOptimize(m);
    }
    state.counters["file_MB"] = static_cast<double>(f.file.size()) / 1e6;
}
BENCHMARK(BM_LoadMission)->Arg(8)->Arg(50)->Arg(300)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
