"""Container healthcheck for ``gmmgrasp serve``: exit 0 when ``/readyz`` answers 200 (tables, bus up)."""

from __future__ import annotations

import os
import sys
import urllib.error
import urllib.request

TIMEOUT_S = 2.0  # [s] below the compose healthcheck timeout


def main() -> int:
    port = os.environ.get("GMMGRASP_PORT", "8000")
    url = f"http://127.0.0.1:{port}/readyz"
    try:
        with urllib.request.urlopen(url, timeout=TIMEOUT_S) as response:
            ok = response.status == 200
    except urllib.error.HTTPError as exc:  # 503: not ready; the body says which check failed
        print(f"{url}: {exc.code} {exc.read().decode(errors='replace')}", file=sys.stderr)
        return 1
    except OSError as exc:  # refused, timed out: not up (yet)
        print(f"{url}: {exc}", file=sys.stderr)
        return 1
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
