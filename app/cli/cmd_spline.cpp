// strippilot-cli spline: the clamped time-parameterized cubic spline of eqs. (7)-(10).

#include "cli_common.h"

#include "plan/cubic_spline.h"

#include <QFile>
#include <QJsonArray>

namespace sp::cli {

namespace {

/// Reads a CSV whose header names columns x and y (metres); other columns are ignored.
Expected<std::vector<Eigen::Vector2d>> readPointsCsv(const QString& path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly | QIODevice::Text))
        return fail(Error::Kind::Io, QStringLiteral("cannot open the points file: %1").arg(f.errorString()), path);

    std::vector<Eigen::Vector2d> points;
    int line = 0;
    qsizetype xColumn = -1;
    qsizetype yColumn = -1;
    while (!f.atEnd()) {
        const QString text = QString::fromUtf8(f.readLine()).trimmed();
        ++line;
        if (text.isEmpty())
            continue;
        const QStringList cells = text.split(u',');
        if (xColumn < 0) {
            for (qsizetype i = 0; i < cells.size(); ++i) {
                const QString name = cells[i].trimmed().toLower().remove(u'"');
                if (name == QLatin1String("x"))
                    xColumn = i;
                else if (name == QLatin1String("y"))
                    yColumn = i;
            }
            if (xColumn < 0 || yColumn < 0)
                return fail(Error::Kind::Parse, QStringLiteral("the header must name the columns x and y (metres)"), path,
                            line);
            continue;
        }
        Eigen::Vector2d p;
        for (int axis = 0; axis < 2; ++axis) {
            const qsizetype column = axis == 0 ? xColumn : yColumn;
            const QString name = axis == 0 ? QStringLiteral("x") : QStringLiteral("y");
            if (column >= cells.size())
                return fail(Error::Kind::Parse, QStringLiteral("column %1 is missing").arg(name), path, line, {}, name);
            bool ok = false;
            p[axis] = cells[column].trimmed().toDouble(&ok);
            if (!ok || !std::isfinite(p[axis]))
                return fail(Error::Kind::Parse,
                            QStringLiteral("%1 is not a number: '%2'").arg(name, cells[column].trimmed()), path, line, {},
                            name);
        }
        points.push_back(p);
    }
    if (xColumn < 0)
        return fail(Error::Kind::Parse, QStringLiteral("the file is empty; expected a header x,y and points"), path);
    if (points.size() < 2)
        return fail(Error::Kind::Invalid,
                    QStringLiteral("a spline needs at least 2 points, the file has %1").arg(points.size()), path);
    return points;
}

QJsonArray coefficients(const Eigen::Vector4d& c) { return QJsonArray{c[0], c[1], c[2], c[3]}; }

}  // namespace

int runSpline(const QStringList& args)
{
    QCommandLineParser parser;
    setUpParser(parser,
                QStringLiteral("spline --points FILE.csv (--times T1,T2,... | --segment-time T) [--v0 VX,VY] [--vn VX,VY] [--json]"),
                QStringLiteral("Fits the clamped, time-parameterized cubic spline of eqs. (7)-(10) through the points of a\n"
                               "CSV file with header x,y (metres): x(t) and y(t) per segment i as a + b t + c t^2 + d t^3,\n"
                               "t in [0, T_i] seconds, C2 at interior points, with the given end velocities (default 0)."));
    parser.addOption({QStringLiteral("points"), QStringLiteral("CSV file with columns x and y, metres."), QStringLiteral("FILE.csv")});
    parser.addOption({QStringLiteral("times"), QStringLiteral("Segment times T_i, seconds, one per segment."), QStringLiteral("T1,T2,...")});
    parser.addOption({QStringLiteral("segment-time"), QStringLiteral("The same time T for every segment, seconds."), QStringLiteral("T")});
    parser.addOption({QStringLiteral("v0"), QStringLiteral("Velocity at the first point, m/s (default 0,0)."), QStringLiteral("VX,VY"), QStringLiteral("0,0")});
    parser.addOption({QStringLiteral("vn"), QStringLiteral("Velocity at the last point, m/s (default 0,0)."), QStringLiteral("VX,VY"), QStringLiteral("0,0")});
    parser.addOption({QStringLiteral("json"), QStringLiteral("Print JSON: {\"segments\": [{\"T\", \"x\": [a, b, c, d], \"y\": [a, b, c, d]}, ...]}.")});
    if (auto exit = parseOrExit(parser, args))
        return *exit;
    if (!parser.positionalArguments().isEmpty())
        return reportUsage(args[0], QStringLiteral("unexpected argument '%1'").arg(parser.positionalArguments().first()));
    if (!parser.isSet(QStringLiteral("points")))
        return reportUsage(args[0], QStringLiteral("--points FILE.csv is required"));
    const bool hasTimes = parser.isSet(QStringLiteral("times"));
    const bool hasSegmentTime = parser.isSet(QStringLiteral("segment-time"));
    if (hasTimes == hasSegmentTime)
        return reportUsage(args[0], QStringLiteral("give either --times T1,T2,... or --segment-time T"));

    auto points = readPointsCsv(parser.value(QStringLiteral("points")));
    if (!points)
        return reportError(points.error());
    const std::size_t segmentCount = points->size() - 1;

    std::vector<double> times;
    if (hasTimes) {
        auto parsed = parseNumberList(QStringLiteral("times"), parser.value(QStringLiteral("times")), QStringLiteral("seconds"));
        if (!parsed)
            return reportError(parsed.error());
        if (parsed->size() != segmentCount)
            return reportError(fail(Error::Kind::Invalid,
                                    QStringLiteral("--times gives %1 segment times, but %2 points make %3 segments")
                                        .arg(parsed->size())
                                        .arg(points->size())
                                        .arg(segmentCount))
                                   .error());
        times = std::move(*parsed);
    } else {
        auto T = parseNumber(QStringLiteral("segment-time"), parser.value(QStringLiteral("segment-time")), QStringLiteral("seconds"));
        if (!T)
            return reportError(T.error());
        times.assign(segmentCount, *T);
    }
    auto v0 = parseVec2(QStringLiteral("v0"), parser.value(QStringLiteral("v0")), QStringLiteral("m/s"));
    if (!v0)
        return reportError(v0.error());
    auto vn = parseVec2(QStringLiteral("vn"), parser.value(QStringLiteral("vn")), QStringLiteral("m/s"));
    if (!vn)
        return reportError(vn.error());

    auto spline = CubicSpline::fitClamped(*points, times, *v0, *vn);
    if (!spline)
        return reportError(spline.error());

    if (parser.isSet(QStringLiteral("json"))) {
        QJsonArray segments;
        for (const SplineSegment& s : spline->segments())
            segments.append(QJsonObject{{QStringLiteral("T"), s.T},
                                        {QStringLiteral("x"), coefficients(s.x)},
                                        {QStringLiteral("y"), coefficients(s.y)}});
        printJson(QJsonObject{{QStringLiteral("segments"), segments}});
        return kExitOk;
    }
    printLine(QStringLiteral("%1 segments, %2 s in all; p(t) = a + b t + c t^2 + d t^3 (m, s)")
                  .arg(spline->segmentCount())
                  .arg(spline->duration(), 0, 'g', 6));
    printLine(QStringLiteral("%1 %2  %3 %4 %5 %6  %7 %8 %9 %10")
                  .arg(QStringLiteral("seg"), 3).arg(QStringLiteral("T (s)"), 8)
                  .arg(QStringLiteral("a_x"), 10).arg(QStringLiteral("b_x"), 10).arg(QStringLiteral("c_x"), 10).arg(QStringLiteral("d_x"), 10)
                  .arg(QStringLiteral("a_y"), 10).arg(QStringLiteral("b_y"), 10).arg(QStringLiteral("c_y"), 10).arg(QStringLiteral("d_y"), 10));
    std::size_t i = 0;
    for (const SplineSegment& s : spline->segments()) {
        printLine(QStringLiteral("%1 %2  %3 %4 %5 %6  %7 %8 %9 %10")
                      .arg(++i, 3).arg(s.T, 8, 'g', 5)
                      .arg(s.x[0], 10, 'f', 4).arg(s.x[1], 10, 'f', 4).arg(s.x[2], 10, 'f', 4).arg(s.x[3], 10, 'f', 4)
                      .arg(s.y[0], 10, 'f', 4).arg(s.y[1], 10, 'f', 4).arg(s.y[2], 10, 'f', 4).arg(s.y[3], 10, 'f', 4));
    }
    return kExitOk;
}

}  // namespace sp::cli
