"""mplib worker: runs in the peer venv (``.venv-peer``, numpy < 2), one JSON object a line on stdin/stdout.

Started by ``mplib_peer.MplibPeer``; never imported by the main venv (it imports ``mplib``, which needs
numpy < 2, and nothing from ``gmmgrasp``). Everything it needs comes in the requests:

* ``{"op": "init", "urdf", "srdf", "move_group", "arm_joints", "fixed": {joint: value}, "seed"}``:
  builds ``mplib.Planner`` once (URDF collision meshes as BVH, the SRDF's disabled pairs) and seeds
  mplib (``std::srand``, OMPL's and FCL's generators; OMPL takes a seed only once per process);
* ``{"op": "solve", "start", "goal", "obstacles", "held", "touch_links", "static_links",
  "time_limit", "range", "resolution", "simplify"}``: loads the scene into the planning world, plans
  with ``OMPLPlanner.plan`` (RRT-Connect + OMPL's ``simplifyMax``) and answers the path;
* ``{"op": "check", "states", "obstacles", "held", "touch_links", "static_links"}``: mplib's own
  verdict (``PlanningWorld.is_state_colliding``) on each state, to compare the rule with ours;
* ``{"op": "contacts", ...}``: the same with mplib's colliding pairs per state (diagnostics);
* ``{"op": "quit"}``.

Each reply is ``{"ok": true, ...}`` or ``{"ok": false, "error": "..."}``; a failing request never ends
the loop. The protocol uses a private copy of the original stdout; fd 1 is pointed at stderr so that
whatever mplib or OMPL print (``Invalid start state!``, warnings from C++) cannot corrupt it.
"""

from __future__ import annotations

import json
import os
import sys
import time
import traceback

import numpy as np


def _protocol_out():
    out = os.fdopen(os.dup(1), "w", buffering=1, encoding="utf-8")
    os.dup2(2, 1)
    sys.stdout = sys.stderr
    return out


class Worker:
    def __init__(self) -> None:
        self.planner = None
        self.arm_idx: list[int] = []
        self.full_q: np.ndarray | None = None
        self.objects: list[str] = []
        self.acm_links: list[str] = []

    # ------------------------------------------------------------------ setup
    def init(self, req: dict) -> dict:
        import mplib
        from mplib.pymp import set_global_seed

        t = time.perf_counter()
        set_global_seed(int(req.get("seed", 0)) + 1)  # mplib/OMPL refuse seed 0
        planner = mplib.Planner(
            urdf=req["urdf"], srdf=req["srdf"], move_group=req["move_group"], verbose=False
        )
        joints = list(planner.user_joint_names)
        mg = [int(i) for i in planner.move_group_joint_indices]
        mg_names = [joints[i] for i in mg]
        if mg_names != list(req["arm_joints"]):
            raise ValueError(f"move group joints {mg_names} != requested arm joints {req['arm_joints']}")
        q = np.zeros(len(joints))
        for name, value in req.get("fixed", {}).items():
            q[joints.index(name)] = float(value)
        self.planner = planner
        self.arm_idx = mg
        self.full_q = q
        fcl_model = planner.robot.get_fcl_model()
        pairs = fcl_model.get_collision_pairs()
        names = fcl_model.get_collision_link_names()
        return {
            "joint_names": joints,
            "move_group_joints": mg_names,
            "collision_links": list(names),
            "self_pairs": sorted(sorted((names[i], names[j])) for i, j in pairs),
            "joint_limits": np.asarray(planner.joint_limits).tolist(),
            "mplib_version": getattr(mplib, "__version__", "?"),
            "setup_s": time.perf_counter() - t,
        }

    # ------------------------------------------------------------------ scene
    def _clear_scene(self) -> None:
        world = self.planner.planning_world
        acm = world.get_allowed_collision_matrix()
        for name in self.objects:
            world.remove_object(name)  # also drops the object's ACM entries
            acm.remove_entry(name)
        self.objects = []

    def _shape(self, ob: dict):
        from mplib.collision_detection import fcl

        kind = ob["type"]
        if kind == "box":
            return fcl.Box(*[float(s) for s in ob["size"]])
        if kind == "sphere":
            return fcl.Sphere(float(ob["radius"]))
        if kind == "cylinder":
            return fcl.Cylinder(float(ob["radius"]), float(ob["length"]))
        if kind == "mesh":
            m = fcl.BVHModel()
            v = np.asarray(ob["vertices"], dtype=np.float64)
            f = np.asarray(ob["faces"], dtype=np.int32)
            m.begin_model(len(f), len(v))
            m.add_sub_model(vertices=list(v), faces=list(f))
            m.end_model()
            return m
        raise ValueError(f"unknown obstacle type {kind!r}")

    def _load_scene(self, req: dict) -> None:
        from mplib.collision_detection import fcl
        from mplib.pymp import Pose

        self._clear_scene()
        world = self.planner.planning_world
        acm = world.get_allowed_collision_matrix()
        static = list(req.get("static_links", []))
        entries = [(ob, f"obstacle_{k}") for k, ob in enumerate(req.get("obstacles", []))]
        if req.get("held") is not None:
            entries.append((req["held"], "held"))
        for ob, name in entries:
            T = np.asarray(ob["pose"], dtype=np.float64)
            shape = fcl.CollisionObject(self._shape(ob), Pose())
            world.add_object(fcl.FCLObject(name, Pose(T), [shape], [Pose()]))
            self.objects.append(name)
            # Links that never move (panda_link0) are not tested against the scene by our checker.
            for link in static:
                acm.set_entry(link, name, True)
        if req.get("held") is not None:
            for link in req.get("touch_links", []):
                acm.set_entry(link, "held", True)

    # ------------------------------------------------------------------ checks
    def _colliding(self, q_arm: np.ndarray) -> bool:
        world = self.planner.planning_world
        world.set_qpos_all(np.asarray(q_arm, dtype=np.float64))
        return bool(world.is_state_colliding())

    def _first_bad_segment(self, path: np.ndarray, resolution: float) -> int:
        """Index of the first segment with a colliding state (at most ``resolution`` apart per joint)."""
        for k in range(len(path) - 1):
            a, b = path[k], path[k + 1]
            n = max(1, int(np.ceil(np.max(np.abs(b - a)) / resolution)))
            for s in np.linspace(0.0, 1.0, n + 1)[1:]:
                if self._colliding(a + s * (b - a)):
                    return k
        return -1

    def _set_full(self, q_arm: np.ndarray) -> None:
        q = self.full_q.copy()
        q[self.arm_idx] = q_arm
        self.planner.robot.set_qpos(q, True)

    def check(self, req: dict) -> dict:
        self._load_scene(req)
        try:
            Q = np.asarray(req["states"], dtype=np.float64)
            self._set_full(Q[0])
            return {"colliding": [self._colliding(q) for q in Q]}
        finally:
            self._clear_scene()

    def contacts(self, req: dict) -> dict:
        """mplib's collisions at each state: ``[[type, link_or_object, link_or_object], ...]`` per state."""
        self._load_scene(req)
        try:
            Q = np.asarray(req["states"], dtype=np.float64)
            self._set_full(Q[0])
            world = self.planner.planning_world
            out = []
            for q in Q:
                world.set_qpos_all(q)
                out.append([[c.collision_type, c.link_name1, c.link_name2] for c in world.check_collision()])
            return {"contacts": out}
        finally:
            self._clear_scene()

    # ------------------------------------------------------------------ solve
    def solve(self, req: dict) -> dict:
        self._load_scene(req)
        try:
            return self._solve(req)
        finally:
            self._clear_scene()

    def _solve(self, req: dict) -> dict:
        from mplib.pymp import set_global_seed

        if "seed" in req:  # std::srand and FCL take it; OMPL keeps its first seed (once per process)
            set_global_seed(int(req["seed"]) + 1)
        start = np.asarray(req["start"], dtype=np.float64)
        goal = np.asarray(req["goal"], dtype=np.float64)
        time_limit = float(req["time_limit"])
        rrt_range = float(req.get("range", 0.0))
        resolution = req.get("resolution")
        simplify = bool(req.get("simplify", True))
        dof = len(self.arm_idx)
        for name, q in (("start", start), ("goal", goal)):
            if q.shape != (dof,) or not np.all(np.isfinite(q)):
                raise ValueError(f"{name}: expected {dof} finite joint values, got shape {q.shape}")
        limits = np.asarray(self.planner.joint_limits)[self.arm_idx]
        out = {"success": False, "waypoints": [], "plan_calls": 0, "rejected_paths": 0}
        out.update(planning_time=0.0, planner_time=0.0, rrt_time=0.0, simplify_time=0.0, check_time=0.0)
        self._set_full(start)
        for name, q in (("start", start), ("goal", goal)):
            if np.any(q < limits[:, 0] - 1e-9) or np.any(q > limits[:, 1] + 1e-9):
                return {**out, "status": f"invalid_{name}", "mplib_status": f"{name} outside joint limits"}
            if self._colliding(q):
                return {**out, "status": f"invalid_{name}", "mplib_status": f"{name} in collision"}
        self._set_full(start)
        ompl = self.planner.planner
        rrt_time = simplify_time = check_time = 0.0
        t0 = time.perf_counter()
        status = "timeout"
        while True:
            left = time_limit - (time.perf_counter() - t0)
            if left <= 0.0:
                break
            t = time.perf_counter()
            mp_status, path = ompl.plan(start, [goal], time=left, range=rrt_range, simplify=False)
            rrt_time += time.perf_counter() - t
            out["plan_calls"] += 1
            out["mplib_status"] = mp_status
            if mp_status != "Exact solution":
                status = "timeout_after_rejected" if out["rejected_paths"] else "timeout"
                break
            if simplify:  # what plan(simplify=True) runs after the search: OMPL simplifyMax, no time bound
                t = time.perf_counter()
                path = ompl.simplify_path(np.asarray(path, dtype=np.float64))
                simplify_time += time.perf_counter() - t
            path = np.asarray(path, dtype=np.float64)
            t = time.perf_counter()
            bad = -1 if resolution is None else self._first_bad_segment(path, float(resolution))
            check_time += time.perf_counter() - t
            if bad < 0:
                status = "exact"
                out["success"] = True
                out["waypoints"] = path.tolist()
                break
            out["rejected_paths"] += 1  # collides between OMPL's coarser checks: plan again
            status = "timeout_after_rejected"
        out["planning_time"] = time.perf_counter() - t0
        out["planner_time"] = rrt_time + simplify_time
        out["rrt_time"] = rrt_time
        out["simplify_time"] = simplify_time
        out["check_time"] = check_time
        out["status"] = status
        return out


def main() -> int:
    out = _protocol_out()
    worker = Worker()
    for line in sys.stdin:
        if not line.strip():
            continue
        try:
            req = json.loads(line)
            op = req.get("op")
            if op == "quit":
                out.write(json.dumps({"ok": True}) + "\n")
                break
            if op == "ping":
                reply = {}
            elif op == "init":
                reply = worker.init(req)
            elif worker.planner is None:
                raise RuntimeError("worker not initialised (send op=init first)")
            elif op == "solve":
                reply = worker.solve(req)
            elif op == "check":
                reply = worker.check(req)
            elif op == "contacts":
                reply = worker.contacts(req)
            else:
                raise ValueError(f"unknown op {op!r}")
            out.write(json.dumps({"ok": True, **reply}) + "\n")
        except Exception as exc:  # one failing request never ends the worker
            err = f"{type(exc).__name__}: {exc}"
            traceback.print_exc(file=sys.stderr)
            out.write(json.dumps({"ok": False, "error": err}) + "\n")
        out.flush()
    return 0


if __name__ == "__main__":
    sys.exit(main())
