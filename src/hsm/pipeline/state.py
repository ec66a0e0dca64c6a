"""The scene under construction: objects, motif trees, regions, report, meshes."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np
import trimesh

from .. import categories as cats
from ..assets import AssetLibrary
from ..motifs.arrangement import Arrangement, Leaf
from ..room import Room
from ..scene import MotifNode, Report, Scene, SceneObject, SupportRef, SupportRegion, Transform
from ..conventions import normalize_yaw


@dataclass
class LeafInfo:
    """What the pipeline knows about a motif leaf beyond its mesh."""

    requirement_id: int | None
    description: str = ""
    attributes: list[str] = field(default_factory=list)


@dataclass
class SceneState:
    """Mutable state of one run; :meth:`snapshot` freezes it into a :class:`Scene`."""

    text: str
    seed: int
    options: dict
    room: Room
    assets: AssetLibrary
    planner: Any = None
    """The planner of the run (every reasoning step goes through it)."""
    report: Report = field(default_factory=Report)
    objects: list[SceneObject] = field(default_factory=list)
    motifs: list[MotifNode] = field(default_factory=list)
    regions: list[SupportRegion] = field(default_factory=list)
    meshes: dict[str, trimesh.Trimesh] = field(default_factory=dict)
    """Object id -> mesh in the object's own frame."""
    host_regions: dict[str, list] = field(default_factory=dict)
    """Object id -> analytic support regions of its asset (asset frame), when the generator knows them."""
    walk_needs: list = field(default_factory=list)
    """Access needs (:class:`hsm.layout.walkways.AccessNeed`, floor frame) of the floor motifs placed so far:
    later floor solves keep a walkway to them."""
    walk_cut: list[str] = field(default_factory=list)
    """Labels of the access needs of requested objects no walkway reaches (reported as warnings)."""
    off_wall: list[str] = field(default_factory=list)
    """Floor motifs meant for a wall that the layout placed away from the walls (reported as warnings)."""
    grow: float = 0.0
    """Linear factor by which a larger room would let the requested floor objects that did not fit stand, with
    their walkways (0: nothing a larger floor would fix)."""
    _counters: dict[str, int] = field(default_factory=dict)
    _motif_count: int = 0

    def new_id(self, category: str) -> str:
        k = self._counters.get(category, 0)
        self._counters[category] = k + 1
        return f"{category}_{k}"

    def add_arrangement(self, arr: Arrangement, origin: np.ndarray, level: str, support: SupportRef,
                        info: dict[str, LeafInfo]) -> list[SceneObject]:
        """Add every leaf of ``arr`` posed by ``origin`` (4×4 world-from-arrangement); returns the new objects.

        ``info`` maps leaf labels to their requirement. Ids are made unique in the scene; the motif
        tree is recorded with the same ids.
        """
        owners: dict[int, str] = {}

        def walk(a: Arrangement) -> None:
            a.node_id = f"motif_{self._motif_count}"
            self._motif_count += 1
            for m in a.members:
                if isinstance(m, Leaf):
                    m.object_id = self.new_id(m.category)
                    owners[id(m)] = a.node_id
                else:
                    walk(m)

        walk(arr)
        new = []
        by_label = {cats.normalize(k): v for k, v in info.items()}
        for leaf, mat in arr.world_leaves(origin):
            li = by_label.get(cats.normalize(leaf.label)) or LeafInfo(None)
            yaw = float(np.degrees(np.arctan2(mat[0, 2], mat[2, 2])))
            obj = SceneObject(id=leaf.object_id, category=leaf.category,
                              description=li.description or leaf.description or leaf.label.replace("_", " "),
                              level=level, asset=leaf.ref,
                              transform=Transform(position=tuple(round(float(v), 9) for v in mat[:3, 3]),
                                                  yaw_deg=normalize_yaw(round(yaw, 9))),
                              dimensions=leaf.dims, support=support, motif_id=owners[id(leaf)],
                              requirement_id=li.requirement_id, attributes=list(li.attributes))
            self.objects.append(obj)
            self.meshes[obj.id] = leaf.mesh
            new.append(obj)
        self.motifs.append(arr.to_motif_node())
        return new

    def add_motif(self, built, origin: np.ndarray, level: str, support: SupportRef,
                  requested: bool = True) -> list[SceneObject]:
        """Place a :class:`~hsm.pipeline.compose.BuiltMotif` and record its asset substitutions.

        ``requested=False`` marks objects the text did not ask for (extras, suggestions): they carry no
        requirement id.
        """
        for sub in built.substitutions:
            if sub not in self.report.substitutions:
                self.report.substitutions = [*self.report.substitutions, sub]
        info = built.info if requested else {k: LeafInfo(None, v.description, v.attributes)
                                             for k, v in built.info.items()}
        return self.add_arrangement(built.arrangement, origin, level, support, info)

    def replace_objects(self, objects: list[SceneObject]) -> None:
        """Take the optimiser's moved copies (same ids)."""
        by_id = {o.id: o for o in objects}
        self.objects = [by_id.get(o.id, o) for o in self.objects]

    def snapshot(self) -> Scene:
        return Scene(text=self.text, seed=self.seed, options=self.options, room=self.room,
                     objects=list(self.objects), motifs=list(self.motifs), regions=list(self.regions),
                     report=self.report.model_copy(deep=True))

    def add_region(self, region: SupportRegion) -> None:
        if not any(r.id == region.id for r in self.regions):
            self.regions.append(region)
