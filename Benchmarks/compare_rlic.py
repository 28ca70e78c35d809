# SPDX-License-Identifier: BSD-3-Clause
"""Side by side on one machine: rlic (the project's LIC anchor) and vtkLineIntegralConvolution.

rlic is not a dependency of AccentPencil; install it next to the system VTK for this
comparison only:

    /usr/bin/python3 -m venv --system-site-packages /tmp/rlic-venv
    /tmp/rlic-venv/bin/pip install --no-deps rlic
    PYTHONPATH=build/lib/python3.11/dist-packages \
        /tmp/rlic-venv/bin/python Benchmarks/compare_rlic.py [--repeat N]

Both run the same vortex field (the one accentpencil-benchmark uses) and a box kernel
of 11, 21, 41 and 81 samples, on a uniform noise texture, each called from Python with
its own conversion costs included (rlic: the numpy call; ours: the VTK filter update,
noise made inside). Median and best of N runs. rlic runs one thread, nearest-pixel stepping;
ours RK2 with bilinear sampling, per pixel and with streamline reuse, on 1 and 2 threads,
and Euler steps with bilinear sampling (per pixel and reuse, 2 threads).

This host's speed drifts by tens of percent within minutes, so `--rounds R` repeats the
whole comparison R times, each of ours right after its rlic run, and ends with the
ratios rlic / ours (of the medians) per configuration over the rounds: lowest, median,
highest. `--sizes 962x642 --kernels 21` restricts it to the issue's case.

`--pairs N` instead times single runs in turn, N times over: rlic, then ours (RK2 reuse
on two threads and on one, Euler reuse on two, and the exact per-pixel LIC with RK2 and
with Euler on two), so each ratio compares runs a fraction of a second apart. It prints the median ratio, how many pairs reach 4x, the ratio of the
best runs, and ours two threads / one thread: near 2 when the host gives this process
both cores, near 1 when another guest is using one. `--csv FILE` appends every pair's
times to FILE (one row per pair, with the time of the run, the tracer
(ACCENTPENCIL_LIC_TRACER forces one) and the code that ran: the last commit that
changed the library's sources, which build/ is assumed to be built from), so that runs
spread over hours can be pooled: `--summarize FILE...` prints, over
all their pairs, the median ratio rlic / ours per configuration with a bootstrap 95 %
interval (resampling runs), the throughput ratio (rlic's total time over ours), the share
of pairs at 4x or more, and the range of the runs' medians; then the same for RK2 on two
threads per code, over all its runs and split by the host's state: "slow host" runs are
those whose median one-thread run of ours took twice the pool's best one-thread time or
more.
"""
import argparse
import csv
import os
import statistics
import subprocess
import time

import numpy as np

missing = None  # --summarize needs neither VTK nor our package
try:
    from vtkmodules.util import numpy_support
    from vtkmodules.vtkCommonDataModel import vtkImageData

    from accentpencil import vtkLineIntegralConvolution
except ImportError as error:
    missing = error

try:
    import rlic
except ImportError:  # the comparison still prints our side
    rlic = None


def vortex(width, height):
    j, i = np.mgrid[0:height, 0:width].astype(np.float64)
    x, y = i - 0.5 * width, j - 0.5 * height
    return (-y - 0.2 * x).astype(np.float32), (x - 0.2 * y).astype(np.float32)


def median_ms(repeat, run):
    """Median and best of `repeat` runs, in milliseconds (after a warm-up run)."""
    run()
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        run()
        times.append(time.perf_counter() - start)
    return 1e3 * statistics.median(times), 1e3 * min(times)


def vortex_image(width, height):
    """The vortex as numpy arrays (for rlic) and as a vtkImageData (for ours)."""
    u, v = vortex(width, height)
    image = vtkImageData()
    image.SetDimensions(width, height, 1)
    vectors = numpy_support.numpy_to_vtk(
        np.stack([u.ravel(), v.ravel(), np.zeros(u.size, np.float32)], axis=1), deep=1)
    vectors.SetName("Velocity")
    image.GetPointData().SetVectors(vectors)
    return u, v, image


# Ours in --pairs: name, integrator (0 Euler, 1 RK2), threads, algorithm (0 the exact
# per-pixel LIC, 1 streamline reuse).
CONFIGURATIONS = (("RK2 2 th", 1, 2, 1), ("RK2 1 th", 1, 1, 1), ("Euler 2 th", 0, 2, 1),
                  ("exact RK2 2 th", 1, 2, 0), ("exact Euler 2 th", 0, 2, 0))
NAMES = tuple(name for name, _, _, _ in CONFIGURATIONS)


def pairs(count, width, height, kernel, csv_path=None):
    """--pairs: rlic and ours in turn, one run each, `count` times."""
    u, v, image = vortex_image(width, height)
    texture = np.random.default_rng(0).random((height, width), dtype=np.float32)
    weights = np.ones(kernel, dtype=np.float32)
    runs = {"rlic": lambda: rlic.convolve(texture, u, v, kernel=weights)}
    for name, integrator, threads, algorithm in CONFIGURATIONS:
        lic = vtkLineIntegralConvolution()
        lic.SetInputData(image)
        lic.SetKernelHalfLength(kernel // 2)
        lic.SetIntegrator(integrator)
        lic.SetAlgorithm(algorithm)
        lic.SetNumberOfThreads(threads)
        runs[name] = lambda lic=lic: (lic.Modified(), lic.Update())
    times = {name: [] for name in runs}
    for name, run in runs.items():
        run()  # warm-up
    for _ in range(count):
        for name, run in runs.items():
            start = time.perf_counter()
            run()
            times[name].append(1e3 * (time.perf_counter() - start))
    print(f"{count} pairs at {width}x{height}, box {kernel}: milliseconds (median, best) "
          f"and rlic / ours per pair")
    print(f"  {'rlic 0.5 (1 thread, nearest pixel)':44s} {statistics.median(times['rlic']):7.1f}"
          f" {min(times['rlic']):7.1f}")
    for name, _, _, algorithm in CONFIGURATIONS:
        r = [a / b for a, b in zip(times["rlic"], times[name])]
        how = "per pixel" if algorithm == 0 else "reuse"
        print(f"  {'AccentPencil ' + name + ' bilinear, ' + how:44s} "
              f"{statistics.median(times[name]):7.1f} {min(times[name]):7.1f}   ratio median "
              f"{statistics.median(r):4.2f}x, {sum(x >= 4 for x in r)}/{count} pairs >= 4x, "
              f"best / best {min(times['rlic']) / min(times[name]):4.2f}x")
    scaling = [a / b for a, b in zip(times["RK2 1 th"], times["RK2 2 th"])]
    both = [a / b for a, b, s in zip(times["rlic"], times["RK2 2 th"], scaling) if s >= 1.6]
    print(f"  ours 2 th / 1 th per pair: median {statistics.median(scaling):4.2f}x; pairs with "
          f">= 1.6x (both cores free): {len(both)}/{count}"
          + (f", their RK2 2 th ratio median {statistics.median(both):4.2f}x" if both else ""))
    if csv_path:
        fields = ["run", "size", "kernel", "pair", "rlic_ms"] + [
            name.replace(" ", "_") + "_ms" for name in NAMES] + ["code", "tracer"]
        if os.path.exists(csv_path):  # go on in the file's own columns
            with open(csv_path, newline="") as f:
                fields = next(csv.reader(f))
        stamp = time.strftime("%Y-%m-%dT%H:%M:%S")
        code = checkout()
        with open(csv_path, "a", newline="") as f:
            out = csv.DictWriter(f, fields, extrasaction="ignore")
            if f.tell() == 0:
                out.writeheader()
            for i in range(count):
                out.writerow({"run": stamp, "size": f"{width}x{height}", "kernel": kernel,
                              "pair": i, "rlic_ms": f"{times['rlic'][i]:.3f}", "code": code,
                              "tracer": vtkLineIntegralConvolution.GetTracerName(),
                              **{name.replace(" ", "_") + "_ms": f"{times[name][i]:.3f}"
                                 for name in NAMES}})


def checkout():
    """The code that ran, as --csv records it: the last commit of this checkout that
    changed the library's sources (Filters/, the top-level CMakeLists.txt), "-dirty" if
    they have changes; build/ is assumed to be built from them. "unknown" without git."""
    here = os.path.dirname(os.path.abspath(__file__))
    paths = ["--", "../Filters", "../CMakeLists.txt"]
    try:
        def git(*args):
            return subprocess.run(["git", *args, *paths], cwd=here, capture_output=True,
                                  text=True, check=True).stdout.strip()
        return git("log", "-1", "--format=%h") + ("-dirty" if git("status", "--porcelain")
                                                  else "")
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def pooled(pairs_of, runs, key, rng):
    """The pooled figures of configuration `key` over the pairs of `runs` (pairs_of[run]:
    that run's rows), as one line."""
    by_run = [np.array([float(row["rlic_ms"]) / float(row[key]) for row in pairs_of[run]])
              for run in runs]
    r = np.concatenate(by_run)
    # The interval resamples whole runs: the pairs of a run share the host's state.
    boot = [np.median(np.concatenate([by_run[i] for i in picks]))
            for picks in rng.integers(len(runs), size=(2000, len(runs)))]
    medians = sorted(float(np.median(x)) for x in by_run)
    # Throughput proper: every pair does the same pixels, so it is rlic's total time over
    # ours (not the mean of the ratios).
    mine = [row for run in runs for row in pairs_of[run]]
    throughput = (sum(float(row["rlic_ms"]) for row in mine)
                  / sum(float(row[key]) for row in mine))
    return (f"median {np.median(r):4.2f}x (95 % {np.percentile(boot, 2.5):4.2f}"
            f"-{np.percentile(boot, 97.5):4.2f}), throughput {throughput:4.2f}x, "
            f"pairs >= 4x {np.mean(r >= 4):4.0%}, run medians {medians[0]:4.2f}-"
            f"{medians[-1]:4.2f}x, {sum(m >= 4 for m in medians)}/{len(medians)} runs >= 4x")


def summarize(paths):
    """--summarize: pool the pairs of --csv files, per image size and kernel."""
    rows = []
    for path in paths:
        with open(path, newline="") as f:
            rows += list(csv.DictReader(f))
    rng = np.random.default_rng(0)
    for case in sorted({(row["size"], row["kernel"]) for row in rows}):
        pairs_of = {}
        for row in rows:
            if (row["size"], row["kernel"]) == case:
                pairs_of.setdefault(row["run"], []).append(row)
        runs = sorted(pairs_of)
        print(f"{case[0]}, box {case[1]}: {sum(map(len, pairs_of.values()))} pairs in "
              f"{len(runs)} runs, {runs[0]} to {runs[-1]}; rlic / ours per pair")
        for name in NAMES:
            key = name.replace(" ", "_") + "_ms"
            timed = [run for run in runs if key in pairs_of[run][0] and pairs_of[run][0][key]]
            if timed:  # files from before a configuration was added lack its column
                print(f"  {name:16s} " + pooled(pairs_of, timed, key, rng))
        # RK2 on two threads (the case) by the code that ran and by the host's
        # state, told by our one-thread runs: in its slowest state they take twice their
        # best time or more (another guest on our core, or memory contended; see the
        # README), which costs ours more than rlic's chain of dependent lookups.
        one = {run: [float(row["RK2_1_th_ms"]) for row in pairs_of[run]] for run in runs}
        best = min(min(times) for times in one.values())
        slow = {run for run in runs if np.median(one[run]) >= 2 * best}
        print(f"  RK2 2 th by code (and tracer, where recorded) and host state (slow: the "
              f"run's median RK2 1 th took >= 2x the best, {best:.1f} ms):")
        code_of = {run: (pairs_of[run][0].get("code") or "unknown")
                   + (" " + pairs_of[run][0]["tracer"] if pairs_of[run][0].get("tracer") else "")
                   for run in runs}
        for code in dict.fromkeys(code_of[run] for run in runs):  # in order of first run
            mine = [run for run in runs if code_of[run] == code]
            for state, group in (("all", mine), ("slow host", [r for r in mine if r in slow]),
                                 ("other", [r for r in mine if r not in slow])):
                line = pooled(pairs_of, group, "RK2_2_th_ms", rng) if group else "no run"
                print(f"    {code:20s} {state:9s} {len(group):3d} runs: {line}")


def row(what, width, height, kernel, timing, ratio=None):
    ms, best = timing
    against = f"  {ratio:4.2f}x rlic" if ratio else ""
    print(f"{what:52s} {width:5d}x{height:<5d} box {kernel:2d}  {ms:8.1f} ms"
          f"  {width * height / (ms * 1e3):6.2f} Mpixel/s  (best {best:.1f} ms){against}",
          flush=True)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5, help="runs per timing")
    parser.add_argument("--rounds", type=int, default=1, help="repeats of the whole comparison")
    parser.add_argument("--sizes", default="962x642,1024x1024")
    parser.add_argument("--kernels", default="11,21,41,81")
    parser.add_argument("--pairs", type=int, default=0, help="single runs in turn, see above")
    parser.add_argument("--csv", help="with --pairs: append each pair's times to this file")
    parser.add_argument("--summarize", nargs="+", metavar="CSV", help="pool --csv files")
    args = parser.parse_args()
    if args.summarize:
        summarize(args.summarize)
        return
    if missing:
        raise SystemExit(f"{missing}: set PYTHONPATH to the build's Python package (see above)")
    sizes = [tuple(int(n) for n in size.split("x")) for size in args.sizes.split(",")]
    kernels = [int(k) for k in args.kernels.split(",")]
    print(f"vtkLineIntegralConvolution tracer on this CPU: "
          f"{vtkLineIntegralConvolution.GetTracerName()}")
    if args.pairs:
        if rlic is None:
            print("rlic is not installed: see the instructions at the top of this file")
            return
        for width, height in sizes:
            for kernel in kernels:
                pairs(args.pairs, width, height, kernel, args.csv)
        return
    ratios = {}  # (size, kernel, configuration) -> rlic / ours per round
    for _ in range(args.rounds):
        rng = np.random.default_rng(0)
        for width, height in sizes:
            u, v, image = vortex_image(width, height)
            texture = rng.random((height, width), dtype=np.float32)
            for kernel in kernels:
                theirs = None
                if rlic is not None:
                    weights = np.ones(kernel, dtype=np.float32)
                    theirs = median_ms(args.repeat,
                                       lambda: rlic.convolve(texture, u, v, kernel=weights))
                    row("rlic 0.5 (1 thread, nearest pixel)", width, height, kernel, theirs)
                runs = [(1, 0, "per pixel", t) for t in (1, 2)]
                runs += [(0, 0, "per pixel", 2)]  # the exact LIC in rlic's order of stepping
                runs += [(1, 1, "streamline reuse", t) for t in (1, 2)]
                runs += [(0, 1, "streamline reuse", 2)]  # Euler: rlic's own order of stepping
                for integrator, algorithm, name, threads in runs:
                    lic = vtkLineIntegralConvolution()
                    lic.SetInputData(image)
                    lic.SetKernelHalfLength(kernel // 2)
                    lic.SetIntegrator(integrator)
                    lic.SetAlgorithm(algorithm)
                    lic.SetNumberOfThreads(threads)

                    def run():
                        lic.Modified()
                        lic.Update()

                    stepping = "RK2" if integrator == 1 else "Euler"
                    what = f"AccentPencil {stepping} bilinear, {name}, {threads} th"
                    ours = median_ms(args.repeat, run)
                    ratio = theirs[0] / ours[0] if theirs else None
                    row(what, width, height, kernel, ours, ratio)
                    if ratio:
                        ratios.setdefault((width, height, kernel, what), []).append(ratio)
    if rlic is None:
        print("rlic is not installed: see the instructions at the top of this file")
    elif args.rounds > 1:
        print(f"\nrlic / ours over {args.rounds} rounds: lowest, median, highest")
        for (width, height, kernel, what), r in ratios.items():
            print(f"{what:52s} {width:5d}x{height:<5d} box {kernel:2d}  "
                  f"{min(r):4.2f}x  {statistics.median(r):4.2f}x  {max(r):4.2f}x")


if __name__ == "__main__":
    main()
