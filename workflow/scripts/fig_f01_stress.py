"""F1 (paper Fig. stress): P* and sigma*_dev versus eps_dev, five nu (shear series)."""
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
    a.plot(s.col("eps_dev"), s.col("P"), color=colour, lw=1, label=label)
    b.plot(s.col("eps_dev"), s.col("S"), color=colour, lw=1, label=label)
a.set(xlabel=r"deviatoric strain $\varepsilon_{dev}$ [–]", ylabel=r"$P^* = P/k^*$ [–]",
      title="(a) pressure")
b.set(xlabel=r"deviatoric strain $\varepsilon_{dev}$ [–]", ylabel=r"$\sigma^*_{dev}$ [–]",
      title="(b) shear stress")
a.legend()
b.legend()
common.save(fig, smk, "F1 stress during undrained pure shear — " + common.subtitle(smk))
