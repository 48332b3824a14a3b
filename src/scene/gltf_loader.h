// glTF 2.0 scene loading (.gltf with external or embedded buffers, .glb) into lpv::Scene.
//
// What is read and how (the rules a scene author can rely on):
// - Versions: asset.version 2.x loads; 3.x and later are refused, as is a minVersion above 2.1.
//   extensionsRequired may only name KHR_lights_punctual; any other is refused by name.
// - Scene: the default scene, else scene 0, else every root node. Node matrices and TRS.
//   A mesh used by several nodes is converted once; each use is a Draw sharing its data.
// - Primitives: triangle lists, strips and fans (converted to lists); points and lines are
//   skipped (one warning). Non-indexed primitives get indices 0..n-1. A scene without any
//   triangle is an error. Sparse accessors are refused. Skins, morph targets and animations
//   are ignored (the static pose is drawn).
// - Normals: when NORMAL is missing, flat normals (the glTF spec's rule; vertices are unwelded).
//   Tangents: TANGENT when present, else computed from UVs when the material has a normal map.
// - Materials: baseColorFactor/Texture (sRGB), metallic/roughness factors, normalTexture
//   (linear, with scale), alphaMode, alphaCutoff, doubleSided. metallicRoughnessTexture,
//   occlusion, emission and vertex colours (one warning) are ignored; BLEND is loaded as MASK
//   with cutoff 0.5 (one warning). Only TEXCOORD_0 is used. Primitives without a material
//   get the glTF default material (white, metallic 1, roughness 1).
// - Textures: see gltf_textures.h (missing or undecodable images fall back, with a warning).
// - Cameras: perspective cameras; worldFromView is the node's world transform with the scale
//   removed. Orthographic cameras are skipped (one warning).
// - KHR_lights_punctual: directional, spot and point lights; position from the node, direction
//   = the node's local -Z in world space.
//
// - Files: buffer and image URIs are relative to the scene's folder (percent-decoded). One that
//   leaves it ('../', an absolute path) loads with a warning naming it; with strict, it is refused.
//
// Warnings are printed to stderr once each as "warning: <file>: <text>" and kept in
// Scene::warnings as "<file>: <text>". Errors throw InputError("<file>: <what is wrong>").
#pragma once

#include <string>

#include "scene/scene.h"

namespace lpv {

struct SceneLoadOptions {
    bool strict = false;  // refuse buffer and image files outside the scene's folder
};

Scene loadGltfScene(const std::string& path, const SceneLoadOptions& options = {});

}  // namespace lpv
