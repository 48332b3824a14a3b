// End-to-end tests of the `lpv` executable: each bad input exits 1 with exactly one
// "error: ..." line on stderr naming the file or key at fault; the good path writes the images
// and a complete stats JSON. The binary runs as a subprocess with a timeout, so a hang fails
// the test instead of hanging the suite.
#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "config/config.h"
#include "io/image_io.h"
#include "render_test_util.h"

extern char** environ;

namespace lpv::test {
namespace {

namespace fs = std::filesystem;

struct ProcessResult {
    int exitCode = -1;  // -1 when killed by a signal or the timeout
    bool timedOut = false;
    std::string out, err;
};

std::string readWholeFile(const fs::path& path) {
    std::ifstream file(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>());
}

std::string lpvBinary() { return std::string(LPV_BINARY_DIR) + "/lpv"; }

// Runs build/lpv with `args`, the current environment plus `env` overrides, stdout and stderr
// captured through files. Everything the child needs is prepared before fork(): the test
// process may have driver threads, so the child only calls async-signal-safe functions.
// addressSpaceBytes > 0: the child runs under that RLIMIT_AS (a machine with little memory).
ProcessResult runLpv(const std::vector<std::string>& args, const std::vector<std::pair<std::string, std::string>>& env = {},
                     std::chrono::seconds timeout = std::chrono::seconds(60), rlim_t addressSpaceBytes = 0) {
    static int runCounter = 0;
    fs::path dir = fs::path(LPV_BINARY_DIR) / "test_output" / "cli_runs";
    fs::create_directories(dir);
    std::string stem = (dir / ("run" + std::to_string(getpid()) + "_" + std::to_string(runCounter++))).string();
    std::string outPath = stem + ".out", errPath = stem + ".err";

    std::string binary = lpvBinary();
    std::vector<std::string> argStrings = {binary};
    argStrings.insert(argStrings.end(), args.begin(), args.end());
    std::vector<std::string> envStrings;
    for (char** e = environ; *e != nullptr; ++e) {
        std::string entry = *e;
        bool overridden = false;
        for (const auto& [key, value] : env) overridden = overridden || entry.rfind(key + "=", 0) == 0;
        if (!overridden) envStrings.push_back(entry);
    }
    for (const auto& [key, value] : env) envStrings.push_back(key + "=" + value);
    std::vector<char*> argv, envp;
    for (std::string& s : argStrings) argv.push_back(s.data());
    for (std::string& s : envStrings) envp.push_back(s.data());
    argv.push_back(nullptr);
    envp.push_back(nullptr);

    int outFd = open(outPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    int errFd = open(errPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ProcessResult result;
    if (outFd < 0 || errFd < 0) {
        result.err = "cannot create " + outPath;
        return result;
    }
    pid_t pid = fork();
    if (pid == 0) {
        if (addressSpaceBytes > 0) {
            struct rlimit limit = {addressSpaceBytes, addressSpaceBytes};
            setrlimit(RLIMIT_AS, &limit);
        }
        dup2(outFd, STDOUT_FILENO);
        dup2(errFd, STDERR_FILENO);
        execve(argv[0], argv.data(), envp.data());
        _exit(127);
    }
    close(outFd);
    close(errFd);
    int status = 0;
    auto deadline = std::chrono::steady_clock::now() + timeout;
    while (true) {
        pid_t done = waitpid(pid, &status, WNOHANG);
        if (done == pid) break;
        if (done < 0 || std::chrono::steady_clock::now() > deadline) {
            kill(pid, SIGKILL);
            waitpid(pid, &status, 0);
            result.timedOut = true;
            break;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    if (!result.timedOut && WIFEXITED(status)) result.exitCode = WEXITSTATUS(status);
    result.out = readWholeFile(outPath);
    result.err = readWholeFile(errPath);
    return result;
}

std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> result;
    std::istringstream stream(text);
    for (std::string line; std::getline(stream, line);) result.push_back(line);
    return result;
}

// Exit status 1 and exactly one stderr line "error: ..." containing every needle (the file or
// key at fault); any other stderr line may only be a scene warning.
::testing::AssertionResult failsWithOneErrorLine(const ProcessResult& r, const std::vector<std::string>& needles) {
    std::string context = "\nstderr:\n" + r.err;
    if (r.timedOut) return ::testing::AssertionFailure() << "lpv timed out" << context;
    if (r.exitCode != 1) return ::testing::AssertionFailure() << "exit code " << r.exitCode << ", expected 1" << context;
    std::vector<std::string> errors;
    for (const std::string& line : lines(r.err)) {
        if (line.rfind("error: ", 0) == 0) errors.push_back(line);
        else if (line.rfind("warning: ", 0) != 0)
            return ::testing::AssertionFailure() << "unexpected stderr line '" << line << "'" << context;
    }
    if (errors.size() != 1)
        return ::testing::AssertionFailure() << errors.size() << " error lines, expected 1" << context;
    for (const std::string& needle : needles)
        if (errors[0].find(needle) == std::string::npos)
            return ::testing::AssertionFailure() << "the error line does not name '" << needle << "'" << context;
    return ::testing::AssertionSuccess();
}

std::string cornellBox() { return std::string(LPV_SCENES_DIR) + "/cornell_box.gltf"; }
std::string fixture(const std::string& name) { return std::string(LPV_TEST_DATA_DIR) + "/gltf/" + name; }

// Render arguments that would succeed but for the one thing a test breaks (small and fast).
std::vector<std::string> renderArgs(const std::string& scene, const fs::path& out, std::vector<std::string> extra = {}) {
    std::vector<std::string> args = {"render", "--scene", scene, "--width", "64", "--height", "48",
                                     "--set", "shadow.resolution=256", "--out", out.string()};
    args.insert(args.end(), extra.begin(), extra.end());
    return args;
}

// The stats JSON of a default render of a repository scene (file name), written under dir/name.
nlohmann::json renderStats(const std::string& scene, const fs::path& dir, const std::string& name) {
    const fs::path stats = dir / (name + ".json");
    ProcessResult r = runLpv(renderArgs(std::string(LPV_SCENES_DIR) + "/" + scene, dir / name, {"--stats", stats.string()}));
    EXPECT_EQ(r.exitCode, 0) << r.err;
    return nlohmann::json::parse(std::ifstream(stats));
}

fs::path writeTextFile(const fs::path& path, const std::string& text) {
    std::ofstream(path) << text;
    return path;
}

class Cli : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(fs::exists(lpvBinary())) << lpvBinary() << " is missing: build the lpv target first";
        std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
        dir_ = scratchDirectory("cli_" + name);
    }
    fs::path dir_;
};

TEST_F(Cli, MissingSceneFile) {
    std::string missing = (dir_ / "no_such_scene.gltf").string();
    EXPECT_TRUE(failsWithOneErrorLine(runLpv(renderArgs(missing, dir_)), {"no_such_scene.gltf"}));
}

TEST_F(Cli, MissingSceneOption) {
    EXPECT_TRUE(failsWithOneErrorLine(runLpv({"render", "--width", "64"}), {"--scene"}));
}

TEST_F(Cli, MalformedJsonConfig) {
    fs::path config = writeTextFile(dir_ / "broken.json", "{\"render.width\": 64,\n");
    EXPECT_TRUE(failsWithOneErrorLine(runLpv(renderArgs(cornellBox(), dir_, {"--config", config.string()})),
                                      {"broken.json"}));
}

TEST_F(Cli, MissingConfigFile) {
    std::string config = (dir_ / "absent.json").string();
    EXPECT_TRUE(failsWithOneErrorLine(runLpv(renderArgs(cornellBox(), dir_, {"--config", config})), {"absent.json"}));
}

TEST_F(Cli, UnknownConfigKeyInFileNamesFileAndKey) {
    fs::path config = writeTextFile(dir_ / "typo.json", "{\"shadow.resolutoin\": 512}\n");
    EXPECT_TRUE(failsWithOneErrorLine(runLpv(renderArgs(cornellBox(), dir_, {"--config", config.string()})),
                                      {"typo.json", "shadow.resolutoin"}));
}

TEST_F(Cli, UnknownConfigKeyInSet) {
    EXPECT_TRUE(failsWithOneErrorLine(runLpv(renderArgs(cornellBox(), dir_, {"--set", "render.widht=3"})),
                                      {"render.widht"}));
}

TEST_F(Cli, OutOfRangeValuesNameTheKey) {
    EXPECT_TRUE(failsWithOneErrorLine(runLpv(renderArgs(cornellBox(), dir_, {"--width", "-1"})), {"render.width"}));
    EXPECT_TRUE(failsWithOneErrorLine(runLpv(renderArgs(cornellBox(), dir_, {"--width", "20000"})), {"render.width"}));
    EXPECT_TRUE(failsWithOneErrorLine(runLpv(renderArgs(cornellBox(), dir_, {"--frames", "0"})), {"render.frames"}));
    fs::path config = writeTextFile(dir_ / "range.json", "{\"render.height\": 20000}\n");
    EXPECT_TRUE(failsWithOneErrorLine(runLpv(renderArgs(cornellBox(), dir_, {"--config", config.string()})),
                                      {"range.json", "render.height"}));
}

TEST_F(Cli, OutOfRangeLpvKeysAreRejected) {
    for (const char* bad : {"lpv.cells=65", "lpv.cells=4", "lpv.cascades=0", "lpv.cascades=7", "lpv.iterations=0",
                            "lpv.rsm_resolution=32", "lpv.rsm_resolution=4096", "lpv.injection_offset=-1",
                            "lpv.blend=0.9", "lpv.intensity=-2", "lpv.self_exclusion=maybe",
                            "vpl_gather.rsm_resolution=8", "vpl_gather.rsm_resolution=1024",
                            "radiance_hints.rsm_resolution=4", "radiance_hints.rsm_resolution=512",
                            "radiance_hints.sample_offset=-0.5", "radiance_hints.sample_offset=3",
                            "radiance_hints.occlusion=sometimes"}) {
        std::string key = std::string(bad).substr(0, std::string(bad).find('='));
        EXPECT_TRUE(failsWithOneErrorLine(runLpv(renderArgs(cornellBox(), dir_, {"--set", bad})), {key})) << bad;
    }
    EXPECT_TRUE(failsWithOneErrorLine(runLpv(renderArgs(cornellBox(), dir_, {"--set", "lpv.mode=fast"})), {"lpv.mode"}));
    // A gather that would take minutes per frame on a CPU device is refused up front.
    EXPECT_TRUE(failsWithOneErrorLine(runLpv(renderArgs(cornellBox(), dir_,
                                                        {"--set", "gi.method=vpl_gather", "--set", "vpl_gather.rsm_resolution=512",
                                                         "--width", "1920", "--height", "1080"})),
                                      {"vpl_gather", "VPL-pixel pairs", "vpl_gather.rsm_resolution"}));
    EXPECT_TRUE(failsWithOneErrorLine(runLpv(renderArgs(cornellBox(), dir_,
                                                        {"--set", "gi.method=radiance_hints", "--set",
                                                         "radiance_hints.rsm_resolution=256", "--set", "lpv.mode=manual",
                                                         "--set", "lpv.cells=64", "--set", "lpv.cascades=2"})),
                                      {"radiance_hints", "VPL-probe pairs", "radiance_hints.rsm_resolution"}));
    EXPECT_TRUE(failsWithOneErrorLine(runLpv(renderArgs(cornellBox(), dir_, {"--set", "lpv.propagation=sideways"})),
                                      {"lpv.propagation", "classic, directional"}));
    EXPECT_TRUE(failsWithOneErrorLine(runLpv(renderArgs(cornellBox(), dir_, {"--set", "gi.method=magic"})), {"gi.method"}));
    EXPECT_TRUE(failsWithOneErrorLine(
        runLpv(renderArgs(cornellBox(), dir_, {"--set", "lpv.mode=manual", "--set", "lpv.cascades=2", "--set",
                                               "lpv.debug_cascade=3"})),
        {"lpv.debug_cascade"}));
}

TEST_F(Cli, OutOfRangeScreenSpaceKeysAreRejected) {
    for (const char* bad : {"ssdo.samples=1", "ssdo.samples=65", "ssdo.radius=0", "ssdo.radius=11",
                            "ssdo.bounce_strength=-1", "ssdo.bounce_strength=5", "ssdo.temporal_blend=0",
                            "ssdo.temporal_blend=2", "ambient.intensity=-1", "ambient.intensity=101"}) {
        std::string key = std::string(bad).substr(0, std::string(bad).find('='));
        EXPECT_TRUE(failsWithOneErrorLine(runLpv(renderArgs(cornellBox(), dir_, {"--set", "gi.method=ssdo", "--set", bad})),
                                          {key}))
            << bad;
    }
    EXPECT_TRUE(failsWithOneErrorLine(runLpv(renderArgs(cornellBox(), dir_, {"--set", "ssdo.resolution=eighth"})),
                                      {"ssdo.resolution"}));
    EXPECT_TRUE(failsWithOneErrorLine(runLpv(renderArgs(cornellBox(), dir_, {"--set", "ambient.enabled=maybe"})),
                                      {"ambient.enabled"}));
    // Views and AOVs of the occlusion need a method that has it.
    EXPECT_TRUE(failsWithOneErrorLine(runLpv(renderArgs(cornellBox(), dir_, {"--set", "render.debug_view=ao"})),
                                      {"render.debug_view", "gi.method"}));
    EXPECT_TRUE(failsWithOneErrorLine(runLpv(renderArgs(cornellBox(), dir_, {"--aov", "bent_normal"})),
                                      {"bent_normal", "gi.method"}));
}

TEST_F(Cli, MissingOrMalformedEnvironmentMap) {
    std::string missing = (dir_ / "no_such_sky.exr").string();
    EXPECT_TRUE(failsWithOneErrorLine(
        runLpv(renderArgs(cornellBox(), dir_, {"--set", "gi.method=ambient", "--set", "ambient.enabled=true", "--set",
                                                "ambient.environment=" + missing})),
        {"ambient.environment", "no_such_sky.exr"}));
    fs::path garbage = writeTextFile(dir_ / "not_an_image.exr", "this is not an EXR file\n");
    EXPECT_TRUE(failsWithOneErrorLine(runLpv(renderArgs(cornellBox(), dir_, {"--set", "gi.method=ssdo", "--set",
                                                                             "ambient.enabled=true", "--set",
                                                                             "ambient.environment=" + garbage.string()})),
                                      {"ambient.environment", "not_an_image.exr"}));
    // A valid EXR that is not a 2:1 lat-long map.
    std::vector<float> square(8 * 8 * 3, 1.0f);
    std::string squarePath = (dir_ / "square.exr").string();
    writeExr(squarePath, 8, 8, square.data(), 3);
    EXPECT_TRUE(failsWithOneErrorLine(
        runLpv(renderArgs(cornellBox(), dir_, {"--set", "gi.method=ssao", "--set", "ambient.enabled=true", "--set",
                                                "ambient.environment=" + squarePath})),
        {"ambient.environment", "square.exr"}));
    // Methods without the ambient light never read the file.
    EXPECT_EQ(runLpv(renderArgs(cornellBox(), dir_, {"--set", "gi.method=lpv", "--set", "ambient.environment=" + missing}))
                  .exitCode,
              0);
}

TEST_F(Cli, DefaultEnvironmentResolvesFromAnyWorkingDirectory) {
    // The shipped sky is found relative to the repository root, whatever the working directory
    // (the test runs from the build tree).
    ProcessResult r =
        runLpv(renderArgs(cornellBox(), dir_, {"--set", "gi.method=ambient", "--set", "ambient.enabled=true", "--validate"}));
    EXPECT_EQ(r.exitCode, 0) << r.err;
}

TEST_F(Cli, EveryGiMethodRendersAndOnlyNoneHasNoIndirectLight) {
    for (const char* method : {"none", "ambient", "ssao", "ssdo", "lpv", "lpv+ssao", "lpv+ssdo", "lpv+ssdo+bentcone"}) {
        fs::path out = dir_ / std::string(method);
        std::vector<std::string> aovs = {"--aov", "indirect"};
        if (std::string(method).find("ss") != std::string::npos) aovs[1] += ",ao,bent_normal,ssdo_direct,ssdo_bounce";
        // The sky is named (off by default: a scene has no environment unless a config gives one).
        std::vector<std::string> extra = {"--set", std::string("gi.method=") + method, "--set", "ambient.enabled=true",
                                          "--validate"};
        extra.insert(extra.end(), aovs.begin(), aovs.end());
        ProcessResult r = runLpv(renderArgs(cornellBox(), out, extra));
        ASSERT_EQ(r.exitCode, 0) << method << ": " << r.err;
        FloatRgbImage indirect = readExr((out / "indirect.exr").string());
        double sum = 0.0;
        for (float v : indirect.rgb) sum += v;
        if (std::string(method) == "none") {
            EXPECT_EQ(sum, 0.0) << method;
        } else {
            EXPECT_GT(sum, 0.0) << method;
        }
        for (const char* aov : {"ao", "bent_normal", "ssdo_direct", "ssdo_bounce"})
            EXPECT_EQ(fs::exists(out / (std::string(aov) + ".exr")), aovs[1].find(aov) != std::string::npos) << method << " " << aov;
    }
}

TEST_F(Cli, UnknownOption) {
    EXPECT_TRUE(failsWithOneErrorLine(runLpv(renderArgs(cornellBox(), dir_, {"--bogus-flag"})), {"--bogus-flag"}));
}

TEST_F(Cli, UnknownCommand) { EXPECT_TRUE(failsWithOneErrorLine(runLpv({"paint"}), {"paint"})); }

TEST_F(Cli, UnknownAov) {
    EXPECT_TRUE(failsWithOneErrorLine(runLpv(renderArgs(cornellBox(), dir_, {"--aov", "albedo,shininess"})),
                                      {"--aov", "shininess"}));
}

TEST_F(Cli, CameraIndexOutOfRange) {
    EXPECT_TRUE(failsWithOneErrorLine(runLpv(renderArgs(cornellBox(), dir_, {"--camera", "3"})),
                                      {"render.camera", "cornell_box.gltf"}));
}

TEST_F(Cli, MalformedGltfFixtures) {
    // Fixture -> what the one error line must name besides the file.
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"malformed.gltf", "JSON"},
        {"unknown_extension.gltf", "EXT_made_up_extension"},
        {"index_out_of_range.gltf", "index"},
        {"oob_accessor.gltf", "accessor"},
        {"missing_bin.gltf", "does_not_exist.bin"},
        {"version3.gltf", "version"},
        {"minversion_22.gltf", "minVersion"},
        {"sparse.gltf", "sparse"},
        {"nan_position.gltf", "NaN"},
    };
    for (const auto& [file, detail] : cases) {
        if (!fs::exists(fixture(file))) {
            ADD_FAILURE() << "fixture " << fixture(file) << " is missing";
            continue;
        }
        EXPECT_TRUE(failsWithOneErrorLine(runLpv(renderArgs(fixture(file), dir_)), {file, detail})) << file;
    }
}

TEST_F(Cli, NoVulkanDriver) {
    // Point the loader at a driver manifest that does not exist (both the old and the new
    // variable, since VK_DRIVER_FILES wins when both are set).
    std::string nowhere = (dir_ / "no_such_icd.json").string();
    ProcessResult r = runLpv(renderArgs(cornellBox(), dir_), {{"VK_ICD_FILENAMES", nowhere}, {"VK_DRIVER_FILES", nowhere}});
    EXPECT_TRUE(failsWithOneErrorLine(r, {"no Vulkan"}));
    EXPECT_FALSE(fs::exists(dir_ / "frame.png"));
}

// A newline (or another control character) in a path or key must not split the error line, nor
// let a name inject a line of its own into a script's log.
TEST_F(Cli, ControlCharactersInInputsStayOnTheErrorLine) {
    EXPECT_TRUE(failsWithOneErrorLine(runLpv(renderArgs(cornellBox(), dir_, {"--set", "render.wid\nerror: fake=1"})),
                                      {"render.wid\\nerror: fake"}));
    EXPECT_TRUE(failsWithOneErrorLine(runLpv(renderArgs((dir_ / "no\rsuch\tscene.gltf").string(), dir_)),
                                      {"no\\rsuch\\tscene.gltf"}));
}

// Output paths are checked before anything is rendered: no frame.png is left behind by a run
// whose stats file cannot be written.
TEST_F(Cli, UnusableOutputPathsFailBeforeRendering) {
    fs::path out = dir_ / "fresh_out";
    fs::create_directories(dir_ / "a_folder");
    EXPECT_TRUE(failsWithOneErrorLine(
        runLpv(renderArgs(cornellBox(), out, {"--stats", (dir_ / "a_folder").string()})), {"--stats", "is a folder"}));
    EXPECT_FALSE(fs::exists(out / "frame.png"));
    fs::path file = writeTextFile(dir_ / "plain_file", "x\n");
    EXPECT_TRUE(failsWithOneErrorLine(runLpv(renderArgs(cornellBox(), file)), {"--out", "not a folder"}));
    EXPECT_TRUE(failsWithOneErrorLine(runLpv(renderArgs(cornellBox(), out, {"--stats", (file / "stats.json").string()})),
                                      {"--stats", "cannot create its folder"}));
    EXPECT_FALSE(fs::exists(out / "frame.png"));
}

// Readers are bounded: JSON nested thousands of levels deep (it used to overflow the parser's
// stack) and a config that never ends are refused with one error line, quickly.
TEST_F(Cli, DeepJsonAndEndlessConfigsAreRefused) {
    const std::string deep = std::string(30000, '[') + std::string(30000, ']');
    fs::path scene = writeTextFile(dir_ / "deep.gltf", "{\"asset\": {\"version\": \"2.0\", \"extras\": " + deep + "}}\n");
    EXPECT_TRUE(failsWithOneErrorLine(runLpv(renderArgs(scene.string(), dir_)), {"deep.gltf", "nested more than 512"}));
    fs::path config = writeTextFile(dir_ / "deep.json", "{\"render.width\": " + deep + "}\n");
    EXPECT_TRUE(failsWithOneErrorLine(runLpv(renderArgs(cornellBox(), dir_, {"--config", config.string()})),
                                      {"deep.json", "nested more than 512"}));
    EXPECT_TRUE(failsWithOneErrorLine(runLpv(renderArgs(cornellBox(), dir_, {"--config", "/dev/zero"})),
                                      {"/dev/zero", "larger than"}));
}

TEST_F(Cli, MethodsListsTheGiMethodsDebugViewsAndAovs) {
    ProcessResult r = runLpv({"methods"});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    for (const std::string& method : allowedValues("gi.method")) EXPECT_NE(r.out.find(" " + method), std::string::npos) << method;
    ProcessResult json = runLpv({"methods", "--json"});
    EXPECT_EQ(json.exitCode, 0) << json.err;
    EXPECT_NE(json.out.find("\"gi_methods\""), std::string::npos);
    EXPECT_NE(json.out.find("\"vpl_gather\""), std::string::npos);
    EXPECT_NE(json.out.find("\"radiance_hints\""), std::string::npos);
    EXPECT_TRUE(failsWithOneErrorLine(runLpv({"methods", "--yaml"}), {"methods", "--yaml"}));
}

TEST_F(Cli, HelpListsTheOptions) {
    ProcessResult r = runLpv({"--help"});
    EXPECT_EQ(r.exitCode, 0);
    EXPECT_TRUE(r.err.empty()) << r.err;
    for (const char* option : {"render", "--scene", "--config", "--set", "--width", "--height", "--frames", "--camera",
                               "--out", "--stats", "--aov", "--device", "--validate", "methods"})
        EXPECT_NE(r.out.find(option), std::string::npos) << option;
    for (const std::string& key : configKeys()) EXPECT_NE(r.out.find(key), std::string::npos) << key;
    // Every GI method of the registry, with its line of help.
    for (const GiMethodInfo& method : giMethods())
        EXPECT_NE(r.out.find("  " + std::string(method.name) + " "), std::string::npos) << method.name;
    for (const GiMethodInfo& method : giMethods())
        EXPECT_NE(r.out.find(std::string(method.summary)), std::string::npos) << method.name;
    // Without arguments the usage goes to stderr and the exit status says it did not run.
    ProcessResult bare = runLpv({});
    EXPECT_EQ(bare.exitCode, 1);
    EXPECT_NE(bare.err.find("--scene"), std::string::npos);
}

TEST_F(Cli, GoodRenderWritesImagesAndStats) {
    fs::path stats = dir_ / "stats.json";
    ProcessResult r = runLpv(renderArgs(cornellBox(), dir_,
                                        {"--frames", "3", "--warmup", "1", "--validate", "--stats", stats.string(),
                                         "--aov", "albedo,depth"}));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(r.err.empty()) << r.err;  // the Cornell box has its own camera and light: no warnings

    Rgba8Image png = readPng((dir_ / "frame.png").string());
    EXPECT_EQ(png.width, 64u);
    EXPECT_EQ(png.height, 48u);
    FloatRgbImage exr = readExr((dir_ / "frame.exr").string());
    EXPECT_EQ(exr.width, 64u);
    EXPECT_EQ(exr.height, 48u);
    EXPECT_TRUE(fs::exists(dir_ / "albedo.exr"));
    EXPECT_TRUE(fs::exists(dir_ / "depth.exr"));
    EXPECT_NE(r.out.find("frame.png"), std::string::npos);

    nlohmann::json s = nlohmann::json::parse(std::ifstream(stats));
    ASSERT_TRUE(s["passes"].is_array());
    ASSERT_FALSE(s["passes"].empty());
    for (const auto& pass : s["passes"]) {
        SCOPED_TRACE(pass.dump());
        EXPECT_TRUE(pass["name"].is_string());
        double lo = pass.at("min_ms"), median = pass.at("median_ms"), hi = pass.at("max_ms");
        EXPECT_GE(lo, 0.0);
        EXPECT_LE(lo, median);
        EXPECT_LE(median, hi);
        EXPECT_EQ(pass.value("samples", 0), 3);  // the warm-up frame is not counted
    }
    EXPECT_GT(s.at("frame_gpu_ms_median").get<double>(), 0.0);
    EXPECT_FALSE(s.at("device").get<std::string>().empty());
    // The machine: lavapipe times mean nothing without the CPU they ran on.
    const nlohmann::json& host = s.at("host");
    ASSERT_TRUE(host.at("cpu_model").is_string());
    EXPECT_FALSE(host["cpu_model"].get<std::string>().empty());
    EXPECT_GE(host.at("cores").get<int>(), 1);
    EXPECT_TRUE(host.at("simd").is_array());
    // The resolved config: every key, with the command line's values applied.
    const nlohmann::json& config = s.at("config");
    for (const std::string& key : configKeys()) EXPECT_TRUE(config.contains(key)) << key;
    EXPECT_EQ(config.at("render.width"), 64);
    EXPECT_EQ(config.at("render.height"), 48);
    EXPECT_EQ(config.at("render.frames"), 3);
    EXPECT_EQ(config.at("shadow.resolution"), 256);
    // What the LPV chose and holds (auto mode by default).
    EXPECT_EQ(s.at("gi_method"), "lpv");
    const nlohmann::json& lpvStats = s.at("lpv");
    EXPECT_EQ(lpvStats.at("mode"), "auto");
    ASSERT_FALSE(lpvStats.at("cascades").empty());
    for (const auto& cascade : lpvStats.at("cascades")) {
        EXPECT_GT(cascade.at("cell_size").get<double>(), 0.0);
        EXPECT_GE(cascade.at("iterations").get<int>(), 1);
    }
    EXPECT_GT(lpvStats.at("memory_bytes").get<double>(), 0.0);
    bool hasPropagation = false;
    for (const auto& pass : s["passes"]) hasPropagation = hasPropagation || pass["name"] == "lpv_propagate_c0";
    EXPECT_TRUE(hasPropagation);
}

TEST_F(Cli, MissingTextureRendersWithOneWarning) {
    // A textured floor whose image file does not exist, with its own camera and light so that
    // the texture fallback is the only thing to warn about.
    TestQuad floor{.corners = {glm::vec3(-1, 0, 1), glm::vec3(1, 0, 1), glm::vec3(1, 0, -1), glm::vec3(-1, 0, -1)},
                   .baseColorTextureUri = "missing_texture.png"};
    TestLight sun{.type = LightType::Directional, .direction = {0, -1, 0}, .intensity = 1.0f};
    TestCamera camera{.eye = {0.0f, 2.0f, 0.0f}};
    fs::path scene = writeTestScene(dir_, "missing_texture", TestScene{.quads = {floor}, .lights = {sun}, .cameras = {camera}});
    ProcessResult r = runLpv(renderArgs(scene.string(), dir_, {"--validate"}));
    EXPECT_EQ(r.exitCode, 0) << r.err;
    std::vector<std::string> errLines = lines(r.err);
    ASSERT_EQ(errLines.size(), 1u) << r.err;
    EXPECT_EQ(errLines[0].rfind("warning: ", 0), 0u) << errLines[0];
    EXPECT_NE(errLines[0].find("missing_texture.png"), std::string::npos) << errLines[0];
    EXPECT_TRUE(fs::exists(dir_ / "frame.png"));
}

TEST_F(Cli, MalformedTimeoutIsOneErrorLine) {
    for (const char* value : {"abc", "0", "-1", "nan", "1e9", "5s"}) {
        SCOPED_TRACE(value);
        EXPECT_TRUE(failsWithOneErrorLine(runLpv(renderArgs(cornellBox(), dir_, {"--timeout", value})), {"--timeout"}));
    }
}

// A run past its --timeout stops with one error line naming what it was doing, and leaves no output.
TEST_F(Cli, TimeoutStopsALongRunWithoutOutput) {
    const auto start = std::chrono::steady_clock::now();
    ProcessResult r = runLpv(renderArgs(cornellBox(), dir_, {"--frames", "100000", "--timeout", "1.5", "--stats",
                                                              (dir_ / "stats.json").string()}));
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_TRUE(failsWithOneErrorLine(r, {"--timeout 1.5 s", "rendering frame"}));
    EXPECT_LT(seconds, 30.0);
    EXPECT_FALSE(fs::exists(dir_ / "frame.png"));
    EXPECT_FALSE(fs::exists(dir_ / "stats.json"));
}

// A run within its --timeout is unaffected.
TEST_F(Cli, TimeoutLeavesAShortRunAlone) {
    ProcessResult r = runLpv(renderArgs(cornellBox(), dir_, {"--timeout", "300"}));
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(fs::exists(dir_ / "frame.png"));
}

// ---- device limits, checked before any allocation (issue: limits up front)

namespace {

TestScene floorWithLights(std::vector<TestLight> lights, std::string textureUri = "") {
    TestQuad floor{.corners = {glm::vec3(-1, 0, 1), glm::vec3(1, 0, 1), glm::vec3(1, 0, -1), glm::vec3(-1, 0, -1)},
                   .baseColorTextureUri = std::move(textureUri)};
    return TestScene{.quads = {floor}, .lights = std::move(lights), .cameras = {TestCamera{.eye = {0.0f, 2.0f, 0.0f}}}};
}

}  // namespace

// 400 point lights need 2400 cube-map layers; lavapipe (and most GPUs) allow 2048.
TEST_F(Cli, TooManyPointLightsNameTheShadowMapsAndTheLayerLimit) {
    std::vector<TestLight> lights(400, TestLight{.type = LightType::Point, .position = {0.0f, 1.0f, 0.0f}});
    fs::path scene = writeTestScene(dir_, "points", floorWithLights(lights));
    EXPECT_TRUE(failsWithOneErrorLine(runLpv(renderArgs(scene.string(), dir_, {"--set", "shadow.point_resolution=16"})),
                                      {"point-light shadow cube maps", "2400 array layers", "over the device's limit of"}));
    EXPECT_FALSE(fs::exists(dir_ / "frame.png"));
}

// A texture wider than the device's image limit (16384 on lavapipe) is refused by name.
TEST_F(Cli, TextureWiderThanTheDeviceAllowsIsNamed) {
    std::vector<uint8_t> row(20000 * 4, 200);
    writePng((dir_ / "wide.png").string(), 20000, 1, row.data());
    fs::path scene = writeTestScene(dir_, "wide", floorWithLights({TestLight{}}, "wide.png"));
    EXPECT_TRUE(failsWithOneErrorLine(runLpv(renderArgs(scene.string(), dir_)), {"wide.png", "20000x1", "over the device's limit of"}));
}

// Shadow maps over the memory the device can give in one allocation: one error line with the
// need and the limit, not an abort inside vkAllocateMemory.
TEST_F(Cli, ShadowMapsOverTheAllocationLimitNameTheNeed) {
    std::vector<TestLight> spots(200, TestLight{.type = LightType::Spot, .position = {0.0f, 1.0f, 0.0f}});
    fs::path scene = writeTestScene(dir_, "spots", floorWithLights(spots));
    EXPECT_TRUE(failsWithOneErrorLine(runLpv(renderArgs(scene.string(), dir_, {"--set", "shadow.resolution=8192"})),
                                      {"the shadow maps", "in one allocation, over the device's limit of", "MiB"}));
}

// Finite but absurd numbers that used to give a black frame with exit 0.
TEST_F(Cli, HugeCoordinatesAndATinyFieldOfViewAreRefused) {
    TestQuad far{.corners = {glm::vec3(-1e38f, 0, 1), glm::vec3(1, 0, 1), glm::vec3(1, 0, -1), glm::vec3(-1, 0, -1)}};
    fs::path huge = writeTestScene(dir_, "huge", TestScene{.quads = {far}, .lights = {TestLight{}},
                                                           .cameras = {TestCamera{.eye = {0.0f, 2.0f, 0.0f}}}});
    EXPECT_TRUE(failsWithOneErrorLine(runLpv(renderArgs(huge.string(), dir_)), {"huge.gltf", "1e+38", "1e15"}));
    TestScene narrow = floorWithLights({TestLight{}});
    narrow.cameras[0].yfov = 1e-6f;
    fs::path tiny = writeTestScene(dir_, "tiny_fov", narrow);
    EXPECT_TRUE(failsWithOneErrorLine(runLpv(renderArgs(tiny.string(), dir_)), {"tiny_fov.gltf", "yfov"}));
}

// A run with an animated camera and light keeps its device allocations and resident memory flat
// (the stats JSON "run"); docs/RELIABILITY.md has the 2000-frame numbers. The default GI (the
// LPV) is checked here; the SSAO/SSDO chain still grows by about 0.54 MB per frame on lavapipe
// (found by this check, cause open: docs/RELIABILITY.md), so it is measured there, not asserted.
TEST_F(Cli, AnimatedRunKeepsMemoryAndAllocationsFlat) {
    const fs::path stats = dir_ / "stats.json";
    ProcessResult r = runLpv({"render", "--scene", cornellBox(), "--width", "32", "--height", "24", "--frames", "40",
                              "--set", "gi.method=lpv", "--set", "lpv.cells=8", "--set", "shadow.resolution=256",
                              "--set", "render.animate_camera_deg=9", "--set", "render.animate_light_deg=4.5", "--out",
                              dir_.string(), "--stats", stats.string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    nlohmann::json s = nlohmann::json::parse(std::ifstream(stats));
    const nlohmann::json& run = s["run"];
    EXPECT_EQ(run["device_allocations_after_last_frame"], run["device_allocations_after_first_frame"]);
    EXPECT_GT(run["device_allocations_after_first_frame"].get<int>(), 10);
    const double growth = run["resident_mb_after_last_frame"].get<double>() - run["resident_mb_after_first_frame"].get<double>();
#ifndef __SANITIZE_ADDRESS__
    EXPECT_LT(growth, 4.0) << run.dump();
#else
    // Under AddressSanitizer resident memory measures its quarantine and shadow memory (over a GB
    // in 40 frames), not the renderer: only the allocation count is checked there.
    (void)growth;
#endif
    // The camera turned 39 x 9 = 351 degrees about the vertical axis: its view direction (-Z of
    // worldFromView, column 2 of the column-major matrix) is 9 degrees short of where it started.
    const nlohmann::json& m = s["camera"]["worldFromView"];
    ProcessResult still = runLpv({"render", "--scene", cornellBox(), "--width", "32", "--height", "24", "--frames", "1",
                                  "--set", "gi.method=none", "--out", (dir_ / "still").string(), "--stats",
                                  (dir_ / "still.json").string()});
    ASSERT_EQ(still.exitCode, 0) << still.err;
    const nlohmann::json stillStats = nlohmann::json::parse(std::ifstream(dir_ / "still.json"));
    const nlohmann::json& m0 = stillStats["camera"]["worldFromView"];
    const glm::vec3 forward(-m[8].get<float>(), 0.0f, -m[10].get<float>()), forward0(-m0[8].get<float>(), 0.0f, -m0[10].get<float>());
    const float degrees = glm::degrees(std::acos(glm::clamp(glm::dot(glm::normalize(forward), glm::normalize(forward0)), -1.0f, 1.0f)));
    EXPECT_NEAR(degrees, 9.0f, 0.1f);
}

// Where the GI adds nothing (a lit plane alone: the path tracer gives no indirect light, and the
// LPV with self-exclusion none), the stats JSON says that gi.method=none gives the same image.
TEST_F(Cli, StatsSayWhenTheGiAddsNothing) {
    const nlohmann::json plane = renderStats("open_plane.gltf", dir_, "plane")["gi"];
    const nlohmann::json box = renderStats("cornell_box.gltf", dir_, "box")["gi"];
    EXPECT_LT(plane["indirect_of_direct"].get<double>(), 0.005);
    EXPECT_NE(plane["note"].get<std::string>().find("gi.method=none gives the same image"), std::string::npos);
    EXPECT_GT(box["indirect_of_direct"].get<double>(), 0.3);
    EXPECT_TRUE(box["note"].is_null());
}

// A closed hall 3 m wide and 24 m long (far_light) has a mean free path of 1.4 cells at the
// default 16 cells: the stats JSON says its rooms are narrower than the cells resolve; the
// Cornell box (5.1 cells) gets no such note.
TEST_F(Cli, StatsSayWhenTheRoomsAreNarrowerThanTwoCells) {
    const nlohmann::json hall = renderStats("far_light.gltf", dir_, "hall")["lpv"];
    const nlohmann::json box = renderStats("cornell_box.gltf", dir_, "box")["lpv"];
    EXPECT_LT(hall["mean_free_path_cells"].get<double>(), 2.0);
    EXPECT_NE(hall["resolution_note"].get<std::string>().find("lpv.cells"), std::string::npos);
    EXPECT_GT(box["mean_free_path_cells"].get<double>(), 4.0);
    EXPECT_TRUE(box["resolution_note"].is_null());
}

// The case: a large frame with the largest LPV and shadow settings under an 800 MB
// address-space limit aborted in vkAllocateMemory. Its 3.8 GB now exceed lavapipe's 2 GiB heap,
// so the memory plan refuses it before any allocation; two 64^3 cascades (1.4 GB, within the
// heap, over the address-space limit) still reach the driver's out-of-memory answer, which is one
// error line naming the resource. (Not under AddressSanitizer, which needs terabytes of address
// space for its shadow memory.)
TEST_F(Cli, OutOfMemoryUnderAnAddressSpaceLimitIsOneErrorLine) {
#ifndef __SANITIZE_ADDRESS__
    auto run = [&](const char* cascades) {
        return runLpv({"render", "--scene", cornellBox(), "--width", "1920", "--height", "1080", "--set", "lpv.cells=64",
                       "--set", cascades, "--set", "lpv.mode=manual", "--set", "lpv.rsm_resolution=2048", "--set",
                       "shadow.resolution=8192", "--out", dir_.string()},
                      {}, std::chrono::seconds(60), rlim_t(800) << 20);
    };
    EXPECT_TRUE(failsWithOneErrorLine(run("lpv.cascades=6"), {"of device memory, more than the device's", "lpv.cascades"}));
    EXPECT_TRUE(failsWithOneErrorLine(run("lpv.cascades=2"), {"out of memory", "MiB"}));
    EXPECT_FALSE(fs::exists(dir_ / "frame.png"));
#else
    GTEST_SKIP() << "AddressSanitizer reserves more address space than the limit";
#endif
}

}  // namespace
}  // namespace lpv::test

namespace lpv::test {

// The exposure of a frame larger than one invocation may loop over on lavapipe (65535 iterations
// in all; before the two-level reduction the single workgroup of 256 averaged only the first
// 16,776,960 pixels). A lit quad covers only the bottom 3 % of the view, uniformly lit, so the
// log-average luminance is that quad's luminance at any size: 512x544 and 4096x4352 (17.8 million
// pixels, the lit rows past the old limit) must agree.
TEST_F(Cli, ExposureCountsEveryPixelOfALargeFrame) {
    TestQuad strip{.corners = {glm::vec3(-2, -1.5f, -2), glm::vec3(2, -1.5f, -2), glm::vec3(2, -0.79f, -2),
                               glm::vec3(-2, -0.79f, -2)},
                   .baseColor = glm::vec3(0.5f)};
    TestLight sun{.type = LightType::Directional, .direction = {0, 0, -1}, .intensity = 2.0f};
    TestCamera camera{.eye = {0, 0, 0}, .forward = {0, 0, -1}, .up = {0, 1, 0}, .yfov = 0.8f};
    const fs::path scene = writeTestScene(dir_, "strip", TestScene{.quads = {strip}, .lights = {sun}, .cameras = {camera}});
    double logAverage[2] = {0.0, 0.0};
    const char* sizes[2][2] = {{"512", "544"}, {"4096", "4352"}};
    for (int i = 0; i < 2; ++i) {
        const fs::path stats = dir_ / ("stats" + std::to_string(i) + ".json");
        ProcessResult r = runLpv({"render", "--scene", scene.string(), "--width", sizes[i][0], "--height", sizes[i][1], "--set",
                                  "gi.method=none", "--set", "shadow.resolution=256", "--out", (dir_ / "out").string(),
                                  "--stats", stats.string()});
        ASSERT_EQ(r.exitCode, 0) << r.err;
        logAverage[i] = nlohmann::json::parse(std::ifstream(stats))["exposure"]["log_average_luminance"].get<double>();
    }
    std::printf("exposure of a lit strip: log-average luminance %.5f at 512x544, %.5f at 4096x4352\n", logAverage[0],
                logAverage[1]);
    EXPECT_GT(logAverage[0], 0.05);
    EXPECT_LT(logAverage[0], 0.9);  // not the 1.0 an average over no lit pixel falls back to
    EXPECT_NEAR(logAverage[1], logAverage[0], 0.01 * logAverage[0]);
}

}  // namespace lpv::test
