"""Crash-safe file output: write to a temporary path, then rename.

Every file or folder that vlncl produces goes through these helpers, so that a
killed run never leaves a half-written output under its final name.
"""

from __future__ import annotations

import contextlib
import json
import os
import shutil
import tempfile
from pathlib import Path
from typing import Any, Iterator

from .errors import VlnclError


def check_id(value, what: str, source: str) -> str:
    """The one rule for every id that becomes part of a path or an HDF5 key (scene, scan, viewpoint, split...).

    An id must be a non-empty string with no path separator, no ``..``, no NUL or other control
    character, and not absolute: so an id read from any file, or given on the command line, can never
    name a file outside the folder it is joined to, nor a nested HDF5 group. ``source`` names where
    the id came from (file and line or field), for the error.
    """
    bad = (
        "is not a string" if not isinstance(value, str)
        else "is empty" if not value
        else "contains a path separator" if "/" in value or "\\" in value
        else "contains '..'" if ".." in value
        else "contains a control character" if any(ord(c) < 32 or ord(c) == 127 for c in value)
        else "is an absolute path" if os.path.isabs(value) or value.startswith("~")
        else None
    )
    if bad:
        raise VlnclError(f"{source}: {what} {value!r} {bad} (ids may not contain '/', '\\', '..' or control characters)")
    return value


def refuse_foreign(out: str | os.PathLike, command: str, own) -> None:
    """Refuse an output folder that is a file, or that holds anything ``command`` did not write.

    ``own(path) -> bool`` says whether an entry of the folder is the command's own output. Called
    before the first write, so a refused command has changed nothing.
    """
    out = Path(out)
    if out.exists() and not out.is_dir():
        raise VlnclError(f"{out}: is a file; {command} --out wants a folder (its own, or a new one)")
    if out.is_dir():
        foreign = [p.name for p in sorted(out.iterdir()) if not own(p)]
        if foreign:
            raise VlnclError(f"{out}: holds {len(foreign)} entr{'y' if len(foreign) == 1 else 'ies'} that {command} did not "
                             f"write (e.g. {foreign[0]!r}); refusing to replace them: choose another --out")


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def atomic_write_bytes(path: str | os.PathLike, data: bytes) -> None:
    """Write ``data`` to ``path`` atomically (temp file in the same folder, fsync, rename).

    The file gets the usual permissions (0666 less the umask), not mkstemp's 0600.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        os.fchmod(fd, 0o666 & ~_umask())
        with os.fdopen(fd, "wb") as f:
            f.write(data)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(tmp)
        raise


def atomic_write_text(path: str | os.PathLike, text: str) -> None:
    """Write UTF-8 ``text`` atomically; newlines are written as-is (no platform translation)."""
    atomic_write_bytes(path, text.encode("utf-8"))


def dumps_json(obj: Any) -> str:
    """Canonical JSON used for every generated file: sorted keys, 1-space indent, trailing newline.

    Sorted keys and a fixed layout make rebuilds byte-identical.
    """
    return json.dumps(obj, indent=1, sort_keys=True) + "\n"


def atomic_write_json(path: str | os.PathLike, obj: Any) -> None:
    """Write ``obj`` as canonical JSON, atomically."""
    atomic_write_text(path, dumps_json(obj))


@contextlib.contextmanager
def staging_dir(final: str | os.PathLike) -> Iterator[Path]:
    """Yield a fresh temporary folder beside ``final``; on success it replaces ``final``.

    On any exception the temporary folder is removed and ``final`` is left as it
    was, so a failed or interrupted build never leaves a partial folder under
    its real name. An existing ``final`` is swapped out, not merged.
    """
    final = Path(final)
    final.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{final.name}.", suffix=".partial", dir=final.parent))
    os.chmod(tmp, 0o777 & ~_umask())  # mkdtemp makes 0700; the final folder gets the usual mode
    try:
        yield tmp
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    old = None
    if final.exists():
        old = final.with_name(f".{final.name}.{os.getpid()}.old")
        shutil.rmtree(old, ignore_errors=True)
        os.replace(final, old)
    os.replace(tmp, final)
    if old is not None:
        shutil.rmtree(old, ignore_errors=True)


def read_json(path: str | os.PathLike, what: str = "file") -> Any:
    """Parse a JSON file; a missing file or malformed JSON is a :class:`VlnclError` naming the file and the position."""
    from .errors import VlnclError

    path = Path(path)
    if not path.is_file():
        raise VlnclError(f"{path}: {what} not found")
    try:
        return json.loads(path.read_text())
    except json.JSONDecodeError as e:
        raise VlnclError(f"{path}: malformed JSON ({e.msg} at line {e.lineno}, column {e.colno})") from None
