#pragma once

// The Help menu's parts (issue 11, "What a desktop tool has"): the manual (docs/ bundled as a
// resource, shown as HTML in a help window), F1 on a widget opening its section, About StripPilot
// with the version, the commit and the libraries' licences, and "Report a problem", which puts
// what a bug report needs on the clipboard.

#include <QDialog>
#include <QString>
#include <QStringList>

class QTextBrowser;
class QWidget;

namespace sp::help {

/// The manual's entry page in the resource (docs/desktop-app.md) and the other pages beside it.
inline constexpr const char* kManualUrl = "qrc:/manual/desktop-app.md";

/// Marks `widget` as documented by the manual's section headed `heading` (its text, e.g. "The
/// check report"); F1 on it or on a widget inside it opens that section.
void setSection(QWidget* widget, const QString& heading);
/// The section of `widget` or of its nearest parent that has one; empty if none.
[[nodiscard]] QString sectionOf(const QWidget* widget);

/// A window showing the manual, opened at a section.
class HelpWindow : public QDialog {
    Q_OBJECT

public:
    explicit HelpWindow(QWidget* parent = nullptr);
    /// Shows the manual and scrolls to the heading `heading` (the entry page's top if empty or
    /// not found). Returns false if the heading was not found.
    bool showSection(const QString& heading);
    [[nodiscard]] QTextBrowser* browser() const { return browser_; }

private:
    void fitImages();
    QTextBrowser* browser_;
};

/// Version, commit, Qt, PROJ and GDAL versions, and the licences of the libraries StripPilot links,
/// as rich text for the About box.
[[nodiscard]] QString aboutText();

/// What a bug report needs, as plain text: StripPilot's version and commit, Qt's version, the
/// platform (OS, kernel, Qt platform plugin, screen), the language, and the last log lines.
[[nodiscard]] QString problemReport(const QStringList& logLines);

/// Keeps the last messages of Qt's message handler (qDebug, qWarning, ...), and anything
/// added with append(), for problemReport. installLogCapture() chains to the handler before it.
void installLogCapture();
void appendLog(const QString& line);
[[nodiscard]] QStringList recentLog(int lines = 50);

}  // namespace sp::help
