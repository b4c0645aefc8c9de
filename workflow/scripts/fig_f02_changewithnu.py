"""F2 (paper Fig. changewithnu): final - initial P* and F_v versus nu; Delta B marked; zero
crossings (ours dashed, paper's dotted). Final = mean over eps_dev >= states.steady_from,
initial = first row of the shear series; with realizations each difference per realization,
then their mean ± standard error (error bars)."""
import sys

sys.path.insert(0, snakemake.scriptdir)  # noqa: F821
import common  # noqa: E402
import numpy as np  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402

smk = common.smk_setup()

p = smk.params


def steady_minus_initial(key):
    """Final (steady mean) minus initial (first row) of a quantity of one shear series."""
    return lambda t: (common.steady_mean(t.col("eps_dev"), t.col(key), p.steady_from)
                      - t.col(key)[0])


# per nu: the value and its standard error over the realizations (None for one run)
nus, dP, dF = [], [], []
for path in smk.input.shear:
    s = common.read(path)
    nus.append(common.path_nu(path))
    dP.append(common.mean_and_error(s, steady_minus_initial("P")))
    dF.append(common.mean_and_error(s, steady_minus_initial("Fv")))
order = np.argsort(nus)
nus = np.array(nus)[order]
dP, dF = [dP[i] for i in order], [dF[i] for i in order]


dP, dP_error = common.values_and_errors(dP)
dF, dF_error = common.values_and_errors(dF)

bnu, dB = [], []
for path in smk.input.paths:
    t = common.read(path)
    eps = t.col(common.COL.target_strain)
    initial = eps <= p.initial_up_to
    if not initial.any():
        raise common.WorkflowDataError(f"{path}: no state with eps_dev <= {p.initial_up_to}")
    bnu.append(common.path_nu(path))
    dB.append(common.mean_and_error(t, lambda m: common.steady_mean(
        eps, common.modulus_column(m, "B"), p.steady_from)
        - float(np.mean(common.modulus_column(m, "B")[initial]))))
dB, dB_error = common.values_and_errors(dB)

fig, (a, b) = plt.subplots(1, 2, figsize=(9, 3.6))
common.points(a, nus, dP, "ko-", yerr=dP_error, label=r"$\Delta P^*$ (final − initial)")
a.axhline(0, color="grey", lw=0.8)
ab = a.twinx()
common.points(ab, bnu, dB, "rs", yerr=dB_error, label=r"$\Delta B$ (steady − initial)")
ab.set_ylabel(r"$\Delta B$ [–]", color="red")
ab.grid(False)
common.points(b, nus, dF, "ko-", yerr=dF_error, label=r"$\Delta F_v$ (final − initial)")
b.axhline(0, color="grey", lw=0.8)
for ax, y, paper, name in ((a, dP, common.PAPER["pressure_sign_change_volume_fraction"], r"\nu_d^p"),
                           (b, dF, common.PAPER["fabric_sign_change_volume_fraction"], r"\nu_d^F")):
    ours = common.zero_crossing(nus, y)
    if ours is not None:
        ax.axvline(ours, color="k", ls="--", lw=1, label=f"ours ${name}$ = {ours:.3f}")
    common.paper_vline(ax, paper, f"paper ${name}$ ≈ {paper}")
a.set(xlabel=r"volume fraction $\nu$ [–]", ylabel=r"$\Delta P^*$ [–]", title="(a) pressure")
b.set(xlabel=r"volume fraction $\nu$ [–]", ylabel=r"$\Delta F_v$ [–]", title="(b) isotropic fabric")
h1, l1 = a.get_legend_handles_labels()
h2, l2 = ab.get_legend_handles_labels()
a.legend(h1 + h2, l1 + l2, loc="best")
b.legend()
common.save(fig, smk, "F2 change during shear versus ν — " + common.subtitle(smk))
