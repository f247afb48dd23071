#pragma once

// SIGINT and SIGTERM for the long-running subcommands (upload, robot-sim): the handler only writes
// a byte to a pipe (write() is async-signal-safe); a QSocketNotifier on the other end calls back
// in the event loop, where anything may be done.

#include <QSocketNotifier>

#include <csignal>
#include <functional>
#include <memory>

namespace sp::cli {

/// While it lives, SIGINT and SIGTERM call `onSignal` from the event loop; it puts the previous
/// handlers back when it goes. At most one lives at a time (the pipe is process-wide).
class StopOnSignal {
public:
    explicit StopOnSignal(std::function<void()> onSignal);
    ~StopOnSignal();
    StopOnSignal(const StopOnSignal&) = delete;
    StopOnSignal& operator=(const StopOnSignal&) = delete;

    /// The signal that arrived (SIGINT or SIGTERM), 0 if none.
    [[nodiscard]] static int signal();

private:
    std::function<void()> onSignal_;
    std::unique_ptr<QSocketNotifier> notifier_;
    struct sigaction oldInt_ {};
    struct sigaction oldTerm_ {};
    bool installed_ = false;
};

}  // namespace sp::cli
