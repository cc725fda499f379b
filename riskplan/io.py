"""Output files that are never half written, output folders checked before anything runs, and content hashes.

A file is written to a temporary file in its own folder and moved over the target with ``os.replace`` (atomic on
one file system), so a crash leaves the old file or the new one, never a mix.
"""

from __future__ import annotations

import hashlib
import json
import os
import tempfile
from pathlib import Path
from typing import Any

from riskplan.errors import UserError


def atomic_write_bytes(path: str | Path, data: bytes) -> Path:
    """Write ``data`` to ``path`` atomically (temp file beside it, flushed, then ``os.replace``); returns ``path``."""
    path = Path(path)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as fh:
            fh.write(data)
            fh.flush()
            os.fsync(fh.fileno())
        os.chmod(tmp, 0o644)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return path


def atomic_write_text(path: str | Path, text: str) -> Path:
    """``atomic_write_bytes`` of ``text`` in UTF-8."""
    return atomic_write_bytes(path, text.encode("utf-8"))


def atomic_write_json(path: str | Path, data: Any, indent: int | None = 2) -> Path:
    """``data`` as JSON (one trailing newline), written atomically."""
    return atomic_write_text(path, json.dumps(data, indent=indent) + "\n")


def check_output_folder(path: str | Path, what: str = "--out") -> Path:
    """``path`` as a folder this process can create or write into; else a one-line ``UserError`` naming ``what``.
    Nothing is created: a run that fails to start later leaves no folder behind."""
    path = Path(path)
    if path.exists() and not path.is_dir():
        raise UserError(f"{what} {path} is a file, not a folder: pass a folder path")
    existing = path
    while not existing.exists():
        if existing.parent == existing:
            break
        existing = existing.parent
    if not existing.is_dir():
        raise UserError(f"{what} {path}: {existing} is a file, so no folder can be made below it: pass another path")
    try:  # a probe file, not os.access: root passes every permission check yet not a read-only file system
        with tempfile.TemporaryFile(dir=existing):
            pass
    except OSError as exc:
        raise UserError(f"{what} {path}: {existing} is not writable ({exc.strerror}): pass a folder you may write "
                        "to") from None
    return path


def sha256_file(path: str | Path) -> str:
    """The sha256 hex digest of a file's bytes."""
    digest = hashlib.sha256()
    with Path(path).open("rb") as fh:
        for block in iter(lambda: fh.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()


def sha256_json(data: Any) -> str:
    """The sha256 hex digest of ``data`` as canonical JSON (sorted keys, no spaces)."""
    return hashlib.sha256(json.dumps(data, sort_keys=True, separators=(",", ":")).encode("utf-8")).hexdigest()


def make_output_folder(path: str | Path, what: str = "--out") -> Path:
    """``check_output_folder``, then create the folder (and its parents); an OS refusal is a ``UserError`` too."""
    path = check_output_folder(path, what)
    try:
        path.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise UserError(f"{what} {path}: cannot create the folder ({exc.strerror or exc}): pass another path") from exc
    return path
