"""Where the tags of a map file are, found in its bytes before it is parsed: each start tag's
depth, and the line of each top-level element (what a parser target is not told).

Vectorised (numpy, a few passes at memory speed over the bytes): the positions of every
``<``, ``>`` and newline. That is exact when every ``<`` starts a tag and every ``>`` ends
one — `structure` checks it and returns None otherwise:

- no ``<!`` (comment, CDATA section, DOCTYPE) and no ``<?`` but the XML declaration at the
  start (a processing instruction may hold any text);
- as many ``>`` as ``<``, alternating: a raw ``>`` in text or in an attribute value (legal
  XML, written as ``&gt;`` by every tool we know) would be one more;
- an encoding in which those bytes mean only themselves: UTF-8 (also undeclared) and the
  code pages of the field (GBK, GB18030, Big5, Shift_JIS, EUC, Latin-1, …) never use the bytes
  ``<``, ``>``, ``/``, ``?``, ``!`` or newline inside a multi-byte character; UTF-16/32 (a NUL
  among the first bytes) and stateful encodings such as ISO-2022-JP do, and any encoding not
  on the list is left to the tree reader.

Then, in document order, a ``<`` followed by ``/`` is an end tag, any other (but the
declaration) a start tag, self-closing when its ``>`` follows a ``/``; a start tag's depth is
the start tags opened before it minus the end tags (and self-closings) before it. A start tag's
line is libxml2's ``sourceline``: the line of the ``>`` closing it, newlines being ``\\n``
bytes only (libxml2 counts no lone ``\\r``). Unlike libxml2's own element lines, these stay
right past line 65535.

The parser checks the other half: it must see exactly as many start tags as found here, or the
file is read the slow way (`fastparse` does).
"""

from __future__ import annotations

import re

import numpy as np

__all__ = ["structure"]

_LT, _GT, _NL, _SLASH, _QUERY, _BANG = b"<>\n/?!"


def structure(data: bytes) -> tuple[list[int], list[int]] | None:
    """``(depths, top_lines)``: the depth of each start tag in document order (the root 0,
    its children 1, …) and the line of each depth-1 start tag; None when the bytes are not
    plain enough for this to be exact (see the module docstring)."""
    if not data or 0 in data[:4] or not _plain_encoding(data):
        return None
    arr = np.frombuffer(data, dtype=np.uint8)
    lt, gt, newlines = (_positions(arr, byte) for byte in (_LT, _GT, _NL))
    if not len(lt) or len(lt) != len(gt) or lt[-1] + 1 >= len(arr):
        return None
    if not (np.all(lt < gt) and np.all(gt[:-1] < lt[1:])):
        return None  # a '>' in text or a value, where one '<' … '>' should follow the other
    after = arr[lt + 1]
    if np.any(after == _BANG):
        return None
    query = after == _QUERY
    if query.any() and (np.count_nonzero(query) > 1 or not query[0] or lt[0] > 3):
        return None  # a processing instruction, or a declaration not at the start
    end_tag = after == _SLASH
    start = ~(end_tag | query)
    self_closing = start & (arr[gt - 1] == _SLASH)
    # +1 a start tag left open, -1 an end tag, 0 a self-closing tag or the declaration
    step = start.astype(np.int32) - end_tag - self_closing
    depth = (np.cumsum(step, dtype=np.int32) - step)[start]
    top = np.flatnonzero(depth == 1)
    lines = np.searchsorted(newlines, gt[start][top]) + 1
    return depth.tolist(), lines.tolist()


_DECLARED = re.compile(rb"^(?:\xef\xbb\xbf)?<\?xml[^>]*?encoding\s*=\s*[\"']([A-Za-z0-9._:-]+)[\"']")
#: declared encodings whose multi-byte characters never contain a markup byte (lower case)
_PLAIN_ENCODINGS = frozenset({
    "utf-8", "utf8", "us-ascii", "ascii", "iso-8859-1", "latin-1", "latin1", "iso-8859-15", "windows-1252",
    "cp1252", "gbk", "gb2312", "gb18030", "cp936", "big5", "big5-hkscs", "shift_jis", "shift-jis", "sjis",
    "cp932", "windows-31j", "euc-jp", "euc-kr", "euc-cn", "cp949",
})


def _plain_encoding(data: bytes) -> bool:
    found = _DECLARED.match(data[:200])
    return found is None or found.group(1).decode("ascii").lower() in _PLAIN_ENCODINGS


#: bytes compared at a time: the comparison's temporary stays small (not one bool per byte of
#: a 30 MB file at once)
_CHUNK = 1 << 20


def _positions(arr: np.ndarray, byte: int) -> np.ndarray:
    """Where `byte` occurs in `arr`, ascending (int32 offsets when they fit)."""
    kind = np.int32 if len(arr) < 1 << 31 else np.int64
    parts = [np.flatnonzero(arr[at:at + _CHUNK] == byte).astype(kind) + kind(at)
             for at in range(0, len(arr), _CHUNK)]
    return np.concatenate(parts) if parts else np.zeros(0, dtype=kind)
