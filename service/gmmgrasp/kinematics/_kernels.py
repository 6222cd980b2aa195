"""Numba kernels for FK, the TCP Jacobian and Levenberg-Marquardt IK on a ``Chain``'s arrays.

Every kernel takes only C-contiguous writeable float64/int64 arrays and Python ints/floats/bools,
so each compiles to exactly one specialisation, cached on disk (``cache=True``). Frames are stored
in arrays with one extra leading slot: slot 0 is the world frame expressed in the base frame, slot
``j + 1`` is joint ``j``'s frame after its motion, so a joint's parent is slot ``parent[j] + 1``.

Options travel as two flat arrays (see ``OF_*`` / ``OI_*`` below) to keep signatures stable.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

# Indices into the float options array.
OF_TOL_P = 0  # position tolerance [m]
OF_TOL_O = 1  # orientation tolerance [rad]
OF_W_ROT = 2  # weight of orientation error vs position error [m/rad]
OF_LAM0 = 3  # initial damping
OF_LAM_MIN = 4
OF_LAM_MAX = 5  # damping above this: the attempt is stuck
OF_LAM_UP = 6  # damping multiplier on a rejected step
OF_LAM_DOWN = 7  # damping multiplier on an accepted step
OF_MAX_STEP = 8  # largest joint step per iteration [rad] or [m]
OF_STALL_RATIO = 9  # the cost must fall below this fraction over a stall window, or restart
N_OF = 10
# Indices into the int options array.
OI_MAX_ITER = 0  # iterations per attempt
OI_MAX_RESTARTS = 1
OI_BUDGET = 2  # hard cap on iterations over all attempts
OI_STALL_WINDOW = 3
N_OI = 4

_GOLDEN = np.uint64(0x9E3779B97F4A7C15)
_MIX1 = np.uint64(0xBF58476D1CE4E5B9)
_MIX2 = np.uint64(0x94D049BB133111EB)
_STREAM = np.uint64(0xD1B54A32D192ED03)
_S30 = np.uint64(30)
_S27 = np.uint64(27)
_S31 = np.uint64(31)
_S11 = np.uint64(11)
_INV_2_53 = 1.0 / 9007199254740992.0

_jit = njit(cache=True, nogil=True, error_model="numpy")
# Helpers are inlined at numba-IR level: passing a dozen arrays per call costs more than the
# arithmetic in them (measured ~15 % per IK iteration), for a one-time cold compile of ~15 s of
# CPU instead of ~10 s (then ~1 s to load from the on-disk cache).
_jit_inline = njit(cache=True, nogil=True, error_model="numpy", inline="always")


@_jit_inline
def _next_u64(state: np.ndarray) -> np.uint64:
    # splitmix64: tiny, good enough for restart seeds, and reproducible per pose.
    z = state[0] + _GOLDEN
    state[0] = z
    z = (z ^ (z >> _S30)) * _MIX1
    z = (z ^ (z >> _S27)) * _MIX2
    return z ^ (z >> _S31)


@_jit_inline
def _uniform(state: np.ndarray) -> float:
    return float(_next_u64(state) >> _S11) * _INV_2_53


@_jit
def _seed_stream(state: np.ndarray, base_seed: int, index: int) -> None:
    state[0] = np.uint64(base_seed) ^ (np.uint64(index) * _STREAM)
    _next_u64(state)


@_jit_inline
def _frames(q, M, axis, jtype, parent, T_bw, R, p):  # type: ignore[no-untyped-def]  # numba kernel: numba infers the types, mypy cannot check them
    """Fill ``R (dof+1, 3, 3)`` and ``p (dof+1, 3)`` with every joint frame in the base frame."""
    for r in range(3):
        for c in range(3):
            R[0, r, c] = T_bw[r, c]
        p[0, r] = T_bw[r, 3]
    dof = q.shape[0]
    for j in range(dof):
        i = j + 1
        pi = parent[j] + 1
        x = axis[j, 0]
        y = axis[j, 1]
        z = axis[j, 2]
        revolute = jtype[j] == 0
        if revolute:
            co = math.cos(q[j])
            si = math.sin(q[j])
            v = 1.0 - co
            q00 = co + x * x * v
            q01 = x * y * v - z * si
            q02 = x * z * v + y * si
            q10 = y * x * v + z * si
            q11 = co + y * y * v
            q12 = y * z * v - x * si
            q20 = z * x * v - y * si
            q21 = z * y * v + x * si
            q22 = co + z * z * v
        for r in range(3):
            # row r of A = R_parent @ M_rot, and the joint origin
            b0 = R[pi, r, 0]
            b1 = R[pi, r, 1]
            b2 = R[pi, r, 2]
            a0 = b0 * M[j, 0, 0] + b1 * M[j, 1, 0] + b2 * M[j, 2, 0]
            a1 = b0 * M[j, 0, 1] + b1 * M[j, 1, 1] + b2 * M[j, 2, 1]
            a2 = b0 * M[j, 0, 2] + b1 * M[j, 1, 2] + b2 * M[j, 2, 2]
            pr = b0 * M[j, 0, 3] + b1 * M[j, 1, 3] + b2 * M[j, 2, 3] + p[pi, r]
            if revolute:
                R[i, r, 0] = a0 * q00 + a1 * q10 + a2 * q20
                R[i, r, 1] = a0 * q01 + a1 * q11 + a2 * q21
                R[i, r, 2] = a0 * q02 + a1 * q12 + a2 * q22
                p[i, r] = pr
            else:
                R[i, r, 0] = a0
                R[i, r, 1] = a1
                R[i, r, 2] = a2
                p[i, r] = pr + (a0 * x + a1 * y + a2 * z) * q[j]


@_jit_inline
def _tcp(R, p, ee, T_et, Rt, pt):  # type: ignore[no-untyped-def]  # numba kernel: numba infers the types, mypy cannot check them
    """TCP rotation ``Rt (3, 3)`` and position ``pt (3,)`` in base from the frames."""
    i = ee + 1
    for r in range(3):
        b0 = R[i, r, 0]
        b1 = R[i, r, 1]
        b2 = R[i, r, 2]
        for c in range(3):
            Rt[r, c] = b0 * T_et[0, c] + b1 * T_et[1, c] + b2 * T_et[2, c]
        pt[r] = b0 * T_et[0, 3] + b1 * T_et[1, 3] + b2 * T_et[2, 3] + p[i, r]


@_jit_inline
def _jacobian(R, p, pt, axis, jtype, on_path, J):  # type: ignore[no-untyped-def]  # numba kernel: numba infers the types, mypy cannot check them
    """Geometric TCP Jacobian ``J (6, dof)``, rows ``[v; w]`` in base axes, origin at the TCP."""
    dof = axis.shape[0]
    for j in range(dof):
        if not on_path[j]:
            for r in range(6):
                J[r, j] = 0.0
            continue
        i = j + 1
        x = axis[j, 0]
        y = axis[j, 1]
        z = axis[j, 2]
        z0 = R[i, 0, 0] * x + R[i, 0, 1] * y + R[i, 0, 2] * z
        z1 = R[i, 1, 0] * x + R[i, 1, 1] * y + R[i, 1, 2] * z
        z2 = R[i, 2, 0] * x + R[i, 2, 1] * y + R[i, 2, 2] * z
        if jtype[j] == 0:
            d0 = pt[0] - p[i, 0]
            d1 = pt[1] - p[i, 1]
            d2 = pt[2] - p[i, 2]
            J[0, j] = z1 * d2 - z2 * d1
            J[1, j] = z2 * d0 - z0 * d2
            J[2, j] = z0 * d1 - z1 * d0
            J[3, j] = z0
            J[4, j] = z1
            J[5, j] = z2
        else:
            J[0, j] = z0
            J[1, j] = z1
            J[2, j] = z2
            J[3, j] = 0.0
            J[4, j] = 0.0
            J[5, j] = 0.0


@_jit_inline
def _pose_error(T_target, Rc, pc, e):  # type: ignore[no-untyped-def]  # numba kernel: numba infers the types, mypy cannot check them
    """Residual ``e (6,)`` = [p_t - p_c; log(R_t R_c^T)] in base axes; returns (|e_p| [m], angle [rad])."""
    e[0] = T_target[0, 3] - pc[0]
    e[1] = T_target[1, 3] - pc[1]
    e[2] = T_target[2, 3] - pc[2]
    # D = R_t @ R_c^T
    d00 = T_target[0, 0] * Rc[0, 0] + T_target[0, 1] * Rc[0, 1] + T_target[0, 2] * Rc[0, 2]
    d01 = T_target[0, 0] * Rc[1, 0] + T_target[0, 1] * Rc[1, 1] + T_target[0, 2] * Rc[1, 2]
    d02 = T_target[0, 0] * Rc[2, 0] + T_target[0, 1] * Rc[2, 1] + T_target[0, 2] * Rc[2, 2]
    d10 = T_target[1, 0] * Rc[0, 0] + T_target[1, 1] * Rc[0, 1] + T_target[1, 2] * Rc[0, 2]
    d11 = T_target[1, 0] * Rc[1, 0] + T_target[1, 1] * Rc[1, 1] + T_target[1, 2] * Rc[1, 2]
    d12 = T_target[1, 0] * Rc[2, 0] + T_target[1, 1] * Rc[2, 1] + T_target[1, 2] * Rc[2, 2]
    d20 = T_target[2, 0] * Rc[0, 0] + T_target[2, 1] * Rc[0, 1] + T_target[2, 2] * Rc[0, 2]
    d21 = T_target[2, 0] * Rc[1, 0] + T_target[2, 1] * Rc[1, 1] + T_target[2, 2] * Rc[1, 2]
    d22 = T_target[2, 0] * Rc[2, 0] + T_target[2, 1] * Rc[2, 1] + T_target[2, 2] * Rc[2, 2]
    vx = 0.5 * (d21 - d12)
    vy = 0.5 * (d02 - d20)
    vz = 0.5 * (d10 - d01)
    sin_t = math.sqrt(vx * vx + vy * vy + vz * vz)
    cos_t = 0.5 * (d00 + d11 + d22 - 1.0)
    angle = math.atan2(sin_t, cos_t)
    if sin_t > 1e-7:
        k = angle / sin_t
        if cos_t < -0.9:
            # Near pi the antisymmetric part vanishes; take the axis from the symmetric part,
            # signed by the antisymmetric part so the direction stays continuous.
            ax = math.sqrt(max(0.0, (d00 - cos_t) / (1.0 - cos_t)))
            ay = math.sqrt(max(0.0, (d11 - cos_t) / (1.0 - cos_t)))
            az = math.sqrt(max(0.0, (d22 - cos_t) / (1.0 - cos_t)))
            ax = ax if vx >= 0.0 else -ax
            ay = ay if vy >= 0.0 else -ay
            az = az if vz >= 0.0 else -az
            n = math.sqrt(ax * ax + ay * ay + az * az)
            e[3] = angle * ax / n
            e[4] = angle * ay / n
            e[5] = angle * az / n
        else:
            e[3] = k * vx
            e[4] = k * vy
            e[5] = k * vz
    elif cos_t > 0.0:
        e[3] = vx
        e[4] = vy
        e[5] = vz
    else:
        # Exactly pi: any axis with D = 2 a a^T - I; pick the largest diagonal.
        if d00 >= d11 and d00 >= d22:
            ax = math.sqrt(max(0.0, 0.5 * (d00 + 1.0)))
            ay = d01 / (2.0 * ax)
            az = d02 / (2.0 * ax)
        elif d11 >= d22:
            ay = math.sqrt(max(0.0, 0.5 * (d11 + 1.0)))
            ax = d01 / (2.0 * ay)
            az = d12 / (2.0 * ay)
        else:
            az = math.sqrt(max(0.0, 0.5 * (d22 + 1.0)))
            ax = d02 / (2.0 * az)
            ay = d12 / (2.0 * az)
        e[3] = angle * ax
        e[4] = angle * ay
        e[5] = angle * az
    perr = math.sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2])
    return perr, angle


@_jit
def fk_batch_kernel(Q, M, axis, jtype, parent, T_bw, ee, T_et, out):  # type: ignore[no-untyped-def]  # numba kernel: numba infers the types, mypy cannot check them
    """``out (N, 4, 4)`` = T_base_tcp for each row of ``Q (N, dof)``."""
    dof = Q.shape[1]
    R = np.empty((dof + 1, 3, 3))
    p = np.empty((dof + 1, 3))
    Rt = np.empty((3, 3))
    pt = np.empty(3)
    for n in range(Q.shape[0]):
        _frames(Q[n], M, axis, jtype, parent, T_bw, R, p)
        _tcp(R, p, ee, T_et, Rt, pt)
        for r in range(3):
            for c in range(3):
                out[n, r, c] = Rt[r, c]
            out[n, r, 3] = pt[r]
            out[n, 3, r] = 0.0
        out[n, 3, 3] = 1.0


@_jit
def jacobian_kernel(q, M, axis, jtype, parent, T_bw, ee, T_et, on_path, J):  # type: ignore[no-untyped-def]  # numba kernel: numba infers the types, mypy cannot check them
    """``J (6, dof)``: TCP Jacobian at ``q``, rows ``[v; w]`` in base axes, origin at the TCP."""
    dof = q.shape[0]
    R = np.empty((dof + 1, 3, 3))
    p = np.empty((dof + 1, 3))
    Rt = np.empty((3, 3))
    pt = np.empty(3)
    _frames(q, M, axis, jtype, parent, T_bw, R, p)
    _tcp(R, p, ee, T_et, Rt, pt)
    _jacobian(R, p, pt, axis, jtype, on_path, J)


@_jit_inline
def _evaluate(q, T_target, M, axis, jtype, parent, T_bw, ee, T_et, R, p, Rt, pt, e, w2):  # type: ignore[no-untyped-def]  # numba kernel: numba infers the types, mypy cannot check them
    """FK at ``q`` then the residual; returns (cost, |e_p| [m], angle [rad])."""
    _frames(q, M, axis, jtype, parent, T_bw, R, p)
    _tcp(R, p, ee, T_et, Rt, pt)
    perr, oerr = _pose_error(T_target, Rt, pt, e)
    cost = 0.5 * (e[0] * e[0] + e[1] * e[1] + e[2] * e[2] + w2 * (e[3] * e[3] + e[4] * e[4] + e[5] * e[5]))
    return cost, perr, oerr


@_jit_inline
def _solve_step(J, e, w2, lam, free, A, g, dq):  # type: ignore[no-untyped-def]  # numba kernel: numba infers the types, mypy cannot check them
    """``dq`` from (J^T W J + lam I) dq = J^T W e over the free joints (others: dq = 0), by Cholesky."""
    n = J.shape[1]
    for a in range(n):
        if not free[a]:
            g[a] = 0.0
            for b in range(a):
                A[a, b] = 0.0
            A[a, a] = 1.0
            continue
        s = J[0, a] * e[0] + J[1, a] * e[1] + J[2, a] * e[2]
        s += w2 * (J[3, a] * e[3] + J[4, a] * e[4] + J[5, a] * e[5])
        g[a] = s
        for b in range(a + 1):
            if free[b]:
                s = J[0, a] * J[0, b] + J[1, a] * J[1, b] + J[2, a] * J[2, b]
                s += w2 * (J[3, a] * J[3, b] + J[4, a] * J[4, b] + J[5, a] * J[5, b])
            else:
                s = 0.0
            A[a, b] = s
        A[a, a] += lam
    for a in range(n):
        s = A[a, a]
        for k in range(a):
            s -= A[a, k] * A[a, k]
        d = math.sqrt(s) if s > 1e-300 else 1e-150
        A[a, a] = d
        for b in range(a + 1, n):
            t = A[b, a]
            for k in range(a):
                t -= A[b, k] * A[a, k]
            A[b, a] = t / d
    for a in range(n):  # L y = g
        s = g[a]
        for k in range(a):
            s -= A[a, k] * dq[k]
        dq[a] = s / A[a, a]
    for a in range(n - 1, -1, -1):  # L^T dq = y
        s = dq[a]
        for k in range(a + 1, n):
            s -= A[k, a] * dq[k]
        dq[a] = s / A[a, a]


@_jit
def _solve_pose(T_target, seed, use_seed, home, lower, upper, chain, reach, of, oi, rng, ws, q_out):  # type: ignore[no-untyped-def]  # numba kernel: numba infers the types, mypy cannot check them
    """One pose: attempts from the seed (or home) then random restarts; best q into ``q_out``.

    ``chain`` = (M, axis, jtype, parent, T_bw, ee, T_et, on_path), ``reach`` = (centre, radius),
    ``ws`` = scratch arrays (see ``_workspace``). Returns (success, position error [m],
    orientation error [rad], iterations, restarts).
    """
    M, axis, jtype, parent, T_bw, ee, T_et, on_path = chain
    reach_center, reach_radius = reach
    ws_R, ws_p, ws_Rn, ws_pn, Rt, pt, e, en, J, A, g, dq, free, q, qn = ws
    dof = q.shape[0]
    tol_p = of[OF_TOL_P]
    tol_o = of[OF_TOL_O]
    w2 = of[OF_W_ROT] * of[OF_W_ROT]
    max_iter = oi[OI_MAX_ITER]
    max_restarts = oi[OI_MAX_RESTARTS]
    budget = oi[OI_BUDGET]
    stall_window = oi[OI_STALL_WINDOW]

    best_cost = np.inf
    best_perr = np.inf
    best_oerr = np.inf
    total = 0
    attempt = 0

    dx = T_target[0, 3] - reach_center[0]
    dy = T_target[1, 3] - reach_center[1]
    dz = T_target[2, 3] - reach_center[2]
    hopeless = math.sqrt(dx * dx + dy * dy + dz * dz) > reach_radius + tol_p

    while True:
        for k in range(dof):
            if attempt == 0:
                v = seed[k] if use_seed else home[k]
            else:
                v = lower[k] + _uniform(rng) * (upper[k] - lower[k])
            q[k] = min(max(v, lower[k]), upper[k])
        cost, perr, oerr = _evaluate(
            q, T_target, M, axis, jtype, parent, T_bw, ee, T_et, ws_R, ws_p, Rt, pt, e, w2
        )
        ok = perr <= tol_p and oerr <= tol_o
        if not ok and not hopeless:
            lam = of[OF_LAM0]
            stall_ref = cost
            since = 0
            need_J = True
            for _ in range(max_iter):
                if total >= budget:
                    break
                total += 1
                if need_J:
                    _jacobian(ws_R, ws_p, pt, axis, jtype, on_path, J)
                # Active set: a joint resting on a limit that the step pushes further out is frozen
                # and the step re-solved for the others, instead of clipping a non-descent step.
                for k in range(dof):
                    free[k] = 1
                for _pass in range(dof):
                    _solve_step(J, e, w2, lam, free, A, g, dq)
                    changed = False
                    for k in range(dof):
                        if free[k] and (
                            (q[k] <= lower[k] and dq[k] < 0.0) or (q[k] >= upper[k] and dq[k] > 0.0)
                        ):
                            free[k] = 0
                            changed = True
                    if not changed:
                        break
                big = 0.0
                for k in range(dof):
                    big = max(big, abs(dq[k]))
                scale = of[OF_MAX_STEP] / big if big > of[OF_MAX_STEP] else 1.0
                for k in range(dof):
                    qn[k] = min(max(q[k] + scale * dq[k], lower[k]), upper[k])
                cost_n, perr_n, oerr_n = _evaluate(
                    qn, T_target, M, axis, jtype, parent, T_bw, ee, T_et, ws_Rn, ws_pn, Rt, pt, en, w2
                )
                if cost_n < cost:
                    cost = cost_n
                    perr = perr_n
                    oerr = oerr_n
                    q[:] = qn
                    ws_R[:] = ws_Rn
                    ws_p[:] = ws_pn
                    e[:] = en
                    need_J = True
                    lam = max(lam * of[OF_LAM_DOWN], of[OF_LAM_MIN])
                    if perr <= tol_p and oerr <= tol_o:
                        ok = True
                        break
                else:
                    need_J = False
                    lam *= of[OF_LAM_UP]
                    if lam > of[OF_LAM_MAX]:
                        break
                since += 1
                if since >= stall_window:
                    if cost > of[OF_STALL_RATIO] * stall_ref:
                        break
                    stall_ref = cost
                    since = 0
        # attempt 0 always writes q_out: a cost that overflows to inf (a target ~1e290 m away) must
        # still return a configuration within the limits, never the scratch buffer's garbage.
        if ok or cost < best_cost or attempt == 0:
            best_cost = cost
            best_perr = perr
            best_oerr = oerr
            q_out[:] = q
        if ok:
            return True, best_perr, best_oerr, total, attempt
        if hopeless or total >= budget or attempt >= max_restarts:
            return False, best_perr, best_oerr, total, attempt
        attempt += 1


@_jit
def _workspace(dof):  # type: ignore[no-untyped-def]  # numba kernel: numba infers the types, mypy cannot check them
    """Scratch arrays for ``_solve_pose``, allocated once per batch."""
    return (
        np.empty((dof + 1, 3, 3)),
        np.empty((dof + 1, 3)),
        np.empty((dof + 1, 3, 3)),
        np.empty((dof + 1, 3)),
        np.empty((3, 3)),
        np.empty(3),
        np.empty(6),
        np.empty(6),
        np.empty((6, dof)),
        np.empty((dof, dof)),
        np.empty(dof),
        np.empty(dof),
        np.empty(dof, dtype=np.int64),
        np.empty(dof),
        np.empty(dof),
    )


@_jit
def ik_batch_kernel(  # type: ignore[no-untyped-def]  # numba kernel: numba infers the types, mypy cannot check them
    T_targets, seeds, use_seed, home, lower, upper, M, axis, jtype, parent, T_bw, ee, T_et, on_path,
    reach_center, reach_radius, of, oi, base_seed, out_q, out_ok, out_perr, out_oerr, out_iters,
    out_restarts,
):  # fmt: skip
    """Solve every pose of ``T_targets (N, 4, 4)``; ``seeds (N, dof)`` used only if ``use_seed``."""
    chain = (M, axis, jtype, parent, T_bw, ee, T_et, on_path)
    reach = (reach_center, reach_radius)
    ws = _workspace(axis.shape[0])
    rng = np.empty(1, dtype=np.uint64)
    for n in range(T_targets.shape[0]):
        _seed_stream(rng, base_seed, n)
        row = n if use_seed else 0
        ok, perr, oerr, iters, restarts = _solve_pose(
            T_targets[n], seeds[row], use_seed, home, lower, upper, chain, reach, of, oi, rng, ws, out_q[n]
        )
        out_ok[n] = ok
        out_perr[n] = perr
        out_oerr[n] = oerr
        out_iters[n] = iters
        out_restarts[n] = restarts
