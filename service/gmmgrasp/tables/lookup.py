"""A per-table lookup of each voxel's calibrated probability on a fixed grid of orientations.

Base placement scores 10^5-10^6 (base, grasp) pairs a call; a full mixture evaluation per pair costs
~0.4-1 us, a lookup ~20-50 ns. The grid is ZYZ Euler angles ``R = Rz(alpha) Ry(beta) Rz(gamma)``:
``N_ALPHA`` x ``N_BETA`` x ``N_GAMMA`` nodes (alpha, gamma every 30 deg over a turn, beta every 30 deg
from 0 to 180 deg inclusive), 1008 per voxel, each the exact table probability rounded to 1/255 and
stored as uint8 (``nbytes``: 29 MB for panda's 28,526 voxels, 50 MB for baxter_left's 49,388). A query
keeps the voxel exact (the pose's position picks it as in ``ReachabilityTable.query``) and interpolates
the orientation trilinearly between the 8 surrounding nodes. A frame with z up (a mobile base on the
floor) only shifts ``alpha`` by its yaw, so a pair is an index computation and 8 loads.

The approximation (the orientation only; ``bench/base_placement.py`` and
``tests/unit/placement/test_scoring_lookup.py``): on its 10,000 bases x 64 can grasps the absolute
error per pair is 0.012 / 0.014 on average (panda / baxter_left), 0.07 / 0.09 at the 95th and 0.22 /
0.19 at the 99th percentile (sharp orientation boundaries fall between nodes), and 0.002 / 0.009 on a
base's score (the max over its grasps); uniformly random orientations in random voxels do worse (mean
0.04, p95 0.16). It is for choosing coarse candidates only: ``placement.place_base`` re-scores the best
of them with the exact query and refines, ranks and verifies on exact probabilities. A format-3 table's
lookup holds the P before its post-model (``ReachabilityTable.query_from_frames(..., corrected=False)``):
the trees depend on the exact position and orientation, and a walk per pair (~1.2 us) would cost the
lookup its point; the exact re-scoring is corrected.

Building evaluates every node of every voxel exactly (~30 s of one core per shipped table on the
2-core machine): ``start_build`` runs it in a background thread (the kernel releases the GIL) and a
voxel whose row is not built yet is evaluated exactly, so answers are right (only slower) meanwhile.
"""

from __future__ import annotations

import logging
import threading
import time
from typing import TYPE_CHECKING

import numpy as np
import numpy.typing as npt
from scipy.spatial.transform import Rotation

from gmmgrasp.reachability import _kernels as K  # noqa: N812  # K reads as the kernels' namespace

if TYPE_CHECKING:
    from gmmgrasp.tables.table import ReachabilityTable

FloatArray = npt.NDArray[np.float64]

logger = logging.getLogger(__name__)

#: Grid nodes: alpha and gamma over a turn (periodic), beta over [0, pi] with both ends.
N_ALPHA, N_BETA, N_GAMMA = 12, 7, 12
#: Voxel rows built per kernel call (a background build stops between chunks).
BUILD_CHUNK = 256


def node_rotations() -> FloatArray:
    """The grid's node rotations ``(N_ALPHA * N_BETA * N_GAMMA, 3, 3)`` in row order (alpha, beta, gamma)."""
    a = -np.pi + np.arange(N_ALPHA) * 2.0 * np.pi / N_ALPHA
    b = np.linspace(0.0, np.pi, N_BETA)
    g = -np.pi + np.arange(N_GAMMA) * 2.0 * np.pi / N_GAMMA
    A, B, G = np.meshgrid(a, b, g, indexing="ij")
    angles = np.stack([A.ravel(), B.ravel(), G.ravel()], axis=1)
    R = Rotation.from_euler("ZYZ", angles).as_matrix()  # intrinsic: Rz(a) Ry(b) Rz(g)
    return np.ascontiguousarray(R, dtype=np.float64)


class OrientationLookup:
    """One table's lookup rows ``values`` ``(n_slots, nodes)`` uint8 and ``built`` ``(n_slots,)`` flags.

    Obtain it with ``ReachabilityTable.orientation_lookup()`` (one per table, shared by threads);
    rows are written once and never change, so readers need no lock.
    """

    def __init__(self, table: ReachabilityTable) -> None:
        self.table = table
        self.nodes = N_ALPHA * N_BETA * N_GAMMA
        self.values = np.zeros((table.n_slots, self.nodes), dtype=np.uint8)
        self.built = np.zeros(table.n_slots, dtype=np.bool_)
        self._node_R = node_rotations()
        self._lock = threading.Lock()
        self._thread: threading.Thread | None = None
        self.build_time = 0.0  # [s] spent building so far

    @property
    def nbytes(self) -> int:
        """Memory held by the lookup, [bytes]."""
        return int(self.values.nbytes + self.built.nbytes)

    @property
    def built_fraction(self) -> float:
        return float(self.built.mean()) if self.built.size else 1.0

    @property
    def ready(self) -> bool:
        return bool(self.built.all())

    def build(self, slots: npt.NDArray[np.int64] | None = None, stop: threading.Event | None = None) -> None:
        """Build the rows of ``slots`` (default: every row not built yet), ``BUILD_CHUNK`` at a time."""
        todo = np.flatnonzero(~self.built) if slots is None else np.asarray(slots, dtype=np.int64)
        t = self.table
        for c0 in range(0, todo.size, BUILD_CHUNK):
            if stop is not None and stop.is_set():
                return
            chunk = np.ascontiguousarray(todo[c0 : c0 + BUILD_CHUNK], dtype=np.int64)
            start = time.perf_counter()
            K.build_lookup_rows(
                chunk, self._node_R, t.rep.code, t.rep.dim, t.slot_ref_quat, t._log_coef, t._kmeans,
                t._prec, t._log_scale, t._uniform, t.slot_c_n_components, t._c_log_coef, t._c_kmeans,
                t._c_prec, t._c_log_scale, t._r_v, t.calib_x, t.calib_y, self.values, self.built,
            )  # fmt: skip
            self.build_time += time.perf_counter() - start

    def start_build(self) -> threading.Thread:
        """Build every row in a daemon thread (once; later calls return the same thread)."""
        with self._lock:
            if self._thread is None:
                self._thread = threading.Thread(
                    target=self._build_and_log, name="orientation-lookup", daemon=True
                )
                self._thread.start()
            return self._thread

    def _build_and_log(self) -> None:
        self.build()
        logger.info(
            "orientation lookup of %s: %d voxels x %d orientations, %.1f MB, built in %.1f s",
            self.table.robot_name, self.table.n_slots, self.nodes, self.nbytes / 1e6, self.build_time,
        )

    def query_from_frames(self, T_frame_base: FloatArray, T_frame_tcp: FloatArray) -> tuple[FloatArray, int]:
        """``ReachabilityTable.query_from_frames(..., corrected=False)`` with interpolated orientations (see
        the module docstring): probabilities ``(N, K)`` and how many pairs were evaluated exactly (rows not
        built)."""
        Tb = np.ascontiguousarray(np.asarray(T_frame_base, dtype=np.float64))
        Tt = np.ascontiguousarray(np.asarray(T_frame_tcp, dtype=np.float64))
        self.table.check_frames(Tb, Tt)
        probability = np.zeros((Tb.shape[0], Tt.shape[0]))
        if probability.size == 0:
            return probability, 0
        t = self.table
        exact = K.lookup_from_frames_kernel(
            Tb, Tt, t.grid.origin, t.grid.resolution, t._shape, t.voxel_slot, N_ALPHA, N_BETA, N_GAMMA,
            self.values, self.built, t.rep.code, t.rep.dim, t.slot_ref_quat, t._log_coef, t._kmeans,
            t._prec, t._log_scale, t._uniform, t.slot_c_n_components, t._c_log_coef, t._c_kmeans,
            t._c_prec, t._c_log_scale, t._r_v, t.calib_x, t.calib_y, t.interpolate, probability,
        )  # fmt: skip
        return probability, int(exact)
