"""The project's own error types.

Two families, as in h11: `LocalProtocolError` means *we* were asked to build something the
protocol does not allow (a caller's mistake, e.g. an out-of-range field); `RemoteProtocolError`
means a peer or a file handed us garbage. Both carry a human sentence that names the place
(field, byte offset, file line) so that the CLI and GUI can show it without a traceback.
"""

from __future__ import annotations


class KctoolError(Exception):
    """Base of every error kctool raises on purpose; its str() is fit for a user."""


class LocalProtocolError(KctoolError):
    """We were asked to encode something the protocol forbids.

    `field` is the dotted path of the offending field (e.g. ``segments[3].speed``) when known.
    """

    def __init__(self, message: str, *, field: str | None = None) -> None:
        super().__init__(message)
        self.field = field


class RemoteProtocolError(KctoolError):
    """Bytes from the wire could not be decoded; `offset` is the byte offset in the datagram."""

    def __init__(self, message: str, *, offset: int | None = None) -> None:
        super().__init__(message)
        self.offset = offset


class InputFileError(KctoolError):
    """A file (map, preset, variable table, JSON) is unreadable; names file and line."""

    def __init__(self, message: str, *, path: str | None = None, line: int | None = None) -> None:
        where = ""
        if path is not None:
            where = f"{path}:{line}: " if line is not None else f"{path}: "
        super().__init__(where + message)
        self.path = path
        self.line = line
