// The mission file at farm scale (issue 10): "A 300-row mission file is at most 5 MB and loads in
// at most 300 ms." Generated fields (tests/support/farm_field.h) of 8 rows (60 m long), 50 and 300
// rows (100 m), planned once per process in the straight-rows style.
//
// - BM_SaveMission/<rows>: missionToJson, the bytes written (counter file_MB: the file's size).
// - BM_LoadMissionParse/<rows>: loading without the re-plan (readMissionFile): the JSON parse and
//   reading the anchors, the settings and the stored path (the mission file's own share).
// - BM_LoadMissionReplan/<rows>: the re-plan a load does (buildMission: the planner's and the
//   checks' share; it gets faster with the planner, not with the file format).
// - BM_LoadMission/<rows>: the whole load, missionFromJson: parse, re-plan, compare.
// - BM_PairRows/<rows>/<named>: pairing a field's anchors into rows in any survey order
//   (pairRows, AnchorOrder::Geometry) from a shuffled list, by names (1) or by geometry alone (0).
//   Target: well under 1 ms for 300 rows.
#include "../support/farm_field.h"
#include "geo/anchor_import.h"
#include "mission/mission_file.h"

#include <benchmark/benchmark.h>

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
        auto contents = sp::readMissionFile(f.file, QStringLiteral("farm.json"));
        if (!contents) {
            state.SkipWithError(qPrintable(contents.error().toString()));
            return;
        }
        benchmark::DoNotOptimize(contents);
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

void BM_PairRows(benchmark::State& state)
{
    sp::testing::FarmFieldSpec spec;
    spec.rows = static_cast<int>(state.range(0));
    spec.order = sp::testing::SurveyOrder::Shuffled;
    std::vector<sp::LocalAnchor> anchors = sp::testing::farmLocalAnchors(spec);
    if (state.range(1) == 0)
        for (std::size_t i = 0; i < anchors.size(); ++i)
            anchors[i].name = QStringLiteral("q%1").arg(i + 1);
    for (auto _ : state) {
        auto p = sp::pairRows(anchors, sp::AnchorOrder::Geometry);
        if (!p) {
            state.SkipWithError(qPrintable(p.error().toString()));
            return;
        }
        benchmark::DoNotOptimize(p);
    }
}
BENCHMARK(BM_PairRows)->Args({8, 1})->Args({300, 1})->Args({8, 0})->Args({300, 0})->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
