#include "stop_on_signal.h"

#include <cerrno>
#include <fcntl.h>
#include <unistd.h>

namespace sp::cli {

namespace {

int gSignalPipe[2] = {-1, -1};
volatile std::sig_atomic_t gSignal = 0;

extern "C" void onStopSignal(int sig)
{
    const int savedErrno = errno;
    gSignal = sig;
    const char byte = 1;
    [[maybe_unused]] const ssize_t n = ::write(gSignalPipe[1], &byte, 1);  // a full pipe already woke us
    errno = savedErrno;
}

}  // namespace

StopOnSignal::StopOnSignal(std::function<void()> onSignal) : onSignal_(std::move(onSignal))
{
    if (::pipe2(gSignalPipe, O_NONBLOCK | O_CLOEXEC) != 0)
        return;  // without the pipe, the default handlers stay: the signal still ends the program
    notifier_ = std::make_unique<QSocketNotifier>(gSignalPipe[0], QSocketNotifier::Read);
    QObject::connect(notifier_.get(), &QSocketNotifier::activated, [this] {
        char buf[16];
        while (::read(gSignalPipe[0], buf, sizeof buf) > 0) {
        }
        onSignal_();
    });
    struct sigaction sa {};
    sa.sa_handler = onStopSignal;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESTART;
    installed_ = ::sigaction(SIGINT, &sa, &oldInt_) == 0 && ::sigaction(SIGTERM, &sa, &oldTerm_) == 0;
}

StopOnSignal::~StopOnSignal()
{
    if (installed_) {
        ::sigaction(SIGINT, &oldInt_, nullptr);
        ::sigaction(SIGTERM, &oldTerm_, nullptr);
    }
    notifier_.reset();
    for (int& fd : gSignalPipe) {
        if (fd >= 0)
            ::close(fd);
        fd = -1;
    }
}

int StopOnSignal::signal()
{
    return gSignal;
}

}  // namespace sp::cli
