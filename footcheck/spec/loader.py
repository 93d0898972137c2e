"""Parse spec text into a :class:`Spec`, mapping every problem to ``file:line:col``.

The YAML is composed once into PyYAML nodes; a table ``path -> (key mark, value
mark)`` is kept while the plain data is built, so that each pydantic error ``loc`` can
be pointed back at the node it concerns. No file I/O here: the caller reads the text.
"""

from __future__ import annotations

import math
import re
import types
import typing
from collections.abc import Iterable
from dataclasses import dataclass

import yaml
from pydantic import BaseModel, ValidationError

from footcheck.spec.models import Spec
from footcheck.units import short_repr

Path = tuple[str | int, ...]

#: the most YAML nodes a spec may hold once its aliases are expanded
MAX_NODES = 10_000
#: the most alias uses (``*name``) in one spec
MAX_ALIASES = 100
#: the deepest nesting of mappings and lists
MAX_DEPTH = 30


class _LimitError(yaml.MarkedYAMLError):
    """A spec beyond one of the bounds above (raised while composing, before any value is
    built)."""


def _implicit(tag: str, pattern: str, first: str) -> tuple:
    return tag, re.compile(pattern, re.X), list(first)


class _Resolver(yaml.resolver.BaseResolver):
    """Plain scalars read as YAML 1.2's core schema says, minus its surprises: null,
    true/false, decimal integers and decimal floats (with .inf and .nan); everything else is
    text. So ``1:30`` is the text '1:30' (not 90), ``yes`` is 'yes', ``0o17`` and ``0x10``
    are text, ``1_000`` is text; a text where a number is expected is an error there."""


for _tag, _pattern, _first in (
    _implicit("tag:yaml.org,2002:null", r"^(?:~|null|Null|NULL|)$", "~nN"),
    _implicit("tag:yaml.org,2002:bool", r"^(?:true|True|TRUE|false|False|FALSE)$", "tTfF"),
    _implicit("tag:yaml.org,2002:int", r"^[-+]?[0-9]{1,100}$", "-+0123456789"),
    _implicit(
        "tag:yaml.org,2002:float",
        r"""^(?:[-+]?(?:\.[0-9]+|[0-9]+(?:\.[0-9]*)?)(?:[eE][-+]?[0-9]+)?
        |[-+]?\.(?:inf|Inf|INF)|\.(?:nan|NaN|NAN))$""",
        "-+0123456789.",
    ),
):
    _Resolver.add_implicit_resolver(_tag, _pattern, _first)
_Resolver.yaml_implicit_resolvers.setdefault("", [])  # the null of an empty value


class _Loader(
    yaml.reader.Reader, yaml.scanner.Scanner, yaml.parser.Parser, yaml.composer.Composer, _Resolver
):
    """A composer that refuses tags and counts nodes, aliases and depth while composing."""

    def __init__(self, stream: str):
        yaml.reader.Reader.__init__(self, stream)
        yaml.scanner.Scanner.__init__(self)
        yaml.parser.Parser.__init__(self)
        yaml.composer.Composer.__init__(self)
        _Resolver.__init__(self)
        self._depth = 0
        self._nodes = 0
        self._aliases = 0

    def compose_node(self, parent, index):
        event = self.peek_event()
        mark = event.start_mark
        if isinstance(event, yaml.AliasEvent):
            self._aliases += 1
            if self._aliases > MAX_ALIASES:
                raise _LimitError(None, None, f"YAML error: more than {MAX_ALIASES} aliases", mark)
            return super().compose_node(parent, index)
        tag = getattr(event, "tag", None)
        if tag not in (None, "!"):
            raise _LimitError(
                None,
                None,
                f"YAML error: tag {_short_tag(tag)!r} is not read (footcheck reads no YAML "
                "tags); write the value plainly, quoted if it is text",
                mark,
            )
        self._nodes += 1
        if self._nodes > MAX_NODES:
            raise _LimitError(
                None, None, f"YAML error: more than {MAX_NODES} values in one spec", mark
            )
        self._depth += 1
        if self._depth > MAX_DEPTH:
            raise _LimitError(
                None, None, f"YAML error: nested deeper than {MAX_DEPTH} levels", mark
            )
        try:
            return super().compose_node(parent, index)
        finally:
            self._depth -= 1


_BREAK = re.compile("\r\n|[\n\r\x85\u2028\u2029]")  # the line breaks YAML counts


def _line_col(text: str, position: int) -> tuple[int, int]:
    """1-based line and column of character ``position``, with YAML's line breaks."""
    breaks = list(_BREAK.finditer(text, 0, position))
    start = breaks[-1].end() if breaks else 0
    return len(breaks) + 1, position - start + 1


def _short_tag(tag: str) -> str:
    tag = tag.replace("tag:yaml.org,2002:", "!!")
    return tag if len(tag) <= 40 else tag[:37] + "..."


def _compose(text: str):
    loader = _Loader(text)
    try:
        return loader.get_single_node()
    finally:
        loader.dispose()


@dataclass(frozen=True)
class InputProblem:
    """One input problem, located in its file (line and column 1-based)."""

    file: str
    line: int
    col: int
    path: str  # dotted, "" for the whole document
    message: str

    def __str__(self) -> str:
        where = f"{self.path}: " if self.path else ""
        return f"{self.file}:{self.line}:{self.col}: error: {where}{self.message}"


class SpecError(Exception):
    """Raised with every problem found in one spec."""

    def __init__(self, problems: list[InputProblem]):
        super().__init__("\n".join(str(p) for p in problems))
        self.problems = problems


@dataclass(frozen=True)
class _Marks:
    key: tuple[int, int] | None
    value: tuple[int, int]
    mapping: bool = False


def _pos(mark) -> tuple[int, int]:
    return mark.line + 1, mark.column + 1


class _Budget:
    """Counts the nodes built, so that aliases cannot expand a small file into a huge one."""

    def __init__(self) -> None:
        self.left = MAX_NODES

    def take(self, node) -> None:
        self.left -= 1
        if self.left < 0:
            raise _LimitError(
                None,
                None,
                f"YAML error: the aliases expand to more than {MAX_NODES} values",
                node.start_mark,
            )


def _build(node, path: Path, marks: dict, dup: list, key_mark=None, budget=None):
    """Plain Python data from a composed node, recording marks and key problems.

    ``dup`` collects ``(path, (line, col), message)`` for duplicate and non-string keys.
    """
    budget = budget or _Budget()
    budget.take(node)
    marks[path] = _Marks(key_mark, _pos(node.start_mark), isinstance(node, yaml.MappingNode))
    if isinstance(node, yaml.MappingNode):
        out = {}
        for k_node, v_node in node.value:
            key = _scalar(k_node) if isinstance(k_node, yaml.ScalarNode) else None
            kpos = _pos(k_node.start_mark)
            if not isinstance(key, str):
                got = (
                    repr(k_node.value)
                    if isinstance(k_node, yaml.ScalarNode)
                    else "a list"
                    if isinstance(k_node, yaml.SequenceNode)
                    else "a mapping"
                )
                dup.append((path, kpos, f"keys must be strings, got {got}"))
                continue
            if key in out:
                first = marks[path + (key,)].key
                dup.append(
                    (path + (key,), kpos, f"duplicate key {key!r} (first given on line {first[0]})")
                )
            out[key] = _build(v_node, path + (key,), marks, dup, kpos, budget)
        return out
    if isinstance(node, yaml.SequenceNode):
        return [_build(v, path + (i,), marks, dup, None, budget) for i, v in enumerate(node.value)]
    return _scalar(node)


def _scalar(node):
    """The value of a scalar node as :class:`_Resolver` tagged it."""
    tag, text = node.tag, node.value
    if tag == "tag:yaml.org,2002:null":
        return None
    if tag == "tag:yaml.org,2002:bool":
        return text.lower() == "true"
    if tag == "tag:yaml.org,2002:int":
        return int(text)
    if tag == "tag:yaml.org,2002:float":
        low = text.lower().lstrip("+")
        if low in (".inf", "-.inf"):
            return -math.inf if low.startswith("-") else math.inf
        if low == ".nan":
            return math.nan
        return float(text)
    return text


def _model_at(path: Path, data=None) -> type[BaseModel] | None:
    """The pydantic model describing the mapping at ``path`` (for key suggestions).

    Where a list holds a union of models (``codes:``), ``data`` picks the member whose
    literal fields (its ``code``) match the item.
    """
    models: list[type[BaseModel]] = [Spec]
    item = data
    for elem in path:
        if isinstance(elem, int):
            item = item[elem] if isinstance(item, list) and 0 <= elem < len(item) else None
            continue
        model = _pick(models, item)
        field = model.model_fields.get(elem) if model is not None else None
        if field is None:
            return None
        models = _models_in(field.annotation)
        item = item.get(elem) if isinstance(item, dict) else None
    return _pick(models, item)


def _models_in(tp) -> list[type[BaseModel]]:
    if isinstance(tp, type) and issubclass(tp, BaseModel):
        return [tp]
    out: list[type[BaseModel]] = []
    for arg in typing.get_args(tp):
        if isinstance(arg, type | types.GenericAlias) or typing.get_args(arg):
            out += [m for m in _models_in(arg) if m not in out]
    return out


def _pick(models: list[type[BaseModel]], item) -> type[BaseModel] | None:
    """The first of ``models``, or the one whose one-value literal fields match ``item``."""
    if len(models) > 1 and isinstance(item, dict):
        for m in models:
            lits = {
                k: typing.get_args(f.annotation)
                for k, f in m.model_fields.items()
                if typing.get_origin(f.annotation) is typing.Literal
                and len(typing.get_args(f.annotation)) == 1
            }
            if lits and all(item.get(k) in v for k, v in lits.items()):
                return m
    return models[0] if models else None


def _keys(model: type[BaseModel]) -> list[str]:
    """The keys a mapping of ``model`` takes (a field's alias where it has one)."""
    return [f.alias or name for name, f in model.model_fields.items()]


def _resolve(loc: tuple, data) -> tuple[Path, bool]:
    """Keep the elements of a pydantic ``loc`` that address the data (drop union tags).

    Returns the path and whether its last element exists in the data.
    """
    path: list[str | int] = []
    cur = data
    for i, elem in enumerate(loc):
        if isinstance(cur, dict) and elem in cur:
            path.append(elem)
            cur = cur[elem]
        elif isinstance(cur, list) and isinstance(elem, int) and 0 <= elem < len(cur):
            path.append(elem)
            cur = cur[elem]
        elif i == len(loc) - 1 and isinstance(elem, str) and isinstance(cur, dict):
            path.append(elem)  # a missing key
            return tuple(path), False
    return tuple(path), True


def _message(err: dict, path: Path, exists: bool, data=None) -> str:
    kind = err["type"]
    if kind == "missing" and not exists:
        return "required field is missing"
    if kind == "extra_forbidden":
        model = _model_at(path[:-1], data)
        key = str(path[-1])
        if model is not None:
            valid = _keys(model)
            near = _near_keys(path, data)
            hint = f"did you mean {near[0]!r}? " if near else ""
            return f"unknown key {key!r}; {hint}valid keys: {', '.join(valid)}"
        return f"unknown key {key!r}"
    msg = err["msg"]
    for prefix in ("Value error, ", "Assertion failed, "):
        if msg.startswith(prefix):
            msg = msg[len(prefix) :]
    if kind in (
        "float_parsing",
        "float_type",
        "int_parsing",
        "int_type",
        "string_type",
        "literal_error",
        "list_type",
        "tuple_type",
        "dict_type",
        "model_type",
        "bool_type",
        "bool_parsing",
        "too_short",
        "too_long",
        "int_from_float",
    ):
        msg += f" (got {short_repr(err.get('input'), 60)})"
    return msg


def _near_keys(path: Path, data=None) -> list[str]:
    """The valid key nearest the unknown key at ``path`` (empty list if none)."""
    model = _model_at(path[:-1], data)
    if model is None:
        return []
    import difflib  # only on an error: not paid by every valid spec

    return difflib.get_close_matches(str(path[-1]), _keys(model), n=1, cutoff=0.5)


def _get(data, path: Path):
    for elem in path:
        data = data[elem]
    return data


def _named_path(msg: str, data) -> tuple[Path, str]:
    """Split ``"@a.b.0: text"`` into the existing part of path ``a.b.0`` and ``text``."""
    head, _, text = msg[1:].partition(": ")
    want = tuple(int(p) if p.isdigit() else p for p in head.split("."))
    return _resolve(want, data)[0], text


def position(marks: dict, path: Path) -> tuple[int, int]:
    """Line and column of the value at ``path``, or of its nearest existing parent."""
    while path and path not in marks:
        path = path[:-1]
    m = marks.get(path, marks[()])
    if not path:
        return 1, 1
    return m.key if m.mapping and m.key else m.value  # a section by its key, as above


def locate(text: str, dotted: str) -> tuple[int, int]:
    """Line and column of field ``dotted`` (e.g. ``analysis.time_step``) in spec ``text``.

    Used to place errors found after validation (:class:`footcheck.errors.ModelError`).
    """
    return locate_all(text, [dotted])[dotted]


def locate_all(text: str, fields: Iterable[str]) -> dict[str, tuple[int, int]]:
    """Line and column of each field of ``fields`` (dotted, as :func:`locate`), the text
    composed once."""
    marks: dict = {}
    _build(_compose(text), (), marks, [])
    return {
        dotted: position(
            marks, tuple(int(p) if p.isdigit() else p for p in dotted.split(".")) if dotted else ()
        )
        for dotted in fields
    }


def _dotted(path: Path) -> str:
    return ".".join(str(p) for p in path)


def load_spec(text: str, filename: str = "<spec>", defaults: dict | None = None) -> Spec:
    """Validate spec ``text``; raise :class:`SpecError` listing every problem.

    Parameters
    ----------
    text : str
        YAML document.
    filename : str
        Name used in error lines.
    defaults : dict, optional
        Project-configuration values for keys the spec does not give
        (:func:`footcheck.spec.defaults.merge_defaults`; the spec's own keys win).
    """
    try:
        node = _compose(text)
    except _LimitError as exc:
        raise SpecError(
            [InputProblem(filename, *_pos(exc.problem_mark), "", exc.problem)]
        ) from None
    except yaml.reader.ReaderError as exc:  # a character YAML does not allow, e.g. NUL
        line, col = _line_col(text, exc.position)
        char = exc.character if isinstance(exc.character, int) else ord(exc.character)
        msg = f"YAML error: character U+{char:04X} is not allowed in a YAML file"
        raise SpecError([InputProblem(filename, line, col, "", msg)]) from None
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        line, col = _pos(mark) if mark else (1, 1)
        what = exc.problem or exc.context
        if exc.problem and exc.context and exc.problem.startswith("but "):
            what = f"{exc.context}, {exc.problem}"  # "expected a single document ..., but ..."
        msg = f"YAML syntax error: {what}"
        raise SpecError([InputProblem(filename, line, col, "", msg)]) from None
    except yaml.YAMLError as exc:
        raise SpecError([InputProblem(filename, 1, 1, "", f"YAML error: {exc}")]) from None
    if node is None:
        raise SpecError([InputProblem(filename, 1, 1, "", "the file is empty; expected a mapping")])
    marks: dict[Path, _Marks] = {}
    dup: list = []
    try:
        data = _build(node, (), marks, dup)
    except _LimitError as exc:
        raise SpecError(
            [InputProblem(filename, *_pos(exc.problem_mark), "", exc.problem)]
        ) from None
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        line, col = _pos(mark) if mark else (1, 1)
        what = getattr(exc, "problem", None) or str(exc).splitlines()[0]
        raise SpecError([InputProblem(filename, line, col, "", f"YAML error: {what}")]) from None
    problems = [InputProblem(filename, *pos, _dotted(p), msg) for p, pos, msg in dup]
    if not isinstance(data, dict):
        line, col = marks[()].value
        problems.append(
            InputProblem(
                filename,
                line,
                col,
                "",
                f"expected a mapping at the top level, got {type(data).__name__}",
            )
        )
        raise SpecError(problems)
    if defaults:
        from footcheck.spec.defaults import merge_defaults

        data, _ = merge_defaults(data, defaults)
    try:
        spec = Spec.model_validate(data)
    except ValidationError as exc:
        errors = [(err, *_resolve(err["loc"], data)) for err in exc.errors()]
        # A misspelt key ("mas") also makes its field ("mass") missing: one problem, one
        # line -- the unknown-key line, which suggests the field.
        suggested = {
            path[:-1] + (near,)
            for err, path, _ in errors
            if err["type"] == "extra_forbidden" and path
            for near in _near_keys(path, data)
        }
        for err, path, exists in errors:
            if err["type"] == "missing" and not exists and path in suggested:
                continue
            if exists:
                m = marks.get(path, marks[()])
                # a whole mapping (model-level error) is pointed at by its key, not by
                # its first child
                at_key = err["type"] == "extra_forbidden" or isinstance(_get(data, path), dict)
                pos = m.key if at_key and m.key else m.value
            else:
                m = marks.get(path[:-1], marks[()])
                pos = m.key or m.value  # the mapping that lacks the field, by its key
            msg = _message(err, path, exists, data)
            if msg.startswith("@"):  # a model-level check naming the field it concerns
                path, msg = _named_path(msg, data)
                pos = position(marks, path)
            problems.append(InputProblem(filename, *pos, _dotted(path), msg))
        problems.sort(key=lambda p: (p.line, p.col))
        raise SpecError(problems) from None
    if problems:
        raise SpecError(problems)
    return spec
