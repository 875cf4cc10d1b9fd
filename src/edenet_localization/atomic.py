"""Outputs that appear at their path complete or not at all, for every Python writer of
the package (the C++ side's edenet::AtomicPath): the bytes go to a private temporary beside
the target (same file system, so the rename is atomic), which is synced and renamed over
the target when the block ends; an exception removes it and leaves the target untouched."""
import contextlib
import os
import tempfile


@contextlib.contextmanager
def atomic_path(path, suffix=""):
    """A temporary path beside `path` for a writer that opens files by name (`suffix` for
    writers that pick the format from it: .png, .npz); renamed over `path` at the end."""
    folder = os.path.dirname(os.path.abspath(path))
    fd, tmp = tempfile.mkstemp(prefix=os.path.basename(path) + ".tmp-", suffix=suffix, dir=folder)
    os.close(fd)
    mask = os.umask(0)  # mkstemp makes 0600; outputs are ordinary files
    os.umask(mask)
    os.chmod(tmp, 0o666 & ~mask)
    try:
        yield tmp
        with open(tmp, "rb") as f:
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(OSError):
            os.remove(tmp)
        raise


@contextlib.contextmanager
def atomic_open(path, mode="w", **kwargs):
    """open() of a file that appears complete at `path` when the block ends, or not at all."""
    with atomic_path(path) as tmp:
        with open(tmp, mode, **kwargs) as f:
            yield f
