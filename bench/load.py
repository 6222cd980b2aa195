"""Load test: N concurrent HTTP clients in separate processes for T seconds over mixed operations.

Starts ``gmmgrasp serve`` on loopback (``bench/service.py``'s ``LocalService``: the shipped panda table,
or a small one built when there is none) unless ``--url`` names a running service. Each client
process keeps one keep-alive connection and sends, back to back, a random mix of reachability (100
poses), grasps (N = 100), IK, plan and motion requests (``--mix``, weights); a 503 (plan pool full)
is honoured by waiting its ``Retry-After`` (at most 1 s), as a well-behaved client would, and is
counted. A separate prober process asks ``/livez`` every 20 ms. Reported: requests/s, p50/p99 per
operation, answers by status (200 and 503 expected; anything else, or a transport error, is
unexpected), ``/livez`` p50/p99/max, and the service's RSS after warm-up and after the run (VmRSS,
Linux; only for a service this script started). Clients and service share the machine's cores.

    python bench/load.py --clients 16 --seconds 60 [--json bench/results/load.json]
"""

from __future__ import annotations

import argparse
import http.client
import json
import multiprocessing as mp
import os
import random
import sys
import tempfile
import time
import urllib.parse
from collections import Counter
from pathlib import Path
from typing import Any

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from common import default_json_path, machine_info, percentiles_ms, print_table, write_json
from gmmgrasp.testing import rss_mb
from service import ROBOT, LocalService, ensure_tables, requests_by_op

EXPECTED = {200, 503}
DEFAULT_MIX = "reachability=3,grasps=2,ik=3,plan=1,motion=1"
HOME = [0.0, -0.785398, 0.0, -2.356194, 0.0, 1.570796, 0.785398]
LIVEZ_PERIOD = 0.02  # [s]


def bodies() -> dict[str, tuple[str, bytes]]:
    """``op -> (path, JSON body)`` of the mixed operations."""
    base = requests_by_op()
    reach = {"poses": base["reachability_1000"]["poses"][:100]}
    motion = {
        "start": HOME,
        "goal": {"type": "joints", "positions": [0.5, -0.3, 0.2, -2.0, 0.1, 1.9, 0.9]},
        "obstacles": base["plan"]["obstacles"],
        "seed": 0,
    }
    ops = {
        "reachability": ("reachability", reach),
        "grasps": ("grasps", base["grasps_100"]),
        "ik": ("ik", base["ik"]),
        "plan": ("plan", base["plan"]),
        "motion": ("motion", motion),
    }
    return {op: (f"/v1/robots/{ROBOT}/{path}", json.dumps(body).encode()) for op, (path, body) in ops.items()}


def parse_mix(text: str) -> dict[str, float]:
    mix = {}
    for part in text.split(","):
        name, _, weight = part.partition("=")
        mix[name.strip()] = float(weight)
    unknown = set(mix) - set(bodies())
    if unknown or not any(w > 0 for w in mix.values()):
        raise SystemExit(f"--mix: unknown operations {sorted(unknown)} or no positive weight")
    return mix


def _connect(url: str) -> http.client.HTTPConnection:
    parts = urllib.parse.urlsplit(url)
    return http.client.HTTPConnection(parts.hostname or "127.0.0.1", parts.port or 80, timeout=60.0)


def client(
    index: int, url: str, mix: dict[str, float], start: float, stop: float, out: str, auth: str, nice: int = 0
) -> None:
    """One client process: mixed requests from ``start`` to ``stop`` (``time.time()``), records to ``out``;
    ``nice``: its niceness raised by that much (``--client-nice``)."""
    if nice:
        os.nice(nice)
    rng = random.Random(index)
    ops = bodies()
    names = list(mix)
    weights = [mix[n] for n in names]
    headers = {"content-type": "application/json", **({"authorization": f"Bearer {auth}"} if auth else {})}
    records: list[tuple[str, int, float, float]] = []  # (op, status, latency [s], sent at)
    conn = _connect(url)
    time.sleep(max(0.0, start - time.time()))
    while time.time() < stop:
        op = rng.choices(names, weights)[0]
        path, body = ops[op]
        t0 = time.perf_counter()
        sent = time.time()
        retry_after = 0.0
        try:
            conn.request("POST", path, body=body, headers=headers)
            r = conn.getresponse()
            r.read()
            status = r.status
            if status == 503:
                retry_after = min(1.0, float(r.getheader("retry-after") or 1.0))
            if r.getheader("connection", "").lower() == "close":
                conn.close()
                conn = _connect(url)
        except (OSError, http.client.HTTPException):
            status = -1  # transport error: unexpected
            conn.close()
            conn = _connect(url)
        records.append((op, status, time.perf_counter() - t0, sent))
        if retry_after:
            time.sleep(min(retry_after, max(0.0, stop - time.time())))
    conn.close()
    Path(out).write_text(json.dumps(records))


def prober(url: str, start: float, stop: float, out: str) -> None:
    """``GET /livez`` every ``LIVEZ_PERIOD`` on one connection; latencies to ``out``."""
    conn = _connect(url)
    lat: list[float] = []
    errors = 0
    time.sleep(max(0.0, start - time.time()))
    while time.time() < stop:
        t0 = time.perf_counter()
        try:
            conn.request("GET", "/livez")
            r = conn.getresponse()
            r.read()
            if r.status != 200:
                errors += 1
        except (OSError, http.client.HTTPException):
            errors += 1
            conn.close()
            conn = _connect(url)
        dt = time.perf_counter() - t0
        lat.append(dt)
        time.sleep(max(0.0, LIVEZ_PERIOD - dt))
    conn.close()
    Path(out).write_text(json.dumps({"latencies": lat, "errors": errors}))


def warm_up(url: str, auth: str, rounds: int = 3) -> None:
    """A few sequential requests of every operation (connections, first-call costs), unmeasured."""
    conn = _connect(url)
    headers = {"content-type": "application/json", **({"authorization": f"Bearer {auth}"} if auth else {})}
    for _ in range(rounds):
        for op, (path, body) in bodies().items():
            conn.request("POST", path, body=body, headers=headers)
            r = conn.getresponse()
            r.read()
            if r.status != 200:
                raise SystemExit(f"warm-up {op}: {r.status}")
    conn.close()


def summarise(records: list[tuple[str, int, float, float]], seconds: float) -> dict[str, Any]:
    per_op: dict[str, Any] = {}
    for op in sorted({r[0] for r in records}):
        rows = [r for r in records if r[0] == op]
        ok = [r[2] for r in rows if r[1] == 200]
        statuses = Counter(str(r[1]) for r in rows)
        per_op[op] = {
            "requests": len(rows),
            "requests_per_s": len(rows) / seconds,
            "ok_per_s": len(ok) / seconds,
            **percentiles_ms(ok),
            "statuses": dict(sorted(statuses.items())),
        }
    statuses = Counter(str(r[1]) for r in records)
    unexpected = sum(n for s, n in statuses.items() if int(s) not in EXPECTED)
    return {
        "requests": len(records),
        "requests_per_s": len(records) / seconds,
        "ok_per_s": statuses.get("200", 0) / seconds,
        "statuses": dict(sorted(statuses.items())),
        "unexpected": unexpected,
        "operations": per_op,
    }


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--clients", type=int, default=16, help="client processes")
    ap.add_argument("--seconds", type=float, default=60.0, help="load duration [s]")
    ap.add_argument("--mix", default=DEFAULT_MIX, help=f"operation weights (default {DEFAULT_MIX})")
    ap.add_argument("--url", help="load this HTTP service instead of starting one (no RSS then)")
    ap.add_argument("--api-key", default="", help="bearer key for a --url service that requires one")
    ap.add_argument("--tables-dir", type=Path, default=None)
    ap.add_argument(
        "--client-nice",
        type=int,
        default=0,
        help="raise the client processes' niceness by N (not the /livez prober's): how much of the "
        "latency is the clients' own CPU on the shared cores (0: the must-show run)",
    )
    ap.add_argument("--json", type=Path, default=default_json_path("load"))
    args = ap.parse_args(argv)
    mix = parse_mix(args.mix)
    info = machine_info()
    scratch = tempfile.TemporaryDirectory(prefix="gmmgrasp-load-")
    work = Path(scratch.name)
    service = None
    try:
        if args.url:
            url = args.url.rstrip("/")
        else:
            service = LocalService(ensure_tables(args.tables_dir, work), work / "service.log")
            url = service.url
        warm_up(url, args.api_key)
        rss_before = rss_mb(service.proc.pid) if service else {}
        ctx = mp.get_context("spawn")
        start = time.time() + 3.0  # every process imported and connected before the clock starts
        stop = start + args.seconds
        procs = [
            ctx.Process(
                target=client,
                args=(i, url, mix, start, stop, str(work / f"c{i}.json"), args.api_key, args.client_nice),
            )
            for i in range(args.clients)
        ]
        procs.append(ctx.Process(target=prober, args=(url, start, stop, str(work / "livez.json"))))
        for p in procs:
            p.start()
        for p in procs:
            p.join(timeout=args.seconds + 120.0)
        time.sleep(1.0)  # in-flight plans end, the pool drains
        rss_after = rss_mb(service.proc.pid) if service else {}
        records: list[tuple[str, int, float, float]] = []
        for i in range(args.clients):
            path = work / f"c{i}.json"
            if not path.exists():
                raise SystemExit(f"client {i} wrote nothing (exit code {procs[i].exitcode})")
            records += [(r[0], r[1], r[2], r[3]) for r in json.loads(path.read_text())]
        livez = json.loads((work / "livez.json").read_text())
        service_log = service.log.read_text() if service else ""
    finally:
        if service is not None:
            service.close()
        scratch.cleanup()

    summary = summarise(records, args.seconds)
    livez_ms = np.asarray(livez["latencies"]) * 1e3
    result: dict[str, Any] = {
        "benchmark": "load",
        "clients": args.clients,
        "seconds": args.seconds,
        "mix": mix,
        "url": args.url or "local",
        "client_nice": args.client_nice,
        **summary,
        "livez": {
            "n": int(livez_ms.size),
            "errors": livez["errors"],
            **percentiles_ms(livez_ms / 1e3, (50, 99)),
            "max_ms": float(livez_ms.max()) if livez_ms.size else float("nan"),
        },
        "rss_before": rss_before,
        "rss_after": rss_after,
        "rss_growth_mb": (rss_after["rss_mb"] - rss_before["rss_mb"]) if rss_before else None,
        "service_tracebacks": service_log.count("Traceback"),
        "machine": info,
        "loadavg_end": [round(x, 2) for x in os.getloadavg()],
    }
    rows = [
        [op, s["requests"], s["requests_per_s"], s["ok_per_s"], s["p50_ms"], s["p99_ms"],
         " ".join(f"{k}:{v}" for k, v in s["statuses"].items())]
        for op, s in summary["operations"].items()
    ]  # fmt: skip
    every = " ".join(f"{k}:{v}" for k, v in summary["statuses"].items())
    nan = float("nan")
    rows.append(["all", summary["requests"], summary["requests_per_s"], summary["ok_per_s"], nan, nan, every])
    niced = f", clients at nice +{args.client_nice}" if args.client_nice else ""
    title = f"{args.clients} client processes x {args.seconds:g} s, mix {args.mix}{niced} (p50/p99 of 200s)"
    print_table(["operation", "requests", "req/s", "ok/s", "p50 ms", "p99 ms", "statuses"], rows, title)
    lv = result["livez"]
    print(
        f"/livez every {LIVEZ_PERIOD * 1e3:g} ms: n={lv['n']} p50={lv['p50_ms']:.1f} ms "
        f"p99={lv['p99_ms']:.1f} ms max={lv['max_ms']:.1f} ms errors={lv['errors']}"
    )
    if rss_before:
        print(
            f"service RSS: {rss_before['rss_mb']:.1f} MB after warm-up -> {rss_after['rss_mb']:.1f} MB "
            f"after the run ({result['rss_growth_mb']:+.1f} MB; peak {rss_after['peak_rss_mb']:.1f} MB)"
        )
    print(
        f"unexpected answers: {summary['unexpected']}; service log tracebacks: {result['service_tracebacks']}"
    )
    print(f"wrote {write_json(args.json, result)}")
    return 0 if summary["unexpected"] == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
