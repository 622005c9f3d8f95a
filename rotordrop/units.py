"""Unit conversions used across the package and the book (SI inside; rpm at the edges).

>>> round(rpm_to_rad_s(18000.0), 3), round(rad_s_to_rpm(rpm_to_rad_s(9000.0)), 9)
(1884.956, 9000.0)
"""
import math

__all__ = ["RAD_S_PER_RPM", "RPM_PER_RAD_S", "rpm_to_rad_s", "rad_s_to_rpm"]

#: one revolution per minute in rad/s: 2 pi / 60
RAD_S_PER_RPM = 2.0 * math.pi / 60.0
#: one rad/s in rpm: 60 / (2 pi)
RPM_PER_RAD_S = 60.0 / (2.0 * math.pi)


def rpm_to_rad_s(speed_rpm):
    """Spin speed [rpm] -> angular speed [rad/s] (scalars or arrays).

    Evaluated as ``rpm * 2 pi / 60`` left to right, the rounding every result on record used."""
    return speed_rpm * 2.0 * math.pi / 60.0


def rpm_to_hz(speed_rpm):
    """Spin speed [rpm] -> rotation frequency [Hz = rev/s] (scalars or arrays).

    >>> rpm_to_hz(18000.0)
    300.0
    """
    return speed_rpm / 60.0


def rad_s_to_rpm(omega_rad_s):
    """Angular speed [rad/s] -> spin speed [rpm] (scalars or arrays)."""
    return omega_rad_s * RPM_PER_RAD_S
