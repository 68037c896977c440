"""Continuous-time two-neuron oscillators (looper paper eq. 1) and the binary actuator map.

    (1/c) dy_{2i-1}/dt = -y_{2i-1} + tanh(W^S y_{2i-1} + W^I y_{2i} + u_i)
    (1/c) dy_{2i}/dt   = -y_{2i}   + tanh(-W^I y_{2i-1} + W^S y_{2i})

K oscillators are stored as an array of shape (2, K): row 0 holds the odd neurons
y_1, y_3, ..., row 1 the even neurons y_2, y_4, ...; the input u has shape (K,).
Time is in seconds. Linearised at the origin the Jacobian is c [[W^S-1, W^I], [-W^I, W^S-1]]
with eigenvalues c((W^S - 1) ± i W^I) = 0.4 ± 2.8i for the default constants: the origin is an
unstable focus (small states grow by e^{0.4 t}), and tanh saturation bounds them, so every
small initial state spirals out onto one limit cycle. Near the origin the rotation is
2π/2.8 = 2.24 s per turn; saturation slows it, and the measured limit-cycle period is
2.475 s with an amplitude of y_1 of 0.486 (`measure_period`, the same to 1e-4 s for any
dt from 1 ms to 0.1 s).
"""

from __future__ import annotations

import numpy as np

from cpgexp.cpg import period_from_zero_crossings

SELF_EXCITATION = 1.1  # W^S
MUTUAL_INHIBITION = 0.7  # W^I
TIME_CONSTANT = 4.0  # c, in 1/s


def derivative(
    states: np.ndarray,
    inputs: np.ndarray,
    self_excitation: float = SELF_EXCITATION,
    mutual_inhibition: float = MUTUAL_INHIBITION,
    time_constant: float = TIME_CONSTANT,
) -> np.ndarray:
    """dy/dt of eq. 1 for states (2, K) and inputs (K,)."""
    odd, even = states
    d_odd = -odd + np.tanh(self_excitation * odd + mutual_inhibition * even + inputs)
    d_even = -even + np.tanh(-mutual_inhibition * odd + self_excitation * even)
    return time_constant * np.stack([d_odd, d_even])


class TwoNeuronOscillators:
    """K oscillators of eq. 1, advanced by one classical Runge-Kutta step per control period.

    One RK4 step per control period (u held constant over it) keeps the integration at the
    control rate, as the learner sees it, while staying accurate: with c = 4 and 20 Hz the
    step is c dt = 0.2 of the time constant, where forward Euler would lengthen the period by
    4 % and inflate the amplitude by 19 %; RK4 matches the 1 ms solution to 1e-5 s.
    """

    def __init__(
        self,
        states: np.ndarray,
        dt: float,
        self_excitation: float = SELF_EXCITATION,
        mutual_inhibition: float = MUTUAL_INHIBITION,
        time_constant: float = TIME_CONSTANT,
    ) -> None:
        self.states = np.array(states, dtype=float)
        if self.states.ndim != 2 or self.states.shape[0] != 2:
            raise ValueError(f"states must have shape (2, K), got {self.states.shape}")
        if dt <= 0.0:
            raise ValueError(f"dt must be > 0, got {dt}")
        self.dt = float(dt)
        self.constants = (float(self_excitation), float(mutual_inhibition), float(time_constant))

    @property
    def count(self) -> int:
        return self.states.shape[1]

    def step(self, inputs: np.ndarray | float = 0.0) -> np.ndarray:
        """Advance one control period with inputs u (K,) held constant; return the new states."""
        u = np.broadcast_to(np.asarray(inputs, dtype=float), (self.count,))
        h = self.dt
        k1 = derivative(self.states, u, *self.constants)
        k2 = derivative(self.states + 0.5 * h * k1, u, *self.constants)
        k3 = derivative(self.states + 0.5 * h * k2, u, *self.constants)
        k4 = derivative(self.states + h * k3, u, *self.constants)
        self.states = self.states + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
        return self.states


def actuator_commands(states: np.ndarray) -> np.ndarray:
    """tau_i = 1 (expand / press) when y_{2i-1} > 0, else 0 (contract / release); shape (K,)."""
    return (np.asarray(states)[0] > 0.0).astype(float)


def phases(states: np.ndarray) -> np.ndarray:
    """Angle of each oscillator in its (y_{2i-1}, y_{2i}) plane, atan2(y_{2i}, y_{2i-1}).

    The paper prints arctan(y_2 / y_1); atan2 gives the same angle on the whole circle
    instead of modulo π. The state turns clockwise, so the angle decreases with time.
    """
    states = np.asarray(states)
    return np.arctan2(states[1], states[0])


def measure_period(
    dt: float = 0.05,
    duration_s: float = 200.0,
    initial_state: float = 0.01,
    self_excitation: float = SELF_EXCITATION,
    mutual_inhibition: float = MUTUAL_INHIBITION,
    time_constant: float = TIME_CONSTANT,
) -> tuple[float, float]:
    """(period in s, amplitude of y_1) of one free-running oscillator from a small state.

    Period from the mean spacing of rising zero crossings of y_1 in the second half of the
    run (after the transient), each located by linear interpolation between updates.
    """
    osc = TwoNeuronOscillators(
        np.array([[initial_state], [0.0]]), dt, self_excitation, mutual_inhibition, time_constant
    )
    steps = int(round(duration_s / dt))
    trace = np.empty(steps)
    for n in range(steps):
        trace[n] = osc.step()[0, 0]
    period, amplitude = period_from_zero_crossings(trace)
    return period * dt, amplitude
