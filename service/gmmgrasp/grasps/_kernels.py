"""Numba kernel composing TSR samples into poses: ``T_base_w[k] @ Tw(d) @ Tw_e[k]`` in one fused loop.

The numpy version builds three temporaries of ``(N, 3, 3)`` and runs two batched matmuls; the candidate
stage of the ``gmm`` sampler composes thousands of poses per request, so this is its hot spot. Takes
only C-contiguous float64/int64 arrays (one specialisation, cached on disk).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

_jit = njit(cache=True, nogil=True, error_model="numpy")


@_jit
def compose_kernel(T_base_w, Tw_e, idx, d, out):  # type: ignore[no-untyped-def]
    """``out[i] = T_base_w[idx[i]] @ [Rz Ry Rx (d[i, 3:6]), d[i, :3]] @ Tw_e[idx[i]]``.

    Shapes: ``T_base_w``, ``Tw_e`` ``(K, 4, 4)``; ``idx`` ``(N,)``; ``d`` ``(N, 6)``; ``out`` ``(N, 4, 4)``.
    """
    Rd = np.empty((3, 3))
    M = np.empty((3, 3))
    for i in range(idx.shape[0]):
        k = idx[i]
        cr, sr = math.cos(d[i, 3]), math.sin(d[i, 3])
        cp, sp = math.cos(d[i, 4]), math.sin(d[i, 4])
        cy, sy = math.cos(d[i, 5]), math.sin(d[i, 5])
        Rd[0, 0] = cp * cy
        Rd[0, 1] = sr * sp * cy - cr * sy
        Rd[0, 2] = cr * sp * cy + sr * sy
        Rd[1, 0] = cp * sy
        Rd[1, 1] = sr * sp * sy + cr * cy
        Rd[1, 2] = cr * sp * sy - sr * cy
        Rd[2, 0] = -sp
        Rd[2, 1] = sr * cp
        Rd[2, 2] = cr * cp
        # M = R_base_w @ Rd ; position p_w = d_xyz + Rd @ t_w_e
        for r in range(3):
            for c in range(3):
                M[r, c] = (
                    T_base_w[k, r, 0] * Rd[0, c] + T_base_w[k, r, 1] * Rd[1, c] + T_base_w[k, r, 2] * Rd[2, c]
                )
        px = d[i, 0] + Rd[0, 0] * Tw_e[k, 0, 3] + Rd[0, 1] * Tw_e[k, 1, 3] + Rd[0, 2] * Tw_e[k, 2, 3]
        py = d[i, 1] + Rd[1, 0] * Tw_e[k, 0, 3] + Rd[1, 1] * Tw_e[k, 1, 3] + Rd[1, 2] * Tw_e[k, 2, 3]
        pz = d[i, 2] + Rd[2, 0] * Tw_e[k, 0, 3] + Rd[2, 1] * Tw_e[k, 1, 3] + Rd[2, 2] * Tw_e[k, 2, 3]
        for r in range(3):
            for c in range(3):
                out[i, r, c] = M[r, 0] * Tw_e[k, 0, c] + M[r, 1] * Tw_e[k, 1, c] + M[r, 2] * Tw_e[k, 2, c]
            out[i, r, 3] = (
                T_base_w[k, r, 0] * px + T_base_w[k, r, 1] * py + T_base_w[k, r, 2] * pz + T_base_w[k, r, 3]
            )
            out[i, 3, r] = 0.0
        out[i, 3, 3] = 1.0


@_jit
def check_poses_kernel(T, tol):  # type: ignore[no-untyped-def]
    """First bad pose of ``T`` ``(N, 4, 4)``: ``(index, code, orthonormality error, det)``, index -1 if none.

    Codes: 1 non-finite entry, 2 rotation block not orthonormal within ``tol`` or a reflection,
    3 last row not (0, 0, 0, 1). One pass, no temporaries: it sits on the reachability hot path.
    """
    for i in range(T.shape[0]):
        for r in range(4):
            for c in range(4):
                if not math.isfinite(T[i, r, c]):
                    return i, 1, 0.0, 0.0
        err = 0.0
        for a in range(3):
            for b in range(3):
                g = T[i, 0, a] * T[i, 0, b] + T[i, 1, a] * T[i, 1, b] + T[i, 2, a] * T[i, 2, b]
                if a == b:
                    g -= 1.0
                err = max(err, abs(g))
        det = (
            T[i, 0, 0] * (T[i, 1, 1] * T[i, 2, 2] - T[i, 1, 2] * T[i, 2, 1])
            - T[i, 0, 1] * (T[i, 1, 0] * T[i, 2, 2] - T[i, 1, 2] * T[i, 2, 0])
            + T[i, 0, 2] * (T[i, 1, 0] * T[i, 2, 1] - T[i, 1, 1] * T[i, 2, 0])
        )
        if err > tol or det < 0.0:
            return i, 2, err, det
        if (
            abs(T[i, 3, 0]) > 1e-9
            or abs(T[i, 3, 1]) > 1e-9
            or abs(T[i, 3, 2]) > 1e-9
            or abs(T[i, 3, 3] - 1.0) > 1e-9
        ):
            return i, 3, err, det
    return -1, 0, 0.0, 0.0
