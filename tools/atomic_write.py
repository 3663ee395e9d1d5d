"""Files replaced whole or not at all, by the rule shadelab's own writes follow (src/util/atomic_file.h).

write_atomic(path, fill) calls fill(f) on a temporary file beside PATH (".NAME.tmp-XXXXXXXX"), flushes
and fsyncs it, renames it over PATH and fsyncs the folder. On any failure PATH is as it was and the
temporary file is removed. A symlink's target is replaced and the link kept; the old file's mode is
kept (a new file gets 0666 less the umask); a target that is not a regular file (a device, a pipe) is
written in place. A failure raises WriteError, which names PATH.
"""
import contextlib
import os
import stat
import tempfile


class WriteError(Exception):
    def __init__(self, path, error):
        super().__init__(f"{path}: cannot write: {error.strerror or error}")
        self.path = path


def _umask():
    mask = os.umask(0)
    os.umask(mask)
    return mask


def write_atomic(path, fill):
    target = os.path.realpath(path)
    try:
        old = os.stat(target)
    except FileNotFoundError:
        old = None
    try:
        if old is not None and not stat.S_ISREG(old.st_mode):
            with open(target, "wb") as f:
                fill(f)
            return
        folder = os.path.dirname(target) or "."
        fd, temp = tempfile.mkstemp(dir=folder, prefix="." + os.path.basename(target)[:200] + ".tmp-")
        try:
            with os.fdopen(fd, "wb") as f:
                fill(f)
                f.flush()
                os.fsync(f.fileno())
            os.chmod(temp, stat.S_IMODE(old.st_mode) if old is not None else 0o666 & ~_umask())
            os.replace(temp, target)
        except BaseException:
            with contextlib.suppress(OSError):
                os.unlink(temp)
            raise
        dir_fd = os.open(folder, os.O_RDONLY | os.O_DIRECTORY)
        try:
            os.fsync(dir_fd)
        finally:
            os.close(dir_fd)
    except OSError as e:
        raise WriteError(path, e) from e


def write_text(path, text):
    write_atomic(path, lambda f: f.write(text.encode("utf-8")))
