#pragma once

#include <Eigen/Core>

namespace sp {

/// A WGS-84 geodetic position. Latitude and longitude are in degrees (the one place
/// degrees live inside core: it is how every survey file and PROJ's EPSG:4326 state them),
/// ellipsoidal height in metres. Positive latitude is north, positive longitude east.
struct Geodetic {
    double latDeg = 0.0;
    double lonDeg = 0.0;
    double heightM = 0.0;

    friend bool operator==(const Geodetic&, const Geodetic&) = default;
};

/// A position in a projected CRS: easting and northing in metres (the CRS's own units,
/// metres for every CRS StripPilot offers). Always easting first, whatever the CRS's
/// declared axis order.
struct Projected {
    double easting = 0.0;
    double northing = 0.0;

    friend bool operator==(const Projected&, const Projected&) = default;
};

/// A local planning frame: the mission CRS shifted to `origin`, so that numbers stay small.
/// Local x is easting - origin.easting, local y is northing - origin.northing (metres).
/// All planning (field, U-turns, spline, checks) happens in this frame.
struct LocalFrame {
    Projected origin;

    [[nodiscard]] Eigen::Vector2d toLocal(const Projected& p) const
    {
        return {p.easting - origin.easting, p.northing - origin.northing};
    }
    [[nodiscard]] Projected toProjected(const Eigen::Vector2d& v) const
    {
        return {v.x() + origin.easting, v.y() + origin.northing};
    }
};

}  // namespace sp
