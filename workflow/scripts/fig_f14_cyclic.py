"""F14 (paper Fig. cyclic): P*, sigma*_dev, s_dev, F_dev versus eps_dev in the cyclic test at
cyclic.nu: DEM loading (red), reversal and reloading (green), the model of predict (line); the
paper's s_dev^max = 0.167, F_dev^max = 0.124, beta_F = 40.04 marked beside the values the model
used at cyclic.nu (attributes of predict's series). F15, the test beyond the paper at
cyclic_independent.nu, is drawn by the same script without the paper's marks (it has no input
`paper`: the paper ran no such test). With realizations: the DEM's mean at equal
times with error bars, and the model (the pooled fit from each realization's initial state)
as its mean with the standard error; the comparison is of the means."""
import sys

sys.path.insert(0, snakemake.scriptdir)  # noqa: F821
import common  # noqa: E402
import numpy as np  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402

smk = common.smk_setup()
dem = common.read(smk.input.dem)
model = common.read(smk.input.model)
# s_dev^max, F_dev^max, beta_F as predict took them at the initial nu (from the fitted
# nu-relations, or the shear series at that nu)
ours = {k: float(model.attrs[k]) for k in ("s_dev_max", "F_dev_max", "beta_F")}
eps = dem.col("eps_dev")
if dem.has(common.COL.leg):  # shear --turning-points: leg 0 is the first loading
    loading = dem.col(common.COL.leg) == dem.col(common.COL.leg)[0]
else:
    loading = np.arange(len(eps)) <= int(np.argmax(eps))
fig, axes = plt.subplots(2, 2, figsize=(10, 7.6))
panels = [("P", r"$P^*$", "(a) pressure"), ("S", r"$\sigma^*_{dev}$", "(b) shear stress"),
          ("s_dev", r"$s_{dev} = \sigma^*_{dev}/P^*$", "(c) stress ratio"),
          ("Fdev", r"$F_{dev}$", "(d) deviatoric fabric")]
for ax, (key, label, title) in zip(axes.flat, panels):
    y, error = dem.col(key), common.column_error(dem, key)
    every = max(1, len(eps) // 40)
    common.points(ax, eps[loading], y[loading], "o", yerr=common.subset(error, loading),
                  every=every, color="red", ms=2.5, label="DEM loading")
    common.points(ax, eps[~loading], y[~loading], "*", yerr=common.subset(error, ~loading),
                  every=every, color="green", ms=3, label="DEM reversal, reloading")
    common.band(ax, model.col("eps_dev"), model.col(key), common.column_error(model, key), "k-",
                lw=1.2, label="model (predict)")
    ax.set(xlabel=r"$\varepsilon_{dev}$ [–]", ylabel=label + " [–]", title=title)
with_paper = "paper" in smk.input.keys()
for ax, key, mine_key, name in (
        (axes.flat[2], "stress_ratio_max_0711", "s_dev_max", r"$s_{dev}^{max}$"),
        (axes.flat[3], "deviatoric_fabric_max_0711", "F_dev_max", r"$F_{dev}^{max}$")):
    if with_paper:
        v = common.PAPER[key]
        ax.axhline(v, color="crimson", ls=":", lw=1, label=f"paper ±{name} = {v}")
        ax.axhline(-v, color="crimson", ls=":", lw=1)
    mine = ours[mine_key]
    ax.axhline(mine, color="k", ls="--", lw=0.8, label=f"model's ±{name} = {mine:.3g}")
    ax.axhline(-mine, color="k", ls="--", lw=0.8)
rate_title = "(d) deviatoric fabric; " + r"$\beta_F$: "
if with_paper:
    rate_title += "paper %g, " % common.PAPER["fabric_rate_0711"]
axes.flat[3].set_title(rate_title + "model's %.3g" % ours["beta_F"])
for ax in axes.flat:
    ax.legend()


# The measure of agreement: RMS of DEM - model along the path, relative to the DEM's
# saturation value (mean |y| on the loading leg beyond 60 % of its largest strain).
# accumulated |d eps_dev|: both runs go out, back and out again
dem_path, model_path = common.path_coordinate(eps), common.path_coordinate(model.col("eps_dev"))
saturated = loading & (np.abs(eps) >= 0.6 * np.abs(eps[loading]).max())
rows = []
for key, _, _ in panels:
    difference = dem.col(key) - np.interp(dem_path, model_path, model.col(key))
    saturation = float(np.mean(np.abs(dem.col(key)[saturated])))
    rms = float(np.sqrt(np.mean(difference ** 2)))
    rows.append((key, rms, saturation, rms / saturation, float(np.mean(difference))))
with open(smk.output.comparison, "w") as out:
    out.write("quantity,rms_difference,dem_saturation,relative_rms,mean_difference_dem_minus_model\n")
    for row in rows:
        out.write("%s,%.6g,%.6g,%.6g,%.6g\n" % row)
for ax, (key, rms, saturation, relative, mean) in zip(axes.flat, rows):
    ax.text(0.02, 0.02, "RMS(DEM − model) = %.2f of saturation" % relative,
            transform=ax.transAxes, fontsize=8)
common.save(fig, smk, f"{smk.params.figure_id} cyclic shear at ν = {smk.params.cyclic_nu} — "
            + common.subtitle(smk))
