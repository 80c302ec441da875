"""Atomic file writes: a failed or killed write never leaves half a file in place, nor its
temporary file behind, and a write that fails names the file and the OS's reason.  And the
reads' side: a stored path is believed to be a file only once stat says it is a regular file
of the work directory, so that no read waits on a pipe, and none follows a link out of it."""

from __future__ import annotations

import contextlib
import json
import os
import shutil
import stat
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path


@contextmanager
def atomic(path: Path) -> Iterator[Path]:
    """The temporary file to write ``path`` through: moved into place when the block ends, removed
    when it fails.  An OS error (a full disk, a missing directory) is raised again naming ``path``."""
    path = Path(path)
    tmp = path.with_name(path.name + ".tmp")
    try:
        yield tmp
        os.replace(tmp, path)
    except OSError as e:
        _discard(tmp)
        raise OSError(e.errno, f"could not write {path}: {e.strerror or e}") from None
    except BaseException:
        _discard(tmp)
        raise


def _discard(tmp: Path) -> None:
    """Remove a temporary file a failed write leaves, where there is one (under a folder that is a
    file there is none, and unlink fails with another error than a missing file's)."""
    with contextlib.suppress(OSError):
        tmp.unlink(missing_ok=True)


def write_text(path: Path, text: str) -> None:
    """Write atomically: a failed write never leaves half a file."""
    with atomic(path) as tmp:
        tmp.write_text(text, encoding="utf-8")


def write_json(path: Path, obj) -> None:
    write_text(path, json.dumps(obj, indent=2) + "\n")


#: What a path is when it is no regular file (stat's file type), as a message names it.
_FILE_TYPES = (
    (stat.S_ISDIR, "a directory"),
    (stat.S_ISFIFO, "a pipe (FIFO)"),
    (stat.S_ISCHR, "a character device (such as /dev/null)"),
    (stat.S_ISBLK, "a block device"),
    (stat.S_ISSOCK, "a socket"),
)


def not_a_regular_file(path) -> str:
    """What ``path`` (its links followed) is when it is no regular file ("no such file", "a
    directory", "a pipe (FIFO)", ...); "" for a regular file.  By stat alone: nothing is opened, so
    nothing waits on a pipe that nobody writes."""
    try:
        mode = os.stat(path).st_mode
    except FileNotFoundError:
        return "no such file"
    except OSError as e:
        return f"cannot be read ({e.strerror})"
    if stat.S_ISREG(mode):
        return ""
    return next((what for test, what in _FILE_TYPES if test(mode)), "not a regular file")


class StoredFileError(RuntimeError):
    """A stored file that is not what its place holds (no regular file of the work directory, or
    made from other runs): ``path``, and why.  A job names it and removes it (under results/), so
    that the next run rebuilds it."""

    def __init__(self, path, why: str):
        self.path = Path(path)
        super().__init__(f"{path}: {why}")


def stored_path_problem(root, rel, directory: bool = False) -> tuple[Path | None, str]:
    """(the path to remove, why) when ``root/rel`` is no regular file inside the work directory
    ``root`` (``directory``: no directory), else (None, "").  Each component is looked at with
    lstat, from ``root`` down: a symbolic link that leaves ``root`` is the problem itself (not its
    target), wherever it stands; then the path's own type (a directory, a pipe, a socket, a
    device where a file belongs).  A missing path is no problem: it is rebuilt."""
    root = Path(root).absolute()
    real_root = root.resolve()
    cur = root
    for part in Path(rel).parts:
        cur = cur / part
        try:
            mode = os.lstat(cur).st_mode
        except FileNotFoundError:
            return None, ""
        except NotADirectoryError:
            return cur.parent, "a file where a directory belongs"
        if stat.S_ISLNK(mode) and not cur.resolve().is_relative_to(real_root):
            return cur, f"a symbolic link to {cur.resolve()}, outside the work directory {real_root}"
    what = not_a_regular_file(cur)
    if directory:
        return (None, "") if what == "a directory" else (cur, f"{what or 'a file'} where a directory belongs")
    return (cur, f"{what} where a file belongs") if what and what != "no such file" else (None, "")


def stray_links(root, rel: str) -> list[tuple[Path, str]]:
    """Every symbolic link under ``root/rel`` (a work directory's results/), found without following
    a link, with where it leads: the workflow makes none there, and a job would write through it.
    "outside": out of the work directory ``root`` (a folder of logs or captions, a run directory, a
    preset's config written elsewhere); "results": to another place of ``rel``, where two outputs
    would share their files (a scene's folder a link to another scene's: each run would overwrite
    the other's, and each preflight remove what the other made); "inside": elsewhere in the work
    directory (with WORKDIR the checkout, into the project's own files)."""
    root = Path(root).absolute()
    real_root, real_top = root.resolve(), (root / rel).resolve()
    out = []
    top = root / rel
    if top.is_symlink() or not top.is_dir():
        return out  # results/ itself is stored_path_problem's to name
    for here, dirs, files in os.walk(top):  # a link to a directory is listed in dirs, not entered
        for name in dirs + files:
            path = Path(here) / name
            if not path.is_symlink():
                continue
            try:
                target = path.resolve(strict=False)
            except (RuntimeError, OSError):  # a loop of links leads nowhere a job could write
                target = None
            if target is None or not target.is_relative_to(real_root):
                out.append((path, "outside"))
            else:
                out.append((path, "results" if target.is_relative_to(real_top) else "inside"))
    return sorted(out)


def remove_stored(path) -> None:
    """Remove a stored path that is no regular file: a link itself (never its target), a directory
    with what it holds, a pipe or a socket.  An OSError names the path and the OS's reason."""
    path = Path(path)
    try:
        if path.is_dir() and not path.is_symlink():
            shutil.rmtree(path)
        else:
            path.unlink(missing_ok=True)
    except OSError as e:
        raise StoredFileError(path, f"cannot be removed ({e.strerror or e})") from None


def read_stored_text(path) -> str:
    """A stored text file's contents, once stat says it is a regular file (StoredFileError else):
    a pipe or a directory in its place is named, never waited on."""
    what = not_a_regular_file(path)
    if what:
        raise StoredFileError(path, f"{what}, where a stored file belongs")
    if os.path.islink(path) and not Path(path).resolve().is_relative_to(Path.cwd().resolve()):
        raise StoredFileError(path, f"a symbolic link to {Path(path).resolve()}, outside the work directory")
    return Path(path).read_text(encoding="utf-8")


class StoredJSONError(StoredFileError, ValueError):
    """A stored file that is not valid JSON (or not UTF-8): a StoredFileError, so that the command
    that read it names it (and removes it under results/), and a ValueError, as json's own error is."""


def read_json(path):
    """A stored JSON file (read_stored_text), parsed (StoredJSONError naming it where it does not parse)."""
    try:
        return json.loads(read_stored_text(path))
    except ValueError as e:  # json.JSONDecodeError, UnicodeDecodeError
        raise StoredJSONError(path, f"not valid JSON ({e})") from None
    except RecursionError:  # the parser recurses once per level of nesting
        raise StoredJSONError(path, "not valid JSON (nested too deep to be read)") from None
