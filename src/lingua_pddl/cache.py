# SPDX-License-Identifier: MIT
"""The domain cache: checked domains kept between runs, found by a hash of what they came from.

Reading a domain file (importing the YAML parser and pydantic, validating it, the domain's
own checks) is a large part of a cold `lingua-plan`, and gives the same domain every time the
file is the same. A domain that loaded without error is pickled under the user's cache folder,
named by a hash of

- the text of its file (and of the problem file that came with it),
- the size and modification time of every module of this package,
- Python's, pydantic's and PyYAML's versions,

so an edited file, an edited or upgraded package never finds an older entry. A file that fails
to load is never kept: it is read, and its error reported, every time.

The cache is best effort: an unwritable folder, a missing, corrupted, foreign or unsafe entry
(not the user's own, or writable by others) is a miss, and the caller reads the file as if there
were no cache. Set LINGUA_PDDL_CACHE_DIR to choose the folder, or to the empty string for none.
"""

from __future__ import annotations

import contextlib
import hashlib
import logging
import os
import pickle
import stat
import sys
from pathlib import Path

from lingua_pddl.domain import Domain
from lingua_pddl.world import World

logger = logging.getLogger(__name__)

CACHE_ENV = "LINGUA_PDDL_CACHE_DIR"
# Bumped when what an entry holds changes.
FORMAT = 2
# Entries kept, and their bytes in all; past either, the oldest go when one is written (an
# entry of a 20,000-capability domain is tens of MB).
MAX_ENTRIES = 200
MAX_BYTES = 256 * 2**20

# The hash of the package's code, computed once per process ("" until then).
_code_hash = ""


def default_cache_dir() -> Path | None:
    """The cache folder, or None for no cache.

    $LINGUA_PDDL_CACHE_DIR (the empty string: no cache), else $XDG_CACHE_HOME/lingua-pddl, else
    ~/.cache/lingua-pddl.
    """
    chosen = os.environ.get(CACHE_ENV)
    if chosen is not None:
        return Path(chosen) if chosen else None
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return Path(base) / "lingua-pddl"


def _code() -> str:
    """A hash of the package's code; "" when a module's source cannot be read (no caching)."""
    global _code_hash
    if not _code_hash:
        digest = hashlib.sha256(f"{FORMAT}\0{sys.version}\0".encode())
        try:
            for name, size, mtime in _sources(os.path.dirname(__file__)):
                digest.update(f"{name}\0{size}\0{mtime}\0".encode())
            # What checked the entries: pydantic (which pins its pydantic-core) and PyYAML.
            digest.update(_version_line("pydantic", "version.py", "VERSION").encode())
            digest.update(_version_line("yaml", "__init__.py", "__version__").encode())
        except OSError:
            return ""
        _code_hash = digest.hexdigest()
    return _code_hash


def _sources(folder: str, prefix: str = "") -> list[tuple[str, int, int]]:
    """(path, size, modification time in ns) of every .py file under `folder`, sorted.

    An edited, replaced or upgraded module changes its size or time, so the key changes;
    reading the files instead cost more than the rest of the key.
    """
    out: list[tuple[str, int, int]] = []
    with os.scandir(folder) as entries:
        for entry in entries:
            if entry.is_dir(follow_symlinks=False) and entry.name != "__pycache__":
                out += _sources(entry.path, f"{prefix}{entry.name}/")
            elif entry.name.endswith(".py"):
                info = entry.stat()
                out.append((prefix + entry.name, info.st_size, info.st_mtime_ns))
    return sorted(out)


def _version_line(package: str, module: str, name: str) -> str:
    """The line of `package`'s `module` file that sets its version `name`.

    Read without importing the package (which is what the cache saves); the file's start
    when no line sets it.
    """
    import importlib.util

    spec = importlib.util.find_spec(package)
    if spec is None or spec.origin is None:
        return f"no {package}"
    text = (Path(spec.origin).parent / module).read_text(encoding="utf-8", errors="replace")
    return next((line for line in text.splitlines() if line.startswith(name)), text[:4096])


def cache_key(kind: str, *texts: str | None) -> str | None:
    """The entry name for a domain read as `kind` ("yaml", "json", "pddl") from `texts`.

    None when the code cannot be hashed: then nothing is cached.
    """
    code = _code()
    if not code:
        return None
    digest = hashlib.sha256(f"{code}\0{kind}\0".encode())
    for text in texts:
        digest.update(b"\1" if text is None else b"\2" + text.encode("utf-8", "surrogatepass"))
        digest.update(b"\0")
    return digest.hexdigest()


def read_entry(folder: Path, key: str) -> tuple[Domain, World | None] | None:
    """The domain and world kept under `key`; None (a miss) for all but a sound entry of ours."""
    path = folder / f"{key}.pickle"
    try:
        fd = os.open(path, os.O_RDONLY | getattr(os, "O_NOFOLLOW", 0))
    except OSError:
        return None
    try:
        with os.fdopen(fd, "rb") as f:
            if not _is_private(os.fstat(f.fileno())):
                logger.debug("domain cache: %s is not the user's own; ignored", path)
                return None
            data = f.read()
    except OSError:
        return None
    try:
        entry = pickle.loads(data)
    except Exception:  # a corrupted or foreign file: whatever unpickling raises, it is a miss
        logger.debug("domain cache: %s is unreadable; ignored", path)
        return None
    if not (isinstance(entry, tuple) and len(entry) == 4 and entry[0] == FORMAT
            and entry[1] == key and isinstance(entry[2], Domain)
            and (entry[3] is None or isinstance(entry[3], World))):
        logger.debug("domain cache: %s holds something else; ignored", path)
        return None
    logger.debug("domain cache: hit %s", path)
    return entry[2], entry[3]


def write_entry(folder: Path, key: str, domain: Domain, world: World | None) -> None:
    """Keep a checked domain and its world under `key`.

    A folder that cannot be written, or values that do not come back equal from pickling, leave
    the cache as it was.
    """
    try:
        data = pickle.dumps((FORMAT, key, domain, world), protocol=pickle.HIGHEST_PROTOCOL)
        back = pickle.loads(data)
    except Exception:  # whatever a value's pickling raises, the domain is just not kept
        logger.debug("domain cache: %s does not pickle; not kept", domain.name)
        return
    if back[2] != domain or back[3] != world:  # e.g. a NaN somewhere: never risk a change
        logger.debug("domain cache: %s does not come back equal; not kept", domain.name)
        return
    import tempfile

    try:
        folder.mkdir(mode=0o700, parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(prefix=".tmp-", suffix=".pickle", dir=folder)
        try:
            with os.fdopen(fd, "wb") as f:
                f.write(data)
            os.replace(tmp, folder / f"{key}.pickle")
        except BaseException:
            with contextlib.suppress(OSError):
                os.unlink(tmp)
            raise
        _prune(folder)
    except OSError as e:
        logger.debug("domain cache: cannot write in %s (%s)", folder, e)


def _is_private(info: os.stat_result) -> bool:
    """True for a regular file of this user's that nobody else can write."""
    getuid = getattr(os, "getuid", None)
    if not stat.S_ISREG(info.st_mode):
        return False
    if getuid is None:  # Windows: no owner bits to check
        return True
    return bool(info.st_uid == getuid() and not info.st_mode & 0o022)


def _prune(folder: Path) -> None:
    """Remove the oldest entries past MAX_ENTRIES or MAX_BYTES in all."""
    entries = [e for e in os.scandir(folder) if e.name.endswith(".pickle")
               and not e.name.startswith(".")]
    sizes = {e.path: e.stat().st_size for e in entries}
    total = sum(sizes.values())
    if len(entries) <= MAX_ENTRIES and total <= MAX_BYTES:
        return
    entries.sort(key=lambda e: e.stat().st_mtime_ns)
    for count, entry in enumerate(entries):
        if len(entries) - count <= MAX_ENTRIES and total <= MAX_BYTES:
            break
        with contextlib.suppress(OSError):
            os.unlink(entry.path)
        total -= sizes[entry.path]
