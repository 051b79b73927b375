#!/usr/bin/env python3
"""An independent reference for the programmed support speed (physics.md §9), in plain Python
(no dependencies): classical RK4 with Richardson extrapolation, the equation written out from
physics.md §2 and §9 directly (nothing shared with the Rust code). Steps divide the ramp's
duration, so that t = T (where ω2'' jumps) is a step boundary.

Prints, for each case, the state at its end time from the extrapolated RK4 and the estimated
error (the difference between the steps h and h/2, extrapolated), and the `gyrorotor simulate`
command line that should give the same state (compare with `--samples 2`).

Run: python3 benches/drive_reference.py
"""

import math

G = 9.81


def coefficients(e, r, beta_deg, a, x0, g=G):
    b = math.radians(beta_deg)
    eps = 1.0 + (2.0 * e / r) ** 2
    n = (4 * e * e * math.sin(b) ** 2 - r * r * math.cos(b) ** 2) / (r * r)
    d = (4 * e * e * math.sin(b) ** 2 + r * r * (1 + math.sin(b) ** 2)) / (r * r)
    assert abs(d - (eps * math.sin(b) ** 2 + 1)) < 1e-12
    k_g = 4 * g * e * math.sin(b) / (r * r * d)
    kappa_a = 4 * a * e * math.sin(b) / (r * r * d)
    kappa_c = n / d
    k_s = 4 * (e * math.sin(b) * (x0 + e * math.cos(b)) + r * r / 4 * math.sin(b) * math.cos(b)) / (r * r * d)
    return k_g, kappa_a, kappa_c, k_s


def ramp(w0, w1, duration):
    def f(t):
        u = t / duration
        if u >= 1.0:
            return w1, 0.0
        if u <= 0.0:
            return w0, 0.0
        return w0 + (w1 - w0) * u * u * (3 - 2 * u), (w1 - w0) * 6 * u * (1 - u) / duration
    return f


def modulated(w0, depth, omega):
    return lambda t: (w0 * (1 + depth * math.sin(omega * t)), w0 * depth * omega * math.cos(omega * t))


def rk4(coeffs, drive, y0, t_end, n_steps, breakpoint=None):
    k_g, kappa_a, kappa_c, k_s = coeffs

    def rhs(t, phi, dphi):
        w, dw = drive(t)
        s, c = math.sin(phi), math.cos(phi)
        return dphi, -k_g * s + w * w * kappa_a * c + w * w * kappa_c * s * c - k_s * dw * c

    # Steps of equal size up to the breakpoint, then equal steps after (so that it is a node).
    pieces = [(0.0, t_end)]
    if breakpoint is not None and 0.0 < breakpoint < t_end:
        pieces = [(0.0, breakpoint), (breakpoint, t_end)]
    phi, dphi = y0
    for (a, b) in pieces:
        m = max(1, round(n_steps * (b - a) / t_end))
        h = (b - a) / m
        for i in range(m):
            t = a + i * h
            k1 = rhs(t, phi, dphi)
            k2 = rhs(t + h / 2, phi + h / 2 * k1[0], dphi + h / 2 * k1[1])
            k3 = rhs(t + h / 2, phi + h / 2 * k2[0], dphi + h / 2 * k2[1])
            k4 = rhs(t + h, phi + h * k3[0], dphi + h * k3[1])
            phi += h / 6 * (k1[0] + 2 * k2[0] + 2 * k3[0] + k4[0])
            dphi += h / 6 * (k1[1] + 2 * k2[1] + 2 * k3[1] + k4[1])
    return phi, dphi


def reference(coeffs, drive, y0, t_end, n_steps, breakpoint=None):
    coarse = rk4(coeffs, drive, y0, t_end, n_steps, breakpoint)
    fine = rk4(coeffs, drive, y0, t_end, 2 * n_steps, breakpoint)
    best = tuple((16 * f - c) / 15 for f, c in zip(fine, coarse))
    err = max(abs(f - c) / 15 for f, c in zip(fine, coarse))
    return best, err


CASES = [
    # name, geometry (e, r, beta, a, x0), omega2, drive flags, drive, y0, t_end, breakpoint
    ("physics.md §9: a = 0.5 mm, ramp 20 → 50 over 10 s", (0.04, 0.12, 60.0, 0.0005, 0.0), 20.0,
     "--drive ramp --omega2-end 50 --ramp-s 10", ramp(20.0, 50.0, 10.0), (0.01, 0.0), 10.0, 10.0),
    ("the same with a = 0", (0.04, 0.12, 60.0, 0.0, 0.0), 20.0,
     "--drive ramp --omega2-end 50 --ramp-s 10", ramp(20.0, 50.0, 10.0), (0.01, 0.0), 10.0, 10.0),
    ("ramp 40 → −10 over 3 s, x0 = 3 cm, a = 2 mm, on to 5 s", (0.04, 0.12, 60.0, 0.002, 0.03), 40.0,
     "--drive ramp --omega2-end -10 --ramp-s 3", ramp(40.0, -10.0, 3.0), (1.0, 2.0), 5.0, 3.0),
    ("modulated 40 (1 + 0.3 sin 7t), a = 0.5 mm, x0 = 1 cm", (0.04, 0.12, 60.0, 0.0005, 0.01), 40.0,
     "--drive modulated --mod-depth 0.3 --mod-omega 7", modulated(40.0, 0.3, 7.0), (0.5, 0.0), 10.0, None),
]

if __name__ == "__main__":
    for name, (e, r, beta, a, x0), w0, flags, drive, y0, t_end, bp in CASES:
        best, err = reference(coefficients(e, r, beta, a, x0), drive, y0, t_end, 100_000, bp)
        print(name)
        print(f"  gyrorotor simulate --e {e} --r {r} --beta-deg {beta} --a {a} --x0 {x0} --omega2 {w0} "
              f"{flags} --phi0 {y0[0]} --dphi0 {y0[1]} --t-end {t_end} --samples 2")
        print(f"  phi = {best[0]!r}, dphi = {best[1]!r}  (estimated error {err:.1e})")
