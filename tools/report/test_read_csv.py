#!/usr/bin/env python3
"""run_figures.read_csv: a small table is read whole; a large one is decimated to at most MAX_PLOTTED_ROWS rows
that keep the first and last rows and every column's extremes (a one-row spike stays in the plot), in file order.
Run by ctest (report.read_csv, label unit): /usr/bin/python3 tools/report/test_read_csv.py"""
import math
import os
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import run_figures  # noqa: E402


def write_table(path, n, spike_at):
    with open(path, "w", newline="") as f:
        f.write("t_s,err_m,state\n")
        for i in range(n):
            err = 100.0 if i == spike_at else (-50.0 if i == spike_at + 1 else math.sin(i * 1e-3))
            f.write(f"{i * 0.05:.2f},{err:.6f},{'fixed' if i % 7 else 'float'}\n")


class ReadCsv(unittest.TestCase):
    def test_small_table_is_read_whole(self):
        with tempfile.TemporaryDirectory() as d:
            p = os.path.join(d, "t.csv")
            write_table(p, 1000, 500)
            cols = run_figures.read_csv(p, max_rows=1000)
            self.assertEqual(len(cols["t_s"]), 1000)
            self.assertEqual(cols["state"][1], "fixed")

    def test_large_table_keeps_order_ends_and_spikes_within_the_bound(self):
        with tempfile.TemporaryDirectory() as d:
            p = os.path.join(d, "t.csv")
            n, spike = 200000, 123457
            write_table(p, n, spike)
            cols = run_figures.read_csv(p, max_rows=5000)
            t = cols["t_s"]
            self.assertLessEqual(len(t), 5000)
            self.assertGreater(len(t), 1000)  # not thinned further than needed
            self.assertTrue(all(a < b for a, b in zip(t, t[1:])))  # file order, no row twice
            self.assertEqual(t[0], 0.0)
            self.assertAlmostEqual(t[-1], (n - 1) * 0.05)
            self.assertEqual(max(cols["err_m"]), 100.0)
            self.assertEqual(min(cols["err_m"]), -50.0)
            self.assertIn(round(spike * 0.05, 2), [round(x, 2) for x in t])
            self.assertEqual(len(cols["state"]), len(t))  # text columns follow the kept rows


if __name__ == "__main__":
    unittest.main()
