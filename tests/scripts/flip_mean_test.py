#!/usr/bin/env python3
"""scripts/flip_mean.py's comparisons side by side: the answers keep the order they were asked
in whatever order the threads finish, each error map is written into its job's folder, a failed
comparison fails the whole answer, and standard output is standard output again afterwards.

Uses a stand-in for flip-evaluator (evaluate sleeps by a scrambled amount, so later comparisons
finish first); writes into a scratch folder (script_runner.py)."""
import os
import threading
import time
import unittest

import numpy

from script_runner import ScratchTestCase, import_scripts

import_scripts()
import flip_mean  # noqa: E402


class FakeFlip:
    """evaluate(reference, test, mode) -> (map, mean, parameters); the mean is read from the
    test's file name ("t<k>.png" gives k / 100), the delay scrambled by k."""

    def __init__(self):
        self.active = 0
        self.most_active = 0
        self.lock = threading.Lock()

    def evaluate(self, reference, test, mode):
        with self.lock:
            self.active += 1
            self.most_active = max(self.most_active, self.active)
        k = int(os.path.basename(test)[1:-4])
        time.sleep(0.002 * ((k * 7) % 5))
        with self.lock:
            self.active -= 1
        if k == 13:
            raise RuntimeError("cannot read t13.png")
        return numpy.zeros((2, 2, 3)), k / 100.0 + (0.5 if mode == "HDR" else 0.0), {}


class FlipJobs(ScratchTestCase):
    def images(self, ks):
        paths = []
        for k in ks:
            path = self.path(f"t{k}.png")
            with open(path, "wb") as f:
                f.write(b"x")
            paths.append(path)
        return paths

    def save(self, f, image, format):
        f.write(format.encode())

    def test_answers_keep_the_asked_order_whatever_the_threads(self):
        reference = self.images([0])[0]
        os.makedirs(self.path("maps"))
        jobs = [{"reference": reference, "tests": self.images(range(1, 8)), "hdr": False,
                 "map_dir": self.path("maps")},
                {"reference": reference, "tests": self.images([9, 8]), "hdr": True, "map_dir": ""}]
        want = [[k / 100.0 for k in range(1, 8)], [0.59, 0.58]]
        for threads in (1, 2, 4):
            fake = FakeFlip()
            self.assertEqual(flip_mean.evaluate_jobs(fake, self.save, jobs, threads), want)
            self.assertLessEqual(fake.most_active, threads)
        self.assertGreater(fake.most_active, 1, "four threads ran comparisons side by side")
        self.assertEqual(sorted(os.listdir(self.path("maps"))),
                         [f"flip_t{k}.png" for k in range(1, 8)])
        self.assert_no_partial_files(self.scratch)

    def test_a_failed_comparison_fails_the_answer_and_stdout_is_restored(self):
        reference = self.images([0])[0]
        jobs = [{"reference": reference, "tests": self.images([1, 13, 2]), "map_dir": ""}]
        before = os.fstat(1)
        with self.assertRaisesRegex(RuntimeError, "t13.png"):
            flip_mean.evaluate_jobs(FakeFlip(), self.save, jobs, 2)
        after = os.fstat(1)
        self.assertEqual((before.st_dev, before.st_ino), (after.st_dev, after.st_ino))
        missing = [{"reference": reference, "tests": [self.path("none.png")], "map_dir": ""}]
        with self.assertRaisesRegex(FileNotFoundError, "no such image"):
            flip_mean.evaluate_jobs(FakeFlip(), self.save, missing, 2)


if __name__ == "__main__":
    unittest.main()
