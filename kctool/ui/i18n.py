"""Run-time language switching: one mechanism for the whole GUI.

UI strings use Qt's ``tr()``; `kctool/resources/i18n/kctool_zh_CN.ts` holds their Chinese (regenerate
with ``tools/update_translations.py``). Protocol labels (field, command and enum names) go
through the one accessor `kctool.protocol.labels`: English and the spec's Chinese are the
declarations' own, any other language comes from a catalogue, where they sit in the context
``"protocol"`` (`kctool_protocol_zh_CN.ts` is generated from the declarations:
``python -m kctool.protocol.labels``). This module installs the Qt lookup behind that accessor.

A language is a catalogue file: ``kctool_<locale>.qm`` in ``kctool/resources/i18n`` or in a
folder named by ``KCTOOL_I18N_PATH`` (or `add_catalogue_folder`) makes `<locale>` selectable;
it may hold the UI strings, the protocol strings or both (``kctool_protocol_<locale>.qm`` is
loaded beside it where present). tests/ui/test_i18n_catalogue.py adds a pseudo-language so.

`set_language("zh")` swaps the translators, then emits `Language.changed` once; every kctool
widget and model connects its ``retranslate()`` to that signal, re-reads its ``tr()`` strings and
the registry labels for `lang()`. (Qt's own LanguageChange events still reach Qt's widgets; ours
do not rely on them, because one event per installed translator would rebuild forms twice.)
"""

from __future__ import annotations

import os
from pathlib import Path

from PySide6.QtCore import QCoreApplication, QLibraryInfo, QLocale, QObject, QTranslator, Signal

from kctool.protocol import labels
from kctool.resources import resource_path

#: language code → (catalogue locale, name in the language menu); others are found as files
KNOWN = {"en": ("en", "English"), "zh": ("zh_CN", "中文（简体）")}
CATALOGUE_PREFIX, PROTOCOL_PREFIX = "kctool_", "kctool_protocol_"
_extra_folders: list[Path] = []


def add_catalogue_folder(folder: str | os.PathLike[str]) -> None:
    """Look for language catalogues in `folder` too (first)."""
    _extra_folders.insert(0, Path(folder))


def catalogue_folders() -> list[Path]:
    env = [Path(p) for p in os.environ.get("KCTOOL_I18N_PATH", "").split(os.pathsep) if p]
    return [*_extra_folders, *env, resource_path("i18n")]


def _code_of(locale: str) -> str:
    for code, (loc, _name) in KNOWN.items():
        if loc == locale:
            return code
    return locale


def available_languages() -> dict[str, str]:
    """Language code → the name its menu entry shows: English, plus one per catalogue file."""
    out = {"en": KNOWN["en"][1]}
    for folder in catalogue_folders():
        for qm in sorted(Path(folder).glob(CATALOGUE_PREFIX + "*.qm")) if Path(folder).is_dir() else ():
            locale = qm.stem[len(PROTOCOL_PREFIX if qm.stem.startswith(PROTOCOL_PREFIX) else CATALOGUE_PREFIX):]
            code = _code_of(locale)
            if code not in out:
                out[code] = KNOWN[code][1] if code in KNOWN else (QLocale(locale).nativeLanguageName() or locale)
    return out


def language_name(code: str) -> str:
    return available_languages().get(code, code)


def locale_of(code: str) -> str:
    return KNOWN[code][0] if code in KNOWN else code


def _catalogue(name: str) -> Path | None:
    for folder in catalogue_folders():
        p = Path(folder) / name
        if p.is_file():
            return p
    return None


def _protocol_translate(en: str, zh: str) -> str:
    return QCoreApplication.translate(labels.CONTEXT, en, zh or None)


def system_language() -> str:
    return "zh" if QLocale.system().language() == QLocale.Language.Chinese else "en"


class Language(QObject):
    """The current language.

    Signals:
        changed(str): the language code after a switch ("en" or "zh"), emitted after the
            LanguageChange events went out.
    """

    changed = Signal(str)

    def __init__(self) -> None:
        super().__init__()
        self._lang = "en"
        self._translators: list[QTranslator] = []

    @property
    def code(self) -> str:
        return self._lang

    def set(self, lang: str) -> None:
        if lang not in available_languages():
            lang = "en"
        app = QCoreApplication.instance()
        self._lang = lang
        for t in self._translators:
            app.removeTranslator(t)
        self._translators.clear()
        if lang != "en":
            locale = locale_of(lang)
            for name in (f"{CATALOGUE_PREFIX}{locale}.qm", f"{PROTOCOL_PREFIX}{locale}.qm"):
                path = _catalogue(name)
                ours = QTranslator(self)
                if path is not None and ours.load(str(path)):
                    self._translators.append(ours)
            qt = QTranslator(self)  # Qt's own strings (standard dialog buttons …)
            if qt.load(f"qtbase_{locale}", QLibraryInfo.path(QLibraryInfo.LibraryPath.TranslationsPath)):
                self._translators.append(qt)
            for t in self._translators:
                app.installTranslator(t)
        labels.set_translator(_protocol_translate if lang != "en" else None)
        QLocale.setDefault(QLocale(locale_of(lang)) if lang != "en"
                           else QLocale(QLocale.Language.English, QLocale.Country.UnitedStates))
        self.changed.emit(lang)


_language: Language | None = None


def language() -> Language:
    global _language
    if _language is None:
        _language = Language()
    return _language


def lang() -> str:
    """"en" or "zh": which registry labels to show."""
    return language().code


def set_language(code: str) -> None:
    language().set(code)
