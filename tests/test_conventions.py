"""The coordinate convention (docs/conventions.md), enforced."""

from __future__ import annotations

import io
import json
import struct

import numpy as np
import pytest
import trimesh
from PIL import Image

from hsm.assets.procedural import generate
from hsm.conventions import (FRONT, UP, front_vector, normalize_yaw, pose_matrix, rotate_xz, yaw_from_front,
                             yaw_matrix, yup_to_zup)


def test_axes_are_right_handed_y_up():
    x, y, z = np.eye(3)
    assert np.allclose(np.cross(x, y), z)
    assert np.allclose(UP, y) and np.allclose(FRONT, z)
    # sides are named as seen by someone facing the object's front (hsm.relations.sides): that viewer
    # faces -Z, so their left hand -- the object's "left" -- is at -X (the object's own right hand)
    from hsm.relations import Side, side_vector

    viewer_front = -FRONT
    viewer_left = np.cross(UP, viewer_front)
    assert np.allclose(side_vector(Side.LEFT), viewer_left) and np.allclose(side_vector(Side.RIGHT), -viewer_left)
    assert np.allclose(side_vector(Side.FRONT), FRONT) and np.allclose(side_vector(Side.TOP), UP)


@pytest.mark.parametrize("yaw", [-170.0, -90.0, -12.5, 0.0, 33.0, 90.0, 180.0])
def test_yaw_is_a_proper_rotation_about_up(yaw):
    r = yaw_matrix(yaw)
    assert np.allclose(r @ r.T, np.eye(3))
    assert np.isclose(np.linalg.det(r), 1.0)
    assert np.allclose(r @ UP, UP)
    # same as the right-handed rotation about +Y that trimesh (and glTF viewers) use
    assert np.allclose(trimesh.transformations.rotation_matrix(np.radians(yaw), [0, 1, 0])[:3, :3], r)


def test_positive_yaw_is_counter_clockwise_seen_from_above():
    # Seen from above (looking down -Y) with +X to the right, +Z points down the page.
    # Screen coordinates (right, up) of a world point are therefore (x, -z).
    f0, f90 = front_vector(0.0), front_vector(90.0)
    assert np.allclose(f0, [0, 0, 1]) and np.allclose(f90, [1, 0, 0])
    s0 = np.array([f0[0], -f0[2]])
    s90 = np.array([f90[0], -f90[2]])
    cross_z = s0[0] * s90[1] - s0[1] * s90[0]
    assert cross_z > 0  # counter-clockwise on the screen


def test_front_and_yaw_round_trip():
    for yaw in np.linspace(-179, 180, 37):
        f = front_vector(yaw)
        assert np.isclose(yaw_from_front(f[0], f[2]), normalize_yaw(yaw), atol=1e-9)
    assert normalize_yaw(540.0) == 180.0 and normalize_yaw(-180.0) == 180.0


def test_rotate_xz_matches_yaw_matrix():
    pts = np.array([[1.0, 0.0], [0.3, -2.0]])
    for yaw in (17.0, -120.0):
        r = yaw_matrix(yaw)
        full = np.stack([pts[:, 0], np.zeros(2), pts[:, 1]], axis=1) @ r.T
        assert np.allclose(rotate_xz(pts, yaw), full[:, [0, 2]])


def test_pose_matrix_is_translate_rotate_scale():
    m = pose_matrix((1.0, 2.0, 3.0), 90.0, (2.0, 1.0, 1.0))
    p = m @ np.array([1.0, 0.0, 0.0, 1.0])  # local +X, scaled by 2, turned by 90° -> world -Z
    assert np.allclose(p[:3], [1.0, 2.0, 1.0])


def test_zup_export_matrix():
    m = yup_to_zup()
    assert np.allclose(m[:3, :3] @ UP, [0, 0, 1])  # up becomes +Z
    assert np.allclose(m[:3, :3] @ FRONT, [0, -1, 0])  # glTF front +Z becomes SceneEval's front -Y
    assert np.isclose(np.linalg.det(m[:3, :3]), 1.0)


@pytest.mark.parametrize("category", ["chair", "bed", "sofa", "dresser", "bookshelf"])
def test_assets_have_bottom_centre_origin_and_front_plus_z(category):
    from hsm import categories

    dims = categories.get(category).dims
    m = generate(category, dims, seed=1).mesh
    lo, hi = m.bounds
    assert np.isclose(lo[1], 0.0, atol=1e-9)
    assert np.allclose((lo[[0, 2]] + hi[[0, 2]]) / 2, 0.0, atol=1e-9)
    assert np.allclose(hi - lo, dims, atol=1e-6)
    # The back (backrest, headboard, back panel) is the tall part at -Z: the mass above mid-height
    # lies behind the centre, so the front, the open side, faces +Z.
    if category in ("chair", "bed", "sofa"):
        high = m.vertices[m.vertices[:, 1] > 0.8 * dims[1]]
        assert high[:, 2].mean() < 0
    if category == "dresser":  # drawer handles stick out at the front
        parts = m.metadata["parts"]
        handle_faces = np.isin(m.metadata["face_part"], [i for i, p in enumerate(parts) if p == "handle"])
        assert m.triangles_center[handle_faces][:, 2].min() > 0


def _glb_json(data: bytes) -> dict:
    (length,) = struct.unpack("<I", data[12:16])
    return json.loads(data[20:20 + length])


def test_glb_is_y_up_and_unconverted(bedroom_scene):
    from hsm.export import scene_to_glb

    glb = scene_to_glb(bedroom_scene)
    loaded = trimesh.load(io.BytesIO(glb), file_type="glb", force="scene")
    bed = next(o for o in bedroom_scene.objects if o.category == "bed")
    geom = loaded.graph[bed.id]
    assert np.allclose(geom[0], bed.transform.matrix(), atol=1e-6)
    lo, hi = loaded.bounds
    assert np.isclose(hi[1], bedroom_scene.room.height, atol=0.05)  # walls reach the ceiling along +Y
    assert lo[1] >= -0.03


def test_top_view_puts_plus_x_right_and_plus_z_down():
    import hsm
    from hsm.export import render_top_down
    from hsm.room import rectangle_room

    room = rectangle_room(6.0, 6.0)
    scene = hsm.generate("a wardrobe", room=room, seed=0)
    base = scene.objects[0]
    img_a = np.asarray(Image.open(io.BytesIO(render_top_down(scene.model_copy(update={"objects": [
        base.model_copy(update={"transform": base.transform.model_copy(update={"position": (5.0, 0.0, 1.0)})})]}),
        labels=False))).convert("L")).astype(float)
    img_b = np.asarray(Image.open(io.BytesIO(render_top_down(scene.model_copy(update={"objects": [
        base.model_copy(update={"transform": base.transform.model_copy(update={"position": (1.0, 0.0, 5.0)})})]}),
        labels=False))).convert("L")).astype(float)
    diff = np.abs(img_a - img_b) > 40
    ys, xs = np.nonzero(diff)
    # pixels where A has the object are at the right-top; where B has it, the left-bottom
    a_mask = diff & (img_a < img_b)
    b_mask = diff & (img_b < img_a)
    ay, ax = np.argwhere(a_mask).mean(axis=0)
    by, bx = np.argwhere(b_mask).mean(axis=0)
    assert ax > bx  # +X to the right
    assert by > ay  # +Z down the page
    assert len(xs) > 0 and len(ys) > 0
