#pragma once

#include "common/error.h"
#include "geo/coordinates.h"

#include <QString>

#include <memory>
#include <span>

namespace sp {

/// EPSG code of TWD97 / TM2 zone 121, the default CRS for fields in Taiwan.
inline constexpr int kEpsgTwd97Tm2 = 3826;

/// Transforms between WGS-84 geodetic coordinates (EPSG:4326 plus ellipsoidal height) and one
/// projected CRS given by its EPSG code, through PROJ.
///
/// Axis order is handled here and nowhere else: EPSG:4326 is latitude first, and a projected
/// CRS may declare northing first; callers always see `Geodetic{lat, lon, h}` and
/// `Projected{easting, northing}`.
///
/// Instances are cheap handles onto a cached PROJ transformation (one per CRS pair and thread,
/// see `forEpsg`). A handle must be used from one thread at a time.
class CrsTransformer {
public:
    /// The cached transformer WGS-84 -> EPSG:`epsg` for the calling thread, created on first use.
    /// Fails with Error::Kind::Crs if PROJ does not know the code or it is not a projected CRS.
    static Expected<CrsTransformer> forEpsg(int epsg);

    /// EPSG code of the projected CRS.
    [[nodiscard]] int epsg() const;
    /// "EPSG:3826".
    [[nodiscard]] QString authorityCode() const;
    /// The CRS's name as PROJ gives it, e.g. "TWD97 / TM2 zone 121".
    [[nodiscard]] QString name() const;

    /// Geodetic -> projected, metres. Fails (Error::Kind::Crs) if PROJ returns a non-finite result.
    [[nodiscard]] Expected<Projected> forward(const Geodetic& g) const;
    /// Projected -> geodetic (degrees, metres). Height passes through unchanged.
    [[nodiscard]] Expected<Geodetic> inverse(const Projected& p, double heightM = 0.0) const;

    /// Batch forward transform with proj_trans_generic. `out.size()` must equal `in.size()`.
    /// Fails (naming the first failing index) if any point does not transform; `out` is then
    /// unspecified.
    [[nodiscard]] Expected<void> forward(std::span<const Geodetic> in, std::span<Projected> out) const;
    /// Batch inverse transform. `heights` may be empty (heights 0) or have `in.size()` entries.
    [[nodiscard]] Expected<void> inverse(std::span<const Projected> in, std::span<Geodetic> out,
                                         std::span<const double> heights = {}) const;

    struct Impl;  // defined in crs.cpp; holds the PROJ context and PJ*

private:
    explicit CrsTransformer(std::shared_ptr<Impl> impl);
    std::shared_ptr<Impl> impl_;
};

/// EPSG code of the UTM zone (WGS-84, 326zz north / 327zz south) containing the position.
/// Norway and Svalbard exceptions are honoured.
[[nodiscard]] int utmEpsgFor(const Geodetic& g);

/// True if the position lies in Taiwan (main island, Penghu, Kinmen and Matsu excluded: they
/// use other TM2 zones), i.e. where EPSG:3826 is the natural plane CRS.
[[nodiscard]] bool isInTaiwanZone121(const Geodetic& g);

/// The default plane CRS for a set of anchors: EPSG:3826 when their centroid lies in Taiwan,
/// otherwise the UTM zone of the centroid. `points` must not be empty.
[[nodiscard]] int defaultEpsgFor(std::span<const Geodetic> points);

/// Parses "EPSG:3826", "epsg:3826" or "3826". Error::Kind::Parse names the text if not.
[[nodiscard]] Expected<int> parseEpsg(const QString& text);

/// The PROJ library's version at run time, e.g. "9.1.1" (for About and problem reports).
[[nodiscard]] QString projVersion();

}  // namespace sp
