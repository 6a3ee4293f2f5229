"""Live text: a visible line kept as its message id and arguments, not as the rendered string.

Status lines, the task editors' log and the connection light's text are written while the
engineer works; a language switch must show them in the new language (issue 13 §7), so their
owners keep a `Msg` and render it through Qt's translator each time::

    msg = Msg("AppController", QT_TRANSLATE_NOOP("AppController", "Socket error: {why}"), why=text)
    label.setText(msg.render())        # again on Language.changed

``QT_TRANSLATE_NOOP`` marks the source for lupdate; the context is the one the catalogue holds
the text under (a class's ``self.tr`` files its strings under the class name). An argument may be
a plain value, another `Msg` or a core `Text`, or a callable that returns the text in a language:
given the language code (``kind.label``) or nothing (``lambda: cmd.name(i18n.lang())``);
``Msg.plain(text)`` is a line that has no translation (a file path, a message a library wrote).

`Msg` is the core's `kctool.protocol.text.Text` (the Qt-free record task checks, encoder errors,
checklist and relay messages are kept as) with Qt's translator: one rendering rule for both.
`render(x)` shows either kind, or a plain string, in the current language.
"""

from __future__ import annotations

from typing import Any

from PySide6.QtCore import QCoreApplication

from kctool.protocol.text import Text, text_of
from kctool.ui import i18n

__all__ = ["Msg", "Text", "concat", "qt_translate", "render", "text_of"]


def qt_translate(context: str, source: str) -> str:
    """`source` in the current language from the installed catalogues."""
    text = QCoreApplication.translate(context, source)
    if text == source and context:  # plain functions' tr("…") are filed under ""
        text = QCoreApplication.translate("", source)
    return text


class Msg(Text):
    """One line of live text: `context` and `source` (the catalogue's message id) and the
    `str.format` arguments it is rendered with; ``str()`` is the current language."""

    __slots__ = ()

    def render(self, translate=None, lang: str | None = None) -> str:
        return super().render(translate or qt_translate, lang or i18n.lang())

    def __str__(self) -> str:
        return self.render()


def render(text: Text | str | None) -> str:
    """A `Msg` or core `Text` rendered now in the current language; a plain string (or None → "")
    as it is."""
    if text is None:
        return ""
    if isinstance(text, Text):
        return text.render(qt_translate, i18n.lang())
    return str(text)


def concat(*parts: Any) -> Msg:
    """Several pieces rendered one after the other (a prefix and a translated message)."""
    names = {f"p{i}": p for i, p in enumerate(parts)}
    return Msg(None, "".join("{" + k + "}" for k in names), **names)
