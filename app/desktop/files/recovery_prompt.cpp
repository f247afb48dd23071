#include "recovery_prompt.h"

#include "autosave.h"
#include "mission_document.h"

#include <QCoreApplication>
#include <QLocale>
#include <QMessageBox>
#include <QPushButton>

namespace sp {

bool offerRecovery(MissionDocument& doc, QWidget* parent, const QString& dir)
{
    for (const RecoveryCandidate& c : Autosave::findOrphans(dir)) {
        QMessageBox box(QMessageBox::Question, QCoreApplication::translate("sp::Recovery", "Recover unsaved changes?"),
                        QCoreApplication::translate("sp::Recovery", "StripPilot did not close properly. It had autosaved unsaved changes at %1.")
                            .arg(QLocale().toString(c.savedAt, QLocale::ShortFormat)),
                        QMessageBox::NoButton, parent);
        box.setInformativeText(c.originalPath.isEmpty()
                                   ? QCoreApplication::translate("sp::Recovery", "The mission had not been saved to a file yet.")
                                   : QCoreApplication::translate("sp::Recovery", "The mission belongs to %1.").arg(c.originalPath));
        QPushButton* recover = box.addButton(QCoreApplication::translate("sp::Recovery", "Recover"), QMessageBox::AcceptRole);
        QPushButton* discard = box.addButton(QCoreApplication::translate("sp::Recovery", "Discard"), QMessageBox::DestructiveRole);
        box.addButton(QCoreApplication::translate("sp::Recovery", "Later"), QMessageBox::RejectRole);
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
            QMessageBox::warning(parent, QCoreApplication::translate("sp::Recovery", "Recovery failed"),
                                 QCoreApplication::translate("sp::Recovery", "The recovery file could not be opened and was kept:\n%1").arg(ok.error().toString()));
            continue;
        }
        Autosave::remove(c);
        return true;
    }
    return false;
}

}  // namespace sp
