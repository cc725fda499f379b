"""Config files: YAML merged over defaults that live in code (pydantic models, unknown keys rejected)."""

from __future__ import annotations

from pathlib import Path
from typing import Any, TypeVar

import yaml
from pydantic import BaseModel, ConfigDict, ValidationError

from riskplan.errors import UserError

M = TypeVar("M", bound="StrictModel")


class StrictModel(BaseModel):
    """Base for every config section: typos in keys are errors, not silently ignored."""

    model_config = ConfigDict(extra="forbid", validate_assignment=True)


def deep_merge(base: dict[str, Any], override: dict[str, Any]) -> dict[str, Any]:
    """Recursively merge ``override`` into a copy of ``base`` (dicts merge, everything else replaces)."""
    out = dict(base)
    for key, value in override.items():
        if isinstance(value, dict) and isinstance(out.get(key), dict):
            out[key] = deep_merge(out[key], value)
        else:
            out[key] = value
    return out


def read_yaml(path: str | Path) -> dict[str, Any]:
    """Read a YAML mapping, turning every failure into a one-line UserError."""
    path = Path(path)
    if not path.is_file():
        raise UserError(f"config file not found: {path} (pass an existing YAML file)")
    try:
        data = yaml.safe_load(path.read_bytes().decode("utf-8"))
    except UnicodeDecodeError as exc:
        raise UserError(f"config file {path} is not UTF-8 text (byte {exc.start} is 0x{exc.object[exc.start]:02x}): "
                        "save it as UTF-8") from exc
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" at line {mark.line + 1}" if mark is not None else ""
        raise UserError(f"config file {path} is not valid YAML{where}: fix its syntax") from exc
    if data is None:
        return {}
    if not isinstance(data, dict):
        raise UserError(f"config file {path} must hold a mapping of keys to values, not {type(data).__name__}")
    return data


def readable_location(loc: tuple, data: Any) -> str:
    """An error location as the user wrote the keys: tags pydantic adds for tagged unions (``planner.mpcc.q_rr``
    for a ``planner: {q_rr: ...}``) are parts that the data does not hold, so they are left out."""
    parts, node = [], data
    for i, part in enumerate(loc):
        if isinstance(node, dict) and part not in node and i < len(loc) - 1:
            continue
        parts.append(str(part))
        node = node.get(part) if isinstance(node, dict) else (
            node[part] if isinstance(node, list) and isinstance(part, int) and part < len(node) else None)
    return ".".join(parts)


def build_config(model: type[M], data: dict[str, Any], source: str = "config") -> M:
    """Validate ``data`` against ``model``; a validation error becomes one readable line."""
    try:
        return model.model_validate(data)
    except ValidationError as exc:
        first = exc.errors()[0]
        loc = readable_location(first["loc"], data) or "<root>"
        raise UserError(f"{source}: key '{loc}': {first['msg']} ({exc.error_count()} problem(s) in total)") from exc


def load_config(model: type[M], path: str | Path | None = None, overrides: dict[str, Any] | None = None) -> M:
    """Defaults from ``model``, then the YAML file at ``path``, then ``overrides``."""
    data: dict[str, Any] = {}
    if path is not None:
        data = read_yaml(path)
    if overrides:
        data = deep_merge(data, overrides)
    return build_config(model, data, source=str(path) if path else "config")
