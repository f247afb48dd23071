#include "plan_wait.h"

#include "mission_document.h"

#include <QCoreApplication>
#include <QEventLoop>
#include <QProgressDialog>

namespace sp {

bool waitForCurrentPlan(MissionDocument& doc, QWidget* parent, const QString& what)
{
    if (doc.planIsCurrent())
        return true;
    QProgressDialog progress(QCoreApplication::translate("sp::PlanWait", "Planning the current edits before %1…").arg(what),
                             QCoreApplication::translate("sp::PlanWait", "Cancel"), 0, 0, parent);
    progress.setWindowModality(Qt::WindowModal);
    progress.setMinimumDuration(500);
    progress.setAutoClose(false);
    progress.setAutoReset(false);
    QEventLoop loop;
    QObject::connect(&doc, &MissionDocument::planChanged, &loop, [&] {
        if (doc.planIsCurrent())
            loop.quit();
    });
    QObject::connect(&progress, &QProgressDialog::canceled, &loop, &QEventLoop::quit);
    progress.setValue(0);
    if (!doc.planIsCurrent())
        loop.exec();
    return doc.planIsCurrent();
}

}  // namespace sp
