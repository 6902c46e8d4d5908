"""The one exception type for bad user input."""


class InputError(ValueError):
    """A mission, vehicle or campaign file (or a value) is wrong.

    ``str(err)`` is one readable line: ``<file>: <field>: <problem>``. The CLI
    prints it and exits with code 2.
    """

    def __init__(self, source, field, problem):
        self.source, self.field, self.problem = str(source), field, problem
        where = f"{self.source}: {field}" if field else self.source
        super().__init__(f"{where}: {problem}")


def from_validation_error(source, err):
    """InputError naming the first problem of a pydantic ValidationError."""
    first = err.errors()[0]
    field = ".".join(str(p) for p in first["loc"]) or "(top level)"
    problem = first["msg"].removeprefix("Value error, ")
    if first["type"] == "extra_forbidden":
        problem = "unknown field"
    return InputError(source, field, problem)
