"""Helpers shared by the scripts that derive reference data from experiments' repositories
(scripts/corridor_fd_band, scripts/rimea16_band, scripts/bottleneck_experiment) and read the model the
same way (bench/order_kept.py): reading a file of a commit of a clone, the percentile rule every derived
band uses, and Spearman's rank correlation."""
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


def spearman(x, y):
    """Spearman's rank correlation: Pearson's r of the ranks, ties sharing their average rank (as
    study/tail_diagnostics.cpp's spearman); NaN when either variable is constant."""
    def ranks(v):
        order = sorted(range(len(v)), key=lambda i: v[i])
        r = [0.0] * len(v)
        i = 0
        while i < len(order):
            j = i
            while j + 1 < len(order) and v[order[j + 1]] == v[order[i]]:
                j += 1
            for k in range(i, j + 1):
                r[order[k]] = 0.5 * (i + j) + 1.0
            i = j + 1
        return r
    rx, ry = ranks(x), ranks(y)
    mean = 0.5 * (len(x) + 1)
    sxx, syy = sum((a - mean) ** 2 for a in rx), sum((b - mean) ** 2 for b in ry)
    if sxx == 0.0 or syy == 0.0:
        return math.nan
    return sum((a - mean) * (b - mean) for a, b in zip(rx, ry)) / math.sqrt(sxx * syy)
