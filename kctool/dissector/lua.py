"""Generate the Wireshark Lua dissector from the registry (`generate()` returns the text).

Nothing here knows a command: the header and every command's request and reply come from the
declarations through `model.Builder`. Lua's limit of 200 locals per function is respected by
construction: fields live in the table ``F``, struct dissectors in ``D``, value strings in
``VS``; every generated function has a handful of locals.
"""

from __future__ import annotations

import dataclasses

from kctool import __version__
from kctool.dissector.model import PROTO, Builder, Group, Leaf, Node, Variant, abbr_base
from kctool.protocol import REGISTRY
from kctool.protocol.meta import Choice
from kctool.protocol.schema import schema_of
from kctool.protocol.commands.variables import split_read_values
from kctool.protocol.header import EXEC_CODES, HEADER_SIZE, MAX_DATA, REPLY, SERVICE_CODE, VERSION, Header

PORTS = (17800, 17804)  # spec §2: the controller's two UDP ports

_PF = {"B": "uint8", "H": "uint16", "I": "uint32", "b": "int8", "h": "int16", "i": "int32",
       "f": "float", "d": "double"}
_SIZE = {"B": 1, "H": 2, "I": 4, "b": 1, "h": 2, "i": 4, "f": 4, "d": 8}


def lua_str(s: str) -> str:
    out = []
    for ch in s:
        if ch in "\\\"":
            out.append("\\" + ch)
        elif ch == "\n":
            out.append("\\n")
        elif ord(ch) < 32:
            out.append(f"\\{ord(ch):03d}")
        else:
            out.append(ch)
    return '"' + "".join(out) + '"'


def _label(meta, fallback: str) -> str:
    text = meta.en or fallback
    return f"{text} [{meta.unit}]" if meta.unit else text


class Generator:
    def __init__(self) -> None:
        self.b = Builder()
        self.lines: list[str] = []
        self.vs: dict[tuple, int] = {}
        self.vs_lines: list[str] = []
        self.struct_fn: dict[int, str] = {}
        self.bodies: dict[tuple[int, int], str] = {}
        self.header = self.b.struct(Header, f"{PROTO}.header")
        for lf in self.b.leaves:  # the header's command code shows the command's name
            if lf.abbr == f"{PROTO}.header.command":
                lf.meta = dataclasses.replace(lf.meta, choices=tuple(
                    Choice(c.code, c.zh, f"{c.hex} {c.en}") for c in sorted(REGISTRY, key=lambda c: c.code)))
        for cmd in REGISTRY:
            for mtype in (0, 1):
                layout = cmd.layout(mtype)
                if layout is not None:
                    self.bodies[(cmd.code, mtype)] = self.fn_name(self.b.struct(layout, abbr_base(cmd.key, mtype)))

    def fn_name(self, node: Node | Variant) -> str:
        return f"s{node.uid}"

    # value strings ------------------------------------------------------------------------------
    def value_string(self, choices) -> str:
        key = tuple((c.code, c.en) for c in choices)
        i = self.vs.get(key)
        if i is None:
            i = self.vs[key] = len(self.vs) + 1
            items = ", ".join(f"[{c.code}]={lua_str(c.en)}" for c in choices)
            self.vs_lines.append(f"VS[{i}] = {{{items}}}")
        return f"VS[{i}]"

    # fields -------------------------------------------------------------------------------------
    def field_decl(self, lf: Leaf) -> str:
        m = lf.meta
        label = lua_str(_label(m, lf.name))
        desc = lua_str(" · ".join(x for x in (m.zh, m.help_en) if x))
        a = lua_str(lf.abbr)
        if lf.kind in ("number", "count", "size", "list", "bits", "bit"):
            pf = _PF[lf.code]
            if pf in ("float", "double"):
                return f"ProtoField.{pf}({a}, {label}, nil, {desc})"
            base = "base.HEX" if m.hex or lf.kind == "bits" else "base.DEC"
            vs = self.value_string(m.choices) if m.choices and lf.kind != "bits" else "nil"
            mask = "nil"
            if lf.kind == "bit":
                base = "base.DEC"
                mask = f"0x{((1 << lf.size[1]) - 1) << lf.size[0]:X}"
            return f"ProtoField.{pf}({a}, {label}, {base}, {vs}, {mask}, {desc})"
        if lf.kind == "text":
            return f"ProtoField.string({a}, {label}, base.ASCII, {desc})"
        return f"ProtoField.bytes({a}, {label}, base.NONE, {desc})"

    # code ---------------------------------------------------------------------------------------
    def emit_node(self, node: Node | Variant) -> None:
        name = self.fn_name(node)
        if isinstance(node, Variant):
            cases = ", ".join(f"[{k}]=D.{self.fn_name(c)}" for k, c in node.cases.items())
            self.lines += [f"D.{name} = function(tvb, tree, off, stop, up)",
                           f"  local fn = ({{{cases}}})[ref(up, {lua_str(node.key)})]",
                           "  if fn then return fn(tvb, tree, off, stop, up) end",
                           f"  return BYTES(tvb, tree, F[{lua_str(node.raw.abbr)}], off, stop, stop - off), {{}}",
                           "end"]
            return
        self.lines += [f"D.{name} = function(tvb, tree, off, stop, up)", "  local v = {_ = up}"]
        for f in node.fields:
            self.lines += ["  " + s for s in self.emit_field(f)]
        self.lines += ["  return off, v", "end"]

    def emit_field(self, f: Leaf | Group) -> list[str]:
        a = f"F[{lua_str(f.abbr)}]"
        n = lua_str(f.name)
        if isinstance(f, Leaf):
            if f.kind in ("number", "count", "size"):
                return [f"off, v[{n}] = NUM(tvb, tree, {a}, off, stop, {lua_str(f.code)})"]
            if f.kind == "text":
                return [f"off, v[{n}] = TEXT(tvb, tree, {a}, off, stop, {f.size})"]
            if f.kind == "bytes":
                return [f"off = BYTES(tvb, tree, {a}, off, stop, {f.size})"]
            if f.kind == "padded":
                return [f"off = BYTES(tvb, tree, {a}, off, stop, math.min({f.size}, stop - off))"]
            if f.kind == "rest":
                return [f"off = BYTES(tvb, tree, {a}, off, stop, stop - off)"]
            if f.kind == "reserved":
                return [f"off = RESERVED(tvb, tree, off, stop, {f.size})"]
            if f.kind == "bits":
                subs = ", ".join(f"F[{lua_str(b.abbr)}]" for b, _, _ in f.bits)
                return [f"off, v[{n}] = BITS(tvb, tree, {a}, {{{subs}}}, off, stop, {lua_str(f.code)})"]
            if f.kind == "list":
                cnt = f"ref(v, {lua_str(f.count_ref)})" if f.count_ref else "nil"
                return [f"off = LIST(tvb, tree, {a}, off, stop, {lua_str(f.code)}, {f.capacity}, {cnt}, "
                        f"{lua_str(_label(f.meta, f.name))})"]
            raise TypeError(f.kind)
        label = lua_str(_label(f.meta, f.name))
        inner = f"D.{self.fn_name(f.inner)}" if not isinstance(f.inner, Leaf) else None
        if f.kind == "table":
            cnt = f"ref(v, {lua_str(f.count_ref)})" if f.count_ref else "nil"
            return [f"off, v[{n}] = TABLE(tvb, tree, {inner}, off, stop, v, {cnt}, {f.capacity or 'nil'}, "
                    f"{f.elem_size or 'nil'}, {label})"]
        if f.kind in ("struct", "variant"):
            return [f"off, v[{n}] = NESTED(tvb, tree, {inner}, off, stop, v, {label})"]
        if f.kind == "sized":
            fn = inner or f"function(t2, tr2, o2, s2, u2) return BYTES(t2, tr2, F[{lua_str(f.inner.abbr)}], o2, s2, s2 - o2), {{}} end"
            return [f"off, v[{n}] = SIZED(tvb, tree, {fn}, off, stop, v, ref(v, {lua_str(f.size_ref)}), "
                    f"{f.align}, {label})"]
        raise TypeError(f.kind)

    def generate(self) -> str:
        # bit leaves carry (shift, width) for their masks
        for lf in self.b.leaves:
            if lf.kind == "bits":
                for b, shift, width in lf.bits:
                    b.size = (shift, width)
        decls = [f"F[{lua_str(lf.abbr)}] = {self.field_decl(lf)}" for lf in self.b.leaves]
        for node in self.b.nodes:
            self.emit_node(node)
        bodies = ", ".join(f'["{code}_{mt}"]=D.{fn}' for (code, mt), fn in sorted(self.bodies.items()))
        keys = ", ".join(f"[{c.code}]={lua_str(c.key)}" for c in REGISTRY)
        names = ", ".join(f"[{c.code}]={lua_str(c.en)}" for c in REGISTRY)
        splits = ", ".join(f"[{c.code}]={schema_of(c.reply).field('values').offset}" for c in REGISTRY
                           if c.reply_hook is split_read_values)
        pads = ", ".join(f"[{c.code}]={c.reply_padding}" for c in REGISTRY if getattr(c, "reply_padding", 0))
        return TEMPLATE.format(
            version=__version__, ncmd=len(REGISTRY), header_fn=self.fn_name(self.header),
            vs="\n".join(self.vs_lines), decls="\n".join(decls), code="\n".join(self.lines),
            bodies=bodies, keys=keys, pads=pads, names=names, splits=splits,
            exec_vs=self.value_string(EXEC_CODES), header_size=HEADER_SIZE, max_data=MAX_DATA, reply=REPLY,
            version_byte=VERSION, service=SERVICE_CODE, ports=", ".join(str(p) for p in PORTS),
        )


def generate() -> str:
    """The complete Lua source of kctool.lua."""
    return Generator().generate()


TEMPLATE = r'''-- kctool.lua: Wireshark dissector for the Kecong MRC UDP 2.0 protocol ({ncmd} commands).
--
-- GENERATED by kctool {version} (`kctool dissector --out kctool.lua`) from kctool's protocol
-- registry: do not edit by hand; regenerate it instead.
--
-- Licence: Wireshark is distributed under the GNU General Public License, version 2 or later,
-- and a Lua dissector runs inside it as a plugin, so this file is covered by the GPL's terms
-- (SPDX-License-Identifier: GPL-2.0-or-later) when it is distributed with or loaded into
-- Wireshark.
--
-- Install: copy into your personal Lua plugins folder (Wireshark: Help > About > Folders >
-- "Personal Lua Plugins"; Linux ~/.local/lib/wireshark/plugins/, Windows
-- %APPDATA%\Wireshark\plugins\), then Analyze > Reload Lua Plugins. Or, for one run:
-- tshark -X lua_script:kctool.lua -r capture.pcapng

local kc = Proto("kctool", "Kecong MRC UDP 2.0")
local F, D, VS = {{}}, {{}}, {{}}
local TRUNC = {{}}

{vs}

{decls}
F["kctool.request_in"] = ProtoField.framenum("kctool.request_in", "Request in frame", base.NONE, frametype.REQUEST)
F["kctool.response_in"] = ProtoField.framenum("kctool.response_in", "Reply in frame", base.NONE, frametype.RESPONSE)
F["kctool.rtt_ms"] = ProtoField.double("kctool.rtt_ms", "Round trip [ms]")
F["kctool.reserved"] = ProtoField.bytes("kctool.reserved", "reserved", base.NONE)
F["kctool.trailing"] = ProtoField.bytes("kctool.trailing", "trailing bytes", base.NONE)
F["kctool.member.name"] = ProtoField.string("kctool.member.name", "member of variable", base.ASCII)
F["kctool.member.offset"] = ProtoField.uint16("kctool.member.offset", "member offset [B]", base.DEC)
F["kctool.member.length"] = ProtoField.uint16("kctool.member.length", "member length [B]", base.DEC)
F["kctool.member.value"] = ProtoField.uint64("kctool.member.value", "member value", base.DEC)
F["kctool.member.raw"] = ProtoField.bytes("kctool.member.raw", "member bytes", base.NONE)
F["kctool.command_name"] = ProtoField.string("kctool.command_name", "command")

local fields = {{}}
for _, f in pairs(F) do fields[#fields + 1] = f end
kc.fields = fields

local EX = {{
  be_length = ProtoExpert.new("kctool.length.big_endian", "data_length is big-endian", expert.group.PROTOCOL, expert.severity.WARN),
  length = ProtoExpert.new("kctool.length.mismatch", "data_length does not match the data area", expert.group.MALFORMED, expert.severity.WARN),
  short = ProtoExpert.new("kctool.length.short", "data area shorter than data_length", expert.group.MALFORMED, expert.severity.ERROR),
  truncated = ProtoExpert.new("kctool.truncated", "data ends inside a field", expert.group.MALFORMED, expert.severity.ERROR),
  trailing = ProtoExpert.new("kctool.trailing", "bytes after the end of the layout", expert.group.PROTOCOL, expert.severity.WARN),
  exec = ProtoExpert.new("kctool.exec", "non-zero execution code", expert.group.RESPONSE_CODE, expert.severity.NOTE),
  unknown = ProtoExpert.new("kctool.unknown_command", "command code not in the protocol", expert.group.UNDECODED, expert.severity.WARN),
  too_long = ProtoExpert.new("kctool.too_long", "data area longer than {max_data} bytes", expert.group.PROTOCOL, expert.severity.WARN),
  reserved = ProtoExpert.new("kctool.reserved_nonzero", "reserved bytes are not zero", expert.group.PROTOCOL, expert.severity.WARN),
}}
kc.experts = {{EX.be_length, EX.length, EX.short, EX.truncated, EX.trailing, EX.exec, EX.unknown, EX.too_long, EX.reserved}}

-- helpers ------------------------------------------------------------------------------------
local SZ = {{B=1, H=2, I=4, b=1, h=2, i=4, f=4, d=8}}
local RD = {{
  B=function(r) return r:le_uint() end, H=function(r) return r:le_uint() end, I=function(r) return r:le_uint() end,
  b=function(r) return r:le_int() end, h=function(r) return r:le_int() end, i=function(r) return r:le_int() end,
  f=function(r) return r:le_float() end, d=function(r) return r:le_float() end,
}}

local function need(off, n, stop) if off + n > stop then error(TRUNC) end end

local function ref(v, name)
  while name:sub(1, 2) == "_." do v = v._ ; name = name:sub(3) end
  return v[name]
end

local function NUM(tvb, tree, f, off, stop, code)
  local n = SZ[code]; need(off, n, stop)
  local r = tvb(off, n); tree:add_le(f, r)
  return off + n, RD[code](r)
end

local function TEXT(tvb, tree, f, off, stop, n)
  -- zero-padded ASCII: the item covers the text up to its first zero byte (TvbRange:stringz()
  -- reads past the range when the text fills it, so the bytes are scanned here)
  need(off, n, stop)
  local used = 0
  while used < n and tvb(off + used, 1):uint() ~= 0 do used = used + 1 end
  local r = tvb(off, used > 0 and used or n)
  tree:add(f, r)
  return off + n, used > 0 and r:string() or ""
end

local function BYTES(tvb, tree, f, off, stop, n)
  need(off, n, stop)
  if n > 0 then tree:add(f, tvb(off, n)) end
  return off + n
end

local function RESERVED(tvb, tree, off, stop, n)
  need(off, n, stop)
  local r = tvb(off, n)
  for k = 0, n - 1 do
    if r(k, 1):uint() ~= 0 then tree:add(F["kctool.reserved"], r):add_proto_expert_info(EX.reserved); break end
  end
  return off + n
end

local function BITS(tvb, tree, f, subs, off, stop, code)
  local n = SZ[code]; need(off, n, stop)
  local r = tvb(off, n); local item = tree:add_le(f, r)
  for _, sf in ipairs(subs) do item:add_le(sf, r) end
  return off + n, r:le_uint()
end

local function LIST(tvb, tree, f, off, stop, code, cap, cnt, label)
  local n = SZ[code]; need(off, n * cap, stop)
  local used = cnt
  if used == nil then
    used = 0
    for k = 0, cap - 1 do if RD[code](tvb(off + k * n, n)) ~= 0 then used = k + 1 end end
  elseif used > cap then used = cap end
  local t = tree:add(tvb(off, n * cap), string.format("%s (%d of %d)", label, used, cap))
  for k = 0, used - 1 do t:add_le(f, tvb(off + k * n, n)) end
  return off + n * cap
end

local function nonzero(tvb, off, n)
  for k = 0, n - 1 do if tvb(off + k, 1):uint() ~= 0 then return true end end
  return false
end

local function TABLE(tvb, tree, fn, off, stop, v, cnt, cap, esize, label)
  local items = {{}}
  local start = off
  local t = tree:add(tvb(off, 0), label)
  local n = cnt or cap or 0
  if cap ~= nil then
    need(off, cap * esize, stop)
    if cnt == nil then
      n = 0
      for k = 0, cap - 1 do if nonzero(tvb, off + k * esize, esize) then n = k + 1 end end
    elseif n > cap then n = cap end
  end
  for k = 0, n - 1 do
    local et = t:add(tvb(off, 0), string.format("%s [%d]", label, k))
    local o2, item = fn(tvb, et, off, stop, v)
    if o2 > off then et:set_len(o2 - off) end
    off = o2; items[#items + 1] = item
  end
  if cap ~= nil then off = start + cap * esize end
  t:append_text(string.format(" (%d)", n))
  if off > start then t:set_len(off - start) end
  return off, items
end

local function NESTED(tvb, tree, fn, off, stop, v, label)
  local t = tree:add(tvb(off, 0), label)
  local o2, item = fn(tvb, t, off, stop, v)
  if o2 > off then t:set_len(o2 - off) end
  return o2, item
end

local function SIZED(tvb, tree, fn, off, stop, v, n, align, label)
  n = n or 0
  local padded = math.ceil(n / align) * align
  if off + padded > stop then padded = stop - off; n = padded; tree:add_proto_expert_info(EX.truncated) end
  local t = tree:add(tvb(off, 0), label)
  local o2, item = fn(tvb, t, off, off + n, v)
  if padded > 0 then t:set_len(padded) end
  return off + padded, item
end

-- struct dissectors (one per declared layout) --------------------------------------------------
{code}

local BODY = {{{bodies}}}
local KEYS = {{{keys}}}
local NAMES = {{{names}}}
local SPLIT = {{{splits}}}
local PAD = {{{pads}}}  -- zero bytes some replies carry after their layout (Command.reply_padding)
local REQ, LINK = {{}}, {{}}

-- 0x02: the reply's values split by the request's member list (the request must be in the capture)
local function split_members(tvb, tree, req, off, stop)
  local t = tree:add(tvb(off, 0), "members (by request in frame " .. req.frame .. ")")
  local pos = off
  for _, var in ipairs(req.v.variables or {{}}) do
    for _, m in ipairs(var.members or {{}}) do
      local len = m.length or 0
      local width = math.ceil(len / 4) * 4
      if pos + width > stop then t:add_proto_expert_info(EX.truncated); return end
      local mt = t:add(tvb(pos, width), string.format("%s @%d (%d B)", var.name or "?", m.offset or 0, len))
      mt:add(F["kctool.member.name"], tvb(pos, width), var.name or ""):set_generated()
      mt:add(F["kctool.member.offset"], tvb(pos, width), m.offset or 0):set_generated()
      mt:add(F["kctool.member.length"], tvb(pos, width), len):set_generated()
      if len > 0 then
        mt:add(F["kctool.member.raw"], tvb(pos, len))
        if len <= 8 then mt:add_le(F["kctool.member.value"], tvb(pos, len), tvb(pos, len):le_uint64()) end
      end
      pos = pos + width
    end
  end
end

function kc.dissector(tvb, pinfo, tree)
  local total = tvb:len()
  if total < {header_size} then return 0 end
  pinfo.cols.protocol = "KCTOOL"
  local root = tree:add(kc, tvb(), "Kecong MRC UDP 2.0")
  local ht = root:add(tvb(0, {header_size}), "Header")
  local _, h = D.{header_fn}(tvb, ht, 0, {header_size}, nil)
  local mtype, seq, cmd, ex, declared = h.message_type, h.sequence, h.command, h.exec_code, h.data_length
  local actual = total - {header_size}
  local stop = total
  if declared ~= actual then
    local swapped = (declared % 256) * 256 + math.floor(declared / 256)
    if swapped == actual then
      ht:add_proto_expert_info(EX.be_length, string.format("data_length %d read little-endian; only big-endian (%d) matches the %d data byte(s)", declared, swapped, actual))
    elseif declared < actual then
      ht:add_proto_expert_info(EX.length, string.format("data_length says %d, the datagram carries %d data byte(s)", declared, actual))
      stop = {header_size} + declared
    else
      ht:add_proto_expert_info(EX.short, string.format("data_length says %d, only %d data byte(s) arrived", declared, actual))
    end
  end
  if actual > {max_data} then ht:add_proto_expert_info(EX.too_long) end
  local name = NAMES[cmd] or "?"
  local dir = (mtype == {reply}) and "reply" or "request"
  local info = string.format("0x%02X %s %s seq=%d", cmd, name, dir, seq)
  if mtype == {reply} then
    info = info .. string.format(" exec=0x%02X", ex)
    if ex ~= 0 then root:add_proto_expert_info(EX.exec, string.format("exec code 0x%02X", ex)) end
  end
  pinfo.cols.info = info
  root:append_text(", " .. info)
  -- request/reply linking by endpoints, sequence and command
  local me = tostring(pinfo.src) .. ":" .. pinfo.src_port .. ">" .. tostring(pinfo.dst) .. ":" .. pinfo.dst_port
  local peer = tostring(pinfo.dst) .. ":" .. pinfo.dst_port .. ">" .. tostring(pinfo.src) .. ":" .. pinfo.src_port
  local body = BODY[cmd .. "_" .. mtype]
  if KEYS[cmd] == nil then root:add_proto_expert_info(EX.unknown) end
  local bt = root:add(tvb({header_size}, 0), "Data")
  local ok, v = true, nil
  if body ~= nil and (stop > {header_size} or not (mtype == {reply} and ex ~= 0)) then
    local res
    ok, res, v = pcall(body, tvb, bt, {header_size}, stop, nil)
    if not ok then
      if res ~= TRUNC then error(res) end
      bt:add_proto_expert_info(EX.truncated)
    else
      local pad = (mtype == {reply}) and PAD[cmd] or 0
      if pad > 0 and res + pad <= stop then res = RESERVED(tvb, bt, res, stop, pad) end
      if res < stop then bt:add(F["kctool.trailing"], tvb(res, stop - res)):add_proto_expert_info(EX.trailing) end
    end
  elseif stop > {header_size} then
    bt:add(F["kctool.trailing"], tvb({header_size}, stop - {header_size})):add_proto_expert_info(EX.trailing)
  end
  if stop > {header_size} then bt:set_len(stop - {header_size}) end
  if mtype ~= {reply} then
    if not pinfo.visited then REQ[me .. "#" .. seq .. "#" .. cmd] = {{frame = pinfo.number, t = pinfo.abs_ts, v = v}} end
    local link = LINK["r" .. pinfo.number]
    if link then root:add(F["kctool.response_in"], link):set_generated() end
  else
    if not pinfo.visited then
      local req = REQ[peer .. "#" .. seq .. "#" .. cmd]
      if req ~= nil then
        LINK[pinfo.number] = req; LINK["r" .. req.frame] = pinfo.number
        REQ[peer .. "#" .. seq .. "#" .. cmd] = nil
      end
    end
    local req = LINK[pinfo.number]
    if req ~= nil then
      root:add(F["kctool.request_in"], req.frame):set_generated()
      root:add(F["kctool.rtt_ms"], (pinfo.abs_ts - req.t) * 1000):set_generated()
      if SPLIT[cmd] and ok and v ~= nil and req.v ~= nil then split_members(tvb, bt, req, {header_size} + SPLIT[cmd], stop) end
    end
  end
  return total
end

local udp = DissectorTable.get("udp.port")
for _, port in ipairs({{{ports}}}) do udp:add(port, kc) end

-- heuristic: version 0x{version_byte:02X} @0x10, service 0x{service:02X} @0x14, message type <= 1 @0x11
local function heuristic(tvb, pinfo, tree)
  if tvb:len() < {header_size} then return false end
  if tvb(0x10, 1):uint() ~= {version_byte} or tvb(0x14, 1):uint() ~= {service} or tvb(0x11, 1):uint() > 1 then return false end
  kc.dissector(tvb, pinfo, tree)
  return true
end
kc:register_heuristic("udp", heuristic)
'''
