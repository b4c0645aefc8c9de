"""F7 (paper Fig. smallperlongp_C): delta C* (black) and delta C*_p (red) versus amplitude
for isotropic and deviatoric probes of the nearly isotropic and the steady state (with
realizations: their means, error bars of the standard error)."""
import sys

sys.path.insert(0, snakemake.scriptdir)  # noqa: F821
import common  # noqa: E402
import numpy as np  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402

smk = common.smk_setup()
p = smk.params
files = {}
for path in smk.input.probes:
    mode = "isotropic" if "/isotropic.h5" in path else "deviatoric"
    eps = path.split("/eps")[-1].split("/")[0]
    files[(mode, eps)] = common.read(path)
near, steady = p.sweep_strains[0], p.sweep_strains[-1]
panels = [("isotropic", near, "(a) nearly isotropic"), ("isotropic", steady, "(b) steady state"),
          ("deviatoric", near, "(c) nearly isotropic"), ("deviatoric", steady, "(d) steady state")]
fig, axes = plt.subplots(1, 4, figsize=(14, 3.4))
for ax, (mode, eps, name) in zip(axes, panels):
    s = files[(mode, eps)]
    amp, _, sign = common.probe_points(s, "dP")
    for key, style, label in (("dCstar", "ko", r"$\delta C^*$"), ("dCstar_p", "r*", r"$\delta C^*_p$")):
        y, error = s.col(key), common.column_error(s, key)
        pos = sign > 0
        common.points(ax, amp[pos], y[pos], style, yerr=common.subset(error, pos),
                      label=label + " (+)")
        if (~pos).any():
            common.points(ax, amp[~pos], y[~pos], style,
                          yerr=common.subset(error, ~pos), mfc="none", alpha=0.6,
                          label=label + " (−)")
    ax.axhline(0, color="grey", ls="--", lw=0.8)
    common.paper_vline(ax, common.PAPER["elastic_limit"],
                      "paper elastic limit %g" % common.PAPER["elastic_limit"])
    ax.set_xscale("log")
    xlabel = r"$3\delta\varepsilon_v$" if mode == "isotropic" else r"$\delta\varepsilon_{dev}$"
    ax.set(xlabel=xlabel + " [–]", ylabel=r"$\delta C^*$, $\delta C^*_p$ [–]",
           title=f"{name}, {mode}\nε_dev = {eps}, ν = {p.nu_sweep}")
    ax.legend()
common.save(fig, smk, "F7 coordination change during probes — " + common.subtitle(smk))
