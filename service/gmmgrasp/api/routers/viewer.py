"""``/viewer``: the browser viewer, a static page that talks to the public API like any other client."""

from __future__ import annotations

from fastapi import APIRouter
from fastapi.responses import FileResponse

from gmmgrasp.viewer import STATIC_DIR

router = APIRouter(tags=["viewer"])

#: The URL prefix of the page's assets (the bundle), mounted by the app as static files.
ASSETS_PATH = "/viewer/assets"


@router.get("/viewer", name="viewer", include_in_schema=False)
async def viewer() -> FileResponse:
    """The viewer page; ``?robot=<name>`` picks the robot (default: the first served)."""
    return FileResponse(
        STATIC_DIR / "index.html", media_type="text/html", headers={"Cache-Control": "no-cache"}
    )
