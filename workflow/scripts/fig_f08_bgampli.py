"""F8 (paper Fig. BGampli): B = delta P*/(3 delta eps_v) and G^oct = delta sigma*_dev/
delta eps_dev versus amplitude for the nearly isotropic and the steady state; dashed: moduli
of probe --moduli (the small-amplitude values). With realizations: their means, error bars of
the standard error."""
import sys

sys.path.insert(0, snakemake.scriptdir)  # noqa: F821
import common  # noqa: E402
import numpy as np  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402

smk = common.smk_setup()
p = smk.params
table = common.read(smk.input.path)
files = {}
for path in smk.input.probes:
    mode = "isotropic" if "/isotropic.h5" in path else "deviatoric"
    eps = path.split("/eps")[-1].split("/")[0]
    files[(mode, eps)] = common.read(path)
near, steady = p.sweep_strains[0], p.sweep_strains[-1]
states = [(near, "nearly isotropic", "s", "green"), (steady, "steady state", "o", "blue")]
fig, axes = plt.subplots(1, 2, figsize=(9, 3.6))
for ax, mode, key, modulus, label in (
        (axes[0], "isotropic", "dP", "B", r"$B = \delta P^*/(3\delta\varepsilon_v)$"),
        (axes[1], "deviatoric", "dS", "G", r"$G^{oct} = \delta\sigma^*_{dev}/\delta\varepsilon_{dev}$")):
    for eps, name, marker, colour in states:
        amp, y, sign = common.probe_points(files[(mode, eps)], key)
        error = common.column_error(files[(mode, eps)], key)
        relative = None if error is None else error / amp
        ok = amp > 0
        for rows, keywords in ((ok & (sign > 0), dict(label=f"{name} (ε_dev = {eps}), +")),
                               (ok & (sign < 0), dict(mfc="none", label=f"{name}, −"))):
            if rows.any():
                common.points(ax, amp[rows], (y / amp)[rows], marker, color=colour,
                              yerr=common.subset(relative, rows), **keywords)
        m = common.modulus_column(table, modulus)[common.state_row(table, eps)]
        ax.axhline(m, color=colour, ls="--", lw=1, label=f"{modulus} (probe --moduli) = {m:.3g}")
    common.paper_vline(ax, common.PAPER["elastic_limit"],
                      "paper elastic limit %g" % common.PAPER["elastic_limit"])
    ax.set_xscale("log")
    xlabel = r"$3\delta\varepsilon_v$" if mode == "isotropic" else r"$\delta\varepsilon_{dev}$"
    ax.set(xlabel=xlabel + " [–]", ylabel=label + " [–]")
    ax.legend()
axes[0].set_title(f"(a) bulk modulus, ν = {p.nu_sweep}")
axes[1].set_title(f"(b) octahedral shear modulus, ν = {p.nu_sweep}")
common.save(fig, smk, "F8 moduli versus probe amplitude — " + common.subtitle(smk))
