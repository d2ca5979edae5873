"""A measured barrier test, processed: pulse, velocity, crush, force, and the coefficients it gives.

From an :class:`~crashmodel.nhtsa.NHTSATest` of a car into a rigid load-cell
barrier, :func:`barrier_test_history` filters the car's accelerometers and
the barrier's load cells (SAE J211-1, :func:`~crashmodel.filters.cfc_filter`),
integrates the acceleration from the impact speed to the velocity and the
dynamic crush, and sums the load cells to the barrier force.  From the history:

- :func:`stiffness_from_test`: K of ``F = K delta`` by least squares over the
  loading phase (:func:`~crashmodel.fitting.fit_stiffness`) and by the
  energy balance ``m v**2 / 2 = K delta_m**2 / 2`` of eq. (3);
- :func:`fit_unloading_conventions`: the note's model, SMAC's reading and
  McHenry's line, each fitted to the measured restitution (eqs. 18, 21, 23);
- :func:`unloading_comparison`: those fits and the measurement side by side.

:func:`crash_coefficients_from_test` is the one-test method of CRASH3 for A,
B and G from a static crush profile, with ``b0`` either the conventional
8 km/h or the measured rebound speed (the note's reading, eqs. 8 and 19).
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np
import pandas as pd
from numpy.typing import ArrayLike

from . import _validation as v
from . import paper
from ._kernels import trapezoid
from .filters import cfc_filter
from .fitting import StiffnessFit, fit_stiffness
from .linear_model import LinearCrushModel, stiffness_from_crush
from .nhtsa import NHTSATest, NHTSAVehicle
from .restitution import (
    CONVENTIONS,
    restitution_from_crush,
    returned_energy,
    smac_c_from_restitution,
)
from .tables import table2
from .units import KMH_PER_MS

__all__ = [
    "CONVENTIONAL_B0_KMH",
    "CONVENTIONAL_B0",
    "REAR_SEAT_LOCATIONS",
    "BarrierTestHistory",
    "MeasuredStiffness",
    "OneTestCoefficients",
    "barrier_test_history",
    "stiffness_from_test",
    "fit_unloading_conventions",
    "unloading_comparison",
    "average_crush",
    "crash_coefficients_from_test",
    "table2_classes_for_wheelbase",
    "residual_crush_comparison",
    "rebound_comparison",
    "one_test_comparison",
]

#: The conventional no-damage speed b0 of the one-test method [km/h] (not the note's v0).
CONVENTIONAL_B0_KMH = 8.0
#: The same in m/s.
CONVENTIONAL_B0 = CONVENTIONAL_B0_KMH / KMH_PER_MS

#: NHTSA location codes of the rear-seat cross-member accelerometers (left, right).
REAR_SEAT_LOCATIONS = ("FLLR", "FLRR")

_NO_DATA_MARKS = ("no valid data", "not installed")


@dataclass(frozen=True, eq=False)
class BarrierTestHistory:
    """The processed time history of a barrier test, from first contact on.

    Arrays have shape (n,), one sample per time step; forces are positive in
    compression.

    Attributes
    ----------
    time : ndarray
        Time from first contact [s].
    acceleration : ndarray
        Mean of the named accelerometers, filtered, along the car's x axis
        (forward) [m/s²]; negative while the barrier pushes the car back.
    velocity : ndarray
        ``v + integral of acceleration`` from the impact speed [m/s];
        negative once the car rebounds.
    crush : ndarray
        Dynamic crush, the integral of velocity [m].
    barrier_force : ndarray
        Sum of the barrier's load-cell Fx channels, filtered, sign turned so
        that compression is positive (NHTSA records it negative) [N].
    inertial_force : ndarray
        ``-m a``, the force the car's deceleration implies, positive in
        compression like ``barrier_force`` [N].
    mass, impact_speed : float
        Test mass [kg] and impact speed [m/s] of the EV5.
    cfc : int
        The filter's channel frequency class.
    maximal_crush, maximal_crush_time : float
        Largest dynamic crush [m] and when [s].
    rebound_speed : float
        ``-min(velocity)`` after maximal crush [m/s], zero if the car never
        moves back.
    separation_time : float
        When the velocity is at that minimum [s]: the car leaves the barrier.
    restitution : float
        ``rebound_speed / impact_speed`` [-].
    accelerometers, load_cells : tuple of int
        Channel numbers used.
    channels_without_data : pandas.DataFrame
        Channels asked for or belonging to the barrier's Fx set that the EV5
        marks as without valid data, left out of the sums (rows of
        ``test.channels``).
    """

    time: np.ndarray
    acceleration: np.ndarray
    velocity: np.ndarray
    crush: np.ndarray
    barrier_force: np.ndarray
    inertial_force: np.ndarray
    mass: float
    impact_speed: float
    cfc: int
    maximal_crush: float
    maximal_crush_time: float
    rebound_speed: float
    separation_time: float
    restitution: float
    accelerometers: tuple[int, ...]
    load_cells: tuple[int, ...]
    channels_without_data: pd.DataFrame

    @property
    def maximal_index(self) -> int:
        """Index of the sample of maximal crush."""
        return int(np.argmax(self.crush))

    @property
    def separation_index(self) -> int:
        """Index of the sample of separation."""
        return int(np.searchsorted(self.time, self.separation_time))

    @property
    def crush_at_separation(self) -> float:
        """The dynamic crush [m] when the car leaves the barrier, its dynamic residual crush."""
        return float(self.crush[self.separation_index])

    @property
    def recovered_crush(self) -> float:
        """The crush given back while in contact, ``maximal_crush - crush_at_separation`` [m]."""
        return self.maximal_crush - self.crush_at_separation

    def recovered_crush_at_force(self, force: float) -> float:
        """Crush given back when the barrier force first falls to ``force`` after maximal crush [m].

        Parameters
        ----------
        force : float
            A force level [N], zero or positive.

        Raises
        ------
        ValueError
            If ``force`` is not one number in the declared domain of forces, or
            the barrier force stays above ``force`` until the record ends.
        """
        force = v.scalar(
            v.nonnegative(force, "force", "N", domain="force"),
            "force",
            "recovered_crush_at_force takes one force level",
        )
        peak = self.maximal_index
        below = np.flatnonzero(self.barrier_force[peak:] <= force)
        if below.size == 0:
            raise ValueError(f"the barrier force stays above {force!r} N after maximal crush")
        return self.maximal_crush - float(self.crush[peak + below[0]])

    @property
    def impact_energy(self) -> float:
        """``m v**2 / 2`` [J], the energy the crush absorbs (eq. 1)."""
        return 0.5 * self.mass * self.impact_speed**2

    @property
    def rebound_energy(self) -> float:
        """``m u**2 / 2`` [J], the energy given back to the car (eqs. 22, 24)."""
        return 0.5 * self.mass * self.rebound_speed**2

    @property
    def absorbed_energy(self) -> float:
        """Work of the barrier force over loading, ``integral of F d delta`` to maximal crush [J]."""
        end = self.maximal_index + 1
        return trapezoid(self.barrier_force[:end], self.crush[:end])

    @property
    def returned_energy(self) -> float:
        """Work of the barrier force over unloading, from maximal crush to separation [J]."""
        span = slice(self.maximal_index, self.separation_index + 1)
        return -trapezoid(self.barrier_force[span], self.crush[span])


def _without_data(test: NHTSATest, positions: list[int]) -> list[bool]:
    """Whether the description or comment of each row (by position) of the test's channel
    table marks the channel without valid data."""
    descriptions = test._column("description")
    text = [str(descriptions[k]) for k in positions]
    if "comment" in test.channels.columns:
        comments = test._column("comment")
        text = [f"{t} {comments[k]}" for t, k in zip(text, positions)]
    return [any(mark in t.lower() for mark in _NO_DATA_MARKS) for t in text]


def _positions(test: NHTSATest, **wanted: object) -> list[int]:
    """Positions of the rows of the test's channel table whose columns hold the values
    given (a tuple: any of them), the columns looked at in the order given: each only in
    the rows the ones before it kept."""
    rows: Sequence[int] = range(len(test.channels))
    for name, value in wanted.items():
        choices = value if isinstance(value, tuple) else (value,)
        values = test._column(name)
        try:
            rows = [k for k in rows if values[k] in choices]
        except TypeError:  # a missing value (pandas.NA) whose == has no truth value
            rows = [k for k in rows if _one_of(values[k], choices)]
    return list(rows)


def _one_of(value: object, choices: tuple) -> bool:
    """Whether ``value`` is one of ``choices``; a missing value (None, NaN, pandas.NA,
    whose ``==`` has no truth value) is none of them, as a pandas mask would have it."""
    try:
        return value in choices
    except TypeError:
        return False


def _check_accelerometers(test: NHTSATest, numbers: list[int], vehicle: int) -> None:
    """Each named channel is an accelerometer (sensor AC) of the vehicle, named once."""
    repeated = sorted({n for n in numbers if numbers.count(n) > 1})
    if repeated:
        raise ValueError(
            f"accelerometers: channel {repeated[0]} is named twice in {numbers}: each "
            f"accelerometer counts once in the mean"
        )
    for row in test._rows(numbers, "accelerometers"):  # unknown or missing channels raise
        if row["sensor"] != "AC" or row["vehicle"] != vehicle:
            raise ValueError(
                f"accelerometers: channel {row['number']} ({row['description']}, "
                f"{test.ev5_name} line {row['ev5_line']}) is sensor {row['sensor']!r} of "
                f"vehicle {row['vehicle']}, not an accelerometer (sensor 'AC') of vehicle "
                f"{vehicle}"
            )


def _default_accelerometers(test: NHTSATest, vehicle: int) -> list[int]:
    c = test.channels
    picked = _positions(test, vehicle=vehicle, sensor="AC", axis="XG", location=REAR_SEAT_LOCATIONS)
    if not picked:
        raise ValueError(
            f"{test.ev5_name} lists no rear-seat cross-member X accelerometer of vehicle {vehicle} "
            f"(sensor AC, axis XG, location {' or '.join(REAR_SEAT_LOCATIONS)}): name the "
            f"accelerometers to use"
        )
    return [int(c["number"].iat[k]) for k in picked]


def _sample_rate(time: np.ndarray, source: str) -> float:
    if time.size < 2:
        raise ValueError(f"{source}: a channel needs at least 2 samples, got {time.size}")
    step = (time[-1] - time[0]) / (time.size - 1)
    if not step > 0 or np.max(np.abs(np.diff(time) - step)) > 1e-3 * step:
        raise ValueError(f"{source}: the time samples must be equally spaced and increasing")
    return 1.0 / step


def _history(history: BarrierTestHistory) -> BarrierTestHistory:
    return v.instance(history, "history", BarrierTestHistory, "from barrier_test_history")


def _nhtsa_vehicle(vehicle: NHTSAVehicle) -> NHTSAVehicle:
    return v.instance(vehicle, "vehicle", NHTSAVehicle, "from NHTSATest.vehicle")


def barrier_test_history(
    test: NHTSATest,
    accelerometers: int | Sequence[int] | None = None,
    cfc: int = 60,
    vehicle: int = 1,
) -> BarrierTestHistory:
    """Filter, integrate and sum a barrier test's channels.

    Parameters
    ----------
    test : NHTSATest
        A test of a car into a load-cell barrier (:func:`~crashmodel.read_nhtsa_test`).
    accelerometers : sequence of int, optional
        Channel numbers of the car's x accelerometers to average.  Default:
        the rear-seat cross-member X accelerometers (:data:`REAR_SEAT_LOCATIONS`).
    cfc : {60, 180, 600, 1000}
        Channel frequency class for every channel (SAE J211-1).
    vehicle : int
        The vehicle number whose mass and impact speed the EV5 gives.

    Returns
    -------
    BarrierTestHistory
        From the first sample at or after time zero (first contact).

    Raises
    ------
    TypeError
        If ``test`` is not an :class:`~crashmodel.NHTSATest`, ``vehicle`` not an
        integer or ``accelerometers`` not a sequence of integers (each message
        names the parameter).
    ValueError
        If the test lists no barrier load-cell Fx channels (vehicle 0, sensor
        LC, axis XG, units NWT), if a named accelerometer is not an
        accelerometer (sensor AC) of the vehicle or is named twice, if every
        named accelerometer is marked without data, if the vehicle's impact
        speed is 0, or as :meth:`~crashmodel.NHTSATest.signals` when a
        listed channel's file is missing or unreadable.

    Notes
    -----
    The filter is linear, so the barrier force is filtered once, after the
    load cells are summed.  Channels the EV5 marks "No valid data" or "Not
    installed" (in the description or the comment) are left out and listed in
    ``channels_without_data``.
    """
    v.instance(test, "test", NHTSATest, "from read_nhtsa_test")
    vehicle = v.integer(vehicle, "vehicle", 0)
    car = test.vehicle(vehicle)
    c = test.channels
    if accelerometers is None:
        accelerometers = _default_accelerometers(test, vehicle)
    elif isinstance(accelerometers, (int, np.integer)) and not isinstance(accelerometers, bool):
        accelerometers = [accelerometers]
    accelerometers = v.integers(accelerometers, "accelerometers", 0, "channel")
    accelerometer_rows = _positions(test, number=tuple(accelerometers))
    _check_accelerometers(test, accelerometers, vehicle)
    if not car.impact_speed > 0.0:
        raise ValueError(
            f"test {test.number}: vehicle {vehicle}'s impact speed VEHSPD in {test.ev5_name} is "
            f"{car.impact_speed!r} m/s: a barrier test needs a car that moves (a vehicle at rest "
            f"is the struck car of a vehicle-to-vehicle test)"
        )
    cells = _positions(test, axis="XG", vehicle=0, sensor="LC", units="NWT")  # fewest first
    if not cells:
        raise ValueError(
            f"{test.ev5_name} lists no barrier load-cell Fx channels (INSTRUMENTATION records "
            f"with vehicle 0, sensor LC, axis XG, units NWT): test {test.number} "
            f"({test.configuration}) cannot give a barrier force"
        )
    cells_flagged = _without_data(test, cells)
    accelerometers_flagged = _without_data(test, accelerometer_rows)
    numbers = test._column("number")
    used_accelerometers = [
        int(numbers[k]) for k, out in zip(accelerometer_rows, accelerometers_flagged) if not out
    ]
    if not used_accelerometers:
        named = ", ".join(map(str, accelerometers))
        raise ValueError(
            f"accelerometers: every accelerometer named ({named}) is "
            f"marked without valid data in {test.ev5_name}"
        )
    used_cells = [int(numbers[k]) for k, out in zip(cells, cells_flagged) if not out]
    time, values, _ = test.signals(used_accelerometers + used_cells)
    rate = _sample_rate(time, test.ev5_name)
    count = len(used_accelerometers)
    acceleration = cfc_filter(values[:count].mean(axis=0), rate, cfc)
    barrier_force = -cfc_filter(values[count:].sum(axis=0), rate, cfc)

    contact = time >= 0.0
    if np.count_nonzero(contact) < 2:
        raise ValueError(
            f"test {test.number}: the record has fewer than 2 samples from first "
            f"contact (time 0) on"
        )
    time, acceleration, barrier_force = time[contact], acceleration[contact], barrier_force[contact]
    from scipy.integrate import cumulative_trapezoid  # see crashmodel/__init__.py

    velocity = car.impact_speed + cumulative_trapezoid(acceleration, time, initial=0.0)
    crush = cumulative_trapezoid(velocity, time, initial=0.0)
    peak = int(np.argmax(crush))
    if peak == crush.size - 1:
        raise ValueError(
            f"test {test.number}: the record ends before the car stops "
            f"(the crush still grows at {float(time[-1])!r} s)"
        )
    lowest = peak + int(np.argmin(velocity[peak:]))
    rebound = max(0.0, -float(velocity[lowest]))
    flagged = c.iloc[
        [k for k, out in zip(accelerometer_rows, accelerometers_flagged) if out]
        + [k for k, out in zip(cells, cells_flagged) if out]
    ]
    return BarrierTestHistory(
        time=time,
        acceleration=acceleration,
        velocity=velocity,
        crush=crush,
        barrier_force=barrier_force,
        inertial_force=-car.mass * acceleration,
        mass=car.mass,
        impact_speed=car.impact_speed,
        cfc=int(cfc),
        maximal_crush=float(crush[peak]),
        maximal_crush_time=float(time[peak]),
        rebound_speed=rebound,
        separation_time=float(time[lowest]),
        restitution=rebound / car.impact_speed,
        accelerometers=tuple(used_accelerometers),
        load_cells=tuple(used_cells),
        channels_without_data=flagged.reset_index(drop=True),
    )


class MeasuredStiffness(NamedTuple):
    """K of ``F = K delta`` from a measured barrier test, three ways.

    Attributes
    ----------
    regression : StiffnessFit
        Least squares through the origin of barrier force on crush over the
        loading phase (as the note's Table 1).
    inertial_regression : StiffnessFit
        The same with the inertial force ``-m a`` instead of the load cells.
    energy : float
        ``K = m v**2 / delta_m**2`` [N/m], eq. (3): the stiffness whose
        triangle absorbs the impact energy at the measured maximal crush.
    """

    regression: StiffnessFit
    inertial_regression: StiffnessFit
    energy: float


def stiffness_from_test(history: BarrierTestHistory) -> MeasuredStiffness:
    """Stiffness of a measured barrier test by regression and by energy, eq. (3).

    Parameters
    ----------
    history : BarrierTestHistory

    Returns
    -------
    MeasuredStiffness
    """
    _history(history)
    return MeasuredStiffness(
        fit_stiffness(history.crush, history.barrier_force),
        fit_stiffness(history.crush, history.inertial_force),
        float(stiffness_from_crush(history.mass, history.impact_speed, history.maximal_crush)),
    )


def _recovered_fraction(restitution: float | np.ndarray, convention: str) -> float | np.ndarray:
    """c = delta0/delta_m that gives the restitution e under a convention.

    Present model c = e (eq. 15); SMAC's reading c = 1 - sqrt(1 - e**2)
    (eq. 21, inverse of eq. 23); McHenry's line c = e**2.
    """
    if convention == "present":
        return restitution
    if convention == "smac":
        return smac_c_from_restitution(restitution)
    return restitution**2


def fit_unloading_conventions(
    history: BarrierTestHistory, stiffness: ArrayLike
) -> dict[str, LinearCrushModel]:
    """The linear model under each unloading convention, fitted to the measured restitution.

    Each model keeps the test's mass and the given stiffness K; its limit
    speed v0 is chosen so that its coefficient of restitution at the impact
    speed equals the measured one: ``v0 = c v`` with ``c = e`` for the
    present model (eq. 18), ``c = 1 - sqrt(1 - e**2)`` for SMAC's reading
    (eqs. 21, 23) and ``c = e**2`` for McHenry's line.

    Parameters
    ----------
    history : BarrierTestHistory
        Must show a rebound (``restitution > 0``).
    stiffness : float
        K [N/m]; the energy stiffness of :func:`stiffness_from_test` makes each
        model reach the measured maximal crush.

    Returns
    -------
    dict
        Convention name -> :class:`~crashmodel.LinearCrushModel`; draw each
        with ``model.force_crush_path(history.impact_speed, convention=name)``.
    """
    _history(history)
    stiffness = v.positive(stiffness, "stiffness", "N/m")
    restitution = v.positive(history.restitution, "restitution of the test", "")
    return {
        name: LinearCrushModel(
            history.mass, stiffness, _recovered_fraction(restitution, name) * history.impact_speed
        )
        for name in CONVENTIONS
    }


def unloading_comparison(history: BarrierTestHistory, stiffness: float) -> pd.DataFrame:
    """The three unloading conventions beside the measurement, two ways.

    Parameters
    ----------
    history : BarrierTestHistory
    stiffness : float
        K [N/m] of the models (see :func:`fit_unloading_conventions`).

    Returns
    -------
    pandas.DataFrame
        Index ``measured``, ``present``, ``smac``, ``mchenry``; SI columns:

        - ``limit_speed_m_per_s``: v0 of the fitted model; measured: the rebound speed (eq. 19);
        - ``recovered_crush_m``: crush given back in unloading, ``delta_m - delta_r``
          of the fitted model; measured: maximal crush minus crush at separation;
        - ``unloading_start_force_N``: force at the start of the model's unloading
          path (``K delta0`` for the present model, ``K delta_m`` otherwise);
          measured: the barrier force at maximal crush;
        - ``returned_energy_J``: energy each convention returns with the
          *measured* maximal crush and crush at separation (eqs. 22, 24);
          measured: ``m u**2 / 2``;
        - ``restitution``: the e that implies, ``sqrt(E0 / Em)``; measured: ``u / v``.
    """
    _history(history)
    models = fit_unloading_conventions(history, stiffness)
    maximal, residual = history.maximal_crush, history.crush_at_separation
    rows: dict[str, tuple[float | np.ndarray, ...]] = {
        "measured": (
            history.rebound_speed,
            history.recovered_crush,
            float(history.barrier_force[history.maximal_index]),
            history.rebound_energy,
            history.restitution,
        )
    }
    for name, model in models.items():
        model_maximal = model.maximal_crush(history.impact_speed)
        recovered = model_maximal - model.residual_crush(history.impact_speed)
        start = model.stiffness * (recovered if name == "present" else model_maximal)
        rows[name] = (
            model.limit_speed,
            recovered,
            start,
            returned_energy(model.stiffness, maximal, residual, name),
            restitution_from_crush(maximal, residual, name),
        )
    columns = [
        "limit_speed_m_per_s",
        "recovered_crush_m",
        "unloading_start_force_N",
        "returned_energy_J",
        "restitution",
    ]
    return pd.DataFrame.from_dict(rows, orient="index", columns=columns)


class OneTestCoefficients(NamedTuple):
    """CRASH coefficients from one barrier test.

    Attributes
    ----------
    A : float or ndarray
        [N/m], per unit damage width.
    B : float or ndarray
        [N/m²], per unit damage width.
    G : float or ndarray
        ``A**2 / (2 B)`` [N] (J/m): energy per unit width absorbed without residual crush.
    b0 : float or ndarray
        Speed without residual crush [m/s].
    b1 : float or ndarray
        ``(v - b0) / C_avg`` [1/s].
    average_crush : float or ndarray
        C_avg of the profile [m].
    """

    A: float | np.ndarray
    B: float | np.ndarray
    G: float | np.ndarray
    b0: float | np.ndarray
    b1: float | np.ndarray
    average_crush: float | np.ndarray


def _profile(crush: ArrayLike) -> np.ndarray:
    crush = v.nonnegative(crush, "crush", "m", domain="crush")
    if isinstance(crush, float) or crush.shape[-1] < 2:
        raise ValueError(
            "crush must be a profile of at least 2 equally spaced depths along its last axis [m]"
        )
    return crush


def average_crush(crush: ArrayLike) -> float | np.ndarray:
    """Average depth of an equally spaced crush profile by the trapezoid rule.

    ``C_avg = (C1/2 + C2 + ... + C(n-1) + Cn/2) / (n - 1)``.

    Parameters
    ----------
    crush : array_like, shape (..., n)
        Crush depths C1..Cn [m], n >= 2, equally spaced over the damage width.

    Returns
    -------
    float or ndarray, shape (...)
        C_avg [m].
    """
    crush = _profile(crush)
    interior = crush[..., 1:-1].sum(axis=-1)
    mean = (0.5 * (crush[..., 0] + crush[..., -1]) + interior) / (crush.shape[-1] - 1)
    return float(mean) if crush.ndim == 1 else mean


def crash_coefficients_from_test(
    mass: ArrayLike,
    impact_speed: ArrayLike,
    crush: ArrayLike,
    damage_width: ArrayLike,
    b0: ArrayLike = CONVENTIONAL_B0,
) -> OneTestCoefficients:
    """A, B and G from one barrier test: the one-test method.

    ``b1 = (v - b0) / C_avg``, ``A = m b0 b1 / L``, ``B = m b1**2 / L``,
    ``G = A**2 / (2B)``: the line ``v = b0 + b1 C`` (eq. 7) through the
    test and the chosen intercept, read as the note's eqs. (8) and (12) per
    unit damage width L.

    Parameters
    ----------
    mass : float or array_like
        Test mass m [kg].
    impact_speed : float or array_like
        Barrier impact speed v [m/s], above b0.
    crush : array_like, shape (..., n)
        Static crush profile C1..Cn [m], equally spaced over the damage width
        (NHTSA's DPD1-DPD6); one profile per test along the last axis.
    damage_width : float or array_like
        L [m] (NHTSA's LENCNT for a frontal test).
    b0 : float or array_like
        Speed below which no residual crush remains [m/s].  Default the
        conventional 8 km/h (:data:`CONVENTIONAL_B0`); the note reads b0 as
        its limit speed v0, which by eq. (19) is the measured rebound speed.

    Returns
    -------
    OneTestCoefficients
        Floats for one test, arrays of the broadcast shape of the tests otherwise.
    """
    mass = v.positive(mass, "mass", "kg", domain="mass")
    impact_speed = v.positive(impact_speed, "impact_speed", "m/s", domain="positive speed")
    damage_width = v.positive(damage_width, "damage_width", "m", domain="width")
    b0 = v.nonnegative(b0, "b0", "m/s", domain="speed")
    mean = average_crush(crush)
    v.broadcast(
        mass=mass, impact_speed=impact_speed, average_crush=mean, damage_width=damage_width, b0=b0
    )
    v.positive(mean, "average crush of the profile", "m", domain="positive crush")
    slow = np.asarray(impact_speed <= b0)
    if np.any(slow):
        s, limit = v.first_where(slow, impact_speed, b0)
        raise ValueError(f"impact_speed must exceed b0, got {s!r} m/s <= {limit!r} m/s")
    b1 = (impact_speed - b0) / mean
    A = mass * b0 * b1 / damage_width
    B = mass * b1 * b1 / damage_width
    inputs = (mass, impact_speed, mean, damage_width, b0)
    shape = np.broadcast_shapes(*map(np.shape, inputs))

    def out(value: float | np.ndarray) -> float | np.ndarray:
        return v.output(value, *inputs) if shape == () else np.broadcast_to(value, shape).copy()

    return OneTestCoefficients(out(A), out(B), out(A * A / (2.0 * B)), out(b0), out(b1), out(mean))


def table2_classes_for_wheelbase(wheelbase: float) -> pd.DataFrame:
    """The rows of the note's Table 2 whose wheelbase range holds a wheelbase.

    Parameters
    ----------
    wheelbase : float
        [m].

    Returns
    -------
    pandas.DataFrame
        Rows of :func:`~crashmodel.table2` with ``wheelbase_from_m <= wheelbase <=
        wheelbase_to_m`` (classes 1-5 tile the wheelbase axis; class 6 overlaps them).
    """
    checked = v.positive(wheelbase, "wheelbase", "m")
    if not isinstance(checked, float):
        raise TypeError("wheelbase must be a single number [m]")
    wheelbase = checked
    table = table2()
    holds = (table["wheelbase_from_m"] <= wheelbase) & (wheelbase <= table["wheelbase_to_m"])
    return table[holds].reset_index(drop=True)


def _table2_cars(wheelbase: float) -> Iterator[tuple[int, pd.Series, LinearCrushModel]]:
    """(class, row, LinearCrushModel) of each Table 2 class of a wheelbase, from its inputs (eq. 12)."""
    for _, row in table2_classes_for_wheelbase(wheelbase).iterrows():
        car = LinearCrushModel.from_crash_coefficients(
            row["mass_kg"], row["A_N_per_m"], row["B_N_per_m2"], row["width_m"]
        )
        yield int(row["class"]), row, car


def residual_crush_comparison(history: BarrierTestHistory, vehicle: NHTSAVehicle) -> pd.Series:
    """Dynamic crush from the accelerometers beside the static crush the EV5 reports [m].

    Parameters
    ----------
    history : BarrierTestHistory
    vehicle : NHTSAVehicle
        The car of the test (its crush profile DPD1-DPD6 and CRHDST).

    Returns
    -------
    pandas.Series
        ``maximal_dynamic_crush`` (integrated, delta_m), ``crush_at_separation``
        (the dynamic residual crush), ``present_model_residual_crush`` (the
        note's ``delta_r = delta_m - delta0`` with ``delta0 = e delta_m``,
        eqs. 4 and 15, e the measured restitution), ``static_maximal_crush``
        (CRHDST) and ``static_average_crush`` (the profile's trapezoid
        average, :func:`average_crush`), all in m.
    """
    _history(history)
    _nhtsa_vehicle(vehicle)
    return pd.Series(
        {
            "maximal_dynamic_crush": history.maximal_crush,
            "crush_at_separation": history.crush_at_separation,
            "present_model_residual_crush": history.maximal_crush * (1.0 - history.restitution),
            "static_maximal_crush": vehicle.max_crush,
            "static_average_crush": average_crush(vehicle.crush_profile),
        },
        name="crush_m",
    )


def rebound_comparison(history: BarrierTestHistory, vehicle: NHTSAVehicle) -> pd.Series:
    """The measured rebound speed beside the limit speeds the note and CRASH use [m/s].

    Parameters
    ----------
    history : BarrierTestHistory
    vehicle : NHTSAVehicle
        The car of the test (its wheelbase picks the Table 2 classes).

    Returns
    -------
    pandas.Series
        ``measured_rebound`` (eq. 19 reads it as v0), ``note_regression_v0``
        (the note's Figure 4 regression, :data:`~crashmodel.paper.PAPER_LIMIT_SPEED_KMH`),
        ``note_bmw_rebound`` (:data:`~crashmodel.paper.BMW_REBOUND_KMH`),
        ``conventional_b0`` (:data:`CONVENTIONAL_B0`) and ``table2_class_N_v0``
        for each Table 2 class of the car's wheelbase (``sqrt(K/m) A/B`` of
        the class, eq. 12), all in m/s.
    """
    _history(history)
    _nhtsa_vehicle(vehicle)
    speeds: dict[str, float | np.ndarray] = {
        "measured_rebound": history.rebound_speed,
        "note_regression_v0": paper.PAPER_LIMIT_SPEED_KMH / KMH_PER_MS,
        "note_bmw_rebound": paper.BMW_REBOUND_KMH / KMH_PER_MS,
        "conventional_b0": CONVENTIONAL_B0,
    }
    for number, _, car in _table2_cars(vehicle.wheelbase):
        speeds[f"table2_class_{number}_v0"] = car.limit_speed
    return pd.Series(speeds, name="speed_m_per_s")


def one_test_comparison(history: BarrierTestHistory, vehicle: NHTSAVehicle) -> pd.DataFrame:
    """A, B and G of the test by the one-test method, both b0 choices, beside Table 2.

    Parameters
    ----------
    history : BarrierTestHistory
    vehicle : NHTSAVehicle
        The car of the test: mass, impact speed, crush profile and damage
        length LENCNT (the damage width L).

    Returns
    -------
    pandas.DataFrame
        Rows ``b0 = 8 km/h`` (:data:`CONVENTIONAL_B0`), ``b0 = rebound speed``
        (the note's reading, eqs. 8 and 19) and ``Table 2 class N`` for each
        class of the car's wheelbase; SI columns ``A_N_per_m``, ``B_N_per_m2``,
        ``G_N``, ``b0_m_per_s``, ``b1_per_s``, ``width_m`` (L, or the class's
        width w) and ``stiffness_N_per_m`` (the full-width ``B L`` or ``B w``,
        which is K, eq. 12).
    """
    _history(history)
    _nhtsa_vehicle(vehicle)
    rows: dict[str, tuple[float | np.ndarray, ...]] = {}
    for label, b0 in (
        (f"b0 = {CONVENTIONAL_B0_KMH:g} km/h", CONVENTIONAL_B0),
        ("b0 = rebound speed", history.rebound_speed),
    ):
        c = crash_coefficients_from_test(
            vehicle.mass, vehicle.impact_speed, vehicle.crush_profile, vehicle.damage_length, b0
        )
        rows[label] = (
            c.A,
            c.B,
            c.G,
            c.b0,
            c.b1,
            vehicle.damage_length,
            c.B * vehicle.damage_length,
        )
    for number, row, car in _table2_cars(vehicle.wheelbase):
        G = car.crash_coefficients(row["width_m"]).G
        rows[f"Table 2 class {number}"] = (
            row["A_N_per_m"],
            row["B_N_per_m2"],
            G,
            car.b0,
            car.b1,
            row["width_m"],
            car.stiffness,
        )
    columns = [
        "A_N_per_m",
        "B_N_per_m2",
        "G_N",
        "b0_m_per_s",
        "b1_per_s",
        "width_m",
        "stiffness_N_per_m",
    ]
    return pd.DataFrame.from_dict(rows, orient="index", columns=columns)
