#include "io/pending_outputs.h"

#include <filesystem>
#include <system_error>

#include "core/input_error.h"

namespace lpv {

PendingOutputs::~PendingOutputs() {
    if (committed_) return;
    for (const File& file : files_) {
        std::error_code ignored;
        std::filesystem::remove(file.temporaryPath, ignored);
    }
}

void PendingOutputs::write(const std::string& finalPath, const std::function<void(const std::string&)>& write) {
    files_.push_back({finalPath, finalPath + ".partial"});
    write(files_.back().temporaryPath);
}

void PendingOutputs::commit() {
    for (const File& file : files_) {
        std::error_code ec;
        std::filesystem::rename(file.temporaryPath, file.finalPath, ec);
        if (ec) throw InputError(file.finalPath + ": cannot write (" + ec.message() + ")");
    }
    committed_ = true;
}

std::vector<std::string> PendingOutputs::paths() const {
    std::vector<std::string> result;
    for (const File& file : files_) result.push_back(file.finalPath);
    return result;
}

}  // namespace lpv
