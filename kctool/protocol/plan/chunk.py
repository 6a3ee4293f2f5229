"""`ChunkOp`: a run of fixed-size fields decoded and encoded by one ``struct.Struct``. The
generated fast paths (`fastpath.py`) do the common case; the methods here are the general,
diagnosing code they agree with."""

from __future__ import annotations

import struct as st
from collections.abc import Mapping
from operator import itemgetter

from kctool.protocol.plan import fastpath
from kctool.protocol.plan.checks import check_number, refused
from kctool.protocol.text import QT_TRANSLATE_NOOP
from kctool.protocol.plan.slots import _CountSlot, _NumSlot, _Slot
from kctool.protocol.plan.state import DecodeState, EncodeState

class ChunkOp:
    """A run of fixed-size fields decoded/encoded by one struct.Struct."""

    def __init__(self, slots: list[_Slot], label: str = "chunk") -> None:
        self.slots = slots
        self.label = label  # "RunStatusReply.temperature": names the generated fast paths
        fmt, idx, rel = "<", 0, 0
        for s in slots:
            s.index, s.rel = idx, rel
            fmt += s.fmt
            idx += s.n
            rel += s.size
        self.struct = st.Struct(fmt)
        self.size = self.struct.size
        plain = [s for s in slots if type(s) in (_NumSlot, _CountSlot)
                 and s.check_codes is None and s.check_range is None]
        self.plain_names = tuple(s.name for s in plain)
        self.plain_get = itemgetter(*[s.index for s in plain]) if plain else None
        self.special = [s for s in slots if s not in plain]
        #: keys in wire order, so decoded dicts read like the spec's tables
        self.template = {s.name: None for s in slots if s.kind != "reserved"}
        self.simple_encode = all(type(s) is _NumSlot and s.check_codes is None and s.check_range is None
                                 for s in slots)
        self.name_defaults = tuple((s.name, s.default()) for s in slots)
        #: generated fast paths (None where switched off or not applicable): a decoder into the
        #: struct's dict, a whole-struct value builder, (checked, unchecked) packers taking the
        #: struct's mapping or exactly the chunk's fields (see fastpath.chunk_packer)
        self.fast_decode = self.fast_value = self.fast_get = self.fast_exact = self.fast_parts = None
        if fastpath.STATE.enabled:
            self.fast_decode, self.fast_value = fastpath.chunk_decoders(self)
            self.fast_get = fastpath.chunk_packer(self, exact=False)
            self.fast_exact = fastpath.chunk_packer(self, exact=True)

    # decode ----------------------------------------------------------------------------------
    def decode(self, ds: DecodeState, pos: int, obj: dict, scope: tuple, prefix: str) -> int:
        end = pos + self.size
        if end > ds.end:
            return self._decode_partial(ds, pos, obj, scope, prefix)
        if ds.spans is None and self.fast_decode is not None:
            return self.fast_decode(ds, pos, obj, scope, prefix)
        vals = self.struct.unpack_from(ds.buf, pos)
        obj.update(self.template)
        if self.plain_get is not None:
            got = self.plain_get(vals)
            if len(self.plain_names) == 1:
                obj[self.plain_names[0]] = got
            else:
                obj.update(zip(self.plain_names, got))
        for s in self.special:
            s.take(ds, vals, s.index, obj, scope, pos, prefix)
        if ds.spans is not None:
            for s in self.slots:
                s.span(ds, pos, obj, prefix)
        return end

    def _decode_partial(self, ds, pos, obj, scope, prefix):
        for s in self.slots:
            p = pos + s.rel
            if p + s.size > ds.end:
                ds.truncated(p, s.size, prefix + s.name)
            s.take(ds, s.single.unpack_from(ds.buf, p), 0, obj, scope, pos, prefix)
            if ds.spans is not None:
                s.span(ds, pos, obj, prefix)
        return pos + self.size  # not reached: the data ended inside this chunk

    # encode ----------------------------------------------------------------------------------
    def encode(self, es: EncodeState, value: Mapping, scope: tuple, out: bytearray, prefix: str) -> None:
        if self.fast_get is not None and not es.keep_counts:
            data = self.fast_get[es.unchecked](value)
            if data is not None:
                out += data
                return
        if self.simple_encode:
            get = value.get
            args = [get(n, d) for n, d in self.name_defaults]
        else:
            args = []
            for s in self.slots:
                s.put(es, args, value, scope, prefix)
        try:
            out += self.struct.pack(*args)
        except (st.error, OverflowError, TypeError):
            self._explain_pack_error(value, prefix)
            raise

    def _explain_pack_error(self, value: Mapping, prefix: str) -> None:
        for s in self.slots:
            if isinstance(s, (_NumSlot,)) and not isinstance(s, _CountSlot):
                v = value.get(s.name)
                check_number(prefix + s.name, s.code, s.meta, s.default() if v is None else v)
        raise refused(prefix or "body", QT_TRANSLATE_NOOP(
            "kctool.protocol", "{path}: values do not fit the layout"), field=None)




