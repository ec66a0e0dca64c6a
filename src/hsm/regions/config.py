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
    t_norm: float = Field(0.9, gt=0, le=1)
    """A face joins a cluster if ``n · n_seed >= t_norm`` (seed = largest face)."""
    t_adj: float = Field(0.95, gt=0, le=1)
    """... and ``n · n_adjacent >= t_adj`` for the edge-neighbour it is reached from."""

    # --- plane fit and classification (paper supplement) ----------------------
    obb_tol: float = Field(0.01, ge=0)
    """Use the upright OBB if ``Vol(OBB_v) <= (1 + obb_tol) · Vol(OBB_u)``."""
    r_plane: float = Field(0.1, gt=0, le=1)
    """A cluster is planar if its thinnest OBB side is below ``r_plane`` × each other side."""
    t_hzn: float = Field(0.95, gt=0, le=1)
    """Horizontal if the plane normal's +Y component is at least this."""
    t_vert: float = Field(0.05, ge=0, lt=1)
    """Vertical if ``|normal_y|`` is below this."""

    # --- clearance (paper) ----------------------------------------------------
    t_clear: float = Field(0.05, ge=0)
    """Regions with less height clearance than this (metres) are dropped."""
    top_clearance: float = Field(0.5, gt=0)
    """Clearance given to top surfaces, which have nothing above them (metres)."""

    # --- divider segmentation (paper) ----------------------------------------
    t_seg: float = Field(0.8, gt=0, le=1)
    """A vertical surface cuts a horizontal one if it spans this share of its extent."""
    divider_band: float = Field(0.05, ge=0)
    """A divider's bottom must be at most this far above the surface it cuts (metres; ours)."""

    # --- size filters ---------------------------------------------------------
    min_extent: float = Field(0.05, ge=0)
    """Regions narrower than this in either extent (minimum rotated rectangle) are dropped."""
    min_area: float = Field(0.01, ge=0)
    """Regions smaller than this (m²) are dropped (ours, 10 cm × 10 cm; the official code uses 0.02)."""

    # --- ours: details the paper leaves open ----------------------------------
    level_tol: float = Field(0.005, ge=0)
    """Upward clusters whose heights differ by less than this merge into one level (metres)."""
    seam_gap: float = Field(0.005, ge=0)
    """Gaps narrower than this (metres) inside one level are closed (modelling seams, T-junctions; ours)."""
    contact_tol: float = Field(0.004, ge=0)
    """Downward faces within this height of a surface rest on it; their footprint is cut out (metres)."""
    sample_spacing: float = Field(0.02, gt=0)
    """Grid spacing of clearance rays (metres), coarsened to keep at most ``max_samples`` per region."""
    max_samples: int = Field(400, ge=4)
    clearance_quantile: float = Field(0.1, ge=0, le=1)
    """Region clearance = this quantile of the per-ray free heights under covering geometry."""
    top_cover_max: float = Field(0.3, ge=0, le=1)
    """Covered from above on at most this share: a top surface; on at least ``1 -`` this: covered;
    in between the surface is split into a covered part and an open top part."""
    drop_enclosed: bool = True
    """Drop surfaces boxed in on every side (inside closed cabinets and drawers)."""
    open_share: float = Field(0.25, gt=0, le=1)
    """A side is open if at least this share of horizontal rays towards it escape the mesh."""
    exact_fit_area: float = Field(0.005, ge=0)
    """Clusters at least this large (m²) get the exact OBB fit; smaller ones the batched one (ours, for speed)."""
    upright_eps: float = Field(1e-9, ge=0)
    """An upright OBB of volume at most this (m³) is taken without fitting the unconstrained one."""
