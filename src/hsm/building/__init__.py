"""Whole homes and multi-room buildings from one description.

text -> :func:`hsm.building.parse.read_building` (the rooms it names, each with its own text) ->
:func:`hsm.building.floorplan.plan_floor` (a floor plan: rooms, doors, windows) -> every room furnished by
the single-room pipeline (:mod:`hsm.building.furnish`) -> one house scene (:mod:`hsm.building.merge`),
checked (:mod:`hsm.building.checks`) and written (:mod:`hsm.building.write`).
"""
