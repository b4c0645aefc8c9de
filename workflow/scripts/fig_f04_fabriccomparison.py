"""F4 (paper Fig. fabriccomparison): principal values of F^o (small symbols) and of F/tr F
(large symbols) during shear at nu = 0.685 for w = 1, 2, 3. Eq. (fabricrelation) as printed,
F^o ~ 3F/tr F, compares a tensor of trace 1 with one of trace 3; the relation meant is
F^o ~ F/tr F (both of trace 1), drawn here. The principal axes of this path are the box axes,
so the principal values are the diagonal components xx, yy, zz. With realizations: their
means, error bars of the standard error (F/tr F per realization first)."""
import sys

sys.path.insert(0, snakemake.scriptdir)  # noqa: F821
import common  # noqa: E402
import numpy as np  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402

smk = common.smk_setup()

paths = sorted(smk.input.shear, key=lambda q: float(common.path_w(q)))
fig, axes = plt.subplots(1, len(paths), figsize=(3.4 * len(paths), 3.4), squeeze=False)
COL = common.COL
# component -> (colour, label, the columns of F^o and of F)
styles = {"xx": ("tab:blue", "x: extension", COL.orientation_fabric_xx, COL.fabric_xx),
          "yy": ("tab:red", "y: compression", COL.orientation_fabric_yy, COL.fabric_yy),
          "zz": ("tab:green", "z: non-mobile", COL.orientation_fabric_zz, COL.fabric_zz)}
for ax, path in zip(axes[0], paths):
    s = common.read(path)
    eps = s.col("eps_dev")
    every = max(1, len(eps) // 40)
    for comp, (colour, label, orientation, fabric) in styles.items():
        error = common.column_error(s, orientation)
        common.points(ax, eps[::every], s.col(orientation)[::every], "o",
                      yerr=common.subset(error, slice(None, None, every)), ms=2.5, color=colour,
                      label=r"$F^o_{%s}$ (%s)" % (comp, label))
        ratio, error = common.mean_and_error(s, lambda m: m.col(fabric) / m.col("Fv"))
        common.points(ax, eps[::every], ratio[::every], "s",
                      yerr=common.subset(error, slice(None, None, every)), ms=6, mfc="none",
                      color=colour, label=r"$F_{%s}/\mathrm{tr}F$" % comp)
    ax.axhline(1 / 3, color="grey", lw=0.6)
    ax.set(xlabel=r"$\varepsilon_{dev}$ [–]", ylabel="principal value [–]",
           title=f"w = {common.path_w(path)}, ν = {smk.params.fab_nu}")
handles, labels = axes[0][0].get_legend_handles_labels()
fig.legend(handles, labels, loc="lower center", ncol=3, fontsize=7)
common.save(fig, smk, "F4 fabric definitions F^o and F/tr F — " + common.subtitle(smk))
