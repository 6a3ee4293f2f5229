"""PlotJuggler-style UDP JSON publisher: the plotted series' new samples to 127.0.0.1:port."""

from __future__ import annotations

from typing import Any

from PySide6.QtCore import QObject
from PySide6.QtNetwork import QHostAddress, QUdpSocket

from kctool.live import publish
from kctool.live.fields import read


class Publisher(QObject):
    """Sends one JSON datagram per sampled packet, loopback only. `port` 0 is off."""

    def __init__(self, live: Any, keys, parent: QObject | None = None) -> None:
        super().__init__(parent)
        self.live = live
        self.keys = keys  # callable → the plotted series keys
        self.port = 0
        self.sent = 0
        self._socket: QUdpSocket | None = None
        live.listeners.append(self.on_sampled)

    def set_port(self, port: int) -> None:
        self.port = max(0, min(65535, int(port)))
        if self.port and self._socket is None:
            self._socket = QUdpSocket(self)

    def on_sampled(self, packet: Any, now: float) -> None:
        if not self.port or self._socket is None or packet.command is None:
            return
        prefix = packet.command.hex + ":"
        samples = {}
        store = self.live.store
        for key in self.keys():
            if key.startswith(prefix) and key in store:
                v = read(packet.body, store.series[key].parts)
                if v is not None:
                    samples[key] = v
        if samples:
            data = publish.message(samples, now + store.wall_offset)
            self._socket.writeDatagram(data, QHostAddress(QHostAddress.SpecialAddress.LocalHost), self.port)
            self.sent += 1
