// `lpv render --timeout S`: a watchdog thread that ends a run which takes longer than S seconds
// with one error line naming what it was doing (exit status 1). A stuck or very long step (a
// frame of ten million fill-bound triangles, a shader compile) cannot be interrupted from inside,
// so the watchdog exits the process; outputs are only renamed into place at the very end of a
// successful run (io/pending_outputs.h), so a timed-out run leaves none.
#pragma once

#include <atomic>
#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>

namespace lpv {

class RunWatchdog {
public:
    // seconds <= 0: no watchdog.
    explicit RunWatchdog(double seconds);
    ~RunWatchdog();
    RunWatchdog(const RunWatchdog&) = delete;
    RunWatchdog& operator=(const RunWatchdog&) = delete;

    // What the run is doing now, for the error line ("loading the scene", "rendering frame 3 of 10").
    void setPhase(std::string phase);

private:
    void watch();

    double seconds_;
    std::mutex mutex_;
    std::condition_variable wake_;
    bool done_ = false;
    std::string phase_ = "starting";
    std::thread thread_;
};

}  // namespace lpv
