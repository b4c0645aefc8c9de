"""F2 (paper Fig. changewithnu): final - initial P* and F_v versus nu; Delta B marked; zero
crossings (ours dashed, paper's dotted). Final = mean over eps_dev >= states.steady_from,
initial = first row of the shear series."""
import sys

sys.path.insert(0, snakemake.scriptdir)  # noqa: F821
import common  # noqa: E402
import numpy as np  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402

smk = common.smk_setup()

p = smk.params
nus, dP, dF = [], [], []
for path in smk.input.shear:
    s = common.read(path)
    eps = s.col("eps_dev")
    nus.append(common.path_nu(path))
    dP.append(common.steady_mean(eps, s.col("P"), p.steady_from) - s.col("P")[0])
    dF.append(common.steady_mean(eps, s.col("Fv"), p.steady_from) - s.col("Fv")[0])
order = np.argsort(nus)
nus, dP, dF = np.array(nus)[order], np.array(dP)[order], np.array(dF)[order]

bnu, dB = [], []
for path in smk.input.paths:
    t = common.read(path)
    eps = t.col("target_strain")
    B = common.modulus_column(t, "B")
    initial = eps <= p.initial_up_to
    if not initial.any():
        raise common.WorkflowDataError(f"{path}: no state with eps_dev <= {p.initial_up_to}")
    bnu.append(common.path_nu(path))
    dB.append(common.steady_mean(eps, B, p.steady_from) - float(np.mean(B[initial])))

fig, (a, b) = plt.subplots(1, 2, figsize=(9, 3.6))
a.plot(nus, dP, "ko-", label=r"$\Delta P^*$ (final − initial)")
a.axhline(0, color="grey", lw=0.8)
ab = a.twinx()
ab.plot(bnu, dB, "rs", label=r"$\Delta B$ (steady − initial)")
ab.set_ylabel(r"$\Delta B$ [–]", color="red")
ab.grid(False)
b.plot(nus, dF, "ko-", label=r"$\Delta F_v$ (final − initial)")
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
