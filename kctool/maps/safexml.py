"""The one way kctool hands map bytes to lxml (a tree, a stream of top-level elements, or a
parser target's callbacks), hardened against hostile files.

No DTD is loaded, no entity is expanded, nothing is fetched (network or local), libxml2's
size and depth safety limits stay on (``huge_tree=False``), and a document that declares a
DOCTYPE at all is refused: `.xmap` files never carry one, and refusing it closes XXE, external
DTDs and entity-expansion bombs in one rule. Every failure is a MapFileError naming file and
line. (A parser target is told of a DOCTYPE by its ``doctype`` callback, and the fast reader
never sees one: its byte scan refuses any ``<!``, see kctool/maps/markup.py.)
"""

from __future__ import annotations

import io
import os
import re
from collections.abc import Iterator
from pathlib import Path

from lxml import etree

from kctool.maps.errors import MapFileError
from kctool.maps.model import TOP_LEVEL_TAGS

#: Files above this are refused before any byte is parsed (override per call / --max-size).
DEFAULT_MAX_BYTES = 100 * 1024 * 1024


class _RefuseResolver(etree.Resolver):
    """Answers every external fetch libxml2 might still attempt with an empty document."""

    def resolve(self, system_url, public_id, context):  # noqa: ANN001 - lxml's signature
        return self.resolve_string("", context)


_HARDENED = dict(
    resolve_entities=False,
    no_network=True,
    load_dtd=False,
    dtd_validation=False,
    huge_tree=False,
    collect_ids=False,
    remove_blank_text=False,
    remove_comments=False,
    remove_pis=False,
    strip_cdata=False,
)

#: Tags that occur only inside top-level map elements. Streaming skips them without asking
#: for their parent; a top-level element with one of these names is ignored by the model
#: (the writer still keeps it, as it keeps everything it is not told to change).
NESTED_TAGS = frozenset({
    "pos", "start_pos", "end_pos", "control1_pos", "control2_pos", "property",
    "original_path", "posgroup", "param", "request_devices", "min_pos", "max_pos",
})


def _parser(target: object | None = None) -> etree.XMLParser:
    # A fresh parser per call: lxml parsers keep state and are not safe to share across threads.
    parser = etree.XMLParser(target=target, **_HARDENED) if target is not None else etree.XMLParser(**_HARDENED)
    parser.resolvers.add(_RefuseResolver())
    return parser


def target_parser(target: object) -> etree.XMLParser:
    """A parser with the same hardened options that builds no tree: it calls `target`'s
    ``start(tag, attrib)``, ``end(tag)``, ``doctype(…)`` and ``close()`` (lxml's
    parser-target interface; see kctool/maps/fastparse.py). Call `precheck` on the bytes
    first, and give the target a ``doctype`` that refuses: the tree's docinfo check does not
    exist here. A target parser does not raise for namespace errors; its ``error_log`` has
    them."""
    return _parser(target)


def _mb(n: int) -> str:
    return f"{n / (1024 * 1024):.1f} MB"


def read_limited(path: str | os.PathLike[str], max_bytes: int = DEFAULT_MAX_BYTES) -> bytes:
    """The file's bytes, refusing files over `max_bytes` before reading them."""
    name = str(path)
    try:
        size = os.stat(path).st_size
        if Path(path).is_dir():
            raise MapFileError("is a directory, not a map file", path=name)
        if size > max_bytes:
            raise MapFileError(
                f"file is {_mb(size)}; map files over {_mb(max_bytes)} are refused "
                "(raise the limit with --max-size if this map is genuine)",
                path=name,
            )
        with open(path, "rb") as fh:
            data = fh.read(max_bytes + 1)  # the file may grow between stat and read
    except FileNotFoundError:
        raise MapFileError("no such file", path=name) from None
    except PermissionError:
        raise MapFileError("permission denied", path=name) from None
    except IsADirectoryError:
        raise MapFileError("is a directory, not a map file", path=name) from None
    except OSError as exc:
        raise MapFileError(f"cannot read: {exc.strerror or exc}", path=name) from None
    if len(data) > max_bytes:
        raise MapFileError(f"file grew past the {_mb(max_bytes)} limit while reading", path=name)
    return data


_WHERE = re.compile(r",? line \d+, column \d+\s*$")
_DOCTYPE = b"<!DOCTYPE"


def _line_of(data: bytes, offset: int) -> int:
    return data.count(b"\n", 0, offset) + 1


def precheck(data: bytes, source: str, max_bytes: int) -> None:
    """Refuse, before any parsing, data over `max_bytes`, empty data and (in an
    ASCII-compatible encoding) a DOCTYPE near the start."""
    if len(data) > max_bytes:
        raise MapFileError(
            f"map data is {_mb(len(data))}; more than {_mb(max_bytes)} is refused", path=source
        )
    if not data or data.isspace():  # as `not data.strip()`, without copying the data
        raise MapFileError("file is empty", path=source)
    # Cheap early refusal for ASCII-compatible encodings; the docinfo check below covers the rest.
    at = data.find(_DOCTYPE, 0, 1 << 16)
    if at >= 0:
        raise _doctype_error(source, _line_of(data, at))


def _syntax_error(exc: etree.XMLSyntaxError, source: str) -> MapFileError:
    msg = _WHERE.sub("", str(exc.msg or exc)).strip()
    col = exc.position[1] if exc.position else None
    where = f" (column {col})" if col else ""
    hint = ""
    if "encoding" in msg.lower() or "utf-8" in msg.lower():
        hint = "; save the map as UTF-8 or declare its encoding in <?xml … encoding=…?>"
    return MapFileError(
        f"not well-formed XML: {msg}{where}{hint}", path=source, line=exc.lineno or None
    )


def _check_doctype(root: etree._Element, source: str) -> None:
    docinfo = root.getroottree().docinfo
    if docinfo.doctype or docinfo.internalDTD is not None or docinfo.externalDTD is not None:
        raise _doctype_error(source, 1)


def parse_document(
    data: bytes, *, source: str = "<memory>", max_bytes: int = DEFAULT_MAX_BYTES
) -> etree._Element:
    """Parse `data` into its whole tree (for the writer), or raise MapFileError."""
    precheck(data, source, max_bytes)
    try:
        root = etree.fromstring(data, _parser())
    except etree.XMLSyntaxError as exc:
        raise _syntax_error(exc, source) from None
    except (ValueError, LookupError) as exc:  # e.g. an unknown encoding name
        raise MapFileError(f"cannot decode: {exc}", path=source) from None
    _check_doctype(root, source)
    return root


def top_level(root: etree._Element) -> list[etree._Element]:
    """The root's element children as `iter_top_level` counts them (its `index`)."""
    return [c for c in root if isinstance(c.tag, str) and c.tag not in NESTED_TAGS]


#: Top-level tags the stream asks libxml2 for; anything else at top level (unknown or oddly
#: cased elements) is found between them and yielded too.
KNOWN_TOP = TOP_LEVEL_TAGS


def iter_top_level(
    data: bytes, *, source: str = "<memory>", max_bytes: int = DEFAULT_MAX_BYTES
) -> Iterator[tuple[etree._Element, int, etree._Element]]:
    """Stream ``(root, index, element)`` for each top-level element, complete with its
    subtree, freeing each once the caller moves on — a 30 MB map never sits in memory as a
    400 MB libxml2 tree. ``index`` counts as `top_level` does; the first item has index -1
    and is the root itself, so the caller can check it before any work. Raises MapFileError
    for anything unsafe or malformed."""
    precheck(data, source, max_bytes)
    events = etree.iterparse(io.BytesIO(data), events=("end",), tag=KNOWN_TOP, **_HARDENED)
    events.resolvers.add(_RefuseResolver())
    root = None
    last = None  # the known element handled last (its cleared shell stays as root[0])
    index = 0
    nested = NESTED_TAGS
    try:
        for _, el in events:
            if root is None:
                root = el.getroottree().getroot()
                _check_doctype(root, source)
                yield root, -1, root
            if el.getparent() is not root:
                continue  # a known tag nested somewhere odd: part of its parent
            prev = el.getprevious()
            if prev is last:  # the usual case: nothing in between, and root[0] is `last`
                yield root, index, el
                index += 1
                el.clear()
                if prev is not None:
                    del root[0]
                last = el
                continue
            # libxml2 reads ahead, so look back from `el` (not at the root's end) for
            # unknown or oddly cased elements since the last known one.
            between = []
            while prev is not None and prev is not last:
                between.append(prev)
                prev = prev.getprevious()
            for other in reversed(between):
                if isinstance(other.tag, str) and other.tag not in nested:
                    yield root, index, other
                    index += 1
            yield root, index, el
            index += 1
            el.clear()
            while el.getprevious() is not None:
                del root[0]
            last = el
        if root is None:
            root = events.root
            _check_doctype(root, source)
            yield root, -1, root
            rest = list(root)
        else:
            rest = list(last.itersiblings()) if last is not None else []
        for other in rest:
            if isinstance(other.tag, str) and other.tag not in nested:
                yield root, index, other
                index += 1
    except etree.XMLSyntaxError as exc:
        raise _syntax_error(exc, source) from None
    except (ValueError, LookupError) as exc:
        raise MapFileError(f"cannot decode: {exc}", path=source) from None


def _doctype_error(source: str, line: int) -> MapFileError:
    return MapFileError(
        "DOCTYPE declarations are refused in map files (no DTDs or entities, for safety)",
        path=source,
        line=line,
        element="!DOCTYPE",
    )
