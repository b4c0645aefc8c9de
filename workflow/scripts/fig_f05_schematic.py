"""F5 (paper Fig. schematic): sigma*_dev and F_dev along the path at nu = 0.706, the chosen
states as reached (red circles) and after relaxation (blue squares); with realizations their
means with the standard error (band, error bars)."""
import sys

sys.path.insert(0, snakemake.scriptdir)  # noqa: F821
import common  # noqa: E402
import numpy as np  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402

smk = common.smk_setup()

s = common.read(smk.input.shear)
t = common.read(smk.input.path)
x = t.prefixed("unrelaxed", "eps_dev")
fig, (a, b) = plt.subplots(1, 2, figsize=(9, 3.6))
for ax, key, label in ((a, "S", r"$\sigma^*_{dev}$ [–]"), (b, "Fdev", r"$F_{dev}$ [–]")):
    common.band(ax, s.col("eps_dev"), s.col(key), common.column_error(s, key), color="grey",
                lw=0.8, label="shear path")
    common.points(ax, x, t.prefixed("unrelaxed", key), "o", yerr=common.column_error(
        t, "unrelaxed_" + common.COLUMNS[key]), color="red", label="chosen states")
    common.points(ax, x, t.col(key), "s", yerr=common.column_error(t, key), color="blue",
                  mfc="none", label="relaxed")
    ax.set(xlabel=r"$\varepsilon_{dev}$ [–]", ylabel=label)
    ax.legend()
a.set_title("(a) shear stress")
b.set_title("(b) deviatoric fabric")
common.save(fig, smk, f"F5 states along the path at ν = {smk.params.nu_sweep} — "
            + common.subtitle(smk))
