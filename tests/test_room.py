from __future__ import annotations

import numpy as np
import pytest

from hsm.errors import RoomError
from hsm.room import rectangle_room, room_from_dict

SQUARE = [[0, 0], [4, 0], [4, 3], [0, 3]]


def test_walls_inward_normals_point_inside_for_both_orientations():
    for verts in (SQUARE, SQUARE[::-1]):
        room = room_from_dict({"vertices": verts, "height": 2.5})
        poly = room.polygon()
        from shapely.geometry import Point

        for w in room.walls():
            mid = (w.start + w.end) / 2 + w.inward * 0.05
            assert poly.contains(Point(*mid))
            assert np.isclose(np.dot(w.inward, w.direction), 0.0)


def test_door_by_center_point_resolves_wall_and_position():
    room = room_from_dict({"vertices": SQUARE, "height": 2.5, "doors": [{"center": [4.0, 1.5], "width": 0.8}]})
    d = room.doors[0]
    assert d.wall == 1 and np.isclose(d.position, 1.5)
    a, b = room.opening_segment(d)
    assert np.allclose(a, [4.0, 1.1]) and np.allclose(b, [4.0, 1.9])


def test_door_clearance_box_is_inside_the_room():
    room = rectangle_room(4, 3)
    for box in room.door_clearance_boxes():
        assert room.polygon().buffer(1e-9).contains(box)
        assert np.isclose(box.area, 1.0)


@pytest.mark.parametrize("data, needle", [
    ({"vertices": [[0, 0], [1, 0]], "height": 2.5}, "at least 3 vertices"),
    ({"vertices": [[0, 0], [4, 0], [0, 3], [4, 3]], "height": 2.5}, "self-intersecting"),
    ({"vertices": [[0, 0], [4, 0], [8, 0]], "height": 2.5}, "invalid"),
    ({"vertices": [[0, 0], [0.3, 0], [0.3, 0.3]], "height": 2.5}, "degenerate"),
    ({"vertices": SQUARE, "height": 0}, "height must be positive"),
    ({"vertices": SQUARE, "height": -1}, "height must be positive"),
    ({"vertices": SQUARE, "height": 2.5, "doors": [{"center": [2.0, 1.5]}]}, "not on a wall"),
    ({"vertices": SQUARE, "height": 2.5, "doors": [{"wall": 7, "position": 1}]}, "wall 7"),
    ({"vertices": SQUARE, "height": 2.5, "doors": [{"wall": 0, "position": 3.9, "width": 0.9}]}, "does not fit"),
    ({"vertices": SQUARE, "height": 2.5, "windows": [{"wall": 0, "position": 2, "sill": 2, "height": 1}]},
     "above the room height"),
    ({"vertices": "nope"}, "list of [x, z] pairs"),
    ([1, 2, 3], "must be an object"),
    ({"vertices": SQUARE, "height": 2.5, "colour": "red"}, "colour"),
])
def test_invalid_rooms_raise_one_line_errors(data, needle):
    with pytest.raises(RoomError) as e:
        room_from_dict(data)
    msg = str(e.value)
    assert needle in msg
    assert "\n" not in msg
