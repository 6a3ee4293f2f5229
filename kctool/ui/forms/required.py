"""Which target fields a request still lacks, from the registry's `Required` declarations.

`missing_required(info, body)` walks a request's schema with its values and returns the codec
paths of fields declared ``required`` (always, or for the mode their siblings select — 0x16
"to a point" needs a point id, a specified path needs its point ids, a variable its name) that
are empty. The widgets decide nothing: the declaration in ``kctool/protocol/commands`` does.
"""

from __future__ import annotations

from typing import Any

from kctool.protocol.meta import Required
from kctool.protocol.schema import StructInfo, VariantInfo, pick_case


def missing_required(info: StructInfo, value: Any, prefix: str = "", parent_scope: tuple | None = None
                     ) -> list[str]:
    """Paths (``point_id``, ``segments[2].tag_id``) of required fields left empty."""
    if not isinstance(value, dict):
        return []
    scope = (value, parent_scope)
    out: list[str] = []
    for f in info.fields:
        v = value.get(f.name)
        path = prefix + f.name
        req = f.meta.required
        if req is not None and req.applies(value) and Required.missing(v):
            out.append(path)
        if f.shape == "struct" and f.struct is not None:
            out.extend(missing_required(f.struct, v, path + ".", scope))
        elif f.shape == "variant" and f.variant is not None:
            case = pick_case(f.variant, scope)
            if case is not None:
                out.extend(missing_required(case, v, path + ".", scope))
        elif f.shape == "table" and isinstance(v, list):
            for i, item in enumerate(v):
                el = f.element
                if isinstance(el, VariantInfo):
                    el = pick_case(el, scope)
                if isinstance(el, StructInfo):
                    out.extend(missing_required(el, item, f"{path}[{i}].", scope))
    return out
