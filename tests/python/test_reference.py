"""Tiny Mitsuba renders of generated scenes: units, camera mapping and image orientation."""

import json
import math

import numpy as np
import pytest
from gltf_builder import GltfBuilder, quad

from lpvlab import exr
from lpvlab.cli import main

pytest.importorskip("mitsuba")

ALBEDO = 0.5
CAMERA_Z = 2.0
YFOV = 0.6


def _plane_scene(with_camera=True, light=None, light_node=None, extra_quads=()):
    """A 4 x 4 m grey plane at z = 0 facing +Z, seen head-on by a camera at (0, 0, 2)."""
    b = GltfBuilder()
    grey = b.material([ALBEDO, ALBEDO, ALBEDO, 1.0])
    p, n, i = quad((0, 0, 0), 2, 2)
    b.node(mesh=b.mesh(p, i, n, material=grey))
    for center, half, color in extra_quads:
        p, n, i = quad(center, *half)
        b.node(mesh=b.mesh(p, i, n, material=b.material(color)))
    if with_camera:
        b.node(camera=b.camera(YFOV), translation=[0, 0, CAMERA_Z])
    if light is not None:
        b.node(extensions={"KHR_lights_punctual": {"light": b.light(**light)}}, **(light_node or {}))
    return b


def _render(tmp_path, builder, width, height, spp=4, images="direct", extra=(), name="scene"):
    scene = builder.write(tmp_path / f"{name}.gltf")
    out = tmp_path / f"{name}_ref"
    rc = main(["reference", "--scene", str(scene), "--width", str(width), "--height", str(height),
               "--spp", str(spp), "--images", images, "--out", str(out), *extra])
    assert rc == 0
    return out


def _pixel_footprints(width, height, sub=8):
    """World (x, y) on the plane z = 0 of sub x sub points per pixel, shape (H, W, sub*sub, 2), row 0 = top."""
    tan_half = math.tan(YFOV / 2)
    offsets = (np.arange(sub) + 0.5) / sub
    cols = (np.arange(width)[:, None] + offsets[None, :]).reshape(-1)
    rows = (np.arange(height)[:, None] + offsets[None, :]).reshape(-1)
    x = (2 * cols / width - 1) * tan_half * width / height * CAMERA_Z
    y = (1 - 2 * rows / height) * tan_half * CAMERA_Z
    gx, gy = np.meshgrid(x.reshape(width, sub), y.reshape(height, sub), indexing="xy")
    X = gx.reshape(height, sub, width, sub).transpose(0, 2, 1, 3).reshape(height, width, sub * sub)
    Y = gy.reshape(height, sub, width, sub).transpose(0, 2, 1, 3).reshape(height, width, sub * sub)
    return X, Y


def test_directional_light_gives_albedo_over_pi_times_irradiance(tmp_path):
    out = _render(tmp_path, _plane_scene(light={"type": "directional", "intensity": 2.0}), 16, 12,
                  images="direct,full")
    expected = ALBEDO / math.pi * 2.0  # L = albedo/pi * E, E = 2 lux read as 2 W/m^2 at normal incidence
    for name in ("direct", "full"):  # one plane: no path can bounce, so full = direct
        image = exr.read_rgb(out / f"{name}.exr")
        np.testing.assert_allclose(image, expected, rtol=1e-3)
    report = json.loads((out / "reference.json").read_text())
    assert report["spp"] == 4 and report["seed"] == 0 and report["mitsuba"]["variant"] == "scalar_rgb"
    assert report["integrator"]["max_depth"] == {"direct": 2, "full": 64}
    assert report["camera"]["source"] == "gltf" and report["lights"]["source"] == "gltf"


def test_point_and_spot_lights_match_analytic_radiance(tmp_path):
    width, height = 41, 31
    X, Y = _pixel_footprints(width, height)
    r2 = X * X + Y * Y
    cos_theta = 1.0 / np.sqrt(1.0 + r2)  # light at (0, 0, 1) above the plane, d^2 = 1 + r^2
    # Point light, 3 cd: E = I cos(theta)/d^2.
    point = _render(tmp_path, _plane_scene(light={"type": "point", "intensity": 3.0},
                                           light_node={"translation": [0, 0, 1]}), width, height, spp=64,
                    name="point")
    expected = (ALBEDO / math.pi * 3.0 * cos_theta**3).mean(axis=2)
    np.testing.assert_allclose(exr.read_rgb(point / "direct.exr")[:, :, 1], expected, rtol=0.01)
    # Spot light pointing down -Z (the node's default), 4 cd, cone 0.3 / 0.5 rad, glTF falloff t^2.
    inner, outer = 0.3, 0.5
    spot = _render(tmp_path, _plane_scene(light={"type": "spot", "intensity": 4.0,
                                                 "spot": {"innerConeAngle": inner, "outerConeAngle": outer}},
                                          light_node={"translation": [0, 0, 1]}), width, height, spp=64,
                   name="spot")
    t = np.clip((cos_theta - math.cos(outer)) / (math.cos(inner) - math.cos(outer)), 0, 1)
    expected = (ALBEDO / math.pi * 4.0 * cos_theta**3 * t * t).mean(axis=2)
    image = exr.read_rgb(spot / "direct.exr")[:, :, 1]
    assert abs(image[15, 20] - ALBEDO / math.pi * 4.0) < 0.005 * image[15, 20]
    # Jittered samples against an 8x8 grid per pixel: only the steep falloff band differs, by noise.
    assert np.abs(image - expected).max() < 0.03 * expected.max()
    assert np.abs(image - expected).mean() < 0.002 * expected.max()


def test_red_quad_in_the_upper_left_of_the_view_is_upper_left_in_the_exr(tmp_path):
    # Quad centred at x = -0.5 (left), y = +0.35 (up), slightly in front of the plane.
    builder = _plane_scene(light={"type": "directional", "intensity": 1.0},
                           extra_quads=[((-0.5, 0.35, 0.01), (0.15, 0.1), [0.9, 0.0, 0.0, 1.0])])
    image = exr.read_rgb(_render(tmp_path, builder, 40, 30) / "direct.exr")
    red = (image[:, :, 0] > 0.2) & (image[:, :, 1] < 0.01)
    rows, cols = np.nonzero(red)
    assert len(rows) > 10
    # Hand projection: half-height 2 tan(0.3) = 0.619 m, half-width 0.825 m at the plane.
    # x in [-0.65, -0.35] -> columns 4.2 .. 11.5; y in [0.25, 0.45] -> rows 4.1 .. 8.9.
    assert cols.min() >= 4 and cols.max() <= 11 and rows.min() >= 4 and rows.max() <= 8
    assert not red[:, 20:].any() and not red[15:, :].any()


def test_camera_json_supplies_camera_and_lights(tmp_path, capsys):
    builder = _plane_scene(with_camera=False)
    scene = builder.write(tmp_path / "bare.gltf")
    # Without a camera or lights the reference cannot guess what the renderer used.
    assert main(["reference", "--scene", str(scene), "--spp", "1", "--out", str(tmp_path / "x")]) == 1
    assert "--camera-json" in capsys.readouterr().err
    stats = {
        "camera": {"worldFromView": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, CAMERA_Z, 1], "yfov": YFOV,
                   "aspect": 4 / 3, "znear": 0.05, "zfar": 10.0},
        # A sun tilted 60 degrees from the normal: E = 2 cos(60) = 1 W/m^2.
        "lights": [{"type": "directional", "color": [1, 1, 1], "intensity": 2.0,
                    "direction": [0.0, -math.sin(math.pi / 3), -math.cos(math.pi / 3)]}],
    }
    (tmp_path / "stats.json").write_text(json.dumps(stats))
    out = _render(tmp_path, builder, 16, 12, extra=["--camera-json", str(tmp_path / "stats.json")], name="bare")
    np.testing.assert_allclose(exr.read_rgb(out / "direct.exr"), ALBEDO / math.pi * 1.0, rtol=1e-3)
    report = json.loads((out / "reference.json").read_text())
    assert report["camera"]["source"] == "camera-json" and report["lights"]["source"] == "camera-json"


def test_srgb_texture_orientation_and_alpha_mask(tmp_path):
    from gltf_builder import png_data_uri

    # 4x4 texture: top two rows sRGB 128 red, bottom two rows sRGB 128 green; the right half of
    # the image has alpha 0 and is cut away by alphaMode MASK (the grey plane shows through).
    texels = np.zeros((4, 4, 4), np.uint8)
    texels[:2, :, 0] = 128
    texels[2:, :, 1] = 128
    texels[:, :2, 3] = 255
    builder = _plane_scene(light={"type": "directional", "intensity": 2.0})
    tex = builder.texture(png_data_uri(texels))
    mat = builder.material([1, 1, 1, 1], alphaMode="MASK", alphaCutoff=0.5)
    builder.doc["materials"][mat]["pbrMetallicRoughness"]["baseColorTexture"] = {"index": tex}
    p, n, i = quad((0, 0, 0.01), 0.4, 0.4)
    # glTF uv (0, 0) is the top-left of the image: top vertices get v = 0.
    uvs = [[0, 1], [1, 1], [1, 0], [0, 0]]
    builder.node(mesh=builder.mesh(p, i, n, material=mat, uvs=uvs))
    out = _render(tmp_path, builder, 40, 30)
    image = exr.read_rgb(out / "direct.exr")
    assert json.loads((out / "reference.json").read_text())["integrator"]["type"] == "volpath"
    linear_128 = ((128 / 255 + 0.055) / 1.055) ** 2.4  # sRGB decode, 0.2158
    expected = linear_128 / math.pi * 2.0
    # Quad spans x, y in [-0.4, 0.4]: columns 10.3 .. 29.7, rows 5.3 .. 24.7; the kept left half is x < 0.
    np.testing.assert_allclose(image[8, 14], [expected, 0, 0], atol=1e-4)    # upper left: red
    np.testing.assert_allclose(image[21, 14], [0, expected, 0], atol=1e-4)   # lower left: green
    np.testing.assert_allclose(image[8, 25], ALBEDO / math.pi * 2.0, rtol=1e-3)  # right half masked: grey
    # Why 'auto' picks volpath: Mitsuba's 'path' lets the cut-away half shadow the plane behind it.
    forced = _render(tmp_path, builder, 40, 30, extra=["--integrator", "path"], name="forced_path")
    assert exr.read_rgb(forced / "direct.exr")[8, 25].max() < 0.01


def _half_red_half_blue_environment(path, width=16, height=8):
    """Renderer convention: columns with u < 1/2 (atan2(x, z) in (0, pi): directions with x > 0)
    red radiance 2, the others blue radiance 2."""
    image = np.zeros((height, width, 3), np.float32)
    image[:, : width // 2, 0] = 2.0
    image[:, width // 2:, 2] = 2.0
    exr.write_rgb(path, image)
    return path


def test_environment_column_mapping_inverts_mitsubas_longitude():
    from lpvlab.reference import environment_for_mitsuba
    from lpvlab.errors import ToolkitError
    width = 8
    image = np.zeros((1, width, 3), np.float32)
    image[0, :, 0] = np.arange(width)
    mapped = environment_for_mitsuba(image)[0, :, 0]
    for j_m in range(width):
        u_m = (j_m + 0.5) / width
        u_r = (0.5 - u_m) % 1.0  # u_m = 1/2 - u_r (mod 1)
        assert mapped[j_m] == int(u_r * width)
    with pytest.raises(ToolkitError, match="even width"):
        environment_for_mitsuba(np.zeros((2, 7, 3), np.float32))


def test_environment_lights_full_only_and_keeps_the_renderers_orientation(tmp_path):
    # The camera at (0, 0, 2) turned to look along +X sees only the environment: red there in the
    # renderer's convention (a mirrored mapping would show blue). direct.exr has no environment.
    builder = GltfBuilder()
    grey = builder.material([ALBEDO, ALBEDO, ALBEDO, 1.0])
    p, n, i = quad((0, 0, 0), 2, 2)
    builder.node(mesh=builder.mesh(p, i, n, material=grey))
    builder.node(camera=builder.camera(YFOV), translation=[0, 0, CAMERA_Z], rotation=[0, -0.70710678, 0, 0.70710678])
    builder.node(extensions={"KHR_lights_punctual": {"light": builder.light(type="directional", intensity=1.0)}})
    environment = _half_red_half_blue_environment(tmp_path / "sky.exr")
    out = _render(tmp_path, builder, 8, 6, images="direct,full",
                  extra=["--environment", str(environment), "--environment-scale", "0.5"])
    full = exr.read_rgb(out / "full.exr")
    direct = exr.read_rgb(out / "direct.exr")
    np.testing.assert_allclose(full[..., 0], 1.0, rtol=1e-3)
    np.testing.assert_allclose(full[..., 2], 0.0, atol=1e-6)
    np.testing.assert_allclose(direct, 0.0, atol=1e-6)
    report = json.loads((out / "reference.json").read_text())
    assert report["environment"]["scale"] == 0.5 and report["environment"]["images"] == ["full"]


def test_environment_on_a_plane_adds_its_hemisphere_irradiance(tmp_path):
    # Uniform environment of radiance 2 x 0.5 = 1: the plane (albedo 0.5) facing +Z receives
    # E = pi L from its hemisphere, so full - direct = albedo L = 0.5 (up to the plane's own
    # horizon: the plane is one-sided and the environment below it is hidden from its front).
    environment = tmp_path / "uniform.exr"
    exr.write_rgb(environment, np.full((8, 16, 3), 2.0, np.float32))
    out = _render(tmp_path, _plane_scene(light={"type": "directional", "intensity": 2.0}), 8, 6, images="direct,full",
                  extra=["--environment", str(environment), "--environment-scale", "0.5"], spp=64)
    indirect = exr.read_rgb(out / "full.exr") - exr.read_rgb(out / "direct.exr")
    assert abs(float(indirect.mean()) / (ALBEDO * 1.0) - 1.0) < 0.02, indirect.mean()  # 64 spp: pixels are noisy
    np.testing.assert_allclose(indirect, ALBEDO * 1.0, rtol=0.3)


def test_fully_metallic_materials_become_conductors_and_the_rest_stays_diffuse():
    from lpvlab.gltf import Material
    from lpvlab.mitsuba_scene import surface_dict

    reflectance = {"type": "rgb", "value": [0.9, 0.8, 0.7]}
    mirror = surface_dict(Material(metallic=1.0, roughness=0.0), reflectance)
    assert mirror["type"] == "conductor" and mirror["material"] == "none" and mirror["specular_reflectance"] is reflectance
    rough = surface_dict(Material(metallic=1.0, roughness=0.5), reflectance)
    assert rough["type"] == "roughconductor" and rough["distribution"] == "ggx" and rough["alpha"] == pytest.approx(0.25)
    # glTF's default material (metallic 1, roughness 1) and dielectrics stay diffuse, as before.
    for material in (Material(), Material(metallic=0.0, roughness=0.2), Material(metallic=0.5, roughness=0.3)):
        assert surface_dict(material, reflectance) == {"type": "diffuse", "reflectance": reflectance}
