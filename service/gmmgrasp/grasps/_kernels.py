"""Numba kernels of the grasp samplers' hot path: TSR samples composed into poses, pose checks.

Composing ``T_base_w[k] @ Tw(d) @ Tw_e[k]`` in numpy builds three ``(N, 3, 3)`` temporaries and runs two
batched matmuls; the ``gmm`` sampler composes hundreds to thousands of candidates per request, so one
fused loop matters. Kernels take only C-contiguous float64/int64 arrays (one specialisation each,
cached on disk).
"""

from __future__ import annotations

import math

from numba import njit

_jit = njit(cache=True, nogil=True, error_model="numpy")


@_jit
def _compose_one(T_base_w, Tw_e, k, d, i, out):  # type: ignore[no-untyped-def]  # numba kernel: numba infers the types, mypy cannot check them
    """``out[i] = T_base_w[k] @ [Rz Ry Rx (d[i, 3:6]), d[i, :3]] @ Tw_e[k]`` (no temporaries)."""
    cr, sr = math.cos(d[i, 3]), math.sin(d[i, 3])
    cp, sp = math.cos(d[i, 4]), math.sin(d[i, 4])
    cy, sy = math.cos(d[i, 5]), math.sin(d[i, 5])
    r00, r01, r02 = cp * cy, sr * sp * cy - cr * sy, cr * sp * cy + sr * sy
    r10, r11, r12 = cp * sy, sr * sp * sy + cr * cy, cr * sp * sy - sr * cy
    r20, r21, r22 = -sp, sr * cp, cr * cp
    # p_w = d_xyz + Rd @ t_w_e
    tx, ty, tz = Tw_e[k, 0, 3], Tw_e[k, 1, 3], Tw_e[k, 2, 3]
    px = d[i, 0] + r00 * tx + r01 * ty + r02 * tz
    py = d[i, 1] + r10 * tx + r11 * ty + r12 * tz
    pz = d[i, 2] + r20 * tx + r21 * ty + r22 * tz
    for r in range(3):
        a0, a1, a2 = T_base_w[k, r, 0], T_base_w[k, r, 1], T_base_w[k, r, 2]
        # row r of R_base_w @ Rd
        m0 = a0 * r00 + a1 * r10 + a2 * r20
        m1 = a0 * r01 + a1 * r11 + a2 * r21
        m2 = a0 * r02 + a1 * r12 + a2 * r22
        for c in range(3):
            out[i, r, c] = m0 * Tw_e[k, 0, c] + m1 * Tw_e[k, 1, c] + m2 * Tw_e[k, 2, c]
        out[i, r, 3] = a0 * px + a1 * py + a2 * pz + T_base_w[k, r, 3]
        out[i, 3, r] = 0.0
    out[i, 3, 3] = 1.0


@_jit
def compose_kernel(T_base_w, Tw_e, idx, d, out):  # type: ignore[no-untyped-def]  # numba kernel: numba infers the types, mypy cannot check them
    """``out[i] = T_base_w[idx[i]] @ Tw(d[i]) @ Tw_e[idx[i]]`` for every row.

    Shapes: ``T_base_w``, ``Tw_e`` ``(K, 4, 4)``; ``idx`` ``(N,)``; ``d`` ``(N, 6)``; ``out`` ``(N, 4, 4)``.
    """
    for i in range(idx.shape[0]):
        _compose_one(T_base_w, Tw_e, idx[i], d, i, out)


@_jit
def sample_compose_kernel(T_base_w, Tw_e, lower, upper, cdf, u, idx, d, out):  # type: ignore[no-untyped-def]  # numba kernel: numba infers the types, mypy cannot check them
    """Uniform TSR-set samples in one pass, from uniforms ``u`` ``(N, 7)`` drawn by the caller.

    ``u[i, 0]`` picks the TSR by inverse CDF over ``cdf`` ``(K,)``, ``u[i, 1:7]`` the displacement in
    its box ``[lower[k], upper[k]]`` ``(K, 6)``; writes ``idx`` ``(N,)``, ``d`` ``(N, 6)`` and the poses
    ``out`` ``(N, 4, 4)`` as ``compose_kernel`` does.
    """
    K = cdf.shape[0]
    for i in range(u.shape[0]):
        k = 0
        while k < K - 1 and u[i, 0] >= cdf[k]:
            k += 1
        idx[i] = k
        for j in range(6):
            d[i, j] = lower[k, j] + u[i, j + 1] * (upper[k, j] - lower[k, j])
        _compose_one(T_base_w, Tw_e, k, d, i, out)


@_jit
def check_poses_kernel(T, tol):  # type: ignore[no-untyped-def]  # numba kernel: numba infers the types, mypy cannot check them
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
