"""Every file navplan writes is written by :func:`write_atomic` (or, for a set of files that
belong together, :func:`write_all_atomic`): to a temporary file in the same folder, flushed to
the disk (fsync), then renamed over the target.

So a write that fails (a full disk, a quota, Ctrl-C) leaves the old file as it was and no
half-written one beside it; a reader never sees a torn file (the rename is atomic on one file
system); and a symlink at the target's name is replaced, never followed, so a write cannot be
led out of its folder.
"""
from __future__ import annotations

import os
import shutil
import tempfile
from contextlib import contextmanager
from pathlib import Path
from typing import BinaryIO, Callable, Iterable, Iterator, Union, cast

from .errors import NavplanError

# What a file is made of: text (UTF-8), bytes, or a function that writes into a binary file
# (torch.save, a figure's savefig).
Content = Union[str, bytes, Callable[[BinaryIO], None]]

# The mode a new file gets, as open() would give it (mkstemp's own is 0600). Read once: the
# umask can only be read by setting it.
_UMASK = os.umask(0o022)
os.umask(_UMASK)


def write_atomic(path: str | Path, content: Content, *, replace: bool = True) -> Path:
    """Write ``content`` to ``path`` atomically (see the module). ``replace=False``: refuse to
    overwrite a file that exists. A failure is a NavplanError naming the file and saying that
    nothing changed; the temporary file is removed."""
    return write_all_atomic([(path, content)], replace=replace)[0]


def write_all_atomic(files: Iterable[tuple[str | Path, Content]], *, replace: bool = True
                     ) -> list[Path]:
    """Write several files, all or none: every temporary file is written and flushed first,
    and only then are they renamed into place, so a full disk halfway leaves none of them
    changed (what `navplan show` writes: a picture without its data would mislead)."""
    staged: list[tuple[Path, str]] = []
    try:
        for path, content in files:
            path = Path(path)
            if not replace and (path.exists() or path.is_symlink()):
                raise NavplanError("the output file exists (nothing was written)", file=str(path))
            staged.append((path, _stage(path, content)))
        for path, tmp in staged:
            os.replace(tmp, path)
    except BaseException:
        for _, tmp in staged:
            _remove(tmp)
        raise
    for parent in {path.parent for path, _ in staged}:
        _sync_dir(parent)   # the renames themselves survive a power cut
    return [path for path, _ in staged]


@contextmanager
def staged_folder(out_dir: str | Path) -> Iterator[Path]:
    """A hidden temporary folder inside ``out_dir`` to write a set of files into (each with
    :func:`write_atomic`); when the block ends cleanly every file in it is renamed into
    ``out_dir``, replacing (never following) what has its name there. On an error, none is:
    the folder is removed and ``out_dir`` is as it was. An error names the file in ``out_dir``,
    not in the temporary folder."""
    out_dir = Path(out_dir)
    try:
        out_dir.mkdir(parents=True, exist_ok=True)
        stage = Path(tempfile.mkdtemp(dir=out_dir, prefix=".navplan-"))
    except OSError as e:
        raise NavplanError(f"cannot write into the folder: {e.strerror or e}",
                           file=str(out_dir)) from None
    try:
        try:
            yield stage
        except NavplanError as e:
            if e.file and Path(e.file).parent == stage:
                e.file = str(out_dir / Path(e.file).name)
            raise
        for f in sorted(stage.iterdir()):
            os.replace(f, out_dir / f.name)
        _sync_dir(out_dir)
    finally:
        shutil.rmtree(stage, ignore_errors=True)


def _stage(path: Path, content: Content) -> str:
    """A temporary file beside ``path`` holding ``content``, on the disk; its name."""
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    except OSError as e:
        raise _error(path, e) from None
    f = _Recording(os.fdopen(fd, "wb"))
    try:
        with f.raw:
            os.fchmod(fd, 0o666 & ~_UMASK)
            if isinstance(content, str):
                f.write(content.encode("utf-8"))
            elif isinstance(content, (bytes, bytearray, memoryview)):
                f.write(content)
            else:
                content(cast(BinaryIO, f))  # (a BinaryIO to the writer: _Recording is one)
            f.raw.flush()
            os.fsync(fd)
    except OSError as e:
        _remove(tmp)
        raise _error(path, e) from None
    except BaseException:
        _remove(tmp)
        if f.failed is not None:   # a writer that wraps the file's error in its own
            raise _error(path, f.failed) from None
        raise
    return tmp


class _Recording:
    """A binary file that remembers the OSError its write met: torch.save reports a full disk
    as RuntimeError("[enforce fail at inline_container.cc] unexpected pos"), which says
    nothing; the file's own error does ("No space left on device")."""

    def __init__(self, raw):
        self.raw, self.failed = raw, None

    def write(self, data):
        try:
            return self.raw.write(data)
        except OSError as e:
            self.failed = e
            raise

    def __getattr__(self, name):
        return getattr(self.raw, name)


def _error(path: Path, e: OSError) -> NavplanError:
    return NavplanError(f"cannot write: {e.strerror or e} (nothing was changed)", file=str(path))


def _remove(tmp: str) -> None:
    try:
        os.unlink(tmp)
    except OSError:
        pass


def _sync_dir(folder: Path) -> None:
    try:
        fd = os.open(folder, os.O_RDONLY)
    except OSError:
        return
    try:
        os.fsync(fd)
    except OSError:    # some file systems cannot sync a folder; the data is synced already
        pass
    finally:
        os.close(fd)



# What one input file may hold: far past any real map (a 100,000-room layout map is ~10 MB)
# or instruction file, and short of what a link to /dev/zero would make of memory.
MAX_INPUT_BYTES = 256 * 2**20


def read_bounded(f: BinaryIO, limit: int = MAX_INPUT_BYTES, what: str = "file",
                 name: str | None = None) -> bytes:
    """At most ``limit`` bytes of an open binary file, else a NavplanError saying it is too
    big (a device such as /dev/zero, a runaway pipe) before memory runs out."""
    data = f.read(limit + 1)
    if len(data) > limit:
        raise NavplanError(f"the {what} is too big: more than {limit:,} bytes", file=name)
    return data
