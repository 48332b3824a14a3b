#include "app/run_watchdog.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "core/input_error.h"

namespace lpv {

RunWatchdog::RunWatchdog(double seconds) : seconds_(seconds) {
    if (seconds_ > 0.0) thread_ = std::thread([this] { watch(); });
}

RunWatchdog::~RunWatchdog() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        done_ = true;
    }
    wake_.notify_all();
    if (thread_.joinable()) thread_.join();
}

void RunWatchdog::setPhase(std::string phase) {
    std::lock_guard<std::mutex> lock(mutex_);
    phase_ = std::move(phase);
}

void RunWatchdog::watch() {
    std::unique_lock<std::mutex> lock(mutex_);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds_);
    if (wake_.wait_until(lock, deadline, [this] { return done_; })) return;
    char seconds[32];
    std::snprintf(seconds, sizeof seconds, "%g", seconds_);
    std::fprintf(stderr, "error: --timeout %s s reached while %s; no output written\n", seconds,
                 escapeControlCharacters(phase_).c_str());
    std::fflush(stderr);
    std::_Exit(1);  // the main thread may be inside a driver call that cannot be interrupted
}

}  // namespace lpv
