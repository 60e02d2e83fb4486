"""Provenance: what a result records beside its figures so that a reader can tell how it was
made: the code's commit, the date, the command line, and the torch and machine it ran on.

Every writer of results reads it from here: training (each segment of a run, in its
checkpoint), `navplan reproduce` (results.json), `navplan bench` (the machine), `navplan
evaluate --floors` and the experiment scripts (their tables and JSON).
"""
from __future__ import annotations

import datetime as dt
import os
import platform
import shlex
import subprocess
import sys
from pathlib import Path

# git is asked from the package's own folder: the commit of the code that runs, wherever the
# process was started
_HERE = Path(__file__).resolve().parent


# What a command writes (tables, predictions, figures): a results file changed since the commit
# does not change the code that ran, so it does not make a record -dirty (a chain of evaluation
# steps writes one file after another in one checkout).
OUTPUTS = "results"


def git_commit(short: bool = False) -> str:
    """The commit of the code that runs: its hash (``short``: abbreviated, as the scripts'
    tables print it), with ``-dirty`` where tracked files other than the results (OUTPUTS)
    differ from it; "unknown" outside a git checkout (an installed package) or without git."""
    def git(*args):
        return subprocess.run(["git", *args], capture_output=True, text=True, cwd=_HERE,
                              timeout=10)
    try:
        head = git("rev-parse", *(["--short"] if short else []), "HEAD")
        if head.returncode != 0:
            return "unknown"
        dirty = worktree_dirty(_HERE)
    except (OSError, subprocess.SubprocessError):
        return "unknown"
    return head.stdout.strip() + ("-dirty" if dirty else "")


def worktree_dirty(cwd: Path) -> bool:
    """Whether the tracked files of the checkout holding ``cwd``, the results aside, differ
    from its commit."""
    status = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no", "--",
                             ":/", f":(top,exclude){OUTPUTS}"], capture_output=True, text=True,
                            cwd=cwd, timeout=10)
    return bool(status.stdout.strip())


def repo_path(path) -> str:
    """``path`` as a results file records it, so a file does not name the machine it was made
    on: relative to the repository where it lies inside it; a run directory elsewhere (another
    checkout's) from its ``runs/`` on; one beside the repository (the dataset in
    ``../shared/zang2018``) as ``../...``; else as given."""
    root = _HERE.parents[2]                      # src/navplan/core -> the repository
    p = Path(path)
    if not p.is_absolute():
        p = Path.cwd() / p
    p = Path(os.path.normpath(p))
    if p.is_relative_to(root):
        return p.relative_to(root).as_posix()
    if "runs" in p.parts:
        return "/".join(p.parts[p.parts.index("runs"):])
    if len(root.parts) > 1 and p.is_relative_to(root.parent):
        return "../" + p.relative_to(root.parent).as_posix()
    return str(path)


def recorded_manifest(manifest: dict) -> dict:
    """A dataset's manifest as a results file records it: its directory through repo_path."""
    if "data_dir" not in manifest:
        return manifest
    return {**manifest, "data_dir": repo_path(manifest["data_dir"])}


def utc_now() -> str:
    """Now, to the second, in UTC: ``2024-05-01T12:00:00+00:00`` (results.json, checkpoints)."""
    return dt.datetime.now(dt.timezone.utc).isoformat(timespec="seconds")


def today() -> str:
    """Today's date, ``2024-05-01`` (the line under a script's table)."""
    return dt.date.today().isoformat()


def command_line(program: str | None = None, argv=None) -> str:
    """The command that made a result, as a shell reads it back: ``program`` as given (default:
    this process's program name, e.g. ``navplan``) and ``argv`` (default: this process's
    arguments), each argument quoted where it needs to be."""
    program = Path(sys.argv[0]).name if program is None else program
    argv = sys.argv[1:] if argv is None else argv
    return " ".join([program, *(shlex.quote(str(a)) for a in argv)])


def torch_info() -> dict:
    """The torch that ran: its version and threads, as results.json records them."""
    import torch    # only where its version is recorded: the functions above serve light scripts
    return {"torch": torch.__version__, "threads": torch.get_num_threads()}


def cpu_model() -> str | None:
    """The CPU's model name (``/proc/cpuinfo``, Linux), which a speed figure names: the machines
    change between runs, AMX on some and not others."""
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return None


def machine_info() -> dict:
    """The machine a timing was measured on: CPU, cores (and those this process may use), torch
    and its threads, Python, and the load average as the measurement started."""
    import torch    # only where its version is recorded: the functions above serve light scripts
    try:
        usable = len(os.sched_getaffinity(0))
    except AttributeError:  # not Linux
        usable = os.cpu_count() or 1
    load = os.getloadavg() if hasattr(os, "getloadavg") else (float("nan"),) * 3
    return {"cpu": platform.processor() or platform.machine(), "cpu_model": cpu_model(),
            "cores": os.cpu_count(),
            "usable_cores": usable, "torch_threads": torch.get_num_threads(),
            "torch": torch.__version__, "python": platform.python_version(),
            "load_avg_1min": round(load[0], 2)}
