"""JSON renderer: the versioned machine-readable report (schema_version 1)."""

from __future__ import annotations

import json

from footcheck.report import Report, report_to_dict


def render_json(report: Report, *, history: bool = False, **_: object) -> str:
    """The report as indented JSON; ``history=True`` adds the acceleration time histories."""
    return json.dumps(report_to_dict(report, history=history), indent=2) + "\n"
