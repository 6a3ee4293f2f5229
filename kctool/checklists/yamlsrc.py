"""YAML read with the line of every key and item, for errors that say where.

PyYAML's composer keeps a mark (line, column) on every node; the constructor below keeps the
line of each mapping key and sequence item beside the value, so the loader can report
``first-drive.yaml:14`` for a field three levels down. Only YAML's safe types are built.
"""

from __future__ import annotations

from typing import Any

import yaml


class YMap(dict):
    """A mapping that remembers its own line and the line of each key (1-based)."""

    line: int = 0
    lines: dict

    def line_of(self, key: Any) -> int:
        return self.lines.get(key, self.line)


class YList(list):
    """A sequence that remembers its own line and each item's line (1-based)."""

    line: int = 0
    lines: list

    def line_of(self, index: int) -> int:
        return self.lines[index] if 0 <= index < len(self.lines) else self.line


class DuplicateKey(yaml.YAMLError):
    def __init__(self, key: Any, line: int) -> None:
        super().__init__(f"key '{key}' appears twice")
        self.key, self.line = key, line


class _Loader(yaml.SafeLoader):
    pass


def _map(loader: _Loader, node: yaml.MappingNode) -> YMap:
    loader.flatten_mapping(node)
    m = YMap()
    m.line = node.start_mark.line + 1
    m.lines = {}
    for k_node, v_node in node.value:
        key = loader.construct_object(k_node, deep=True)
        if isinstance(key, (list, dict)):
            raise DuplicateKey(key, k_node.start_mark.line + 1)
        if key in m:
            raise DuplicateKey(key, k_node.start_mark.line + 1)
        m[key] = loader.construct_object(v_node, deep=True)
        m.lines[key] = k_node.start_mark.line + 1
    return m


def _seq(loader: _Loader, node: yaml.SequenceNode) -> YList:
    s = YList(loader.construct_object(n, deep=True) for n in node.value)
    s.line = node.start_mark.line + 1
    s.lines = [n.start_mark.line + 1 for n in node.value]
    return s


_Loader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _map)
_Loader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_SEQUENCE_TAG, _seq)


class YamlSyntaxError(Exception):
    def __init__(self, message: str, line: int | None) -> None:
        super().__init__(message)
        self.line = line


#: values a document may hold once its aliases are followed (a checklist has hundreds; an
#: alias bomb — nine lists of nine aliases of the one before — has 9**9 and would never finish)
MAX_EXPANDED_NODES = 100_000


def _expanded_size(root: yaml.Node) -> int:
    """How many values the document holds with every alias followed: each node's size counted
    once (aliases share the node they name), so this takes time in the nodes, not the values.
    A YamlSyntaxError for an alias inside the collection it names (a value without end)."""
    sizes: dict[int, int] = {}
    open_: set[int] = set()  # collections whose children are being counted
    stack: list[tuple[yaml.Node, bool]] = [(root, False)]
    while stack:
        node, children_done = stack.pop()
        if isinstance(node, yaml.ScalarNode):
            sizes[id(node)] = 1
            continue
        kids = [n for pair in node.value for n in pair] if isinstance(node, yaml.MappingNode) else node.value
        if children_done:
            sizes[id(node)] = 1 + sum(sizes[id(k)] for k in kids)
            open_.discard(id(node))
            continue
        if id(node) in sizes:
            continue
        if id(node) in open_:
            raise YamlSyntaxError("not a checklist: an alias (*name) inside the collection it names",
                                  node.start_mark.line + 1)
        open_.add(id(node))
        stack.append((node, True))
        stack.extend((k, False) for k in kids)
    return sizes[id(root)]


def load_yaml(text: str) -> Any:
    """The document's value with YMap/YList containers; raises YamlSyntaxError with its line."""
    loader = None
    try:
        loader = _Loader(text)  # its reader refuses control characters at once
        root = loader.get_single_node()
        if root is None:
            return None
        if _expanded_size(root) > MAX_EXPANDED_NODES:
            raise YamlSyntaxError(f"not a checklist: with its aliases (*name) followed the file holds more "
                                  f"than {MAX_EXPANDED_NODES:,} values", root.start_mark.line + 1)
        return loader.construct_document(root)
    except DuplicateKey as exc:
        raise YamlSyntaxError(str(exc), exc.line) from None
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        what = " ".join(x for x in (exc.context, exc.problem) if x) or "not valid YAML"
        raise YamlSyntaxError(f"YAML syntax: {what}", mark.line + 1 if mark else None) from None
    except yaml.YAMLError as exc:
        raise YamlSyntaxError(f"YAML: {exc}", None) from None
    except RecursionError:  # PyYAML composes and builds nested collections recursively
        raise YamlSyntaxError("not a checklist: YAML nested thousands of levels deep", None) from None
    finally:
        if loader is not None:
            loader.dispose()
