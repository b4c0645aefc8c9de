"""F12 (paper Figs. dtaudepsv, A2): (a) delta sigma*_dev versus 3 delta eps_v for the states at
sweep.nu; (b) A2/B versus F_dev, five nu, with Eq. (A_2)/B = a_II F_dev (ours; paper 1)."""
import sys

sys.path.insert(0, snakemake.scriptdir)  # noqa: F821
import common  # noqa: E402
import moduli_figures  # noqa: E402

m = moduli_figures.setup()
fig, (a, b) = m.two_panels()
m.path_probe_panel(a, "isotropic", "dS", r"$3\delta\varepsilon_v$", r"$\delta\sigma^*_{dev}$", "A2")
m.anisotropy_panel(b, "A2", r"$A_2/B$ [–]", "A_2", "a_II", [
    (common.PAPER["a_II"], "r:", dict(label="paper Table 1: a_II = %g" % common.PAPER["a_II"])),
])
m.save(fig, "F12 second anisotropy modulus")
