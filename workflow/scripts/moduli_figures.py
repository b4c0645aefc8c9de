"""Shared parts of the moduli figures F10-F13 (paper section 5): the per-nu path tables of the
main polydispersity (input.paths), the fitted parameters (input.fit), one colour per nu, panel
(a) (the response of the states along the path at sweep.nu to small probes, input.probes), the
initial and steady states of a table, the two-panel figure and its saving. With realizations
the tables and probes are their means, drawn with error bars of the standard error (a ratio
of moduli per realization first).

A script starts with `m = moduli_figures.setup()` (in place of `common.smk_setup()`)."""

import matplotlib.pyplot as plt
import numpy as np

import common
import relations


def setup():
    """The ModuliFigure of the running Snakemake rule (its log and style set up)."""
    return ModuliFigure(common.smk_setup())


class ModuliFigure:
    """The inputs and parameters (PLOT_PARAMS) of one moduli figure's rule."""

    def __init__(self, smk):
        self.smk = smk
        self.params = smk.params
        self.tables = sorted((common.read(q) for q in smk.input.paths),
                             key=lambda t: common.path_nu(t.path))
        self.fit = common.load_params(smk.input.fit)
        self.ours = relations.fitted(self.fit, smk.input.fit)
        nus = [common.path_nu(t.path) for t in self.tables]
        self.colours = dict(zip(nus, common.colours(len(self.tables))))

    def two_panels(self):
        """fig, (a, b): the figure of F10-F12, panel (a) left and panel (b) right."""
        return plt.subplots(1, 2, figsize=(10, 3.8))

    def initial_steady(self, t):
        """Masks of the initial (eps_dev <= initial_up_to) and steady (eps_dev >= steady_from)
        states of a path table."""
        eps = t.col(common.COL.target_strain)
        return eps <= self.params.initial_up_to, eps >= self.params.steady_from

    def path_probe_panel(self, ax, mode, key, xlabel, ylabel, modulus):
        """Panel (a): response of the states along the path at sweep.nu to small probes; without
        path probes (sweep.path_amplitudes empty) the zero-amplitude modulus lines of each state."""
        p = self.params
        table = next(t for t in self.tables
                     if f"{common.path_nu(t.path):g}" == f"{float(p.nu_sweep):g}")
        eps_all = table.col(common.COL.target_strain)
        cmap = plt.get_cmap("plasma")
        norm = plt.Normalize(float(min(eps_all)), float(max(eps_all)))
        probes = [q for q in self.smk.input.probes if q.endswith(f"/{mode}.h5")]
        if probes:
            for q in probes:
                s = common.read(q)
                eps = float(q.split("/eps")[-1].split("/")[0])
                amp, y, sign = common.probe_points(s, key)
                o = np.argsort(amp)
                error = common.column_error(s, key)
                common.points(ax, np.concatenate([[0], amp[o]]), np.concatenate([[0], y[o]]),
                              "o-", yerr=None if error is None else np.concatenate([[0], error[o]]),
                              color=cmap(norm(eps)), ms=3, lw=0.8)
            how = "DEM probes"
        else:
            grid = np.array([0.0, 1e-4])
            for i, eps in enumerate(eps_all):
                m = common.modulus_column(table, modulus)[i]
                ax.plot(grid, m * grid, "-", color=cmap(norm(eps)), lw=0.8)
            how = f"{modulus} of probe --moduli (no path probes configured)"
        sm = plt.cm.ScalarMappable(cmap=cmap, norm=norm)
        plt.colorbar(sm, ax=ax, label=r"state $\varepsilon_{dev}$")
        ax.set(xlabel=xlabel + " [–]", ylabel=ylabel + " [–]",
               title=f"(a) ν = {p.nu_sweep}: {how}")
        ax.ticklabel_format(axis="x", style="sci", scilimits=(-2, 2))

    def anisotropy_panel(self, ax, modulus, ylabel, equation, parameter, paper_lines):
        """Panel (b) of F11/F12: modulus/B versus F_dev for each nu, with Eq. (equation)/B =
        parameter F_dev of our fit and the paper's lines, each (value, format, plot keywords)."""
        hi = 0.0
        for t in self.tables:
            nu = common.path_nu(t.path)
            Fdev = t.col("Fdev")
            ratio, error = common.mean_and_error(t, lambda m: common.modulus_column(m, modulus)
                                                 / common.modulus_column(m, "B"))
            common.points(ax, Fdev, ratio, "o", xerr=common.column_error(t, "Fdev"), yerr=error,
                          color=self.colours[nu], label=f"ν = {nu:g}")
            hi = max(hi, float(np.max(Fdev)))
        x = np.linspace(0, hi * 1.05, 50)
        relations.require(self.ours, [parameter], self.smk.input.fit)
        value = self.ours[parameter]
        ax.plot(x, value * x, "k-", label=f"Eq. ({equation})/B, our {parameter} = {value:.3g}")
        for paper_value, fmt, keywords in paper_lines:
            ax.plot(x, paper_value * x, fmt, **keywords)
        ax.set(xlabel=r"deviatoric fabric $F_{dev}$ [–]", ylabel=ylabel, title="(b)")
        ax.legend()

    def save(self, fig, name):
        """Saves the figure (input.png, input.pdf) titled `name — config ...`."""
        common.save(fig, self.smk, name + " — " + common.subtitle(self.smk))
