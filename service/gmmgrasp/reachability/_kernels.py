"""Numba kernels: rotation -> representation coordinates, log-Haar densities, mixture log-densities.

These are the hot path of a table query (one pass per pose, no temporaries) and are shared with the
vectorised ``Representation.to_coords`` so that fitting and querying can never disagree.
Quaternions are ``(x, y, z, w)`` everywhere.
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np
import numpy.typing as npt

FloatArray = npt.NDArray[np.float64]

#: Representation codes used by the kernels (``Representation.code``).
EULER = 0
QUATERNION = 1
ROTVEC = 2
TANGENT = 3

LOG_8PI2 = math.log(8.0 * math.pi * math.pi)
LOG_PI2 = math.log(math.pi * math.pi)
LOG_2PI = math.log(2.0 * math.pi)


@nb.njit(cache=True, inline="always")
def _matrix_to_quat(R: FloatArray, q: FloatArray) -> None:
    """Shepperd's method: the numerically stable branch is the largest of w, x, y, z. Sets ``w >= 0``."""
    r00 = R[0, 0]
    r11 = R[1, 1]
    r22 = R[2, 2]
    tr = r00 + r11 + r22
    if tr >= r00 and tr >= r11 and tr >= r22:
        s = math.sqrt(max(1.0 + tr, 0.0)) * 2.0
        w = 0.25 * s
        x = (R[2, 1] - R[1, 2]) / s
        y = (R[0, 2] - R[2, 0]) / s
        z = (R[1, 0] - R[0, 1]) / s
    elif r00 >= r11 and r00 >= r22:
        s = math.sqrt(max(1.0 + r00 - r11 - r22, 0.0)) * 2.0
        w = (R[2, 1] - R[1, 2]) / s
        x = 0.25 * s
        y = (R[0, 1] + R[1, 0]) / s
        z = (R[0, 2] + R[2, 0]) / s
    elif r11 >= r22:
        s = math.sqrt(max(1.0 + r11 - r00 - r22, 0.0)) * 2.0
        w = (R[0, 2] - R[2, 0]) / s
        x = (R[0, 1] + R[1, 0]) / s
        y = 0.25 * s
        z = (R[1, 2] + R[2, 1]) / s
    else:
        s = math.sqrt(max(1.0 + r22 - r00 - r11, 0.0)) * 2.0
        w = (R[1, 0] - R[0, 1]) / s
        x = (R[0, 2] + R[2, 0]) / s
        y = (R[1, 2] + R[2, 1]) / s
        z = 0.25 * s
    n = math.sqrt(x * x + y * y + z * z + w * w)
    if w < 0.0:
        n = -n
    q[0] = x / n
    q[1] = y / n
    q[2] = z / n
    q[3] = w / n


@nb.njit(cache=True, inline="always")
def _quat_to_rotvec(x: float, y: float, z: float, w: float, out: FloatArray) -> None:
    """Rotation vector (angle in [0, pi] times unit axis) of a unit quaternion (any sign)."""
    if w < 0.0:
        x, y, z, w = -x, -y, -z, -w
    s = math.sqrt(x * x + y * y + z * z)
    # small angle: theta ~ 2 s / w, so x_rot ~ 2 v / w (w ~ 1)
    f = 2.0 / w if s < 1e-12 else 2.0 * math.atan2(s, w) / s
    out[0] = f * x
    out[1] = f * y
    out[2] = f * z


@nb.njit(cache=True)
def coords_one(R: FloatArray, code: int, q_ref: FloatArray, q_tmp: FloatArray, out: FloatArray) -> None:
    """Coordinates of one rotation ``R`` (3, 3) in representation ``code`` into ``out``.

    ``q_ref`` (x, y, z, w) is the tangent representation's reference rotation (ignored otherwise);
    ``q_tmp`` is a (4,) scratch buffer.
    """
    if code != EULER:
        _matrix_to_quat(R, q_tmp)
    coords_from_quat(R, code, q_ref, q_tmp, out)


@nb.njit(cache=True)
def coords_from_quat(R: FloatArray, code: int, q_ref: FloatArray, q: FloatArray, out: FloatArray) -> None:
    """``coords_one`` given ``q = _matrix_to_quat(R)`` (unused for euler): one rotation's quaternion serves
    the tangent coordinates of several slots (an interpolated query's corners) bit for bit."""
    if code == EULER:
        # R = Rz(yaw) Ry(pitch) Rx(roll): coordinates (roll, pitch, yaw)
        out[0] = math.atan2(R[2, 1], R[2, 2])
        out[1] = math.asin(min(1.0, max(-1.0, -R[2, 0])))
        out[2] = math.atan2(R[1, 0], R[0, 0])
        return
    if code == QUATERNION:
        out[0] = q[0]
        out[1] = q[1]
        out[2] = q[2]
        out[3] = q[3]
        return
    if code == ROTVEC:
        _quat_to_rotvec(q[0], q[1], q[2], q[3], out)
        return
    # TANGENT: log(R_ref^T R), i.e. the quaternion conj(q_ref) * q
    ax, ay, az, aw = -q_ref[0], -q_ref[1], -q_ref[2], q_ref[3]
    bx, by, bz, bw = q[0], q[1], q[2], q[3]
    rx = aw * bx + ax * bw + ay * bz - az * by
    ry = aw * by - ax * bz + ay * bw + az * bx
    rz = aw * bz + ax * by - ay * bx + az * bw
    rw = aw * bw - ax * bx - ay * by - az * bz
    _quat_to_rotvec(rx, ry, rz, rw, out)


@nb.njit(cache=True)
def log_haar_one(x: FloatArray, code: int) -> float:
    """Log of the Haar density (normalised to 1 over SO(3)) at coordinates ``x``.

    euler: cos(pitch) / (8 pi^2) on (-pi, pi] x [-pi/2, pi/2] x (-pi, pi], w.r.t. Lebesgue measure;
    rotvec / tangent: (2 - 2 cos t) / t^2 / (8 pi^2) on the ball t = |x| <= pi;
    quaternion: 1 / pi^2 w.r.t. the surface measure of the hemisphere w >= 0 of S^3 (area pi^2).
    Outside the chart's domain the result is ``-inf``.
    """
    if code == EULER:
        c = math.cos(x[1])
        if c <= 0.0 or abs(x[0]) > math.pi or abs(x[2]) > math.pi:
            return -math.inf
        return math.log(c) - LOG_8PI2
    if code == QUATERNION:
        return -LOG_PI2
    t2 = x[0] * x[0] + x[1] * x[1] + x[2] * x[2]
    if t2 > math.pi * math.pi * (1.0 + 1e-12):
        return -math.inf
    if t2 < 1e-8:
        # (2 - 2 cos t) / t^2 = 1 - t^2 / 12 + O(t^4)
        return math.log1p(-t2 / 12.0) - LOG_8PI2
    t = math.sqrt(t2)
    return math.log(2.0 - 2.0 * math.cos(t)) - 2.0 * math.log(t) - LOG_8PI2


@nb.njit(cache=True)
def coords_batch(R: FloatArray, code: int, q_ref: FloatArray, dim: int) -> FloatArray:
    """Coordinates ``(N, dim)`` of rotations ``R`` ``(N, 3, 3)``; ``q_ref`` is ``(N, 4)`` or ``(1, 4)``."""
    n = R.shape[0]
    out = np.empty((n, dim))
    q_tmp = np.empty(4)
    shared = q_ref.shape[0] == 1
    for i in range(n):
        coords_one(R[i], code, q_ref[0] if shared else q_ref[i], q_tmp, out[i])
    return out


@nb.njit(cache=True)
def log_haar_batch(x: FloatArray, code: int) -> FloatArray:
    """Log-Haar density at each row of ``x`` ``(N, D)``."""
    n = x.shape[0]
    out = np.empty(n)
    for i in range(n):
        out[i] = log_haar_one(x[i], code)
    return out


@nb.njit(cache=True)
def mixture_logpdf_one(x: FloatArray, log_coef: FloatArray, means: FloatArray, prec: FloatArray) -> float:
    """Log-density of one point under a full-covariance mixture.

    ``log_coef[k] = log w_k - D/2 log(2 pi) - log det L_k`` (``-inf`` for padding components),
    ``prec[k]`` the lower triangle of ``L_k^{-1}`` (``Sigma_k = L_k L_k^T``) packed by rows
    (``gmm.pack_lower``: entry ``(i, j)``, ``j <= i``, at ``i (i + 1) / 2 + j``). ``means`` may be
    float32 (a table's, as in its file): each is widened exactly before the float64 arithmetic.
    """
    m = log_coef.shape[0]
    d = x.shape[0]
    best = -math.inf
    acc = 0.0
    for k in range(m):
        c = log_coef[k]
        if c == -math.inf:
            continue
        if d == 3:  # the shipped charts': the loop below unrolled, the same operations in its order
            e0 = x[0] - means[k, 0]
            e1 = x[1] - means[k, 1]
            e2 = x[2] - means[k, 2]
            s0 = 0.0 + prec[k, 0] * e0
            s1 = 0.0 + prec[k, 1] * e0 + prec[k, 2] * e1
            s2 = 0.0 + prec[k, 3] * e0 + prec[k, 4] * e1 + prec[k, 5] * e2
            maha = 0.0 + s0 * s0 + s1 * s1 + s2 * s2
        else:
            maha = 0.0
            at = 0
            for i in range(d):
                s = 0.0
                for j in range(i + 1):
                    s += prec[k, at] * (x[j] - means[k, j])
                    at += 1
                maha += s * s
        v = c - 0.5 * maha
        # streaming log-sum-exp: one pass, no temporaries (the first term's rescale, exp(-inf) times
        # 0, is 0: skipped)
        if v > best:
            acc = 1.0 if best == -math.inf and acc == 0.0 else acc * math.exp(best - v) + 1.0
            best = v
        else:
            acc += math.exp(v - best)
    if best == -math.inf:
        return -math.inf
    if acc == 1.0:  # one term (or the others underflowed): log(1) is 0
        return best + 0.0
    return best + math.log(acc)


@nb.njit(cache=True)
def mixture_logpdf_batch(
    x: FloatArray, slot: npt.NDArray[np.int64], log_coef: FloatArray, means: FloatArray, prec: FloatArray
) -> FloatArray:
    """Log-density of each row of ``x`` under the mixture of slot ``slot[i]`` (``-inf`` if slot < 0)."""
    n = x.shape[0]
    out = np.empty(n)
    for i in range(n):
        s = slot[i]
        if s < 0:
            out[i] = -math.inf
        else:
            out[i] = mixture_logpdf_one(x[i], log_coef[s], means[s], prec[s])
    return out


@nb.njit(cache=True)
def interp_one(p: float, xs: FloatArray, ys: FloatArray) -> float:
    """``np.interp(p, xs, ys)`` for ascending ``xs`` (clamped at the ends), by bisection."""
    k = xs.shape[0]
    if p <= xs[0]:
        return float(ys[0])
    if p >= xs[k - 1]:
        return float(ys[k - 1])
    lo, hi = 0, k - 1
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if xs[mid] <= p:
            lo = mid
        else:
            hi = mid
    dx = xs[hi] - xs[lo]
    if dx <= 0.0:
        return float(ys[hi])
    return float(ys[lo] + (ys[hi] - ys[lo]) * (p - xs[lo]) / dx)


#: Score-mode calibration (table format 2): ``calib_x`` / ``calib_y`` hold one monotone map per voxel
#: class from an unclipped log-odds score to P, the class ``c``'s knots in the band
#: ``[c * SCORE_BAND - SCORE_SPAN, c * SCORE_BAND + SCORE_SPAN]`` (scores are clamped to +-SCORE_SPAN),
#: so one ascending knot list serves every class. A map whose first knot is negative is in score mode
#: (a Bayes-probability map starts at >= 0). Classes: 0 = the reachable mixture only
#: (score ``log(r_v p(x) / (Z_v h(x)))``; a uniform model scores ``log r_v``), 1 = a complement model
#: too (the two-class log-odds ``log(r_v p(x) / Z_v) - log((1 - r_v) p_u(x) / Z_u)``).
SCORE_SPAN = 40.0
SCORE_BAND = 100.0
SCORE_CLASSES = 2
#: An interpolating table (``interpolated_probability``) may carry ``POST_MAPS`` more maps, one per
#: approach direction (``approach_bin``), in the bands after the classes': from the interpolated
#: probability ``P`` (at ``POST_OFFSET + b * SCORE_BAND + P``) to the final one.
POST_OFFSET = SCORE_CLASSES * SCORE_BAND
POST_MAPS = 3
#: ``approach_bin``: the TCP's approach axis (z) points down (its base-frame z below -APPROACH_Z), up
#: (above +APPROACH_Z) or sideways (between).
APPROACH_Z = 0.5


@nb.njit(cache=True, inline="always")
def approach_bin(R: FloatArray) -> int:
    """0 down, 1 sideways, 2 up: the approach axis' (``R[:, 2]``) base-frame z (``APPROACH_Z``)."""
    az = R[2, 2]
    if az < -APPROACH_Z:
        return 0
    if az > APPROACH_Z:
        return 2
    return 1


@nb.njit(cache=True, inline="always")
def score_to_probability(cls: int, score: float, calib_x: FloatArray, calib_y: FloatArray) -> float:
    """P of a class score through the score-mode map (see ``SCORE_SPAN``)."""
    z = min(max(score, -SCORE_SPAN), SCORE_SPAN) + cls * SCORE_BAND
    return interp_one(z, calib_x, calib_y)


@nb.njit(cache=True, inline="always")
def class_score(
    x: FloatArray,
    lh: float,
    lp: float,
    s: int,
    uniform: npt.NDArray[np.bool_],
    c_mode: npt.NDArray[np.int64],
    c_log_coef: FloatArray,
    c_means: FloatArray,
    c_prec: FloatArray,
    log_scale: FloatArray,
    c_log_scale: FloatArray,
) -> tuple[int, float]:
    """(class, score) of chart point ``x`` in slot ``s``; ``lh`` log-Haar, ``lp`` the reachable mixture's
    log-density there (ignored for a uniform model)."""
    lr = lh if uniform[s] else lp
    cm = c_mode[s]
    if cm < 0:
        return 0, lr - lh + log_scale[s]
    lu = lh if cm == 0 else mixture_logpdf_one(x, c_log_coef[s], c_means[s], c_prec[s])
    a = lr + log_scale[s]
    b = lu + c_log_scale[s]
    if a == -math.inf:
        return 1, -math.inf
    if b == -math.inf:
        return 1, math.inf
    return 1, a - b


#: ``query_kernel`` visits a batch of at least this many poses voxel by voxel (``voxel_order``) when it
#: interpolates: each pose reads the models of 4 voxels, and a large batch scattered over the grid
#: would fetch them from memory again and again (the order changes no answer, only which pose's is
#: computed first).
ORDER_MIN_BATCH = 4096


@nb.njit(cache=True)
def voxel_order(
    T: FloatArray, origin: FloatArray, inv_res: float, nx: int, ny: int, nz: int
) -> npt.NDArray[np.int64]:
    """The poses ``T`` ``(N, 4, 4)`` by their voxel's index (a stable counting sort; off the grid first)."""
    n = T.shape[0]
    key = np.empty(n, dtype=np.int64)
    count = np.zeros(nx * ny * nz + 2, dtype=np.int64)
    for i in range(n):
        fx = (T[i, 0, 3] - origin[0]) * inv_res
        fy = (T[i, 1, 3] - origin[1]) * inv_res
        fz = (T[i, 2, 3] - origin[2]) * inv_res
        k = 0
        if fx >= 0.0 and fy >= 0.0 and fz >= 0.0 and fx < nx and fy < ny and fz < nz:
            k = (int(fx) * ny + int(fy)) * nz + int(fz) + 1
        key[i] = k
        count[k + 1] += 1
    for k in range(1, count.shape[0]):
        count[k] += count[k - 1]
    order = np.empty(n, dtype=np.int64)
    for i in range(n):
        k = key[i]
        order[count[k]] = i
        count[k] += 1
    return order


@nb.njit(cache=True)
def query_kernel(
    T: FloatArray,
    origin: FloatArray,
    resolution: float,
    shape: npt.NDArray[np.int64],
    voxel_slot: npt.NDArray[np.int32],
    code: int,
    dim: int,
    q_ref: FloatArray,
    log_coef: FloatArray,
    means: FloatArray,
    prec: FloatArray,
    log_scale: FloatArray,
    uniform: npt.NDArray[np.bool_],
    c_mode: npt.NDArray[np.int64],
    c_log_coef: FloatArray,
    c_means: FloatArray,
    c_prec: FloatArray,
    c_log_scale: FloatArray,
    r_v: FloatArray,
    calib_x: FloatArray,
    calib_y: FloatArray,
    interpolate: bool,
    probability: FloatArray,
    log_density: FloatArray,
    voxel: npt.NDArray[np.int64],
    in_workspace: npt.NDArray[np.bool_],
) -> None:
    """The table query, one pass per pose (see ``ReachabilityTable.query``).

    ``log_scale[s] = log r_v - log Z_v``; ``probability = clip(r_v p(x) / (Z_v h(x)), 0, 1)``;
    ``log_density = log p(x)`` (the raw mixture density). A slot flagged ``uniform`` (too few
    samples to fit) has the Haar model: ``P = r_v`` and ``p(x) = h(x)``. A slot with a complement
    model (``c_mode >= 0``: the mixture of its unreachable orientations, ``c_log_scale[s] =
    log(1 - r_v) - log Z_u``) serves ``P = 1 - clip((1 - r_v) p_u(x) / (Z_u h(x)), 0, 1)``
    (``c_mode == 0``: uniform complement, ``P = r_v``). Non-empty ``calib_x`` / ``calib_y`` knots
    map the in-workspace Bayes probability through a monotone piecewise-linear recalibration.
    """
    n = T.shape[0]
    x = np.empty(dim)
    xc = np.empty(dim)
    q_tmp = np.empty(4)
    nx, ny, nz = shape[0], shape[1], shape[2]
    inv_res = 1.0 / resolution
    score_mode = calib_x.shape[0] > 0 and calib_x[0] < 0.0
    ordered = interpolate and n >= ORDER_MIN_BATCH
    order = voxel_order(T, origin, inv_res, nx, ny, nz) if ordered else np.empty(0, dtype=np.int64)
    for at in range(n):
        i = order[at] if ordered else at
        fx = (T[i, 0, 3] - origin[0]) * inv_res
        fy = (T[i, 1, 3] - origin[1]) * inv_res
        fz = (T[i, 2, 3] - origin[2]) * inv_res
        probability[i] = 0.0
        log_density[i] = -math.inf
        in_workspace[i] = False
        voxel[i] = -1
        if not (fx >= 0.0 and fy >= 0.0 and fz >= 0.0 and fx < nx and fy < ny and fz < nz):
            continue
        ix, iy, iz = int(fx), int(fy), int(fz)
        v = (ix * ny + iy) * nz + iz
        voxel[i] = v
        s = voxel_slot[v]
        R = T[i, :3, :3]
        if s < 0 and not interpolate:
            continue
        if code != EULER:  # one quaternion serves the own voxel and every interpolation corner
            _matrix_to_quat(R, q_tmp)
        if s >= 0:
            in_workspace[i] = True
            coords_from_quat(R, code, q_ref[s], q_tmp, x)
            if uniform[s]:
                log_density[i] = log_haar_one(x, code)
            else:
                log_density[i] = mixture_logpdf_one(x, log_coef[s], means[s], prec[s])
        if interpolate:  # (next to a modelled voxel, an empty one's pose is not certainly unreachable)
            probability[i] = interpolated_probability(
                T[i, 0, 3], T[i, 1, 3], T[i, 2, 3], R, q_tmp, s, log_density[i], x, origin, resolution,
                shape, voxel_slot, code, q_ref, log_coef, means, prec, log_scale, uniform, c_mode,
                c_log_coef, c_means, c_prec, c_log_scale, r_v, calib_x, calib_y, xc,
            )  # fmt: skip
            continue
        lh = log_haar_one(x, code)
        if lh == -math.inf:
            continue
        if score_mode:
            cls, sc = class_score(
                x, lh, log_density[i], s, uniform, c_mode, c_log_coef, c_means, c_prec, log_scale, c_log_scale
            )
            probability[i] = score_to_probability(cls, sc, calib_x, calib_y)
            continue
        cm = c_mode[s]
        if cm == 0 or (cm < 0 and uniform[s]):
            probability[i] = r_v[s]
        elif cm > 0:
            lu = mixture_logpdf_one(x, c_log_coef[s], c_means[s], c_prec[s])
            z = lu - lh + c_log_scale[s]
            probability[i] = 0.0 if z >= 0.0 else 1.0 - math.exp(z)
        else:
            lp = log_density[i]
            if lp == -math.inf:
                continue
            z = lp - lh + log_scale[s]
            probability[i] = 1.0 if z >= 0.0 else math.exp(z)
    if calib_x.shape[0] > 0 and not score_mode and not interpolate:
        for i in range(n):
            if in_workspace[i]:
                probability[i] = interp_one(probability[i], calib_x, calib_y)


@nb.njit(cache=True, inline="always")
def slot_probability(
    R: FloatArray,
    s: int,
    code: int,
    q_ref: FloatArray,
    log_coef: FloatArray,
    means: FloatArray,
    prec: FloatArray,
    log_scale: FloatArray,
    uniform: npt.NDArray[np.bool_],
    c_mode: npt.NDArray[np.int64],
    c_log_coef: FloatArray,
    c_means: FloatArray,
    c_prec: FloatArray,
    c_log_scale: FloatArray,
    r_v: FloatArray,
    calib_x: FloatArray,
    calib_y: FloatArray,
    x: FloatArray,
    q_tmp: FloatArray,
) -> float:
    """Calibrated probability of orientation ``R`` (3, 3) in slot ``s >= 0`` (``query_kernel``'s, without
    the raw density); ``x`` ``(dim,)`` and ``q_tmp`` ``(4,)`` are scratch buffers."""
    if code != EULER:
        _matrix_to_quat(R, q_tmp)
    coords_from_quat(R, code, q_ref[s], q_tmp, x)
    return coords_probability(
        x, s, code, False, 0.0, log_coef, means, prec, log_scale, uniform, c_mode, c_log_coef, c_means,
        c_prec, c_log_scale, r_v, calib_x, calib_y,
    )  # fmt: skip


@nb.njit(cache=True, inline="always")
def coords_probability(
    x: FloatArray,
    s: int,
    code: int,
    have_lp: bool,
    lp_known: float,
    log_coef: FloatArray,
    means: FloatArray,
    prec: FloatArray,
    log_scale: FloatArray,
    uniform: npt.NDArray[np.bool_],
    c_mode: npt.NDArray[np.int64],
    c_log_coef: FloatArray,
    c_means: FloatArray,
    c_prec: FloatArray,
    c_log_scale: FloatArray,
    r_v: FloatArray,
    calib_x: FloatArray,
    calib_y: FloatArray,
) -> float:
    """``slot_probability`` at slot ``s``'s chart point ``x``; ``have_lp``: ``lp_known`` is the reachable
    mixture's log-density there already (a query's own voxel), not evaluated again.

    Score mode skips what the answer does not depend on: the log-Haar density of a two-mixture slot
    (its class-1 score ``log(r_v p / Z) - log((1 - r_v) p_u / Z_u)`` has none; only its chart-domain
    test, ``log_haar_one``'s ``-inf``, is kept) and the mixtures of a point outside the chart."""
    if calib_x.shape[0] > 0 and calib_x[0] < 0.0:  # score mode (``SCORE_SPAN``)
        if code in (ROTVEC, TANGENT):
            t2 = x[0] * x[0] + x[1] * x[1] + x[2] * x[2]
            if t2 > math.pi * math.pi * (1.0 + 1e-12):  # log_haar_one's -inf
                return 0.0
            lh = log_haar_one(x, code) if uniform[s] or c_mode[s] <= 0 else 0.0
        else:
            lh = log_haar_one(x, code)
            if lh == -math.inf:
                return 0.0
        if uniform[s]:
            lp = lh
        elif have_lp:
            lp = lp_known
        else:
            lp = mixture_logpdf_one(x, log_coef[s], means[s], prec[s])
        cls, sc = class_score(
            x, lh, lp, s, uniform, c_mode, c_log_coef, c_means, c_prec, log_scale, c_log_scale
        )
        return score_to_probability(cls, sc, calib_x, calib_y)
    lh = log_haar_one(x, code)
    cm = c_mode[s]
    p = 0.0
    if lh == -math.inf:
        p = 0.0
    elif cm == 0 or (cm < 0 and uniform[s]):
        p = r_v[s]
    elif cm > 0:
        z = mixture_logpdf_one(x, c_log_coef[s], c_means[s], c_prec[s]) - lh + c_log_scale[s]
        p = 0.0 if z >= 0.0 else 1.0 - math.exp(z)
    else:
        lp = lp_known if have_lp else mixture_logpdf_one(x, log_coef[s], means[s], prec[s])
        if lp == -math.inf:
            p = 0.0
        else:
            z = lp - lh + log_scale[s]
            p = 1.0 if z >= 0.0 else math.exp(z)
    return interp_one(p, calib_x, calib_y) if calib_x.shape[0] > 0 else p


@nb.njit(cache=True, inline="always")
def interpolated_probability(
    px: float,
    py: float,
    pz: float,
    R: FloatArray,
    q: FloatArray,
    own: int,
    lp_own: float,
    x_own: FloatArray,
    origin: FloatArray,
    resolution: float,
    shape: npt.NDArray[np.int64],
    voxel_slot: npt.NDArray[np.int32],
    code: int,
    q_ref: FloatArray,
    log_coef: FloatArray,
    means: FloatArray,
    prec: FloatArray,
    log_scale: FloatArray,
    uniform: npt.NDArray[np.bool_],
    c_mode: npt.NDArray[np.int64],
    c_log_coef: FloatArray,
    c_means: FloatArray,
    c_prec: FloatArray,
    c_log_scale: FloatArray,
    r_v: FloatArray,
    calib_x: FloatArray,
    calib_y: FloatArray,
    x: FloatArray,
) -> float:
    """P of orientation ``R`` at position ``(px, py, pz)`` (base frame, [m]) interpolated linearly
    between 4 of the 8 voxel centres around it, the corners of the cell's Kuhn simplex holding the
    position (piecewise linear and continuous, like trilinear interpolation, at half its cost): each
    corner's voxel answers for the same orientation (``slot_probability``); a voxel without a model
    (or outside the grid) answers 0. A table's probability thus varies continuously with the position
    instead of jumping at voxel faces. A post-interpolation map (``POST_OFFSET``) then recalibrates a
    non-zero result.

    Given ``q = _matrix_to_quat(R)`` (one per pose for every corner; unused
    for euler) and what the query knows of its own voxel, slot ``own`` (negative: none): the chart point
    ``x_own`` and the reachable mixture's log-density ``lp_own`` there (the own voxel is one of the
    simplex's corners: the axes whose fraction is >= 0.5 come first in the walk). ``x`` is scratch."""
    nx, ny, nz = shape[0], shape[1], shape[2]
    inv_res = 1.0 / resolution
    fx = (px - origin[0]) * inv_res - 0.5
    fy = (py - origin[1]) * inv_res - 0.5
    fz = (pz - origin[2]) * inv_res - 0.5
    ix, iy, iz = math.floor(fx), math.floor(fy), math.floor(fz)
    w0, w1, w2 = fx - ix, fy - iy, fz - iz
    # Kuhn (Freudenthal) simplex of the cell: walk from the low corner along the axes in order of
    # decreasing fraction; the corners' weights are the successive differences of the sorted fractions
    a0, a1, a2 = 0, 1, 2
    if w1 > w0:
        a0, a1 = 1, 0
    wa0 = w0 if a0 == 0 else w1
    wa1 = w0 if a1 == 0 else w1
    if w2 > wa0:
        a0, a1, a2 = 2, a0, a1
    elif w2 > wa1:
        a1, a2 = 2, a1
    f0 = w0 if a0 == 0 else (w1 if a0 == 1 else w2)
    f1 = w0 if a1 == 0 else (w1 if a1 == 1 else w2)
    f2 = w0 if a2 == 0 else (w1 if a2 == 1 else w2)
    total = 0.0
    for corner in range(4):
        if corner > 0:
            axis = a0 if corner == 1 else (a1 if corner == 2 else a2)
            if axis == 0:
                ix += 1
            elif axis == 1:
                iy += 1
            else:
                iz += 1
        if corner == 0:
            wt = 1.0 - f0
        elif corner == 1:
            wt = f0 - f1
        elif corner == 2:
            wt = f1 - f2
        else:
            wt = f2
        if wt <= 0.0 or ix < 0 or iy < 0 or iz < 0 or ix >= nx or iy >= ny or iz >= nz:
            continue
        s = voxel_slot[(ix * ny + iy) * nz + iz]
        if s < 0:
            continue
        xs = x_own  # the query's own voxel: its coordinates and reachable density are known
        if s != own:
            coords_from_quat(R, code, q_ref[s], q, x)
            xs = x
        total += wt * coords_probability(
            xs, s, code, s == own, lp_own, log_coef, means, prec, log_scale, uniform, c_mode, c_log_coef,
            c_means, c_prec, c_log_scale, r_v, calib_x, calib_y,
        )  # fmt: skip
    k = calib_x.shape[0]
    if total > 0.0 and k > 0 and calib_x[k - 1] >= POST_OFFSET - SCORE_SPAN:
        return interp_one(POST_OFFSET + approach_bin(R) * SCORE_BAND + total, calib_x, calib_y)
    return total


#: ``slot_at`` of a position outside the grid: below the file's slot codes (``tables/format.py``:
#: -1 sampled and empty, -2 not sampled).
OUTSIDE = -3


@nb.njit(cache=True, inline="always")
def base_tcp_cell(
    Tb: FloatArray, Tt: FloatArray, origin: FloatArray, inv_res: float
) -> tuple[float, float, float]:
    """Grid coordinates (voxels from the grid's origin) of TCP pose ``Tt`` seen from base pose ``Tb``
    (both ``(4, 4)`` in one frame): ``p_base_tcp = R_frame_base^T (p_frame_tcp - p_frame_base)``."""
    d0 = Tt[0, 3] - Tb[0, 3]
    d1 = Tt[1, 3] - Tb[1, 3]
    d2 = Tt[2, 3] - Tb[2, 3]
    fx = ((Tb[0, 0] * d0 + Tb[1, 0] * d1 + Tb[2, 0] * d2) - origin[0]) * inv_res
    fy = ((Tb[0, 1] * d0 + Tb[1, 1] * d1 + Tb[2, 1] * d2) - origin[1]) * inv_res
    fz = ((Tb[0, 2] * d0 + Tb[1, 2] * d1 + Tb[2, 2] * d2) - origin[2]) * inv_res
    return fx, fy, fz


@nb.njit(cache=True, inline="always")
def slot_at(
    fx: float, fy: float, fz: float, nx: int, ny: int, nz: int, voxel_slot: npt.NDArray[np.int32]
) -> int:
    """The slot of the voxel holding grid coordinates ``(fx, fy, fz)``: ``-1`` for a voxel without a
    model, ``OUTSIDE`` off the grid."""
    if not (fx >= 0.0 and fy >= 0.0 and fz >= 0.0 and fx < nx and fy < ny and fz < nz):
        return OUTSIDE
    return int(voxel_slot[(int(fx) * ny + int(fy)) * nz + int(fz)])


@nb.njit(cache=True, inline="always")
def base_tcp_rotation(Tb: FloatArray, Tt: FloatArray, R: FloatArray) -> None:
    """``R = R_frame_base^T R_frame_tcp`` ``(3, 3)``: the TCP's rotation in the base frame."""
    for r in range(3):
        for c in range(3):
            R[r, c] = Tb[0, r] * Tt[0, c] + Tb[1, r] * Tt[1, c] + Tb[2, r] * Tt[2, c]


@nb.njit(cache=True)
def query_from_frames_kernel(
    T_frame_base: FloatArray,
    T_frame_tcp: FloatArray,
    origin: FloatArray,
    resolution: float,
    shape: npt.NDArray[np.int64],
    voxel_slot: npt.NDArray[np.int32],
    code: int,
    dim: int,
    q_ref: FloatArray,
    log_coef: FloatArray,
    means: FloatArray,
    prec: FloatArray,
    log_scale: FloatArray,
    uniform: npt.NDArray[np.bool_],
    c_mode: npt.NDArray[np.int64],
    c_log_coef: FloatArray,
    c_means: FloatArray,
    c_prec: FloatArray,
    c_log_scale: FloatArray,
    r_v: FloatArray,
    calib_x: FloatArray,
    calib_y: FloatArray,
    interpolate: bool,
    probability: FloatArray,
) -> None:
    """``probability[n, k]`` of TCP pose ``k`` seen from base pose ``n`` (both ``T_frame_*`` in one frame).

    The probability of ``query_kernel`` for ``T_base_tcp = T_frame_base[n]^-1 @ T_frame_tcp[k]``,
    composed in registers (no ``(N, K, 4, 4)`` temporary) and without the raw density, which costs
    a second mixture evaluation in complement-model slots and is not needed to rank bases.
    ``probability`` must be zero-filled by the caller.
    """
    n_base = T_frame_base.shape[0]
    n_tcp = T_frame_tcp.shape[0]
    R = np.empty((3, 3))
    x = np.empty(dim)
    q_tmp = np.empty(4)
    nx, ny, nz = shape[0], shape[1], shape[2]
    inv_res = 1.0 / resolution
    for n in range(n_base):
        Tb = T_frame_base[n]
        for j in range(n_tcp):
            Tt = T_frame_tcp[j]
            fx, fy, fz = base_tcp_cell(Tb, Tt, origin, inv_res)
            s = slot_at(fx, fy, fz, nx, ny, nz, voxel_slot)
            if s == OUTSIDE or (s < 0 and not interpolate):
                continue
            base_tcp_rotation(Tb, Tt, R)
            if interpolate:
                if code != EULER:
                    _matrix_to_quat(R, q_tmp)
                probability[n, j] = interpolated_probability(
                    fx * resolution + origin[0], fy * resolution + origin[1], fz * resolution + origin[2],
                    R, q_tmp, -1, 0.0, x, origin, resolution, shape, voxel_slot, code, q_ref, log_coef,
                    means, prec, log_scale, uniform, c_mode, c_log_coef, c_means, c_prec, c_log_scale, r_v,
                    calib_x, calib_y, x,
                )  # fmt: skip
                continue
            probability[n, j] = slot_probability(
                R, s, code, q_ref, log_coef, means, prec, log_scale, uniform, c_mode, c_log_coef,
                c_means, c_prec, c_log_scale, r_v, calib_x, calib_y, x, q_tmp,
            )  # fmt: skip


@nb.njit(cache=True, inline="always")
def zyz_one(R: FloatArray) -> tuple[float, float, float]:
    """Angles ``(alpha, beta, gamma)`` of ``R = Rz(alpha) Ry(beta) Rz(gamma)``; ``gamma = 0`` at the poles
    (``beta`` 0 or pi), where only ``alpha +- gamma`` is defined."""
    c = R[2, 2]
    if R[0, 2] * R[0, 2] + R[1, 2] * R[1, 2] > 1e-18:
        beta = math.acos(min(1.0, max(-1.0, c)))
        return math.atan2(R[1, 2], R[0, 2]), beta, math.atan2(R[2, 1], -R[2, 0])
    if c > 0.0:
        return math.atan2(R[1, 0], R[0, 0]), 0.0, 0.0
    return math.atan2(-R[1, 0], -R[0, 0]), math.pi, 0.0


@nb.njit(cache=True, inline="always")
def lookup_one(
    row: npt.NDArray[np.uint8], alpha: float, beta: float, gamma: float, na: int, nb_: int, ng: int
) -> float:
    """Trilinear interpolation of one slot's ``row`` (``(na, nb_, ng)`` nodes, flattened, in 1/255) at
    ZYZ angles in ``[-pi, pi]`` / ``[0, pi]`` (``zyz_one``'s): ``alpha`` / ``gamma`` nodes
    ``-pi + i 2 pi / n`` (periodic), ``beta`` nodes ``j pi / (nb_ - 1)``."""
    fa = (alpha + math.pi) * (na / (2.0 * math.pi))
    fb = beta * ((nb_ - 1) / math.pi)
    fg = (gamma + math.pi) * (ng / (2.0 * math.pi))
    a0 = int(fa)
    g0 = int(fg)
    b0 = min(max(int(fb), 0), nb_ - 2)
    wa = fa - a0
    wb = min(max(fb - b0, 0.0), 1.0)
    wg = fg - g0
    a0 %= na
    g0 %= ng
    a1 = (a0 + 1) % na
    g1 = (g0 + 1) % ng
    r00 = (a0 * nb_ + b0) * ng
    r01 = (a0 * nb_ + b0 + 1) * ng
    r10 = (a1 * nb_ + b0) * ng
    r11 = (a1 * nb_ + b0 + 1) * ng
    v0 = (1.0 - wb) * ((1.0 - wg) * row[r00 + g0] + wg * row[r00 + g1]) + wb * (
        (1.0 - wg) * row[r01 + g0] + wg * row[r01 + g1]
    )
    v1 = (1.0 - wb) * ((1.0 - wg) * row[r10 + g0] + wg * row[r10 + g1]) + wb * (
        (1.0 - wg) * row[r11 + g0] + wg * row[r11 + g1]
    )
    return ((1.0 - wa) * v0 + wa * v1) * (1.0 / 255.0)


@nb.njit(cache=True, nogil=True)
def build_lookup_rows(
    slots: npt.NDArray[np.int64],
    node_R: FloatArray,
    code: int,
    dim: int,
    q_ref: FloatArray,
    log_coef: FloatArray,
    means: FloatArray,
    prec: FloatArray,
    log_scale: FloatArray,
    uniform: npt.NDArray[np.bool_],
    c_mode: npt.NDArray[np.int64],
    c_log_coef: FloatArray,
    c_means: FloatArray,
    c_prec: FloatArray,
    c_log_scale: FloatArray,
    r_v: FloatArray,
    calib_x: FloatArray,
    calib_y: FloatArray,
    values: npt.NDArray[np.uint8],
    built: npt.NDArray[np.bool_],
) -> None:
    """Fill ``values[s]`` with slot ``s``'s exact probability at every node rotation ``node_R`` ``(M, 3, 3)``
    (rounded to 1/255), then set ``built[s]``; releases the GIL (a background thread builds tables)."""
    x = np.empty(dim)
    q_tmp = np.empty(4)
    for i in range(slots.shape[0]):
        s = slots[i]
        for m in range(node_R.shape[0]):
            p = slot_probability(
                node_R[m], s, code, q_ref, log_coef, means, prec, log_scale, uniform, c_mode, c_log_coef,
                c_means, c_prec, c_log_scale, r_v, calib_x, calib_y, x, q_tmp,
            )  # fmt: skip
            values[s, m] = np.uint8(min(255.0, max(0.0, p * 255.0 + 0.5)))
        built[s] = True


@nb.njit(cache=True)
def lookup_from_frames_kernel(
    T_frame_base: FloatArray,
    T_frame_tcp: FloatArray,
    origin: FloatArray,
    resolution: float,
    shape: npt.NDArray[np.int64],
    voxel_slot: npt.NDArray[np.int32],
    n_alpha: int,
    n_beta: int,
    n_gamma: int,
    values: npt.NDArray[np.uint8],
    built: npt.NDArray[np.bool_],
    code: int,
    dim: int,
    q_ref: FloatArray,
    log_coef: FloatArray,
    means: FloatArray,
    prec: FloatArray,
    log_scale: FloatArray,
    uniform: npt.NDArray[np.bool_],
    c_mode: npt.NDArray[np.int64],
    c_log_coef: FloatArray,
    c_means: FloatArray,
    c_prec: FloatArray,
    c_log_scale: FloatArray,
    r_v: FloatArray,
    calib_x: FloatArray,
    calib_y: FloatArray,
    interpolate: bool,
    probability: FloatArray,
) -> int:
    """``query_from_frames_kernel``'s ``probability[n, k]`` with the orientation interpolated in the slot's
    lookup row (``lookup_one``) where ``built[s]``, exact elsewhere; returns the exact evaluations. A
    row holds its voxel's own answer (an interpolating table's answer at the voxel centre); where
    there is no row (an empty voxel, or one not built yet), an interpolating table answers exactly
    (``interpolated_probability``).

    A base frame with z up (a mobile base on the floor) only shifts the TCP's ZYZ ``alpha`` by its yaw,
    so each grasp's angles are computed once and a pair costs its voxel index plus 8 loads.
    ``probability`` must be zero-filled by the caller.
    """
    n_base = T_frame_base.shape[0]
    n_tcp = T_frame_tcp.shape[0]
    # per grasp: alpha, and the beta / gamma cell and weights (a z-up base does not change them)
    zyz = np.empty((n_tcp, 3))
    cell = np.empty((n_tcp, 3), dtype=np.int64)  # (beta row offsets r0, r1 as b0 * ng, (b0 + 1) * ng; g0)
    g1s = np.empty(n_tcp, dtype=np.int64)
    weight = np.empty((n_tcp, 2))  # wb, wg
    for j in range(n_tcp):
        a, b, g = zyz_one(T_frame_tcp[j, :3, :3])
        zyz[j, 0], zyz[j, 1], zyz[j, 2] = a, b, g
        fb = b * ((n_beta - 1) / math.pi)
        fg = (g + math.pi) * (n_gamma / (2.0 * math.pi))  # g in [-pi, pi]: fg >= 0
        b0 = min(max(int(fb), 0), n_beta - 2)
        g0 = int(fg)
        weight[j, 0] = min(max(fb - b0, 0.0), 1.0)
        weight[j, 1] = fg - g0
        cell[j, 0], cell[j, 1], cell[j, 2] = b0 * n_gamma, (b0 + 1) * n_gamma, g0 % n_gamma
        g1s[j] = (g0 + 1) % n_gamma
    stride = n_beta * n_gamma
    scale_a = n_alpha / (2.0 * math.pi)
    R = np.empty((3, 3))
    x = np.empty(dim)
    q_tmp = np.empty(4)
    nx, ny, nz = shape[0], shape[1], shape[2]
    inv_res = 1.0 / resolution
    exact = 0
    for n in range(n_base):
        Tb = T_frame_base[n]
        upright = abs(Tb[2, 2] - 1.0) < 1e-12
        yaw = math.atan2(Tb[1, 0], Tb[0, 0])
        for j in range(n_tcp):
            Tt = T_frame_tcp[j]
            fx, fy, fz = base_tcp_cell(Tb, Tt, origin, inv_res)
            s = slot_at(fx, fy, fz, nx, ny, nz, voxel_slot)
            if s == OUTSIDE or (s < 0 and not interpolate):
                continue
            if s >= 0 and built[s] and upright:
                row = values[s]
                fa = (zyz[j, 0] - yaw + 3.0 * math.pi) * scale_a  # alpha - yaw > -3 pi: fa > 0
                a0 = int(fa)
                wa = fa - a0
                a0 %= n_alpha
                o0 = a0 * stride
                o1 = ((a0 + 1) % n_alpha) * stride
                r0, r1, g0 = cell[j, 0], cell[j, 1], cell[j, 2]
                g1 = g1s[j]
                wb, wg = weight[j, 0], weight[j, 1]
                v0 = (1.0 - wb) * ((1.0 - wg) * row[o0 + r0 + g0] + wg * row[o0 + r0 + g1]) + wb * (
                    (1.0 - wg) * row[o0 + r1 + g0] + wg * row[o0 + r1 + g1]
                )
                v1 = (1.0 - wb) * ((1.0 - wg) * row[o1 + r0 + g0] + wg * row[o1 + r0 + g1]) + wb * (
                    (1.0 - wg) * row[o1 + r1 + g0] + wg * row[o1 + r1 + g1]
                )
                probability[n, j] = ((1.0 - wa) * v0 + wa * v1) * (1.0 / 255.0)
                continue
            base_tcp_rotation(Tb, Tt, R)
            if s >= 0 and built[s]:
                a, b, g = zyz_one(R)
                probability[n, j] = lookup_one(values[s], a, b, g, n_alpha, n_beta, n_gamma)
                continue
            exact += 1
            if interpolate:
                if code != EULER:
                    _matrix_to_quat(R, q_tmp)
                probability[n, j] = interpolated_probability(
                    fx * resolution + origin[0], fy * resolution + origin[1], fz * resolution + origin[2],
                    R, q_tmp, -1, 0.0, x, origin, resolution, shape, voxel_slot, code, q_ref, log_coef,
                    means, prec, log_scale, uniform, c_mode, c_log_coef, c_means, c_prec, c_log_scale, r_v,
                    calib_x, calib_y, x,
                )  # fmt: skip
                continue
            probability[n, j] = slot_probability(
                R, s, code, q_ref, log_coef, means, prec, log_scale, uniform, c_mode, c_log_coef,
                c_means, c_prec, c_log_scale, r_v, calib_x, calib_y, x, q_tmp,
            )  # fmt: skip
    return exact
