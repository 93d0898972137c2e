"""The Fig. 3-like figure: written as PNG or SVG, matplotlib optional."""

import builtins

import pytest

from footcheck.spectrum import pseudo_force_spectrum
from footcheck.spectrum.plot import PlotUnavailableError, plot_spectrum


@pytest.fixture(scope="module")
def small():
    return pseudo_force_spectrum([1.0, 1.8, 3.0, 4.0, 6.0, 8.0, 10.0], [0.01, 0.05])


@pytest.mark.parametrize(("suffix", "magic"), [(".png", b"\x89PNG"), (".svg", b"<?xml")])
def test_figure_written_by_extension(small, tmp_path, suffix, magic):
    pytest.importorskip("matplotlib")
    out = plot_spectrum(small, tmp_path / f"fig3{suffix}")
    assert out.read_bytes().startswith(magic)


def test_svg_has_axis_labels_with_units(small, tmp_path):
    pytest.importorskip("matplotlib")
    text = plot_spectrum(small, tmp_path / "f.svg").read_text()
    assert "Hz" in text and "(N)" in text


def test_unknown_extension(small, tmp_path):
    with pytest.raises(ValueError, match=r"\.png, \.svg"):
        plot_spectrum(small, tmp_path / "fig.pdf")


def test_missing_matplotlib_raises_clear_error(small, tmp_path, monkeypatch):
    real_import = builtins.__import__

    def no_mpl(name, *args, **kwargs):
        if name == "matplotlib" or name.startswith("matplotlib."):
            raise ImportError("No module named 'matplotlib'")
        return real_import(name, *args, **kwargs)

    monkeypatch.setattr(builtins, "__import__", no_mpl)
    with pytest.raises(PlotUnavailableError, match="pip install"):
        plot_spectrum(small, tmp_path / "fig.png")
    assert issubclass(PlotUnavailableError, ImportError)
