# SPDX-License-Identifier: MIT
"""Which host names are this machine's loopback.

A server there needs no token, and answers only requests whose Host is one of them.
"""

from __future__ import annotations

import ipaddress


def is_loopback(host: str) -> bool:
    """True for localhost, 127.0.0.1 and the rest of the loopback range, ::1."""
    if host == "localhost":
        return True
    try:
        return ipaddress.ip_address(host.strip("[]")).is_loopback
    except ValueError:
        return False
