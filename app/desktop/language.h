#pragma once

#include <QList>
#include <QString>

#include <functional>

class QApplication;
class QMenu;
class QWidget;

namespace sp {

/// A language of the user interface: its code ("en", "zh_TW"), as used in strippilot_<code>.qm
/// and in QSettings, and its name written in that language, so that anyone can find their own.
struct UiLanguage {
    QString code;
    QString nativeName;
};

/// The languages the interface speaks, English (the source language) first.
[[nodiscard]] QList<UiLanguage> availableLanguages();

/// The choice saved by the language menu (QSettings "ui/language"), or empty if none was made.
[[nodiscard]] QString savedLanguage();
void saveLanguage(const QString& code);

/// The language to start in: `requested` (the command line's --lang) if given, else the saved
/// choice, else the system locale's (e.g. "zh_TW").
[[nodiscard]] QString startupLanguage(const QString& requested = {});

/// Installs strippilot_<lang>.qm, looked up in the resources (:/i18n), next to the executable, in
/// its translations/ folder and in ../share/strippilot/translations, and Qt's own qtbase_<lang>.qm
/// for the standard dialogs. English ("en", "en_*", "C") is the source language: its file holds
/// only the plural forms, and English is available even without it. Returns false when no
/// translation for `lang` was found (the interface then stays in English, which is not an error).
bool installTranslation(QApplication& app, const QString& lang);

/// The language installTranslation() last installed, "en" before any.
[[nodiscard]] QString currentLanguage();

/// A "Language" menu with one checkable entry per available language. Choosing one saves it
/// (QSettings "ui/language") and tells the user, in a message box on `parent`, that it takes effect
/// at the next start; widgets are not re-translated while the app runs. With a restart handler
/// (setLanguageRestartHandler) the box offers "Restart Now", which calls it.
QMenu* createLanguageMenu(QWidget* parent);

/// What "Restart Now" does: the app restarts itself with the open document (restart_session.h).
/// An empty handler removes the offer.
void setLanguageRestartHandler(std::function<void()> handler);

}  // namespace sp
