# Shared definitions: the configuration, the grid (nu, w, eps_dev, probe amplitudes) and the
# paths of every file. Each file name carries its wildcard values formatted by fmt() (shortest
# "%.6g" form: 0.706, 0.0065, 1e-06), so a path can be built from a number and parsed back.

import os
import sys

import yaml

sys.path.insert(0, os.path.join(workflow.basedir, "scripts"))
from columns import COL  # noqa: E402  (the column registry, lib/core/columns.yaml)


def fmt(value):
    """Wildcard text of a number: 0.706 -> '0.706', 1e-6 -> '1e-06', 3 -> '3'."""
    return "%.6g" % float(value)


_REQUIRED = object()


def cfg(*keys, default=_REQUIRED):
    """config[k1][k2]... Every key of the default run has its value in config/config.yaml, which
    the Snakefile reads before any --configfile when run from the repository root (a run with
    --directory elsewhere names it as its first --configfile, tests/workflow/smoke.sh): the
    defaults live there, once, and a missing key (None counts as missing) is an error naming it.
    A key that config.yaml leaves out (an optional part, or a default derived from another key)
    is read with its default."""
    node = config
    for key in keys:
        if not isinstance(node, dict) or node.get(key) is None:
            if default is _REQUIRED:
                raise WorkflowError(f"config key {'.'.join(keys)}: missing (config/config.yaml "
                                    "gives every key of the default run its value)")
            return default
        node = node[key]
    return node


# Options of one tool that exclude each other: a later section naming one drops the others.
EXCLUSIVE_OPTIONS = [{"rate", "probe-steps"}]


def options(*sections):
    """Extra command-line options from config mappings {option: value} (their option names are
    in workflow/schemas/config.schema.yaml), e.g. {relax-method: fire, kinetic-tolerance: 1.0e-8}
    -> '--relax-method fire --kinetic-tolerance 1e-08'. A value true gives a bare flag, false
    leaves the option out. With several sections a later one overrides the earlier ones key by
    key (and drops the options its keys exclude)."""
    merged = {}
    for section in sections:
        for key, value in cfg(*section, default={}).items():
            for group in EXCLUSIVE_OPTIONS:
                if key in group:
                    for other in group - {key}:
                        merged.pop(other, None)
            merged[key] = value
    parts = []
    for key, value in merged.items():
        flag = f"--{key}"
        if value is True:
            parts.append(flag)
        elif value is False:
            continue
        else:
            parts.append(f"{flag} {value}")
    return " ".join(parts)


def _unique(values):
    out = []
    for v in values:
        if fmt(v) not in [fmt(o) for o in out]:
            out.append(float(v))
    return out


# The paper's stated values (docs/model.md), read by the figures that mark them.
PAPER_VALUES = os.path.normpath(os.path.join(workflow.basedir, "..", "config", "paper_values.yaml"))


# --- folders -----------------------------------------------------------------------------------
NAME = cfg("name")
RES = os.path.join(cfg("results_root"), NAME)
BIN = cfg("bin")
LOGS = f"{RES}/logs"
BENCH = f"{RES}/benchmarks"
SCENE = cfg("scene")


def scene_is_frictional():
    """Whether the run's scene names a tangential law (contact.tangential): the linear response
    refuses such a scene (docs/contact_laws.md), so probe --moduli runs without it."""
    if not SCENE:
        return False
    import yaml

    with open(SCENE) as f:
        scene = yaml.safe_load(f) or {}
    return bool((scene.get("contact") or {}).get("tangential"))


NO_LINEAR_RESPONSE = "--no-linear-response" if scene_is_frictional() else ""
THREADS_SIM = int(cfg("threads", "simulation"))
THREADS_PROBE = int(cfg("threads", "probe"))

# --- realizations ------------------------------------------------------------------------------
# Independent preparations (generate --seed seed, seed + 1, ...) run through the whole chain.
# Every per-realization path carries the wildcard {real}: empty with one realization, so that
# the default run's files stay where they were, "r<k>/" with several (results/<name>/r<k>/...).
# With several, the figures read the realizations' means (rule realization_mean, under mean/)
# and fit/params.yaml is the pooled fit with the realization-to-realization scatter.
REALIZATIONS = int(cfg("realizations"))
ENSEMBLE = REALIZATIONS > 1
REALS = [f"r{k}/" for k in range(1, REALIZATIONS + 1)] if ENSEMBLE else [""]
# what the figures and the model lines read: the one realization, or the means
SUMMARY = "mean/" if ENSEMBLE else ""


# The imposed strain along which the series of a driven run are averaged, by the end of the
# file name (the realizations share the strain path, not their rows or times); other files (path
# tables, gathered probes, the model's series) are averaged row by row.
ALIGNED_ON = {
    "series.h5": str(COL.deviatoric_strain),  # shear and cyclic shear (plain str: a rule param)
    "unloading.h5": str(COL.volume_fraction),
    ".path.h5": str(COL.applied_strain),  # load-unload probes
}


def mean_of(path):
    """(mean file, the realizations' files, along) of one file under mean/."""
    what = path[len(f"{RES}/{SUMMARY}") :]
    along = next((column for end, column in ALIGNED_ON.items() if what.endswith(end)), "rows")
    return path, [f"{RES}/{real}{what}" for real in REALS], along


def realization_seed(real):
    """generate --seed of a realization ("" or "r<k>/"): seed + k - 1."""
    return int(cfg("seed")) + (int(real[1:-1]) - 1 if real else 0)


# The figures, by id: file name, script, report title, inputs (workflow/figures.yaml).
with open(os.path.join(workflow.basedir, "figures.yaml")) as figures_file:
    FIGURES = yaml.safe_load(figures_file)
# a figure with `needs: KEY` is drawn by default only where the config sets KEY (F15, the cyclic
# test beyond the paper, where cyclic_independent is set)
ENABLED = cfg("figures", default=[f for f, e in FIGURES.items() if "needs" not in e or cfg(e["needs"], default=None)])

# --- the grid ----------------------------------------------------------------------------------
W_MAIN = fmt(cfg("polydispersity"))
NU0 = float(cfg("compression", "nu0"))
NU_MAX = float(cfg("compression", "nu_max"))

NU_MAIN = [fmt(v) for v in _unique(cfg("nu_main"))]  # F1, F3, F10-F13
NU_CHANGE = [fmt(v) for v in _unique(cfg("nu_change") + cfg("nu_main"))]
STATE_STRAINS = [fmt(v) for v in _unique(cfg("states", "strains"))]
STEADY_FROM = float(cfg("states", "steady_from"))
INITIAL_UP_TO = float(cfg("states", "initial_up_to"))

NU_SWEEP = fmt(cfg("sweep", "nu"))  # F5, F6-F8, panels (a) of F10-F13
SWEEP_STRAINS = [fmt(v) for v in _unique(cfg("sweep", "strains"))]
SWEEP_AMPLITUDES = [fmt(v) for v in _unique(cfg("sweep", "amplitudes"))]
SWEEP_SIGNS = [{"+": "pos", "-": "neg"}[str(s)] for s in cfg("sweep", "signs")]
PATH_AMPLITUDES = [fmt(v) for v in _unique(cfg("sweep", "path_amplitudes"))]

LU_NUS = [fmt(v) for v in _unique(cfg("load_unload", "nu"))]  # F9
LU_STRAIN = fmt(cfg("load_unload", "strain"))
LU_AMPLITUDES = {
    str(k): fmt(v) for k, v in (cfg("load_unload", "amplitudes") or {}).items()
}

FAB_NU = fmt(cfg("fabric_comparison", "nu"))  # F4
FAB_WS = [fmt(v) for v in cfg("fabric_comparison", "w")]

CYC_NU = fmt(cfg("cyclic", "nu"))  # F14
CYC_TURNING = [float(v) for v in cfg("cyclic", "turning_points")]
# a second cyclic test the paper did not run (F15), predicted with the same calibration
IND_NU = fmt(cfg("cyclic_independent", "nu")) if cfg("cyclic_independent", default=None) else None
# eps_dev turning points of each cyclic test, by its volume fraction (the tests' folders)
CYCLIC_TURNING = {CYC_NU: CYC_TURNING}
if IND_NU:
    CYCLIC_TURNING[IND_NU] = [float(v) for v in cfg("cyclic_independent", "turning_points")]


def cyclic_turning_points(nu):
    """eps_dev the cyclic test at nu turns at (cyclic or cyclic_independent)."""
    if nu not in CYCLIC_TURNING:
        raise ValueError(f"no cyclic test at nu = {nu} (cyclic.nu {CYC_NU}, cyclic_independent.nu {IND_NU})")
    return CYCLIC_TURNING[nu]


def cyclic_model_path(nu):
    """predict --path along the cyclic test at nu: cyclic.model_path for F14's, else the
    increments between the turning points."""
    if nu == CYC_NU and cfg("cyclic", "model_path", default=None):
        return cfg("cyclic", "model_path")
    points = cyclic_turning_points(nu)
    return ",".join("dev:%+g" % (b - a) for a, b in zip([0.0] + points[:-1], points))

MODES = ["isotropic", "deviatoric"]
SIGN_CHAR = {"pos": "+", "neg": "-"}

SHEAR_TO = float(cfg("shear", "to"))
# shear series given to fit (s_dev^max, F_dev^max, beta_F and their nu-relations): nu_main
# unless fit.shear_nu lists others (each must be one of nu_main or nu_change)
FIT_SHEAR_NUS = [fmt(v) for v in _unique(cfg("fit", "shear_nu", default=cfg("nu_main")))]


def unloading_nus(w):
    """Volume fractions at which the unloading branch of polydispersity w writes a state."""
    nus = []
    if w == W_MAIN:
        nus.extend([*NU_MAIN, *NU_CHANGE, NU_SWEEP, *CYCLIC_TURNING, *LU_NUS])
    if w in FAB_WS:
        nus.append(FAB_NU)
    return sorted(set(nus), key=float, reverse=True)


def snapshot_strains(w, nu):
    """eps_dev at which the shear test of (w, nu) writes a state to be relaxed and probed."""
    if w != W_MAIN:
        return []
    strains = list(STATE_STRAINS) if nu in NU_MAIN else []
    if nu == NU_SWEEP:
        strains += SWEEP_STRAINS
    if nu in LU_NUS:
        strains.append(LU_STRAIN)
    return sorted(set(strains), key=float)


def probe_amplitudes(nu, eps, mode):
    """(amplitude, sign) pairs probed by `probe --mode` on the relaxed state (nu, eps)."""
    pairs = set()
    if nu == NU_SWEEP and eps in SWEEP_STRAINS:
        pairs |= {(a, s) for a in SWEEP_AMPLITUDES for s in SWEEP_SIGNS}
    if nu == NU_SWEEP and eps in STATE_STRAINS:
        pairs |= {(a, "pos") for a in PATH_AMPLITUDES}
    return sorted(pairs, key=lambda p: (float(p[0]), p[1]))


def _check_grid():
    problems = []
    for nu in set(unloading_nus(W_MAIN)) | {FAB_NU}:
        if not NU0 <= float(nu) <= NU_MAX:
            problems.append(f"nu = {nu} is outside the unloading branch [{NU0}, {NU_MAX}]")
    for eps in STATE_STRAINS + SWEEP_STRAINS + [LU_STRAIN]:
        if not 0 < float(eps) <= SHEAR_TO:
            problems.append(f"eps_dev = {eps} is outside (0, shear.to = {SHEAR_TO}]")
    if not NU_MAIN:
        problems.append("nu_main is empty")
    if NU_SWEEP not in NU_MAIN:
        problems.append(f"sweep.nu = {NU_SWEEP} must be one of nu_main {NU_MAIN}")
    for nu in LU_NUS:
        if nu not in NU_MAIN:
            problems.append(f"load_unload.nu {nu} must be one of nu_main {NU_MAIN}")
    for nu in FIT_SHEAR_NUS:
        if nu not in NU_CHANGE:
            problems.append(f"fit.shear_nu {nu} is not sheared (not in nu_main or nu_change)")
    if W_MAIN not in FAB_WS:
        problems.append(f"fabric_comparison.w must contain polydispersity {W_MAIN}")
    if len(STATE_STRAINS) < 2:
        problems.append("states.strains needs at least two strains (initial and steady)")
    if min(float(e) for e in STATE_STRAINS) > INITIAL_UP_TO:
        problems.append(f"states.strains has no state with eps_dev <= {INITIAL_UP_TO}")
    if max(float(e) for e in STATE_STRAINS) < STEADY_FROM:
        problems.append(f"states.strains has no state with eps_dev >= {STEADY_FROM}")
    if not SWEEP_AMPLITUDES:
        problems.append("sweep.amplitudes is empty")
    if set(LU_AMPLITUDES) != {"small", "medium", "large"}:
        problems.append("load_unload.amplitudes needs the keys small, medium, large")
    for fid in ENABLED:
        if fid not in FIGURES:
            problems.append(f"figures: {fid} is not a figure of workflow/figures.yaml")
        elif "needs" in FIGURES[fid] and not cfg(FIGURES[fid]["needs"], default=None):
            problems.append(f"figures: {fid} needs the config key {FIGURES[fid]['needs']}")
    if IND_NU == CYC_NU:
        problems.append(f"cyclic_independent.nu {IND_NU} is cyclic.nu: the tests would share a folder")
    if problems:
        raise ValueError("config: " + "; ".join(problems))


_check_grid()


wildcard_constraints:
    w="[0-9.]+",
    nu="[0-9.]+",
    eps="[0-9.e+-]+",
    amp="[0-9.e+-]+",
    mode="isotropic|deviatoric",
    sign="pos|neg",
    stage="unrelaxed|relaxed",
    real="r[0-9]+/" if ENSEMBLE else "(?:)",  # "(?:)": only the empty text


# --- paths -------------------------------------------------------------------------------------
# Every file of a run, once. A rule passes wildcard placeholders ("{real}", "{w}", ...), which
# come back as the rule's pattern; a function of the DAG passes values. real is "" or "r<k>/"
# (a realization), SUMMARY the realizations' mean or the single run.
def gas_file(real, w):
    return f"{RES}/{real}gas/w{w}.h5"


def compress_file(real, w, name):
    """name: initial (the relaxed gas at nu0) and gas_compression (its series), loaded and
    loading, unloaded and unloading (the branches' end states and series)."""
    return f"{RES}/{real}compress/w{w}/{name}.h5"


def states_dir(real, w):
    return f"{RES}/{real}compress/w{w}/states"


def unloading_state(real, w, nu):
    return f"{states_dir(real, w)}/nu{nu}.h5"


def shear_file(real, w, nu, name):
    """name: series (the shear's measurements) or final (its end state)."""
    return f"{RES}/{real}shear/w{w}/nu{nu}/{name}.h5"


def shear_series(real, w, nu):
    return shear_file(real, w, nu, "series")


def snapshots_dir(real, w, nu):
    return f"{RES}/{real}shear/w{w}/nu{nu}/snapshots"


def snapshot_file(real, w, nu, eps):
    return f"{snapshots_dir(real, w, nu)}/eps{eps}.h5"


def relaxed_state(real, w, nu, eps):
    return f"{RES}/{real}relaxed/w{w}/nu{nu}/eps{eps}.h5"


def measure_file(real, w, nu, eps, relaxed):
    """The measurement of a shear's snapshot, relaxed or as the shear left it."""
    return f"{RES}/{real}measure/w{w}/nu{nu}/eps{eps}.{'' if relaxed else 'un'}relaxed.h5"


def cyclic_file(real, w, nu, name):
    """name: series and final (the DEM test), initial_measure (its start), model (predict)."""
    return f"{RES}/{real}cyclic/w{w}/nu{nu}/{name}.h5"


def moduli_file(real, w, nu, eps):
    return f"{RES}/{real}moduli/w{w}/nu{nu}/eps{eps}.h5"


def probe_file(real, w, nu, eps, mode, sign, amp):
    return f"{RES}/{real}probe/w{w}/nu{nu}/eps{eps}/{mode}/{sign}{amp}.h5"


def probe_sweep(real, w, nu, eps, mode):
    return f"{RES}/{real}probe/w{w}/nu{nu}/eps{eps}/{mode}.h5"


def load_unload_table(real, w, nu, eps, mode, amp):
    """A load-unload probe's table (probe --mode load-unload)."""
    return f"{RES}/{real}loadunload/w{w}/nu{nu}/eps{eps}/{mode}/a{amp}.h5"


def load_unload_file(real, w, nu, eps, mode, amp):
    """The series along a load-unload probe's path (probe --series)."""
    return f"{RES}/{real}loadunload/w{w}/nu{nu}/eps{eps}/{mode}/a{amp}.path.h5"


def path_table(real, w, nu):
    return f"{RES}/{real}path/w{w}/nu{nu}.h5"


def fit_file(real, name):
    """name: params.yaml, params.h5, table.csv, table.md; pooled/<name>: the pooled fit."""
    return f"{RES}/{real}fit/{name}"


def model_file(w, name):
    """The model's files at polydispersity w: unloading_smoothed, <states>_<source>."""
    return f"{RES}/model/w{w}/{name}.h5"


def moduli_states(wildcards):
    """The states predict --moduli-at evaluates: the smoothed unloading branch, or the probed
    states along the path at one nu (path table; the realizations' mean table with several)."""
    if wildcards.states == "unloading":
        return model_file(wildcards.w, "unloading_smoothed")
    return path_table(SUMMARY, wildcards.w, wildcards.states[len("nu") :])


def fit_inputs(real):
    """fit's inputs from one realization: its unloading branch, path tables and shear series
    (and the scene, whose contact law sets the form of P* and Eq. (B))."""
    return {
        "scene": [SCENE] if SCENE else [],
        "compression": compress_file(real, W_MAIN, "unloading"),
        "moduli": [path_table(real, W_MAIN, nu) for nu in NU_MAIN],
        "shear": [shear_series(real, W_MAIN, nu) for nu in FIT_SHEAR_NUS],
    }


# the command of rule fit and, on every realization's files, of rule fit_pooled; the scene's
# contact law sets the exponent of P* ~ x^beta (docs/model.md); the plateau of s_dev and F_dev
# that Table 1 reports starts where the run's steady state does (states.steady_from)
FIT_SCENE = f"--scene {SCENE}" if SCENE else ""
FIT_SHELL = (
    "{params.bin}/fit --compression {input.compression} --moduli {input.moduli}"
    f" --shear {{input.shear}} --plateau-strain-from {STEADY_FROM}"
    " {params.scene} {params.extra} --out {output.params}"
    " --out-h5 {output.h5}"
    " --table {params.prefix} > {log} 2>&1"
)


FIT_PARAMS = fit_file("", "params.yaml")
TABLE_PREFIX = fit_file("", "table")
TABLE_FILES = [f"{TABLE_PREFIX}.md", f"{TABLE_PREFIX}.csv"]
CYC_DEM = cyclic_file(SUMMARY, W_MAIN, CYC_NU, "series")
CYC_MODEL = cyclic_file(SUMMARY, W_MAIN, CYC_NU, "model")
IND_DEM = cyclic_file(SUMMARY, W_MAIN, IND_NU, "series") if IND_NU else []
IND_MODEL = cyclic_file(SUMMARY, W_MAIN, IND_NU, "model") if IND_NU else []

def figure(fid, ext):
    return f"{RES}/figures/{fid}_{FIGURES[fid]['name']}.{ext}"


def log(rule_name, pattern=""):
    return f"{LOGS}/{rule_name}/{pattern or 'main'}.log"


def bench(rule_name, pattern=""):
    return f"{BENCH}/{rule_name}/{pattern or 'main'}.tsv"


def all_targets():
    if cfg("study", default=None):  # config/accuracy.yaml: the accuracy-cost study only (rules/accuracy.smk)
        return study_targets()
    targets = [figure(f, ext) for f in ENABLED for ext in ("png", "pdf")]
    targets.extend(TABLE_FILES)
    targets.extend([FIT_PARAMS, f"{RES}/benchmarks.csv", figure_timings("png"), f"{RES}/report.html"])
    return targets


def figure_timings(ext):
    return f"{RES}/figures/timings.{ext}"


def path_probes(mode):
    """Gathered probes of every state along the path at sweep.nu (panels (a) of F10-F13)."""
    if not PATH_AMPLITUDES:
        return []
    return [probe_sweep(SUMMARY, W_MAIN, NU_SWEEP, e, mode) for e in STATE_STRAINS]
