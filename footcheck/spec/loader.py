"""Parse spec text into a :class:`Spec`, mapping every problem to ``file:line:col``.

The YAML is composed once into PyYAML nodes; a table ``path -> (key mark, value
mark)`` is kept while the plain data is built, so that each pydantic error ``loc`` can
be pointed back at the node it concerns. No file I/O here: the caller reads the text.
"""

from __future__ import annotations

import difflib
import types
import typing
from dataclasses import dataclass

import yaml
from pydantic import BaseModel, ValidationError

from footcheck.spec.models import Spec

Path = tuple[str | int, ...]


@dataclass(frozen=True)
class Problem:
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

    def __init__(self, problems: list[Problem]):
        super().__init__("\n".join(str(p) for p in problems))
        self.problems = problems


@dataclass(frozen=True)
class _Marks:
    key: tuple[int, int] | None
    value: tuple[int, int]


def _pos(mark) -> tuple[int, int]:
    return mark.line + 1, mark.column + 1


def _build(node, path: Path, marks: dict, dup: list, key_mark=None):
    """Plain Python data from a composed node, recording marks and duplicate keys."""
    marks[path] = _Marks(key_mark, _pos(node.start_mark))
    if isinstance(node, yaml.MappingNode):
        out = {}
        for k_node, v_node in node.value:
            key = _scalar(k_node)
            if key in out:
                dup.append((path + (key,), _pos(k_node.start_mark)))
            out[key] = _build(v_node, path + (key,), marks, dup, _pos(k_node.start_mark))
        return out
    if isinstance(node, yaml.SequenceNode):
        return [_build(v, path + (i,), marks, dup) for i, v in enumerate(node.value)]
    return _scalar(node)


def _scalar(node):
    loader = yaml.SafeLoader("")
    if isinstance(node, yaml.ScalarNode):
        return loader.construct_object(node, deep=True)
    return loader.construct_object(node, deep=True)


def _model_at(path: Path) -> type[BaseModel] | None:
    """The pydantic model describing the mapping at ``path`` (for key suggestions)."""
    model: object = Spec
    for elem in path:
        if isinstance(elem, int):
            continue
        if not (isinstance(model, type) and issubclass(model, BaseModel)):
            return None
        field = model.model_fields.get(elem)
        if field is None:
            return None
        model = _find_model(field.annotation)
    return model if isinstance(model, type) and issubclass(model, BaseModel) else None


def _find_model(tp) -> type[BaseModel] | None:
    if isinstance(tp, type) and issubclass(tp, BaseModel):
        return tp
    for arg in typing.get_args(tp):
        if isinstance(arg, type | types.GenericAlias) or typing.get_args(arg):
            found = _find_model(arg)
            if found is not None:
                return found
    return None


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


def _message(err: dict, path: Path, exists: bool) -> str:
    kind = err["type"]
    if kind == "missing" and not exists:
        return "required field is missing"
    if kind == "extra_forbidden":
        model = _model_at(path[:-1])
        key = str(path[-1])
        if model is not None:
            valid = list(model.model_fields)
            near = difflib.get_close_matches(key, valid, n=1, cutoff=0.5)
            hint = f"did you mean {near[0]!r}? " if near else ""
            return f"unknown key {key!r}; {hint}valid keys: {', '.join(valid)}"
        return f"unknown key {key!r}"
    msg = err["msg"]
    for prefix in ("Value error, ", "Assertion failed, "):
        if msg.startswith(prefix):
            msg = msg[len(prefix):]
    if kind in ("float_parsing", "float_type", "int_parsing", "int_type", "string_type",
                "literal_error", "list_type", "tuple_type", "dict_type", "model_type",
                "bool_type", "bool_parsing", "too_short", "too_long", "int_from_float"):
        msg += f" (got {err.get('input')!r})"
    return msg


def _dotted(path: Path) -> str:
    return ".".join(str(p) for p in path)


def load_spec(text: str, filename: str = "<spec>") -> Spec:
    """Validate spec ``text``; raise :class:`SpecError` listing every problem.

    Parameters
    ----------
    text : str
        YAML document.
    filename : str
        Name used in error lines.
    """
    try:
        node = yaml.compose(text, Loader=yaml.SafeLoader)
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        line, col = _pos(mark) if mark else (1, 1)
        msg = f"YAML syntax error: {exc.problem or exc.context}"
        raise SpecError([Problem(filename, line, col, "", msg)]) from None
    except yaml.YAMLError as exc:
        raise SpecError([Problem(filename, 1, 1, "", f"YAML error: {exc}")]) from None
    if node is None:
        raise SpecError([Problem(filename, 1, 1, "", "the file is empty; expected a mapping")])
    marks: dict[Path, _Marks] = {}
    dup: list = []
    try:
        data = _build(node, (), marks, dup)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        line, col = _pos(mark) if mark else (1, 1)
        raise SpecError([Problem(filename, line, col, "", f"YAML error: {exc}")]) from None
    problems = [Problem(filename, *pos, _dotted(p), "duplicate key") for p, pos in dup]
    if not isinstance(data, dict):
        line, col = marks[()].value
        problems.append(Problem(filename, line, col, "",
                                f"expected a mapping at the top level, got {type(data).__name__}"))
        raise SpecError(problems)
    try:
        spec = Spec.model_validate(data)
    except ValidationError as exc:
        for err in exc.errors():
            path, exists = _resolve(err["loc"], data)
            if exists:
                m = marks.get(path, marks[()])
                pos = m.key if err["type"] == "extra_forbidden" and m.key else m.value
            else:
                pos = marks.get(path[:-1], marks[()]).value
            problems.append(Problem(filename, *pos, _dotted(path), _message(err, path, exists)))
        problems.sort(key=lambda p: (p.line, p.col))
        raise SpecError(problems) from None
    if problems:
        raise SpecError(problems)
    return spec
