"""A small real reachability table for any test folder: ``from tiny_table import build_tiny_table``.

Thin re-export of ``gmmgrasp.jobs.tiny`` (importable from anywhere as well), which runs the real
build job with tiny settings in a few seconds.
"""

from gmmgrasp.jobs.tiny import TINY_REGIONS, build_tiny_table, tiny_options

__all__ = ["TINY_REGIONS", "build_tiny_table", "tiny_options"]
