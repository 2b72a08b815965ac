"""Localization error: the pose the vehicle believes it has (paper III-B, emulated).

The roof LIDAR + AMCL localization is not simulated; its effect is: the believed pose equals
the true pose plus a slowly varying error, an AR(1) (Ornstein-Uhlenbeck) process per
component with a stationary standard deviation and a correlation time. The believed pose is
used for the LIDAR map-frame transform, the static-map filter and the camera projection.
"""

from __future__ import annotations

import math

import numpy as np

from fusion.config import LocalizationConfig


class LocalizationError:
    """AR(1) pose error sampled on a regular grid and interpolated in between.

    Parameters
    ----------
    config : LocalizationConfig
        Standard deviations and correlation time.
    rng : numpy.random.Generator
        Source of randomness.
    noise : bool
        False gives a zero error.
    compiled : bool
        Run the recursion and the interpolation in a compiled loop
        (:mod:`fusion.kernels.localization`) instead of scipy/numpy; the same values.
    """

    def __init__(self, config: LocalizationConfig, rng: np.random.Generator,
                 noise: bool = True, compiled: bool = False) -> None:
        self.config = config
        self.rng = rng
        self.noise = noise
        self.compiled = compiled
        self._t_last: float | None = None
        self._e_last = np.zeros(3)

    def sample(self, grid_t_s: np.ndarray, query_t_s: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Errors on a new stretch of a regular grid, and at other times inside it.

        Parameters
        ----------
        grid_t_s : (g,) float array
            Regular, increasing times after every earlier call's (s).
        query_t_s : (q,) float array
            Further times (s), each after the previous call's last grid time and not after
            this call's last grid time; interpolated linearly.

        Returns
        -------
        grid_err : (g, 3) float array
            dx, dy (m), dyaw (rad) at the grid times.
        query_err : (q, 3) float array
            The same at the query times.
        """
        g = np.asarray(grid_t_s, float)
        q = np.asarray(query_t_s, float)
        if not self.noise or len(g) == 0:
            return np.zeros((len(g), 3)), np.zeros((len(q), 3))
        c = self.config
        sig = np.array([c.sigma_xy_m, c.sigma_xy_m, np.radians(c.sigma_yaw_deg)])
        if self.compiled and self._t_last is not None and len(q):
            # The steady state in one compiled call (the same arithmetic as below).
            dt = g[1] - g[0] if len(g) > 1 else g[0] - self._t_last
            rho = float(np.exp(-dt / c.correlation_s))
            xi = self.rng.normal(0.0, 1.0, (len(g), 3))
            from fusion.kernels.localization import ar1_step

            err, qe = ar1_step(xi, sig, math.sqrt(1 - rho**2), self._e_last, rho,
                               self._t_last, np.ascontiguousarray(g), np.ascontiguousarray(q))
            self._t_last, self._e_last = float(g[-1]), err[-1].copy()
            return err, qe
        if self._t_last is None:
            e0 = self.rng.normal(0.0, 1.0, 3) * sig
            xi = self.rng.normal(0.0, 1.0, (len(g) - 1, 3))
            start_t, start_e = g[0], e0
            dt = g[1] - g[0] if len(g) > 1 else 1.0
            rho = np.exp(-dt / c.correlation_s)
            rest = (self._ar1(xi * sig * np.sqrt(1 - rho**2), rho * e0, -rho) if len(xi)
                    else np.zeros((0, 3)))
            err = np.vstack([e0, rest])
        else:
            dt = g[1] - g[0] if len(g) > 1 else g[0] - self._t_last
            # numpy's exp of a scalar, then Python's float arithmetic: the same libm pow and
            # correctly rounded square root as numpy's scalars, without their overhead.
            rho = float(np.exp(-dt / c.correlation_s))
            xi = self.rng.normal(0.0, 1.0, (len(g), 3))
            err = self._ar1(xi * sig * math.sqrt(1 - rho**2), rho * self._e_last, -rho)
            start_t, start_e = self._t_last, self._e_last
        tt = np.concatenate([[start_t], g]) if self._t_last is not None else g
        ee = np.vstack([start_e, err]) if self._t_last is not None else err
        if not len(q):
            qe = np.zeros((0, 3))
        elif self.compiled:
            from fusion.kernels.localization import interp_columns

            qe = interp_columns(q, np.ascontiguousarray(tt), np.ascontiguousarray(ee))
        else:
            qe = np.column_stack([np.interp(q, tt, ee[:, k]) for k in range(3)])
        self._t_last, self._e_last = float(g[-1]), err[-1].copy()
        return err, qe

    def _ar1(self, x: np.ndarray, z0: np.ndarray, a1: float) -> np.ndarray:
        """AR(1) filter ``y[n] = x[n] - a1 y[n-1]`` with initial state ``z0`` (per column)."""
        if self.compiled:
            from fusion.kernels.localization import ar1

            return ar1(np.ascontiguousarray(x, np.float64), np.ascontiguousarray(z0, np.float64),
                       float(a1))
        from scipy.signal import lfilter  # several hundred ms to import: only when used

        return lfilter([1.0], [1.0, a1], x, axis=0, zi=z0[None, :])[0]
