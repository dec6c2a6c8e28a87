#!/usr/bin/env python3
"""Reference full cross-correlations for benderlab's cross_correlate (tests/signal).

Writes correlate_<case>.txt next to this script: three sections, '# output <n>', '# input <m>'
and '# full <n + m - 1>', one number per line (repr, so every double round-trips), where
full = scipy.signal.correlate(output, input, mode="full", method="direct").
The direct method is the textbook sum, independent of any FFT.

Run with Debian's interpreter, which has python3-scipy: /usr/bin/python3 generate_correlate_reference.py
"""
import pathlib

import numpy as np
import scipy.signal

HERE = pathlib.Path(__file__).resolve().parent


def write_case(name, output, input_):
    full = scipy.signal.correlate(output, input_, mode="full", method="direct")
    lines = []
    for label, values in (("output", output), ("input", input_), ("full", full)):
        lines.append(f"# {label} {len(values)}")
        lines.extend(repr(float(v)) for v in values)
    (HERE / f"correlate_{name}.txt").write_text("\n".join(lines) + "\n")


def main():
    rng = np.random.default_rng(20240501)
    # Unequal lengths, output longer: every lag sign and partial overlaps.
    write_case("random_257_100", rng.standard_normal(257), rng.standard_normal(100))
    # Input longer than output.
    write_case("random_40_173", rng.standard_normal(40), 3.0 * rng.standard_normal(173))
    # A bender-like shot: one-cycle sine and a delayed, scaled, noisy copy (lengths 1000).
    t = np.arange(1000) * 1e-6
    pulse = np.where(t < 2e-4, np.sin(2 * np.pi * 5e3 * t), 0.0)
    delayed = 1e-3 * np.roll(pulse, 312) + 1e-5 * rng.standard_normal(1000)
    write_case("shot_1000", delayed, pulse)
    # Degenerate sizes.
    write_case("single_1_1", np.array([2.5]), np.array([-4.0]))
    write_case("tiny_3_2", np.array([1.0, 2.0, 3.0]), np.array([0.5, -1.0]))


if __name__ == "__main__":
    main()
