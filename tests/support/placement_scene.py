"""The base-placement test scene: a can on a table in a room (shared by the fixtures and the tests)."""

from __future__ import annotations

from gmmgrasp import grasps

#: Table top height over the floor, [m].
TABLE_HEIGHT = 0.75
#: The paper's can.
CAN = grasps.Cylinder(radius=0.033, height=0.115)
