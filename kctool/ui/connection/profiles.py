"""The connection profiles the user keeps (one per site / vehicle) and which one is selected.

Stored as one JSON document in the declared setting ``connection/profiles``::

    {"format_version": 1,
     "simulator": {...ConnectionProfile.to_dict() without endpoints...},
     "profiles": [ConnectionProfile.to_dict(), ...]}

and the selected key in ``connection/current``. A profile's key is ``"site/name"`` (unique);
the built-in simulator's key is `SIMULATOR_KEY`. The simulator profile always exists, cannot be
renamed or deleted, and its endpoints follow the running simulator's ports (laser and dispatch on
its second port, the rest on its first — the field's navigation / logic unit split); only its
auth code and timing are stored. A stored document that cannot be read is ignored (and left in
place until the next save), never a traceback.
"""

from __future__ import annotations

import json
from dataclasses import replace

from PySide6.QtCore import QObject, Signal

from kctool.errors import KctoolError, LocalProtocolError
from kctool.fileio import loads_json
from kctool.protocol.registry import ServiceGroup
from kctool.session.profile import ConnectionProfile, Endpoint
from kctool.ui.settings import Settings

FORMAT_VERSION = 1
SIMULATOR_KEY = "builtin:simulator"
SIMULATOR_NAME = "Built-in simulator"
#: groups the simulator profile sends to the simulator's second port ("navigation unit")
NAVIGATION_GROUPS = (ServiceGroup.LASER, ServiceGroup.DISPATCH)


def profile_key(profile: ConnectionProfile) -> str:
    return f"{profile.site}/{profile.name}"


def simulator_profile(addresses: list[tuple[str, int]] | None, base: ConnectionProfile | None = None
                      ) -> ConnectionProfile:
    """The simulator profile for a simulator listening on `addresses` (None: not running; the
    endpoints then point at where it would listen, 127.0.0.1:17800/17804)."""
    addrs = list(addresses or [("127.0.0.1", 17800), ("127.0.0.1", 17804)])
    logic = Endpoint(*addrs[0])
    nav = Endpoint(*addrs[1]) if len(addrs) > 1 else logic
    eps = {g: (nav if g in NAVIGATION_GROUPS else logic) for g in ServiceGroup}
    b = base or ConnectionProfile.single("127.0.0.1")
    return replace(b, name=SIMULATOR_NAME, site="", endpoints=eps, bind_address=None)


class ProfileStore(QObject):
    """Signals:
        profiles_changed(): a profile was added, renamed, duplicated or deleted.
        current_changed(str): another profile was selected (its key).
        profile_updated(str): the values of the profile with this key changed (an edit, or the
            simulator's ports).
    """

    profiles_changed = Signal()
    current_changed = Signal(str)
    profile_updated = Signal(str)

    def __init__(self, settings: Settings, parent: QObject | None = None) -> None:
        super().__init__(parent)
        self.settings = settings
        self._sim_base = ConnectionProfile.single("127.0.0.1")
        self._sim_addresses: list[tuple[str, int]] | None = None
        self._profiles: list[ConnectionProfile] = []
        self.load_problem = ""
        self._load()
        cur = settings.get("connection/current") or SIMULATOR_KEY
        self._current = cur if cur in self.keys() else SIMULATOR_KEY

    # reading ----------------------------------------------------------------------------------
    def keys(self) -> list[str]:
        return [SIMULATOR_KEY] + [profile_key(p) for p in self._profiles]

    def get(self, key: str) -> ConnectionProfile:
        if key == SIMULATOR_KEY:
            return simulator_profile(self._sim_addresses, self._sim_base)
        for p in self._profiles:
            if profile_key(p) == key:
                return p
        raise KeyError(key)

    def user_profiles(self) -> list[ConnectionProfile]:
        return list(self._profiles)

    @property
    def current_key(self) -> str:
        return self._current

    def current(self) -> ConnectionProfile:
        return self.get(self._current)

    def is_simulator(self, key: str | None = None) -> bool:
        return (self._current if key is None else key) == SIMULATOR_KEY

    @property
    def simulator_running(self) -> bool:
        return self._sim_addresses is not None

    # changing ---------------------------------------------------------------------------------
    def select(self, key: str, *, remember: bool = True) -> None:
        """Select profile `key`; `remember` False leaves the stored choice (``kctool --demo``)."""
        if key not in self.keys():
            raise KeyError(key)
        if key == self._current:
            return
        self._current = key
        if remember:
            self.settings.set("connection/current", key)
        self.current_changed.emit(key)

    def update(self, key: str, profile: ConnectionProfile) -> None:
        """Replace the values of profile `key` (its site and name stay; use `rename`)."""
        if key == SIMULATOR_KEY:
            self._sim_base = replace(profile, name=SIMULATOR_NAME, site="", bind_address=None)
        else:
            i = self._index(key)
            old = self._profiles[i]
            self._profiles[i] = replace(profile, name=old.name, site=old.site)
        self._save()
        self.profile_updated.emit(key)

    def add(self, site: str, name: str, base: ConnectionProfile | None = None) -> str:
        """A new profile (from `base`, default 192.168.100.178:17800); returns its key."""
        p = base or ConnectionProfile.single("192.168.100.178")
        p = replace(p, site=site.strip(), name=name.strip())
        self._check_new(p)
        self._profiles.append(p)
        self._save()
        self.profiles_changed.emit()
        return profile_key(p)

    def duplicate(self, key: str, site: str, name: str) -> str:
        base = self.get(key)
        if key == SIMULATOR_KEY:
            base = replace(base, site="", name="")
        return self.add(site, name, base)

    def rename(self, key: str, site: str, name: str) -> str:
        if key == SIMULATOR_KEY:
            raise LocalProtocolError("the built-in simulator profile cannot be renamed")
        i = self._index(key)
        p = replace(self._profiles[i], site=site.strip(), name=name.strip())
        if profile_key(p) == key:
            return key
        self._check_new(p)
        self._profiles[i] = p
        new = profile_key(p)
        was_current = self._current == key
        if was_current:
            self._current = new
            self.settings.set("connection/current", new)
        self._save()
        self.profiles_changed.emit()
        if was_current:
            self.current_changed.emit(new)
        return new

    def delete(self, key: str) -> None:
        if key == SIMULATOR_KEY:
            raise LocalProtocolError("the built-in simulator profile cannot be deleted")
        del self._profiles[self._index(key)]
        self._save()
        self.profiles_changed.emit()
        if self._current == key:
            self._current = ""
            self.select(SIMULATOR_KEY)

    def set_simulator_addresses(self, addresses: list[tuple[str, int]] | None) -> None:
        """The simulator started on `addresses` (or stopped: None)."""
        self._sim_addresses = list(addresses) if addresses else None
        self.profile_updated.emit(SIMULATOR_KEY)

    # internals --------------------------------------------------------------------------------
    def _index(self, key: str) -> int:
        for i, p in enumerate(self._profiles):
            if profile_key(p) == key:
                return i
        raise KeyError(key)

    def _check_new(self, p: ConnectionProfile) -> None:
        if not p.name:
            raise LocalProtocolError("a profile needs a name")
        if "/" in p.site or "/" in p.name:
            raise LocalProtocolError("site and name may not contain “/”")
        if profile_key(p) in self.keys():
            raise LocalProtocolError(f"a profile “{p.site + ' / ' if p.site else ''}{p.name}” exists already")

    def _load(self) -> None:
        text = self.settings.get("connection/profiles")
        if not text:
            return
        try:
            doc = loads_json(text)  # InputFileError only: bad syntax, nested too deep, huge numbers
            version = doc.get("format_version", 0) if isinstance(doc, dict) else None
            if not isinstance(version, int) or version > FORMAT_VERSION:
                raise ValueError("unknown format")
            sim = doc.get("simulator")
            if isinstance(sim, dict):
                self._sim_base = ConnectionProfile.from_dict({**sim, "endpoints": {"laser": "127.0.0.1:17800"}})
            listed = doc.get("profiles", [])
            if not isinstance(listed, list):
                raise ValueError("\"profiles\" is not a list")
        except (ValueError, TypeError, KeyError, AttributeError, KctoolError) as exc:
            self.load_problem = f"stored connection profiles could not be read ({exc}); starting afresh"
            self._profiles = []
            return
        seen, bad = set(), []
        for i, d in enumerate(listed):  # a bad profile is listed and skipped; the rest load
            try:
                p = ConnectionProfile.from_dict(d)
            except (ValueError, TypeError, KeyError, AttributeError, KctoolError) as exc:
                bad.append(f"#{i + 1} ({exc})")
                continue
            if profile_key(p) not in seen and p.name:
                seen.add(profile_key(p))
                self._profiles.append(p)
        if bad:
            self.load_problem = f"stored connection profile(s) skipped, unreadable: {', '.join(bad)}"

    def _save(self) -> None:
        sim = self._sim_base.to_dict()
        sim.pop("endpoints", None)
        doc = {"format_version": FORMAT_VERSION, "simulator": sim,
               "profiles": [p.to_dict() for p in self._profiles]}
        self.settings.set("connection/profiles", json.dumps(doc, ensure_ascii=False))
        self.settings.sync()
