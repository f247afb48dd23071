#include "trajectory_csv.h"

#include "geo/crs.h"

#include <QCoreApplication>
#include <QSaveFile>

#include <cmath>
#include <vector>

namespace sp {

namespace {

QByteArray num(double v, int decimals) { return QByteArray::number(v, 'f', decimals); }

}  // namespace

Expected<QByteArray> trajectoryCsv(const Mission& mission, double periodS)
{
    if (!std::isfinite(periodS) || periodS <= 0.0)
        return fail(Error::Kind::Invalid,
                    QCoreApplication::translate("sp::Export", "The trajectory sample period must be a positive number of seconds, not %1.")
                        .arg(periodS));
    const CubicSpline& spline = mission.path.spline;
    if (spline.segmentCount() == 0)
        return fail(Error::Kind::Invalid, QCoreApplication::translate("sp::Export", "The mission has no planned path to export."));
    auto crs = CrsTransformer::forEpsg(*mission.settings.epsg);
    if (!crs)
        return std::unexpected(crs.error());

    const double duration = spline.duration();
    const auto count = static_cast<std::size_t>(std::floor(duration / periodS + 1e-9)) + 1;
    std::vector<double> times(count);
    for (std::size_t i = 0; i < count; ++i)
        times[i] = static_cast<double>(i) * periodS;
    if (duration - times.back() > 1e-9)
        times.push_back(duration);  // the end at rest is part of the mission

    const LocalFrame frame = mission.frame();
    std::vector<SplineSample> samples(times.size());
    std::vector<Projected> projected(times.size());
    for (std::size_t i = 0; i < times.size(); ++i) {
        samples[i] = spline.sample(times[i]);
        projected[i] = frame.toProjected(samples[i].position);
    }
    std::vector<Geodetic> geodetic(times.size());
    if (auto ok = crs->inverse(projected, geodetic); !ok)
        return std::unexpected(ok.error());

    QByteArray out = "t_s,x_m,y_m,easting_m,northing_m,lat_deg,lon_deg,heading_rad,speed_mps,curvature_1pm,segment,role,row\n";
    out.reserve(static_cast<qsizetype>(times.size() * 120));
    for (std::size_t i = 0; i < times.size(); ++i) {
        const SplineSample& s = samples[i];
        const std::size_t seg = spline.segmentAt(times[i]);
        const bool turn = seg < mission.path.roles.size() && mission.path.roles[seg] == SegmentRole::Turn;
        const int row = seg < mission.path.segmentRow.size() ? mission.path.segmentRow[seg] : -1;
        out += num(times[i], 3) + ',' + num(s.position.x(), 4) + ',' + num(s.position.y(), 4) + ','
             + num(projected[i].easting, 4) + ',' + num(projected[i].northing, 4) + ','
             + num(geodetic[i].latDeg, 9) + ',' + num(geodetic[i].lonDeg, 9) + ',' + num(s.heading, 6) + ','
             + num(s.speed, 4) + ',' + num(s.curvature, 6) + ',' + QByteArray::number(static_cast<qulonglong>(seg))
             + ',' + (turn ? "turn" : "row") + ',' + QByteArray::number(row) + '\n';
    }
    return out;
}

Expected<void> writeTrajectoryCsv(const Mission& mission, const QString& path, double periodS)
{
    auto csv = trajectoryCsv(mission, periodS);
    if (!csv)
        return std::unexpected(csv.error());
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly))
        return fail(Error::Kind::Io, QCoreApplication::translate("sp::Export", "Cannot write the trajectory: %1.").arg(file.errorString()), path);
    if (file.write(*csv) != csv->size() || !file.commit())
        return fail(Error::Kind::Io, QCoreApplication::translate("sp::Export", "Writing the trajectory failed: %1.").arg(file.errorString()), path);
    return {};
}

}  // namespace sp
