"""The non-piecewise barrier of Eq. 5, with the sign the paper needs.

As printed, f_d(x) = 1 / (alpha_1 + exp(-alpha_2 (x - alpha_3))) grows with the distance x
for alpha_2 > 0, which would reward closeness. The barrier must fall as the distance grows: a
sigmoid that is about 1/alpha_1 inside the margin alpha_3 and about 0 beyond it. So here
f_d(x) = 1 / (alpha_1 + exp(+alpha_2 (x - alpha_3))), alpha_2 > 0. The same sign serves the
attachment term of Eq. 9, whose arguments are the margins to the distance bounds.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["Barrier"]

EXP_CAP = 600.0  # exp(600) ~ 4e260: far from overflow, and its inverse root far below 1e-100


@dataclass(frozen=True)
class Barrier:
    """The relaxed barrier of Eq. 5 (and Eq. 9): f_d(x) = 1 / (alpha_1 + exp(alpha_2 (x -
    alpha_3))), about 1/alpha_1 inside the margin alpha_3 (m) and falling to 0 beyond it at
    steepness alpha_2 (1/m)."""

    alpha1: float = 0.1  # 1/alpha1 is the cost inside the margin
    alpha2: float = 30.0  # 1/m, steepness
    alpha3: float = 0.15  # m, safety margin

    def __call__(self, x):  # works on floats, numpy arrays and casadi expressions
        import casadi as ca

        if isinstance(x, ca.SX | ca.MX | ca.DM):
            return 1.0 / (self.alpha1 + ca.exp(self.alpha2 * (x - self.alpha3)))
        a = np.clip(self.alpha2 * (np.asarray(x, dtype=float) - self.alpha3), -700, 700)
        return 1.0 / (self.alpha1 + np.exp(a))

    def sqrt_of(self, x):
        """sqrt(f_d(x)) for casadi, as (alpha1 + exp(min(a, A)))^(-1/2) with
        a = alpha2 (x - alpha3): finite with finite derivatives however far x is. Past
        a = A = 600 the value (about 1e-130) and its derivative are taken as constant: without
        the cap exp overflows and the derivative is inf * 0 = NaN. One exp and one sqrt (a
        log-sum-exp form costs three exps and a log, and the MPC evaluates this about 17 000
        times per tick)."""
        import casadi as ca

        a = ca.fmin(self.alpha2 * (x - self.alpha3), EXP_CAP)
        return 1.0 / ca.sqrt(self.alpha1 + ca.exp(a))
