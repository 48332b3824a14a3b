"""Builds a Mitsuba 3 scene dictionary from a parsed glTF scene.

Matching rules (docs/REFERENCE.md): PLY meshes in world space, every BSDF 'twosided'
(one-sided BSDFs render back faces black, and the rasteriser lights both sides): 'diffuse'
with the base colour, except fully metallic materials short of fully rough, which are
'conductor' (roughness 0) or 'roughconductor' (GGX, alpha = roughness^2) reflecting the base
colour with no Fresnel falloff (material 'none'), as the renderer's specular colour does;
alpha-masked materials wrapped in 'mask' with a binary opacity texture,
perspective sensor with fov_axis 'y' and look_at from the camera's world transform,
'hdrfilm' float32 RGB with a box filter, KHR_lights_punctual in radiometric units.
Requires mi.set_variant('scalar_rgb') to have been called.
"""

import math
import os

import numpy as np

from .errors import ToolkitError
from .ply import write_ply
from .spot_profile import mitsuba_cone_angles, profile_texture


def srgb_to_linear(values):
    v = np.asarray(values, dtype=np.float64)
    return np.where(v <= 0.04045, v / 12.92, ((v + 0.055) / 1.055) ** 2.4)


def look_at_from_world_from_view(world_from_view):
    """(origin, target, up) of a glTF camera/light node: it looks down its local -Z, +Y up."""
    m = np.asarray(world_from_view, dtype=np.float64)
    origin = m[:3, 3]
    forward = -m[:3, 2]
    up = m[:3, 1]
    if np.linalg.norm(forward) == 0.0 or np.linalg.norm(up) == 0.0:
        raise ToolkitError("camera transform is degenerate (zero forward or up axis)")
    forward = forward / np.linalg.norm(forward)
    up = up - forward * np.dot(up, forward)  # tolerate slightly non-orthogonal matrices
    return origin, origin + forward, up / np.linalg.norm(up)


def sensor_dict(camera, width, height, warnings):
    import mitsuba as mi

    if camera.aspect > 0.0 and abs(camera.aspect - width / height) > 0.01 * camera.aspect:
        warnings.append(f"camera aspect {camera.aspect:.4f} differs from the image's {width / height:.4f}; "
                        "yfov is kept, the horizontal field of view follows the image")
    origin, target, up = look_at_from_world_from_view(camera.world_from_view)
    sensor = {
        "type": "perspective",
        "fov_axis": "y",
        "fov": math.degrees(camera.yfov),
        "near_clip": camera.znear,
        "to_world": mi.ScalarTransform4f().look_at(origin=origin.tolist(), target=target.tolist(), up=up.tolist()),
        "film": {
            "type": "hdrfilm",
            "width": width,
            "height": height,
            "pixel_format": "rgb",
            "component_format": "float32",
            "rfilter": {"type": "box"},
        },
        "sampler": {"type": "independent"},
    }
    if camera.zfar > camera.znear:
        sensor["far_clip"] = camera.zfar
    return sensor


def _rgb(values):
    return {"type": "rgb", "value": [float(v) for v in values]}


def light_dict(light, index, warnings):
    import mitsuba as mi

    radiometric = np.asarray(light.color, dtype=np.float64) * light.intensity  # cd -> W/sr, lux -> W/m^2
    if light.range > 0.0:
        warnings.append(f"light {index}: range {light.range} ignored (inverse-square falloff only)")
    if light.type == "point":
        return {"type": "point", "position": list(map(float, light.position)), "intensity": _rgb(radiometric)}
    if light.type == "directional":
        return {"type": "directional", "direction": list(map(float, light.direction)),
                "irradiance": _rgb(radiometric)}
    direction = np.asarray(light.direction, dtype=np.float64)
    helper = np.array([0.0, 1.0, 0.0]) if abs(direction[1]) < 0.9 else np.array([1.0, 0.0, 0.0])
    position = np.asarray(light.position, dtype=np.float64)
    cutoff, beam = mitsuba_cone_angles(light.outer_cone)
    if light.outer_cone > math.radians(cutoff) + 1e-9:
        warnings.append(f"light {index}: outer cone angle clamped to {cutoff:.1f} degrees")
    return {
        "type": "spot",
        "to_world": mi.ScalarTransform4f().look_at(origin=position.tolist(), target=(position + direction).tolist(),
                                                   up=helper.tolist()),
        "intensity": _rgb(radiometric),
        "cutoff_angle": cutoff,
        "beam_width": beam,
        "texture": _bitmap(profile_texture(light.inner_cone, light.outer_cone), "clamp", False),
    }


def _bitmap(array, wrap, nearest):
    import mitsuba as mi

    return {"type": "bitmap", "bitmap": mi.Bitmap(np.ascontiguousarray(array, dtype=np.float32)), "raw": True,
            "filter_type": "nearest" if nearest else "bilinear", "wrap_mode": wrap}


def is_specular_metal(material):
    """Fully metallic and not fully rough: the renderer's specular-only reading of the material
    (shaders/include/material.glsl). A fully rough metal, glTF's default material among them,
    the renderer reads as a diffuse surface of the base colour, and so does the reference."""
    return material.metallic >= 1.0 and material.roughness < 1.0


def surface_dict(material, reflectance):
    if not is_specular_metal(material):
        return {"type": "diffuse", "reflectance": reflectance}
    if material.roughness <= 0.0:
        return {"type": "conductor", "material": "none", "specular_reflectance": reflectance}
    return {"type": "roughconductor", "material": "none", "distribution": "ggx",
            "alpha": float(material.roughness) ** 2, "specular_reflectance": reflectance}


def bsdf_dict(material):
    """twosided(diffuse or conductor) with the base colour (texture sRGB-decoded, times the
    factor), maybe in a mask."""
    factor = np.asarray(material.base_color, dtype=np.float64)
    if material.texture is not None:
        texels = material.texture.rgba.astype(np.float64) / 255.0
        albedo = srgb_to_linear(texels[:, :, :3]) * factor[:3]
        reflectance = _bitmap(albedo, material.texture.wrap, material.texture.nearest)
        alpha = texels[:, :, 3] * factor[3]
    else:
        reflectance = _rgb(factor[:3])
        alpha = np.array(factor[3])
    bsdf = {"type": "twosided", "material": surface_dict(material, reflectance)}
    if material.alpha_mode != "MASK":
        return bsdf
    opacity = (alpha >= material.alpha_cutoff).astype(np.float32)
    if opacity.ndim == 0:  # a constant alpha: either fully opaque or fully cut away
        return bsdf if opacity > 0.0 else None
    wrap = material.texture.wrap
    return {"type": "mask", "opacity": _bitmap(opacity, wrap, True), "material": bsdf}


def build_scene_dict(scene, camera, lights, width, height, mesh_dir, warnings):
    """The scene dictionary (integrator not included) and a summary for reference.json."""
    os.makedirs(mesh_dir, exist_ok=True)
    result = {"type": "scene", "sensor": sensor_dict(camera, width, height, warnings)}
    bsdfs = [bsdf_dict(m) for m in scene.materials]
    for m in scene.materials:
        if 0.0 < m.metallic < 1.0:
            warnings.append(f"material {m.name}: metallic {m.metallic:g} rendered diffuse (only fully metallic "
                            "materials become conductors)")
    used = sorted({mesh.material for mesh in scene.meshes if bsdfs[mesh.material] is not None})
    for m in used:  # declared once and referenced, so a texture is not loaded per shape
        result[f"bsdf{m:04d}"] = bsdfs[m]
    triangle_count = 0
    for i, mesh in enumerate(scene.meshes):
        if bsdfs[mesh.material] is None:
            warnings.append(f"{mesh.name}: alpha below cutoff everywhere, not rendered")
            continue
        uvs = mesh.uvs if scene.materials[mesh.material].texture is not None else None
        if uvs is None and scene.materials[mesh.material].texture is not None:
            warnings.append(f"{mesh.name}: textured material but no texture coordinates")
        path = os.path.join(mesh_dir, f"mesh{i:05d}.ply")
        write_ply(path, mesh.positions, mesh.triangles, mesh.normals, uvs)
        shape = {"type": "ply", "filename": path, "bsdf": {"type": "ref", "id": f"bsdf{mesh.material:04d}"}}
        if mesh.normals is None:
            shape["face_normals"] = True
        result[f"mesh{i:05d}"] = shape
        triangle_count += len(mesh.triangles)
    for i, light in enumerate(lights):
        result[f"light{i:03d}"] = light_dict(light, i, warnings)
    return result, {"meshes": len(scene.meshes), "triangles": triangle_count, "lights": len(lights)}
