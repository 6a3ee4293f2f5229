"""Live text: a visible line kept as its message id and arguments, not as the rendered string.

Status lines, the task editors' log and the connection light's text are written while the
engineer works; a language switch must show them in the new language (issue 13 §7), so their
owners keep a `Msg` and render it through Qt's translator each time::

    msg = Msg("AppController", QT_TRANSLATE_NOOP("AppController", "Socket error: {why}"), why=text)
    label.setText(msg.render())        # again on Language.changed

``QT_TRANSLATE_NOOP`` marks the source for lupdate; the context is the one the catalogue holds
the text under (a class's ``self.tr`` files its strings under the class name). An argument may be
a plain value, another `Msg`, or a callable with no arguments that returns the text in the
current language (a command's name: ``lambda: cmd.name(i18n.lang())``); ``Msg.plain(text)`` is a
line that has no translation (a file path, a message a library wrote).
"""

from __future__ import annotations

from typing import Any

from PySide6.QtCore import QCoreApplication


def _value(v: Any) -> Any:
    if isinstance(v, Msg):
        return v.render()
    if callable(v):
        return v()
    return v


class Msg:
    """One line of live text: `context` and `source` (the catalogue's message id) and the
    `str.format` arguments it is rendered with."""

    __slots__ = ("context", "source", "args")

    def __init__(self, context: str | None, source: str, /, **args: Any) -> None:
        self.context, self.source, self.args = context, source, args

    @classmethod
    def plain(cls, text: str) -> Msg:
        """A line shown as it is in every language (no catalogue entry)."""
        return cls(None, "{text}", text=text)

    def render(self) -> str:
        if self.context is None:
            text = self.source
        else:
            text = QCoreApplication.translate(self.context, self.source)
            if text == self.source and self.context:  # plain functions' tr("…") are filed under ""
                text = QCoreApplication.translate("", self.source)
        if not self.args:
            return text
        try:
            return text.format(**{k: _value(v) for k, v in self.args.items()})
        except (KeyError, IndexError, ValueError):  # a bad translation never loses the line
            return self.source.format(**{k: _value(v) for k, v in self.args.items()})

    def __str__(self) -> str:
        return self.render()

    def __repr__(self) -> str:
        return f"Msg({self.context!r}, {self.source!r}, **{self.args!r})"


def render(text: Msg | str | None) -> str:
    """A `Msg` rendered now; a plain string (or None → "") as it is."""
    if text is None:
        return ""
    return text.render() if isinstance(text, Msg) else str(text)


def concat(*parts: Msg | str) -> Msg:
    """Several pieces rendered one after the other (a prefix and a translated message)."""
    names = {f"p{i}": p for i, p in enumerate(parts)}
    return Msg(None, "".join("{" + k + "}" for k in names), **names)
