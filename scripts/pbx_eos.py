"""The EOS formulas of SPEC §2 written again in Python, for the exact curves of the plots
(independent of the C++ kernels): HMX Mie-Grueneisen on the Birch-Murnaghan cold curve and
the linear Us-Up Mie-Grueneisen form, plus the Rankine-Hugoniot state behind a piston."""


def pressure(deck, rho, e):
    kind = deck("Material/eos")
    if kind == "hmx_birch_murnaghan":
        r0, K0, Kp = deck("Material/Birch-Murnaghan/density0"), deck("Material/Birch-Murnaghan/K0"), deck("Material/Birch-Murnaghan/K0_prime")
        g0, Z, e0 = deck("Material/Birch-Murnaghan/Gamma0"), deck("Material/Birch-Murnaghan/Z"), deck("Material/Birch-Murnaghan/e0")
        x = r0 / rho
        pc = 1.5 * K0 * (x ** (-7 / 3) - x ** (-5 / 3)) * (1 + 0.75 * (Kp - 4) * (x ** (-2 / 3) - 1))
        f = x ** (-2 / 3) - 1
        ec = e0 + 9 / 16 * K0 / r0 * (Kp * f ** 3 + f ** 2 * (6 - 4 * x ** (-2 / 3)))
        return pc + (g0 + Z - Z * x) * rho * (e - ec)
    if kind == "us_up":
        r0, c0, s, g0 = (deck("Material/Us-Up/" + k) for k in ("density0", "c0", "s", "Gamma0"))
        K0 = r0 * c0 * c0
        if rho >= r0:
            eta = 1 - r0 / rho
            return K0 * eta * (1 - 0.5 * g0 * eta) / (1 - s * eta) ** 2 + g0 * r0 * e
        return K0 * (rho / r0 - 1) + g0 * r0 * e
    gamma, p_inf = deck("Material/gamma"), deck("Material/p_inf")
    return (gamma - 1) * rho * e - gamma * p_inf


def energy(deck, rho, p):
    """e(rho, p): the EOS is linear in e."""
    p0, p1 = pressure(deck, rho, 0.0), pressure(deck, rho, 1.0)
    return (p - p0) / (p1 - p0)


def piston_shock(deck, rho0, p0, up):
    """(Us, rho1, p1) from rho0 Us = rho1 (Us - up), p1 = p0 + rho0 Us up, e1 - e0 = (p1 + p0)(V0 - V1)/2."""
    e0 = energy(deck, rho0, p0)
    lo, hi = 1e-6, 0.6
    for _ in range(200):
        eta = 0.5 * (lo + hi)
        us = up / eta
        rho1, p1 = rho0 / (1 - eta), p0 + rho0 * us * up
        e1 = e0 + 0.5 * (p1 + p0) * eta / rho0
        if pressure(deck, rho1, e1) - p1 > 0:
            hi = eta
        else:
            lo = eta
    return us, rho1, p1
