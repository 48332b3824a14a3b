"""Low-level glTF 2.0 data access: .gltf/.glb files, buffers, buffer views and accessors.

Everything here returns numpy arrays; errors in the file become ToolkitError with
the file name and the offending key.
"""

import base64
import json
import os
import struct
import urllib.parse

import numpy as np

from .errors import ToolkitError

_COMPONENT_DTYPES = {
    5120: np.int8,
    5121: np.uint8,
    5122: np.int16,
    5123: np.uint16,
    5125: np.uint32,
    5126: np.float32,
}
_TYPE_SIZES = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT4": 16}
# Normalised integers map to [0, 1] (unsigned) or [-1, 1] (signed), per the glTF spec.
_NORMALIZE_DIVISORS = {np.int8: 127.0, np.uint8: 255.0, np.int16: 32767.0, np.uint16: 65535.0}

_GLB_MAGIC = 0x46546C67  # "glTF"
_CHUNK_JSON = 0x4E4F534A
_CHUNK_BIN = 0x004E4942


class GltfFile:
    """The JSON document of a .gltf/.glb plus lazily loaded buffers."""

    def __init__(self, path):
        self.path = os.fspath(path)
        self.base_dir = os.path.dirname(os.path.abspath(self.path))
        if not os.path.isfile(self.path):
            raise ToolkitError(f"{self.path}: file not found")
        with open(self.path, "rb") as f:
            data = f.read()
        self.glb_bin = None
        if data[:4] == b"glTF":
            self.doc = self._parse_glb(data)
        else:
            try:
                self.doc = json.loads(data.decode("utf-8"))
            except (UnicodeDecodeError, json.JSONDecodeError) as exc:
                raise ToolkitError(f"{self.path}: not valid glTF JSON ({exc})") from None
        if not isinstance(self.doc, dict) or "asset" not in self.doc:
            raise ToolkitError(f"{self.path}: not a glTF 2.0 file (no 'asset')")
        self._buffers = {}

    def _parse_glb(self, data):
        if len(data) < 20:
            raise ToolkitError(f"{self.path}: truncated GLB header")
        magic, version, length = struct.unpack_from("<III", data, 0)
        if magic != _GLB_MAGIC or version != 2:
            raise ToolkitError(f"{self.path}: not a glTF 2.0 binary (version {version})")
        doc = None
        offset = 12
        while offset + 8 <= min(length, len(data)):
            chunk_length, chunk_type = struct.unpack_from("<II", data, offset)
            chunk = data[offset + 8: offset + 8 + chunk_length]
            if len(chunk) != chunk_length:
                raise ToolkitError(f"{self.path}: truncated GLB chunk at byte {offset}")
            if chunk_type == _CHUNK_JSON and doc is None:
                try:
                    doc = json.loads(chunk.decode("utf-8"))
                except (UnicodeDecodeError, json.JSONDecodeError) as exc:
                    raise ToolkitError(f"{self.path}: bad GLB JSON chunk ({exc})") from None
            elif chunk_type == _CHUNK_BIN and self.glb_bin is None:
                self.glb_bin = chunk
            offset += 8 + ((chunk_length + 3) & ~3)
        if doc is None:
            raise ToolkitError(f"{self.path}: GLB has no JSON chunk")
        return doc

    def items(self, key):
        value = self.doc.get(key, [])
        if not isinstance(value, list):
            raise ToolkitError(f"{self.path}: '{key}' must be an array")
        return value

    def item(self, key, index):
        array = self.items(key)
        if not isinstance(index, int) or not 0 <= index < len(array):
            raise ToolkitError(f"{self.path}: {key}[{index}] does not exist ({len(array)} present)")
        return array[index]

    def load_uri(self, uri, what):
        """Bytes of a data URI or of a file relative to the glTF."""
        if uri.startswith("data:"):
            header, _, payload = uri.partition(",")
            if not header.endswith(";base64"):
                raise ToolkitError(f"{self.path}: {what}: only base64 data URIs are supported")
            try:
                return base64.b64decode(payload, validate=False)
            except ValueError as exc:
                raise ToolkitError(f"{self.path}: {what}: bad base64 data URI ({exc})") from None
        file_path = os.path.join(self.base_dir, urllib.parse.unquote(uri))
        if not os.path.isfile(file_path):
            raise ToolkitError(f"{self.path}: {what}: missing file {file_path}")
        with open(file_path, "rb") as f:
            return f.read()

    def buffer(self, index):
        if index not in self._buffers:
            desc = self.item("buffers", index)
            if "uri" in desc:
                data = self.load_uri(desc["uri"], f"buffers[{index}]")
            elif index == 0 and self.glb_bin is not None:
                data = self.glb_bin
            else:
                raise ToolkitError(f"{self.path}: buffers[{index}] has no uri and there is no GLB BIN chunk")
            if len(data) < desc.get("byteLength", 0):
                raise ToolkitError(
                    f"{self.path}: buffers[{index}] holds {len(data)} bytes, byteLength says {desc['byteLength']}"
                )
            self._buffers[index] = data
        return self._buffers[index]

    def buffer_view_bytes(self, index):
        view = self.item("bufferViews", index)
        data = self.buffer(view.get("buffer", -1))
        start = view.get("byteOffset", 0)
        end = start + view.get("byteLength", 0)
        if end > len(data):
            raise ToolkitError(f"{self.path}: bufferViews[{index}] runs past the end of its buffer")
        return memoryview(data)[start:end]

    def _strided(self, view_index, byte_offset, count, dtype, components, what):
        view = self.item("bufferViews", view_index)
        raw = self.buffer_view_bytes(view_index)
        item_size = np.dtype(dtype).itemsize
        element_size = item_size * components
        stride = view.get("byteStride", 0) or element_size
        needed = byte_offset + (count - 1) * stride + element_size if count > 0 else 0
        if needed > len(raw):
            raise ToolkitError(f"{self.path}: {what} needs {needed} bytes, bufferViews[{view_index}] has {len(raw)}")
        if count == 0:
            return np.zeros((0, components), dtype=dtype)
        array = np.ndarray((count, components), dtype=np.dtype(dtype).newbyteorder("<"), buffer=raw,
                           offset=byte_offset, strides=(stride, item_size))
        return np.array(array, dtype=dtype)

    def accessor(self, index):
        """(count, components) array; normalised integers become float32 per the spec."""
        acc = self.item("accessors", index)
        what = f"accessors[{index}]"
        dtype = _COMPONENT_DTYPES.get(acc.get("componentType"))
        components = _TYPE_SIZES.get(acc.get("type"))
        if dtype is None or components is None:
            raise ToolkitError(f"{self.path}: {what}: unsupported componentType/type "
                               f"{acc.get('componentType')}/{acc.get('type')}")
        count = acc.get("count", 0)
        if "bufferView" in acc:
            values = self._strided(acc["bufferView"], acc.get("byteOffset", 0), count, dtype, components, what)
        else:
            values = np.zeros((count, components), dtype=dtype)
        sparse = acc.get("sparse")
        if sparse:
            values = values.copy()
            idx_desc, val_desc = sparse["indices"], sparse["values"]
            idx_dtype = _COMPONENT_DTYPES.get(idx_desc.get("componentType"))
            n = sparse["count"]
            idx = self._strided(idx_desc["bufferView"], idx_desc.get("byteOffset", 0), n, idx_dtype, 1,
                                what + ".sparse.indices")[:, 0]
            if n and idx.max() >= count:
                raise ToolkitError(f"{self.path}: {what}: sparse index out of range")
            values[idx] = self._strided(val_desc["bufferView"], val_desc.get("byteOffset", 0), n, dtype,
                                        components, what + ".sparse.values")
        if acc.get("normalized", False) and dtype in _NORMALIZE_DIVISORS:
            values = np.maximum(values.astype(np.float32) / _NORMALIZE_DIVISORS[dtype], -1.0)
        return values
