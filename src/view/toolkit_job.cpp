#include "view/toolkit_job.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/input_error.h"
#include "core/repository_path.h"

namespace lpv {

namespace {

double nowSeconds() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string readFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

}  // namespace

std::string toolkitScript() { return resolveRepositoryPath("scripts/lpvlab.sh"); }

ToolkitJob::~ToolkitJob() {
    if (pid_ <= 0) return;
    kill(pid_, SIGTERM);
    int status = 0;
    waitpid(pid_, &status, 0);
}

void ToolkitJob::start(const std::vector<std::string>& argv, const std::string& logPath) {
    if (running()) throw InputError("a toolkit job is already running");
    if (argv.empty()) throw InputError("no toolkit command");
    const int log = open(logPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (log < 0) throw InputError(logPath + ": cannot write the toolkit's log");
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    const pid_t pid = fork();
    if (pid < 0) {
        close(log);
        throw InputError("cannot start " + argv[0]);
    }
    if (pid == 0) {  // the child: only async-signal-safe calls until exec
        dup2(log, STDOUT_FILENO);
        dup2(log, STDERR_FILENO);
        const int null = open("/dev/null", O_RDONLY);
        if (null >= 0) dup2(null, STDIN_FILENO);
        execv(args[0], args.data());
        _exit(127);
    }
    close(log);
    pid_ = pid;
    logPath_ = logPath;
    startSeconds_ = nowSeconds();
}

JobResult ToolkitJob::finish(int status) {
    pid_ = -1;
    JobResult result;
    result.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    result.output = readFile(logPath_);
    return result;
}

std::optional<JobResult> ToolkitJob::poll() {
    if (pid_ <= 0) return std::nullopt;
    int status = 0;
    if (waitpid(pid_, &status, WNOHANG) != pid_) return std::nullopt;
    return finish(status);
}

JobResult ToolkitJob::wait() {
    if (pid_ <= 0) return {};
    int status = 0;
    waitpid(pid_, &status, 0);
    return finish(status);
}

std::string ToolkitJob::lastLine() const {
    const std::string text = readFile(logPath_);
    size_t end = text.find_last_not_of("\r\n ");
    if (end == std::string::npos) return {};
    size_t begin = text.find_last_of("\r\n", end);
    return text.substr(begin == std::string::npos ? 0 : begin + 1, end - (begin == std::string::npos ? 0 : begin + 1) + 1);
}

double ToolkitJob::secondsRunning() const { return pid_ > 0 ? nowSeconds() - startSeconds_ : 0.0; }

}  // namespace lpv
