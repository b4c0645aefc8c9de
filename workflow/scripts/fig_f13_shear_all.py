"""F13 (paper Fig. shear_all): (a) delta sigma*_dev versus delta eps_dev at sweep.nu; (b) G^oct
versus eps_dev with Eq. (G); (c) G^oct/B versus F_v: initial (eps_dev <= initial_up_to) and
steady averages, Eq. (iso_GB) ours and the paper's; (d) G^oct/B - (G^oct/B)_ini versus
sigma*_dev F_dev with -g_I x (ours; paper 130 and 86). Eqs. (G) and (iso_GB) are evaluated by
predict --moduli-at (rule model_moduli): at the probed states and along the unloading branch.
With realizations: the states' means with error bars of the standard error (ratios and averages
per realization first); the model at the mean states with the pooled fit."""
import sys

sys.path.insert(0, snakemake.scriptdir)  # noqa: F821
import common  # noqa: E402
import moduli_figures  # noqa: E402
import numpy as np  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import relations  # noqa: E402

m = moduli_figures.setup()
smk, p, tables, colours, ours = m.smk, m.params, m.tables, m.colours, m.ours
# the parameters of Eq. (iso_GB)
ISO_GB = ("shear_to_bulk_ratio_max", "isotropic_fabric_min", "isotropic_fabric_scale")
relations.require(ours, [*ISO_GB, "g_I"], smk.input.fit)
# predict --moduli-at output of each path table (the same rows, in the same order)
model_of = {common.path_nu(table): common.read(q)
            for table, q in zip(smk.input.paths, smk.input.model_states)}
fig, axes = plt.subplots(2, 2, figsize=(10, 7.6))
a, b, c, d = axes.flat
m.path_probe_panel(a, "deviatoric", "dS", r"$\delta\varepsilon_{dev}$", r"$\delta\sigma^*_{dev}$", "G")
xs_all = []
Fv_ini, GB_ini, Fv_st, GB_st = [], [], [], []


def shear_to_bulk(m):
    return common.modulus_column(m, "G") / common.modulus_column(m, "B")


for t in tables:
    nu = common.path_nu(t.path)
    eps = t.col(common.COL.target_strain)
    B = common.modulus_column(t, "B")
    G = common.modulus_column(t, "G")
    Fv = t.col("Fv")
    ini, st = m.initial_steady(t)
    common.points(b, eps, G, "o", yerr=common.column_error(t, common.modulus_column_name(t, "G")),
                  color=colours[nu], label=f"ν = {nu:g}")
    o = np.argsort(eps)
    # Eq. (G) = B (G/B): the ratio of the model at the state times the state's measured B
    G_model = B * model_of[nu].col(common.COL.model_shear_to_bulk_ratio)
    b.plot(eps[o], G_model[o], "-", color=colours[nu], lw=1)
    ratio, ratio_error = common.mean_and_error(t, shear_to_bulk)
    common.points(c, Fv, ratio, ".", xerr=common.column_error(t, "Fv"), yerr=ratio_error,
                  color=colours[nu], alpha=0.5)
    # per realization: the averages over its initial and steady states, then over realizations
    Fv_ini.append(common.mean_and_error(t, lambda r: np.mean(r.col("Fv")[ini])))
    GB_ini.append(common.mean_and_error(t, lambda r: np.mean(shear_to_bulk(r)[ini])))
    Fv_st.append(common.mean_and_error(t, lambda r: np.mean(r.col("Fv")[st])))
    GB_st.append(common.mean_and_error(t, lambda r: np.mean(shear_to_bulk(r)[st])))
    x, x_error = common.mean_and_error(t, lambda r: r.col("S") * r.col("Fdev"))
    y, y_error = common.mean_and_error(
        t, lambda r: shear_to_bulk(r) - np.mean(shear_to_bulk(r)[ini]))
    common.points(d, x, y, "o", xerr=x_error, yerr=y_error, color=colours[nu], label=f"ν = {nu:g}")
    xs_all.append(x)
b.plot([], [], "k-", label="Eq. (G), our fit")
b.set(xlabel=r"$\varepsilon_{dev}$ [–]", ylabel=r"$G^{oct}$ [–]", title="(b)")
b.legend()
for fabric, ratio, style, label in (
        (Fv_ini, GB_ini, "gs", r"initial ($\varepsilon_{dev}$ ≤ %g)" % p.initial_up_to),
        (Fv_st, GB_st, "bo", r"steady ($\varepsilon_{dev}$ ≥ %g)" % p.steady_from)):
    (x, x_error), (y, y_error) = common.values_and_errors(fabric), common.values_and_errors(ratio)
    common.points(c, x, y, style, xerr=x_error, yerr=y_error, ms=7, label=label)
# Eq. (iso_GB) along the unloading branch's F_v; it holds above jamming only (F_v >= F_v^min):
# below it the exponential runs away.
for path, values, style, label in (
        (smk.input.branch_fit, ours, "-",
         "Eq. (iso_GB), our fit: (G/B)_max %.3g, F_v^min %.3g, F_v^α %.3g"
         % tuple(ours[k] for k in ISO_GB)),
        (smk.input.branch_paper, common.PAPER, ":",
         "paper: (G/B)_max %g, F_v^min %g, F_v^α %g"
         % tuple(common.PAPER[k] for k in ISO_GB))):
    line = common.read(path)
    above = line.col("Fv") >= values["isotropic_fabric_min"]
    c.plot(line.col("Fv")[above],
           line.col(common.COL.model_initial_shear_to_bulk_ratio)[above], style,
           color="orange" if values is ours else "red", label=label)
c.axhline(common.PAPER["shear_to_bulk_ratio_max"], color="crimson", lw=0.6, ls="--")
c.set(xlabel=r"$F_v$ [–]", ylabel=r"$G^{oct}/B$ [–]", title="(c)")
c.legend(fontsize=6)
xmax = max(float(np.max(x)) for x in xs_all)
x = np.linspace(0, xmax * 1.05, 50)
d.plot(x, -ours["g_I"] * x, "k-", label=f"our g_I = {ours['g_I']:.3g}")
d.plot(x, -common.PAPER["g_I"] * x, "r:",
       label="paper Table 1: g_I = %g" % common.PAPER["g_I"])
d.plot(x, -common.PAPER["g_I_text"] * x, "m--", lw=0.8,
       label="paper text: g_I ≈ %g" % common.PAPER["g_I_text"])
d.set(xlabel=r"$\sigma^*_{dev} F_{dev}$ [–]", ylabel=r"$G^{oct}/B - (G^{oct}/B)_{ini}$ [–]",
      title="(d)")
d.legend()
m.save(fig, "F13 octahedral shear modulus")
