"""Errors for map files: always one sentence naming the file, the line and the element."""

from __future__ import annotations

from kctool.errors import InputFileError, KctoolError


class MapFileError(InputFileError):
    """A `.xmap` file is unreadable, unsafe or malformed.

    ``str()`` reads ``path:line: <element>: what is wrong``; `element` is a short description
    such as ``advanced_point id=7`` (None when the problem is not tied to one element).
    """

    def __init__(
        self,
        message: str,
        *,
        path: str | None = None,
        line: int | None = None,
        element: str | None = None,
    ) -> None:
        text = f"<{element}>: {message}" if element else message
        super().__init__(text, path=path, line=line)
        self.element = element
        self.reason = message


class RouteError(KctoolError):
    """No route exists, or an endpoint of the request is not on the map.

    Kept apart from MapFileError: the file is fine, the question has no answer.
    """
