# SPDX-License-Identifier: MIT
"""Reading and writing the user's files: one-line errors, and writes that are all or nothing.

`read_text` reads a UTF-8 text file (a missing, unreadable or binary file is bad input, not a
traceback). `write_files` writes a set of files into one folder through a temporary folder beside
it: either every file is written or none is, no temporary file stays behind, and an existing file
with other contents is kept unless `force` is given.
"""

from __future__ import annotations

import contextlib
import os
from collections.abc import Mapping
from pathlib import Path

from lingua_pddl.errors import CapabilityError


def read_text(path: Path, what: str = "file") -> str:
    """The text of a UTF-8 file.

    Raises:
        CapabilityError: when the file is missing, unreadable, a folder, or not UTF-8 text.
    """
    try:
        data = path.read_bytes()
    except IsADirectoryError:
        raise CapabilityError(f"cannot read {what}: it is a folder", source=str(path),
                              fix="give a file") from None
    except OSError as e:
        raise CapabilityError(f"cannot read {what}: {e.strerror or e}", source=str(path),
                              fix="check the path") from None
    try:
        text = data.decode("utf-8-sig")
    except UnicodeDecodeError as e:
        line = data[:e.start].count(b"\n") + 1
        raise CapabilityError(f"line {line}: {what} is not UTF-8 text (byte "
                              f"0x{data[e.start]:02x})", source=str(path),
                              fix="save it as UTF-8 text") from None
    if "\x00" in text:
        raise CapabilityError(f"{what} is binary, not text (it holds NUL bytes)",
                              source=str(path), fix="give a text file") from None
    return text


def write_files(folder: Path, files: Mapping[str, str], *, force: bool = False) -> None:
    """Write `files` (name → text) into `folder`, all or nothing.

    Raises:
        CapabilityError: when an existing file has other contents and `force` is not given
            (nothing is written), or when the folder cannot be written.
    """
    import shutil
    import tempfile

    changed = [name for name, text in files.items() if _differs(folder / name, text)]
    if not force:
        clashing = [name for name in changed if (folder / name).exists()]
        if clashing:
            verb = "exists" if len(clashing) == 1 else "exist"
            raise CapabilityError(f"{', '.join(clashing)} already {verb} with other contents",
                                  source=str(folder),
                                  fix="give --force to replace them, or choose another folder")
    if not changed:
        return
    try:
        folder.mkdir(parents=True, exist_ok=True)
        staging = Path(tempfile.mkdtemp(prefix=".lingua-", dir=folder))
    except OSError as e:
        raise CapabilityError(f"cannot write: {e.strerror or e}", source=str(folder),
                              fix="choose a writable folder") from None
    try:
        for name in changed:
            (staging / name).write_text(files[name], encoding="utf-8")
        # Every file is written before any is replaced: a full disk or a read-only folder
        # fails above, and renames within one folder do not need space.
        for name in changed:
            os.replace(staging / name, folder / name)
    except OSError as e:
        raise CapabilityError(f"cannot write: {e.strerror or e}", source=str(folder),
                              fix="choose a writable folder") from None
    finally:
        with contextlib.suppress(OSError):
            shutil.rmtree(staging)


def _differs(path: Path, text: str) -> bool:
    try:
        return path.read_text(encoding="utf-8") != text
    except (OSError, UnicodeDecodeError):
        return True
