"""Output files written whole: each file goes to NAME.partial in its own folder and is renamed
over NAME (os.replace, atomic within one file system) once it is complete, so a failed or
interrupted run leaves the previous NAME, or none, never half a file. A folder is written the
same way (staged_directory): built as a temporary folder beside it and swapped in whole.
checked_main runs a script's main() with SIGINT/SIGTERM turned into a clean exit (every
temporary file and folder removed) and its standard output checked: a failed write of any
kind is one line on stderr and exit status 2, as bvhsim's own commands do.

Reads nothing; writes only the files its callers name (and their temporary names meanwhile).
"""
import contextlib
import json
import os
import shutil
import signal
import sys

from script_cli import USAGE_ERROR, one_line


@contextlib.contextmanager
def atomic_open(path, mode="w"):
    """A file object on PATH.partial, renamed to PATH when the block ends normally and removed
    when it raises (an interrupt included). mode: "w" (UTF-8 text) or "wb" (bytes). Every
    write is checked: Python raises OSError for a failed write, flush or close."""
    if mode not in ("w", "wb"):
        raise ValueError(f"atomic_open: mode must be 'w' or 'wb', not {mode!r}")
    partial = os.fspath(path) + ".partial"
    encoding = "utf-8" if mode == "w" else None
    try:
        with open(partial, mode, encoding=encoding) as f:
            yield f
            f.flush()
        os.replace(partial, path)
    except BaseException:
        with contextlib.suppress(FileNotFoundError):
            os.remove(partial)
        raise


def write_text(path, text):
    """Writes TEXT (UTF-8) to PATH whole."""
    with atomic_open(path) as f:
        f.write(text)


def write_bytes(path, data):
    """Writes DATA (bytes) to PATH whole."""
    with atomic_open(path, "wb") as f:
        f.write(data)


def write_json(path, value, indent=2, newline=True):
    """Writes VALUE as JSON to PATH whole (a final newline unless newline=False)."""
    write_text(path, json.dumps(value, indent=indent) + ("\n" if newline else ""))


def _replaceable(folder, markers):
    """Whether FOLDER may be replaced: it is empty or holds one of MARKERS (an earlier output
    of the same kind), never a user's folder of other files; any folder when MARKERS is
    None (a folder only the caller writes)."""
    if markers is None:
        return True
    names = os.listdir(folder)
    return not names or any(marker in names for marker in markers)


def refuse_unless_replaceable(target, markers):
    """OSError when TARGET is a folder that may not be replaced (_replaceable)."""
    if os.path.isdir(target) and not _replaceable(target, markers):
        raise OSError(f"{target} exists and is not an earlier output; not replacing it")


@contextlib.contextmanager
def staged_directory(target, markers):
    """A temporary folder beside TARGET (.NAME.partial-PID) to write into; when the block ends
    normally it replaces TARGET whole (an existing TARGET only when it is empty or holds one of
    MARKERS, else OSError), and when it raises (an interrupt included) it is removed."""
    target = os.path.abspath(target)
    parent, name = os.path.split(target)
    refuse_unless_replaceable(target, markers)  # before any work, and again at the swap
    os.makedirs(parent, exist_ok=True)
    staged = os.path.join(parent, f".{name}.partial-{os.getpid()}")
    shutil.rmtree(staged, ignore_errors=True)
    os.mkdir(staged)
    try:
        yield staged
        refuse_unless_replaceable(target, markers)
        old = staged + ".old"
        if os.path.exists(target):
            os.replace(target, old)
        os.replace(staged, target)
        shutil.rmtree(old, ignore_errors=True)
    except BaseException:
        shutil.rmtree(staged, ignore_errors=True)
        raise


class StdoutError(OSError):
    """Standard output could not be written (a full disk, a closed pipe or descriptor)."""


def flush_stdout():
    """Flushes standard output; StdoutError (one line) when it fails. It then points at
    /dev/null, so that Python's own flush at exit does not fail a second time."""
    try:
        sys.stdout.flush()
    except (OSError, ValueError) as error:
        with contextlib.suppress(OSError, ValueError):
            os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
            sys.stdout.flush()
        reason = getattr(error, "strerror", None) or one_line(error)
        raise StdoutError(f"cannot write standard output: {reason}") from None


class Interrupted(BaseException):
    """SIGINT or SIGTERM: unwinds every block (temporary files are removed on the way out)."""

    def __init__(self, signal_number):
        super().__init__(signal_number)
        self.signal_number = signal_number


def _interrupt(signal_number, _frame):
    raise Interrupted(signal_number)


def _describe(error):
    if isinstance(error, OSError) and error.strerror and not isinstance(error, StdoutError):
        where = f"{error.filename}: " if error.filename else ""
        return f"{where}{error.strerror}"
    return one_line(error)


def checked_main(main, prog):
    """Runs MAIN() and returns its exit status, with standard output flushed and checked
    (a failed write: "PROG: cannot write standard output: REASON", exit 2) and SIGINT/SIGTERM
    turned into a clean exit: the temporary files removed, one line, exit 128 + the signal."""
    signal.signal(signal.SIGTERM, _interrupt)
    signal.signal(signal.SIGINT, _interrupt)
    try:
        status = main()
        flush_stdout()
    except Interrupted as stop:
        name = signal.Signals(stop.signal_number).name
        print(f"{prog}: interrupted by {name}; partial outputs removed", file=sys.stderr)
        status = 128 + stop.signal_number
    except OSError as error:  # a write the script did not report itself
        print(f"{prog}: {_describe(error)}", file=sys.stderr)
        status = USAGE_ERROR
        with contextlib.suppress(OSError, ValueError):
            os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
    return status
