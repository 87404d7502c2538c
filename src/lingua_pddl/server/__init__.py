# SPDX-License-Identifier: MIT
"""`lingua-plan serve`: one robot's session over HTTP, with a live dashboard (see README.md).

Needs the `web` extra (FastAPI and uvicorn). Nothing here is imported by the rest of the
package: the command line loads `server.command` only for `serve`.
"""
