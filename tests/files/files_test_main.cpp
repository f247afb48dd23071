// The export dialog is a widget: these tests need a QApplication, on the offscreen platform unless
// the caller chose one. QStandardPaths test mode keeps QSettings and the recovery folder away from
// the user's own.
#include <QApplication>
#include <QStandardPaths>

#include <gtest/gtest.h>

int main(int argc, char** argv)
{
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    QStandardPaths::setTestModeEnabled(true);
    QApplication app(argc, argv);
    QCoreApplication::setOrganizationName(QStringLiteral("StripPilotTest"));
    QCoreApplication::setApplicationName(QStringLiteral("files_tests"));
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}
