"""Output files written whole: each file goes to NAME.partial in its own folder and is renamed
over NAME (os.replace, atomic within one file system) once it is complete, so a failed or
interrupted run leaves the previous NAME, or none, never half a file.

Reads nothing; writes only the files its callers name (and their NAME.partial meanwhile).
"""
import contextlib
import json
import os


@contextlib.contextmanager
def atomic_open(path, mode="w"):
    """A file object on PATH.partial, renamed to PATH when the block ends normally and removed
    when it raises. mode: "w" (UTF-8 text) or "wb" (bytes)."""
    if mode not in ("w", "wb"):
        raise ValueError(f"atomic_open: mode must be 'w' or 'wb', not {mode!r}")
    partial = os.fspath(path) + ".partial"
    encoding = "utf-8" if mode == "w" else None
    try:
        with open(partial, mode, encoding=encoding) as f:
            yield f
        os.replace(partial, path)
    except BaseException:
        with contextlib.suppress(FileNotFoundError):
            os.remove(partial)
        raise


def write_text(path, text):
    """Writes TEXT (UTF-8) to PATH whole."""
    with atomic_open(path) as f:
        f.write(text)


def write_json(path, value, indent=2, newline=True):
    """Writes VALUE as JSON to PATH whole (a final newline unless newline=False)."""
    write_text(path, json.dumps(value, indent=indent) + ("\n" if newline else ""))
