"""F9 (paper Fig. elas): P* and sigma*_dev during loading (symbols) then unloading (lines)
probes of small, medium and large amplitude, isotropic and deviatoric, steady states at the
load_unload volume fractions. A load-unload probe series (probe --load-unload --series) has one
row per recorded step of the probe path: applied_strain rises to the amplitude (half 0,
loading) and returns (half 1, unloading). Drawn as the
change from the probe's start (P*_0, sigma*_dev,0) so that both nu share the axes. With
realizations: their means at equal times, the standard error as error bars (loading) and a band
(unloading)."""
import sys

sys.path.insert(0, snakemake.scriptdir)  # noqa: F821
import common  # noqa: E402
import numpy as np  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402

smk = common.smk_setup()
p = smk.params
sizes = ["small", "medium", "large"]
files = {}
for path in smk.input.probes:
    mode = "isotropic" if "/isotropic/" in path else "deviatoric"
    amp = path.rsplit("/a", 1)[-1][: -len(".path.h5")]
    files[(common.path_nu(path.split("/eps")[0]), mode, amp)] = common.read(path)
styles = {0: (("r", "+"), ("g", "-")), 1: (("b", "*"), ("k", "-"))}
fig, axes = plt.subplots(3, 4, figsize=(13, 9), squeeze=False)
for r, size in enumerate(sizes):
    amp = p.lu_amplitudes[size]
    for c, (mode, key, ylabel) in enumerate(
            (("isotropic", "P", r"$P^* - P^*_0$"), ("isotropic", "S", r"$\sigma^*_{dev} - \sigma^*_{dev,0}$"),
             ("deviatoric", "P", r"$P^* - P^*_0$"),
             ("deviatoric", "S", r"$\sigma^*_{dev} - \sigma^*_{dev,0}$"))):
        ax = axes[r][c]
        for i, nu in enumerate(sorted(float(n) for n in p.lu_nus)):
            s = files[(nu, mode, amp)]
            x = np.abs(s.col(common.COL.applied_strain))
            y, error = common.mean_and_error(s, lambda m: m.col(key) - m.col(key)[0])
            if s.has("phase"):
                loading = s.col("phase") == s.col("phase")[0]
            else:
                top = int(np.argmax(x))
                loading = np.arange(len(x)) <= top
            (lc, lm), (uc, us) = styles[i % 2]
            common.points(ax, x[loading], y[loading], lm, yerr=common.subset(error, loading),
                          every=max(1, int(loading.sum()) // 20), color=lc, ms=4,
                          label=f"ν = {nu:g} loading")
            common.band(ax, x[~loading], y[~loading], common.subset(error, ~loading), us,
                        color=uc, lw=1, label=f"ν = {nu:g} unloading")
        xlabel = r"$3\delta\varepsilon_v$" if mode == "isotropic" else r"$\delta\varepsilon_{dev}$"
        ax.set(xlabel=xlabel + " [–]",
               ylabel=(f"{size}, amplitude {amp}\n" if c == 0 else "") + ylabel + " [–]")
        ax.ticklabel_format(axis="x", style="sci", scilimits=(-2, 2))
        if r == 0:
            ax.set_title(f"{mode} probe", fontsize=8)
        ax.legend(fontsize=6)
common.save(fig, smk, "F9 loading and unloading probes (steady states) — " + common.subtitle(smk))
