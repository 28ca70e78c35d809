"""compare_rlic.py --summarize pools the pairs of --csv files correctly.

The speed verdict in the README rests on these pooled figures, so they are checked on
made-up pairs whose answers are known: per-pair ratios rlic / ours, their median, the
throughput ratio (total time over total time), the runs at 4x, one summary per image size
and kernel, and the split of RK2 on two threads by code (and tracer) and host state. Needs neither
rlic nor the built package.
"""
import csv
import os
import re
import subprocess
import sys
import tempfile
import unittest

SCRIPT = os.path.join(os.path.dirname(__file__), "..", "..", "Benchmarks", "compare_rlic.py")
HEADER = ["run", "size", "kernel", "pair", "rlic_ms", "RK2_2_th_ms", "RK2_1_th_ms", "Euler_2_th_ms"]


def summarize(rows, header=HEADER):
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "pairs.csv")
        with open(path, "w", newline="") as f:
            out = csv.writer(f)
            out.writerow(header)
            out.writerows(rows)
        done = subprocess.run([sys.executable, SCRIPT, "--summarize", path],
                              capture_output=True, text=True, check=True)
    return done.stdout


def figures(text, name):
    """The figures of the first line that starts with `name` (words apart by blanks)."""
    words = name.split()
    line = next(line for line in text.splitlines() if line.split()[:len(words)] == words)
    median, low, high, throughput = (float(x) for x in re.search(
        r"median ([\d.]+)x \(95 % ([\d.]+)-([\d.]+)\), throughput ([\d.]+)x", line).groups())
    runs = tuple(int(x) for x in re.search(r"(\d+)/(\d+) runs >= 4x", line).groups())
    share = int(re.search(r"pairs >= 4x +(\d+)%", line).group(1))
    return median, low, high, throughput, share, runs


class SummaryTest(unittest.TestCase):
    def test_pooled_figures(self):
        # Run A: ours 5x faster in every pair; run B: 2x. RK2 1 th is 1x throughout.
        rows = [["A", "962x642", 21, i, 100, 20, 100, 25] for i in range(3)]
        rows += [["B", "962x642", 21, i, 100, 50, 100, 25] for i in range(3)]
        median, low, high, throughput, share, runs = figures(summarize(rows), "RK2 2 th")
        self.assertAlmostEqual(median, 3.5, places=2)  # median of 5, 5, 5, 2, 2, 2
        self.assertAlmostEqual(throughput, 600 / 210, places=2)  # not the mean ratio, 3.5
        self.assertEqual(share, 50)
        self.assertEqual(runs, (1, 2))
        # Resampling whole runs: all A (5x), all B (2x) or a mix.
        self.assertAlmostEqual(low, 2.0, places=2)
        self.assertAlmostEqual(high, 5.0, places=2)
        self.assertEqual(figures(summarize(rows), "Euler 2 th")[:2], (4.0, 4.0))

    def test_interval_resamples_runs(self):
        # Three runs of ten pairs, at 5x, 2x and 3x: drawing three runs often gives two
        # of the 5x run (median 5x) or two of the 2x run (2x). Drawing 30 pairs instead
        # would leave the median at 3x nearly always: too narrow for runs whose pairs
        # share the host's state.
        rows = [[run, "962x642", 21, i, 100, ours, 100, 25]
                for run, ours in (("A", 20), ("B", 50), ("C", 100 / 3)) for i in range(10)]
        median, low, high = figures(summarize(rows), "RK2 2 th")[:3]
        self.assertAlmostEqual(median, 3.0, places=2)
        self.assertAlmostEqual(low, 2.0, places=2)
        self.assertAlmostEqual(high, 5.0, places=2)

    def test_cases_apart(self):
        rows = [["A", "962x642", 21, 0, 100, 20, 100, 25],
                ["A", "1024x1024", 21, 0, 100, 50, 100, 25]]
        # One section per case, each headed "<size>, box <kernel>: ...".
        parts = re.split(r"^(\S+), box \d+:", summarize(rows), flags=re.M)[1:]
        sections = dict(zip(parts[0::2], parts[1::2]))
        self.assertEqual(sorted(sections), ["1024x1024", "962x642"])
        self.assertAlmostEqual(figures(sections["962x642"], "RK2 2 th")[0], 5.0, places=2)
        self.assertAlmostEqual(figures(sections["1024x1024"], "RK2 2 th")[0], 2.0, places=2)

    def test_by_code_and_host_state(self):
        # Code "old": run A in a slow host state (our one thread at 100 ms, twice the best
        # pair's 50 ms) at 2x, run B at 5x; code "new": run C slow at 4x. Rows without a
        # code (files from before the column) count as "unknown".
        rows = [["A", "962x642", 21, i, 100, 50, 100, 25, "old"] for i in range(3)]
        rows += [["B", "962x642", 21, i, 100, 20, 50, 25, "old"] for i in range(3)]
        rows += [["C", "962x642", 21, i, 100, 25, 110, 25, "new"] for i in range(3)]
        text = summarize(rows, HEADER + ["code"])
        self.assertIn("best, 50.0 ms", text)
        self.assertEqual(figures(text, "old all")[5], (1, 2))
        slow = figures(text, "old slow host")
        self.assertAlmostEqual(slow[0], 2.0, places=2)
        self.assertEqual(slow[5], (0, 1))
        self.assertAlmostEqual(figures(text, "old other")[0], 5.0, places=2)
        self.assertAlmostEqual(figures(text, "new slow host")[0], 4.0, places=2)
        self.assertIn(["new", "other", "0", "runs:", "no", "run"],
                      [line.split() for line in text.splitlines()])
        # The code's order is that of its first run; the pooled line over all codes is
        # unchanged by the split.
        starts = [line.split()[:2] for line in text.splitlines()]
        self.assertLess(starts.index(["old", "all"]), starts.index(["new", "all"]))
        self.assertAlmostEqual(figures(text, "RK2 2 th")[0], 4.0, places=2)
        self.assertEqual(figures(summarize([row[:-1] for row in rows]), "unknown all")[5],
                         (2, 3))

    def test_tracer_splits_a_code(self):
        # One code, run A with the AVX2 tracer at 2x, run B with AVX-512 at 5x: two groups.
        rows = [["A", "962x642", 21, i, 100, 50, 50, 25, "abc", "AVX2"] for i in range(3)]
        rows += [["B", "962x642", 21, i, 100, 20, 50, 25, "abc", "AVX-512"] for i in range(3)]
        text = summarize(rows, HEADER + ["code", "tracer"])
        self.assertAlmostEqual(figures(text, "abc AVX2 all")[0], 2.0, places=2)
        self.assertAlmostEqual(figures(text, "abc AVX-512 all")[0], 5.0, places=2)


if __name__ == "__main__":
    unittest.main()
