"""A campaign's stored runs as a pandas DataFrame, one row per run."""

import json

from ..core.status import MESSAGES
from .store import load_rows

_CODES = {message: code for code, message in MESSAGES.items()}

_JSON_COLUMNS = ("overrides", "samples", "hit_times_s", "closest_m")


def runs_dataframe(db):
    """Every stored run of database db (file or folder): index run_id, the database's columns.

    ``status`` is the status code and ``status_label`` its sentence, as in a batch's table (an
    invalid variant's status has code -1). Vectors stored as JSON text (hit times, closest
    approaches, drawn vectors) come back as lists; a drawn parameter has its own column under
    its dotted path.
    """
    import pandas as pd

    rows, _ = load_rows(db)
    decoded = []
    for row in rows:
        row = dict(row)
        for key, value in row.items():
            if isinstance(value, str) and (key in _JSON_COLUMNS or value[:1] == "["):
                row[key] = json.loads(value)
        row["success"] = bool(row["success"])
        row["status"], row["status_label"] = _CODES.get(row["status"], -1), row["status"]  # as a batch's
        decoded.append(row)
    return pd.DataFrame(decoded).set_index("run_id").sort_index()
