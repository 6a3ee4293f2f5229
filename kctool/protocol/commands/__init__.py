"""Command declarations, a module per service group; `ALL` is every command in spec order."""

from kctool.protocol.commands import dispatch, laser, magnetic, qr, traffic, variables

ALL = [*variables.COMMANDS, *laser.COMMANDS, *qr.COMMANDS, *magnetic.COMMANDS, *dispatch.COMMANDS,
       *traffic.COMMANDS]
