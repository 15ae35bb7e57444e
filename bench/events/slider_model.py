#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only
# Copyright (c) 2026 the DUSTAGG developers (LICENSE)
"""One-dimensional model of an inelastic tangential channel under velocity Verlet, for the energy book of its
corrections (issue 15 item 2; docs/Howto_dust.rst, "Energy book").  A mass m on a spring k whose anchor follows
when the stretch z exceeds z_c (the sliding model of Dominik & Tielens 1995 in one dimension), booked as the
pair style books a correction: W = (U_trial - U_corrected) - (dt/2)(F_corrected - F_trial) v_{n+1/2}
(correction_booking).  Closure measured on the modified energy, S = K + U + book - (E - H~), with
E - H~ = dt^2 (F^2/(24 m) - k_eff v^2/12) (k_eff = k elastic, 0 while slipping), so that the bounded velocity-Verlet
fluctuation does not hide what the book freezes.  'base': the works alone; 'offset': plus the jump of E - H~ at
each change between sticking and slipping, +dt^2 k v^2/12 on entering and -dt^2 k v^2/12 on leaving (v the
half-step velocity), the rule the located events follow (dust_core_events.h).  Measured (m = k = 1, z_c = 0.3,
v0 = 1, t = 20; the largest |S - S(0)|): base 3.0e-3, 7.6e-4, 1.9e-4, 4.7e-5 at dt = 0.2 ... 0.025 (order 2.0),
offset 4.5e-5, 2.2e-5, 2.4e-6, 2.3e-7 (orders 1.0, 3.2, 3.4).  The pair style does not apply the offset yet (it needs a per-contact bit for
'slipping on the last step' and the rate of the displacement along itself).

  python3 bench/events/slider_model.py"""
import math


def run(dt, offset, T=20.0, m=1.0, k=1.0, zc=0.3, v0=1.0):
    x, xa, v = 0.0, 0.0, v0
    F, book, prev = -k * (x - xa), 0.0, False

    def e_minus_h(F, v, keff):
        return dt * dt * (F * F / (24 * m) - keff * v * v / 12)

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
    for offset in (False, True):
        errs = [run(dt, offset) for dt in (0.2, 0.1, 0.05, 0.025)]
        orders = [math.log(a / b) / math.log(2.0) for a, b in zip(errs, errs[1:])]
        print(("offset" if offset else "base  "), " ".join(f"{e:.2e}" for e in errs),
              " orders", " ".join(f"{o:.2f}" for o in orders))
