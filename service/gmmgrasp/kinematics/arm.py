"""FK, TCP Jacobian and IK (single and batched) for any ``Robot``, on compiled numba kernels.

Every pose is ``T_base_tcp`` (TCP in the robot's base frame, (4, 4) homogeneous, [m]); every joint
vector follows ``robot.joint_names``. IK is Levenberg-Marquardt with adaptive damping, step
clamping, joint-limit clamping and random restarts when an attempt stalls, under a hard per-pose
iteration budget so that unreachable poses give up fast. The batch solver is one compiled loop over
the poses (no Python per pose); ``ik`` is the same kernel on a batch of one.
"""

from __future__ import annotations

import random
import threading
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt
from pydantic import BaseModel, ConfigDict, Field, model_validator

from gmmgrasp.errors import InvalidInputError
from gmmgrasp.kinematics import _kernels as kern
from gmmgrasp.kinematics.chain import Chain, extract_chain
from gmmgrasp.robots.model import Robot
from gmmgrasp.se3 import as_float_array, validate_transforms

FloatArray = npt.NDArray[np.float64]
BoolArray = npt.NDArray[np.bool_]
IntArray = npt.NDArray[np.int64]
RngLike = np.random.Generator | int | None

_SEED_MASK = (1 << 63) - 1  # the kernels take the base seed as a non-negative int64


class IKOptions(BaseModel):
    """IK tolerances and budget. Defaults are the thorough "planning" settings; see ``table_build``."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    position_tolerance: float = Field(default=1e-3, gt=0.0, description="TCP position error, in [m]")
    orientation_tolerance: float = Field(
        default=1e-2, gt=0.0, description="TCP orientation error (rotation angle), in [rad]"
    )
    max_iterations: int = Field(default=100, ge=1, description="iterations per attempt (seed or restart)")
    max_restarts: int = Field(default=40, ge=0, description="random restarts after the first attempt")
    max_total_iterations: int = Field(
        default=1500, ge=1, description="hard cap on iterations per pose over all attempts"
    )
    rotation_weight: float = Field(
        default=0.3, gt=0.0, description="weight of orientation vs position error in the cost, in [m/rad]"
    )
    initial_damping: float = Field(
        default=5e-2, gt=0.0, description="LM damping at an attempt's start, [m^2]"
    )
    min_damping: float = Field(default=1e-7, gt=0.0, description="floor of the LM damping, [m^2]")
    max_damping: float = Field(
        default=1e3, gt=0.0, description="an attempt whose damping grows past this is stuck, [m^2]"
    )
    damping_increase: float = Field(default=8.0, gt=1.0, description="damping factor on a rejected step")
    damping_decrease: float = Field(
        default=0.25, gt=0.0, lt=1.0, description="damping factor on an accepted step"
    )
    max_step: float = Field(default=1.0, gt=0.0, description="largest joint step per iteration, [rad] or [m]")
    stall_window: int = Field(default=5, ge=1, description="iterations between stall checks")
    stall_ratio: float = Field(
        default=0.5,
        gt=0.0,
        le=1.0,
        description="restart unless the cost fell below this fraction of itself over one stall window",
    )

    @model_validator(mode="after")
    def _damping_order(self) -> IKOptions:
        if not self.min_damping <= self.initial_damping <= self.max_damping:
            raise ValueError("need min_damping <= initial_damping <= max_damping")
        return self

    @classmethod
    def planning(cls, **overrides: float) -> IKOptions:
        """Thorough: many restarts; for planning and for anything where a miss is costly."""
        return cls.model_validate(overrides)

    @classmethod
    def table_build(cls, **overrides: float) -> IKOptions:
        """Cheap failure: few restarts, small budget; for tables built from tens of millions of calls."""
        base: dict[str, float] = {"max_restarts": 10, "max_total_iterations": 300, "max_iterations": 50}
        base.update(overrides)
        return cls.model_validate(base)

    def packed(self) -> tuple[FloatArray, IntArray]:
        """The flat option arrays the kernels read (layout in ``_kernels``)."""
        of = np.empty(kern.N_OF)
        of[kern.OF_TOL_P] = self.position_tolerance
        of[kern.OF_TOL_O] = self.orientation_tolerance
        of[kern.OF_W_ROT] = self.rotation_weight
        of[kern.OF_LAM0] = self.initial_damping
        of[kern.OF_LAM_MIN] = self.min_damping
        of[kern.OF_LAM_MAX] = self.max_damping
        of[kern.OF_LAM_UP] = self.damping_increase
        of[kern.OF_LAM_DOWN] = self.damping_decrease
        of[kern.OF_MAX_STEP] = self.max_step
        of[kern.OF_STALL_RATIO] = self.stall_ratio
        oi = np.empty(kern.N_OI, dtype=np.int64)
        oi[kern.OI_MAX_ITER] = self.max_iterations
        oi[kern.OI_MAX_RESTARTS] = self.max_restarts
        oi[kern.OI_BUDGET] = self.max_total_iterations
        oi[kern.OI_STALL_WINDOW] = self.stall_window
        return of, oi


_DEFAULT_OPTIONS = IKOptions()


@dataclass(frozen=True)
class IKResult:
    """One IK solve. ``q`` is the solution, or on failure the best configuration found."""

    success: bool
    q: FloatArray  # (dof,), within the joint limits
    position_error: float  # [m]
    orientation_error: float  # [rad]
    iterations: int  # total over all attempts
    restarts: int


@dataclass(frozen=True)
class IKBatchResult:
    """A batch of IK solves, row ``i`` for pose ``i``; failed rows hold the best configuration found."""

    success: BoolArray  # (N,)
    q: FloatArray  # (N, dof)
    position_error: FloatArray  # (N,) [m]
    orientation_error: FloatArray  # (N,) [rad]
    iterations: IntArray  # (N,)
    restarts: IntArray  # (N,)

    def __len__(self) -> int:
        return int(self.success.shape[0])


def _base_seed(rng: RngLike) -> int:
    if rng is None:
        return random.getrandbits(63)  # fresh, cheap; a Generator would cost ~20 us to create
    if isinstance(rng, np.random.Generator):
        return int(rng.integers(0, _SEED_MASK, dtype=np.int64))
    if isinstance(rng, int | np.integer) and not isinstance(rng, bool):
        return int(rng) & _SEED_MASK
    raise InvalidInputError(f"rng must be a numpy Generator, an int or None, got {type(rng).__name__}")


def _as_array(value: object, name: str) -> np.ndarray:
    if isinstance(value, np.ndarray):
        return value
    try:
        return np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise InvalidInputError(f"{name}: not a numeric array ({exc})", field=name) from exc


class ArmKinematics:
    """Kinematics of one robot. Immutable after construction and safe to share between threads."""

    def __init__(self, robot: Robot) -> None:
        self.robot = robot
        self.chain: Chain = extract_chain(robot)

    @property
    def dof(self) -> int:
        return self.chain.dof

    # ----------------------------------------------------------------- forward kinematics
    def fk(self, q: object) -> FloatArray:
        """``T_base_tcp`` (4, 4) for one configuration ``q`` (dof,) [rad] or [m]."""
        Q = self._configurations(q, "q", single=True)
        T: FloatArray = self._fk(Q)[0]
        return T

    def fk_batch(self, Q: object) -> FloatArray:
        """``T_base_tcp`` (N, 4, 4) for configurations ``Q`` (N, dof)."""
        return self._fk(self._configurations(Q, "Q", single=False))

    def _fk(self, Q: FloatArray) -> FloatArray:
        c = self.chain
        out = np.empty((Q.shape[0], 4, 4))
        kern.fk_batch_kernel(
            Q, c.M_parent_joint, c.axis, c.joint_type, c.parent, c.T_base_world, c.ee, c.T_ee_tcp, out
        )
        return out

    def jacobian(self, q: object) -> FloatArray:
        """TCP Jacobian (6, dof) at ``q``: rows ``[v; w]`` in base-frame axes, origin at the TCP.

        (pinocchio's ``LOCAL_WORLD_ALIGNED`` frame Jacobian, rotated into the base frame.)
        """
        Q = self._configurations(q, "q", single=True)
        c = self.chain
        J = np.empty((6, self.dof))
        kern.jacobian_kernel(
            Q[0],
            c.M_parent_joint,
            c.axis,
            c.joint_type,
            c.parent,
            c.T_base_world,
            c.ee,
            c.T_ee_tcp,
            c.on_path,
            J,
        )
        return J

    # ----------------------------------------------------------------- inverse kinematics
    def ik(
        self,
        T_base_tcp: object,
        seed: object = None,
        options: IKOptions | None = None,
        rng: RngLike = None,
    ) -> IKResult:
        """Solve one pose ``T_base_tcp`` (4, 4).

        The first attempt starts at ``seed`` (dof,) (clipped into the limits) or, without one, at
        ``robot.home``; random restarts uniform within the limits follow. ``rng`` (Generator, int or
        None) draws the restarts; an int makes the result deterministic. Never raises for an
        unreachable pose: ``success`` is False and ``q`` is the best configuration found.
        """
        T = _as_array(T_base_tcp, "T_base_tcp")
        if T.shape != (4, 4):
            raise InvalidInputError(f"T_base_tcp: expected shape (4, 4), got {T.shape}", field="T_base_tcp")
        seeds = None if seed is None else self._configurations(seed, "seed", single=True)
        r = self._ik(validate_transforms(T, "T_base_tcp"), seeds, options, rng)
        return IKResult(
            success=bool(r.success[0]),
            q=r.q[0],
            position_error=float(r.position_error[0]),
            orientation_error=float(r.orientation_error[0]),
            iterations=int(r.iterations[0]),
            restarts=int(r.restarts[0]),
        )

    def ik_batch(
        self,
        T_base_tcp: object,
        seeds: object = None,
        options: IKOptions | None = None,
        rng: RngLike = None,
    ) -> IKBatchResult:
        """Solve poses ``T_base_tcp`` (N, 4, 4), one compiled loop; ``seeds`` (N, dof) or None (home).

        Pose ``i`` draws its restarts from its own stream, a function of (``rng``, ``i``) only, so
        the result is deterministic for an int ``rng`` and pose ``i``'s answer does not depend on the
        other poses in the batch.
        """
        T = validate_transforms(T_base_tcp, "T_base_tcp")
        S = None
        if seeds is not None:
            S = self._configurations(seeds, "seeds", single=False)
            if S.shape[0] != T.shape[0]:
                raise InvalidInputError(f"seeds: {S.shape[0]} seeds for {T.shape[0]} poses", field="seeds")
        return self._ik(T, S, options, rng)

    def _ik(
        self, T: FloatArray, S: FloatArray | None, options: IKOptions | None, rng: RngLike
    ) -> IKBatchResult:
        c = self.chain
        opts = _DEFAULT_OPTIONS if options is None else options
        of, oi = opts.packed()
        n = T.shape[0]
        if not T.flags.c_contiguous or not T.flags.writeable:
            T = np.array(T, order="C")
        use_seed = S is not None
        seeds = S if S is not None else c.home[None]
        if not seeds.flags.c_contiguous or not seeds.flags.writeable:
            seeds = np.array(seeds, order="C")
        out_q = np.empty((n, self.dof))
        out_ok = np.empty(n, dtype=np.bool_)
        out_perr = np.empty(n)
        out_oerr = np.empty(n)
        out_iters = np.empty(n, dtype=np.int64)
        out_restarts = np.empty(n, dtype=np.int64)
        kern.ik_batch_kernel(
            T, seeds, use_seed, c.home, c.lower, c.upper, c.M_parent_joint, c.axis, c.joint_type, c.parent,
            c.T_base_world, c.ee, c.T_ee_tcp, c.on_path, c.reach_center, c.reach_radius, of, oi,
            _base_seed(rng), out_q, out_ok, out_perr, out_oerr, out_iters, out_restarts,
        )  # fmt: skip
        return IKBatchResult(out_ok, out_q, out_perr, out_oerr, out_iters, out_restarts)

    # ----------------------------------------------------------------- helpers
    @staticmethod
    def pose_error(T_a: object, T_b: object) -> tuple[FloatArray, FloatArray]:
        """Position error [m] and rotation angle [rad] between poses (N, 4, 4) or (4, 4), row-wise."""
        A = as_float_array(T_a, (4, 4), "T_a")
        B = as_float_array(T_b, (4, 4), "T_b")
        if A.shape != B.shape:
            raise InvalidInputError(f"pose_error: shapes {A.shape} and {B.shape} differ")
        dp = np.linalg.norm(A[:, :3, 3] - B[:, :3, 3], axis=1)
        D = np.einsum("nji,njk->nik", A[:, :3, :3], B[:, :3, :3])
        cos = 0.5 * (np.trace(D, axis1=1, axis2=2) - 1.0)
        sin = 0.5 * np.linalg.norm(
            np.stack([D[:, 2, 1] - D[:, 1, 2], D[:, 0, 2] - D[:, 2, 0], D[:, 1, 0] - D[:, 0, 1]], axis=1),
            axis=1,
        )
        return dp, np.arctan2(sin, cos)

    def warmup(self) -> None:
        """Compile (or load from the on-disk cache) every kernel now, not at the first real call."""
        q = self.chain.home
        self.jacobian(q)
        self.ik_batch(self.fk_batch(q[None]), rng=0)

    def _configurations(self, value: object, name: str, *, single: bool) -> FloatArray:
        arr = _as_array(value, name)
        if single and arr.shape != (self.dof,):
            raise InvalidInputError(f"{name}: expected shape ({self.dof},), got {arr.shape}", field=name)
        out = as_float_array(arr, (self.dof,), name)
        if not out.flags.c_contiguous or not out.flags.writeable or out.dtype != np.float64:
            out = np.array(out, dtype=np.float64, order="C")
        return out


_cache: dict[str, ArmKinematics] = {}
_cache_lock = threading.Lock()


def kinematics_for(robot: Robot) -> ArmKinematics:
    """The shared ``ArmKinematics`` of ``robot`` (one per model hash per process)."""
    with _cache_lock:
        kin = _cache.get(robot.model_hash)
        if kin is None:
            kin = ArmKinematics(robot)
            _cache[robot.model_hash] = kin
        return kin
