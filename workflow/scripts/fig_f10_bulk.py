"""F10 (paper Figs. dPdepsv, bulkplot): (a) delta P* versus 3 delta eps_v for the states along
the path at sweep.nu; (b) B versus F_v for the five nu with Eq. (B) along the unloading branch
(our fit and Table 1); the paper's F_v^min = 4.2 and B^min = 0.22 marked."""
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
path_probe_panel(a, "isotropic", "dP", r"$3\delta\varepsilon_v$", r"$\delta P^*$", "B")
for t in tables:
    nu = common.path_nu(t.path)
    Fv = t.col("Fv")
    B = common.modulus_column(t, "B")
    ini, st = initial_steady(t)
    b.plot(Fv, B, ".", color=colours[nu], label=f"ν = {nu:g}")
    b.plot(Fv[ini], B[ini], "s", mfc="none", ms=7, color=colours[nu])
    b.plot(Fv[st], B[st], "o", mfc="none", ms=7, color=colours[nu])
b.plot([], [], "ks", mfc="none", label="initial states")
b.plot([], [], "ko", mfc="none", label="steady states")
branch = common.read(smk.input.compression)
relations.require(ours, ["p0", "gamma_p", "nu_c", "g3"], smk.input.fit)
for values, style, name in ((ours, "k-", "Eq. (B), our fit"),
                            (relations.PAPER_FIT, "r:", "Eq. (B), paper Table 1")):
    Fv_line, B_line = relations.bulk_modulus_along(branch.col("nu"), branch.col("Fv"), values)
    b.plot(Fv_line, B_line, style, lw=1, label=name)
b.plot([common.PAPER["Fv_min"]], [common.PAPER["B_min"]], "r*", ms=10,
       label=r"paper $F_v^{min}$ = 4.2, $B^{min}$ = 0.22")
b.set(xlabel=r"isotropic fabric $F_v$ [–]", ylabel=r"bulk modulus $B$ [–]",
      title="(b) B versus F_v (g3: ours %.3g, paper 1.22)" % ours["g3"])
lo = min(float(np.min(t.col("Fv"))) for t in tables)
hi = max(float(np.max(t.col("Fv"))) for t in tables)
b.set_xlim(min(lo, common.PAPER["Fv_min"]) - 0.2, hi + 0.3)
b.legend()
common.save(fig, smk, "F10 bulk modulus — " + common.subtitle(smk))
