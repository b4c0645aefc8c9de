"""F3 (paper Fig. fabric): F_v and F_dev versus eps_dev, five nu (shear series)."""
import sys

sys.path.insert(0, snakemake.scriptdir)  # noqa: F821
import common  # noqa: E402
import numpy as np  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402

smk = common.smk_setup()

fig, (a, b) = plt.subplots(1, 2, figsize=(9, 3.6))
paths = sorted(smk.input.shear, key=common.path_nu)
for colour, path in zip(common.colours(len(paths)), paths):
    s = common.read(path)
    label = f"ν = {common.path_nu(path):g}"
    a.plot(s.col("eps_dev"), s.col("Fv"), color=colour, lw=1, label=label)
    b.plot(s.col("eps_dev"), s.col("Fdev"), color=colour, lw=1, label=label)
a.set(xlabel=r"$\varepsilon_{dev}$ [–]", ylabel=r"isotropic fabric $F_v = \mathrm{tr}\,F$ [–]",
      title="(a)")
b.set(xlabel=r"$\varepsilon_{dev}$ [–]", ylabel=r"deviatoric fabric $F_{dev}$ [–]", title="(b)")
a.legend()
b.legend()
common.save(fig, smk, "F3 fabric during undrained pure shear — " + common.subtitle(smk))
