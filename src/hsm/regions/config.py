"""All thresholds of furniture support-region extraction, in one object.

Defaults follow the HSM paper (Sec. 3.3, Algorithm 1 and the supplement);
the few extra knobs that the paper leaves open are marked as ours.
Lengths are metres, areas square metres.
"""

from __future__ import annotations

from pydantic import BaseModel, ConfigDict, Field


class RegionConfig(BaseModel):
    """Thresholds for :func:`hsm.regions.extract.extract_support_regions`."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    # --- Algorithm 1: planar face clustering (paper) -------------------------
    t_norm: float = Field(default=0.9, gt=0, le=1)
    """A face joins a cluster if ``n · n_seed >= t_norm`` (seed = largest face)."""
    t_adj: float = Field(default=0.95, gt=0, le=1)
    """... and ``n · n_adjacent >= t_adj`` for the edge-neighbour it is reached from."""

    # --- plane fit and classification (paper supplement) ----------------------
    obb_tol: float = Field(default=0.01, ge=0)
    """Use the upright OBB if ``Vol(OBB_v) <= (1 + obb_tol) · Vol(OBB_u)``."""
    r_plane: float = Field(default=0.1, gt=0, le=1)
    """A cluster is planar if its thinnest OBB side is below ``r_plane`` × each other side."""
    t_hzn: float = Field(default=0.95, gt=0, le=1)
    """Horizontal if the plane normal's +Y component is at least this."""
    t_vert: float = Field(default=0.05, ge=0, lt=1)
    """Vertical if ``|normal_y|`` is below this."""

    # --- clearance (paper) ----------------------------------------------------
    t_clear: float = Field(default=0.05, ge=0)
    """Regions with less height clearance than this (metres) are dropped."""
    top_clearance: float = Field(default=0.5, gt=0)
    """Clearance given to top surfaces, which have nothing above them (metres)."""

    # --- divider segmentation (paper) ----------------------------------------
    t_seg: float = Field(default=0.8, gt=0, le=1)
    """A vertical surface cuts a horizontal one if it spans this share of its extent."""
    divider_band: float = Field(default=0.05, ge=0)
    """A divider's bottom must be at most this far above the surface it cuts (metres; ours)."""

    # --- what is a usable surface (ours; see docs/support_regions.md) -------
    min_width: float = Field(default=0.15, ge=0)
    """A region holds a ``min_width`` square everywhere: parts narrower than this are cut off by a
    morphological opening by ``min_width / 2`` (mitred), and a candidate with no such part is
    ``narrow`` (rails, rungs, caps, trims, backrest tops). The smallest objects that stand on their
    own (a cup, a glass, a candle: 7-8 cm) need about 3.5 cm of surface on each side to stand on a
    surface rather than balance on an edge (metres)."""
    min_area: float = Field(default=0.01, ge=0)
    """Regions smaller than this (m²) are dropped as fragments (the opening above already implies
    ``min_width²``; the official code uses 0.02)."""
    fragment_area: float = Field(default=0.004, ge=0)
    """Candidates under this area (m², 40 cm²) are ``fragment`` s: handles, knobs, edge bevels."""
    gap_merge: float = Field(default=0.02, ge=0)
    """Coplanar pieces separated by gaps of at most this (planks, slats, modelling seams) are one
    surface (a morphological closing), where nothing rises through the gap (metres)."""
    min_face_cover: float = Field(default=0.9, gt=0, le=1)
    """At least this share of a region must be actual upward faces; a merged region below it falls
    back to its faces alone (never a ring or a frame of rails filled into a solid polygon)."""
    low_step: float = Field(default=0.15, ge=0)
    """Surfaces less than this above the object's bottom are ``low_step`` s (feet, plinths, trestle
    bars) on objects that rise higher, unless they are a bottom shelf: covered by the object and, at
    their level, spanning ``shelf_share`` of its footprint (metres)."""
    shelf_share: float = Field(default=0.3, ge=0, le=1)
    """A near-floor covered level spanning at least this share of the object's footprint box is a
    bottom shelf (a cubby, a TV stand's lower shelf), not a step."""
    rest_tol: float = Field(default=0.01, ge=0)
    """A separable part (connected component) whose bottom is within this of an upward surface of
    another part rests on it (metres)."""
    object_share: float = Field(default=0.5, gt=0, le=1)
    """A part resting on a surface that covers less than this share of it and less than
    ``object_max_area``, is free-standing and no taller than ``top_clearance`` is an object on the
    surface (a book on a shelf): its tops are ``object_on_surface``, and its footprint is cut out of
    the surface."""
    object_max_area: float = Field(default=0.2, ge=0)
    """Objects on surfaces have at most this footprint (m²): the largest small objects of the
    category table (a monitor, a microwave) are about 0.55 × 0.38 m; seat cushions and mattresses
    are larger, and are the surface."""
    object_cover_max: float = Field(default=0.9, gt=0, le=1)
    """... unless the candidates resting on that surface together cover at least this share of it:
    then they are the surface (the seat cushions on a sofa's deck, a mattress on a bed frame)."""

    # --- ours: details the paper leaves open ----------------------------------
    level_tol: float = Field(default=0.005, ge=0)
    """Upward clusters whose heights differ by less than this merge into one level (metres)."""
    contact_tol: float = Field(default=0.004, ge=0)
    """Downward faces within this height of a surface rest on it; their footprint is cut out (metres)."""
    sample_spacing: float = Field(default=0.02, gt=0)
    """Grid spacing of clearance rays (metres), coarsened to keep at most ``max_samples`` per region."""
    max_samples: int = Field(default=400, ge=4)
    clearance_quantile: float = Field(default=0.1, ge=0, le=1)
    """Region clearance = this quantile of the per-ray free heights under covering geometry."""
    top_cover_max: float = Field(default=0.3, ge=0, le=1)
    """Covered from above on at most this share: a top surface; on at least ``1 -`` this: covered;
    in between the surface is split into a covered part and an open top part."""
    drop_enclosed: bool = True
    """Drop surfaces boxed in on every side (inside closed cabinets and drawers)."""
    open_share: float = Field(default=0.25, gt=0, le=1)
    """A side is open if at least this share of horizontal rays towards it escape the mesh."""
    exact_fit_area: float = Field(default=0.005, ge=0)
    """Clusters at least this large (m²) get the exact OBB fit; smaller ones the batched one (ours, for speed)."""
    upright_eps: float = Field(default=1e-9, ge=0)
    """An upright OBB of volume at most this (m³) is taken without fitting the unconstrained one."""
