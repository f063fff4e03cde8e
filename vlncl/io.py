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


MAX_ID = 128  # ids become parts of file names (plots, stores), which are at most 255 bytes
MAX_NAME = 200  # bytes of an output's own name: '.<name>.<random>.tmp' and '.<name>.lock' must fit in 255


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
        else f"is {len(value)} characters long (at most {MAX_ID} fit in file names)" if len(value) > MAX_ID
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


def _blocking_file(p: Path) -> Path | None:
    """The first existing ancestor of ``p`` that is not a folder (so nothing can be made under it)."""
    for a in p.parents:
        if a.exists():
            return None if a.is_dir() else a
    return None


def _check_name(p: Path, flag: str) -> None:
    if len(p.name.encode()) > MAX_NAME:
        raise VlnclError(f"{p}: the name is {len(p.name.encode())} bytes long; {flag} takes at most {MAX_NAME} "
                         "(its temporary and lock files add to it, and a file name holds 255)")


def check_out_file(path: str | os.PathLike, flag: str = "--out") -> Path:
    """Refuse, before any work, an output file path that is a folder or lies under a file."""
    if str(path).endswith(("/", os.sep)):
        raise VlnclError(f"{path}: ends with '/'; {flag} wants a file path")
    p = Path(path)
    _check_name(p, flag)
    if p.is_dir():
        raise VlnclError(f"{p}: is a folder; {flag} wants a file path")
    if p.is_symlink() and not p.exists():
        raise VlnclError(f"{p}: is a dangling symbolic link; refusing to write through or over it ({flag})")
    if p.exists() and not p.is_file():
        raise VlnclError(f"{p}: is not a regular file (a device, FIFO or socket); {flag} wants a file path")
    blocker = _blocking_file(p)
    if blocker is not None:
        raise VlnclError(f"{p}: cannot be written: {blocker} is a file, not a folder ({flag})")
    return p


def check_out_dir(path: str | os.PathLike, flag: str = "--out") -> Path:
    """Refuse, before any work, an output folder that is a file or lies under a file."""
    p = Path(path)
    _check_name(p, flag)
    if p.exists() and not p.is_dir():
        raise VlnclError(f"{p}: is a file; {flag} wants a folder")
    blocker = _blocking_file(p)
    if blocker is not None:
        raise VlnclError(f"{p}: cannot be made: {blocker} is a file, not a folder ({flag})")
    return p


def check_plain_file(path: str | os.PathLike, what: str) -> Path:
    """A file a command reads back and rewrites (a log, a state): if it exists, a regular file, not a link or folder."""
    p = Path(path)
    if p.is_symlink():
        raise VlnclError(f"{p}: the {what} is a symbolic link; refusing to write through it (remove the link)")
    if p.exists() and not p.is_file():
        raise VlnclError(f"{p}: the {what} is not a regular file (a folder?); remove it or choose another output")
    return p


def read_lines(path: str | os.PathLike, what: str) -> list[str]:
    """The lines of a text file vlncl wrote (a JSONL log); unreadable bytes are one error naming it."""
    p = check_plain_file(path, what)
    if not p.is_file():
        return []
    try:
        return p.read_bytes().decode("utf-8").splitlines()
    except UnicodeDecodeError as e:
        raise VlnclError(f"{p}: the {what} is not UTF-8 text ({e.reason} at byte {e.start}); it is not vlncl's, "
                         "or damaged: move it aside") from None


def is_png(p: Path) -> bool:
    with open(p, "rb") as f:
        return f.read(8) == b"\x89PNG\r\n\x1a\n"


def check_own_file(path: str | os.PathLike, command: str, own, flag: str = "--out") -> Path:
    """Refuse, before any work, an existing output file that ``command`` did not write (``own(path) -> bool``).

    So ``vlncl evaluate --out README.md`` or ``vlncl show-scene --out notes.txt`` is an error, not a loss.
    """
    p = check_out_file(path, flag)
    if p.is_file():
        try:
            mine = own(p)
        except (OSError, ValueError, VlnclError):
            mine = False
        if not mine:
            raise VlnclError(f"{p}: exists and is not an output of {command}; refusing to replace it (choose another {flag})")
    return p


def is_json_with(path: str | os.PathLike, key: str) -> bool:
    """Whether ``path`` is a JSON object holding ``key`` (how a script knows an output file is its own)."""
    try:
        obj = json.loads(Path(path).read_text())
    except (OSError, UnicodeDecodeError, ValueError):
        return False
    return isinstance(obj, dict) and key in obj


def make_parents(path: Path) -> list[Path]:
    """``mkdir -p`` of ``path``'s parent; returns the folders it made, deepest first (to undo on failure)."""
    made = []
    for a in [path.parent, *path.parent.parents]:
        if a.exists():
            break
        made.append(a)
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
    except (FileExistsError, NotADirectoryError):
        raise VlnclError(f"{path}: cannot be written: {_blocking_file(path)} is a file, not a folder") from None
    return made


def remove_made(made: list[Path]) -> None:
    """Undo :func:`make_parents`: remove the folders it made, if still empty."""
    for d in made:
        try:
            d.rmdir()
        except OSError:
            break


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def atomic_write_bytes(path: str | os.PathLike, data: bytes) -> None:
    """Write ``data`` to ``path`` atomically (temp file in the same folder, fsync, rename).

    The file gets the usual permissions (0666 less the umask), not mkstemp's 0600.
    """
    path = Path(path)
    if path.is_dir():
        raise VlnclError(f"{path}: is a folder; expected a file path")
    made = make_parents(path)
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
        remove_made(made)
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
    if final.exists() and not final.is_dir():
        raise VlnclError(f"{final}: is a file; expected a folder")
    made = make_parents(final)
    tmp = Path(tempfile.mkdtemp(prefix=f".{final.name}.", suffix=".partial", dir=final.parent))
    os.chmod(tmp, 0o777 & ~_umask())  # mkdtemp makes 0700; the final folder gets the usual mode
    try:
        yield tmp
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        remove_made(made)
        raise
    old = None
    if final.exists():
        old = final.with_name(f".{final.name}.{os.getpid()}.old")
        shutil.rmtree(old, ignore_errors=True)
        os.replace(final, old)
    os.replace(tmp, final)
    if old is not None:
        shutil.rmtree(old, ignore_errors=True)


def read_json(path: str | os.PathLike, what: str = "file", shape=None) -> Any:
    """Parse a JSON file; any failure is one :class:`VlnclError` naming the file (and the field, with ``shape``).

    A missing file, a folder, unreadable bytes, invalid UTF-8 and malformed JSON are refused here;
    ``shape`` (a :func:`check_shape` spec) checks what the file holds.
    """
    path = Path(path)
    if path.is_dir():
        raise VlnclError(f"{path}: is a folder; expected a {what} (JSON)")
    if not path.is_file():
        raise VlnclError(f"{path}: {what} not found")
    try:
        raw = path.read_bytes()
    except OSError as e:
        raise VlnclError(f"{path}: cannot read the {what} ({e.strerror})") from e
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as e:
        raise VlnclError(f"{path}: not UTF-8 text ({e.reason} at byte {e.start}); expected a {what} (JSON)") from None
    try:
        obj = json.loads(text)
    except json.JSONDecodeError as e:
        raise VlnclError(f"{path}: malformed JSON ({e.msg} at line {e.lineno}, column {e.colno})") from None
    except RecursionError:
        raise VlnclError(f"{path}: malformed JSON (nested too deeply)") from None
    return obj if shape is None else check_shape(obj, shape, str(path))


# --------------------------------------------------------------------------- the shape of what a file holds

class Vec:
    """A spec for :func:`check_shape`: a list of ``n`` finite numbers (any length when ``n`` is None)."""

    def __init__(self, n: int | None = None):
        self.n = n

    def __repr__(self) -> str:
        return f"a list of {self.n} finite numbers" if self.n else "a list of finite numbers"


class Opt:
    """A spec for :func:`check_shape`: ``spec``, or null."""

    def __init__(self, spec):
        self.spec = spec


class Map:
    """A spec for :func:`check_shape`: an object whose values (under any keys) all match ``spec``."""

    def __init__(self, spec):
        self.spec = spec


NUMBER = "number"  # an int or a float (not a bool), finite
_NAMES = {str: "a string", int: "an integer", bool: "true or false", dict: "an object", list: "a list", NUMBER: "a number"}


def _kind(v) -> str:
    return ("null" if v is None else "true/false" if isinstance(v, bool) else "an integer" if isinstance(v, int)
            else "a number" if isinstance(v, float) else "a string" if isinstance(v, str)
            else "a list" if isinstance(v, list) else "an object" if isinstance(v, dict) else type(v).__name__)


def _describe(spec) -> str:
    if isinstance(spec, list):
        return f"a list of {_describe(spec[0]).removeprefix('a ').removeprefix('an ')}s"
    if isinstance(spec, dict):
        return "an object with " + ", ".join(repr(k.rstrip("?")) for k in spec if not k.endswith("?"))
    if isinstance(spec, Opt):
        return _describe(spec.spec) + " or null"
    if isinstance(spec, tuple):
        return " or ".join(_describe(s) for s in spec)
    return repr(spec) if isinstance(spec, Vec) else _NAMES.get(spec, str(spec))


def check_shape(obj: Any, spec, where: str, field: str = "") -> Any:
    """Check that JSON ``obj`` has the shape ``spec``; a mismatch is one :class:`VlnclError` naming file and field.

    ``spec`` is ``str``, ``int``, ``bool``, ``NUMBER`` (finite int or float), ``list``, ``dict``,
    ``[item_spec]`` (a list of items), ``{"key": spec, "opt?": spec}`` (an object with those keys;
    others are allowed), :class:`Vec` (``n`` finite numbers), :class:`Opt` (or null), or a tuple of
    specs (any of them). ``where`` names the file. Returns ``obj``.
    """
    import math

    def fail(expected: str):
        at = f"field {field!r}" if field else "top level"
        raise VlnclError(f"{where}: {at}: expected {expected}, got {_kind(obj)}")

    if isinstance(spec, Opt):
        return obj if obj is None else check_shape(obj, spec.spec, where, field)
    if isinstance(spec, Map):
        if not isinstance(obj, dict):
            fail("an object")
        for k, v in obj.items():
            check_shape(v, spec.spec, where, f"{field}.{k}" if field else k)
        return obj
    if isinstance(spec, tuple):
        for s in spec:
            try:
                return check_shape(obj, s, where, field)
            except VlnclError:
                pass
        fail(_describe(spec))
    if isinstance(spec, list):
        if not isinstance(obj, list):
            fail(_describe(spec))
        for i, item in enumerate(obj):
            check_shape(item, spec[0], where, f"{field}[{i}]")
        return obj
    if isinstance(spec, dict):
        if not isinstance(obj, dict):
            fail(_describe(spec))
        for k, s in spec.items():
            name, optional = k.rstrip("?"), k.endswith("?")
            sub = f"{field}.{name}" if field else name
            if name not in obj:
                if optional:
                    continue
                raise VlnclError(f"{where}: {'field ' + repr(field) if field else 'top level'}: missing field {name!r}")
            check_shape(obj[name], s, where, sub)
        return obj
    if isinstance(spec, Vec):
        ok = isinstance(obj, list) and (spec.n is None or len(obj) == spec.n) and all(
            isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v) for v in obj)
        if not ok:
            fail(repr(spec) + (f" (got {len(obj)} items)" if isinstance(obj, list) and spec.n and len(obj) != spec.n else ""))
        return obj
    if spec == NUMBER:
        if isinstance(obj, bool) or not isinstance(obj, (int, float)) or not math.isfinite(obj):
            fail("a finite number")
        return obj
    if spec is int:
        if isinstance(obj, bool) or not isinstance(obj, int):
            fail("an integer")
        return obj
    if not isinstance(obj, spec) or (spec is not bool and isinstance(obj, bool)):
        fail(_describe(spec))
    return obj


# --------------------------------------------------------------------------- locks on outputs

def lock_path(target: str | os.PathLike) -> Path:
    """Where the lock of an output lives: ``.<name>.lock`` beside it (never inside, so the output stays its own)."""
    target = Path(target)
    return target.parent / f".{target.name}.lock"


@contextlib.contextmanager
def locked(target: str | os.PathLike, command: str, wait: bool = False) -> Iterator[None]:
    """Hold an exclusive lock on output ``target`` (a store, a run or episode folder) while a command writes it.

    A second process that asks for the same output is refused at once with one error naming the
    holder (its pid and command), instead of both writing one file (``wait=True`` waits instead, for
    short critical sections such as a shared cache). The lock is an ``flock`` on ``.<name>.lock``
    beside the target, so the kernel drops it when the holder dies, even by SIGKILL; the file is
    removed on release. The lock is advisory: it orders vlncl processes, not other programs.
    """
    import fcntl

    path = lock_path(target)
    made = make_parents(path)
    try:
        while True:
            fd = os.open(path, os.O_RDWR | os.O_CREAT, 0o666 & ~_umask())
            try:
                fcntl.flock(fd, fcntl.LOCK_EX | (0 if wait else fcntl.LOCK_NB))
            except BlockingIOError:
                try:
                    holder = os.read(fd, 200).decode("utf-8", "replace").strip() or "another process"
                finally:
                    os.close(fd)
                raise VlnclError(f"{target}: in use by {holder} (lock {path}); wait for it to finish, "
                                 "or choose another output") from None
            try:  # the holder before us may have removed the file between our open and our lock: lock the new one
                same = os.fstat(fd).st_ino == os.stat(path).st_ino
            except FileNotFoundError:
                same = False
            if same:
                break
            os.close(fd)
        os.ftruncate(fd, 0)
        os.write(fd, f"pid {os.getpid()} ({command})".encode())
        try:
            yield
        finally:
            with contextlib.suppress(FileNotFoundError):
                os.unlink(path)
            os.close(fd)
    finally:
        remove_made(made)


def holds_lock(param: str, command: str):
    """Decorator: the function runs under :func:`locked` on its argument ``param`` (the output it writes).

    Under torchrun only rank 0 writes outputs, so only rank 0 takes the lock (the other ranks would
    otherwise be refused by their own rank 0).
    """
    import functools
    import inspect

    def deco(fn):
        sig = inspect.signature(fn)

        @functools.wraps(fn)
        def wrapper(*args, **kwargs):
            if os.environ.get("RANK", "0") != "0":
                return fn(*args, **kwargs)
            with locked(sig.bind(*args, **kwargs).arguments[param], command):
                return fn(*args, **kwargs)

        return wrapper

    return deco
