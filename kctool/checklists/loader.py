"""Reading a checklist file: YAML against the declared schema, set values against the registry.

    checklist = load_checklist("first-drive.yaml", variables={"target": "2"})

Every problem is collected and raised together as a `ChecklistError` whose lines name file,
line and field. What is checked before anything is sent:

- keys against `schema` (unknown keys get the closest known one), types, required keys;
- the command of `send`/`poll` against the registry, every `set:` value by encoding the request
  with the codec (so a wrong field name or an out-of-range value gets the codec's own sentence);
- condition and `save:` paths against the command's reply layout;
- every ``${variable}``: defined by the file, the caller (--var, site profile) or an earlier
  step's `save:`;
- `preset` names against the preset store (when one is given), `task` files by reading them,
  `include` files recursively (a cycle is an error).
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import Any

from kctool.checklists import schema as S
from kctool.checklists.errors import ChecklistError, Problem, did_you_mean
from kctool.checklists.model import Checklist, Condition, Step
from kctool.checklists.variables import NAME, names_in, request_body, substitute
from kctool.checklists.yamlsrc import YamlSyntaxError, YList, YMap, load_yaml
from kctool.errors import KctoolError, LocalProtocolError
from kctool.protocol import REGISTRY, encode_request
from kctool.protocol.registry import Command
from kctool.protocol.schema import schema_of

#: values saved by a step are unknown at load time; set fields using them are checked at run time
_LATER = object()


def load_checklist(path: str | Path, *, variables: Mapping[str, Any] | None = None, presets=None) -> Checklist:
    """Read and check `path`; `variables` (command line, site profile) override the file's own.
    `presets` is a `kctool.presets.PresetStore` to check `preset` steps against (None: not checked)."""
    loader = _Loader(presets)
    cl = loader.load(Path(path), dict(variables or {}), number_prefix="", chain=())
    if loader.problems:
        raise ChecklistError(loader.problems)
    assert cl is not None
    return cl


def loads_checklist(text: str, *, path: str | Path = "<checklist>", variables: Mapping[str, Any] | None = None,
                    presets=None) -> Checklist:
    loader = _Loader(presets)
    cl = loader.load_text(text, Path(path), dict(variables or {}), number_prefix="", chain=())
    if loader.problems:
        raise ChecklistError(loader.problems)
    assert cl is not None
    return cl


class _Loader:
    def __init__(self, presets) -> None:
        self.presets = presets
        self.problems: list[Problem] = []
        self.saved: dict[int, list[str]] = {}  # id(checklist) -> variables its steps save

    def add(self, path: Path, line: int | None, where: str, message: str) -> None:
        self.problems.append(Problem(str(path), line, where, message))

    def load(self, path: Path, given: dict, *, number_prefix: str, chain: tuple) -> Checklist | None:
        try:
            text = path.read_text(encoding="utf-8-sig")
        except (OSError, UnicodeDecodeError) as exc:
            self.add(path, None, "", f"cannot read the checklist: {exc}")
            return None
        return self.load_text(text, path, given, number_prefix=number_prefix, chain=chain)

    def load_text(self, text: str, path: Path, given: dict, *, number_prefix: str, chain: tuple) -> Checklist | None:
        try:
            doc = load_yaml(text)
        except YamlSyntaxError as exc:
            self.add(path, exc.line, "", str(exc))
            return None
        if not isinstance(doc, YMap):
            self.add(path, getattr(doc, "line", 1) or 1, "", "a checklist is a mapping with 'checklist:' and 'steps:'")
            return None
        self._keys(path, doc, S.TOP, "")
        defaults = doc.get("variables") if isinstance(doc.get("variables"), YMap) else YMap()
        for name in defaults:
            if not isinstance(name, str) or not NAME.fullmatch(name):
                self.add(path, defaults.line_of(name), "variables", f"'{name}' is not a variable name")
        known = {**defaults, **given}
        cl = Checklist(title=str(doc.get("checklist", "")), path=path, steps=[],
                       description=str(doc.get("description", "") or ""), site=str(doc.get("site", "") or ""),
                       vehicle=str(doc.get("vehicle", "") or ""), variables=dict(known))
        steps = doc.get("steps")
        if isinstance(steps, YList):
            if not steps:
                self.add(path, steps.line, "steps", "no steps")
            for i, item in enumerate(steps):
                self._step(cl, path, steps.line_of(i), f"{number_prefix}{i + 1}", item, known, chain + (path.resolve(),))
        self.saved[id(cl)] = [k for k, v in known.items() if v is _LATER]
        return cl

    # -- keys and types --------------------------------------------------------------------------
    def _keys(self, path: Path, m: YMap, keys: dict[str, S.Key], where: str) -> None:
        for k in m:
            if k not in keys:
                self.add(path, m.line_of(k), where or "checklist", f"unknown key '{k}'{did_you_mean(k, keys)}")
                continue
            spec, v = keys[k], m[k]
            ok = isinstance(v, spec.types) and not (isinstance(v, bool) and spec.types in (S.NUMBER, S.COMMAND))
            if not ok:
                self.add(path, m.line_of(k), where or "checklist", f"'{k}' must be {spec.type_name}, got {v!r}")
        for k, spec in keys.items():
            if spec.required and k not in m:
                self.add(path, m.line, where or "checklist", f"missing '{k}' ({spec.help})")

    # -- one step --------------------------------------------------------------------------------
    def _step(self, cl: Checklist, path: Path, line: int, number: str, item: Any, known: dict, chain: tuple) -> None:
        where = f"step {number}"
        if not isinstance(item, YMap):
            self.add(path, line, where, f"a step is a mapping with one of {', '.join(S.KINDS)}; got {item!r}")
            return
        kinds = [k for k in item if k in S.KINDS]
        if not kinds:
            unknown = [k for k in item if k not in S.COMMON]
            hint = did_you_mean(unknown[0], S.KINDS) if unknown else ""
            self.add(path, item.line, where, f"no step kind: give one of {', '.join(S.KINDS)}{hint}")
            return
        if len(kinds) > 1:
            self.add(path, item.line_of(kinds[1]), where, f"one kind per step: '{kinds[0]}' and '{kinds[1]}' both given")
            return
        kind = kinds[0]
        n_before = len(self.problems)
        self._keys(path, item, S.keys_of(kind), where)
        if len(self.problems) > n_before:
            return
        name = str(item.get("name", "") or "")
        if all(v in known and known[v] is not _LATER for v in names_in(name)):
            name = substitute(name, known)
        step = Step(kind=kind, name=name, source=path, line=item.line, number=number,
                    note=str(item.get("note", "") or ""))
        if kind == "include":
            self._include(cl, path, item, number, known, chain)
            return
        if "reply_timeout" in item:
            step.reply_timeout = self._positive(path, item, "reply_timeout", where)
        if kind in ("send", "poll"):
            step.command = self._command(path, item, kind, where)
            if step.command is not None:
                self._set(path, item, step, known, where)
        elif kind == "wait":
            step.seconds = self._positive(path, item, "wait", where, zero=True) or 0.0
        elif kind == "prompt":
            step.text = str(item["prompt"]).strip()
            if not step.text:
                self.add(path, item.line_of("prompt"), where, "the prompt's question is empty")
        elif kind == "preset":
            step.preset = str(item["preset"])
            step.command = self._preset(path, item, step.preset, where)
        elif kind == "task":
            self._task(path, item, step, where)
        if kind == "poll":
            step.every = self._positive(path, item, "every", where) or S.DEFAULT_EVERY_S
            step.timeout = self._positive(path, item, "timeout", where) or S.DEFAULT_POLL_TIMEOUT_S
        reply = step.command.reply if step.command is not None else None
        for key, target in (("expect", step.expect), ("until", step.until)):
            if isinstance(item.get(key), YMap):
                target.extend(self._conditions(path, item[key], step.command, reply, f"{where} {key}", known))
        if isinstance(item.get("save"), YMap):
            self._save(path, item["save"], step, reply, where, known)
        cl.steps.append(step)

    def _positive(self, path: Path, item: YMap, key: str, where: str, zero: bool = False) -> float | None:
        v = item.get(key)
        if v is None:
            return None
        if v < 0 or (v == 0 and not zero):
            self.add(path, item.line_of(key), where, f"'{key}' must be {'0 or more' if zero else 'positive'} seconds, got {v}")
            return None
        return float(v)

    def _command(self, path: Path, item: YMap, kind: str, where: str) -> Command | None:
        text = item[kind]
        try:
            return REGISTRY.lookup(text)
        except LocalProtocolError:
            hint = did_you_mean(str(text), [c.key for c in REGISTRY])
            self.add(path, item.line_of(kind), where, f"unknown command {text!r}{hint} (`kctool commands` lists them)")
            return None

    def _set(self, path: Path, item: YMap, step: Step, known: dict, where: str) -> None:
        raw = item.get("set")
        if raw is None:
            return
        cmd = step.command
        assert cmd is not None
        values: dict[str, Any] = {}
        line_ok = True
        for name, value in raw.items():
            for var in names_in(value):
                if var not in known:
                    line_ok = False
                    self.add(path, raw.line_of(name), f"{where} set.{name}",
                             f"unknown variable '${{{var}}}'{did_you_mean(var, known)}")
            step.set[str(name)] = value
            if line_ok and not any(known.get(v) is _LATER for v in names_in(value)):
                values[str(name)] = substitute(value, known)
        if not line_ok:
            return
        later = {str(n) for n, v in raw.items() if any(known.get(x) is _LATER for x in names_in(v))}
        try:
            body = request_body(cmd, {**values, **{n: None for n in later}})
            for n in later:  # checked for its name here, for its value when the step runs
                body.pop(n, None)
            encode_request(cmd, body)
        except LocalProtocolError as exc:
            top = str(exc.field or "").split(".")[0].split("[")[0]
            self.add(path, raw.line_of(top) if top in raw else raw.line, f"{where} set" + (f".{top}" if top else ""), str(exc))

    def _conditions(self, path: Path, raw: YMap, cmd: Command | None, reply, where: str, known: dict) -> list[Condition]:
        out: list[Condition] = []
        for field_path, spec in raw.items():
            line, fp = raw.line_of(field_path), str(field_path)
            here = f"{where}.{fp}"
            unknown = [v for v in names_in(spec) if v not in known]
            for var in unknown:
                self.add(path, line, here, f"unknown variable '${{{var}}}'{did_you_mean(var, known)}")
            msg = "" if fp == S.EXEC or cmd is None else _reply_path_problem(cmd, reply, fp)
            if msg:
                self.add(path, line, here, msg)
            if unknown or msg:
                continue
            if isinstance(spec, YMap):
                out.extend(self._operators(path, spec, fp, here, known))
            else:
                out.append(Condition(fp, "eq", _now(spec, known), line=line))
        return out

    def _operators(self, path: Path, spec: YMap, fp: str, here: str, known: dict) -> list[Condition]:
        """``{gt: 0.2}``, ``{in: [2, 4]}``, ``{approx: 5.0, tol: 0.05}`` for one field."""
        for k in spec:
            if k not in S.OPERATORS:
                self.add(path, spec.line_of(k), here, f"unknown condition '{k}'{did_you_mean(k, S.OPERATORS)} "
                         f"(conditions: {', '.join(S.OPERATORS)})")
        tol = spec.get("tol", 1e-6)
        if "tol" in spec:
            if "approx" not in spec:
                self.add(path, spec.line_of("tol"), here, "'tol' goes with 'approx'")
            if isinstance(tol, bool) or not isinstance(tol, (int, float)) or not tol >= 0:
                self.add(path, spec.line_of("tol"), here, f"'tol' takes a number of 0 or more, got {tol!r}")
                tol = 1e-6
        out = []
        for op, value in spec.items():
            if op not in S.OPERATORS or op == "tol":
                continue
            value = _now(value, known)
            later = isinstance(value, str) and bool(names_in(value))  # saved earlier: checked when it runs
            if not later and op in ("in", "not_in") and not isinstance(value, list):
                self.add(path, spec.line_of(op), here, f"'{op}' takes a list, got {value!r}")
            elif not later and op in ("gt", "ge", "lt", "le", "approx") and (
                    isinstance(value, bool) or not isinstance(value, (int, float))):
                self.add(path, spec.line_of(op), here, f"'{op}' takes a number, got {value!r}")
            else:
                out.append(Condition(fp, op, value, float(tol), spec.line_of(op)))
        return out

    def _save(self, path: Path, raw: YMap, step: Step, reply, where: str, known: dict) -> None:
        for var, field_path in raw.items():
            line = raw.line_of(var)
            if not isinstance(var, str) or not NAME.fullmatch(var):
                self.add(path, line, f"{where} save", f"'{var}' is not a variable name")
                continue
            fp = str(field_path)
            msg = "" if fp == S.EXEC or step.command is None else _reply_path_problem(step.command, reply, fp)
            if msg:
                self.add(path, line, f"{where} save.{var}", msg)
                continue
            step.save[var] = fp
            known[var] = _LATER

    def _preset(self, path: Path, item: YMap, ref: str, where: str) -> Command | None:
        if self.presets is None:
            return None
        folder, _, name = ref.rpartition("/")
        try:
            preset = self.presets.get(folder, name)
        except (KctoolError, OSError):
            names = [f"{p.folder}/{p.name}" if p.folder else p.name for p in self.presets.list()]
            self.add(path, item.line_of("preset"), where, f"no preset '{ref}'{did_you_mean(ref, names)}")
            return None
        return REGISTRY.get(preset.command_code)

    def _task(self, path: Path, item: YMap, step: Step, where: str) -> None:
        from kctool.checklists.tasks import load_task_packets

        file = (path.parent / str(item["task"])).resolve()
        step.task_path = file
        try:
            cmd, _packets = load_task_packets(file)
        except KctoolError as exc:
            self.add(path, item.line_of("task"), where, f"task file {item['task']}: {exc}")
            return
        step.command = cmd

    def _include(self, cl: Checklist, path: Path, item: YMap, number: str, known: dict, chain: tuple) -> None:
        target = (path.parent / str(item["include"])).resolve()
        where = f"step {number}"
        if target in chain:
            self.add(path, item.line_of("include"), where, f"include {item['include']} includes itself (a cycle)")
            return
        own = item.get("variables") or {}
        given = dict(known)
        for k, v in own.items():
            used = names_in(v)
            for var in (x for x in used if x not in known):
                self.add(path, own.line_of(k) if isinstance(own, YMap) else item.line, f"{where} variables.{k}",
                         f"unknown variable '${{{var}}}'{did_you_mean(var, known)}")
            # a value saved earlier in the run is known when the included steps run, not now
            given[k] = _LATER if any(known.get(x) is _LATER or x not in known for x in used) else substitute(v, known)
        sub = self.load(target, given, number_prefix=f"{number}.", chain=chain)
        if sub is None:
            return
        prefix = str(item.get("name") or sub.title)
        for s in sub.steps:
            s.name = f"{prefix} › {s.title}"
            s.scope = {**own, **s.scope}
            cl.steps.append(s)
        for k in self.saved.get(id(sub), []):  # what the include saves is visible after it
            known[k] = _LATER


def _now(value: Any, known: dict) -> Any:
    """`value` with the variables known at load time put in; left as written when one of them is
    saved by an earlier step (it is put in when the step runs)."""
    used = names_in(value)
    if any(v not in known or known[v] is _LATER for v in used):
        return value
    return substitute(value, known) if used else value


def _reply_path_problem(cmd: Command, reply, path: str) -> str:
    """Why `path` cannot name a reply field of `cmd` ("" if it can)."""
    if reply is None:
        return (f"{cmd.hex} {cmd.en} has no reply data; only 'exec' can be checked")
    info = schema_of(reply)
    top = path.split(".")[0].split("[")[0]
    names = [f.name for f in info.fields if f.settable]
    if cmd.reply_hook is not None:
        names += ["members", "words"]
    if top not in names:
        return f"the {cmd.hex} reply has no field '{top}'{did_you_mean(top, names + [S.EXEC])}"
    return ""
