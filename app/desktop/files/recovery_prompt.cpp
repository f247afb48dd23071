#include "recovery_prompt.h"

#include "autosave.h"
#include "mission_document.h"

#include <QCoreApplication>
#include <QLocale>
#include <QMessageBox>
#include <QPushButton>

namespace sp {

namespace {

QString tr(const char* text) { return QCoreApplication::translate("sp::Recovery", text); }

}  // namespace

bool offerRecovery(MissionDocument& doc, QWidget* parent, const QString& dir)
{
    for (const RecoveryCandidate& c : Autosave::findOrphans(dir)) {
        QMessageBox box(QMessageBox::Question, tr("Recover unsaved changes?"),
                        tr("StripPilot did not close properly. It had autosaved unsaved changes at %1.")
                            .arg(QLocale().toString(c.savedAt, QLocale::ShortFormat)),
                        QMessageBox::NoButton, parent);
        box.setInformativeText(c.originalPath.isEmpty()
                                   ? tr("The mission had not been saved to a file yet.")
                                   : tr("The mission belongs to %1.").arg(c.originalPath));
        QPushButton* recover = box.addButton(tr("Recover"), QMessageBox::AcceptRole);
        QPushButton* discard = box.addButton(tr("Discard"), QMessageBox::DestructiveRole);
        box.addButton(tr("Later"), QMessageBox::RejectRole);
        box.setDefaultButton(recover);
        box.setObjectName(QStringLiteral("recoveryPrompt"));
        box.exec();
        if (box.clickedButton() == discard) {
            Autosave::remove(c);
            continue;
        }
        if (box.clickedButton() != recover)
            continue;
        if (auto ok = doc.recover(c.recoveryPath, c.originalPath); !ok) {
            QMessageBox::warning(parent, tr("Recovery failed"),
                                 tr("The recovery file could not be opened and was kept:\n%1").arg(ok.error().toString()));
            continue;
        }
        Autosave::remove(c);
        return true;
    }
    return false;
}

}  // namespace sp
