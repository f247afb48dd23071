#pragma once

#include <QString>

#include <expected>

namespace sp {

/// What went wrong, where, and what was expected. Core returns these as values
/// (`std::expected<T, Error>`); the caller (CLI, widget) decides how to show them.
/// Exceptions are reserved for broken programmer preconditions.
struct Error {
    enum class Kind {
        Io,        ///< a file could not be opened, read or written
        Format,    ///< unknown or unreadable file format
        Parse,     ///< a value in a file is malformed (not a number, out of range, ...)
        Invalid,   ///< input is well formed but unusable (duplicate point, too few anchors, ...)
        Geometry,  ///< the geometry has no solution (e.g. Table III with (w_f + w_p)/2 > r_m)
        Crs,       ///< a CRS could not be created or a transformation failed
        Numeric,   ///< a numerical solve failed (singular or non-finite)
    };

    Kind kind = Kind::Invalid;
    QString message;  ///< one sentence in the user's language, without the location
    QString file;     ///< file the error refers to, if any
    int line = -1;    ///< 1-based line in `file`, or -1
    QString feature;  ///< feature / record / point the error refers to, if any
    QString field;    ///< column or property name, if any

    /// "file:line: feature: message", leaving out the parts that are empty.
    [[nodiscard]] QString toString() const
    {
        QString where;
        if (!file.isEmpty())
            where += file;
        if (line > 0)
            where += (where.isEmpty() ? QString() : QStringLiteral(":")) + QString::number(line);
        if (!feature.isEmpty())
            where += (where.isEmpty() ? QString() : QStringLiteral(": ")) + feature;
        return where.isEmpty() ? message : where + QStringLiteral(": ") + message;
    }
};

template <typename T>
using Expected = std::expected<T, Error>;

/// Shorthand for `std::unexpected(Error{...})`.
inline std::unexpected<Error> fail(Error::Kind kind, QString message, QString file = {}, int line = -1,
                                   QString feature = {}, QString field = {})
{
    return std::unexpected(Error{kind, std::move(message), std::move(file), line, std::move(feature),
                                 std::move(field)});
}

}  // namespace sp
