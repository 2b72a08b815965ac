"""Output folders that are never half-written, mixed or clobbered.

The rule: a run writes everything into a fresh temporary folder beside the target
(``.NAME.partial-*``) and, when it has written all it will write (finished or stopped by a
signal), replaces the target with it. A run that fails leaves the target exactly as it was
(an earlier run's results stay intact and unmixed) and removes its temporary folder. The
replacement is two renames (old target aside, new folder in place) followed by deleting the
old one, so a reader sees either the old results or the new ones.

A lock (``fcntl.flock`` on ``.NAME.lock`` beside the target, which exists only while a run
writes; the kernel releases it if the process dies) makes a second run into the same target
refuse at once. The temporary folder of a run that was killed (``SIGKILL``, a power cut) is
removed by the next run into the same target, which holds the lock, so no other run is writing
it; it is kept while the target does not exist (a run killed between the two renames leaves
its complete results there).

Everything is checked before any work starts: the target is a folder or does not exist yet,
its parent can be created and written.
"""

from __future__ import annotations

import fcntl
import os
import re
import shutil
import tempfile
from collections.abc import Iterator
from contextlib import contextmanager, suppress
from pathlib import Path

from sumo_net.errors import InputError


def check_target(out: Path) -> Path:
    """The resolved target folder, or one clear error naming it."""
    out = Path(out)
    if out.exists() and not out.is_dir():
        raise InputError(f"{out}: exists and is not a folder (expected an output folder)")
    parent = out.resolve().parent
    for p in [parent, *parent.parents]:
        if p.exists():
            if not p.is_dir():
                raise InputError(f"{out}: {p} is a file, not a folder")
            break
    try:
        parent.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise InputError(f"{out}: cannot create the folder ({exc.strerror})") from None
    if not os.access(parent, os.W_OK | os.X_OK):
        raise InputError(f"{out}: {parent} is not writable")
    return out.resolve()


@contextmanager
def output_folder(out: Path) -> Iterator[Path]:
    """A fresh folder to write a run's outputs into; on normal exit it replaces ``out``.

    Raises
    ------
    InputError
        The target is unusable, or another run holds its lock.
    """
    target = check_target(out)
    with _locked(target.parent / f".{target.name}.lock", out):
        if target.is_dir():
            _remove_stale(target)
        tmp = Path(tempfile.mkdtemp(prefix=f".{target.name}.partial-", dir=target.parent))
        os.chmod(tmp, 0o777 & ~_umask())
        try:
            yield tmp
        except BaseException:
            shutil.rmtree(tmp, ignore_errors=True)
            raise
        _replace_folder(tmp, target)


#: The random part of a name ``tempfile.mkdtemp`` makes.
_TEMP_NAME = re.compile(r"[a-z0-9_]{8}")


def _remove_stale(target: Path) -> None:
    """Remove the temporary folders killed runs left beside ``target`` (call with its lock)."""
    prefix = f".{target.name}.partial-"
    for name in os.listdir(target.parent):
        stale = target.parent / name
        # the prefix and mkdtemp's 8 random characters exactly: the folders of another target
        # whose name begins like this one's (``o.partial-x`` beside ``o``) are not ours
        if (name.startswith(prefix) and _TEMP_NAME.fullmatch(name[len(prefix):])
                and stale.is_dir() and not stale.is_symlink()):
            shutil.rmtree(stale, ignore_errors=True)


@contextmanager
def _locked(path: Path, out: Path) -> Iterator[None]:
    """Hold an exclusive lock on ``path`` (created, and removed again on release).

    A process that opened the file just before its holder removed it would lock a file that
    no longer has the name; after locking, the name is therefore checked to still be the
    locked file, else the lock is taken again.
    """
    while True:
        try:
            fd = os.open(path, os.O_RDWR | os.O_CREAT, 0o666)
        except OSError as exc:
            raise InputError(f"{out}: cannot create the lock file {path} ({exc.strerror})"
                             ) from None
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            os.close(fd)
            raise InputError(f"{out}: another campus-mod run is writing this folder; wait for "
                             "it or choose another --out") from None
        try:
            same = os.path.samestat(os.fstat(fd), os.stat(path))
        except FileNotFoundError:
            same = False
        if same:
            break
        os.close(fd)
    _HELD.add(fd)
    try:
        yield
    finally:
        _HELD.discard(fd)
        Path(path).unlink(missing_ok=True)
        os.close(fd)


#: Descriptors of the locks this process holds (a forked child closes its copies).
_HELD: set[int] = set()


def close_inherited_locks() -> None:
    """In a forked child: close the copies of the parent's lock descriptors.

    A lock belongs to the open file, which a fork shares: a child still alive for a moment
    after its parent was killed would otherwise hold the parent's folder locked, and a rerun
    into that folder be refused as though the killed run were still writing it. The parent's
    lock is unaffected.
    """
    for fd in _HELD:
        with suppress(OSError):
            os.close(fd)
    _HELD.clear()


def _replace_folder(new: Path, target: Path) -> None:
    old = None
    if target.exists():
        old = Path(tempfile.mkdtemp(prefix=f".{target.name}.old-", dir=target.parent))
        os.replace(target, old / target.name)
    os.replace(new, target)
    if old is not None:
        shutil.rmtree(old, ignore_errors=True)


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask
