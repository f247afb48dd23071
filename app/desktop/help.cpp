#include "help.h"

#include "geo/anchor_import.h"
#include "geo/crs.h"

#include <QApplication>
#include <QDateTime>
#include <QGuiApplication>
#include <QLocale>
#include <QMutex>
#include <QMutexLocker>
#include <QScreen>
#include <QScrollBar>
#include <QSysInfo>
#include <QTextBlock>
#include <QTextBrowser>
#include <QTextCursor>
#include <QTextDocument>
#include <QTextFragment>
#include <QTextImageFormat>
#include <QImage>
#include <QUrl>
#include <QVBoxLayout>
#include <QVariant>

#include <Eigen/Core>

#include <algorithm>
#include <deque>

#ifndef STRIPPILOT_VERSION
#define STRIPPILOT_VERSION "unknown"
#endif
#ifndef STRIPPILOT_COMMIT
#define STRIPPILOT_COMMIT "unknown"
#endif

namespace sp::help {

namespace {

constexpr const char* kSectionProperty = "strippilotHelpSection";
constexpr std::size_t kLogLines = 200;

QMutex logMutex;
std::deque<QString> logLines;
QtMessageHandler previousHandler = nullptr;

void captureMessage(QtMsgType type, const QMessageLogContext& context, const QString& message)
{
    static const char* const kinds[] = {"debug", "warning", "critical", "fatal", "info"};
    const char* kind = type >= 0 && type <= 4 ? kinds[type] : "message";
    appendLog(QStringLiteral("%1 %2").arg(QLatin1String(kind), message));
    if (previousHandler)
        previousHandler(type, context, message);
}

}  // namespace

void setSection(QWidget* widget, const QString& heading)
{
    widget->setProperty(kSectionProperty, heading);
}

QString sectionOf(const QWidget* widget)
{
    for (const QWidget* w = widget; w; w = w->parentWidget()) {
        const QString s = w->property(kSectionProperty).toString();
        if (!s.isEmpty())
            return s;
    }
    return {};
}

HelpWindow::HelpWindow(QWidget* parent) : QDialog(parent), browser_(new QTextBrowser(this))
{
    setWindowTitle(tr("StripPilot manual"));
    setObjectName(QStringLiteral("helpWindow"));
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    browser_->setOpenExternalLinks(true);
    browser_->setSearchPaths({QStringLiteral(":/manual")});
    layout->addWidget(browser_);
    resize(900, 700);
}

bool HelpWindow::showSection(const QString& heading)
{
    const QUrl manual(QString::fromLatin1(kManualUrl));
    if (browser_->source() != manual) {
        browser_->setSource(manual, QTextDocument::MarkdownResource);
        fitImages();
    }
    show();
    raise();
    activateWindow();
    QTextCursor top(browser_->document());
    browser_->setTextCursor(top);
    if (heading.isEmpty())
        return true;
    // The heading's block: its text is the heading (Markdown's "### The check report").
    for (QTextBlock b = browser_->document()->begin(); b.isValid(); b = b.next()) {
        if (b.blockFormat().headingLevel() > 0 && b.text().trimmed().startsWith(heading)) {
            QTextCursor at(b);
            browser_->setTextCursor(at);
            // Scroll the heading to the top, not just into view.
            browser_->verticalScrollBar()->setValue(browser_->verticalScrollBar()->maximum());
            browser_->ensureCursorVisible();
            return true;
        }
    }
    return false;
}

void HelpWindow::fitImages()
{
    // Markdown cannot size an image; a 1600 px screenshot in a 900 px window would run off its
    // side. Each image is drawn at most kMaxImageWidthPx wide (its height follows), click-free.
    constexpr double kMaxImageWidthPx = 420.0;
    QTextDocument* doc = browser_->document();
    for (QTextBlock b = doc->begin(); b.isValid(); b = b.next()) {
        for (auto it = b.begin(); !it.atEnd(); ++it) {
            const QTextFragment fragment = it.fragment();
            if (!fragment.isValid() || !fragment.charFormat().isImageFormat())
                continue;
            QTextImageFormat image = fragment.charFormat().toImageFormat();
            const QImage pixels = doc->resource(QTextDocument::ImageResource, QUrl(image.name())).value<QImage>();
            if (pixels.isNull() || pixels.width() <= kMaxImageWidthPx)
                continue;
            image.setWidth(kMaxImageWidthPx);
            image.setHeight(kMaxImageWidthPx * pixels.height() / pixels.width());
            QTextCursor c(doc);
            c.setPosition(fragment.position());
            c.setPosition(fragment.position() + fragment.length(), QTextCursor::KeepAnchor);
            c.setCharFormat(image);
        }
    }
}

QString aboutText()
{
    struct Library {
        const char* name;
        QString version;
        const char* licence;
    };
    const Library libraries[] = {
        {"Qt", QString::fromLatin1(qVersion()), "LGPL-3.0"},
        {"PROJ", projVersion(), "MIT"},
        {"GDAL/OGR", gdalVersion(), "MIT"},
        {"Eigen", QStringLiteral("%1.%2.%3").arg(EIGEN_WORLD_VERSION).arg(EIGEN_MAJOR_VERSION).arg(EIGEN_MINOR_VERSION),
         "MPL-2.0"},
        {"QCustomPlot", QString(), "GPL-3.0"},
        {"Boost.Geometry", QString(), "BSL-1.0"},
    };
    QString rows;
    for (const Library& l : libraries)
        rows += QStringLiteral("<tr><td>%1</td><td>%2</td><td>%3</td></tr>")
                    .arg(QLatin1String(l.name), l.version.toHtmlEscaped(), QLatin1String(l.licence));
    return QCoreApplication::translate("sp::Help",
                                       "<h3>StripPilot %1</h3>"
                                       "<p>Mission planner for a four-wheel-steered strip-farming robot.</p>"
                                       "<p>Version %1, commit %2.</p>"
                                       "<p>StripPilot uses these libraries, under their licences:</p>")
               .arg(QStringLiteral(STRIPPILOT_VERSION), QStringLiteral(STRIPPILOT_COMMIT))
           + QStringLiteral("<table cellpadding='3'><tr><th align='left'>%1</th><th align='left'>%2</th>"
                            "<th align='left'>%3</th></tr>%4</table>")
                 .arg(QCoreApplication::translate("sp::Help", "Library"), QCoreApplication::translate("sp::Help", "Version"),
                      QCoreApplication::translate("sp::Help", "Licence"), rows);
}

QString problemReport(const QStringList& lines)
{
    QStringList out;
    out << QStringLiteral("StripPilot %1 (commit %2)").arg(QStringLiteral(STRIPPILOT_VERSION), QStringLiteral(STRIPPILOT_COMMIT));
    out << QStringLiteral("Qt %1 (built with %2), PROJ %3, GDAL %4")
               .arg(QString::fromLatin1(qVersion()), QStringLiteral(QT_VERSION_STR), projVersion(), gdalVersion());
    out << QStringLiteral("Platform: %1, kernel %2 %3, %4, Qt platform plugin \"%5\"")
               .arg(QSysInfo::prettyProductName(), QSysInfo::kernelType(), QSysInfo::kernelVersion(),
                    QSysInfo::currentCpuArchitecture(), QGuiApplication::platformName());
    if (const QScreen* s = QGuiApplication::primaryScreen())
        out << QStringLiteral("Screen: %1 x %2 px available, device pixel ratio %3")
                   .arg(s->availableGeometry().width())
                   .arg(s->availableGeometry().height())
                   .arg(s->devicePixelRatio());
    out << QStringLiteral("Language: %1, locale %2").arg(QLocale().uiLanguages().value(0), QLocale::system().name());
    out << QStringLiteral("Time: %1").arg(QDateTime::currentDateTimeUtc().toString(Qt::ISODate));
    out << QString() << QStringLiteral("Last log lines (%1):").arg(lines.size());
    out << lines;
    return out.join(u'\n');
}

void installLogCapture()
{
    previousHandler = qInstallMessageHandler(captureMessage);
}

void appendLog(const QString& line)
{
    const QMutexLocker lock(&logMutex);
    logLines.push_back(QStringLiteral("%1 %2").arg(QTime::currentTime().toString(QStringLiteral("HH:mm:ss.zzz")), line));
    while (logLines.size() > kLogLines)
        logLines.pop_front();
}

QStringList recentLog(int lines)
{
    const QMutexLocker lock(&logMutex);
    QStringList out;
    const std::size_t n = std::min<std::size_t>(logLines.size(), static_cast<std::size_t>(std::max(0, lines)));
    for (std::size_t i = logLines.size() - n; i < logLines.size(); ++i)
        out << logLines[i];
    return out;
}

}  // namespace sp::help
