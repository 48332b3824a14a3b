"""Writes small glTF 2.0 files for tests (.gltf with a data URI or .bin file, or .glb)."""

import base64
import json
import struct

import numpy as np

_COMPONENT_TYPES = {np.dtype(np.uint8): 5121, np.dtype(np.uint16): 5123, np.dtype(np.uint32): 5125,
                    np.dtype(np.float32): 5126}
_TYPES = {1: "SCALAR", 2: "VEC2", 3: "VEC3", 4: "VEC4"}


class GltfBuilder:
    def __init__(self):
        self.doc = {"asset": {"version": "2.0"}, "scenes": [{"nodes": []}], "scene": 0, "nodes": [],
                    "meshes": [], "accessors": [], "bufferViews": [], "buffers": []}
        self.blob = bytearray()

    def _align(self):
        while len(self.blob) % 4:
            self.blob.append(0)

    def accessor(self, array, stride_padding=0):
        """Adds an accessor for an (N, C) or (N,) array; stride_padding > 0 interleaves junk bytes."""
        array = np.asarray(array)
        components = 1 if array.ndim == 1 else array.shape[1]
        rows = array.reshape(len(array), components)
        self._align()
        offset = len(self.blob)
        element = rows.dtype.itemsize * components
        view = {"buffer": 0, "byteOffset": offset}
        if stride_padding:
            for row in rows:
                self.blob += row.tobytes() + b"\xAB" * stride_padding
            view["byteStride"] = element + stride_padding
        else:
            self.blob += rows.tobytes()
        view["byteLength"] = len(self.blob) - offset
        self.doc["bufferViews"].append(view)
        acc = {"bufferView": len(self.doc["bufferViews"]) - 1, "componentType": _COMPONENT_TYPES[rows.dtype],
               "count": len(rows), "type": _TYPES[components]}
        if rows.dtype == np.float32 and components == 3:
            acc["min"] = rows.min(axis=0).tolist()
            acc["max"] = rows.max(axis=0).tolist()
        self.doc["accessors"].append(acc)
        return len(self.doc["accessors"]) - 1

    def mesh(self, positions, indices=None, normals=None, mode=4, material=None, stride_padding=0, uvs=None):
        attributes = {"POSITION": self.accessor(np.asarray(positions, np.float32), stride_padding)}
        if normals is not None:
            attributes["NORMAL"] = self.accessor(np.asarray(normals, np.float32))
        if uvs is not None:
            attributes["TEXCOORD_0"] = self.accessor(np.asarray(uvs, np.float32))
        prim = {"attributes": attributes, "mode": mode}
        if indices is not None:
            prim["indices"] = self.accessor(np.asarray(indices))
        if material is not None:
            prim["material"] = material
        self.doc["meshes"].append({"primitives": [prim]})
        return len(self.doc["meshes"]) - 1

    def material(self, base_color, **extra):
        self.doc.setdefault("materials", []).append(
            {"pbrMetallicRoughness": {"baseColorFactor": list(base_color), "metallicFactor": 0.0}, **extra})
        return len(self.doc["materials"]) - 1

    def texture(self, uri, nearest=True):
        self.doc.setdefault("images", []).append({"uri": uri})
        self.doc.setdefault("samplers", []).append({"magFilter": 9728 if nearest else 9729, "wrapS": 33071,
                                                    "wrapT": 33071})
        self.doc.setdefault("textures", []).append({"source": len(self.doc["images"]) - 1,
                                                    "sampler": len(self.doc["samplers"]) - 1})
        return len(self.doc["textures"]) - 1

    def node(self, root=True, **fields):
        self.doc["nodes"].append(fields)
        index = len(self.doc["nodes"]) - 1
        if root:
            self.doc["scenes"][0]["nodes"].append(index)
        return index

    def camera(self, yfov, znear=0.01, zfar=100.0, aspect=None):
        persp = {"yfov": yfov, "znear": znear, "zfar": zfar}
        if aspect:
            persp["aspectRatio"] = aspect
        self.doc.setdefault("cameras", []).append({"type": "perspective", "perspective": persp})
        return len(self.doc["cameras"]) - 1

    def light(self, **desc):
        ext = self.doc.setdefault("extensions", {}).setdefault("KHR_lights_punctual", {"lights": []})
        ext["lights"].append(desc)
        self.doc.setdefault("extensionsUsed", ["KHR_lights_punctual"])
        return len(ext["lights"]) - 1

    def write(self, path, kind="data-uri"):
        self._align()
        doc = json.loads(json.dumps(self.doc))
        if kind == "data-uri":
            uri = "data:application/octet-stream;base64," + base64.b64encode(bytes(self.blob)).decode()
            doc["buffers"] = [{"byteLength": len(self.blob), "uri": uri}]
            path.write_text(json.dumps(doc))
        elif kind == "bin":
            bin_path = path.with_suffix(".bin")
            bin_path.write_bytes(bytes(self.blob))
            doc["buffers"] = [{"byteLength": len(self.blob), "uri": bin_path.name}]
            path.write_text(json.dumps(doc))
        elif kind == "glb":
            doc["buffers"] = [{"byteLength": len(self.blob)}]
            text = json.dumps(doc).encode()
            text += b" " * (-len(text) % 4)
            body = struct.pack("<II", len(text), 0x4E4F534A) + text
            body += struct.pack("<II", len(self.blob), 0x004E4942) + bytes(self.blob)
            path.write_bytes(struct.pack("<III", 0x46546C67, 2, 12 + len(body)) + body)
        else:
            raise ValueError(kind)
        return path


def quad(center, half_x, half_y, normal_axis=2):
    """Four vertices and two CCW triangles of an axis-aligned square facing +normal_axis."""
    cx, cy, cz = center
    if normal_axis == 2:
        pos = [[cx - half_x, cy - half_y, cz], [cx + half_x, cy - half_y, cz],
               [cx + half_x, cy + half_y, cz], [cx - half_x, cy + half_y, cz]]
        nrm = [[0, 0, 1]] * 4
    elif normal_axis == 1:
        pos = [[cx - half_x, cy, cz + half_y], [cx + half_x, cy, cz + half_y],
               [cx + half_x, cy, cz - half_y], [cx - half_x, cy, cz - half_y]]
        nrm = [[0, 1, 0]] * 4
    else:
        raise ValueError(normal_axis)
    return np.array(pos, np.float32), np.array(nrm, np.float32), np.array([0, 1, 2, 0, 2, 3], np.uint16)


def png_data_uri(rgba):
    """A base64 PNG data URI of an (H, W, 4) uint8 image (row 0 = top, as glTF expects)."""
    import io

    from PIL import Image

    buffer = io.BytesIO()
    Image.fromarray(np.asarray(rgba, np.uint8), "RGBA").save(buffer, format="PNG")
    return "data:image/png;base64," + base64.b64encode(buffer.getvalue()).decode()
