#pragma once

// Generated farm fields for tests and benchmarks at farm scale (8, 50, 300 rows): parallel rows of
// a given length, 3.597 m apart (w_f + w_p of Table II), in TWD97 / TM2 zone 121 (EPSG:3826) near
// the paper's site, as a CSV file of easting/northing (import with csvEpsg = 3826) or as local
// anchors. Header-only; no StripPilot library beyond the row type.

#include "field/row.h"

#include <QByteArray>
#include <QString>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <vector>

namespace sp::testing {

/// How the anchors are listed, as farm staff may survey them.
enum class SurveyOrder {
    Driving,   ///< row 1 start, row 1 end, row 2 start (at row 1's end side), ... (today's meaning)
    Edges,     ///< every row's south end from west to east, then every north end
    Shuffled,  ///< a seeded random permutation of all anchors
};

struct FarmFieldSpec {
    int rows = 8;
    double rowLengthM = 100.0;
    double spacingM = 3.597;         ///< between neighbouring row centre lines
    SurveyOrder order = SurveyOrder::Driving;
    double noiseM = 0.0;             ///< standard deviation of a survey error on every anchor, m
    double staggerM = 0.0;           ///< row k's north end is k * staggerM further north (a slanted edge), m
    unsigned seed = 1;
    double originEasting = 209500.0;   ///< EPSG:3826, m: the paper's site in Pingtung
    double originNorthing = 2505100.0;
};

/// One anchor of a generated field: "r<k>s" (south end) and "r<k>e" (north end), k from 1 west to
/// east, with its easting and northing in EPSG:3826 (m).
struct FarmAnchor {
    QString name;
    double easting = 0.0, northing = 0.0;
};

inline std::vector<FarmAnchor> farmAnchors(const FarmFieldSpec& spec)
{
    std::mt19937 rng(spec.seed);
    std::normal_distribution<double> noise(0.0, spec.noiseM > 0.0 ? spec.noiseM : 1.0);
    const auto jitter = [&] { return spec.noiseM > 0.0 ? noise(rng) : 0.0; };
    std::vector<FarmAnchor> south, north;
    for (int k = 0; k < spec.rows; ++k) {
        const double e = spec.originEasting + k * spec.spacingM;
        south.push_back({QStringLiteral("r%1s").arg(k + 1), e + jitter(), spec.originNorthing + jitter()});
        north.push_back({QStringLiteral("r%1e").arg(k + 1), e + jitter(),
                         spec.originNorthing + spec.rowLengthM + k * spec.staggerM + jitter()});
    }
    std::vector<FarmAnchor> out;
    out.reserve(2 * static_cast<std::size_t>(spec.rows));
    switch (spec.order) {
    case SurveyOrder::Driving:
        for (std::size_t k = 0; k < south.size(); ++k) {
            const bool up = k % 2 == 0;
            out.push_back(up ? south[k] : north[k]);
            out.push_back(up ? north[k] : south[k]);
        }
        break;
    case SurveyOrder::Edges:
        out = south;
        out.insert(out.end(), north.begin(), north.end());
        break;
    case SurveyOrder::Shuffled: {
        out = south;
        out.insert(out.end(), north.begin(), north.end());
        std::mt19937 shuffler(spec.seed + 7919u);
        std::shuffle(out.begin(), out.end(), shuffler);
        break;
    }
    }
    return out;
}

/// The field as a CSV file with the header name,easting,northing (EPSG:3826, m, millimetres).
inline QByteArray farmCsv(const FarmFieldSpec& spec)
{
    QByteArray csv = "name,easting,northing\n";
    for (const FarmAnchor& a : farmAnchors(spec))
        csv += a.name.toUtf8() + ',' + QByteArray::number(a.easting, 'f', 3) + ',' +
               QByteArray::number(a.northing, 'f', 3) + '\n';
    return csv;
}

/// The field's anchors in a local frame whose origin is the field's south-west anchor (m, x east,
/// y north), in the spec's survey order; source "farm.csv:<line>".
inline std::vector<LocalAnchor> farmLocalAnchors(const FarmFieldSpec& spec)
{
    std::vector<LocalAnchor> out;
    int line = 2;
    for (const FarmAnchor& a : farmAnchors(spec))
        out.push_back(LocalAnchor{Eigen::Vector2d(a.easting - spec.originEasting, a.northing - spec.originNorthing),
                                  a.name, QStringLiteral("farm.csv:%1").arg(line++)});
    return out;
}

}  // namespace sp::testing
