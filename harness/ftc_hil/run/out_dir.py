"""An output directory written whole: one run at a time, moved into place only when complete.

A run takes a lock on DIR (flock on `.NAME.lock` beside it; the kernel drops it when the
process ends, however it ends), writes everything into a fresh staging directory beside DIR
and, once every file is written, swaps it into place. DIR then holds the outputs of exactly one
run, complete: the new one, or the previous one, or nothing; never a mix, so a summary.json
always describes the log.csv, junit.xml and figures beside it.
"""
from __future__ import annotations

import ctypes
import errno
import fcntl
import os
import shutil
import tempfile
from pathlib import Path
from types import TracebackType
from typing import Self

# What ftc-hil writes: a directory holding only these (and directories of them, as compare and
# matrix write) is an earlier output, which a new run may replace whole; anything else is not ours.
OUTPUT_FILES = ("summary.json", "log.csv", "junit.xml", "comparison.md", "comparison.json", "matrix.md",
                "matrix.json", "px4.ulg", "px4.log")   # the last two: runs through PX4 (--autopilot px4)
FIGURE_SUFFIX = ".png"
OUTPUT_DEPTH = 3                        # matrix/<scenario>/<controller>
_STAGING, _OLD, _LOCK = ".staging-", ".old-", ".lock"
_LONGEST_SUFFIX = len(_STAGING) + 8     # mkdtemp's random part is 8 characters
_AT_FDCWD, _RENAME_EXCHANGE = -100, 2


class OutDirError(Exception):
    """Bad input: --out cannot be used (not creatable or writable, not ours, in use)."""

    def __init__(self, out_dir: Path | str, message: str) -> None:
        super().__init__(f"--out {out_dir}: {message}")


def _nearest_existing(path: Path) -> Path:
    while not os.path.lexists(path):
        path = path.parent
    return path


def _check_names(out_dir: Path, shown: str) -> None:
    if "\0" in str(out_dir):
        raise OutDirError(shown, "contains a NUL character")
    if not out_dir.name:
        raise OutDirError(shown, "names no directory that can be replaced")
    anchor = _nearest_existing(out_dir.parent)
    name_max = os.pathconf(anchor, "PC_NAME_MAX") if anchor.is_dir() else 255
    for part in out_dir.parts:
        if len(os.fsencode(part)) > name_max - (_LONGEST_SUFFIX + 1 if part == out_dir.name else 0):
            raise OutDirError(shown, f"the name {part[:40]!r}... is longer than this file system allows "
                                     f"({name_max} bytes, staging suffix included)")
    if len(os.fsencode(str(out_dir))) + _LONGEST_SUFFIX >= os.pathconf(anchor if anchor.is_dir() else "/",
                                                                        "PC_PATH_MAX"):
        raise OutDirError(shown, "the path is longer than this file system allows")


def _is_output(path: Path, depth: int = OUTPUT_DEPTH) -> bool:
    """Only ftc-hil's own files (and the lock or staging entries of its runs), down to depth levels."""
    for entry in os.scandir(path):
        if entry.name.startswith(".") and (entry.name.endswith(_LOCK) or _STAGING in entry.name
                                           or _OLD in entry.name):
            continue
        if entry.is_dir(follow_symlinks=False):
            if depth <= 1 or not _is_output(Path(entry.path), depth - 1):
                return False
        elif not (entry.is_file(follow_symlinks=False)
                  and (entry.name in OUTPUT_FILES or entry.name.endswith(FIGURE_SUFFIX))):
            return False
    return True


def _check_writable(anchor: Path, shown: str) -> None:
    """A real probe: an empty directory made and removed again (access() says yes to root on a
    read-only mount point's children, and mode bits say nothing of read-only file systems)."""
    if not anchor.is_dir():
        raise OutDirError(shown, f"{anchor} is not a directory")
    try:
        os.rmdir(tempfile.mkdtemp(prefix=".ftc-hil-probe-", dir=anchor))
    except OSError as err:
        raise OutDirError(shown, f"cannot create a directory in {anchor}: {err.strerror}") from None


def check(out_dir: Path) -> Path:
    """Bad input, before anything starts: DIR's name is valid, DIR can be created (or is a
    directory ftc-hil wrote) and written. Returns the absolute path the run uses."""
    shown = str(out_dir)
    if "\0" in shown:
        raise OutDirError(shown.replace("\0", "\\0"), "contains a NUL character")
    path = Path(os.path.abspath(out_dir))
    _check_names(path, shown)
    if path.is_symlink():
        path = path.resolve()
        _check_names(path, shown)
    if os.path.lexists(path):
        if not path.is_dir():
            raise OutDirError(shown, "exists and is not a directory")
        if not _is_output(path):
            raise OutDirError(shown, "holds files ftc-hil did not write (a run replaces its output "
                                     "directory whole); name a new, an empty or an output directory")
        _check_writable(path.parent, shown)
    else:
        _check_writable(_nearest_existing(path.parent), shown)
    return path


def _exchange(a: Path, b: Path) -> bool:
    """Atomically swap two directories (Linux renameat2); False where the file system lacks it."""
    libc = ctypes.CDLL(None, use_errno=True)
    renameat2 = getattr(libc, "renameat2", None)
    if renameat2 is None:
        return False
    if renameat2(_AT_FDCWD, os.fsencode(a), _AT_FDCWD, os.fsencode(b), _RENAME_EXCHANGE) == 0:
        return True
    code = ctypes.get_errno()
    if code in (errno.EINVAL, errno.ENOSYS, errno.ENOTSUP):
        return False
    raise OSError(code, os.strerror(code), str(a))


class StagedOutDir:
    """with StagedOutDir(dir) as staged: write into staged.path, then staged.commit(); without the
    commit (an error, an interrupt) DIR is left as it was."""

    def __init__(self, out_dir: Path) -> None:
        self.out_dir = Path(os.path.abspath(out_dir))
        self.staging: Path | None = None
        self.committed = False
        self._parent = self.out_dir.parent
        self._prefix = f".{self.out_dir.name}"
        self._lock_path = self._parent / (self._prefix + _LOCK)
        self._lock_fd: int | None = None
        self._made_parents: list[Path] = []

    def _make_parents(self) -> None:
        missing = []
        p = self._parent
        while not os.path.lexists(p):
            missing.append(p)
            p = p.parent
        for p in reversed(missing):
            try:
                p.mkdir()
                self._made_parents.append(p)
            except FileExistsError:
                pass

    def _lock(self) -> None:
        while True:
            fd = os.open(self._lock_path, os.O_RDWR | os.O_CREAT | os.O_CLOEXEC, 0o644)
            try:
                fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
            except BlockingIOError:
                holder = os.read(fd, 32).decode(errors="replace").strip()
                os.close(fd)
                raise OutDirError(self.out_dir, f"in use by another ftc-hil run (pid {holder or '?'}, "
                                                f"lock {self._lock_path.name})") from None
            try:
                same = os.fstat(fd).st_ino == os.stat(self._lock_path).st_ino
            except FileNotFoundError:
                same = False
            if same:    # else the holder removed it between our open and flock: take the new one
                os.ftruncate(fd, 0)
                os.write(fd, f"{os.getpid()}\n".encode())
                self._lock_fd = fd
                return
            os.close(fd)

    def _remove_leftovers(self) -> None:
        """Staging and old directories of runs that were killed (the lock is ours now)."""
        for entry in os.listdir(self._parent):
            if entry.startswith((self._prefix + _STAGING, self._prefix + _OLD)):
                shutil.rmtree(self._parent / entry, ignore_errors=True)

    @property
    def path(self) -> Path:
        """The staging directory the run writes into."""
        assert self.staging is not None
        return self.staging

    def __enter__(self) -> Self:
        self._make_parents()
        try:
            self._lock()
            self._remove_leftovers()
            staging = Path(tempfile.mkdtemp(prefix=self._prefix + _STAGING, dir=self._parent))
            umask = os.umask(0)
            os.umask(umask)
            staging.chmod(0o777 & ~umask)
            self.staging = staging
        except BaseException:
            self._release()
            raise
        return self

    def commit(self) -> None:
        """Move the staging directory into place as DIR (the previous DIR, if any, goes whole)."""
        assert self.staging is not None and not self.committed
        if os.path.lexists(self.out_dir) and _exchange(self.staging, self.out_dir):
            shutil.rmtree(self.staging, ignore_errors=True)
        else:
            old = None
            if os.path.lexists(self.out_dir):
                old = Path(tempfile.mkdtemp(prefix=self._prefix + _OLD, dir=self._parent))
                os.rename(self.out_dir, old / "dir")
            os.rename(self.staging, self.out_dir)
            if old is not None:
                shutil.rmtree(old, ignore_errors=True)
        self.committed = True
        self._made_parents.clear()

    def _release(self) -> None:
        if self._lock_fd is not None:
            try:
                os.unlink(self._lock_path)   # while still holding it: see _lock's inode check
            except FileNotFoundError:
                pass
            os.close(self._lock_fd)
            self._lock_fd = None
        for p in reversed(self._made_parents):   # nothing was written: take back what we made
            try:
                p.rmdir()
            except OSError:
                break
        self._made_parents.clear()

    def __exit__(self, exc_type: type[BaseException] | None, exc: BaseException | None,
                 tb: TracebackType | None) -> None:
        if self.staging is not None and not self.committed:
            shutil.rmtree(self.staging, ignore_errors=True)
        self._release()
