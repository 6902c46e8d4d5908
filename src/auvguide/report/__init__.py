"""Interactive HTML reports (Plotly, inlined: each file opens offline).

``write_report(result, folder)`` writes a run's ``report.html``;
``write_campaign_report(rows, report, folder)`` a campaign's;
``write_compare_report(comparison, rows, folder)`` a comparison's.
"""

from .campaign import write_campaign_outputs, write_campaign_report
from .compare import write_compare_report
from .run import write_report

__all__ = ["write_campaign_outputs", "write_campaign_report", "write_compare_report", "write_report"]
