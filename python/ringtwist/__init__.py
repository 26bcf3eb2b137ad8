"""ringtwist: piston rings in their grooves (3D Timoshenko-beam FE) and the gas / ring cycle.

Ring cases, area matrices, ring positions, engine cases, cycles, engine maps, the verification
table and pictures, from Python; results are numpy arrays in SI units with the unit in each name.
Reference: docs/python.md.
"""
import collections as _collections
import ctypes as _ctypes
import os as _os


def _loaded_libraries():
    try:
        with open("/proc/self/maps") as f:
            return {line.rsplit("/", 1)[-1].strip() for line in f if "/" in line}
    except OSError:
        return set()


def _glx_in_global_scope():
    try:
        return hasattr(_ctypes.CDLL(None), "glXGetProcAddressARB")
    except OSError:
        return False


# Rendering is off-screen on OSMesa: VTK's GLEW must take its GL entry points from the hooks
# linked into the extension (glXGetProcAddressARB, glewInit; viz/offscreen_gl.cpp). It does
# when the extension is what loads GLEW: the extension comes first in GLEW's lookup scope. Not if
# another module loaded GLEW before (VTK's Python modules) or put GLX into the global scope
# (libGL loaded RTLD_GLOBAL, as PyOpenGL does): then rendering cannot work in this process and
# render_* raise instead of letting VTK fail (docs/python.md).
_gl_taken = (any(name.startswith(("libGLEW.so", "libvtkRenderingOpenGL2"))
                 for name in _loaded_libraries()) or _glx_in_global_scope())

from . import _ringtwist  # noqa: E402
from . import _keywords  # noqa: E402
from ._ringtwist import (  # noqa: E402,F401
    EngineCase, InputError, RingCase, SolveError, areas, inserted, position, seated, verify)

__all__ = ["RingCase", "EngineCase", "InputError", "SolveError", "areas", "position", "inserted",
           "seated",
           "cycle", "map", "verify", "render_groove", "render_ring_3d", "CycleResult"]


def _ring_case_from_keywords(**keywords):
    text = _keywords.ring_case_toml(**keywords)
    try:
        return RingCase.from_toml(text, _keywords.SOURCE)
    except InputError as e:
        k = _keywords.keyword_of(str(e))
        if k is None:
            raise
        raise InputError(f"{e} (keyword {k})") from None


CycleResult = _collections.namedtuple("CycleResult", ["traces", "summary"])
CycleResult.__doc__ = """The converged cycle: `traces` maps the cycle.csv column names
(crank_angle_deg, p_chamber_Pa, p_<volume>_Pa, <ring>_axial_force_N, ..., mdot_<path>_kg_s) to
1-D float64 arrays (one value per output step of the last cycle); `summary` is summary.json of
`ringtwist cycle` as a dict."""


def cycle(engine):
    """Runs the coupled gas / ring cycle of an EngineCase to cyclic convergence (GIL released).

    Returns CycleResult(traces, summary); unpacks as `traces, summary = cycle(engine)`.
    """
    traces, summary = _ringtwist._cycle(engine)
    return CycleResult(traces, summary)


def map(engine, speeds_rpm, vacuums_inHg, threads=0, warm_start=True):  # noqa: A001
    """The engine map over speeds_rpm x vacuums_inHg (GIL released; threads <= 0: all cores).

    Returns a dict: the grid (speed_rpm, manifold_vacuum_inHg), (S, V) float64 arrays
    (blowby_kg_per_cycle, blowby_L_per_min, backflow_kg_per_cycle, intake_air_kg_per_cycle,
    blowby_per_intake_air, backflow_per_intake_air, peak_chamber_pressure_Pa, ok, converged,
    cycles), (S, V, R) arrays per ring (collapse_deg, lower/upper/between_flanks_fraction),
    ring_names, volume_names, errors and points (map.json's points, speed-major).
    """
    return _ringtwist._map(engine, speeds_rpm, vacuums_inHg, threads, warm_start)


def optimise(study_file, threads=0, max_evaluations=0):
    """Runs an optimisation study case (the file `ringtwist optimise` reads; GIL released).

    max_evaluations > 0 replaces the study's algorithm.max_evaluations. Returns a dict: study,
    variables (name, lower_m, upper_m, initial_m, optimum_m), initial_G, final_G, evaluations,
    stop_reason, history_x_m (E, N) and history_G (E,) over every evaluation in order.
    """
    return _ringtwist._optimise(str(study_file), threads, max_evaluations)


def _check_rendering():
    if _gl_taken:
        raise RuntimeError(
            "ringtwist cannot render in this process: OpenGL (VTK's GLEW or a global libGL) was "
            "loaded before ringtwist was imported (e.g. by 'import vtk' or PyOpenGL); import "
            "ringtwist first, or render in a fresh process")


def render_groove(case, force_N=0.0, moment_Nm=0.0, path=None, width=1200, height=900,
                  theta_rad=(), title=""):
    """Draws the ring in its groove at (force_N, moment_Nm), off-screen (no display needed).

    Panels at theta_rad (default 0, pi/2 and the section nearest the gap). Writes a PNG to
    `path` if given; returns the image as a (height, width, 3) uint8 array.
    """
    _check_rendering()
    return _ringtwist._render_groove(case, float(force_N), float(moment_Nm),
                                     "" if path is None else _os.fspath(path), int(width),
                                     int(height), [float(t) for t in theta_rad], title)


def render_ring_3d(case, force_N=0.0, moment_Nm=0.0, path=None, width=1200, height=900,
                   title=""):
    """Draws the whole ring coloured by twist at (force_N, moment_Nm); PNG and array as above."""
    _check_rendering()
    return _ringtwist._render_ring_3d(case, float(force_N), float(moment_Nm),
                                      "" if path is None else _os.fspath(path), int(width),
                                      int(height), title)
