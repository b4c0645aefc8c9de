"""F3 (paper Fig. fabric): F_v and F_dev versus eps_dev, five nu (shear series)."""
import sys

sys.path.insert(0, snakemake.scriptdir)  # noqa: F821
import common  # noqa: E402

smk = common.smk_setup()
fig = common.shear_series_figure(
    smk,
    "Fv", dict(xlabel=r"$\varepsilon_{dev}$ [–]",
               ylabel=r"isotropic fabric $F_v = \mathrm{tr}\,F$ [–]", title="(a)"),
    "Fdev", dict(xlabel=r"$\varepsilon_{dev}$ [–]", ylabel=r"deviatoric fabric $F_{dev}$ [–]",
                 title="(b)"))
common.save(fig, smk, "F3 fabric during undrained pure shear — " + common.subtitle(smk))
