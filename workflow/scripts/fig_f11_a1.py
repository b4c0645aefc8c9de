"""F11 (paper Figs. dPdepsdev, A1): (a) delta P* versus delta eps_dev for the states at
sweep.nu; (b) A1/B versus F_dev, five nu, with Eq. (A_1)/B = a_I F_dev (ours; paper 1 and 0.66)."""
import sys

sys.path.insert(0, snakemake.scriptdir)  # noqa: F821
import common  # noqa: E402
import moduli_figures  # noqa: E402

m = moduli_figures.setup()
fig, (a, b) = m.two_panels()
m.path_probe_panel(a, "deviatoric", "dP", r"$\delta\varepsilon_{dev}$", r"$\delta P^*$", "A1")
m.anisotropy_panel(b, "A1", r"$A_1/B$ [–]", "A_1", "a_I", [
    (common.PAPER["a_I"], "r:", dict(label="paper Table 1: a_I = %g" % common.PAPER["a_I"])),
    (common.PAPER["a_I_text"], "m--",
     dict(lw=0.8, label="paper text: a_I ≈ %g" % common.PAPER["a_I_text"])),
])
m.save(fig, "F11 first anisotropy modulus")
