"""flapsim for Python: load, override and run cases of flapping, flexible insect wings in memory.

    import flapsim
    case = flapsim.load_case("cases/peer_flap.toml", overrides={"flow.speed": 4.0})
    result = flapsim.run(case, on_step=lambda row: print(row["step"], row["Fz"]))
    result.forces["Fz"]        # numpy arrays keyed by forces.csv's header
    result.summary["mean"]     # summary.json as a dict

docs/python.md describes every function; the solver is the C++ core's (flapsim._flapsim).
"""

from . import _flapsim
from ._flapsim import Case, InputError, NumericalError, Result, __version__, data_dir, load_case, modes

__all__ = ["Case", "InputError", "NumericalError", "Result", "data_dir", "load_case", "modes", "run", "__version__"]


def run(case_or_path, overrides=None, on_step=None, threads=None, snapshots=True):
    """Runs a case (a Case, or a case file's path) through the solver, in memory, and returns a Result.

    overrides: {"flow.speed": 4.0, ...}, dotted case keys set over the case's (see load_case).
    on_step(row): called after every step with that step's forces.csv row as a dict; returning False ends
        the run after that step. The solver runs without the GIL; Ctrl-C raises KeyboardInterrupt.
    threads: OpenMP threads of the solver (default: every core), as flapsim run --threads.
    snapshots: keep every step's state for Result.snapshot(step) (its memory grows with the wake).

    A bad case or override raises InputError; a numerical failure raises NumericalError, whose .result
    holds every step before it (as flapsim run keeps them).
    """
    result = _flapsim.run(case_or_path, overrides or {}, on_step, threads, snapshots)
    if result.status != "ok":
        error = NumericalError(result.error)
        error.result = result
        raise error
    return result

