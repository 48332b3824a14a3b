#include "scene/gltf_textures.h"

#include <algorithm>
#include <atomic>
#include <climits>
#include <cstring>
#include <map>
#include <thread>

#include <tiny_gltf.h>

namespace lpv {

namespace {

struct DecodedImage {
    bool ok = false;
    uint32_t width = 0;
    uint32_t height = 0;
    std::vector<uint8_t> rgba;
    std::string problem;  // why it failed, for the warning
};

std::string imageLabel(const tinygltf::Image& image, int index) {
    if (!image.uri.empty() && image.uri.rfind("data:", 0) != 0) return "'" + image.uri + "'";
    if (!image.name.empty()) return "'" + image.name + "'";
    return std::to_string(index);
}

DecodedImage decodeImage(const tinygltf::Model& model, int imageIndex) {
    DecodedImage result;
    const tinygltf::Image& image = model.images[size_t(imageIndex)];
    const unsigned char* bytes = nullptr;
    size_t size = 0;
    if (image.bufferView >= 0) {
        if (size_t(image.bufferView) >= model.bufferViews.size()) {
            result.problem = "refers to missing bufferView " + std::to_string(image.bufferView);
            return result;
        }
        const tinygltf::BufferView& view = model.bufferViews[size_t(image.bufferView)];
        if (view.buffer < 0 || size_t(view.buffer) >= model.buffers.size() ||
            view.byteOffset > model.buffers[size_t(view.buffer)].data.size() ||
            view.byteLength > model.buffers[size_t(view.buffer)].data.size() - view.byteOffset) {
            result.problem = "bufferView " + std::to_string(image.bufferView) + " is outside its buffer";
            return result;
        }
        bytes = model.buffers[size_t(view.buffer)].data.data() + view.byteOffset;
        size = view.byteLength;
    } else {
        bytes = image.image.data();
        size = image.image.size();
    }
    if (size == 0) {
        result.problem = "file not found or empty";
        return result;
    }
    if (size > size_t(INT_MAX)) {
        result.problem = "is too large";
        return result;
    }

    tinygltf::Image decoded;
    std::string err, warn;
    // user_data nullptr: tinygltf's default options, which expand every image to 4 channels.
    if (!tinygltf::LoadImageData(&decoded, imageIndex, &err, &warn, 0, 0, bytes, int(size), nullptr) ||
        decoded.width <= 0 || decoded.height <= 0 || decoded.component != 4) {
        result.problem = "could not be decoded (not a PNG/JPEG/BMP/TGA stb can read?)";
        return result;
    }
    const size_t texels = size_t(decoded.width) * size_t(decoded.height);
    if (decoded.bits == 16) {
        result.rgba.resize(texels * 4);
        for (size_t i = 0; i < texels * 4; ++i) {
            uint16_t value;
            std::memcpy(&value, decoded.image.data() + 2 * i, 2);
            result.rgba[i] = uint8_t((uint32_t(value) * 255u + 32767u) / 65535u);
        }
    } else {
        result.rgba = std::move(decoded.image);
    }
    if (result.rgba.size() != texels * 4) {
        result.problem = "decoded to an unexpected size";
        return result;
    }
    result.ok = true;
    result.width = uint32_t(decoded.width);
    result.height = uint32_t(decoded.height);
    return result;
}

WrapMode wrapModeFromGltf(int wrap) {
    switch (wrap) {
        case TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE: return WrapMode::ClampToEdge;
        case TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT: return WrapMode::MirroredRepeat;
        default: return WrapMode::Repeat;
    }
}

}  // namespace

bool keepEncodedImage(tinygltf::Image* image, int, std::string*, std::string*, int, int,
                      const unsigned char* bytes, int size, void*) {
    if (image->bufferView < 0 && bytes != nullptr && size > 0) image->image.assign(bytes, bytes + size);
    image->as_is = true;  // marks "image holds the encoded file, not pixels"
    return true;
}

void decodeGltfTextures(const tinygltf::Model& model, const std::vector<TextureRequest>& requests,
                        std::vector<Texture>& out, std::vector<std::string>& warnings) {
    // Each distinct image is decoded once, however many (texture, colour space) pairs use it.
    std::map<int, size_t> slotOfImage;
    std::vector<int> images;
    for (const TextureRequest& request : requests) {
        const int source = model.textures[size_t(request.gltfTexture)].source;
        if (source >= 0 && size_t(source) < model.images.size() && !slotOfImage.count(source)) {
            slotOfImage[source] = images.size();
            images.push_back(source);
        }
    }

    std::vector<DecodedImage> decoded(images.size());
    std::atomic<size_t> next{0};
    auto worker = [&] {
        for (size_t i = next++; i < images.size(); i = next++) decoded[i] = decodeImage(model, images[i]);
    };
    const size_t threadCount = std::min<size_t>(std::max(1u, std::thread::hardware_concurrency()), images.size());
    std::vector<std::thread> threads;
    for (size_t t = 1; t < threadCount; ++t) threads.emplace_back(worker);
    worker();
    for (std::thread& thread : threads) thread.join();

    for (const TextureRequest& request : requests) {
        const tinygltf::Texture& gltfTexture = model.textures[size_t(request.gltfTexture)];
        Texture texture;
        texture.srgb = request.srgb;
        if (gltfTexture.sampler >= 0 && size_t(gltfTexture.sampler) < model.samplers.size()) {
            const tinygltf::Sampler& sampler = model.samplers[size_t(gltfTexture.sampler)];
            texture.wrapS = wrapModeFromGltf(sampler.wrapS);
            texture.wrapT = wrapModeFromGltf(sampler.wrapT);
            texture.nearestMag = sampler.magFilter == TINYGLTF_TEXTURE_FILTER_NEAREST;
        }
        const int source = gltfTexture.source;
        const DecodedImage* image = nullptr;
        std::string problem;
        if (source >= 0 && size_t(source) < model.images.size()) {
            image = &decoded[slotOfImage[source]];
            texture.name = imageLabel(model.images[size_t(source)], source);
            problem = "image " + texture.name + " " + image->problem;
        } else {
            texture.name = "texture " + std::to_string(request.gltfTexture);
            problem = "texture " + std::to_string(request.gltfTexture) + " has no usable image source";
        }
        if (image != nullptr && image->ok) {
            texture.width = image->width;
            texture.height = image->height;
            texture.rgba = image->rgba;
        } else {
            const bool normalMap = !request.srgb;
            texture.width = texture.height = 1;
            texture.rgba = normalMap ? std::vector<uint8_t>{128, 128, 255, 255} : std::vector<uint8_t>{255, 255, 255, 255};
            warnings.push_back(problem + "; using a 1x1 " + (normalMap ? "flat normal" : "white") + " texture");
        }
        out.push_back(std::move(texture));
    }
}

}  // namespace lpv
