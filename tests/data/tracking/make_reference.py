#!/usr/bin/python3
"""Reference values of the DOF-sequence maths, computed by scipy, for tests/tracking/.

Writes, next to this script:
  butterworth.json     butter(N, f, fs=rate, output='sos'), sosfilt_zi, sosfiltfilt (defaults:
                       padtype='odd', default padlen) for several orders, corners and lengths;
  cubic_spline.json    CubicSpline(x, y) (bc_type='not-a-knot') at points inside and outside;
  dense_sequence.json  keys every few fields -> CubicSpline at every field -> sosfiltfilt with
                       butter(5, 6 Hz, fs=59.94), the whole of denseDofSequence.

Inputs are stored with the outputs, so the tests need no random generator of their own.
Floats are written with repr, which reads back to the same double.

Run with Debian's scipy (apt-get install python3-scipy):
  /usr/bin/python3 tests/data/tracking/make_reference.py
"""
import json
import os

import numpy as np
import scipy
from scipy import interpolate, signal

HERE = os.path.dirname(os.path.abspath(__file__))
FIELD_RATE = 59.94


def rows(a):
    return np.asarray(a, dtype=float).tolist()


def write(name, data):
    data = {"generator": "tests/data/tracking/make_reference.py", "scipy": scipy.__version__,
            "numpy": np.__version__, **data}
    with open(os.path.join(HERE, name), "w") as f:
        json.dump(data, f, separators=(",", ":"))
        f.write("\n")


def test_signal(rng, n, rate):
    """A DOF-like signal: an offset, a drift, slow swimming, and jitter."""
    t = np.arange(n) / rate
    return (12.5 + 30.0 * t + 8.0 * np.sin(2 * np.pi * 0.7 * t + 0.3)
            + 2.0 * np.sin(2 * np.pi * 4.1 * t) + rng.normal(0.0, 0.8, n))


def butterworth():
    designs = []
    for order in range(1, 11):
        for corner, rate in [(6.0, FIELD_RATE), (0.05, 2.0), (0.3, 2.0), (0.9, 2.0), (0.999, 2.0),
                             (1.0, 1000.0)]:
            sos = signal.butter(order, corner, fs=rate, output="sos")
            designs.append({"order": order, "corner_hz": corner, "rate_hz": rate, "sos": rows(sos),
                            "zi": rows(signal.sosfilt_zi(sos))})
    rng = np.random.default_rng(20261216)
    filtered = []
    for order, corner, rate in [(5, 6.0, FIELD_RATE), (1, 6.0, FIELD_RATE), (2, 3.0, FIELD_RATE),
                                (3, 10.0, FIELD_RATE), (4, 6.0, FIELD_RATE), (6, 0.2, 2.0),
                                (7, 0.6, 2.0), (8, 12.0, FIELD_RATE)]:
        sos = signal.butter(order, corner, fs=rate, output="sos")
        ntaps = 2 * len(sos) + 1 - min((sos[:, 2] == 0).sum(), (sos[:, 5] == 0).sum())
        padlen = 3 * ntaps
        lengths = {padlen + 1, padlen + 2, 60, 241} | ({1000} if (order, corner) == (5, 6.0) else set())
        for n in sorted(lengths):
            x = test_signal(rng, n, rate)
            filtered.append({"order": order, "corner_hz": corner, "rate_hz": rate, "padlen": int(padlen),
                             "x": rows(x), "y": rows(signal.sosfiltfilt(sos, x))})
    write("butterworth.json", {"designs": designs, "sosfiltfilt": filtered})


def cubic_spline():
    rng = np.random.default_rng(8)
    cases = []
    for n in [2, 3, 4, 5, 6, 9, 40]:
        steps = rng.uniform(0.5, 12.0, n - 1)
        x = np.concatenate([[rng.uniform(-5, 5)], rng.uniform(-5, 5) + np.cumsum(steps)])
        x[0] = x[1] - steps[0]
        y = rng.normal(0.0, 20.0, (n, 3))
        at = np.sort(np.concatenate([np.linspace(x[0] - 3, x[-1] + 3, 4 * n + 7), x]))
        cases.append({"x": rows(x), "y": rows(y), "at": rows(at),
                      "values": rows(interpolate.CubicSpline(x, y)(at))})
    # Widely uneven spacing, where the not-a-knot rows need pivoting.
    x = np.array([0.0, 0.01, 0.02, 50.0, 50.5, 200.0, 200.001])
    y = np.column_stack([np.cos(x / 30.0), x ** 1.5 / 100.0])
    at = np.linspace(-1.0, 201.0, 97)
    cases.append({"x": rows(x), "y": rows(y), "at": rows(at),
                  "values": rows(interpolate.CubicSpline(x, y)(at))})
    write("cubic_spline.json", {"cases": cases})


def dense_sequence():
    rng = np.random.default_rng(59)
    cases = []
    for first, keys, step in [(0, 9, 8), (17, 30, 8), (-4, 6, 7)]:
        fields = first + step * np.arange(keys) + rng.integers(-2, 3, keys)
        fields[0], fields[-1] = first, first + step * (keys - 1)
        fields = np.unique(fields).astype(float)
        dof = np.column_stack([test_signal(rng, len(fields), FIELD_RATE / 8) * s for s in
                               [1.0, -0.5, 0.2, 3.0, 1.5, -2.0, 0.4, 0.1]])
        dense_fields = np.arange(fields[0], fields[-1] + 1)
        interpolated = interpolate.CubicSpline(fields, dof)(dense_fields)
        sos = signal.butter(5, 6.0, fs=FIELD_RATE, output="sos")
        filtered = signal.sosfiltfilt(sos, interpolated, axis=0) if len(dense_fields) > 18 else None
        cases.append({"fields": rows(fields), "dof": rows(dof), "dense_fields": rows(dense_fields),
                      "interpolated": rows(interpolated),
                      "filtered": rows(filtered) if filtered is not None else None})
    write("dense_sequence.json", {"field_rate_hz": FIELD_RATE, "order": 5, "corner_hz": 6.0, "cases": cases})


if __name__ == "__main__":
    butterworth()
    cubic_spline()
    dense_sequence()
