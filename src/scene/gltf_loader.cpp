#include "scene/gltf_loader.h"

#include <algorithm>
#include <cstdio>
#include <chrono>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/gtx/component_wise.hpp>
#include <nlohmann/json.hpp>
#include <tiny_gltf.h>

#include "core/input_error.h"
#include "core/json_limits.h"
#include "scene/gltf_accessors.h"
#include "scene/gltf_textures.h"
#include "scene/mesh_geometry.h"

namespace lpv {

namespace {

// Newest minVersion accepted: this is a glTF 2.0 loader, and the spec asks a loader to refuse
// an asset whose minVersion is newer than the version it implements. `version` 2.x loads.
// External files a glTF names (buffers, images) are read up to this size; larger ones are refused
// (a buffer) or fall back to white (an image) with the reason, instead of an unbounded allocation.
constexpr uintmax_t kMaxExternalFileBytes = uintmax_t(2) << 30;  // 2 GiB

// tinygltf's file callbacks, bounded: only regular files exist (an image URI naming a folder used
// to be opened, sized as a huge file and end in std::bad_alloc), and none is read past
// kMaxExternalFileBytes.
bool regularFileExists(const std::string& path, void*) {
    std::error_code ec;
    return std::filesystem::is_regular_file(path, ec);
}

bool readBoundedFile(std::vector<unsigned char>* out, std::string* err, const std::string& path, void*) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) {
        if (err) *err += "'" + path + "' is not a regular file\n";
        return false;
    }
    const uintmax_t size = std::filesystem::file_size(path, ec);
    if (ec || size > kMaxExternalFileBytes) {
        if (err) *err += "'" + path + "' is larger than 2 GiB\n";
        return false;
    }
    std::ifstream file(path, std::ios::binary);
    out->resize(size_t(size));
    if (size > 0 && !file.read(reinterpret_cast<char*>(out->data()), std::streamsize(size))) {
        if (err) *err += "'" + path + "' could not be read\n";
        return false;
    }
    return true;
}

// World coordinates beyond this overflow float products downstream; fields of view below this
// make a projection whose scale is not a finite float.
constexpr float kMaxWorldCoordinate = 1e15f;
constexpr double kMinYfov = 1e-4;

std::string shortNumber(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3g", value);
    return text;
}

constexpr int kMaxMinVersionMajor = 2;
constexpr int kMaxMinVersionMinor = 0;
const std::set<std::string> kSupportedRequiredExtensions = {"KHR_lights_punctual"};

struct PrimitiveRange {
    uint32_t firstIndex = 0;
    uint32_t indexCount = 0;
    int32_t vertexOffset = 0;
    uint32_t vertexCount = 0;
    uint32_t materialIndex = 0;
    Topology topology = Topology::Triangles;
};

// Splits "2.1" into {2, 1}; returns false when the text is not <major>.<minor>.
bool parseVersion(const std::string& text, int& major, int& minor) {
    const char* begin = text.data();
    const char* end = begin + text.size();
    auto [afterMajor, e1] = std::from_chars(begin, end, major);
    if (e1 != std::errc() || afterMajor == end || *afterMajor != '.') return false;
    auto [afterMinor, e2] = std::from_chars(afterMajor + 1, end, minor);
    return e2 == std::errc() && afterMinor == end;
}

std::string percentDecode(const std::string& uri) {
    std::string out;
    for (size_t i = 0; i < uri.size(); ++i) {
        int value = 0;
        if (uri[i] == '%' && i + 2 < uri.size() &&
            std::from_chars(uri.data() + i + 1, uri.data() + i + 3, value, 16).ptr == uri.data() + i + 3) {
            out.push_back(char(value));
            i += 2;
        } else {
            out.push_back(uri[i]);
        }
    }
    return out;
}

std::string firstLine(const std::string& text) {
    const size_t end = text.find('\n');
    return end == std::string::npos ? text : text.substr(0, end);
}

uint32_t readLe32(const std::vector<uint8_t>& bytes, size_t offset) {
    uint32_t value;
    std::memcpy(&value, bytes.data() + offset, 4);  // GLB is little-endian, as is every target
    return value;
}

class GltfLoader {
public:
    GltfLoader(const std::string& path, const SceneLoadOptions& options, Scene& scene)
        : path_(path), options_(options), scene_(scene) {}

    void load() {
        const auto start = std::chrono::steady_clock::now();
        scene_.sourcePath = path_;
        readFileAndCheckHeader();
        parseModel();
        placeNodes();
        if (scene_.draws.empty()) fail("nothing to draw (the scene's meshes are empty)");
        std::vector<std::string> textureWarnings;
        decodeGltfTextures(model_, textureRequests_, scene_.textures, textureWarnings);
        for (const std::string& text : textureWarnings) warn(text);

        LoadStats& stats = scene_.stats;
        for (const Draw& draw : scene_.draws)
            if (draw.topology == Topology::Triangles) stats.triangleCount += draw.indexCount / 3;
        stats.drawCount = uint32_t(scene_.draws.size());
        stats.textureCount = uint32_t(scene_.textures.size());
        stats.materialCount = uint32_t(scene_.materials.size());
        stats.loadSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }

private:
    [[noreturn]] void fail(const std::string& text) const { throw InputError(path_ + ": " + text); }

    void warn(const std::string& text) {
        if (!warned_.insert(text).second) return;
        std::cerr << "warning: " << escapeControlCharacters(path_ + ": " + text) << "\n";
        scene_.warnings.push_back(path_ + ": " + text);
    }

    // ---- file, container and version checks (before tinygltf sees the file)

    void readFileAndCheckHeader() {
        std::error_code ec;
        if (!std::filesystem::is_regular_file(path_, ec)) fail("file not found (or not a regular file)");
        std::ifstream file(path_, std::ios::binary);
        if (!file) fail("cannot open file");
        bytes_.assign(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>());
        if (file.bad()) fail("read error");
        if (bytes_.size() > 0xFFFFFFFFu) fail("file larger than 4 GiB");

        isBinary_ = bytes_.size() >= 4 && std::memcmp(bytes_.data(), "glTF", 4) == 0;
        std::string jsonText;
        if (isBinary_) {
            if (bytes_.size() < 20) fail("truncated GLB header");
            if (readLe32(bytes_, 4) != 2) fail("GLB container version " + std::to_string(readLe32(bytes_, 4)) + " is not 2");
            const uint32_t length = readLe32(bytes_, 8);
            const uint32_t chunkLength = readLe32(bytes_, 12);
            if (length > bytes_.size()) fail("GLB header length exceeds the file size");
            if (readLe32(bytes_, 16) != 0x4E4F534Au) fail("GLB first chunk is not JSON");
            if (uint64_t(chunkLength) + 20 > length) fail("GLB JSON chunk exceeds the file");
            jsonText.assign(reinterpret_cast<const char*>(bytes_.data()) + 20, chunkLength);
        } else {
            jsonText.assign(reinterpret_cast<const char*>(bytes_.data()), bytes_.size());
        }

        if (jsonNestingDepth(jsonText) > kMaxJsonNesting)
            fail("JSON nested more than " + std::to_string(kMaxJsonNesting) + " levels deep");
        nlohmann::json json;
        try {
            json = nlohmann::json::parse(jsonText);
        } catch (const nlohmann::json::exception& e) {
            fail(std::string("malformed JSON: ") + e.what());
        }
        if (!json.is_object()) fail("malformed glTF: the top level is not a JSON object");
        checkVersion(json);
        checkRequiredExtensions(json);
        checkBufferFiles(json);
        checkFilesStayInFolder(json);
    }

    // Calls visit(index, uri) for every entry of json[kind] ("buffers", "images") that names an
    // external file: a string uri that is not a data URI.
    template <typename Visit>
    static void forEachFileUri(const nlohmann::json& json, const char* kind, Visit visit) {
        const auto list = json.find(kind);
        if (list == json.end() || !list->is_array()) return;
        for (size_t i = 0; i < list->size(); ++i) {
            const auto& entry = (*list)[i];
            if (!entry.is_object() || !entry.contains("uri") || !entry["uri"].is_string()) continue;
            const std::string uri = entry["uri"];
            if (uri.rfind("data:", 0) != 0) visit(i, uri);
        }
    }

    // glTF allows URIs that leave the scene's folder; a scene from elsewhere should not read files
    // its folder does not hold without saying so.
    void checkFilesStayInFolder(const nlohmann::json& json) {
        for (const char* kind : {"buffers", "images"}) {
            forEachFileUri(json, kind, [&](size_t i, const std::string& uri) {
                const std::filesystem::path relative = std::filesystem::path(percentDecode(uri)).lexically_normal();
                const bool outside = relative.is_absolute() || relative.has_root_name() ||
                                     (!relative.empty() && *relative.begin() == "..");
                if (!outside) return;
                const std::string what = std::string(kind == std::string("buffers") ? "buffer " : "image ") +
                                         std::to_string(i) + " file '" + uri + "' lies outside the scene's folder";
                if (options_.strict) fail(what + " (refused with --strict)");
                warn(what);
            });
        }
    }

    void checkVersion(const nlohmann::json& json) {
        const auto asset = json.find("asset");
        if (asset == json.end() || !asset->is_object() || !asset->contains("version") || !(*asset)["version"].is_string())
            fail("missing asset.version");
        const std::string version = (*asset)["version"];
        int major = 0, minor = 0;
        if (!parseVersion(version, major, minor)) fail("asset.version '" + version + "' is not <major>.<minor>");
        if (major != 2) fail("unsupported glTF version " + version + " (this loader reads 2.x)");
        if (asset->contains("minVersion")) {
            const auto& minVersionValue = (*asset)["minVersion"];
            const std::string minVersion = minVersionValue.is_string() ? minVersionValue.get<std::string>() : "?";
            int minMajor = 0, minMinor = 0;
            if (!parseVersion(minVersion, minMajor, minMinor)) fail("asset.minVersion '" + minVersion + "' is not <major>.<minor>");
            if (minMajor > kMaxMinVersionMajor || (minMajor == kMaxMinVersionMajor && minMinor > kMaxMinVersionMinor))
                fail("asset.minVersion " + minVersion + " is newer than this loader supports (" +
                     std::to_string(kMaxMinVersionMajor) + "." + std::to_string(kMaxMinVersionMinor) + ")");
        }
    }

    void checkRequiredExtensions(const nlohmann::json& json) {
        const auto required = json.find("extensionsRequired");
        if (required == json.end()) return;
        if (!required->is_array()) fail("extensionsRequired is not an array");
        for (const auto& name : *required) {
            if (!name.is_string()) fail("extensionsRequired holds a non-string entry");
            if (!kSupportedRequiredExtensions.count(name.get<std::string>()))
                fail("required extension " + name.get<std::string>() + " is not supported");
        }
    }

    // tinygltf's own message for a missing buffer file is split over several lines; this one
    // names the buffer and the file.
    void checkBufferFiles(const nlohmann::json& json) {
        forEachFileUri(json, "buffers", [&](size_t i, const std::string& uri) {
            std::error_code ec;
            if (!std::filesystem::is_regular_file(baseDir() / percentDecode(uri), ec))
                fail("buffer " + std::to_string(i) + " file '" + uri + "' not found");
        });
    }

    std::filesystem::path baseDir() const {
        const std::filesystem::path parent = std::filesystem::path(path_).parent_path();
        return parent.empty() ? std::filesystem::path(".") : parent;
    }

    void parseModel() {
        tinygltf::TinyGLTF gltf;
        gltf.SetImageLoader(&keepEncodedImage, nullptr);
        gltf.SetFsCallbacks({&regularFileExists, &tinygltf::ExpandFilePath, &readBoundedFile, &tinygltf::WriteWholeFile, nullptr});
        std::string err, tinyWarn;  // tinygltf's warnings are only about images, reported by us
        const std::string base = baseDir().string();
        bool ok;
        if (isBinary_) {
            ok = gltf.LoadBinaryFromMemory(&model_, &err, &tinyWarn, bytes_.data(), unsigned(bytes_.size()), base);
        } else {
            ok = gltf.LoadASCIIFromString(&model_, &err, &tinyWarn, reinterpret_cast<const char*>(bytes_.data()),
                                          unsigned(bytes_.size()), base);
        }
        if (!ok) fail(firstLine(err.empty() ? (tinyWarn.empty() ? std::string("tinygltf could not parse the file") : tinyWarn) : err));
        bytes_.clear();
        bytes_.shrink_to_fit();
        if (!model_.skins.empty() || !model_.animations.empty()) warn("skins and animations are ignored (static pose)");
    }

    // ---- node hierarchy

    glm::mat4 localTransform(const tinygltf::Node& node, int index) const {
        auto finite = [](const std::vector<double>& values) {
            for (double v : values)
                if (!std::isfinite(v)) return false;
            return true;
        };
        const std::string name = "node " + std::to_string(index);
        if (!finite(node.matrix) || !finite(node.translation) || !finite(node.rotation) || !finite(node.scale))
            fail(name + " has a non-finite transform");
        if (node.matrix.size() == 16) {
            glm::mat4 m;
            for (int i = 0; i < 16; ++i) glm::value_ptr(m)[i] = float(node.matrix[size_t(i)]);  // column-major, as glTF
            return m;
        }
        if (!node.matrix.empty()) fail(name + " matrix does not have 16 numbers");
        glm::mat4 m(1.0f);
        if (node.translation.size() == 3)
            m = glm::translate(m, glm::vec3(node.translation[0], node.translation[1], node.translation[2]));
        if (node.rotation.size() == 4) {
            glm::quat q(float(node.rotation[3]), float(node.rotation[0]), float(node.rotation[1]), float(node.rotation[2]));
            if (glm::length(q) > 0.0f) m *= glm::mat4_cast(glm::normalize(q));
        }
        if (node.scale.size() == 3) m = glm::scale(m, glm::vec3(node.scale[0], node.scale[1], node.scale[2]));
        return m;
    }

    std::vector<int> rootNodes() const {
        const int nodeCount = int(model_.nodes.size());
        auto checked = [&](const std::vector<int>& nodes, const std::string& owner) {
            for (int n : nodes)
                if (n < 0 || n >= nodeCount) fail(owner + " refers to missing node " + std::to_string(n));
            return nodes;
        };
        if (model_.defaultScene >= 0) {
            if (size_t(model_.defaultScene) >= model_.scenes.size())
                fail("default scene " + std::to_string(model_.defaultScene) + " does not exist");
            return checked(model_.scenes[size_t(model_.defaultScene)].nodes, "scene " + std::to_string(model_.defaultScene));
        }
        if (!model_.scenes.empty()) return checked(model_.scenes[0].nodes, "scene 0");
        std::vector<bool> isChild(model_.nodes.size(), false);
        for (size_t i = 0; i < model_.nodes.size(); ++i)
            for (int child : checked(model_.nodes[i].children, "node " + std::to_string(i))) isChild[size_t(child)] = true;
        std::vector<int> roots;
        for (int i = 0; i < nodeCount; ++i)
            if (!isChild[size_t(i)]) roots.push_back(i);
        return roots;
    }

    void placeNodes() {
        std::vector<std::pair<int, glm::mat4>> stack;
        const std::vector<int> roots = rootNodes();
        for (auto it = roots.rbegin(); it != roots.rend(); ++it) stack.emplace_back(*it, glm::mat4(1.0f));
        std::vector<bool> visited(model_.nodes.size(), false);
        while (!stack.empty()) {
            const auto [index, parentWorld] = stack.back();
            stack.pop_back();
            if (visited[size_t(index)]) {
                warn("node " + std::to_string(index) + " is reached twice (a cycle or two parents); placed once");
                continue;
            }
            visited[size_t(index)] = true;
            ++scene_.stats.nodeCount;
            const tinygltf::Node& node = model_.nodes[size_t(index)];
            const glm::mat4 world = parentWorld * localTransform(node, index);
            if (node.mesh >= 0) placeMesh(node.mesh, world);
            if (node.camera >= 0) placeCamera(node.camera, world);
            placeLight(node, index, world);
            for (auto it = node.children.rbegin(); it != node.children.rend(); ++it) {
                if (*it < 0 || size_t(*it) >= model_.nodes.size())
                    fail("node " + std::to_string(index) + " refers to missing child " + std::to_string(*it));
                stack.emplace_back(*it, world);
            }
        }
    }

    void placeMesh(int meshIndex, const glm::mat4& worldFromObject) {
        if (size_t(meshIndex) >= model_.meshes.size()) fail("mesh " + std::to_string(meshIndex) + " does not exist");
        const std::vector<PrimitiveRange>& ranges = meshRanges(meshIndex);
        if (ranges.empty()) return;
        const uint32_t transformIndex = uint32_t(scene_.worldFromObject.size());
        scene_.worldFromObject.push_back(worldFromObject);
        for (const PrimitiveRange& range : ranges) {
            Draw draw;
            draw.firstIndex = range.firstIndex;
            draw.indexCount = range.indexCount;
            draw.vertexOffset = range.vertexOffset;
            draw.transformIndex = transformIndex;
            draw.materialIndex = range.materialIndex;
            draw.topology = range.topology;
            scene_.draws.push_back(draw);

            // Exact world-space bounds from the vertices (cheap next to parsing them).
            Aabb box;
            const gpu::Vertex* first = scene_.vertices.data() + range.vertexOffset;
            for (uint32_t i = 0; i < range.vertexCount; ++i)
                box.extend(glm::vec3(worldFromObject * glm::vec4(first[i].position, 1.0f)));
            BoundingSphere sphere;
            sphere.center = box.center();
            float radiusSquared = 0.0f;
            for (uint32_t i = 0; i < range.vertexCount; ++i) {
                const glm::vec3 p(worldFromObject * glm::vec4(first[i].position, 1.0f));
                const glm::vec3 d = p - sphere.center;
                radiusSquared = std::max(radiusSquared, glm::dot(d, d));
            }
            sphere.radius = std::sqrt(radiusSquared);
            // Finite but huge coordinates (1e38) overflow the float arithmetic downstream (squared
            // distances, projections) into a black frame; refuse them with the node's name.
            const float largest = std::max(glm::compMax(glm::abs(box.min)), glm::compMax(glm::abs(box.max)));
            if (!(largest <= kMaxWorldCoordinate) || !std::isfinite(sphere.radius))
                fail("mesh " + std::to_string(meshIndex) + ": a vertex lies at " + shortNumber(largest) +
                     " in world space, beyond +-1e15 (the renderer computes in 32-bit float; scale the scene down)");
            scene_.drawAabbs.push_back(box);
            scene_.drawBounds.push_back(sphere);
            scene_.bounds.extend(box);
        }
    }

    void placeCamera(int cameraIndex, const glm::mat4& world) {
        if (size_t(cameraIndex) >= model_.cameras.size()) fail("camera " + std::to_string(cameraIndex) + " does not exist");
        const tinygltf::Camera& camera = model_.cameras[size_t(cameraIndex)];
        if (camera.type == "orthographic") {
            warn("orthographic cameras are skipped");
            return;
        }
        if (camera.type != "perspective") {
            warn("camera " + std::to_string(cameraIndex) + " has unknown type '" + camera.type + "'; skipped");
            return;
        }
        const tinygltf::PerspectiveCamera& p = camera.perspective;
        const std::string name = "camera " + std::to_string(cameraIndex);
        if (!(p.yfov >= kMinYfov && p.yfov < 3.14159)) fail(name + " yfov must be in [1e-4, pi) radians");
        if (!(p.znear > 0.0)) fail(name + " znear must be > 0");
        if (!(p.zfar == 0.0 || p.zfar > p.znear)) fail(name + " zfar must be 0 (infinite) or greater than znear");
        if (!(p.aspectRatio >= 0.0) || !std::isfinite(p.aspectRatio)) fail(name + " aspectRatio must be > 0");

        // Remove scale (and shear) but keep the view axis: z first, then x, then y.
        const glm::vec3 z = glm::normalize(glm::vec3(world[2]));
        const glm::vec3 x = glm::normalize(glm::cross(glm::vec3(world[1]), z));
        const glm::vec3 y = glm::cross(z, x);
        if (!std::isfinite(x.x + x.y + x.z + z.x + z.y + z.z)) fail(name + " node transform is degenerate");
        Camera out;
        out.name = camera.name.empty() ? name : camera.name;
        out.worldFromView = glm::mat4(glm::vec4(x, 0), glm::vec4(y, 0), glm::vec4(z, 0), world[3]);
        out.yfov = float(p.yfov);
        out.aspectRatio = float(p.aspectRatio);
        out.znear = float(p.znear);
        out.zfar = float(p.zfar);
        scene_.cameras.push_back(out);
    }

    void placeLight(const tinygltf::Node& node, int nodeIndex, const glm::mat4& world) {
        const auto extension = node.extensions.find("KHR_lights_punctual");
        if (extension == node.extensions.end() || !extension->second.Has("light")) return;
        const tinygltf::Value& lightValue = extension->second.Get("light");
        const int index = lightValue.IsNumber() ? lightValue.GetNumberAsInt() : -1;
        if (index < 0 || size_t(index) >= model_.lights.size())
            fail("node " + std::to_string(nodeIndex) + " refers to missing light " + std::to_string(index));
        const tinygltf::Light& light = model_.lights[size_t(index)];
        Light out;
        out.name = light.name.empty() ? "light " + std::to_string(index) : light.name;
        if (light.type == "directional") out.type = LightType::Directional;
        else if (light.type == "spot") out.type = LightType::Spot;
        else if (light.type == "point") out.type = LightType::Point;
        else {
            warn("light " + std::to_string(index) + " has unknown type '" + light.type + "'; skipped");
            return;
        }
        if (light.color.size() == 3) out.color = glm::vec3(light.color[0], light.color[1], light.color[2]);
        out.intensity = float(light.intensity);
        out.range = float(light.range);
        // As float: a double such as 1e39 is finite in the file but infinite on the GPU.
        if (!(out.intensity >= 0.0f) || !std::isfinite(out.intensity) || !(out.range >= 0.0f) || !std::isfinite(out.range))
            fail("light " + std::to_string(index) + " has a negative or non-finite intensity or range");
        if (!glm::all(glm::greaterThanEqual(out.color, glm::vec3(0.0f))) || !std::isfinite(out.color.r + out.color.g + out.color.b))
            fail("light " + std::to_string(index) + " has a negative or non-finite color");
        if (!std::isfinite(float(light.spot.innerConeAngle)) || !std::isfinite(float(light.spot.outerConeAngle)))
            fail("light " + std::to_string(index) + " has non-finite cone angles");
        if (out.type == LightType::Spot) {
            const float halfPi = 1.5707963268f;
            out.outerConeAngle = std::clamp(float(light.spot.outerConeAngle), 1e-4f, halfPi);
            out.innerConeAngle = std::clamp(float(light.spot.innerConeAngle), 0.0f, out.outerConeAngle * 0.999f);
            if (out.outerConeAngle != float(light.spot.outerConeAngle) || out.innerConeAngle != float(light.spot.innerConeAngle))
                warn("light " + std::to_string(index) + " cone angles clamped to 0 <= inner < outer <= pi/2");
        }
        out.position = glm::vec3(world[3]);
        const glm::vec3 direction = glm::vec3(world * glm::vec4(0, 0, -1, 0));
        if (!(glm::length(direction) > 0.0f)) fail("light " + std::to_string(index) + " node transform is degenerate");
        out.direction = glm::normalize(direction);
        scene_.lights.push_back(out);
    }

    // ---- meshes, materials

    const std::vector<PrimitiveRange>& meshRanges(int meshIndex) {
        auto cached = meshCache_.find(meshIndex);
        if (cached != meshCache_.end()) return cached->second;
        std::vector<PrimitiveRange>& ranges = meshCache_[meshIndex];
        const tinygltf::Mesh& mesh = model_.meshes[size_t(meshIndex)];
        for (size_t p = 0; p < mesh.primitives.size(); ++p) {
            const std::string what = "mesh " + std::to_string(meshIndex) +
                                     (mesh.name.empty() ? "" : " '" + mesh.name + "'") + " primitive " + std::to_string(p);
            PrimitiveRange range;
            if (convertPrimitive(mesh.primitives[p], what, range)) ranges.push_back(range);
        }
        return ranges;
    }

    bool convertPrimitive(const tinygltf::Primitive& primitive, const std::string& what, PrimitiveRange& range) {
        const int mode = primitive.mode < 0 ? TINYGLTF_MODE_TRIANGLES : primitive.mode;
        TriangleMode triangleMode = TriangleMode::List;
        LineMode lineMode = LineMode::List;
        range.topology = Topology::Triangles;
        switch (mode) {
            case TINYGLTF_MODE_TRIANGLES: triangleMode = TriangleMode::List; break;
            case TINYGLTF_MODE_TRIANGLE_STRIP: triangleMode = TriangleMode::Strip; break;
            case TINYGLTF_MODE_TRIANGLE_FAN: triangleMode = TriangleMode::Fan; break;
            case TINYGLTF_MODE_POINTS: range.topology = Topology::Points; break;
            case TINYGLTF_MODE_LINE: range.topology = Topology::Lines; lineMode = LineMode::List; break;
            case TINYGLTF_MODE_LINE_STRIP: range.topology = Topology::Lines; lineMode = LineMode::Strip; break;
            case TINYGLTF_MODE_LINE_LOOP: range.topology = Topology::Lines; lineMode = LineMode::Loop; break;
            default: warn("primitives of unknown mode " + std::to_string(mode) + " are skipped"); return false;
        }
        const bool triangles = range.topology == Topology::Triangles;
        auto attribute = [&](const char* name) {
            const auto it = primitive.attributes.find(name);
            return it == primitive.attributes.end() ? -1 : it->second;
        };
        const int positionAccessor = attribute("POSITION");
        if (positionAccessor < 0) fail(what + " has no POSITION");
        const AccessorView positions = resolveAccessor(model_, positionAccessor, 3, path_, what + " POSITION");
        const size_t vertexCount = positions.count;
        readAccessorFloats(positions, 3, 0.0f, floats_);
        vertices_.assign(vertexCount, gpu::Vertex{glm::vec3(0.0f), 0.0f, glm::vec3(0.0f), 0.0f, glm::vec4(0.0f)});
        for (size_t i = 0; i < vertexCount; ++i) {
            const glm::vec3 p(floats_[3 * i], floats_[3 * i + 1], floats_[3 * i + 2]);
            if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
                fail(what + " POSITION " + std::to_string(i) + " is NaN or infinite");
            vertices_[i].position = p;
        }

        auto readAttribute = [&](const char* name, int components) {
            const int accessor = attribute(name);
            if (accessor < 0) return false;
            const AccessorView view = resolveAccessor(model_, accessor, components, path_, what + " " + name);
            if (view.count != vertexCount)
                fail(what + " " + name + " has " + std::to_string(view.count) + " elements, POSITION has " +
                     std::to_string(vertexCount));
            readAccessorFloats(view, components, 0.0f, floats_);
            return true;
        };
        const bool hasNormals = readAttribute("NORMAL", 3);
        if (hasNormals) {
            for (size_t i = 0; i < vertexCount; ++i) {
                const glm::vec3 n(floats_[3 * i], floats_[3 * i + 1], floats_[3 * i + 2]);
                const float length = glm::length(n);
                vertices_[i].normal = length > 0.0f && std::isfinite(length) ? n / length : glm::vec3(0, 0, 1);
            }
        }
        const bool hasUvs = readAttribute("TEXCOORD_0", 2);
        if (hasUvs) {
            for (size_t i = 0; i < vertexCount; ++i) {
                vertices_[i].u = std::isfinite(floats_[2 * i]) ? floats_[2 * i] : 0.0f;
                vertices_[i].v = std::isfinite(floats_[2 * i + 1]) ? floats_[2 * i + 1] : 0.0f;
            }
        }
        const bool hasTangents = readAttribute("TANGENT", 4);
        if (hasTangents) {
            for (size_t i = 0; i < vertexCount; ++i) {
                const glm::vec3 t(floats_[4 * i], floats_[4 * i + 1], floats_[4 * i + 2]);
                const float length = glm::length(t);
                const glm::vec3 unit = length > 0.0f && std::isfinite(length) ? t / length : glm::vec3(1, 0, 0);
                vertices_[i].tangent = glm::vec4(unit, floats_[4 * i + 3] < 0.0f ? -1.0f : 1.0f);
            }
        }
        if (attribute("COLOR_0") >= 0) warn("vertex colours (COLOR_0) are ignored");
        if (!primitive.targets.empty()) warn("morph targets are ignored");

        if (primitive.indices >= 0) {
            const AccessorView view = resolveAccessor(model_, primitive.indices, 1, path_, what + " indices");
            readAccessorIndices(view, path_, what + " indices", indices_);
            for (uint32_t index : indices_)
                if (index >= vertexCount)
                    fail(what + " index " + std::to_string(index) + " is out of range (" + std::to_string(vertexCount) +
                         " vertices)");
        } else {
            indices_.resize(vertexCount);
            for (size_t i = 0; i < vertexCount; ++i) indices_[i] = uint32_t(i);
        }
        // triangles_ holds the primitive's list in its topology (triangles, lines or points).
        triangles_.clear();
        if (range.topology == Topology::Points)
            triangles_ = indices_;
        else if (range.topology == Topology::Lines)
            appendLineList(lineMode, indices_, triangles_);
        else
            appendTriangleList(triangleMode, indices_, triangles_);
        if (triangles_.empty()) return false;

        range.materialIndex = sceneMaterial(primitive.material);
        // Points and lines without normals keep a zero normal: the shaders draw them unlit.
        if (!hasNormals && triangles) unweldWithFlatNormals(vertices_, triangles_);
        if (triangles && !hasTangents && hasUvs && scene_.materials[range.materialIndex].normalTexture >= 0)
            computeTangents(vertices_, triangles_);

        if (scene_.vertices.size() + vertices_.size() > size_t(INT32_MAX) ||
            scene_.indices.size() + triangles_.size() > size_t(UINT32_MAX))
            fail("too many vertices or indices for 32-bit draws");
        range.firstIndex = uint32_t(scene_.indices.size());
        range.indexCount = uint32_t(triangles_.size());
        range.vertexOffset = int32_t(scene_.vertices.size());
        range.vertexCount = uint32_t(vertices_.size());
        scene_.vertices.insert(scene_.vertices.end(), vertices_.begin(), vertices_.end());
        scene_.indices.insert(scene_.indices.end(), triangles_.begin(), triangles_.end());
        return true;
    }

    uint32_t sceneMaterial(int gltfIndex) {
        if (gltfIndex < 0) {
            if (defaultMaterial_ < 0) {
                defaultMaterial_ = int(scene_.materials.size());
                Material material;  // the glTF default material (scene.h's defaults)
                material.name = "default";
                scene_.materials.push_back(material);
            }
            return uint32_t(defaultMaterial_);
        }
        if (size_t(gltfIndex) >= model_.materials.size()) fail("material " + std::to_string(gltfIndex) + " does not exist");
        const auto found = materialMap_.find(gltfIndex);
        if (found != materialMap_.end()) return found->second;

        const tinygltf::Material& m = model_.materials[size_t(gltfIndex)];
        const std::string what = "material " + std::to_string(gltfIndex);
        Material out;
        out.name = m.name.empty() ? what : m.name;
        const std::vector<double>& factor = m.pbrMetallicRoughness.baseColorFactor;
        if (factor.size() != 4) fail(what + " baseColorFactor does not have 4 numbers");
        out.baseColorFactor = glm::vec4(factor[0], factor[1], factor[2], factor[3]);
        // Checked as floats (1e39 is finite as a double, infinite on the GPU).
        const float numbers[] = {out.baseColorFactor.r, out.baseColorFactor.g, out.baseColorFactor.b, out.baseColorFactor.a,
                                 float(m.pbrMetallicRoughness.metallicFactor), float(m.pbrMetallicRoughness.roughnessFactor),
                                 float(m.alphaCutoff), float(m.normalTexture.scale)};
        for (float v : numbers)
            if (!std::isfinite(v)) fail(what + " has a non-finite factor (baseColorFactor, metallic, roughness, alphaCutoff or normal scale)");
        const glm::vec4 clamped = glm::clamp(out.baseColorFactor, glm::vec4(0.0f), glm::vec4(1.0f));
        if (clamped != out.baseColorFactor) warn(what + " baseColorFactor clamped to [0, 1]");
        out.baseColorFactor = clamped;
        out.metallic = std::clamp(float(m.pbrMetallicRoughness.metallicFactor), 0.0f, 1.0f);
        out.roughness = std::clamp(float(m.pbrMetallicRoughness.roughnessFactor), 0.0f, 1.0f);
        if (m.alphaMode == "MASK") {
            out.alphaMode = AlphaMode::Mask;
            out.alphaCutoff = float(m.alphaCutoff);
        } else if (m.alphaMode == "BLEND") {
            out.alphaMode = AlphaMode::Mask;
            out.alphaCutoff = 0.5f;
            warn("alphaMode BLEND is loaded as MASK with alphaCutoff 0.5");
        } else if (m.alphaMode != "OPAQUE") {
            warn(what + " has unknown alphaMode '" + m.alphaMode + "'; treated as OPAQUE");
        }
        out.doubleSided = m.doubleSided;
        const tinygltf::TextureInfo& baseColor = m.pbrMetallicRoughness.baseColorTexture;
        if (baseColor.index >= 0) {
            out.baseColorTexture = textureSlot(baseColor.index, true, what);
            if (baseColor.texCoord != 0) warn("only TEXCOORD_0 is used; other texCoord sets are ignored");
        }
        if (m.normalTexture.index >= 0) {
            out.normalTexture = textureSlot(m.normalTexture.index, false, what);
            out.normalScale = float(m.normalTexture.scale);
            if (m.normalTexture.texCoord != 0) warn("only TEXCOORD_0 is used; other texCoord sets are ignored");
        }
        warnIgnoredMaterialInputs(m, what, out);
        const uint32_t index = uint32_t(scene_.materials.size());
        scene_.materials.push_back(out);
        materialMap_[gltfIndex] = index;
        return index;
    }

    // What a material names that this renderer does not draw: said once per material, so that
    // a published model never renders differently from its file without a word.
    void warnIgnoredMaterialInputs(const tinygltf::Material& m, const std::string& what, const Material& used) {
        char factors[64];
        std::snprintf(factors, sizeof factors, "metallic %g, roughness %g", used.metallic, used.roughness);
        if (m.pbrMetallicRoughness.metallicRoughnessTexture.index >= 0)
            warn(what + " metallicRoughnessTexture is ignored; its factors (" + factors + ") are used");
        if (m.occlusionTexture.index >= 0) warn(what + " occlusionTexture is ignored");
        const std::vector<double>& emissive = m.emissiveFactor;
        const bool emits = std::any_of(emissive.begin(), emissive.end(), [](double v) { return v != 0.0; });
        if (emits || m.emissiveTexture.index >= 0) warn(what + " emission (emissiveFactor, emissiveTexture) is not rendered");
        for (const auto& [name, value] : m.extensions) warn(what + " extension " + name + " is ignored");
        for (const auto* texture : {&m.pbrMetallicRoughness.baseColorTexture.extensions, &m.normalTexture.extensions})
            for (const auto& [name, value] : *texture) warn(what + " texture extension " + name + " is ignored");
    }

    int textureSlot(int gltfTexture, bool srgb, const std::string& what) {
        if (size_t(gltfTexture) >= model_.textures.size())
            fail(what + " refers to missing texture " + std::to_string(gltfTexture));
        const auto key = std::make_pair(gltfTexture, srgb);
        const auto found = textureMap_.find(key);
        if (found != textureMap_.end()) return found->second;
        const int slot = int(textureRequests_.size());
        textureRequests_.push_back(TextureRequest{gltfTexture, srgb});
        textureMap_[key] = slot;
        return slot;
    }

    std::string path_;
    SceneLoadOptions options_;
    Scene& scene_;
    std::vector<uint8_t> bytes_;
    bool isBinary_ = false;
    tinygltf::Model model_;
    std::set<std::string> warned_;
    std::map<int, std::vector<PrimitiveRange>> meshCache_;
    std::map<int, uint32_t> materialMap_;
    int defaultMaterial_ = -1;
    std::map<std::pair<int, bool>, int> textureMap_;
    std::vector<TextureRequest> textureRequests_;
    // Scratch arrays reused by every primitive (no per-vertex allocation).
    std::vector<float> floats_;
    std::vector<gpu::Vertex> vertices_;
    std::vector<uint32_t> indices_;
    std::vector<uint32_t> triangles_;
};

}  // namespace

Scene loadGltfScene(const std::string& path, const SceneLoadOptions& options) {
    Scene scene;
    GltfLoader(path, options, scene).load();
    return scene;
}

}  // namespace lpv
