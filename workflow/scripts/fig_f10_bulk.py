"""F10 (paper Figs. dPdepsv, bulkplot): (a) delta P* versus 3 delta eps_v for the states along
the path at sweep.nu; (b) B versus F_v for the five nu with Eq. (B) along the unloading branch
(our fit and Table 1, evaluated by predict --moduli-at on the smoothed branch, rule model_moduli);
the paper's F_v^min = 4.2 and B^min = 0.22 marked. With realizations: the states' means with
error bars of the standard error; the branch is their mean branch, the fit the pooled one."""
import sys

sys.path.insert(0, snakemake.scriptdir)  # noqa: F821
import common  # noqa: E402
import moduli_figures  # noqa: E402
import numpy as np  # noqa: E402
import relations  # noqa: E402

m = moduli_figures.setup()
smk, tables, colours, ours = m.smk, m.tables, m.colours, m.ours
fig, (a, b) = m.two_panels()
m.path_probe_panel(a, "isotropic", "dP", r"$3\delta\varepsilon_v$", r"$\delta P^*$", "B")
for t in tables:
    nu = common.path_nu(t.path)
    Fv = t.col("Fv")
    B = common.modulus_column(t, "B")
    ini, st = m.initial_steady(t)
    common.points(b, Fv, B, ".", xerr=common.column_error(t, "Fv"),
                  yerr=common.column_error(t, common.modulus_column_name(t, "B")),
                  color=colours[nu], label=f"ν = {nu:g}")
    b.plot(Fv[ini], B[ini], "s", mfc="none", ms=7, color=colours[nu])
    b.plot(Fv[st], B[st], "o", mfc="none", ms=7, color=colours[nu])
b.plot([], [], "ks", mfc="none", label="initial states")
b.plot([], [], "ko", mfc="none", label="steady states")
relations.require(ours, ["g3"], smk.input.fit)
for path, style, name in ((smk.input.branch_fit, "k-", "Eq. (B), our fit"),
                          (smk.input.branch_paper, "r:", "Eq. (B), paper Table 1")):
    line = common.read(path)
    b.plot(line.col("Fv"), line.col(common.COL.model_bulk_modulus), style, lw=1, label=name)
Fv_min, B_min = common.PAPER["isotropic_fabric_at_jamming"], common.PAPER["bulk_modulus_min"]
b.plot([Fv_min], [B_min], "r*", ms=10,
       label=r"paper $F_v^{min}$ = %g, $B^{min}$ = %g" % (Fv_min, B_min))
b.set(xlabel=r"isotropic fabric $F_v$ [–]", ylabel=r"bulk modulus $B$ [–]",
      title="(b) B versus F_v (g3: ours %.3g, paper %g)" % (ours["g3"], common.PAPER["g3"]))
lo = min(float(np.min(t.col("Fv"))) for t in tables)
hi = max(float(np.max(t.col("Fv"))) for t in tables)
b.set_xlim(min(lo, Fv_min) - 0.2, hi + 0.3)
b.legend()
m.save(fig, "F10 bulk modulus")
