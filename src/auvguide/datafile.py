"""Reading YAML data files into pydantic models, with one-line errors."""

from pathlib import Path

import yaml
from pydantic import ValidationError

from .errors import InputError, from_validation_error


def read_yaml(path):
    """Parse a YAML mapping from path; InputError if unreadable or not a mapping."""
    path = Path(path)
    try:
        data = yaml.safe_load(path.read_text())
    except FileNotFoundError:
        raise InputError(path, "", "file not found") from None
    except (OSError, UnicodeDecodeError) as err:
        raise InputError(path, "", f"cannot read: {err}") from None
    except yaml.YAMLError as err:
        mark = getattr(err, "problem_mark", None)
        where = f"line {mark.line + 1}" if mark else ""
        raise InputError(path, where, f"not valid YAML ({getattr(err, 'problem', err)})") from None
    if not isinstance(data, dict):
        raise InputError(path, "", "expected a mapping of fields at the top level")
    return data


def validate(model_cls, data, source):
    """model_cls.model_validate(data) with errors turned into InputError."""
    try:
        return model_cls.model_validate(data, context={"source": str(source)})
    except ValidationError as err:
        raise from_validation_error(source, err) from None


def resolve_builtin(name_or_path, folder, kind):
    """Path of a built-in data file (by name) or of a user file (by path)."""
    candidate = Path(name_or_path)
    if candidate.suffix in (".yaml", ".yml") or candidate.exists():
        return candidate
    builtin = Path(folder) / f"{name_or_path}.yaml"
    if builtin.exists():
        return builtin
    names = ", ".join(sorted(p.stem for p in Path(folder).glob("*.yaml")))
    raise InputError(name_or_path, "", f"no such {kind} file or built-in {kind} (built-in: {names})")


def builtin_names(folder):
    """Names of the built-in data files in folder."""
    return sorted(p.stem for p in Path(folder).glob("*.yaml"))
