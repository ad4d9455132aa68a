"""Beam theory of a clamped-free circular cylinder (length L, radius R; E, nu, rho of the
equivalent continuum, thesis §3.4.4-3.5): the references of the quasi-static and dynamic
validations (examples/quasistatic, examples/dynamics, examples/inertia).

Euler-Bernoulli neglects the shear deformation and the rotary inertia of the sections; for the
thesis's cylinder (L = 8 R) they lengthen the bending period by ~3% and the tip deflection by
~3%, so the bending references here are Timoshenko's, the Euler-Bernoulli figures beside them
(docs/decisions.md, "Calibration examples").
"""
import math

import numpy as np

BETA1 = 1.8751040687119611  # first root of cos(b) cosh(b) = -1 (clamped-free beam)


def shear_modulus(E, nu):
    return E / (2. * (1. + nu))


def shear_coefficient(nu):
    """Timoshenko shear coefficient of a solid circular section (Cowper 1966)."""
    return 6. * (1. + nu) / (7. + 6. * nu)


def section(R):
    """Area S, second moment I and polar moment Io of a circle of radius R."""
    return math.pi * R ** 2, math.pi * R ** 4 / 4., math.pi * R ** 4 / 2.


def tip_deflection_euler(F, L, E, R):
    """Cantilever tip deflection F L^3 / (3 E I)."""
    return F * L ** 3 / (3. * E * section(R)[1])


def tip_deflection_timoshenko(F, L, E, nu, R):
    """Euler-Bernoulli's plus the shear deflection F L / (kappa G S)."""
    S = section(R)[0]
    return tip_deflection_euler(F, L, E, R) + F * L / (
        shear_coefficient(nu) * shear_modulus(E, nu) * S)


def torque(phi, L, E, nu, R):
    """Torque of a twist phi over the length L: G Io phi / L (circular: no warping)."""
    return shear_modulus(E, nu) * section(R)[2] * phi / L


def period_tension(L, E, rho):
    return 4. * L * math.sqrt(rho / E)                                   # thesis eq 3.15


def period_torsion(L, E, nu, rho):
    return 4. * L * math.sqrt(rho / shear_modulus(E, nu))                # thesis eq 3.17


def period_bending_euler(L, E, rho, R):
    """Clamped-free first mode, 2 pi / beta1^2 L^2 sqrt(rho S / (E I)); eq 3.16 as printed
    is the pinned-pinned period (docs/decisions.md, "1D chains and the helical spring")."""
    S, I, _ = section(R)
    return 2. * math.pi / BETA1 ** 2 * L ** 2 * math.sqrt(rho * S / (E * I))


def timoshenko_matrices(L, E, nu, rho, R, supports="clamped-free", elements=400):
    """Stiffness K and mass M of a Timoshenko beam in finite elements, the supported dofs
    removed: linear deflection w and rotation theta (dofs w_k, theta_k of node k at 2k, 2k + 1),
    consistent mass (translation rho S, rotary inertia rho I), bending stiffness E I, shear
    stiffness kappa G S on one Gauss point (no locking; the error falls as 1/elements^2).
    supports: "clamped-free" (w = theta = 0 at x = 0; the tip deflection is the last w) or
    "pinned-pinned" (w = 0 at both ends)."""
    S, I, _ = section(R)
    kGS = shear_coefficient(nu) * shear_modulus(E, nu) * S
    h = L / elements
    n = 2 * (elements + 1)
    K, M = np.zeros((n, n)), np.zeros((n, n))
    linear_mass = h / 6. * np.array([[2., 1.], [1., 2.]])
    for e in range(elements):
        w, t = [2 * e, 2 * e + 2], [2 * e + 1, 2 * e + 3]
        K[np.ix_(t, t)] += E * I / h * np.array([[1., -1.], [-1., 1.]])
        B = np.zeros(n)
        B[w] = [-1. / h, 1. / h]        # shear strain w' - theta at the element centre
        B[t] = [-0.5, -0.5]
        K += kGS * h * np.outer(B, B)
        M[np.ix_(w, w)] += rho * S * linear_mass
        M[np.ix_(t, t)] += rho * I * linear_mass
    fixed = {"clamped-free": [0, 1], "pinned-pinned": [0, n - 2]}[supports]
    keep = [k for k in range(n) if k not in fixed]
    return K[np.ix_(keep, keep)], M[np.ix_(keep, keep)]


def timoshenko_modes(L, E, nu, rho, R, supports="clamped-free", elements=400):
    """Angular frequencies [rad/s] of the Timoshenko beam of timoshenko_matrices, ascending."""
    K, M = timoshenko_matrices(L, E, nu, rho, R, supports, elements)
    C = np.linalg.cholesky(M)
    A = np.linalg.solve(C, np.linalg.solve(C, K).T)  # C^-1 K C^-T
    return np.sqrt(np.sort(np.linalg.eigvalsh(0.5 * (A + A.T))))


def period_bending_timoshenko(L, E, nu, rho, R):
    """First clamped-free bending period of the Timoshenko beam."""
    return 2. * math.pi / timoshenko_modes(L, E, nu, rho, R)[0]


def timoshenko_pinned_frequency(mode, L, E, nu, rho, R):
    """Closed form of the pinned-pinned Timoshenko beam (the reference of the test): with
    k = mode pi / L, omega^2 is the smaller root of
    (rho^2 I / (kappa G)) w^4 - (rho S + k^2 rho I (1 + E / (kappa G))) w^2 + E I k^4 = 0."""
    S, I, _ = section(R)
    kG = shear_coefficient(nu) * shear_modulus(E, nu)
    k = mode * math.pi / L
    a, b, c = rho ** 2 * I / kG, rho * S + k ** 2 * rho * I * (1. + E / kG), E * I * k ** 4
    return math.sqrt((b - math.sqrt(b * b - 4. * a * c)) / (2. * a))
