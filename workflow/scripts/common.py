"""Shared helpers of the workflow's Python scripts: reading and writing series files
(docs/format.md: HDF5, root attribute format = "series", group /series with one float64 dataset
per column, each with a "unit" attribute, the column order in the group attribute "columns"),
the column names of the tools, the paper's values, and figure output.

A quantity a figure needs and a file lacks is an error naming the file, the quantity, the
column name expected and the columns present; nothing is ever made up.
"""

import datetime
import hashlib
import math
import os
import re
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import yaml  # noqa: E402
from columns import COL, COLUMN, REGISTRY_FILE  # noqa: E402,F401  (the column registry)


class WorkflowDataError(RuntimeError):
    pass


# --- the paper's stated values (Kumar, Luding & Magnanimo 2014) ----------------------------------
# config/paper_values.yaml, the file the tools compile in (lib/model/paper_values.hpp).
PAPER_VALUES_FILE = os.path.join(os.path.dirname(os.path.abspath(__file__)), os.pardir, os.pardir,
                                 "config", "paper_values.yaml")
with open(PAPER_VALUES_FILE) as _f:
    PAPER = {name: float(entry["value"]) for name, entry in yaml.safe_load(_f).items()}


# --- the accuracy study (study_gather.py; docs/accuracy.md) -------------------------------------
# The quantities that make "the same relaxed state" (sigma*_dev, F_dev and the moduli,
# by linear response, which is exact for the relaxed state), keys of study_gather's QUANTITIES.
SAME_STATE = ["S_relaxed", "Fdev_relaxed", "B_lin", "A1_lin", "A2_lin", "G_lin"]


# --- cells of Table 1 (fit --table, fit/table.csv) ---------------------------------------------
_NUMBER = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"
_TABLE_CELL = re.compile(rf"^\s*(≈\s*)?({_NUMBER})(?:\s*±\s*({_NUMBER}))?")


def table_cell(text):
    """(value, error) of a Table-1 cell such as "0.0425", "130 ± 3", "≈ 0.2", "0.658-0.6646" or
    "0.7 (series at 0.711)"; (None, None) for a cell without a leading number (not fitted, empty),
    error None where the cell gives none."""
    match = _TABLE_CELL.match(text or "")
    if not match:
        return None, None
    return float(match.group(2)), (float(match.group(3)) if match.group(3) else None)


def paper_verdict(value, error, row):
    """The verdict of fit's Table 1 (lib/model/parameters.cpp, paper_verdict, whose rule this
    mirrors for the realizations' standard errors; tests/workflow/check_verdicts.py holds the two
    equal on a table fit wrote): "yes" within twice the combined standard error of `value` and
    the paper's reference of the table.csv `row` (paper_value, paper_error, paper_approximate,
    paper_high), or within 10 % where the paper writes "≈"; else "no (+5.2 %)"."""
    low = float(row["paper_value"])
    high = float(row["paper_high"]) if row["paper_high"] else low
    combined = math.hypot(error or 0.0, float(row["paper_error"] or 0.0))
    below, above = low - value, value - high
    distance = max(below, above, 0.0)
    if distance <= 2 * combined or (row["paper_approximate"] == "1"
                                    and distance <= 0.1 * abs(low)):
        return "yes"
    nearest = high if above > 0 else low
    return "no (%+.2g %%)" % (100 * (value - nearest) / nearest)


# --- column names ------------------------------------------------------------------------------
# Every name is the registry's (lib/core/columns.yaml, read by columns.py): COL.<name> is the
# column (a str with .unit and .description); a name the registry lacks fails at import.
# COLUMNS: quantity -> the column that carries it (a key not listed must be a column itself).
COLUMNS = {
    "eps_dev": COL.deviatoric_strain,
    "eps_v": COL.volumetric_strain,
    "nu": COL.volume_fraction,
    "P": COL.scaled_pressure,
    "S": COL.scaled_deviatoric_stress,
    "s_dev": COL.stress_ratio,
    "Fv": COL.isotropic_fabric,
    "Fdev": COL.deviatoric_fabric,
    "C": COL.coordination_number,
    "Cstar": COL.corrected_coordination_number,
    "Cstar_p": COL.reduced_coordination_number,
    "phi_r": COL.rattler_fraction,
    # probe rows (one per amplitude and sign)
    "dP": COL.delta_scaled_pressure,
    # the path component H0 : delta sigma* / |H0|, the reading of A2 and G^oct in probe --moduli
    # (docs/linear_response.md)
    "dS": COL.delta_scaled_path_deviatoric_stress,
    "dFv": COL.delta_isotropic_fabric,
    "dFdev": COL.delta_deviatoric_fabric,
    "dCstar": COL.delta_corrected_coordination_number,
    "dCstar_p": COL.delta_reduced_coordination_number,
    # moduli (probe --moduli): DEM probes and linear response
    "B": COL.bulk_modulus,
    "A1": COL.first_anisotropy_modulus,
    "A2": COL.second_anisotropy_modulus,
    "G": COL.octahedral_shear_modulus,
    "B_lin": COL.linear_response_bulk_modulus,
    "A1_lin": COL.linear_response_first_anisotropy_modulus,
    "A2_lin": COL.linear_response_second_anisotropy_modulus,
    "G_lin": COL.linear_response_octahedral_shear_modulus,
    # load-unload probes
    "phase": COL.half,
}


def column_name(key):
    """The column of a quantity key of COLUMNS, or of a column name (checked against the
    registry: a name it lacks is a WorkflowDataError)."""
    if key in COLUMNS:
        return COLUMNS[key]
    if key not in COLUMN:
        raise WorkflowDataError(f"{key}: neither a quantity of common.COLUMNS nor a column of "
                                f"{REGISTRY_FILE}")
    return COLUMN[key]


def description(key):
    """What the column of a quantity holds (the registry's description)."""
    return column_name(key).description


class Series:
    """One series file: columns by name, units, attributes."""

    def __init__(self, path):
        self.path = str(path)
        if not os.path.exists(self.path):
            raise WorkflowDataError(f"{self.path}: missing")
        try:
            with h5py.File(self.path, "r") as f:
                self.root_attrs = {k: _text(v) for k, v in f.attrs.items()}
                if "series" not in f:
                    raise WorkflowDataError(f"{self.path}: no group /series (not a series file)")
                g = f["series"]
                order = [_text(n) for n in g.attrs.get("columns", list(g.keys()))]
                self.names = list(order)
                self.columns = {n: np.asarray(g[n][...], dtype=float) for n in order}
                self.units = {n: _text(g[n].attrs.get("unit", "")) for n in order}
                self.attrs = {k: _text(v) for k, v in g.attrs.items() if k != "columns"}
        except OSError as e:
            raise WorkflowDataError(f"{self.path}: cannot be read as HDF5 ({e})") from e
        self.rows = len(next(iter(self.columns.values()))) if self.columns else 0

    def has(self, key):
        return column_name(key) in self.columns

    def col(self, key):
        name = column_name(key)
        if name not in self.columns:
            raise WorkflowDataError(
                f"{self.path}: no column {name} ({name.description}); "
                f"columns: {', '.join(self.names)}"
            )
        return self.columns[name]

    def get(self, key, default=None):
        return self.col(key) if self.has(key) else default

    def prefixed(self, prefix, key):
        """Column of quantity `key` in a gathered table (prefix_<column name>)."""
        column = column_name(key)
        name = f"{prefix}_{column}"
        if name not in self.columns:
            raise WorkflowDataError(
                f"{self.path}: no column {name} ({column.description} of the {prefix} "
                f"states); columns: {', '.join(self.names)}"
            )
        return self.columns[name]

    def has_prefixed(self, prefix, key):
        return f"{prefix}_{column_name(key)}" in self.columns

    def resampled(self, along, at):
        """A copy with every column interpolated linearly at the path coordinates `at` of the
        column `along` (a realization on the rows of the realizations' mean, realization_mean)."""
        own = path_coordinate(self.col(along))
        copy = object.__new__(Series)
        copy.__dict__.update(self.__dict__)
        copy.columns = {n: np.interp(at, own, v) for n, v in self.columns.items()}
        copy.rows = len(at)
        return copy


def path_coordinate(values):
    """Accumulated |change| of a column: the distance along an imposed strain path, rising
    even where the path turns back (the cyclic test)."""
    return np.concatenate(([0.0], np.cumsum(np.abs(np.diff(values)))))


# --- realizations (config key `realizations`, rule realization_mean) ---------------------------
# A mean file holds the realizations' mean of every column, <column>_standard_error beside it,
# and in its attributes the realizations' files (one a line) and how their rows were matched
# (along: the column of the imposed strain whose path coordinate they share, or rows). A run of one realization has neither: its errors are None and nothing is drawn.
ERROR_SUFFIX = "_standard_error"


def standard_error(values):
    """Standard error of the mean over the first axis (the realizations), ddof = 1."""
    values = np.asarray(values, dtype=float)
    return np.std(values, axis=0, ddof=1) / np.sqrt(values.shape[0])


def realizations(series):
    """The realizations of a mean file on its rows, or [series] itself for a single run."""
    paths = series.attrs.get("realizations")
    if not paths:
        return [series]
    members = [read(p) for p in paths.split("\n")]
    along = series.attrs["along"]
    if along != "rows":
        at = path_coordinate(series.col(along))
        members = [m.resampled(along, at) for m in members]
    return members


def mean_and_error(series, quantity):
    """(mean, standard error) over the realizations of quantity(realization) -- a derived value
    such as a ratio of columns, computed per realization before averaging; error None for a
    single run."""
    values = [np.asarray(quantity(m), dtype=float) for m in realizations(series)]
    if len(values) == 1:
        return values[0], None
    return np.mean(values, axis=0), standard_error(values)


def values_and_errors(pairs):
    """Arrays (values, errors) from a list of mean_and_error results; errors None for one run."""
    values = np.array([v for v, _ in pairs])
    errors = None if pairs[0][1] is None else np.array([e for _, e in pairs])
    return values, errors


def subset(error, rows):
    """error[rows], or None for one run."""
    return None if error is None else error[rows]


def column_error(series, key):
    """The standard error over the realizations of a column of a mean file, else None (`key`: a
    quantity of COLUMNS or a column's name, maybe a gathered table's prefixed one)."""
    return series.columns.get(COLUMNS.get(key, key) + ERROR_SUFFIX)


def band(ax, x, y, error, *args, **kwargs):
    """A line; with an error, its mean +- standard error as a shaded band (x rising) or as two
    thin lines (a path that turns back, e.g. the cyclic test)."""
    lines = ax.plot(x, y, *args, **kwargs)
    if error is None:
        return lines
    colour = lines[0].get_color()
    if np.all(np.diff(x) >= 0):
        ax.fill_between(x, y - error, y + error, color=colour, alpha=0.25, lw=0)
    else:
        for sign in (-1, 1):
            ax.plot(x, y + sign * error, "-", color=colour, lw=0.5, alpha=0.6)
    return lines


def points(ax, x, y, fmt, xerr=None, yerr=None, every=1, **kwargs):
    """Symbols; with errors, error bars of the standard error (each `every`-th point)."""
    if xerr is None and yerr is None:
        return ax.plot(x, y, fmt, **kwargs)
    return ax.errorbar(x, y, xerr=xerr, yerr=yerr, fmt=fmt, errorevery=every, capsize=1.5,
                       elinewidth=0.7, **kwargs)


def _text(value):
    if isinstance(value, bytes):
        return value.decode()
    if isinstance(value, np.ndarray):
        return [_text(v) for v in value.tolist()]
    return value


def read(path):
    return Series(path)


def sha256(path):
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def unit_of(path, name, units):
    """The unit of a column to be written: a registry column's is the registry's (a different
    one given in `units` is an error), another's the one given, else "1"."""
    given = units.get(name) or ""
    if name in COLUMN:
        if given and given != COLUMN[name].unit:
            raise WorkflowDataError(f"{path}: column {name} in unit {given}, but "
                                    f"{REGISTRY_FILE} says {COLUMN[name].unit}")
        return COLUMN[name].unit
    return given or "1"


def write_series(path, columns, units, attributes, tool, inputs):
    """Writes a series file in the tools' format (atomically: temporary file, then rename);
    `units` may leave out the registry's columns (they are written in the registry's unit)."""
    names = [str(n) for n in columns]  # plain str (a Column is a str with a unit)
    if not names:
        raise WorkflowDataError(f"{path}: refusing to write a series without columns")
    rows = {len(columns[n]) for n in names}
    if len(rows) != 1:
        raise WorkflowDataError(f"{path}: columns of different lengths {sorted(rows)}")
    for n in names:
        if not np.all(np.isfinite(np.asarray(columns[n], dtype=float))):
            raise WorkflowDataError(f"{path}: column {n} has non-finite values")
    os.makedirs(os.path.dirname(path) or ".", exist_ok=True)
    temporary = f"{path}.tmp{os.getpid()}"
    str_type = h5py.string_dtype("utf-8")
    with h5py.File(temporary, "w") as f:
        f.attrs.create("format", "series", dtype=str_type)
        f.attrs["format_version"] = np.int64(1)
        f.attrs.create("tool", tool, dtype=str_type)
        f.attrs.create("tool_version", "workflow", dtype=str_type)
        f.attrs.create("command_line", " ".join(sys.argv), dtype=str_type)
        created = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ")
        f.attrs.create("created", created, dtype=str_type)
        parents = f.create_group("provenance/parent_sha256")
        for p in inputs:
            parents.attrs.create(str(p), sha256(p), dtype=str_type)
        g = f.create_group("series")
        g.attrs.create("columns", names, dtype=str_type)
        for key, value in attributes.items():
            g.attrs.create(key, str(value), dtype=str_type)
        for n in names:
            d = g.create_dataset(n, data=np.asarray(columns[n], dtype=np.float64))
            d.attrs.create("unit", unit_of(path, n, units), dtype=str_type)
    os.replace(temporary, path)


# --- parameters of the fit ---------------------------------------------------------------------
def load_params(path):
    with open(path) as f:
        data = yaml.safe_load(f)
    if not isinstance(data, dict):
        raise WorkflowDataError(f"{path}: expected a YAML mapping of fitted parameters")
    return data


def param(params, source, *paths, required=True):
    """The first of several key paths ('bulk.p0', 'p0') found in the fit's YAML; a value may be
    a number or a mapping with 'value'."""
    for p in paths:
        node = params
        for key in p.split("."):
            if isinstance(node, dict) and key in node:
                node = node[key]
            else:
                node = None
                break
        if isinstance(node, dict) and "value" in node:
            node = node["value"]
        if isinstance(node, (int, float)):
            return float(node)
    if required:
        raise WorkflowDataError(f"{source}: no fitted parameter at any of {list(paths)}")
    return None


# --- figures -----------------------------------------------------------------------------------
def start(snakemake):
    """Sends the script's output to the rule's log and sets a common style."""
    if snakemake.log:
        log = open(snakemake.log[0], "w")
        sys.stdout = log
        sys.stderr = log
    plt.rcParams.update(
        {
            "figure.dpi": 110,
            "savefig.dpi": 150,
            "font.size": 9,
            "axes.grid": True,
            "grid.alpha": 0.3,
            "legend.fontsize": 7,
            "legend.frameon": False,
            "lines.markersize": 4,
        }
    )


def write_text(path, text):
    """Writes text to path through a temporary and a rename (never a half-written file)."""
    temporary = f"{path}.tmp{os.getpid()}"
    with open(temporary, "w", newline="") as f:
        f.write(text)
    os.replace(temporary, path)


def save_figure(fig, stem, extensions=("png", "pdf")):
    """fig as stem.png and stem.pdf, each through a temporary and a rename."""
    for key in extensions:
        path = f"{stem}.{key}"
        temporary = f"{path}.tmp{os.getpid()}.{key}"
        fig.savefig(temporary)
        os.replace(temporary, path)


def save(fig, snakemake, title=None):
    if title:
        fig.suptitle(title, fontsize=10)
    if fig.legends:  # a figure-level legend below the panels
        fig.tight_layout(rect=(0, 0.13, 1, 1))
    else:
        fig.tight_layout()
    for key in ("png", "pdf"):
        path = getattr(snakemake.output, key)
        os.makedirs(os.path.dirname(path), exist_ok=True)
        save_figure(fig, path[: -len(key) - 1], (key,))
    plt.close(fig)
    print("wrote", snakemake.output.png, snakemake.output.pdf)


def shear_series_figure(snakemake, left, left_axes, right, right_axes):
    """Two panels of the quantities `left` and `right` versus eps_dev, one line for each nu of
    the shear series (input.shear; with realizations their mean and its standard error as a
    band); `left_axes`, `right_axes`: the panels' Axes.set keywords."""
    fig, (a, b) = plt.subplots(1, 2, figsize=(9, 3.6))
    paths = sorted(snakemake.input.shear, key=path_nu)
    for colour, path in zip(colours(len(paths)), paths):
        s = read(path)
        label = f"ν = {path_nu(path):g}"
        band(a, s.col("eps_dev"), s.col(left), column_error(s, left), color=colour, lw=1,
             label=label)
        band(b, s.col("eps_dev"), s.col(right), column_error(s, right), color=colour, lw=1,
             label=label)
    a.set(**left_axes)
    b.set(**right_axes)
    a.legend()
    b.legend()
    return fig


def colours(n):
    cmap = plt.get_cmap("viridis")
    return [cmap(x) for x in np.linspace(0.0, 0.9, max(n, 1))]


def subtitle(snakemake):
    p = snakemake.params
    ensemble = (f", mean ± standard error of {p.realizations} realizations"
                if p.realizations > 1 else "")
    return f"config {p.config_name}: N = {p.particles}, w = {p.polydispersity}{ensemble}"


def paper_vline(ax, x, label, color="crimson", style=":"):
    ax.axvline(x, color=color, ls=style, lw=1.0, label=label)


def path_nu(series_path):
    """nu from a file name like .../nu0.706/series.h5 or .../nu0.706.h5."""
    for part in reversed(str(series_path).replace(".h5", "").split("/")):
        if part.startswith("nu"):
            return float(part[2:])
    raise WorkflowDataError(f"{series_path}: no nu<value> in the path")


def path_w(series_path):
    for part in str(series_path).split("/"):
        if part.startswith("w") and part[1:].replace(".", "").isdigit():
            return part[1:]
    raise WorkflowDataError(f"{series_path}: no w<value> in the path")


def steady_mean(x, y, x_from):
    mask = x >= x_from
    if not np.any(mask):
        raise WorkflowDataError(f"no rows with eps_dev >= {x_from} for a steady-state average")
    return float(np.mean(y[mask]))


def zero_crossing(x, y):
    """The first x where y changes sign (linear interpolation), or None."""
    order = np.argsort(x)
    x, y = np.asarray(x)[order], np.asarray(y)[order]
    for i in range(len(x) - 1):
        if y[i] == 0:
            return float(x[i])
        if y[i] * y[i + 1] < 0:
            return float(x[i] - y[i] * (x[i + 1] - x[i]) / (y[i + 1] - y[i]))
    return None


# --- helpers shared by the figures -------------------------------------------------------------
def smk_setup():
    """(snakemake object, started) for a script: import as `smk = common.smk_setup()`."""
    smk = sys.modules["__main__"].__dict__.get("snakemake")
    if smk is None:
        raise RuntimeError("this script runs inside a Snakemake `script:` rule")
    start(smk)
    return smk


def probe_points(series, key):
    """(amplitude, response, sign) of a gathered probe file; the response of a negative probe
    is multiplied by -1 so that an elastic response collapses on the positive one."""
    amp = series.get(COL.requested_amplitude)
    if amp is None:
        amp = series.col(COL.amplitude)
    sign = series.get(COL.requested_sign)
    if sign is None:
        sign = series.get(COL.sign, np.ones_like(amp))
    amp = np.abs(np.asarray(amp, dtype=float))
    return amp, np.asarray(series.col(key)) * np.sign(sign), np.sign(sign)


def state_row(path_table, eps):
    """Row index of the state with target eps_dev = eps in a gathered path table."""
    targets = path_table.col(COL.target_strain)
    hits = np.where(np.isclose(targets, float(eps), rtol=1e-9, atol=1e-12))[0]
    if len(hits) != 1:
        raise WorkflowDataError(f"{path_table.path}: no state at eps_dev = {eps} ({targets})")
    return int(hits[0])


def elastic_slope(amp, y, limit):
    """Least-squares slope through the origin of y(amp) over amp < limit."""
    mask = (amp > 0) & (amp < limit)
    if mask.sum() < 1:
        return None
    return float(np.sum(amp[mask] * y[mask]) / np.sum(amp[mask] ** 2))


def modulus_column_name(table, key):
    """The quantity modulus_column reads: the DEM-probe value, else the linear response."""
    return key if table.has(key) or not table.has(key + "_lin") else key + "_lin"


def modulus_column(table, key):
    """A modulus of a moduli table: the DEM-probe value, else the linear response."""
    return table.col(modulus_column_name(table, key))
