"""The comparable job in Python: 100 trajectories x 100 s with scipy's solve_ivp (DOP853,
rtol = atol = 1e-10), on the figure-eight preset and the same 10 x 10 grid of initial
conditions as `benches/physics.rs`. Prints the median wall time of 3 runs and the worst
relative energy error at t = 100 s, to compare speed at equal accuracy.

Not part of CI (needs numpy and scipy: `pip install numpy scipy`).
Run: python3 benches/scipy_reference.py
"""
import math
import statistics
import time

import numpy as np
from scipy.integrate import solve_ivp

e, r, beta, g, omega2, a = 0.04, 0.12, math.radians(60.0), 9.81, 40.0, 0.0
sb, cb = math.sin(beta), math.cos(beta)
q = 2 * e / r
n = q * q * sb * sb - cb * cb
d = q * q * sb * sb + 1 + sb * sb
k_g = 4 * g * e * sb / (r * r * d)
k_c = omega2**2 * n / d
k_a = 4 * omega2**2 * a * e * sb / (r * r * d)
scale = abs(k_g) + abs(k_c) + abs(k_a)


def rhs(_t, y):
    s, c = math.sin(y[0]), math.cos(y[0])
    return [y[1], s * (k_c * c - k_g) + k_a * c]


def energy(y):
    s, c = math.sin(y[0]), math.cos(y[0])
    return 0.5 * y[1] ** 2 - k_g * c - k_a * s - 0.5 * k_c * s * s


ics = [(-math.pi + 2 * math.pi * i / 10, -15 + 30 * j / 9) for i in range(10) for j in range(10)]
times, worst = [], 0.0
for _ in range(3):
    t0 = time.perf_counter()
    for y0 in ics:
        sol = solve_ivp(rhs, (0.0, 100.0), y0, method="DOP853", rtol=1e-10, atol=1e-10)
        worst = max(worst, abs(energy(sol.y[:, -1]) - energy(y0)) / scale)
    times.append(time.perf_counter() - t0)
print(f"scipy DOP853 100 x 100 s: median {statistics.median(times):.2f} s of {times}; "
      f"worst |dE|/scale {worst:.3e}")
