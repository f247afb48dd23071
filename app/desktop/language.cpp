#include "language.h"

#include <QActionGroup>
#include <QApplication>
#include <QLibraryInfo>
#include <QLocale>
#include <QMenu>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>
#include <QTimer>
#include <QTranslator>

namespace sp {

namespace {

const QString kSettingsKey = QStringLiteral("ui/language");

std::function<void()>& restartHandler()
{
    static std::function<void()> handler;
    return handler;
}

QString& installedLanguage()
{
    static QString lang = QStringLiteral("en");
    return lang;
}

bool isEnglish(const QString& lang)
{
    return lang == QLatin1String("C") || lang == QLatin1String("en") || lang.startsWith(QLatin1String("en_"));
}

}  // namespace

QList<UiLanguage> availableLanguages()
{
    return {{QStringLiteral("en"), QStringLiteral("English")},
            {QStringLiteral("zh_TW"), QStringLiteral("繁體中文")}};
}

QString savedLanguage()
{
    return QSettings().value(kSettingsKey).toString();
}

void saveLanguage(const QString& code)
{
    QSettings().setValue(kSettingsKey, code);
}

QString startupLanguage(const QString& requested)
{
    if (!requested.isEmpty())
        return requested;
    if (const QString saved = savedLanguage(); !saved.isEmpty())
        return saved;
    return QLocale::system().name();
}

bool installTranslation(QApplication& app, const QString& lang)
{
    // English is the source text; its file holds only the plural forms ("1 error", "2 errors").
    const bool english = isEnglish(lang);
    const QString code = english ? QStringLiteral("en") : lang;
    auto* translator = new QTranslator(&app);
    const QString exeDir = QCoreApplication::applicationDirPath();
    for (const QString& dir : {QStringLiteral(":/i18n"), exeDir, exeDir + QStringLiteral("/translations"),
                               exeDir + QStringLiteral("/../share/strippilot/translations")}) {
        if (translator->load(QStringLiteral("strippilot_") + code, dir)) {
            app.installTranslator(translator);
            if (!english) {
                auto* qt = new QTranslator(&app);
                if (qt->load(QStringLiteral("qtbase_") + code, QLibraryInfo::path(QLibraryInfo::TranslationsPath)))
                    app.installTranslator(qt);
                else
                    delete qt;
            }
            installedLanguage() = code;
            return true;
        }
    }
    delete translator;
    if (english)
        installedLanguage() = code;
    return english;
}

QString currentLanguage()
{
    return installedLanguage();
}

void setLanguageRestartHandler(std::function<void()> handler)
{
    restartHandler() = std::move(handler);
}

QMenu* createLanguageMenu(QWidget* parent)
{
    auto* menu = new QMenu(QCoreApplication::translate("sp::Language", "&Language"), parent);
    menu->setObjectName(QStringLiteral("languageMenu"));
    menu->setToolTipsVisible(true);
    auto* group = new QActionGroup(menu);
    group->setExclusive(true);
    const QString saved = savedLanguage();
    const QString chosen = saved.isEmpty() ? currentLanguage() : saved;
    for (const UiLanguage& l : availableLanguages()) {
        QAction* action = menu->addAction(l.nativeName);
        action->setData(l.code);
        action->setCheckable(true);
        action->setChecked(l.code == chosen);
        action->setStatusTip(QCoreApplication::translate("sp::Language", "Use %1 for the interface from the next start")
                                 .arg(l.nativeName));
        group->addAction(action);
        QObject::connect(action, &QAction::triggered, menu, [parent, l] {
            if (savedLanguage() == l.code)
                return;
            saveLanguage(l.code);
            // Non-modal, so that the choice is saved and the menu closes at once.
            auto* box = new QMessageBox(
                QMessageBox::Information, QCoreApplication::translate("sp::Language", "Language"),
                QCoreApplication::translate("sp::Language",
                                            "The interface will be in %1 from the next start of StripPilot.")
                    .arg(l.nativeName),
                QMessageBox::NoButton, parent);
            box->setObjectName(QStringLiteral("languageChangedBox"));
            box->setAttribute(Qt::WA_DeleteOnClose);
            if (restartHandler()) {
                box->setInformativeText(QCoreApplication::translate(
                    "sp::Language", "Restart now to switch at once; the open mission, saved or not, comes along."));
                QPushButton* now =
                    box->addButton(QCoreApplication::translate("sp::Language", "&Restart Now"), QMessageBox::AcceptRole);
                now->setObjectName(QStringLiteral("restartNowButton"));
                box->addButton(QCoreApplication::translate("sp::Language", "&Later"), QMessageBox::RejectRole);
                box->setDefaultButton(now);
                QObject::connect(box, &QMessageBox::buttonClicked, box, [now](QAbstractButton* clicked) {
                    if (clicked == now && restartHandler())
                        // Queued: the box finishes closing before the app goes away.
                        QTimer::singleShot(0, qApp, [] {
                            if (restartHandler())
                                restartHandler()();
                        });
                });
            } else {
                box->addButton(QMessageBox::Ok);
            }
            box->open();
        });
    }
    return menu;
}

}  // namespace sp
