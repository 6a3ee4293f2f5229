"""Traffic resources (0x70/0x71): with traffic control on, the vehicle asks for each path
before driving it and waits until the dispatcher grants it."""

from __future__ import annotations

MAX_PATHS = 16


class TrafficGate:
    def __init__(self) -> None:
        #: (path id, path end point id) the vehicle waits for, oldest first
        self.requested: list[tuple[int, int]] = []
        self.granted: set[tuple[int, int]] = set()
        #: grant everything without asking (runtime control "traffic auto")
        self.auto_grant = False

    def admit(self, path_id: int, end_id: int) -> bool:
        """May the vehicle enter this path now? If not, it is put on the request list."""
        key = (path_id, end_id)
        if self.auto_grant or key in self.granted:
            self.granted.discard(key)
            if key in self.requested:
                self.requested.remove(key)
            return True
        if key not in self.requested:
            self.requested.append(key)
        return False

    @property
    def waiting(self) -> bool:
        return bool(self.requested)

    def pending(self) -> list[tuple[int, int]]:
        return self.requested[:MAX_PATHS]

    def result(self, ok: bool, paths: list[tuple[int, int]]) -> None:
        """0x71: the dispatcher's answer for `paths`; a failure leaves them requested."""
        if ok:
            self.granted.update(paths)

    def clear(self) -> None:
        self.requested.clear()
        self.granted.clear()
