"""`kctool decode`, `kctool encode`, `kctool commands`: the codec from the command line."""

from __future__ import annotations

import argparse
import json
import re
import sys
from typing import Any

from kctool.errors import InputFileError, LocalProtocolError
from kctool.fileio import loads_json, read_json
from kctool.protocol import REGISTRY, SPEC_AUTH_CODE, decode, encode_reply, encode_request
from kctool.protocol.diagnostics import Severity
from kctool.protocol.explain import explain_text
from kctool.protocol.fieldpath import set_field
from kctool.protocol.jsonify import enum_value, from_json, plain, struct_to_json
from kctool.protocol.schema import FieldInfo, StructInfo, VariantInfo, schema_of
from kctool.protocol.header import Header


def parse_hex(text: str, what: str = "input") -> bytes:
    """Hex with any spacing, optional 0x prefixes, commas or colons between bytes."""
    cleaned = re.sub(r"0x", "", text, flags=re.IGNORECASE)
    digits = re.sub(r"[\s,:;-]", "", cleaned)
    bad = re.search(r"[^0-9a-fA-F]", digits)
    if bad:
        raise LocalProtocolError(f"{what}: {bad.group()!r} is not a hex digit (hex digit #{bad.start() + 1})")
    if len(digits) % 2:
        raise LocalProtocolError(f"{what}: odd number of hex digits ({len(digits)}); a byte is two digits")
    return bytes.fromhex(digits)


def parse_auth(text: str) -> bytes:
    auth = parse_hex(text, "--auth")
    if len(auth) != 16:
        raise LocalProtocolError(f"--auth: {len(auth)} bytes given; the authorisation code is exactly 16")
    return auth


def packet_json(packet, lang: str = "en") -> dict[str, Any]:
    header = None
    if packet.header is not None:
        header = struct_to_json(schema_of(Header), packet.header, None, lang)
    body: Any = packet.body
    cmd = packet.command
    if cmd is not None and packet.message_type in (0, 1) and cmd.layout(packet.message_type) is not None:
        body = struct_to_json(schema_of(cmd.layout(packet.message_type)), packet.body, None, lang)
    else:
        body = {k: (v.hex(" ") if isinstance(v, bytes) else v) for k, v in body.items()}
    out = {
        "command": None if cmd is None else {"code": cmd.code, "key": cmd.key, "name": cmd.name(lang)},
        "header": header,
        "body": body,
        "diagnostics": [{"severity": d.severity.label, "code": d.code, "offset": d.offset, "field": d.field,
                         "message": d.message} for d in packet.diagnostics],
    }
    if packet.derived:
        out["derived"] = _plain(packet.derived)
    return out


_plain = plain  # the one bytes-to-hex rule: kctool.protocol.jsonify.plain


def cmd_decode(args: argparse.Namespace) -> int:
    if getattr(args, "pcap", None):
        from kctool.cli.capture_cmds import decode_pcap
        return decode_pcap(args)
    if not args.hex:
        raise LocalProtocolError("decode: give the datagram in hex (or - for stdin), or --pcap FILE")
    text = sys.stdin.read() if args.hex == ["-"] else " ".join(args.hex)
    data = parse_hex(text)
    packet = decode(data, strict=args.strict, explain=args.explain)
    if args.json:
        json.dump(packet_json(packet, args.lang), sys.stdout, ensure_ascii=False, indent=2)
        print()
    elif args.explain:
        print(explain_text(packet, args.lang))
    else:
        print(packet.summary(args.lang))
        body = packet_json(packet, args.lang)["body"]
        for line in json.dumps(body, ensure_ascii=False, indent=2).splitlines():
            print("  " + line)
        for d in packet.diagnostics:
            print(d)
    return 1 if any(d.severity is Severity.ERROR for d in packet.diagnostics) else 0


def build_body(command, message_type: int, sets: list[str], from_json_path: str | None) -> dict:
    layout = command.layout(message_type)
    body: dict = {}
    if from_json_path:
        # InputFileError only, whatever the file holds (unreadable, not text, not JSON, too deep)
        loaded = loads_json(sys.stdin.read(), path="-") if from_json_path == "-" else read_json(from_json_path)
        if isinstance(loaded, dict) and "body" in loaded and ("header" in loaded or "command" in loaded):
            loaded = loaded["body"]  # a `kctool decode --json` document
        if not isinstance(loaded, dict):
            raise InputFileError("expected a JSON object of fields", path=from_json_path)
        body = from_json(loaded)
    for item in sets:
        if "=" not in item:
            raise LocalProtocolError(f"--set {item!r}: expected FIELD=VALUE")
        name, value = item.split("=", 1)
        if layout is None:
            raise LocalProtocolError(f"{command.hex} {command.en}: this message has no fields to set")
        set_field(body, schema_of(layout), name.strip(), value)
    return body


def cmd_encode(args: argparse.Namespace) -> int:
    command = REGISTRY.lookup(args.command)
    mtype = 1 if args.reply else 0
    body = build_body(command, mtype, args.set or [], args.from_json)
    auth = parse_auth(args.auth) if args.auth else SPEC_AUTH_CODE
    if mtype:
        data = encode_reply(command, body, sequence=args.seq, auth_code=auth, exec_code=args.exec_code,
                            keep_counts=args.keep_counts)
    else:
        data = encode_request(command, body, sequence=args.seq, auth_code=auth, keep_counts=args.keep_counts)
    if args.json:
        json.dump(packet_json(decode(data), args.lang) | {"hex": data.hex(" ")}, sys.stdout,
                  ensure_ascii=False, indent=2)
        print()
    else:
        print(data.hex(" "))
    return 0


def describe_struct(info: StructInfo, lang: str = "en") -> list[dict]:
    return [describe_field(f, lang) for f in info.fields]


def describe_field(f: FieldInfo, lang: str = "en") -> dict:
    m = f.meta
    d: dict[str, Any] = {"name": f.name, "shape": f.shape, "wire": f.wire, "label": m.label(lang),
                         "label_zh": m.zh, "label_en": m.en}
    if f.offset is not None:
        d["offset"] = f.offset
    if m.unit:
        d["unit"] = m.unit
    r = f.value_range() if f.shape == "number" else m.range
    if r is not None:
        d["range"] = list(r)
    if m.choices:
        d["choices"] = [enum_value(m, c.code, lang) for c in m.choices]
        if m.open_choices:
            d["open_choices"] = True
    if m.default is not None and not isinstance(m.default, (bytes, list, dict)):
        d["default"] = m.default
    if m.help(lang):
        d["help"] = m.help(lang)
    if m.later_edition:
        d["later_edition"] = True
    if f.capacity is not None:
        d["capacity"] = f.capacity
    if f.count_ref:
        d["count"] = f.count_ref
    if f.struct is not None:
        d["fields"] = describe_struct(f.struct, lang)
    if f.variant is not None:
        d["variant"] = _describe_variant(f.variant, lang)
    if isinstance(f.element, StructInfo):
        d["element"] = {"title": f.element.title, "fields": describe_struct(f.element, lang)}
    elif isinstance(f.element, VariantInfo):
        d["element"] = {"variant": _describe_variant(f.element, lang)}
    if f.bits:
        d["bits"] = [{"name": b.name, "width": b.width, "label": b.meta.label(lang),
                      **({"choices": [enum_value(b.meta, c.code, lang) for c in b.meta.choices]}
                         if b.meta.choices else {})} for b in f.bits]
    return d


def _describe_variant(v: VariantInfo, lang: str) -> dict:
    return {"key": v.key, "cases": {str(k): {"title": s.title, "fields": describe_struct(s, lang)}
                                    for k, s in v.cases.items()}}


def cmd_commands(args: argparse.Namespace) -> int:
    if args.json:
        out = []
        for c in REGISTRY:
            out.append({
                "code": c.code, "hex": c.hex, "key": c.key, "group": c.group.key, "name_zh": c.zh,
                "name_en": c.en, "effect": c.effect.value, "section": c.section,
                "request": None if c.request is None else {"title": schema_of(c.request).title,
                                                            "fields": describe_struct(schema_of(c.request), args.lang)},
                "reply": None if c.reply is None else {"title": schema_of(c.reply).title,
                                                        "fields": describe_struct(schema_of(c.reply), args.lang)},
            })
        json.dump(out, sys.stdout, ensure_ascii=False, indent=2)
        print()
        return 0
    group = None
    for c in REGISTRY:
        if c.group is not group:
            group = c.group
            print(f"{group.label(args.lang)}:")
        req = "—" if c.request is None else schema_of(c.request).title
        rep = "—" if c.reply is None else schema_of(c.reply).title
        print(f"  {c.hex}  {c.key:<20} {c.name(args.lang):<28} {c.effect.value:<6} {req} → {rep}")
    print(f"{len(REGISTRY)} commands")
    return 0


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("decode", help="decode a datagram given in hex",
                       description="Decode a UDP 2.0 datagram. Exit code 1 when a finding is an error.")
    p.add_argument("hex", nargs="*", help="the datagram in hex (spaces allowed), or - to read stdin")
    p.add_argument("--pcap", metavar="FILE", help="decode every UDP 2.0 datagram of a pcap/pcapng capture")
    p.add_argument("--filter", metavar="EXPR", help="with --pcap: e.g. 'command=0x17 dir=reply exec!=0'")
    p.add_argument("--json", action="store_true", help="print JSON: header, body, diagnostics")
    p.add_argument("--strict", action="store_true", help="treat warnings as errors")
    p.add_argument("--explain", action="store_true", help="list every field with offset and raw bytes")
    p.add_argument("--lang", choices=("en", "zh"), default="en", help="language of names and values (default en)")
    p.set_defaults(func=cmd_decode)

    p = sub.add_parser("encode", help="build a request (or reply) and print its hex",
                       description="Build a datagram from defaults, --set values and/or a JSON file.")
    p.add_argument("command", help="command code (0x17) or key (run_status); see `kctool commands`")
    p.add_argument("--set", action="append", metavar="FIELD=VALUE",
                   help="set a field, e.g. --set segments[0].speed=50 or --set mode=automatic")
    p.add_argument("--from-json", metavar="FILE", help="field values as JSON (- for stdin); "
                   "`kctool decode --json` output works too")
    p.add_argument("--reply", action="store_true", help="build the reply instead of the request")
    p.add_argument("--exec-code", type=lambda t: int(t, 0), default=0, help="exec code of a --reply")
    p.add_argument("--seq", type=int, default=0, help="sequence number (default 0)")
    p.add_argument("--auth", help="authorisation code, 16 bytes hex (default: the spec's example code)")
    p.add_argument("--keep-counts", action="store_true",
                   help="fault testing: write counts/sizes as given instead of deriving them")
    p.add_argument("--json", action="store_true", help="print the decoded result with the hex")
    p.add_argument("--lang", choices=("en", "zh"), default="en", help="language of names and values (default en)")
    p.set_defaults(func=cmd_encode)

    p = sub.add_parser("commands", help="list the protocol's commands")
    p.add_argument("--json", action="store_true", help="every command with its full layouts")
    p.add_argument("--lang", choices=("en", "zh"), default="en", help="language of names and values (default en)")
    p.set_defaults(func=cmd_commands)
