"""Reachability tables: the file format, load-time verification, vectorised queries."""

from gmmgrasp.tables.accuracy import accuracy_report
from gmmgrasp.tables.format import FORMAT_VERSION, read_table_file, write_table_file
from gmmgrasp.tables.grid import VoxelGrid
from gmmgrasp.tables.table import ReachabilityQuery, ReachabilityTable, VoxelGMM, load_table

__all__ = [
    "FORMAT_VERSION",
    "ReachabilityQuery",
    "ReachabilityTable",
    "VoxelGMM",
    "VoxelGrid",
    "accuracy_report",
    "load_table",
    "read_table_file",
    "write_table_file",
]
