"""Spec models: layouts, defaults and the located error lines."""

import pytest

from footcheck.problem import build_problem
from footcheck.spec import SpecError, load_spec

BASE = """\
name: t
bridge:
{bridge}
methods: [allen-murray]
"""


def spec(bridge: str):
    return load_spec(BASE.format(bridge=bridge), "t.yaml")


def errors(bridge: str) -> list[str]:
    with pytest.raises(SpecError) as exc:
        spec(bridge)
    return [str(p) for p in exc.value.problems]


def test_single_span_shorthand_defaults():
    s = spec("  span: 30 m\n  EI: 5e9\n  mass: 1 t/m\n  damping: 1 %")
    p = build_problem(s)
    assert p.bridge.is_simple_span and p.bridge.span == 30 and p.bridge.mass == 1000
    assert p.bridge.beam.supports == ("pinned", "roller")
    assert p.load.weight == 700 and [h.dlf for h in p.load.harmonics] == [0.5, 0.2, 0.1, 0.05]


def test_continuous_spans_with_overrides():
    s = spec(
        "  spans: [20 m, {length: 30 m, mass: 1.2 t/m}]\n  E: 205 GPa\n  I: 0.02 m^4\n"
        "  mass: 1 t/m\n  damping: 1 %\n  supports: [pinned, roller, roller]\n"
        "  point_masses: [{at: 35 m, mass: 500 kg}]\n"
        "  added_masses: [{name: surfacing, mass: 0.1 t/m}]"
    )
    b = build_problem(s).bridge
    assert not b.is_simple_span
    assert [sp.length for sp in b.beam.spans] == [20, 30]
    assert [sp.mass_per_length for sp in b.beam.spans] == [1000, 1200]
    assert b.beam.distributed_masses[0].x_end == 50


@pytest.mark.parametrize(
    ("bridge", "where", "text"),
    [
        (
            "  span: 30 m\n  spans: [30 m]\n  EI: 5e9\n  mass: 1000\n  damping: 0.01",
            "t.yaml:2:1: error: bridge:",
            "one of them",
        ),
        (
            "  spans: [20 m, 30 m]\n  EI: 5e9\n  mass: 1000\n  damping: 0.01\n"
            "  supports: [pinned, roller]",
            "bridge:",
            "need 3 supports",
        ),
        (
            "  spans: [20 m, 30 m]\n  EI: 5e9\n  mass: 1000\n  damping: 0.01\n"
            "  supports: [free, free, fixed]",
            "bridge:",
            "first or last",
        ),
        (
            "  span: 30 m\n  EI: 5e9\n  mass: 1000\n  damping: 0.01\n  supports: [roller, free]",
            "bridge:",
            "mechanism",
        ),
        (
            "  span: 30 m\n  E: 205 GPa\n  mass: 1000\n  damping: 0.01",
            "bridge:",
            "stiffness missing",
        ),
        ("  span: 30 m\n  mass: 1000\n  damping: 0.01", "bridge:", "stiffness missing"),
        (
            "  span: 30 m\n  EI: 5e9\n  mass: 1000\n  damping: 0.01\n  supports: [pinned, hinge]",
            "t.yaml:7:22: error: bridge.supports.1:",
            "Input should be",
        ),
    ],
)
def test_layout_errors(bridge, where, text):
    (line,) = errors(bridge)
    assert where in line and text in line


def test_segment_takes_missing_values_from_its_span_then_the_bridge():
    # span 2 overrides mass; the segment in span 2 gives I only: E from the bridge, mass from
    # span 2 -> EI = 205e9 * 0.03 N m^2, m = 1200 kg/m
    s = spec(
        "  spans: [20 m, {length: 30 m, mass: 1.2 t/m}]\n  E: 205 GPa\n  I: 0.02 m^4\n"
        "  mass: 1 t/m\n  damping: 1 %\n  supports: [pinned, roller, roller]\n"
        "  segments: [{start: 25 m, end: 35 m, I: 0.03 m^4}]"
    )
    (g,) = build_problem(s).bridge.beam.segments
    assert g.flexural_stiffness == pytest.approx(205e9 * 0.03)
    assert g.mass_per_length == pytest.approx(1200.0)


def test_locate_all_gives_each_field_its_own_line_and_column() -> None:
    from footcheck.spec import locate, locate_all

    text = (
        "name: t\n"  # line 1
        "bridge:\n"
        "  spans: [30]\n"
        "methods:\n"
        "  - gsdf\n"  # line 5, col 5
        "  - mdf\n"  # line 6, col 5
        "criteria: [en1990]\n"  # line 7, the list at col 11
    )
    fields = ["methods.0", "methods.1", "criteria.0", "bridge.spans", "missing.key", ""]
    at = locate_all(text, fields)
    assert at["methods.0"] == (5, 5)
    assert at["methods.1"] == (6, 5)
    assert at["criteria.0"] == (7, 12)
    assert at["missing.key"] == (1, 1)  # no such key, no parent: the top of the file
    assert at == {f: locate(text, f) for f in fields}
