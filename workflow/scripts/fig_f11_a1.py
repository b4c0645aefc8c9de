"""F11 (paper Figs. dPdepsdev, A1): (a) delta P* versus delta eps_dev for the states at
sweep.nu; (b) A1/B versus F_dev, five nu, with Eq. (A_1)/B = a_I F_dev (ours; paper 1 and 0.66)."""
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
fig, (a, b) = plt.subplots(1, 2, figsize=(10, 3.8))
path_probe_panel(a, "deviatoric", "dP", r"$\delta\varepsilon_{dev}$", r"$\delta P^*$", "A1")
hi = 0.0
for t in tables:
    nu = common.path_nu(t.path)
    Fdev = t.col("Fdev")
    ratio = common.modulus_column(t, "A1") / common.modulus_column(t, "B")
    b.plot(Fdev, ratio, "o", color=colours[nu], label=f"ν = {nu:g}")
    hi = max(hi, float(np.max(Fdev)))
x = np.linspace(0, hi * 1.05, 50)
relations.require(ours, ["a_I"], smk.input.fit)
b.plot(x, ours["a_I"] * x, "k-", label=f"Eq. (A_1)/B, our a_I = {ours['a_I']:.3g}")
b.plot(x, common.PAPER["a_I"] * x, "r:", label="paper Table 1: a_I = 1")
b.plot(x, common.PAPER["a_I_text"] * x, "m--", lw=0.8, label="paper text: a_I ≈ 0.66")
b.set(xlabel=r"deviatoric fabric $F_{dev}$ [–]", ylabel=r"$A_1/B$ [–]", title="(b)")
b.legend()
common.save(fig, smk, "F11 first anisotropy modulus — " + common.subtitle(smk))
