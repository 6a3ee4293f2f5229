"""Run-time language switching: one mechanism for the whole GUI.

UI strings use Qt's ``tr()``; `kctool/resources/i18n/kctool_zh_CN.ts` holds their Chinese (regenerate
with ``tools/update_translations.py``). Protocol labels (field, command and enum names) come
from the registry's own ``zh``/``en`` metadata, so they are never translated twice.

`set_language("zh")` swaps the translators, then emits `Language.changed` once; every kctool
widget and model connects its ``retranslate()`` to that signal, re-reads its ``tr()`` strings and
the registry labels for `lang()`. (Qt's own LanguageChange events still reach Qt's widgets; ours
do not rely on them, because one event per installed translator would rebuild forms twice.)
"""

from __future__ import annotations

from PySide6.QtCore import QCoreApplication, QLibraryInfo, QLocale, QObject, QTranslator, Signal

from kctool.resources import resource_path

LANGUAGES = ("en", "zh")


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
        if lang not in LANGUAGES:
            lang = "en"
        app = QCoreApplication.instance()
        self._lang = lang
        for t in self._translators:
            app.removeTranslator(t)
        self._translators.clear()
        if lang == "zh":
            ours = QTranslator(self)
            if ours.load(str(resource_path("i18n", "kctool_zh_CN.qm"))):
                self._translators.append(ours)
            qt = QTranslator(self)  # Qt's own strings (standard dialog buttons …)
            if qt.load("qtbase_zh_CN", QLibraryInfo.path(QLibraryInfo.LibraryPath.TranslationsPath)):
                self._translators.append(qt)
            for t in self._translators:
                app.installTranslator(t)
        QLocale.setDefault(QLocale(QLocale.Language.Chinese, QLocale.Country.China) if lang == "zh"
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
