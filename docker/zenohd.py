"""A Zenoh router with zenohd's command line, run by zenoh-python: the stand-in for the eclipse/zenoh image.

    zenohd.py -c CONFIG.json5 [--cfg KEY:JSON5 ...] [-l ENDPOINT ...]

The options are zenohd's own: ``-c`` a JSON5 config file (``docker/zenoh-router*.json5``), ``--cfg``
one config key set to a JSON5 value, ``-l`` listen endpoints (replacing the file's). zenoh-python
embeds the same Rust zenoh core as zenohd, at the version compose pins for the image, so the config
files mean the same thing to both. Exits 0 on SIGTERM or SIGINT (``docker stop``).
"""

from __future__ import annotations

import argparse
import json
import signal
import sys
import threading

import zenoh


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(prog="zenohd", description=__doc__.splitlines()[0])
    parser.add_argument("-c", "--config", help="JSON5 configuration file")
    parser.add_argument("--cfg", action="append", default=[], metavar="KEY:VALUE", help="KEY:JSON5 value")
    parser.add_argument("-l", "--listen", action="append", default=[], metavar="ENDPOINT")
    args = parser.parse_args(argv)
    conf = zenoh.Config.from_file(args.config) if args.config else zenoh.Config()
    conf.insert_json5("mode", '"router"')
    for item in args.cfg:
        key, sep, value = item.partition(":")
        if not sep:
            parser.error(f"--cfg {item!r}: expected KEY:VALUE")
        conf.insert_json5(key, value)
    if args.listen:
        conf.insert_json5("listen/endpoints", json.dumps(args.listen))
    stop = threading.Event()
    for sig in (signal.SIGTERM, signal.SIGINT):
        signal.signal(sig, lambda *_: stop.set())
    with zenoh.open(conf):
        print(f"zenoh router listening on {conf.get_json('listen/endpoints')}", flush=True)
        stop.wait()
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
