// The translations: the embedded .qm files, the .ts sources' completeness and wording, the
// path-check findings in Chinese, and the language choice.
#include "language.h"
#include "mission/demo.h"
#include "mission/mission.h"

#include <QAction>
#include <QAbstractButton>
#include <QApplication>
#include <QFile>
#include <QMenu>
#include <QMessageBox>
#include <QRegularExpression>
#include <QSettings>
#include <QTranslator>
#include <QWidget>
#include <QXmlStreamReader>

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

namespace sp {
namespace {

const QString kTsDir = QStringLiteral(STRIPPILOT_SOURCE_DIR "/translations/");

struct TsMessage {
    QString context;
    QString source;
    QStringList translations;  // one, or one per plural form
    QString type;              // "unfinished", "vanished", "obsolete" or empty when finished
    bool numerus = false;
};

std::vector<TsMessage> readTs(const QString& fileName)
{
    std::vector<TsMessage> messages;
    QFile file(kTsDir + fileName);
    if (!file.open(QIODevice::ReadOnly)) {
        ADD_FAILURE() << "cannot open " << file.fileName().toStdString();
        return messages;
    }
    QXmlStreamReader xml(&file);
    QString context;
    TsMessage m;
    while (!xml.atEnd()) {
        xml.readNext();
        if (!xml.isStartElement())
            continue;
        const auto name = xml.name();
        if (name == QLatin1String("context")) {
            context.clear();
        } else if (name == QLatin1String("name")) {
            context = xml.readElementText();
        } else if (name == QLatin1String("message")) {
            m = TsMessage{context, {}, {}, {}, xml.attributes().value(QLatin1String("numerus")) == QLatin1String("yes")};
        } else if (name == QLatin1String("source")) {
            m.source = xml.readElementText();
        } else if (name == QLatin1String("translation")) {
            m.type = xml.attributes().value(QLatin1String("type")).toString();
            if (m.numerus) {
                while (xml.readNextStartElement())
                    m.translations << xml.readElementText();
            } else {
                m.translations << xml.readElementText();
            }
            messages.push_back(m);
        }
    }
    EXPECT_FALSE(xml.hasError()) << fileName.toStdString() << ": " << xml.errorString().toStdString();
    return messages;
}

std::string describe(const TsMessage& m, const QString& t = {})
{
    return (m.context + QStringLiteral(": \"") + m.source + QStringLiteral("\" -> \"") + t + QStringLiteral("\""))
        .toStdString();
}

// The placeholders %1..%9 and %n, sorted, each as often as it occurs.
std::string placeholders(const QString& text)
{
    static const QRegularExpression re(QStringLiteral("%[1-9n]"));
    QStringList found;
    for (auto it = re.globalMatch(text); it.hasNext();)
        found << it.next().captured();
    found.sort();
    return found.join(QLatin1Char(' ')).toStdString();
}

// Rich-text tags, sorted: a translation keeps the source's markup.
std::string tags(const QString& text)
{
    static const QRegularExpression re(QStringLiteral("</?([a-zA-Z]+)"));
    QStringList found;
    for (auto it = re.globalMatch(text); it.hasNext();)
        found << it.next().captured();
    found.sort();
    return found.join(QLatin1Char(' ')).toStdString();
}

// Removes what installTranslation() installed, so that every test starts in English.
class I18n : public ::testing::Test {
protected:
    void SetUp() override { removeTranslators(); }
    void TearDown() override
    {
        removeTranslators();
        QSettings().remove(QStringLiteral("ui/language"));
    }
    static void removeTranslators()
    {
        for (QTranslator* t : qApp->findChildren<QTranslator*>()) {
            QCoreApplication::removeTranslator(t);
            delete t;
        }
    }
};

TEST_F(I18n, compiledTranslationsAreEmbeddedUnderI18n)
{
    EXPECT_TRUE(QFile::exists(QStringLiteral(":/i18n/strippilot_zh_TW.qm")));
    EXPECT_TRUE(QFile::exists(QStringLiteral(":/i18n/strippilot_en.qm")));
    QTranslator zh;
    ASSERT_TRUE(zh.load(QStringLiteral("strippilot_zh_TW"), QStringLiteral(":/i18n")));
    EXPECT_FALSE(zh.isEmpty());
    EXPECT_EQ(zh.language(), QStringLiteral("zh_TW"));
}

TEST_F(I18n, knownStringsTranslate)
{
    QTranslator zh;
    ASSERT_TRUE(zh.load(QStringLiteral("strippilot_zh_TW"), QStringLiteral(":/i18n")));
    EXPECT_EQ(zh.translate("sp::MainWindow", "&File"), QStringLiteral("檔案(&F)"));
    EXPECT_EQ(zh.translate("sp::MapView", "Beds"), QStringLiteral("畦"));
    EXPECT_EQ(zh.translate("sp::MapView", "Furrows"), QStringLiteral("溝"));
    EXPECT_EQ(zh.translate("sp::MapView", "U-turn"), QStringLiteral("迴轉"));
    EXPECT_EQ(zh.translate("sp::PathCheck", "row %1's bed"), QStringLiteral("第 %1 行的畦"));
    EXPECT_EQ(zh.translate("sp::Language", "Language"), QStringLiteral("語言"));
    // Not in the catalogue: the caller falls back to the English source.
    EXPECT_TRUE(zh.translate("sp::MainWindow", "no such text").isEmpty());
}

TEST_F(I18n, englishPluralFormsReadNaturally)
{
    ASSERT_TRUE(installTranslation(*qApp, QStringLiteral("en")));
    EXPECT_EQ(currentLanguage(), QStringLiteral("en"));
    const char* failed = "The path checks failed: %n error(s)";
    EXPECT_EQ(QCoreApplication::translate("sp::ExportDialog", failed, nullptr, 1),
              QStringLiteral("The path checks failed: 1 error"));
    EXPECT_EQ(QCoreApplication::translate("sp::ExportDialog", failed, nullptr, 3),
              QStringLiteral("The path checks failed: 3 errors"));
}

// The demo's global spline puts two wheels onto the beds at the row ends (an error finding): with
// the Chinese translator the finding reads in Chinese, and without it in the CLI's English.
TEST_F(I18n, pathCheckFindingsFollowTheInstalledLanguage)
{
    auto anchors = demoAnchors();
    auto settings = demoSettings();
    ASSERT_TRUE(anchors && settings);
    auto english = buildMission(*anchors, *settings);
    ASSERT_TRUE(english);
    const auto wheelOnBed = [](const Mission& m) {
        for (const PathFinding& f : m.report.findings)
            if (f.kind == PathFinding::Kind::WheelOnBed)
                return f.message;
        return QString();
    };
    const QString en = wheelOnBed(*english);
    ASSERT_FALSE(en.isEmpty()) << "the demo no longer puts a wheel on a bed; pick another finding";
    EXPECT_TRUE(en.startsWith(QStringLiteral("The front-"))) << en.toStdString();

    ASSERT_TRUE(installTranslation(*qApp, QStringLiteral("zh_TW")));
    EXPECT_EQ(currentLanguage(), QStringLiteral("zh_TW"));
    auto chinese = buildMission(*anchors, *settings);
    ASSERT_TRUE(chinese);
    const QString zh = wheelOnBed(*chinese);
    EXPECT_TRUE(zh.contains(QStringLiteral("車輪壓上畦"))) << zh.toStdString();
    EXPECT_TRUE(zh.startsWith(QStringLiteral("左前")) || zh.startsWith(QStringLiteral("右前"))) << zh.toStdString();
    EXPECT_FALSE(zh.contains(QStringLiteral("wheel"))) << zh.toStdString();
    // The numbers and units are the same in both.
    static const QRegularExpression number(QStringLiteral("-?\\d+\\.\\d+ (?:m|s|cm)\\b"));
    QStringList enNumbers, zhNumbers;
    for (auto it = number.globalMatch(en); it.hasNext();)
        enNumbers << it.next().captured();
    for (auto it = number.globalMatch(zh); it.hasNext();)
        zhNumbers << it.next().captured();
    enNumbers.sort();
    zhNumbers.sort();
    EXPECT_FALSE(enNumbers.isEmpty());
    EXPECT_EQ(enNumbers, zhNumbers);
}

TEST_F(I18n, unknownLanguageStaysEnglish)
{
    EXPECT_FALSE(installTranslation(*qApp, QStringLiteral("xx_YY")));
    EXPECT_TRUE(qApp->findChildren<QTranslator*>().isEmpty());
    EXPECT_EQ(QCoreApplication::translate("sp::MainWindow", "&File"), QStringLiteral("&File"));
}

TEST_F(I18n, everyMessageIsFinished)
{
    for (const QString& file : {QStringLiteral("strippilot_zh_TW.ts"), QStringLiteral("strippilot_en.ts")}) {
        const auto messages = readTs(file);
        EXPECT_FALSE(messages.empty()) << file.toStdString();
        for (const TsMessage& m : messages) {
            EXPECT_TRUE(m.type.isEmpty()) << file.toStdString() << " " << m.type.toStdString() << ": "
                                          << describe(m);
            EXPECT_FALSE(m.translations.isEmpty()) << describe(m);
            for (const QString& t : m.translations)
                EXPECT_FALSE(t.trimmed().isEmpty() && !m.source.trimmed().isEmpty()) << describe(m, t);
        }
    }
}

TEST_F(I18n, theScanCoversTheAppWidgetsAndCoreMessages)
{
    QStringList contexts;
    for (const TsMessage& m : readTs(QStringLiteral("strippilot_zh_TW.ts")))
        if (!contexts.contains(m.context))
            contexts << m.context;
    for (const char* c : {"main", "sp::MainWindow", "sp::MapView", "sp::AnchorTableDock", "sp::ParameterDock",
                          "sp::CheckReportDock", "sp::commands", "sp::PathCheck", "sp::Language"})
        EXPECT_TRUE(contexts.contains(QString::fromLatin1(c))) << c;
}

TEST_F(I18n, tradeTermsAreUsedConsistently)
{
    struct Term {
        QRegularExpression english;
        QString chinese;
    };
    const std::vector<Term> terms = {
        {QRegularExpression(QStringLiteral("\\bbeds?\\b"), QRegularExpression::CaseInsensitiveOption), QStringLiteral("畦")},
        {QRegularExpression(QStringLiteral("\\bfurrows?\\b"), QRegularExpression::CaseInsensitiveOption), QStringLiteral("溝")},
        {QRegularExpression(QStringLiteral("\\bU-turns?\\b"), QRegularExpression::CaseInsensitiveOption), QStringLiteral("迴轉")},
        {QRegularExpression(QStringLiteral("\\bheadland\\b"), QRegularExpression::CaseInsensitiveOption), QStringLiteral("田頭")},
        {QRegularExpression(QStringLiteral("\\banchors?\\b"), QRegularExpression::CaseInsensitiveOption), QStringLiteral("測量點")},
    };
    int checked = 0;
    for (const TsMessage& m : readTs(QStringLiteral("strippilot_zh_TW.ts"))) {
        for (const QString& t : m.translations) {
            for (const Term& term : terms) {
                if (m.source.contains(term.english)) {
                    ++checked;
                    EXPECT_TRUE(t.contains(term.chinese)) << "wants " << term.chinese.toStdString() << ": " << describe(m, t);
                }
            }
            // One word for each: the alternatives are not used.
            EXPECT_FALSE(t.contains(QStringLiteral("地頭"))) << describe(m, t);
            EXPECT_FALSE(t.contains(QStringLiteral("錨點"))) << describe(m, t);
        }
    }
    EXPECT_GT(checked, 30);
}

TEST_F(I18n, placeholdersMarkupAndMnemonicsAreKept)
{
    static const QRegularExpression mnemonic(QStringLiteral("&(?!&|nbsp;)[^\\s]"));
    for (const QString& file : {QStringLiteral("strippilot_zh_TW.ts"), QStringLiteral("strippilot_en.ts")}) {
        for (const TsMessage& m : readTs(file)) {
            for (const QString& t : m.translations) {
                EXPECT_EQ(placeholders(t), placeholders(m.source)) << describe(m, t);
                EXPECT_EQ(tags(t), tags(m.source)) << describe(m, t);
                EXPECT_EQ(t.contains(mnemonic), m.source.contains(mnemonic)) << describe(m, t);
                EXPECT_EQ(t.endsWith(QLatin1Char('\n')), m.source.endsWith(QLatin1Char('\n'))) << describe(m, t);
            }
        }
    }
}

TEST_F(I18n, languagesAreEnglishAndTraditionalChinese)
{
    const auto languages = availableLanguages();
    ASSERT_EQ(languages.size(), 2);
    EXPECT_EQ(languages[0].code, QStringLiteral("en"));
    EXPECT_EQ(languages[0].nativeName, QStringLiteral("English"));
    EXPECT_EQ(languages[1].code, QStringLiteral("zh_TW"));
    EXPECT_EQ(languages[1].nativeName, QStringLiteral("繁體中文"));
    for (const UiLanguage& l : languages)
        EXPECT_TRUE(l.code == QLatin1String("en") || QFile::exists(QStringLiteral(":/i18n/strippilot_%1.qm").arg(l.code)))
            << l.code.toStdString();
}

TEST_F(I18n, startupLanguagePrefersTheCommandLineThenTheSavedChoice)
{
    QSettings().remove(QStringLiteral("ui/language"));
    EXPECT_TRUE(savedLanguage().isEmpty());
    saveLanguage(QStringLiteral("zh_TW"));
    EXPECT_EQ(QSettings().value(QStringLiteral("ui/language")).toString(), QStringLiteral("zh_TW"));
    EXPECT_EQ(startupLanguage(), QStringLiteral("zh_TW"));
    EXPECT_EQ(startupLanguage(QStringLiteral("en")), QStringLiteral("en"));
}

TEST_F(I18n, languageMenuSavesTheChoiceAndSaysWhenItApplies)
{
    ASSERT_TRUE(installTranslation(*qApp, QStringLiteral("zh_TW")));
    QWidget window;
    QMenu* menu = createLanguageMenu(&window);
    ASSERT_NE(menu, nullptr);
    EXPECT_EQ(menu->parent(), &window);
    EXPECT_EQ(menu->title(), QStringLiteral("語言(&L)"));
    const QList<QAction*> actions = menu->actions();
    ASSERT_EQ(actions.size(), 2);
    EXPECT_EQ(actions[0]->data().toString(), QStringLiteral("en"));
    EXPECT_EQ(actions[1]->data().toString(), QStringLiteral("zh_TW"));
    // Nothing saved yet: the running language is the checked one.
    EXPECT_FALSE(actions[0]->isChecked());
    EXPECT_TRUE(actions[1]->isChecked());

    actions[0]->trigger();
    EXPECT_EQ(savedLanguage(), QStringLiteral("en"));
    EXPECT_TRUE(actions[0]->isChecked());
    EXPECT_FALSE(actions[1]->isChecked());
    auto* box = window.findChild<QMessageBox*>(QStringLiteral("languageChangedBox"));
    ASSERT_NE(box, nullptr);
    EXPECT_EQ(box->text(), QStringLiteral("下次啟動 StripPilot 時，介面會改為「English」。"));
    EXPECT_EQ(box->windowTitle(), QStringLiteral("語言"));
    box->close();
    QCoreApplication::processEvents();
    // The running interface keeps its language until the next start.
    EXPECT_EQ(currentLanguage(), QStringLiteral("zh_TW"));
}

TEST_F(I18n, languageMenuOffersARestartThatCallsTheHandler)
{
    int restarts = 0;
    setLanguageRestartHandler([&restarts] { ++restarts; });
    QWidget window;
    QMenu* menu = createLanguageMenu(&window);
    const QList<QAction*> actions = menu->actions();
    ASSERT_EQ(actions.size(), 2);
    const int pick = savedLanguage() == QStringLiteral("zh_TW") ? 0 : 1;
    actions[pick]->trigger();
    auto* box = window.findChild<QMessageBox*>(QStringLiteral("languageChangedBox"));
    ASSERT_NE(box, nullptr);
    auto* now = box->findChild<QAbstractButton*>(QStringLiteral("restartNowButton"));
    ASSERT_NE(now, nullptr);
    EXPECT_FALSE(box->informativeText().isEmpty());
    EXPECT_EQ(restarts, 0);  // choosing alone does not restart
    now->click();
    QCoreApplication::processEvents();
    EXPECT_EQ(restarts, 1);

    // "Later" leaves the app running; without a handler there is only OK.
    actions[1 - pick]->trigger();
    box = window.findChild<QMessageBox*>(QStringLiteral("languageChangedBox"));
    ASSERT_NE(box, nullptr);
    for (QAbstractButton* b : box->buttons())
        if (box->buttonRole(b) == QMessageBox::RejectRole)
            b->click();
    QCoreApplication::processEvents();
    EXPECT_EQ(restarts, 1);
    setLanguageRestartHandler({});
    QWidget other;
    QMenu* plain = createLanguageMenu(&other);
    plain->actions()[pick]->trigger();
    box = other.findChild<QMessageBox*>(QStringLiteral("languageChangedBox"));
    ASSERT_NE(box, nullptr);
    EXPECT_EQ(box->findChild<QAbstractButton*>(QStringLiteral("restartNowButton")), nullptr);
    EXPECT_EQ(box->buttons().size(), 1);
}

}  // namespace
}  // namespace sp
