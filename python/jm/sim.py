"""The memo's spring-mass model, simulated exactly (jm::sim): a plant of
period P (or frequency) and damping (zeta, or the memo's log decrement
Q_d), the response of a trajectory (plain, Posicast or shaped with
jm.Move(shaper=...)), and the ringing figures."""

from ._native import Plant, residuals, respond

__all__ = ["Plant", "residuals", "respond"]
