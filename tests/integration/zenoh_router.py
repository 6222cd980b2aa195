"""A Zenoh router in its own process (zenoh-python in router mode), for the integration tests.

Usage: python zenoh_router.py ENDPOINT [CONFIG.json5 [KEY=JSON5 ...]]: a plain router listening on
ENDPOINT, or the router of a zenohd config file (``docker/zenoh-router.secure.json5``) listening on
ENDPOINT, with ``KEY=JSON5`` values replaced (certificate and credential paths). Prints "ready" once
listening; exits on SIGTERM, SIGINT or when its stdin closes (so a crashed test run cannot leave it
behind).
"""

from __future__ import annotations

import json
import signal
import sys
import threading

import zenoh


def main() -> None:
    endpoint = sys.argv[1]
    conf = zenoh.Config.from_file(sys.argv[2]) if len(sys.argv) > 2 else zenoh.Config()
    for override in sys.argv[3:]:
        key, _, value = override.partition("=")
        conf.insert_json5(key, value)
    conf.insert_json5("mode", '"router"')
    conf.insert_json5("listen/endpoints", json.dumps([endpoint]))
    conf.insert_json5("scouting/multicast/enabled", "false")
    stop = threading.Event()
    for sig in (signal.SIGTERM, signal.SIGINT):
        signal.signal(sig, lambda *_: stop.set())

    def watch_stdin() -> None:
        sys.stdin.read()
        stop.set()

    threading.Thread(target=watch_stdin, daemon=True).start()
    with zenoh.open(conf):
        print("ready", flush=True)
        stop.wait()


if __name__ == "__main__":
    main()
