"""The plots a person looks at first (issue #21 item 4), drawn by scripts/plot_post.py from the
CSV files fowtsim writes: each figure is inspected (its panels, axes and labels), not only written.
"""
import argparse
import math
import pathlib
import sys

import pytest

from conftest import SOURCE, run_cli

sys.path.insert(0, str(SOURCE / "scripts"))
import plot_post  # noqa: E402


@pytest.fixture
def figures(monkeypatch):
    """The figures the plot functions save, kept open for inspection."""
    kept = []
    monkeypatch.setattr(plot_post, "save", lambda fig, out: kept.append(fig))
    yield kept
    for f in kept:
        plot_post.plt.close(f)


def args(**kw):
    base = dict(out="unused.png", start=-math.inf, end=math.inf, input="", channels="", more=[])
    base.update(kw)
    return argparse.Namespace(**base)


@pytest.fixture(scope="module")
def jonswap_run(tmp_path_factory, cli):
    d = tmp_path_factory.mktemp("plots")
    run_cli(cli, "run", SOURCE / "cases/oc4/irregular_jonswap.yaml", "-o", d, "-q", "--set", "simulation.t_end=300")
    return d / "irregular_jonswap.out"


def test_exceedance_gives_each_channel_its_own_axis_and_unit(cli, jonswap_run, figures):
    d = jonswap_run.parent
    run_cli(cli, "stats", jonswap_run, "--start", 60, "-c", "PtfmHeave,FAIRTEN1", "--exceedance", "-o", d / "st.csv")
    plot_post.plot_exceedance(args(input=str(d / "st_exceedance.csv")))
    (fig,) = figures
    axes = fig.get_axes()
    assert len(axes) == 2  # the tension in N no longer flattens the heave in m
    labels = [ax.get_xlabel() for ax in axes]
    assert labels[0].startswith("PtfmHeave") and "[m]" in labels[0]
    assert labels[1].startswith("FAIRTEN1") and "[N]" in labels[1]


def test_psd_keeps_units_apart(cli, jonswap_run, figures):
    d = jonswap_run.parent
    run_cli(cli, "psd", jonswap_run, "-c", "PtfmHeave,PtfmSurge,FAIRTEN1", "-o", d)
    plot_post.plot_psd(args(input=str(d / "irregular_jonswap_psd.csv")))
    (fig,) = figures
    axes = fig.get_axes()
    assert len(axes) == 2  # m^2/Hz (heave and surge together) and N^2/Hz
    assert "m^2/Hz" in axes[0].get_ylabel() or "m2/Hz" in axes[0].get_ylabel()
    assert len(axes[0].get_lines()) == 2 and len(axes[1].get_lines()) == 1
    assert "N" in axes[1].get_ylabel()


def test_linear_rao_draws_round_off_as_zero(cli, tmp_path, figures):
    # Head seas on a symmetric semi: sway, roll and yaw respond only by round-off.
    run_cli(cli, "linear", SOURCE / "cases/oc4/white_noise.yaml", "-o", tmp_path)
    plot_post.plot_linear_rao(args(input=str(tmp_path / "white_noise_linear_rao.csv"), channels=""))
    (fig,) = figures
    by_title = {ax.get_title(): ax for ax in fig.get_axes() if ax.get_title()}
    assert {"surge", "heave", "pitch", "sway"} <= set(by_title)
    sway = by_title["sway"]
    assert all(max(abs(y) for y in line.get_ydata()) == 0.0 for line in sway.get_lines())
    assert sway.get_ylim() == (-1.0, 1.0)
    heave = by_title["heave"]
    assert max(max(line.get_ydata()) for line in heave.get_lines()) > 0.5  # the heave RAO near 1 m/m at long waves


def test_stability_draws_gz_in_metres_above_the_moments(cli, tmp_path, figures):
    run_cli(cli, "stability", SOURCE / "cases/twin_hull/damage/flood_column_head_seas.yaml", "-o", tmp_path)
    plot_post.plot_stability(args(input=str(tmp_path / "flood_column_head_seas_stability_gz.csv")))
    (fig,) = figures
    ylabels = [ax.get_ylabel() for ax in fig.get_axes()]
    assert ylabels.count("GZ [m]") >= 1
    assert ylabels.count("moment [MN m]") == ylabels.count("GZ [m]")
    gz = fig.get_axes()[0]
    # The intact and the damaged curve at least, each starting at GZ = 0 upright.
    assert len(gz.get_lines()) >= 2
