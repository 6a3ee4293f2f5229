"""Protocol labels in the user's language: the one accessor. No Qt.

The declarations keep the spec's Chinese and our English side by side (``zh``/``en`` on every
field, choice, command and service group). Everything that shows one of them asks here::

    labels.text(zh, en, lang)        # "en": the English; "zh": the Chinese; other: a catalogue
    labels.label(meta_or_choice_or_command, lang)

English is the source text. For any other language the installed translator is asked first
(the GUI installs Qt's: context ``"protocol"``, source the English, disambiguation the Chinese,
so a catalogue can tell two fields apart that share an English name); where it knows nothing,
Chinese falls back to the declaration and other languages to English. The protocol strings reach
the catalogues the way UI strings do: `catalogue_ts` writes them as a Qt ``.ts`` file
(``kctool/resources/i18n/kctool_protocol_zh_CN.ts`` is generated from the declarations with
``python -m kctool.protocol.labels``), so adding a language is adding a catalogue file.
"""

from __future__ import annotations

import html
from collections.abc import Callable, Iterator
from typing import Any, Protocol

#: the context protocol strings have in a Qt catalogue
CONTEXT = "protocol"
SOURCE_LANGUAGE = "en"
#: the language the declarations carry beside the English
DECLARED_LANGUAGE = "zh"

#: (english, chinese) -> the translation for the current language, or None / the English
Translator = Callable[[str, str], "str | None"]
_translator: Translator | None = None


class Labelled(Protocol):
    zh: str
    en: str


def set_translator(fn: Translator | None) -> Translator | None:
    """Install the catalogue lookup (the GUI's Qt translator); returns the previous one."""
    global _translator
    old, _translator = _translator, fn
    return old


def text(zh: str, en: str, lang: str | None = SOURCE_LANGUAGE) -> str:
    """The label for `lang` of a declaration's Chinese/English pair."""
    if not lang or lang == SOURCE_LANGUAGE:
        return en
    if _translator is not None and en:
        got = _translator(en, zh)
        if got and got != en:
            return got
    if lang == DECLARED_LANGUAGE:
        return zh or en
    return en


def label(obj: Labelled, lang: str | None = SOURCE_LANGUAGE) -> str:
    return text(obj.zh, obj.en, lang)


# Fixed phrases the protocol layer composes labels with (also in the catalogue).
UNDEFINED = ("未定义", "undefined")
UNDEFINED_EXEC = ("未定义的执行码", "undefined execution code")
EVENT_OF_KIND = ("{kind}事件 0x{code}", "{kind} event 0x{code}")
PHRASES = (UNDEFINED, UNDEFINED_EXEC, EVENT_OF_KIND)


def phrase(pair: tuple[str, str], lang: str | None = SOURCE_LANGUAGE, **values: Any) -> str:
    return text(*pair, lang).format(**values)


# -- the catalogue ------------------------------------------------------------------------------

def strings(registry: Any = None) -> list[tuple[str, str]]:
    """Every (english, chinese) pair the protocol shows, once each, in a stable order."""
    if registry is None:
        from kctool.protocol.codec import REGISTRY as registry  # noqa: N811
    from kctool.protocol import types as T
    from kctool.protocol.events import EVENT_CODES, EVENT_RANGES
    from kctool.protocol.header import EXEC_CODES, Header
    from kctool.protocol.registry import ServiceGroup

    seen: dict[tuple[str, str], None] = {}

    def add(zh: str, en: str) -> None:
        if en:
            seen.setdefault((en, zh), None)

    def walk(layout: Any, done: set[int]) -> None:
        if layout is None or id(layout) in done:
            return
        done.add(id(layout))
        for sc in getattr(layout, "subcons", ()):
            meta = getattr(sc, "meta", None)
            if meta is not None:
                add(meta.zh, meta.en)
                add(meta.help_zh, meta.help_en)
                for c in meta.choices:
                    add(c.zh, c.en)
            for inner in _inner_layouts(sc, T):
                walk(inner, done)
            for bf in getattr(getattr(sc, "subcon", None), "fields", ()) or ():
                if hasattr(bf, "meta"):
                    add(bf.meta.zh, bf.meta.en)
                    for c in bf.meta.choices:
                        add(c.zh, c.en)

    done: set[int] = set()
    for g in ServiceGroup:
        add(g.zh, g.en)
    walk(Header, done)
    for c in EXEC_CODES:
        add(c.zh, c.en)
    for c in EVENT_CODES:
        add(c.zh, c.en)
    for _lo, _hi, zh, en in EVENT_RANGES:
        add(zh, en)
    for zh, en in PHRASES:
        add(zh, en)
    for cmd in registry:
        add(cmd.zh, cmd.en)
        add(cmd.help_zh, cmd.help_en)
        walk(cmd.request, done)
        walk(cmd.reply, done)
    return list(seen)


def _inner_layouts(sc: Any, T: Any) -> Iterator[Any]:  # noqa: N803
    import construct as cs

    stack = [getattr(sc, "subcon", sc)]
    while stack:
        c = stack.pop()
        if isinstance(c, cs.Struct):
            yield c
        elif isinstance(c, T.Table):
            stack.append(c.element)
        elif isinstance(c, T.Variant):
            stack.extend(c.cases.values())
            stack.append(c.default)
        elif isinstance(c, cs.Subconstruct):
            stack.append(c.subcon)


def catalogue_ts(language: str, translations: dict[tuple[str, str], str] | None = None) -> str:
    """A Qt ``.ts`` catalogue of the protocol strings for `language` ("zh_CN", "de" …).

    Each message: source the English, comment the Chinese (the disambiguation the accessor
    passes). `translations` maps (english, chinese) to the text for `language`; for a Chinese
    catalogue the declarations' Chinese is used; other messages are left "unfinished".
    """
    chinese = language.lower().startswith("zh")
    out = ['<?xml version="1.0" encoding="utf-8"?>', "<!DOCTYPE TS>",
           f'<TS version="2.1" language="{html.escape(language)}">', "<context>",
           f"    <name>{CONTEXT}</name>"]
    for en, zh in strings():
        tr = (translations or {}).get((en, zh)) or (zh if chinese else "")
        out += ["    <message>", f"        <source>{html.escape(en, quote=False)}</source>",
                f"        <comment>{html.escape(zh, quote=False)}</comment>",
                (f"        <translation>{html.escape(tr, quote=False)}</translation>" if tr
                 else '        <translation type="unfinished"></translation>'),
                "    </message>"]
    out += ["</context>", "</TS>", ""]
    return "\n".join(out)


def main(argv: list[str] | None = None) -> int:
    """``python -m kctool.protocol.labels [LANG] [OUT.ts]``: write the protocol catalogue."""
    import sys
    from pathlib import Path

    args = sys.argv[1:] if argv is None else argv
    language = args[0] if args else "zh_CN"
    from kctool.resources import resource_path

    out = Path(args[1]) if len(args) > 1 else resource_path("i18n", f"kctool_protocol_{language}.ts")
    from kctool.fileio import atomic_write_text

    atomic_write_text(out, catalogue_ts(language))
    print(f"{out}: {len(strings())} protocol strings")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
