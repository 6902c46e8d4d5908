"""A mission's plain data names only what it sets: a law registered in a process (here the
backstepping example, registered from outside the package) leaves no trace in the data of a
mission that does not use it, so a process without that law reads the data back.

The law is registered in a child process, so that this session's registries stay as built."""

import json
import subprocess
import sys
from pathlib import Path

import auvguide as ag

EXAMPLE = Path(__file__).parents[1] / "examples" / "backstepping.py"
DUMP = """
import json, sys
import auvguide as ag
from auvguide.plugins import load_plugins
load_plugins([sys.argv[1]], "test")
print(json.dumps(ag.Mission.builtin("case1").to_dict()))
"""


def test_a_registered_law_adds_nothing_to_other_missions_data():
    done = subprocess.run([sys.executable, "-c", DUMP, str(EXAMPLE)], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    data = json.loads(done.stdout)
    assert "backstepping" not in data
    assert ag.Mission.from_dict(data).to_dict() == data == ag.Mission.builtin("case1").to_dict()
