"""Helpers shared by the scripts that derive reference data from experiments' repositories
(scripts/corridor_fd_band, scripts/rimea16_band, scripts/bottleneck_experiment): reading a file of a
commit of a clone, and the percentile rule every derived band uses."""
import math
import subprocess


def git(git_dir, *args):
    """Standard output of `git --git-dir GIT_DIR ARGS...` (a clone or bare mirror)."""
    return subprocess.run(["git", "--git-dir", git_dir, *args], check=True, capture_output=True, text=True).stdout


def percentile(sorted_values, q):
    """The q-th percentile of sorted values, linear between the closest ranks (numpy's default, and
    verify::percentile's)."""
    k = (len(sorted_values) - 1) * q / 100.0
    lo = math.floor(k)
    hi = min(lo + 1, len(sorted_values) - 1)
    return sorted_values[lo] + (sorted_values[hi] - sorted_values[lo]) * (k - lo)
