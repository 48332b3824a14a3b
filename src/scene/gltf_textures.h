// Texture decoding for the glTF loader (gltf_loader.h).
//
// tinygltf is told (through keepEncodedImage) to keep each image's file bytes instead of
// decoding every image while it parses; the loader then decodes only the images that drawn
// materials use, several at a time, to RGBA8.
//
// Fallbacks (the load never fails because of an image): an image file that is missing, empty
// or cannot be decoded (DDS, KTX2, corrupt data, ...) becomes a 1x1 texture with one warning
// naming the image: white for base-colour textures, the flat normal (128, 128, 255) for normal
// maps (a white normal-map texel would tilt every normal). 16-bit PNGs are reduced to 8 bits.
#pragma once

#include <string>
#include <vector>

#include "scene/scene.h"

namespace tinygltf {
class Model;
struct Image;
}

namespace lpv {

// tinygltf LoadImageDataFunction: stores the encoded bytes of URI images in image->image and
// leaves images stored in buffer views alone (they are read, bounds-checked, when decoded).
bool keepEncodedImage(tinygltf::Image* image, int imageIndex, std::string* err, std::string* warn,
                      int reqWidth, int reqHeight, const unsigned char* bytes, int size, void* user);

struct TextureRequest {
    int gltfTexture = -1;  // index into model.textures
    bool srgb = false;     // base colour (true) or normal map (false)
};

// Decodes one lpv::Texture per request, in request order, appended to `out`. Warnings (one per
// failing image) are appended to `warnings` in request order, independent of thread timing.
void decodeGltfTextures(const tinygltf::Model& model, const std::vector<TextureRequest>& requests,
                        std::vector<Texture>& out, std::vector<std::string>& warnings);

}  // namespace lpv
