"""Car-following: how the world slows the car behind the vehicle in its path, in every backend
with traffic (the ``car_following`` rule of SUMO's and highway-env's worlds; the agent only
steers, as on sand, where the obstacle slows it).

The leader is found by geometry, not by a simulator's lane graph: the nearest footprint in the
strip ahead of the car (:func:`path_leader`), whatever lane, junction or direction it is on, so
the rule means the same in SUMO (whose ``getLeader`` follows a vehicle's route, which the car,
placed pose by pose, does not have) and in highway-env. The speed the leader allows comes from a
car-following model: SUMO's own (Krauss, through libsumo, in SUMO) or the Intelligent Driver
Model (:func:`idm_speed`, anywhere).
"""

from __future__ import annotations

import math

import numpy as np

#: how far ahead of the car (metres, from its front bumper) ``car_following`` looks for a
#: leader: more than the 40 m in which the car stops from 15 m/s under SUMO's Krauss model
LEADER_RANGE_M = 50.0
#: how much wider than the car (metres, each side) its path is: a vehicle that close beside
#: the path is one a 20-degree turn drives into
LEADER_MARGIN_M = 0.5
#: the Intelligent Driver Model of ``car_following = "idm"``: maximum acceleration and
#: comfortable deceleration (m/s^2), jam distance (m), time headway (s), exponent
IDM = {"accel": 1.5, "decel": 2.0, "jam_gap_m": 2.0, "headway_s": 1.5, "delta": 4.0}
#: the slowest the car drives behind a leader, cells/tick: its velocity keeps its direction
#: (the heading input is measured from it)
CREEP_SPEED = 1e-3


def path_leader(x: float, y: float, heading: float, car_half: tuple[float, float],
                margin: float, reach: float, centres: np.ndarray, half: tuple,
                speeds: np.ndarray, sweep: float = 0.0) -> tuple[float, float] | None:
    """The nearest footprint in the car's path: ``(gap, speed)`` or None if none lies there.

    The path is the strip ahead of the car (centre ``x, y``, ``heading`` in radians, half
    length and width ``car_half``), as wide as the car plus ``margin`` each side, from its front
    bumper ``reach`` cells on. A footprint (rows ``centres`` of x, y, heading; half length and
    width ``half``, numbers or arrays of one per row; ``speeds`` along their headings), swept
    ahead of itself by ``sweep`` ticks at its speed where it crosses the car's heading (30 to
    150 degrees: where it will be, so a vehicle about to cross the path is in it), lies in the
    path where its extent across the car's heading meets the strip and its extent along it
    reaches past the front bumper. ``gap``: from the front bumper to the footprint's nearest
    extent (0 if they overlap); ``speed``: the leader's speed along the car's heading, 0 if it
    comes towards the car. All in cells and cells per tick."""
    if not len(centres):
        return None
    cos_h, sin_h = math.cos(heading), math.sin(heading)
    turn = centres[:, 2] - heading
    # the swept footprint (centre this far on, half as much longer) of vehicles that cross the
    # car's heading (30 to 150 degrees): one that drives along or against it stays in its lane
    crossing = np.abs(np.sin(turn)) > 0.5
    swept = np.where(crossing, speeds * sweep / 2.0, 0.0)
    dx = centres[:, 0] + swept * np.cos(centres[:, 2]) - x
    dy = centres[:, 1] + swept * np.sin(centres[:, 2]) - y
    along, across = dx * cos_h + dy * sin_h, dy * cos_h - dx * sin_h
    cos_t, sin_t = np.abs(np.cos(turn)), np.abs(np.sin(turn))
    half_length = half[0] + swept
    extent_along = cos_t * half_length + sin_t * half[1]
    extent_across = sin_t * half_length + cos_t * half[1]
    gaps = along - extent_along - car_half[0]
    in_path = ((np.abs(across) < extent_across + car_half[1] + margin)
               & (along + extent_along > car_half[0]) & (gaps < reach))
    if not in_path.any():
        return None
    nearest = np.flatnonzero(in_path)[np.argmin(gaps[in_path])]
    return max(float(gaps[nearest]), 0.0), max(float(speeds[nearest] * np.cos(turn[nearest])),
                                               0.0)


def followed_speed(speed: float, allowed: float | None, now: float, gain: float) -> float:
    """The car's next speed under ``car_following`` (cells/tick): the world's ``speed`` (the
    road's), no faster than the leader ``allowed`` (None: no leader) nor than the car's speed
    ``now`` plus ``gain``, what the model's acceleration adds in a tick (else a car that turned
    its leader out of its path for a tick would leap at it: Krauss's min(v + a dt, ...)), and
    at least :data:`CREEP_SPEED`."""
    if allowed is not None:
        speed = min(speed, allowed)
    return max(min(speed, now + gain), CREEP_SPEED)


def idm_speed(speed: float, desired: float, gap: float, leader_speed: float,
              dt: float) -> float:
    """The Intelligent Driver Model's speed after ``dt`` seconds (m/s, at least 0) for a car at
    ``speed`` that wants ``desired``, ``gap`` metres behind a leader at ``leader_speed``."""
    p = IDM
    wanted = p["jam_gap_m"] + max(0.0, speed * p["headway_s"] + speed * (speed - leader_speed)
                                  / (2.0 * math.sqrt(p["accel"] * p["decel"])))
    accel = p["accel"] * (1.0 - (speed / desired) ** p["delta"]
                          - (wanted / max(gap, 1e-3)) ** 2)
    return max(0.0, speed + accel * dt)
