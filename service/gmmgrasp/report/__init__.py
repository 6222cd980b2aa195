"""Pictures of a reachability table: ``gmmgrasp report ROBOT --out DIR`` writes PNG figures and an HTML page.

Needs matplotlib (the ``report`` extra: ``pip install 'gmmgrasp[report]'``).
"""

from gmmgrasp.report.page import ReportSummary, write_report, write_table_report

__all__ = ["ReportSummary", "write_report", "write_table_report"]
