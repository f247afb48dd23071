#pragma once

#include <QString>

#include <expected>
#include <vector>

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
    /// 0-based field rows the error concerns, for marking them on a map: a turn that does not fit
    /// gives the row it leaves and the row it enters. Empty if none applies.
    std::vector<int> rows;

    /// "file:line: feature: message", leaving out the parts that are empty, and the feature when
    /// the message starts with it already ("r8s has no end", not "r8s: r8s has no end").
    [[nodiscard]] QString toString() const
    {
        QString where;
        if (!file.isEmpty())
            where += file;
        if (line > 0)
            where += (where.isEmpty() ? QString() : QStringLiteral(":")) + QString::number(line);
        if (!feature.isEmpty() && !startsWithFeature())
            where += (where.isEmpty() ? QString() : QStringLiteral(": ")) + feature;
        return where.isEmpty() ? message : where + QStringLiteral(": ") + message;
    }

    /// The message names the feature first (followed by a space, a colon or its end).
    [[nodiscard]] bool startsWithFeature() const
    {
        if (feature.isEmpty() || !message.startsWith(feature))
            return false;
        if (message.size() == feature.size())
            return true;
        const QChar next = message.at(feature.size());
        return next.isSpace() || next == u':' || next == u',';
    }
};

template <typename T>
using Expected = std::expected<T, Error>;

/// Shorthand for `std::unexpected(Error{...})`.
inline std::unexpected<Error> fail(Error::Kind kind, QString message, QString file = {}, int line = -1,
                                   QString feature = {}, QString field = {})
{
    return std::unexpected(Error{kind, std::move(message), std::move(file), line, std::move(feature),
                                 std::move(field), {}});
}

}  // namespace sp
