#pragma once

#include "control/controller.h"
#include "sim/tuning.h"

#include <QString>

namespace sp {

/// The controller's name for people: "BSMC", "Feed-forward only", "Pure pursuit", "Stanley".
[[nodiscard]] QString controllerDisplayName(ControllerKind kind);

}  // namespace sp
