// Output files written under temporary names and renamed to their final names only when the whole
// run has succeeded: a run that fails half way (a later write, a Vulkan error, an exception)
// leaves none of its outputs behind, and an earlier run's files stay as they were until the new
// ones replace them. The temporary name is the final one plus ".partial", in the same folder, so
// the rename does not cross file systems.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace lpv {

class PendingOutputs {
public:
    PendingOutputs() = default;
    PendingOutputs(const PendingOutputs&) = delete;
    PendingOutputs& operator=(const PendingOutputs&) = delete;
    // Removes the temporary files of a run that did not commit.
    ~PendingOutputs();

    // Calls write(temporaryPath) and remembers the file for commit(). Exceptions from write pass
    // through (the temporary file is removed with the others).
    void write(const std::string& finalPath, const std::function<void(const std::string& temporaryPath)>& write);
    // Renames every file to its final name, in the order written. Throws InputError naming the
    // file when a rename fails.
    void commit();
    // Final paths, in the order written.
    std::vector<std::string> paths() const;

private:
    struct File {
        std::string finalPath, temporaryPath;
    };
    std::vector<File> files_;
    bool committed_ = false;
};

}  // namespace lpv
