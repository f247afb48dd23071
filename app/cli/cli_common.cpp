#include "cli_common.h"

#include "geo/crs.h"

#include <QJsonDocument>
#include <QTextStream>

#include <cmath>
#include <cstdio>

namespace sp::cli {

namespace {

QTextStream& out()
{
    static QTextStream stream(stdout);
    return stream;
}

QTextStream& err()
{
    static QTextStream stream(stderr);
    return stream;
}

}  // namespace

void setUpParser(QCommandLineParser& parser, const QString& synopsis, const QString& description)
{
    parser.setApplicationDescription(QStringLiteral("Usage: strippilot-cli %1\n\n%2").arg(synopsis, description));
    parser.addHelpOption();
    parser.setSingleDashWordOptionMode(QCommandLineParser::ParseAsLongOptions);
}

std::optional<int> parseOrExit(QCommandLineParser& parser, const QStringList& args)
{
    QStringList withProgram = args;
    withProgram[0] = QStringLiteral("strippilot-cli ") + args[0];
    if (!parser.parse(withProgram))
        return reportUsage(args[0], parser.errorText());
    if (parser.isSet(QStringLiteral("help"))) {
        // Qt's help text starts with its own "Usage:" line built from the program path; ours is in
        // the description, so drop Qt's.
        QString help = parser.helpText();
        const qsizetype firstNewline = help.indexOf(u'\n');
        if (help.startsWith(QLatin1String("Usage:")) && firstNewline >= 0)
            help = help.mid(firstNewline + 1);
        out() << help;
        out().flush();
        return kExitOk;
    }
    return std::nullopt;
}

int reportError(const Error& error)
{
    err() << "strippilot-cli: error: " << error.toString() << '\n';
    err().flush();
    return kExitFailure;
}

int reportUsage(const QString& command, const QString& message)
{
    err() << "strippilot-cli " << command << ": " << message << '\n'
          << "Run 'strippilot-cli " << command << " --help' for the options.\n";
    err().flush();
    return kExitUsage;
}

Expected<std::optional<int>> optionalEpsg(const QCommandLineParser& parser)
{
    if (!parser.isSet(QStringLiteral("crs")))
        return std::optional<int>{};
    auto parsed = parseEpsg(parser.value(QStringLiteral("crs")));
    if (!parsed)
        return std::unexpected(parsed.error());
    return std::optional<int>{*parsed};
}

void addPathStyleOption(QCommandLineParser& parser, const QString& help)
{
    parser.addOption({QStringLiteral("path-style"), help, QStringLiteral("STYLE")});
}

Expected<std::optional<PathStyle>> readPathStyle(const QCommandLineParser& parser)
{
    if (!parser.isSet(QStringLiteral("path-style")))
        return std::optional<PathStyle>{};
    const QString text = parser.value(QStringLiteral("path-style"));
    if (auto style = pathStyleFromString(text.trimmed()))
        return std::optional<PathStyle>{*style};
    return fail(Error::Kind::Parse,
                QStringLiteral("--path-style expects one of %1, got '%2'").arg(pathStyleNames(), text));
}

void addRouteOptions(QCommandLineParser& parser)
{
    parser.addOption({QStringLiteral("anchor-order"),
                      QStringLiteral("How anchors form rows: geometry (the default: each row's start paired with its\n"
                                     "end from the anchors' positions and names, in any survey order) or driving\n"
                                     "(consecutive pairs in driving order, driven as listed)."),
                      QStringLiteral("ORDER")});
    parser.addOption({QStringLiteral("row-order"),
                      QStringLiteral("The order the rows are driven in: auto (the default: the quickest order whose\n"
                                     "turns all fit the headland), serpentine, skip:K (turn into row i + K + 1 and\n"
                                     "come back later) or survey (as listed); docs/row-order.md."),
                      QStringLiteral("ORDER")});
    parser.addOption({QStringLiteral("no-reverse"),
                      QStringLiteral("The robot may not drive backwards: no K-turns (three- or five-point turns).")});
}

Expected<void> applyRouteOptions(const QCommandLineParser& parser, MissionSettings& settings)
{
    if (parser.isSet(QStringLiteral("anchor-order"))) {
        const QString text = parser.value(QStringLiteral("anchor-order"));
        const auto order = anchorOrderFromString(text.trimmed());
        if (!order)
            return fail(Error::Kind::Parse,
                        QStringLiteral("--anchor-order expects geometry or driving, got '%1'").arg(text));
        settings.anchorOrder = *order;
        if (*order == AnchorOrder::Driving)
            settings.rowOrder = RowOrder{RowOrder::Kind::Survey, 1};
    }
    if (parser.isSet(QStringLiteral("row-order"))) {
        const QString text = parser.value(QStringLiteral("row-order"));
        const auto order = rowOrderFromString(text.trimmed());
        if (!order)
            return fail(Error::Kind::Parse,
                        QStringLiteral("--row-order expects one of %1, got '%2'").arg(rowOrderNames(), text));
        settings.rowOrder = *order;
    }
    if (parser.isSet(QStringLiteral("no-reverse")))
        settings.vehicle.canReverse = false;
    return {};
}

Expected<double> parseNumber(const QString& option, const QString& text, const QString& unit)
{
    bool ok = false;
    const double v = text.trimmed().toDouble(&ok);
    if (!ok || !std::isfinite(v))
        return fail(Error::Kind::Parse,
                    QStringLiteral("--%1 expects a number%2, got '%3'")
                        .arg(option, unit.isEmpty() ? QString() : QStringLiteral(" (%1)").arg(unit), text));
    return v;
}

Expected<std::vector<double>> parseNumberList(const QString& option, const QString& text, const QString& unit)
{
    std::vector<double> values;
    const QStringList parts = text.split(u',');
    for (const QString& part : parts) {
        bool ok = false;
        const double v = part.trimmed().toDouble(&ok);
        if (!ok || !std::isfinite(v))
            return fail(Error::Kind::Parse,
                        QStringLiteral("--%1 expects comma-separated numbers (%2), but '%3' is not a number")
                            .arg(option, unit, part));
        values.push_back(v);
    }
    return values;
}

Expected<Eigen::Vector2d> parseVec2(const QString& option, const QString& text, const QString& unit)
{
    auto values = parseNumberList(option, text, unit);
    if (!values)
        return std::unexpected(values.error());
    if (values->size() != 2)
        return fail(Error::Kind::Parse,
                    QStringLiteral("--%1 expects two numbers X,Y (%2), got '%3'").arg(option, unit, text));
    return Eigen::Vector2d((*values)[0], (*values)[1]);
}

Expected<long long> parseWholeNumber(const QCommandLineParser& parser, const QString& name, long long lo, long long hi)
{
    bool ok = false;
    const long long v = parser.value(name).toLongLong(&ok);
    if (!ok || v < lo || v > hi)
        return fail(Error::Kind::Invalid, QStringLiteral("--%1 must be a whole number from %2 to %3, not '%4'.")
                                              .arg(name)
                                              .arg(lo)
                                              .arg(hi)
                                              .arg(parser.value(name)));
    return v;
}

void printJson(const QJsonObject& json)
{
    out() << QJsonDocument(json).toJson(QJsonDocument::Indented);
    out().flush();
}

void printLine(const QString& line)
{
    out() << line << '\n';
    out().flush();
}

void printWarning(const QString& line)
{
    err() << "strippilot-cli: warning: " << line << '\n';
    err().flush();
}

void printProgress(const QString& line)
{
    err() << "strippilot-cli: " << line << '\n';
    err().flush();
}

}  // namespace sp::cli
