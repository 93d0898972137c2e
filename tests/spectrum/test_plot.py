"""The Fig. 3-like figure: PNG or SVG bytes (no file written by the core), matplotlib optional."""

import builtins

import pytest

from footcheck.spectrum import pseudo_force_spectrum
from footcheck.spectrum.plot import PlotUnavailableError, figure_format, plot_spectrum


@pytest.fixture(scope="module")
def small():
    return pseudo_force_spectrum([1.0, 1.8, 3.0, 4.0, 6.0, 8.0, 10.0], [0.01, 0.05])


@pytest.mark.parametrize(("fmt", "magic"), [("png", b"\x89PNG"), ("svg", b"<?xml")])
def test_figure_bytes_by_format(small, fmt, magic):
    pytest.importorskip("matplotlib")
    assert plot_spectrum(small, fmt).startswith(magic)


def test_svg_has_axis_labels_with_units(small):
    pytest.importorskip("matplotlib")
    text = plot_spectrum(small, "svg").decode()
    assert "Hz" in text and "(N)" in text


@pytest.mark.parametrize(("name", "fmt"), [("a.png", "png"), ("b.SVG", "svg")])
def test_format_from_file_name(name, fmt):
    assert figure_format(name) == fmt


def test_unknown_extension(small):
    with pytest.raises(ValueError, match=r"\.png, \.svg"):
        figure_format("fig.pdf")
    with pytest.raises(ValueError, match="png, svg"):
        plot_spectrum(small, "pdf")


def test_missing_matplotlib_raises_clear_error(small, monkeypatch):
    real_import = builtins.__import__

    def no_mpl(name, *args, **kwargs):
        if name == "matplotlib" or name.startswith("matplotlib."):
            raise ImportError("No module named 'matplotlib'")
        return real_import(name, *args, **kwargs)

    monkeypatch.setattr(builtins, "__import__", no_mpl)
    with pytest.raises(PlotUnavailableError, match="pip install"):
        plot_spectrum(small, "png")
    assert issubclass(PlotUnavailableError, ImportError)
