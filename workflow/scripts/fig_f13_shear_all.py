"""F13 (paper Fig. shear_all): (a) delta sigma*_dev versus delta eps_dev at sweep.nu; (b) G^oct
versus eps_dev with Eq. (G); (c) G^oct/B versus F_v: initial (eps_dev <= initial_up_to) and
steady averages, Eq. (iso_GB) ours and the paper's; (d) G^oct/B - (G^oct/B)_ini versus
sigma*_dev F_dev with -g_I x (ours; paper 130 and 86)."""
import sys

sys.path.insert(0, snakemake.scriptdir)  # noqa: F821
import common  # noqa: E402
import numpy as np  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402

smk = common.smk_setup()
import relations  # noqa: E402

p = smk.params
tables = sorted((common.read(q) for q in smk.input.paths), key=lambda t: common.path_nu(t.path))
fit = common.load_params(smk.input.fit)
ours = relations.fitted(fit, smk.input.fit)
colours = dict(zip([common.path_nu(t.path) for t in tables], common.colours(len(tables))))


def path_probe_panel(ax, mode, key, xlabel, ylabel, modulus):
    """Panel (a): response of the states along the path at sweep.nu to small probes; without
    path probes (sweep.path_amplitudes empty) the zero-amplitude modulus lines of each state."""
    table = next(t for t in tables if f"{common.path_nu(t.path):g}" == f"{float(p.nu_sweep):g}")
    eps_all = table.col("target_strain")
    cmap = plt.get_cmap("plasma")
    norm = plt.Normalize(float(min(eps_all)), float(max(eps_all)))
    probes = [q for q in smk.input.probes if q.endswith(f"/{mode}.h5")]
    if probes:
        for q in probes:
            s = common.read(q)
            eps = float(q.split("/eps")[-1].split("/")[0])
            amp, y, sign = common.probe_points(s, key)
            o = np.argsort(amp)
            ax.plot(np.concatenate([[0], amp[o]]), np.concatenate([[0], y[o]]), "o-",
                    color=cmap(norm(eps)), ms=3, lw=0.8)
        how = "DEM probes"
    else:
        grid = np.array([0.0, 1e-4])
        for i, eps in enumerate(eps_all):
            m = common.modulus_column(table, modulus)[i]
            ax.plot(grid, m * grid, "-", color=cmap(norm(eps)), lw=0.8)
        how = f"{modulus} of probe --moduli (no path probes configured)"
    sm = plt.cm.ScalarMappable(cmap=cmap, norm=norm)
    plt.colorbar(sm, ax=ax, label=r"state $\varepsilon_{dev}$")
    ax.set(xlabel=xlabel + " [–]", ylabel=ylabel + " [–]",
           title=f"(a) ν = {p.nu_sweep}: {how}")
    ax.ticklabel_format(axis="x", style="sci", scilimits=(-2, 2))


def initial_steady(t):
    eps = t.col("target_strain")
    return eps <= p.initial_up_to, eps >= p.steady_from
relations.require(ours, ["GB_max", "Fv_min", "Fv_alpha", "g_I"], smk.input.fit)
fig, axes = plt.subplots(2, 2, figsize=(10, 7.6))
a, b, c, d = axes.flat
path_probe_panel(a, "deviatoric", "dS", r"$\delta\varepsilon_{dev}$", r"$\delta\sigma^*_{dev}$", "G")
xs_all, ys_all = [], []
Fv_ini, GB_ini, Fv_st, GB_st = [], [], [], []
for t in tables:
    nu = common.path_nu(t.path)
    eps = t.col("target_strain")
    B = common.modulus_column(t, "B")
    G = common.modulus_column(t, "G")
    Fv, Fdev, S = (t.col(k) for k in ("Fv", "Fdev", "S"))
    ini, st = initial_steady(t)
    b.plot(eps, G, "o", color=colours[nu], label=f"ν = {nu:g}")
    o = np.argsort(eps)
    b.plot(eps[o], relations.shear_modulus(B, Fv, S, Fdev, ours)[o], "-", color=colours[nu], lw=1)
    ratio = G / B
    c.plot(Fv, ratio, ".", color=colours[nu], alpha=0.5)
    Fv_ini.append(np.mean(Fv[ini]))
    GB_ini.append(np.mean(ratio[ini]))
    Fv_st.append(np.mean(Fv[st]))
    GB_st.append(np.mean(ratio[st]))
    x = S * Fdev
    d.plot(x, ratio - np.mean(ratio[ini]), "o", color=colours[nu], label=f"ν = {nu:g}")
    xs_all.append(x)
b.plot([], [], "k-", label="Eq. (G), our fit")
b.set(xlabel=r"$\varepsilon_{dev}$ [–]", ylabel=r"$G^{oct}$ [–]", title="(b)")
b.legend()
c.plot(Fv_ini, GB_ini, "gs", ms=7, label=r"initial ($\varepsilon_{dev}$ ≤ %g)" % p.initial_up_to)
c.plot(Fv_st, GB_st, "bo", ms=7, label=r"steady ($\varepsilon_{dev}$ ≥ %g)" % p.steady_from)
lo = min(common.PAPER["Fv_min"], min(Fv_st + Fv_ini))
hi = max(Fv_st + Fv_ini)
grid = np.linspace(lo, hi + 0.3, 100)
c.plot(grid, relations.initial_ratio(grid, ours), "-", color="orange",
       label="Eq. (iso_GB), our fit: (G/B)_max %.3g, F_v^min %.3g, F_v^α %.3g"
       % (ours["GB_max"], ours["Fv_min"], ours["Fv_alpha"]))
c.plot(grid, relations.initial_ratio(grid, relations.PAPER_FIT), "r:",
       label="paper: (G/B)_max 0.51, F_v^min 4.2, F_v^α 1.9")
c.axhline(common.PAPER["GB_max"], color="crimson", lw=0.6, ls="--")
c.set(xlabel=r"$F_v$ [–]", ylabel=r"$G^{oct}/B$ [–]", title="(c)")
c.legend(fontsize=6)
xmax = max(float(np.max(x)) for x in xs_all)
x = np.linspace(0, xmax * 1.05, 50)
d.plot(x, -ours["g_I"] * x, "k-", label=f"our g_I = {ours['g_I']:.3g}")
d.plot(x, -common.PAPER["g_I"] * x, "r:", label="paper Table 1: g_I = 130")
d.plot(x, -common.PAPER["g_I_text"] * x, "m--", lw=0.8, label="paper text: g_I ≈ 86")
d.set(xlabel=r"$\sigma^*_{dev} F_{dev}$ [–]", ylabel=r"$G^{oct}/B - (G^{oct}/B)_{ini}$ [–]",
      title="(d)")
d.legend()
common.save(fig, smk, "F13 octahedral shear modulus — " + common.subtitle(smk))
