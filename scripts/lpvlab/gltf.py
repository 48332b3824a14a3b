"""glTF 2.0 scene reader for the reference renderer: world-space triangles, materials,
cameras and KHR_lights_punctual lights, flattened through the node hierarchy.

Independent of the C++ loader on purpose (so the reference does not share its bugs).
Conventions: metres, +Y up, right-handed; a camera or light looks down its node's -Z.
Documented fallbacks: points/lines primitives are skipped, a missing texture image
leaves the factor alone, missing normals give flat shading; each adds a warning.
"""

import io
import math
from dataclasses import dataclass, field

import numpy as np

from .errors import ToolkitError
from .gltf_buffers import GltfFile

MODE_TRIANGLES, MODE_STRIP, MODE_FAN = 4, 5, 6
_WRAP_MODES = {33071: "clamp", 33648: "mirror", 10497: "repeat"}
_NEAREST_FILTER = 9728


@dataclass
class Mesh:
    name: str
    positions: np.ndarray          # (N, 3) float64, world space
    triangles: np.ndarray          # (M, 3) int64, counter-clockwise seen from the front
    normals: np.ndarray | None     # (N, 3) world space, unit; None = flat shading
    uvs: np.ndarray | None         # (N, 2) of the texcoord set the material's base colour uses
    material: int                  # index into Scene.materials


@dataclass
class Texture:
    rgba: np.ndarray               # (H, W, 4) uint8 as stored (sRGB colour, linear alpha)
    wrap: str = "repeat"
    nearest: bool = False


@dataclass
class Material:
    name: str = "default"
    base_color: tuple = (1.0, 1.0, 1.0, 1.0)  # linear RGBA factor
    texture: Texture | None = None
    texcoord: int = 0
    alpha_mode: str = "OPAQUE"     # OPAQUE or MASK (BLEND is read as MASK, like the renderer)
    alpha_cutoff: float = 0.5
    metallic: float = 1.0          # glTF's defaults (a fully rough metal reads as diffuse,
    roughness: float = 1.0         # mitsuba_scene.is_specular_metal)


@dataclass
class Camera:
    world_from_view: np.ndarray    # 4x4
    yfov: float
    aspect: float = 0.0            # 0 = the image's
    znear: float = 0.05
    zfar: float = 0.0              # 0 = infinite


@dataclass
class Light:
    type: str                      # "point", "spot" or "directional"
    color: tuple = (1.0, 1.0, 1.0)
    intensity: float = 1.0         # cd (point, spot) or lux (directional), read as W/sr and W/m^2
    position: tuple = (0.0, 0.0, 0.0)
    direction: tuple = (0.0, 0.0, -1.0)  # where the light shines, world space, unit
    inner_cone: float = 0.0
    outer_cone: float = math.pi / 4.0
    range: float = 0.0             # 0 = unbounded


@dataclass
class Scene:
    meshes: list = field(default_factory=list)
    materials: list = field(default_factory=list)
    cameras: list = field(default_factory=list)   # in node traversal order
    lights: list = field(default_factory=list)
    warnings: list = field(default_factory=list)


def quaternion_matrix(x, y, z, w):
    """Rotation matrix of a unit quaternion (glTF order x, y, z, w)."""
    n = math.sqrt(x * x + y * y + z * z + w * w) or 1.0
    x, y, z, w = x / n, y / n, z / n, w / n
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
        [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
        [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
    ])


def node_local_matrix(node):
    """parentFromNode: the node's 'matrix' (column-major) or T * R * S."""
    if "matrix" in node:
        return np.array(node["matrix"], dtype=np.float64).reshape(4, 4).T
    m = np.eye(4)
    m[:3, :3] = quaternion_matrix(*node.get("rotation", [0.0, 0.0, 0.0, 1.0])) @ np.diag(node.get("scale", [1, 1, 1]))
    m[:3, 3] = node.get("translation", [0.0, 0.0, 0.0])
    return m


def triangulate(indices, mode):
    """Triangle list (M, 3) for TRIANGLES/STRIP/FAN index sequences; degenerates dropped."""
    n = len(indices)
    if mode == MODE_TRIANGLES:
        tris = indices[: n - n % 3].reshape(-1, 3)
    elif mode == MODE_STRIP:
        i = np.arange(max(n - 2, 0))
        odd = i % 2
        # glTF spec: triangle i = (v_i, v_{i+1+i%2}, v_{i+2-i%2}), keeping the winding of triangle 0.
        tris = np.stack([indices[i], indices[i + 1 + odd], indices[i + 2 - odd]], axis=1)
    elif mode == MODE_FAN:
        i = np.arange(max(n - 2, 0))
        tris = np.stack([indices[i + 1], indices[i + 2], np.full_like(i, indices[0]) if n else i], axis=1)
    else:
        raise ValueError(f"not a triangle mode: {mode}")
    tris = tris.astype(np.int64).reshape(-1, 3)
    keep = (tris[:, 0] != tris[:, 1]) & (tris[:, 1] != tris[:, 2]) & (tris[:, 0] != tris[:, 2])
    return tris[keep]


class _Reader:
    def __init__(self, path):
        self.file = GltfFile(path)
        self.path = self.file.path
        self.scene = Scene()
        self._texture_cache = {}

    def warn(self, message):
        self.scene.warnings.append(message)

    def read(self):
        f = self.file
        self.scene.materials = [self._material(i) for i in range(len(f.items("materials")))]
        self._default_material = None
        nodes = f.items("nodes")
        scenes = f.items("scenes")
        if scenes:
            roots = f.item("scenes", f.doc.get("scene", 0)).get("nodes", [])
        else:
            children = {c for n in nodes for c in n.get("children", [])}
            roots = [i for i in range(len(nodes)) if i not in children]
        for root in roots:
            self._visit(root, np.eye(4), set())
        return self.scene

    def _visit(self, index, parent_world, ancestors):
        if index in ancestors:
            raise ToolkitError(f"{self.path}: nodes[{index}] is its own ancestor (cycle in the hierarchy)")
        node = self.file.item("nodes", index)
        world = parent_world @ node_local_matrix(node)
        if not np.all(np.isfinite(world)):
            raise ToolkitError(f"{self.path}: nodes[{index}] has a non-finite transform")
        if "mesh" in node:
            self._mesh(node["mesh"], world)
        if "camera" in node:
            self._camera(node["camera"], world)
        light_ext = node.get("extensions", {}).get("KHR_lights_punctual")
        if light_ext is not None:
            self._light(light_ext.get("light", -1), world)
        for child in node.get("children", []):
            self._visit(child, world, ancestors | {index})

    def _material_index(self, prim):
        if "material" in prim:
            self.file.item("materials", prim["material"])
            return prim["material"]
        if self._default_material is None:
            self.scene.materials.append(Material())
            self._default_material = len(self.scene.materials) - 1
        return self._default_material

    def _mesh(self, mesh_index, world):
        mesh = self.file.item("meshes", mesh_index)
        normal_from_object = np.linalg.inv(world[:3, :3]).T
        mirrored = np.linalg.det(world[:3, :3]) < 0.0
        for p, prim in enumerate(mesh.get("primitives", [])):
            what = f"meshes[{mesh_index}].primitives[{p}]"
            mode = prim.get("mode", MODE_TRIANGLES)
            if mode not in (MODE_TRIANGLES, MODE_STRIP, MODE_FAN):
                self.warn(f"{what}: mode {mode} (points/lines) skipped")
                continue
            attributes = prim.get("attributes", {})
            if "POSITION" not in attributes:
                raise ToolkitError(f"{self.path}: {what} has no POSITION attribute")
            positions = self.file.accessor(attributes["POSITION"]).astype(np.float64)
            if not np.all(np.isfinite(positions)):
                raise ToolkitError(f"{self.path}: {what}: POSITION contains NaN or infinite values")
            if "indices" in prim:
                indices = self.file.accessor(prim["indices"])[:, 0].astype(np.int64)
                if len(indices) and (indices.min() < 0 or indices.max() >= len(positions)):
                    raise ToolkitError(f"{self.path}: {what}: index out of range of {len(positions)} vertices")
            else:
                indices = np.arange(len(positions), dtype=np.int64)
            triangles = triangulate(indices, mode)
            if len(triangles) == 0:
                continue
            if mirrored:  # a mirroring transform flips the winding; undo it so fronts stay fronts
                triangles = triangles[:, [0, 2, 1]]
            world_positions = positions @ world[:3, :3].T + world[:3, 3]
            normals = None
            if "NORMAL" in attributes:
                normals = self.file.accessor(attributes["NORMAL"]).astype(np.float64) @ normal_from_object.T
                length = np.linalg.norm(normals, axis=1, keepdims=True)
                normals = np.where(length > 0.0, normals / np.maximum(length, 1e-30), 0.0)
            else:
                self.warn(f"{what}: no normals, flat shading")
            material = self._material_index(prim)
            texcoord = self.scene.materials[material].texcoord
            uvs = None
            if f"TEXCOORD_{texcoord}" in attributes:
                uvs = self.file.accessor(attributes[f"TEXCOORD_{texcoord}"]).astype(np.float64)[:, :2]
            self.scene.meshes.append(Mesh(mesh.get("name", f"mesh{mesh_index}") + f"_p{p}",
                                          world_positions, triangles, normals, uvs, material))

    def _material(self, index):
        desc = self.file.item("materials", index)
        pbr = desc.get("pbrMetallicRoughness", {})
        mat = Material(name=desc.get("name", f"material{index}"))
        mat.base_color = tuple(float(c) for c in pbr.get("baseColorFactor", [1.0, 1.0, 1.0, 1.0]))
        mat.metallic = float(pbr.get("metallicFactor", 1.0))
        mat.roughness = float(pbr.get("roughnessFactor", 1.0))
        mode = desc.get("alphaMode", "OPAQUE")
        if mode == "BLEND":
            self.warn(f"materials[{index}]: alphaMode BLEND read as MASK")
            mode = "MASK"
        mat.alpha_mode = mode
        mat.alpha_cutoff = float(desc.get("alphaCutoff", 0.5))
        tex_ref = pbr.get("baseColorTexture")
        if tex_ref is not None:
            mat.texcoord = tex_ref.get("texCoord", 0)
            mat.texture = self._texture(tex_ref.get("index", -1), f"materials[{index}]")
        return mat

    def _texture(self, index, what):
        if index in self._texture_cache:
            return self._texture_cache[index]
        desc = self.file.item("textures", index)
        sampler = self.file.item("samplers", desc["sampler"]) if "sampler" in desc else {}
        texture = None
        try:
            image = self.file.item("images", desc.get("source", -1))
            if "uri" in image:
                data = self.file.load_uri(image["uri"], f"images[{desc['source']}]")
            elif "bufferView" in image:
                data = bytes(self.file.buffer_view_bytes(image["bufferView"]))
            else:
                raise ToolkitError(f"{self.path}: images[{desc.get('source')}] has neither uri nor bufferView")
            texture = Texture(_decode_image(data, f"{self.path}: textures[{index}]"),
                              _WRAP_MODES.get(sampler.get("wrapS", 10497), "repeat"),
                              sampler.get("magFilter") == _NEAREST_FILTER)
        except ToolkitError as exc:
            self.warn(f"{what}: base colour texture ignored: {exc}")
        self._texture_cache[index] = texture
        return texture

    def _camera(self, index, world):
        desc = self.file.item("cameras", index)
        if desc.get("type") != "perspective":
            raise ToolkitError(f"{self.path}: cameras[{index}]: only perspective cameras are supported")
        p = desc.get("perspective", {})
        if "yfov" not in p:
            raise ToolkitError(f"{self.path}: cameras[{index}].perspective.yfov is missing")
        self.scene.cameras.append(Camera(world.copy(), float(p["yfov"]), float(p.get("aspectRatio", 0.0)),
                                         float(p.get("znear", 0.05)), float(p.get("zfar", 0.0))))

    def _light(self, index, world):
        lights = self.file.doc.get("extensions", {}).get("KHR_lights_punctual", {}).get("lights", [])
        if not isinstance(index, int) or not 0 <= index < len(lights):
            raise ToolkitError(f"{self.path}: KHR_lights_punctual light {index} does not exist")
        desc = lights[index]
        kind = desc.get("type")
        if kind not in ("point", "spot", "directional"):
            raise ToolkitError(f"{self.path}: KHR_lights_punctual.lights[{index}]: unknown type {kind!r}")
        direction = world[:3, :3] @ np.array([0.0, 0.0, -1.0])
        direction /= np.linalg.norm(direction) or 1.0
        spot = desc.get("spot", {})
        self.scene.lights.append(Light(
            kind, tuple(float(c) for c in desc.get("color", [1.0, 1.0, 1.0])), float(desc.get("intensity", 1.0)),
            tuple(world[:3, 3]), tuple(direction), float(spot.get("innerConeAngle", 0.0)),
            float(spot.get("outerConeAngle", math.pi / 4.0)), float(desc.get("range", 0.0))))


def _decode_image(data, what):
    from PIL import Image, UnidentifiedImageError

    try:
        with Image.open(io.BytesIO(data)) as image:
            return np.asarray(image.convert("RGBA"), dtype=np.uint8)
    except (UnidentifiedImageError, OSError) as exc:
        raise ToolkitError(f"{what}: cannot decode image ({exc})") from None


def load_scene(path):
    """Reads a .gltf or .glb file into a flat Scene (raises ToolkitError on bad input)."""
    try:
        return _Reader(path).read()
    except (KeyError, TypeError, ValueError, IndexError) as exc:
        raise ToolkitError(f"{path}: malformed glTF ({type(exc).__name__}: {exc})") from None
