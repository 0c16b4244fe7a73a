"""Wind-axes angles (mu, alpha, beta, chi, gamma, V) from attitude and velocity.

This is the judge's truth for mu: JSBSim has no bank-about-velocity property.
Frames: NED, body (x fwd, y right, z down); q_wxyz rotates body vectors into NED.
Wind axes: R_wn = (R_y(alpha) R_z(-beta))^T R_bn, read as 3-2-1 Euler (chi, gamma, mu)
(docs/control-law.md section 1). Every function takes single samples or stacks (N, ...).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class WindAxesAngles:
    """Scalars (0-d arrays) for one sample, shape (N,) arrays for N samples. rad, m/s."""

    mu_rad: FloatArray
    alpha_rad: FloatArray
    beta_rad: FloatArray
    chi_rad: FloatArray
    gamma_rad: FloatArray
    airspeed_mps: FloatArray


def quat_to_dcm_nb(q_wxyz: ArrayLike) -> FloatArray:
    """Body-to-NED rotation matrices R_nb, shape (..., 3, 3); q is normalised first."""
    q = np.asarray(q_wxyz, dtype=float)
    q = q / np.linalg.norm(q, axis=-1, keepdims=True)
    w, x, y, z = q[..., 0], q[..., 1], q[..., 2], q[..., 3]
    r = np.empty((*q.shape[:-1], 3, 3))
    r[..., 0, 0] = 1 - 2 * (y * y + z * z)
    r[..., 0, 1] = 2 * (x * y - w * z)
    r[..., 0, 2] = 2 * (x * z + w * y)
    r[..., 1, 0] = 2 * (x * y + w * z)
    r[..., 1, 1] = 1 - 2 * (x * x + z * z)
    r[..., 1, 2] = 2 * (y * z - w * x)
    r[..., 2, 0] = 2 * (x * z - w * y)
    r[..., 2, 1] = 2 * (y * z + w * x)
    r[..., 2, 2] = 1 - 2 * (x * x + y * y)
    return r


def euler_to_quat(phi_rad: ArrayLike, theta_rad: ArrayLike, psi_rad: ArrayLike) -> FloatArray:
    """3-2-1 Euler angles (roll, pitch, yaw) to the body-to-NED quaternion (w, x, y, z)."""
    hp, ht, hs = (np.asarray(a, dtype=float) / 2 for a in (phi_rad, theta_rad, psi_rad))
    cp, sp, ct, st, cs, ss = np.cos(hp), np.sin(hp), np.cos(ht), np.sin(ht), np.cos(hs), np.sin(hs)
    return np.stack([
        cp * ct * cs + sp * st * ss,
        sp * ct * cs - cp * st * ss,
        cp * st * cs + sp * ct * ss,
        cp * ct * ss - sp * st * cs,
    ], axis=-1)


def dcm_to_euler_321(c_from_ned: FloatArray) -> tuple[FloatArray, FloatArray, FloatArray]:
    """(roll, pitch, yaw) of a frame-from-NED matrix C = R_x(roll) R_y(pitch) R_z(yaw)."""
    yaw = np.arctan2(c_from_ned[..., 0, 1], c_from_ned[..., 0, 0])
    pitch = -np.arcsin(np.clip(c_from_ned[..., 0, 2], -1.0, 1.0))
    roll = np.arctan2(c_from_ned[..., 1, 2], c_from_ned[..., 2, 2])
    return roll, pitch, yaw


def rot_x(a: ArrayLike) -> FloatArray:
    """Passive (frame) rotation about x: components in the rotated frame."""
    a = np.asarray(a, dtype=float)
    c, s = np.cos(a), np.sin(a)
    o, z = np.ones_like(a), np.zeros_like(a)
    return np.stack([np.stack([o, z, z], -1), np.stack([z, c, s], -1), np.stack([z, -s, c], -1)], -2)


def rot_y(a: ArrayLike) -> FloatArray:
    """Passive rotation about y."""
    a = np.asarray(a, dtype=float)
    c, s = np.cos(a), np.sin(a)
    o, z = np.ones_like(a), np.zeros_like(a)
    return np.stack([np.stack([c, z, -s], -1), np.stack([z, o, z], -1), np.stack([s, z, c], -1)], -2)


def rot_z(a: ArrayLike) -> FloatArray:
    """Passive rotation about z."""
    a = np.asarray(a, dtype=float)
    c, s = np.cos(a), np.sin(a)
    o, z = np.ones_like(a), np.zeros_like(a)
    return np.stack([np.stack([c, s, z], -1), np.stack([-s, c, z], -1), np.stack([z, z, o], -1)], -2)


def wind_axes_angles(q_wxyz: ArrayLike, v_ned: ArrayLike, wind_ned: ArrayLike | None = None) -> WindAxesAngles:
    """mu, alpha, beta, chi, gamma, V from body-to-NED quaternions (N,4) or (4,) and
    ground velocities (N,3) or (3,) in m/s; wind_ned (same shapes or (3,)) is subtracted,
    so every angle is air-relative."""
    v = np.asarray(v_ned, dtype=float)
    if wind_ned is not None:
        v = v - np.asarray(wind_ned, dtype=float)
    r_bn = np.swapaxes(quat_to_dcm_nb(q_wxyz), -1, -2)
    v_body = np.einsum("...ij,...j->...i", r_bn, v)
    u, vb, w = v_body[..., 0], v_body[..., 1], v_body[..., 2]
    airspeed = np.linalg.norm(v_body, axis=-1)
    alpha = np.arctan2(w, u)
    beta = np.arcsin(np.clip(vb / np.where(airspeed > 0, airspeed, 1.0), -1.0, 1.0))
    r_bw = np.einsum("...ij,...jk->...ik", rot_y(alpha), rot_z(-beta))
    r_wn = np.einsum("...ji,...jk->...ik", r_bw, r_bn)
    mu, gamma, chi = dcm_to_euler_321(r_wn)
    return WindAxesAngles(mu_rad=mu, alpha_rad=alpha, beta_rad=beta, chi_rad=chi,
                          gamma_rad=gamma, airspeed_mps=airspeed)


def body_euler_from_wind_axes(mu_rad: ArrayLike, alpha_rad: ArrayLike, beta_rad: ArrayLike,
                              chi_rad: ArrayLike, gamma_rad: ArrayLike) -> tuple[FloatArray, FloatArray, FloatArray]:
    """The body attitude (roll, pitch, yaw) that has these wind-axes angles: R_bn = R_y(a) R_z(-b) R_wn."""
    r_wn = np.einsum("...ij,...jk,...kl->...il", rot_x(mu_rad), rot_y(gamma_rad), rot_z(chi_rad))
    r_bn = np.einsum("...ij,...jk,...kl->...il", rot_y(alpha_rad), rot_z(-np.asarray(beta_rad, dtype=float)), r_wn)
    return dcm_to_euler_321(r_bn)
