#pragma once

// Icons of the actions the freedesktop theme has no name for, or whose theme may be missing (a
// bare window manager has no icon theme, and Qt's standard pixmaps then give a folder for
// "Import" and "Add" alike, and a book for "Fit"). Drawn with QPainter at 16, 22, 32 and 48 px, in
// the map's colours, so that they need no image plugin.

#include <QIcon>

namespace sp::icons {

/// Import anchors from a file: a tray with an arrow into it and an anchor dot.
[[nodiscard]] QIcon importAnchors();
/// Add anchors by clicking on the map: the map's anchor dot with a plus.
[[nodiscard]] QIcon addAnchor();
/// Fit the field into the view: a field outline inside four corner brackets.
[[nodiscard]] QIcon fitToField();
/// Measure a distance or an area: a ruler.
[[nodiscard]] QIcon measure();

/// The theme's icon `name` if the theme has it, else `fallback`.
[[nodiscard]] QIcon themed(const char* name, const QIcon& fallback);

}  // namespace sp::icons
