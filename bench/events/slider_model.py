#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only
# Copyright (c) 2026 the DUSTAGG developers (LICENSE)
"""One-dimensional model of an inelastic tangential channel under velocity Verlet, for the energy book of its
corrections (issue 15 item 2; docs/Howto_dust.rst, "Energy book").  A mass m on a spring k whose anchor follows
when the stretch z exceeds z_c (the sliding model of Dominik & Tielens 1995 in one dimension), booked as the
pair style books a correction: W = (U_trial - U_corrected) - (dt/2)(F_corrected - F_trial) v_{n+1/2}
(correction_booking).  'base': the works alone (the pair style); 'offset': plus a candidate jump of E - H~ at each
change between sticking and slipping, +dt^2 k v^2/12 on entering and -dt^2 k v^2/12 on leaving (v the half-step
velocity), from E - H~ = dt^2 (F^2/(24 m) - k_eff v^2/12) with k_eff = k sticking and 0 slipping.  Two measures of
the closure, the largest |S - S(0)| over the run:
  plain     S = K + U + book (what compute dust/energy and the closure benchmarks read);
  switched  S = K + U + book - (E - H~) with that k_eff, which jumps itself at each change.
Measured (m = k = 1, z_c = 0.3, v0 = 1, t = 20; dt = 0.2, 0.1, 0.05, 0.025):
  plain     base   4.5e-4 1.1e-4 2.8e-5 7.0e-6      offset 3.5e-3 8.5e-4 2.2e-4 5.4e-5
  switched  base   3.0e-3 7.6e-4 1.9e-4 4.7e-5      offset 4.5e-5 2.2e-5 2.4e-6 2.3e-7
The offset only cancels the switched measure's own jump: on the plain energy it is 8x worse.  A slipping channel
is a re-anchored spring of the same stiffness on every step, so the smooth-step terms of H~ do not jump (the
correction's works are the whole book); in the pair style the offset made the 2 x 50 aggregate and the wall
compression closures 13x and 12x worse at T_fast/30 (sliding inelastic only: 2.2e-4 -> 2.9e-3, 2.9e-4 -> 3.4e-3),
and so did a per-step jump of the force term dt^2 (F_t^2 - F_c^2)/(12 m) (3e-3 with either sign).  Kept as the
record of that finding; the pair style books the works.
Free before and after (contact_window: made at t = 1, broken at t = 9, E - H~ = 0 at both ends) the works close
to round-off (|closure| < 1e-14 of the dissipated at every dt), while the jumps of the force term of H~ at the
corrections, dt^2 (F_t^2 - F_c^2)/(12 m), add up to 8.0e-3, 1.8e-3, 4.4e-4 of it: for a quadratic spring the
scheme conserves E_half = m v_{n-1/2} v_{n+1/2}/2 + U exactly and the works are its jumps, so neither candidate
offset belongs in the book.  What the pair style keeps at T_fast/30 on an oblique two-monomer impact
(bench/events/closure.py --scenes oblique) comes from the nonlinear parts (JKR normal force, contact geometry).

  python3 bench/events/slider_model.py"""
import math


def contact_window(dt, T_on=1.0, T_off=9.0, m=1.0, k=1.0, zc=0.3, v0=1.0, T=12.0):
    """the slider free before and after: a contact made at t = T_on (anchor at the mass, z = 0) and broken at
    T_off, the break booked as a correction to nothing (as the pair style books a break's tangential springs).
    Returns (E + book - E(0), the sum of the force-term jumps dt^2 (F_t^2 - F_c^2)/(12 m) of the corrections, book)."""
    x, xa, v, t = 0.0, None, v0, 0.0
    F, book, jsum = 0.0, 0.0, 0.0
    for _ in range(int(T / dt)):
        vh = v + 0.5 * dt * F / m
        x += dt * vh
        t += dt
        on = T_on <= t < T_off
        if on and xa is None:
            xa = x
        if on:
            z = x - xa
            Ft, Ut = -k * z, 0.5 * k * z * z
            F = Ft
            if abs(z) > zc:
                xa = x - math.copysign(zc, z)
                z = x - xa
                F, Uc = -k * z, 0.5 * k * z * z
                book += (Ut - Uc) - 0.5 * dt * (F - Ft) * vh
                jsum += dt * dt * (Ft * Ft - F * F) / (12 * m)
        else:
            if xa is not None:
                z = x - xa
                book += 0.5 * k * z * z - 0.5 * dt * (k * z) * vh
                xa = None
            F = 0.0
        v = vh + 0.5 * dt * F / m
    return 0.5 * m * v * v + book - 0.5 * m * v0 * v0, jsum, book


def run(dt, offset, switched=True, T=20.0, m=1.0, k=1.0, zc=0.3, v0=1.0):
    x, xa, v = 0.0, 0.0, v0
    F, book, prev = -k * (x - xa), 0.0, False

    def e_minus_h(F, v, keff):
        return dt * dt * (F * F / (24 * m) - keff * v * v / 12) if switched else 0.0

    S0 = 0.5 * m * v * v + 0.5 * k * (x - xa) ** 2 - e_minus_h(F, v, k)
    worst = 0.0
    for _ in range(int(T / dt)):
        vh = v + 0.5 * dt * F / m
        x += dt * vh
        z = x - xa
        Ft, Ut = -k * z, 0.5 * k * z * z
        slipping = abs(z) > zc
        if slipping:
            xa = x - math.copysign(zc, z)
            z = x - xa
            Fc, Uc = -k * z, 0.5 * k * z * z
            book += (Ut - Uc) - 0.5 * dt * (Fc - Ft) * vh
            if offset and not prev:
                book += dt * dt * k * vh * vh / 12.0
            F, U = Fc, Uc
        else:
            if offset and prev:
                book -= dt * dt * k * vh * vh / 12.0
            F, U = Ft, Ut
        prev = slipping
        v = vh + 0.5 * dt * F / m
        S = 0.5 * m * v * v + U + book - e_minus_h(F, v, 0.0 if slipping else k)
        worst = max(worst, abs(S - S0))
    return worst


if __name__ == "__main__":
    for dt in (0.2, 0.1, 0.05, 0.025):
        err, jsum, book = contact_window(dt)
        print(f"free ends dt {dt}: closure {err / book:+.1e} of the dissipated, force-term jumps {jsum / book:.2e}")
    for switched in (False, True):
        for offset in (False, True):
            errs = [run(dt, offset, switched) for dt in (0.2, 0.1, 0.05, 0.025)]
            orders = [math.log(a / b) / math.log(2.0) for a, b in zip(errs, errs[1:])]
            print("switched" if switched else "plain   ", "offset" if offset else "base  ",
                  " ".join(f"{e:.2e}" for e in errs), " orders", " ".join(f"{o:.2f}" for o in orders))
