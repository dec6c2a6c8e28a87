#!/usr/bin/env python3
"""Writes the scipy.signal reference data read by tests/signal/test_{butterworth,sos_filter,baseline}.cpp.

Run with Debian's python3-scipy (the pyenv python3 has no scipy):
    /usr/bin/python3 tests/data/scipy/generate_filter_reference.py
The file formats are described in README.md next to this script. Everything is deterministic:
the test signals come from a 64-bit LCG that the C++ tests reimplement bit for bit, so the
inputs need not be stored, only scipy's outputs.
"""
from pathlib import Path

import numpy as np
import scipy
from scipy import signal

HERE = Path(__file__).resolve().parent

# Design grid: two sampling rates, cutoffs in Hz shared by both so that each rate sees
# different normalised frequencies (the low and the high ones probe poles close to z = 1
# and z = -1; the wide bands give real bandpass poles, which take other pairing branches).
DESIGN_RATES_HZ = [250e3, 1e6]
SINGLE_CUTOFFS_HZ = [500.0, 5e3, 20e3, 100e3]
BAND_EDGES_HZ = [(500.0, 5e3), (2e3, 20e3), (1e3, 100e3), (20e3, 120e3)]
ORDERS = range(1, 9)

# Filtering checks run at a bender-element-like rate: 500 kHz, 3000 samples (6 ms).
FILTER_RATE_HZ = 500e3
SIGNAL_LENGTH = 3000
OUTPUT_STRIDE = 15  # store every 15th output sample (and the last) to keep the files small
FILTERS = [  # (name, band, order, low_hz, high_hz); the order 1 low-pass is the thesis' filter
    ("lp1_20k", "lowpass", 1, 0.0, 20e3),
    ("lp4_10k", "lowpass", 4, 0.0, 10e3),
    ("lp8_50k", "lowpass", 8, 0.0, 50e3),
    ("hp2_1k", "highpass", 2, 1e3, 0.0),
    ("hp5_200", "highpass", 5, 200.0, 0.0),
    ("bp3_2k_20k", "bandpass", 3, 2e3, 20e3),
]
RESPONSE_FREQUENCIES_HZ = [100.0, 1e3, 5e3, 20e3, 100e3]


def lcg_noise(n, seed):
    """White noise in [-0.5, 0.5): 64-bit LCG (Knuth's MMIX constants), top 53 bits."""
    state = seed
    out = np.empty(n)
    for i in range(n):
        state = (6364136223846793005 * state + 1442695040888963407) % 2**64
        out[i] = (state >> 11) * 2.0**-53 - 0.5
    return out


def sine_pulse(n, rate_hz):
    """One 5 kHz sine period starting at sample 500 (1 ms) on a 0.2 offset, as a bender drive."""
    x = np.full(n, 0.2)
    i = np.arange(500, 600)
    x[i] += np.sin(2.0 * np.pi * 5e3 * (i - 500) / rate_hz)
    return x


def butter_sos(band, order, low_hz, high_hz, rate_hz):
    edges = {"lowpass": high_hz, "highpass": low_hz, "bandpass": [low_hz, high_hz]}[band]
    return signal.butter(order, edges, btype=band, fs=rate_hz, output="sos")


def fmt(values):
    return " ".join("%.17g" % v for v in values)


def write_design_grid(path):
    lines = []
    for rate in DESIGN_RATES_HZ:
        for band in ("lowpass", "highpass", "bandpass"):
            edges = BAND_EDGES_HZ if band == "bandpass" else SINGLE_CUTOFFS_HZ
            for order in ORDERS:
                for edge in edges:
                    if band == "lowpass":
                        low, high = 0.0, edge
                    elif band == "highpass":
                        low, high = edge, 0.0
                    else:
                        low, high = edge
                    sos = butter_sos(band, order, low, high, rate)
                    lines.append("filter %s %d %s %d" % (band, order, fmt([low, high, rate]),
                                                         len(sos)))
                    lines += [fmt(row) for row in sos]
    path.write_text("\n".join(lines) + "\n")


def shortest_accepted_length(sos):
    """The fewest samples scipy's sosfiltfilt accepts with its default padlen."""
    n = 1
    while True:
        try:
            signal.sosfiltfilt(sos, np.ones(n))
            return n
        except ValueError:
            n += 1


def strided(y):
    idx = list(range(0, len(y), OUTPUT_STRIDE))
    if idx[-1] != len(y) - 1:
        idx.append(len(y) - 1)
    return idx, y[idx]


def write_filter_outputs(path):
    signals = {"noise": lcg_noise(SIGNAL_LENGTH, seed=12345),
               "pulse": sine_pulse(SIGNAL_LENGTH, FILTER_RATE_HZ)}
    lines = []

    def add_output(sig_name, method, padlen, y, stride):
        idx, values = (list(range(len(y))), y) if stride == 1 else strided(y)
        lines.append("output %s %s %s %d %d" % (sig_name, method, padlen, len(y), len(idx)))
        lines.extend("%d %.17g" % (i, v) for i, v in zip(idx, values))

    for name, band, order, low, high in FILTERS:
        sos = butter_sos(band, order, low, high, FILTER_RATE_HZ)
        shortest = shortest_accepted_length(sos)
        extra = 2 if name == "bp3_2k_20k" else 0  # explicit-padlen checks on one filter
        n_outputs = 4 + 1 + extra
        lines.append("filter %s %s %d %s %d %d %d" % (
            name, band, order, fmt([low, high, FILTER_RATE_HZ]), len(sos), shortest, n_outputs))
        lines += [fmt(row) for row in sos]
        for sig_name, x in signals.items():
            add_output(sig_name, "sosfilt", "-", signal.sosfilt(sos, x), OUTPUT_STRIDE)
            add_output(sig_name, "sosfiltfilt", "-", signal.sosfiltfilt(sos, x), OUTPUT_STRIDE)
        # The shortest signal scipy accepts, stored in full: padding covers almost all of it.
        add_output("noise", "sosfiltfilt", "-", signal.sosfiltfilt(sos, signals["noise"][:shortest]), 1)
        if extra:
            for padlen in (0, 500):
                y = signal.sosfiltfilt(sos, signals["pulse"], padlen=padlen)
                add_output("pulse", "sosfiltfilt", str(padlen), y, OUTPUT_STRIDE)
    path.write_text("\n".join(lines) + "\n")


def root_group_delay(roots, omega):
    """Group delay (samples) of prod(1 - r e^{-i omega}) over the roots r."""
    e = np.exp(-1j * omega)
    return sum(-np.real(r * e / (1.0 - r * e)) for r in roots)


def zpk_group_delay(band, order, low, high, omega):
    """Group delay from scipy's poles and zeros (butter(output='zpk')), root by root.

    scipy.signal.group_delay is not used as the reference: it evaluates conv(b, reversed a),
    which cancels badly near the double zeros at z = 1 of high-pass sections (5e-5 relative
    error for the order 5, 200 Hz high-pass at 100 Hz); the root form has no such cancellation.
    """
    edges = {"lowpass": high, "highpass": low, "bandpass": [low, high]}[band]
    z, p, _ = signal.butter(order, edges, btype=band, fs=FILTER_RATE_HZ, output="zpk")
    return root_group_delay(z, omega) - root_group_delay(p, omega)


def write_frequency_response(path):
    lines = []
    for name, band, order, low, high in FILTERS:
        sos = butter_sos(band, order, low, high, FILTER_RATE_HZ)
        f = np.array(RESPONSE_FREQUENCIES_HZ)
        _, h = signal.sosfreqz(sos, worN=f, fs=FILTER_RATE_HZ)
        delay_samples = zpk_group_delay(band, order, low, high, 2 * np.pi * f / FILTER_RATE_HZ)
        for fi, hi, di in zip(f, h, delay_samples):
            lines.append("response %s %d %s %s" % (band, order, fmt([low, high, FILTER_RATE_HZ, fi]),
                                                   fmt([abs(hi), np.angle(hi),
                                                        di / FILTER_RATE_HZ])))
    path.write_text("\n".join(lines) + "\n")


def write_detrend(path):
    n = 400
    t = np.arange(n)
    x = 3.0 - 0.01 * t + 0.5 * np.sin(2 * np.pi * t / 37.0) + lcg_noise(n, seed=777)
    y = signal.detrend(x, type="linear")
    lines = ["detrend %d" % n] + ["%.17g %.17g" % pair for pair in zip(x, y)]
    path.write_text("\n".join(lines) + "\n")


if __name__ == "__main__":
    write_design_grid(HERE / "butter_sos.txt")
    write_filter_outputs(HERE / "filter_outputs.txt")
    write_frequency_response(HERE / "frequency_response.txt")
    write_detrend(HERE / "detrend_linear.txt")
    print("written with scipy", scipy.__version__, "numpy", np.__version__)
