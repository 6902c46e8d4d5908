"""The one exception type for bad user input."""

import re


class InputError(ValueError):
    """A mission, vehicle or campaign file (or a value) is wrong.

    ``str(err)`` is one readable line: ``<file>: <field>: <problem>``. The CLI
    prints it and exits with code 2.
    """

    def __init__(self, source, field, problem):
        self.source, self.field = str(source), str(field)
        self.problem = " ".join(str(problem).split())  # one line, whatever the message held
        where = f"{self.source}: {self.field}" if self.field else self.source
        super().__init__(f"{where}: {self.problem}")


# pydantic names union members and validator wrappers in an error's location
# ("value.list[float]", "speed_m_s.function-after[...]"); they are no field of the file
_NOT_A_FIELD = re.compile(r"[\[\](),]|^(float|int|str|bool|list|tuple|dict|none)$")
_TYPE_NAMES = re.compile(r"\s*\b(or )?instance of [A-Z]\w*")


def from_validation_error(source, err):
    """InputError naming the first problem of a pydantic ValidationError, in the file's own terms."""
    first = err.errors()[0]
    parts = list(first["loc"])
    user_key = parts.pop() if first["type"] == "extra_forbidden" and parts else None  # the file's own key
    loc = [p if isinstance(p, int) else str(p) for p in parts if isinstance(p, int) or not _NOT_A_FIELD.search(str(p))]
    loc += [str(user_key)] if user_key is not None else []
    problem = first["msg"].removeprefix("Value error, ")
    kind = first["type"]
    if kind == "missing" and loc and isinstance(loc[-1], int):  # a vector given too few components
        problem = f"has {loc[-1]} components, needs at least {loc[-1] + 1}"
        loc = loc[:-1]
    field = location(loc)
    if len(loc) > 1 and loc[0] == "waypoints_m" and isinstance(loc[1], int):
        problem = f"waypoint {loc[1] + 1}: {problem}"
    if kind == "extra_forbidden":
        problem = "unknown field"
    elif kind in ("model_type", "model_attributes_type", "dict_type"):
        problem = f"expected a mapping of fields, got {_brief(first.get('input'))}"
    elif kind in ("float_type", "int_type", "bool_type", "string_type", "tuple_type", "list_type"):
        problem = f"{problem}, got {_brief(first.get('input'))}"
    problem = _TYPE_NAMES.sub("", problem)
    return InputError(source, field, problem)


def location(keys):
    """A field's location as a user types it: sections joined by dots, list positions as their
    numbers from 1 in brackets (``waypoints_m[2][3]``: waypoint 2's third coordinate), the way
    the tables number waypoints (docs/guide.md, "Numbering")."""
    text = ""
    for key in keys:
        text += f"[{key + 1}]" if isinstance(key, int) else (f".{key}" if text else str(key))
    return text or "(top level)"


def _brief(value):
    text = repr(value)
    return text if len(text) <= 60 else text[:57] + "..."
