"""F6 (paper Fig. LONG): delta P*, delta sigma*_dev, delta F_v, delta F_dev (rows) versus
amplitude for isotropic and deviatoric probes (columns) of the nearly isotropic and the steady
state at sweep.nu. Red: linear fit over amplitudes < 1e-4; green dashed: zero-amplitude moduli
of the state (probe --moduli) where a modulus applies (stress rows). With realizations: their
means, error bars of the standard error, lines through the means."""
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
    s = common.read(path)
    mode = "isotropic" if "/isotropic.h5" in path else "deviatoric"
    eps = path.split("/eps")[-1].split("/")[0]
    files[(mode, eps)] = s
near, steady = p.sweep_strains[0], p.sweep_strains[-1]
columns = [("isotropic", near, "nearly isotropic"), ("isotropic", steady, "steady state"),
           ("deviatoric", near, "nearly isotropic"), ("deviatoric", steady, "steady state")]
rows = [("dP", r"$\delta P^*$"), ("dS", r"$\delta\sigma^*_{dev}$"), ("dFv", r"$\delta F_v$"),
        ("dFdev", r"$\delta F_{dev}$")]
moduli = {("isotropic", "dP"): "B", ("isotropic", "dS"): "A2", ("deviatoric", "dP"): "A1",
          ("deviatoric", "dS"): "G"}
limit = common.PAPER["elastic_limit"]
fig, axes = plt.subplots(4, 4, figsize=(13, 11), squeeze=False)
for c, (mode, eps, name) in enumerate(columns):
    s = files[(mode, eps)]
    xlabel = r"$3\delta\varepsilon_v$" if mode == "isotropic" else r"$\delta\varepsilon_{dev}$"
    for r, (key, ylabel) in enumerate(rows):
        ax = axes[r][c]
        amp, y, sign = common.probe_points(s, key)
        error = common.column_error(s, key)
        pos = sign > 0
        common.points(ax, amp[pos], y[pos], "o", yerr=common.subset(error, pos),
                      color="k", label="probe +")
        if (~pos).any():
            common.points(ax, amp[~pos], y[~pos], "o", yerr=common.subset(error, ~pos),
                          mfc="none", color="k", label="probe − (×−1)")
        grid = np.geomspace(amp.min(), amp.max(), 100)
        slope = common.elastic_slope(amp, y, limit)
        if slope is not None:
            ax.plot(grid, slope * grid, "r-", lw=1, label=f"linear fit, slope {slope:.3g}")
        if (mode, key) in moduli:
            m = common.modulus_column(table, moduli[(mode, key)])[
                common.state_row(table, eps)]
            ax.plot(grid, m * grid, "g--", lw=1, label=f"{moduli[(mode, key)]} = {m:.3g} (moduli)")
        if key in ("dFv", "dFdev"):
            ax.axhline(0, color="grey", ls="--", lw=0.8)
        common.paper_vline(ax, limit, "paper elastic limit 1e-4")
        ax.set_xscale("log")
        ax.set(xlabel=xlabel + " [–]", ylabel=ylabel + " [–]")
        if r == 0:
            ax.set_title(f"{mode} probe, {name}\n(ε_dev = {eps}, ν = {p.nu_sweep})", fontsize=8)
        ax.legend(fontsize=6)
common.save(fig, smk, "F6 probe response versus amplitude — " + common.subtitle(smk))
