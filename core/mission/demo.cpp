#include "mission/demo.h"

#include "geo/anchor_import.h"
#include "mission/mission_file.h"

#include <QCoreApplication>
#include <QFile>
#include <QJsonDocument>
#include <QJsonParseError>

namespace sp {

namespace {

const QString kAnchorsResource = QStringLiteral(":/demo/pingtung-demo-anchors.csv");
const QString kSettingsResource = QStringLiteral(":/demo/pingtung-demo-settings.json");

Expected<QByteArray> readResource(const QString& path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return fail(
            Error::Kind::Io,
            QCoreApplication::translate("sp::MissionFile", "The embedded demo resource is missing from this build."),
            path);
    return f.readAll();
}

}  // namespace

Expected<AnchorSet> demoAnchors()
{
    auto bytes = readResource(kAnchorsResource);
    if (!bytes)
        return std::unexpected(bytes.error());
    return importAnchorsFromBytes(*bytes, QString::fromLatin1(kDemoAnchorsName));
}

Expected<MissionSettings> demoSettings()
{
    auto bytes = readResource(kSettingsResource);
    if (!bytes)
        return std::unexpected(bytes.error());
    QJsonParseError parseError{};
    const QJsonDocument doc = QJsonDocument::fromJson(*bytes, &parseError);
    if (parseError.error != QJsonParseError::NoError || !doc.isObject())
        return fail(Error::Kind::Parse,
                    QCoreApplication::translate("sp::MissionFile", "The embedded demo settings are not a JSON object."),
                    kSettingsResource);
    // The demo reproduces the paper: its spline, its two rows as surveyed in driving order.
    return settingsFromJson(doc.object(), legacyMissionSettings(), kSettingsResource);
}

Expected<Mission> demoMission()
{
    auto anchors = demoAnchors();
    if (!anchors)
        return std::unexpected(anchors.error());
    auto settings = demoSettings();
    if (!settings)
        return std::unexpected(settings.error());
    return buildMission(std::move(*anchors), *settings);
}

}  // namespace sp
