// strippilot-cli uturn: Table III's U-turn points between the end of one row and the next.

#include "cli_common.h"

#include "field/field_params.h"
#include "plan/uturn.h"

#include <QJsonArray>

#include <numbers>

namespace sp::cli {

namespace {

QJsonArray xy(const Eigen::Vector2d& v) { return QJsonArray{v.x(), v.y()}; }

}  // namespace

int runUTurn(const QStringList& args)
{
    const FieldParams defaults;
    QCommandLineParser parser;
    setUpParser(parser, QStringLiteral("uturn --p3 X,Y --p7 X,Y [--row-heading DEG] [--wf M] [--wp M] [--rm M] [--json]"),
                QStringLiteral("Computes the U-turn points of the paper's Table III from the end p3 of one row to the start\n"
                               "p7 of the next: the turning-circle centre pc and the points p4, p5, p6 (metres, same frame\n"
                               "as p3 and p7). The turn goes beyond p3 in the row's direction of travel, towards p7's side.\n"
                               "Without --wf/--wp/--rm, Table II's values are used."));
    parser.addOption({QStringLiteral("p3"), QStringLiteral("End of the row being left, metres."), QStringLiteral("X,Y")});
    parser.addOption({QStringLiteral("p7"), QStringLiteral("Start of the next row, metres."), QStringLiteral("X,Y")});
    parser.addOption({QStringLiteral("row-heading"),
                      QStringLiteral("Direction of travel along the row being left, degrees counter-clockwise from +x (default 90: the paper's frame, rows along +y)."),
                      QStringLiteral("DEG"), QStringLiteral("90")});
    parser.addOption({QStringLiteral("wf"), QStringLiteral("Bed width w_f, metres (default %1).").arg(defaults.wf), QStringLiteral("M")});
    parser.addOption({QStringLiteral("wp"), QStringLiteral("Furrow width w_p, metres (default %1).").arg(defaults.wp), QStringLiteral("M")});
    parser.addOption({QStringLiteral("rm"), QStringLiteral("Planning turn radius r_m, metres (default %1).").arg(defaults.rm), QStringLiteral("M")});
    parser.addOption({QStringLiteral("json"), QStringLiteral("Print JSON: {\"pc\": [x, y], \"p4\": [x, y], \"p5\": [x, y], \"p6\": [x, y]}.")});
    if (auto exit = parseOrExit(parser, args))
        return *exit;
    if (!parser.positionalArguments().isEmpty())
        return reportUsage(args[0], QStringLiteral("unexpected argument '%1'").arg(parser.positionalArguments().first()));
    for (const char* required : {"p3", "p7"})
        if (!parser.isSet(QLatin1String(required)))
            return reportUsage(args[0], QStringLiteral("--%1 X,Y is required").arg(QLatin1String(required)));

    auto p3 = parseVec2(QStringLiteral("p3"), parser.value(QStringLiteral("p3")), QStringLiteral("metres"));
    if (!p3)
        return reportError(p3.error());
    auto p7 = parseVec2(QStringLiteral("p7"), parser.value(QStringLiteral("p7")), QStringLiteral("metres"));
    if (!p7)
        return reportError(p7.error());
    auto heading = parseNumber(QStringLiteral("row-heading"), parser.value(QStringLiteral("row-heading")), QStringLiteral("degrees"));
    if (!heading)
        return reportError(heading.error());

    FieldParams field = defaults;
    struct {
        const char* name;
        double* target;
    } const numbers[] = {{"wf", &field.wf}, {"wp", &field.wp}, {"rm", &field.rm}};
    for (const auto& n : numbers) {
        if (!parser.isSet(QLatin1String(n.name)))
            continue;
        auto v = parseNumber(QLatin1String(n.name), parser.value(QLatin1String(n.name)), QStringLiteral("metres"));
        if (!v)
            return reportError(v.error());
        *n.target = *v;
    }

    auto turn = tableIIIUTurn(*p3, *p7, *heading * std::numbers::pi / 180.0, field.rowSpacing(), field.rm);
    if (!turn)
        return reportError(turn.error());

    if (parser.isSet(QStringLiteral("json"))) {
        printJson(QJsonObject{{QStringLiteral("pc"), xy(turn->pc)},
                              {QStringLiteral("p4"), xy(turn->p4)},
                              {QStringLiteral("p5"), xy(turn->p5)},
                              {QStringLiteral("p6"), xy(turn->p6)}});
        return kExitOk;
    }
    printLine(QStringLiteral("theta = %1 deg, turning %2").arg(turn->theta * 180.0 / std::numbers::pi, 0, 'f', 3)
                  .arg(turn->turnsLeft ? QStringLiteral("left") : QStringLiteral("right")));
    const struct {
        const char* label;
        const Eigen::Vector2d& p;
    } rows[] = {{"pc", turn->pc}, {"p4", turn->p4}, {"p5", turn->p5}, {"p6", turn->p6}};
    for (const auto& r : rows)
        printLine(QStringLiteral("%1  x = %2 m  y = %3 m").arg(QLatin1String(r.label)).arg(r.p.x(), 10, 'f', 4).arg(r.p.y(), 10, 'f', 4));
    return kExitOk;
}

}  // namespace sp::cli
