// PendingOutputs (src/io/pending_outputs.h): files appear under their final names only on commit;
// a run that does not commit leaves neither them nor their temporary files.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "io/pending_outputs.h"

namespace {

std::filesystem::path freshDir(const char* name) {
    std::filesystem::path dir = std::filesystem::temp_directory_path() / name;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

void writeText(const std::string& path, const char* text) { std::ofstream(path) << text; }

std::string readText(const std::filesystem::path& path) {
    std::ifstream file(path);
    return std::string(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>());
}

}  // namespace

TEST(PendingOutputs, CommitRenamesEveryFile) {
    const std::filesystem::path dir = freshDir("lpv_pending_commit");
    {
        lpv::PendingOutputs outputs;
        outputs.write((dir / "a.png").string(), [](const std::string& p) { writeText(p, "a"); });
        outputs.write((dir / "b.json").string(), [](const std::string& p) { writeText(p, "b"); });
        EXPECT_FALSE(std::filesystem::exists(dir / "a.png"));  // not before the commit
        outputs.commit();
    }
    EXPECT_EQ(readText(dir / "a.png"), "a");
    EXPECT_EQ(readText(dir / "b.json"), "b");
    EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), {}), 2);  // no .partial left
    std::filesystem::remove_all(dir);
}

TEST(PendingOutputs, AFailureLeavesNoOutputAndKeepsTheOldFiles) {
    const std::filesystem::path dir = freshDir("lpv_pending_failure");
    writeText((dir / "a.png").string(), "previous run");
    try {
        lpv::PendingOutputs outputs;
        outputs.write((dir / "a.png").string(), [](const std::string& p) { writeText(p, "new"); });
        outputs.write((dir / "b.json").string(), [](const std::string&) { throw std::runtime_error("disk full"); });
        outputs.commit();
        FAIL() << "the second write should have thrown";
    } catch (const std::runtime_error&) {
    }
    EXPECT_EQ(readText(dir / "a.png"), "previous run");
    EXPECT_FALSE(std::filesystem::exists(dir / "b.json"));
    EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), {}), 1);
    std::filesystem::remove_all(dir);
}
