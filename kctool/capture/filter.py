"""`--filter EXPR` for captures: a few terms, all of which must hold.

    command=0x17,0x1D      command by code or key (any of a comma list)
    direction=reply        request | reply          (also: dir=)
    seq=12   exec!=0       sequence number, a reply's exec code (=, !=, <, <=, >, >=)
    host=192.168.1.5       either endpoint's address  (src= / dst= for one side; ADDR or ADDR:PORT)
    port=17804             either endpoint's port
    diag   errors          records with any diagnostic / with an error-level one
    pushed unmatched       replies no request asked for (pushed: of a pushable command)

Terms are separated by spaces (an optional ``and`` between them is allowed); ``not TERM``
negates one. A malformed expression raises `LocalProtocolError` naming the term.
"""

from __future__ import annotations

import operator
import re
from collections.abc import Callable

from kctool.capture.exchanges import Record
from kctool.errors import LocalProtocolError
from kctool.protocol import REGISTRY
from kctool.protocol.diagnostics import Severity

Predicate = Callable[[Record], bool]
_OPS = {"=": operator.eq, "==": operator.eq, "!=": operator.ne, "<": operator.lt, "<=": operator.le,
        ">": operator.gt, ">=": operator.ge}
_TERM = re.compile(r"^([a-z_]+)\s*(==|!=|<=|>=|=|<|>)\s*(.+)$")
_FLAGS: dict[str, Predicate] = {
    "diag": lambda r: bool(r.packet.diagnostics),
    "errors": lambda r: any(d.severity is Severity.ERROR for d in r.packet.diagnostics),
    "pushed": lambda r: r.pushed,
    "unmatched": lambda r: not r.is_request and r.request is None,
    "unanswered": lambda r: r.is_request and r.reply is None,
    "request": lambda r: r.is_request,
    "reply": lambda r: not r.is_request,
}


def _ints(term: str, text: str) -> list[int]:
    try:
        return [int(x, 0) for x in text.split(",")]
    except ValueError:
        raise LocalProtocolError(f"--filter: {term!r}: {text!r} is not a number (or comma list)") from None


def _addr_match(spec: str, addr: tuple[str, int]) -> bool:
    host, _, port = spec.rpartition(":") if spec.count(":") == 1 else (spec, "", "")
    return addr[0] == host and (not port or str(addr[1]) == port)


def _term(term: str) -> Predicate:
    t = term.strip()
    if t.lower() in _FLAGS:
        return _FLAGS[t.lower()]
    m = _TERM.match(t)
    if not m:
        raise LocalProtocolError(f"--filter: {term!r} is not a term (e.g. command=0x17, dir=reply, seq>=10, "
                                 f"host=10.0.0.5, port=17804, exec!=0, diag)")
    name, op_text, value = m.group(1), m.group(2), m.group(3).strip()
    op = _OPS[op_text]
    eq_only = op_text in ("=", "==", "!=")
    neg = op_text == "!="
    if name in ("command", "cmd"):
        codes = {REGISTRY.lookup(v).code for v in value.split(",")}
        return _eq(lambda r: r.code in codes, eq_only, term, neg)
    if name in ("direction", "dir"):
        if value not in ("request", "reply"):
            raise LocalProtocolError(f"--filter: {term!r}: direction is request or reply")
        return _eq(lambda r: r.direction == value, eq_only, term, neg)
    if name in ("src", "dst", "host"):
        specs = value.split(",")
        sides = {"src": lambda r: (r.src,), "dst": lambda r: (r.dst,), "host": lambda r: (r.src, r.dst)}[name]
        return _eq(lambda r: any(_addr_match(s, a) for s in specs for a in sides(r)), eq_only, term, neg)
    if name in ("seq", "sequence", "exec", "port", "frame"):
        nums = _ints(term, value)
        get = {"seq": lambda r: (r.sequence,), "sequence": lambda r: (r.sequence,),
               "exec": lambda r: () if r.is_request else (r.packet.exec_code,),
               "port": lambda r: (r.src[1], r.dst[1]), "frame": lambda r: (r.index,)}[name]
        if eq_only:
            return lambda r: any(v in nums for v in get(r)) != neg
        if len(nums) != 1:
            raise LocalProtocolError(f"--filter: {term!r}: a comparison takes one number")
        return lambda r: any(op(v, nums[0]) for v in get(r))
    raise LocalProtocolError(f"--filter: {term!r}: unknown name {name!r} (command, direction, seq, exec, "
                             f"src, dst, host, port, frame, diag, errors, pushed, unmatched)")


def _eq(pred: Predicate, eq_only: bool, term: str, neg: bool) -> Predicate:
    if not eq_only:
        raise LocalProtocolError(f"--filter: {term!r}: only = and != apply here")
    return (lambda r: not pred(r)) if neg else pred


def compile_filter(expr: str | None) -> Predicate:
    """A predicate over records (everything passes for an empty expression)."""
    if not expr or not expr.strip():
        return lambda r: True
    words = re.split(r"\s+", expr.strip())
    preds: list[Predicate] = []
    negate = False
    for w in words:
        if w.lower() == "and":
            continue
        if w.lower() == "not":
            negate = not negate
            continue
        p = _term(w)
        preds.append((lambda r, p=p: not p(r)) if negate else p)
        negate = False
    return lambda r: all(p(r) for p in preds)
