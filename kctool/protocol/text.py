"""Messages of the Qt-free core that the GUI shows in the user's language.

A `Text` is a sentence kept as its catalogue entry — a translation `context`, the English
`source` with ``{placeholders}`` and the arguments — not as a rendered string. Its ``str()`` is
the English text, so the CLI, logs and exceptions read as before; the GUI renders the same record
through Qt's translator (`kctool.ui.live_text.Msg` is a `Text` that does so), and again after a
language switch::

    raise LocalProtocolError(Text(CTX, QT_TRANSLATE_NOOP(CTX, "{path}: {value!r} is out of range {range}"),
                                  path=path, value=v, range="0..65535"), field=path)

One rendering rule, `Text.render(translate)`: look the source up (``translate(context, source)``),
then ``str.format`` it with the arguments (named, or positional for ``{0}`` placeholders), each argument a plain value, another `Text` (rendered
with the same `translate`), or a callable taking the language code (a command's name:
``kind.label``; one taking no argument is called bare). A translation whose placeholders do not match its source never loses the line:
the English is shown instead.

``QT_TRANSLATE_NOOP`` here is the identity, named as Qt names its marker so that
``pyside6-lupdate`` extracts the source (tools/update_translations.py scans the core modules that
hold such messages); the core never imports Qt.
"""

from __future__ import annotations

import inspect
from collections.abc import Callable
from typing import Any

#: (context, source) → the text in the current language; None: the English source
Translate = Callable[[str, str], str]


def QT_TRANSLATE_NOOP(context: str, source: str) -> str:  # noqa: N802 - the name lupdate looks for
    """Mark `source` for the catalogue under `context`; returns it unchanged."""
    return source


def _english(_context: str, source: str) -> str:
    return source


class Text:
    """One message: `context` and `source` (its catalogue entry, None context: not translated)
    and the `str.format` arguments it is rendered with. Immutable by convention; hashable and
    comparable by what it says in English."""

    __slots__ = ("context", "source", "args", "pos")

    def __init__(self, context: str | None, source: str, /, *pos: Any, **args: Any) -> None:
        """`pos`: arguments of ``{0}``, ``{1}`` placeholders (catalogue entries written so),
        `args` those of named ones; either kind of value as described above."""
        self.context, self.source, self.args, self.pos = context, source, args, pos

    @classmethod
    def plain(cls, text: Any) -> Text:
        """A text shown as it is in every language (a file path, a library's message)."""
        return text if isinstance(text, Text) else cls(None, "{text}", text=str(text))

    @classmethod
    def join(cls, sep: str, parts: list[Any] | tuple[Any, ...]) -> Text:
        """`parts` (texts or plain values) rendered one after the other, `sep` between them."""
        names = {f"p{i}": part for i, part in enumerate(parts)}
        sep = sep.replace("{", "{{").replace("}", "}}")
        return cls(None, sep.join("{" + k + "}" for k in names), **names)

    def render(self, translate: Translate | None = None, lang: str = "en") -> str:
        """The text in the language `translate` looks up (English without one); `lang` is what
        callable arguments are given."""
        tr = translate or _english
        text = self.source if self.context is None else tr(self.context, self.source)
        if not self.args and not self.pos:
            return text
        values = {k: _value(v, tr, lang) for k, v in self.args.items()}
        pos = [_value(v, tr, lang) for v in self.pos]
        try:
            return text.format(*pos, **values)
        except (KeyError, IndexError, ValueError, AttributeError):  # a bad translation never loses the line
            return self.source.format(*pos, **values)

    def __str__(self) -> str:
        return self.render()

    def __repr__(self) -> str:
        pos = "".join(f", {v!r}" for v in self.pos)
        return f"{type(self).__name__}({self.context!r}, {self.source!r}{pos}, **{self.args!r})"

    def __eq__(self, other: object) -> bool:
        if isinstance(other, Text):
            return Text.render(self) == Text.render(other)
        return NotImplemented

    def __hash__(self) -> int:
        return hash(Text.render(self))



class WithText:
    """For a frozen dataclass that declares a ``text: Text`` field (a finding, a file problem):
    a plain string given for it is kept as `Text.plain`, and `message` is its English."""

    __slots__ = ()
    text: Text

    def __post_init__(self) -> None:
        if not isinstance(self.text, Text):
            object.__setattr__(self, "text", Text.plain(self.text))

    @property
    def message(self) -> str:
        return str(self.text)

def _value(v: Any, tr: Translate, lang: str) -> Any:
    if isinstance(v, Text):
        return v.render(tr, lang)
    if callable(v):
        return v(lang) if _takes_lang(v) else v()
    return v


def _takes_lang(fn: Callable[..., Any]) -> bool:
    """`fn` accepts one positional argument (the language code); a lambda without any is called bare."""
    try:
        sig = inspect.signature(fn)
    except (TypeError, ValueError):  # a builtin without a signature: give it the language
        return True
    return any(p.kind in (p.POSITIONAL_ONLY, p.POSITIONAL_OR_KEYWORD, p.VAR_POSITIONAL)
               for p in sig.parameters.values())


def text_of(x: Any) -> Text:
    """The `Text` an exception (or a message) carries: a kctool error raised with a `Text` keeps
    it as its first argument; anything else is shown as its English string."""
    if isinstance(x, Text):
        return x
    if isinstance(x, BaseException) and x.args and isinstance(x.args[0], Text):
        return x.args[0]
    return Text.plain(str(x))
