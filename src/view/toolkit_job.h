// A toolkit command (scripts/lpvlab.sh: compare, reference) run in the background while the
// window stays live: the child writes its output to a log file, which the app reads for progress;
// poll() reports the exit once. The app has at most one job per purpose.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <sys/types.h>

namespace lpv {

struct JobResult {
    int exitCode = -1;   // -1: killed or not started
    std::string output;  // everything the command wrote to stdout and stderr
};

class ToolkitJob {
public:
    ToolkitJob() = default;
    ~ToolkitJob();  // a job still running is stopped (SIGTERM) and reaped
    ToolkitJob(const ToolkitJob&) = delete;
    ToolkitJob& operator=(const ToolkitJob&) = delete;

    // Starts `argv` (argv[0] a path) with stdout and stderr into `logPath`. Throws InputError
    // when the process cannot start or a job is already running.
    void start(const std::vector<std::string>& argv, const std::string& logPath);
    bool running() const { return pid_ > 0; }
    // Once, after the job ended: its exit code and output.
    std::optional<JobResult> poll();
    // Waits for the job (scripts and tests need the result before the next step).
    JobResult wait();
    // The last non-empty line the job wrote so far (its progress).
    std::string lastLine() const;
    double secondsRunning() const;

private:
    JobResult finish(int status);
    pid_t pid_ = -1;
    std::string logPath_;
    double startSeconds_ = 0.0;
};

// The toolkit's entry point: scripts/lpvlab.sh of the repository (core/repository_path.h).
std::string toolkitScript();

}  // namespace lpv
