#include "sim_settings.h"

#include <QCoreApplication>

namespace sp {

QString controllerDisplayName(ControllerKind kind)
{
    switch (kind) {
    case ControllerKind::Bsmc: return QCoreApplication::translate("sp::SimulationView", "BSMC");
    case ControllerKind::FeedForward: return QCoreApplication::translate("sp::SimulationView", "Feed-forward only");
    case ControllerKind::PurePursuit: return QCoreApplication::translate("sp::SimulationView", "Pure pursuit");
    case ControllerKind::Stanley: return QCoreApplication::translate("sp::SimulationView", "Stanley");
    }
    return {};
}

}  // namespace sp
