"""gmmgrasp: GMM reachability tables, TSR grasp sampling and grasp planning for robot arms."""

from importlib.metadata import PackageNotFoundError, version

try:
    __version__ = version("gmmgrasp")
except PackageNotFoundError:  # running from a source tree without an install
    __version__ = "0.0.0+unknown"

__all__ = ["__version__"]
