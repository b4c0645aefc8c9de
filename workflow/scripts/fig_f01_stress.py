"""F1 (paper Fig. stress): P* and sigma*_dev versus eps_dev, five nu (shear series)."""
import sys

sys.path.insert(0, snakemake.scriptdir)  # noqa: F821
import common  # noqa: E402

smk = common.smk_setup()
fig = common.shear_series_figure(
    smk,
    "P", dict(xlabel=r"deviatoric strain $\varepsilon_{dev}$ [–]", ylabel=r"$P^* = P/k^*$ [–]",
              title="(a) pressure"),
    "S", dict(xlabel=r"deviatoric strain $\varepsilon_{dev}$ [–]", ylabel=r"$\sigma^*_{dev}$ [–]",
              title="(b) shear stress"))
common.save(fig, smk, "F1 stress during undrained pure shear — " + common.subtitle(smk))
