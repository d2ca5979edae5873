"""Processing a barrier test: integration against closed forms, the shipped test against
an independent unfiltered reading, the one-test coefficients against hand computation."""

import copy
import io
import math
import zipfile
from dataclasses import replace

import numpy as np
import pytest
from _nhtsa_files import (
    G,
    barrier_test_files,
    channel_record,
    channel_text,
    ev5_test_record,
    ev5_text,
    sample_times,
    vehicle_record,
    write_test,
)
from _paper import WARNINGS_ARE_ERRORS, trapezoid

import crashmodel as cm

pytestmark = WARNINGS_ARE_ERRORS

SHIPPED = cm.shipped_test_path()
KMH = 3.6  # km/h per m/s


# ----------------------------------------------------------------------
# a synthetic test whose velocity and crush are known in closed form

MASS, STIFFNESS, LIMIT_SPEED, SPEED_KMH = 1500.0, 800e3, 2.5, 54.0


def closed_form(time):
    """Velocity [m/s] and crush [m] of the present model's barrier impact, by hand.

    Loading: x = dm sin(w t); unloading (s = t - T/4): x = dr + d0 cos(w s);
    after separation the car leaves at v0.
    """
    speed = SPEED_KMH / KMH
    omega = math.sqrt(STIFFNESS / MASS)
    maximal, recoverable = speed / omega, LIMIT_SPEED / omega
    quarter = 0.5 * math.pi / omega
    residual = maximal - recoverable
    s = time - quarter
    velocity = np.where(
        time <= quarter,
        speed * np.cos(omega * time),
        np.where(s <= quarter, -LIMIT_SPEED * np.sin(omega * s), -LIMIT_SPEED),
    )
    crush = np.where(
        time <= quarter,
        maximal * np.sin(omega * time),
        np.where(
            s <= quarter,
            residual + recoverable * np.cos(omega * s),
            residual - LIMIT_SPEED * (s - quarter),
        ),
    )
    return velocity, crush, quarter, maximal


@pytest.fixture(scope="module")
def synthetic(tmp_path_factory):
    car = cm.LinearCrushModel(MASS, STIFFNESS, LIMIT_SPEED)
    # 50 kHz: the trapezoid rule over the pulse's jump at maximal crush errs by up to
    # half a step times the jump, 3 mm/s in velocity at this rate
    time = sample_times(step=2e-5)
    force = np.where(time >= 0, cm.barrier_pulse(car, SPEED_KMH / KMH, np.maximum(time, 0.0)), 0.0)
    cells = -np.outer([0.2, 0.3, 0.5], force)  # NHTSA records compression negative
    ev5, files = barrier_test_files(time, -force / MASS / G, cells, SPEED_KMH, MASS)
    return cm.read_nhtsa_test(write_test(tmp_path_factory.mktemp("synthetic"), ev5, files)), force


def test_integration_reproduces_the_closed_form_velocity_and_crush(synthetic):
    test, force = synthetic
    history = cm.barrier_test_history(test, cfc=1000)
    velocity, crush, quarter, maximal = closed_form(history.time)
    np.testing.assert_allclose(history.crush, crush, atol=5e-4)
    away = np.abs(history.time - quarter) > 3e-3  # the present pulse jumps at maximal crush
    np.testing.assert_allclose(history.velocity[away], velocity[away], atol=0.01)
    assert history.maximal_crush == pytest.approx(maximal, abs=5e-4)
    assert history.maximal_crush_time == pytest.approx(quarter, abs=2e-4)
    assert history.rebound_speed == pytest.approx(LIMIT_SPEED, abs=0.01)
    assert history.restitution == pytest.approx(LIMIT_SPEED / (SPEED_KMH / KMH), abs=1e-3)
    assert history.separation_time == pytest.approx(2 * quarter, abs=3e-3)
    assert history.crush_at_separation == pytest.approx(
        maximal - LIMIT_SPEED / math.sqrt(STIFFNESS / MASS), abs=2e-3
    )
    contact = force[-history.time.size :]
    np.testing.assert_allclose(
        history.barrier_force[away], contact[away], atol=2e-3 * contact.max()
    )
    np.testing.assert_allclose(
        history.inertial_force[away], contact[away], atol=2e-3 * contact.max()
    )
    assert history.accelerometers == (1, 2) and history.load_cells == (10, 11, 12)
    assert list(history.channels_without_data["number"]) == [99]
    assert history.mass == MASS and history.cfc == 1000


def test_the_crash_pulse_class_barely_moves_the_integrals(synthetic):
    test, _ = synthetic
    _, _, quarter, maximal = closed_form(np.zeros(1))
    history = cm.barrier_test_history(test, cfc=60)
    assert history.maximal_crush == pytest.approx(maximal, abs=2e-3)
    assert history.rebound_speed == pytest.approx(LIMIT_SPEED, abs=0.02)


def test_the_synthetic_energies_close(synthetic):
    test, _ = synthetic
    history = cm.barrier_test_history(test, cfc=1000)
    speed = SPEED_KMH / KMH
    assert history.impact_energy == pytest.approx(0.5 * MASS * speed**2, rel=1e-12)
    assert history.absorbed_energy == pytest.approx(0.5 * MASS * speed**2, rel=5e-3)
    assert history.returned_energy == pytest.approx(0.5 * MASS * LIMIT_SPEED**2, rel=0.03)
    assert history.rebound_energy == pytest.approx(0.5 * MASS * LIMIT_SPEED**2, rel=0.01)
    stiffness = cm.stiffness_from_test(history)
    assert stiffness.energy == pytest.approx(STIFFNESS, rel=2e-3)
    assert stiffness.regression.stiffness == pytest.approx(STIFFNESS, rel=2e-3)
    assert stiffness.inertial_regression.stiffness == pytest.approx(STIFFNESS, rel=2e-3)
    assert stiffness.regression.r_squared > 0.99  # the filter smears the drop at maximal crush


# ----------------------------------------------------------------------
# the shipped test against an unfiltered reading by plain numpy


@pytest.fixture(scope="module")
def camry():
    test = cm.read_nhtsa_test(SHIPPED)
    return test, cm.barrier_test_history(test)


def _unfiltered():
    with zipfile.ZipFile(SHIPPED) as archive:
        names = [n for n in archive.namelist() if not n.endswith(".EV5")]
        data = {
            int(n.rsplit(".", 1)[1]): np.loadtxt(io.BytesIO(archive.read(n)), delimiter="\t")
            for n in names
        }
    time = data[93][:, 0]
    acceleration = np.mean([data[n][:, 1] for n in (93, 94, 99, 100)], axis=0) * G
    force = -np.sum([d[:, 1] for n, d in data.items() if n >= 107], axis=0)
    keep = time >= 0
    time, acceleration, force = time[keep], acceleration[keep], force[keep]
    step = np.diff(time)
    velocity = 57.09 / KMH + np.concatenate(
        [[0], np.cumsum(step * (acceleration[1:] + acceleration[:-1]) / 2)]
    )
    crush = np.concatenate([[0], np.cumsum(step * (velocity[1:] + velocity[:-1]) / 2)])
    return time, velocity, crush, force


def test_the_shipped_history_agrees_with_an_unfiltered_reading(camry):
    test, _ = camry
    history = cm.barrier_test_history(test, cfc=1000)
    time, velocity, crush, force = _unfiltered()
    np.testing.assert_array_equal(history.time, time)
    assert history.maximal_crush == pytest.approx(crush.max(), abs=1e-3)
    assert history.maximal_crush_time == pytest.approx(time[crush.argmax()], abs=5e-4)
    assert history.rebound_speed == pytest.approx(-velocity.min(), abs=0.01)
    peak = history.maximal_index
    assert history.barrier_force[peak] == pytest.approx(force[peak], rel=0.02)
    assert history.barrier_force.max() == pytest.approx(force.max(), rel=0.02)
    assert len(history.load_cells) == 174
    assert history.accelerometers == (93, 94, 99, 100)
    assert list(history.channels_without_data["number"]) == [347, 500]


def test_the_shipped_history_conserves_energy_and_fits_its_stiffness(camry):
    _, history = camry
    loading = slice(0, history.maximal_index + 1)
    work = trapezoid(history.inertial_force[loading], history.crush[loading])
    assert work == pytest.approx(history.impact_energy, rel=2e-3)  # work-energy theorem
    stiffness = cm.stiffness_from_test(history)
    crush, force = history.crush[loading], history.barrier_force[loading]
    assert stiffness.regression.stiffness == pytest.approx(
        np.dot(crush, force) / np.dot(crush, crush), rel=1e-12
    )
    assert stiffness.energy == pytest.approx(
        history.mass * history.impact_speed**2 / history.maximal_crush**2, rel=1e-12
    )
    assert history.restitution == pytest.approx(history.rebound_speed / history.impact_speed)
    assert history.recovered_crush == pytest.approx(
        history.maximal_crush - history.crush[history.separation_index]
    )
    assert 0 < history.returned_energy < history.absorbed_energy


# ----------------------------------------------------------------------
# unloading conventions fitted to the test


def test_each_convention_reproduces_the_measured_restitution(camry):
    _, history = camry
    stiffness = cm.stiffness_from_test(history).energy
    models = cm.fit_unloading_conventions(history, stiffness)
    assert list(models) == ["present", "smac", "mchenry"]
    for name, model in models.items():
        assert model.restitution(history.impact_speed, name) == pytest.approx(
            history.restitution, rel=1e-12
        )
        assert model.maximal_crush(history.impact_speed) == pytest.approx(
            history.maximal_crush, rel=1e-12
        )
    assert models["present"].rebound_speed(history.impact_speed) == pytest.approx(
        history.rebound_speed, rel=1e-12
    )


def test_the_comparison_table_by_hand(camry):
    _, history = camry
    K = cm.stiffness_from_test(history).energy
    table = cm.unloading_comparison(history, K)
    assert list(table.index) == ["measured", "present", "smac", "mchenry"]
    dm, dr, e = history.maximal_crush, history.crush_at_separation, history.restitution
    measured = table.loc["measured"]
    assert measured["limit_speed_m_per_s"] == history.rebound_speed
    assert measured["recovered_crush_m"] == pytest.approx(dm - dr)
    assert measured["returned_energy_J"] == pytest.approx(
        0.5 * history.mass * history.rebound_speed**2
    )
    assert measured["restitution"] == e
    present, smac, mchenry = (table.loc[n] for n in ("present", "smac", "mchenry"))
    assert present["recovered_crush_m"] == pytest.approx(e * dm, rel=1e-12)
    assert present["unloading_start_force_N"] == pytest.approx(K * e * dm, rel=1e-12)
    assert smac["recovered_crush_m"] == pytest.approx((1 - math.sqrt(1 - e * e)) * dm, rel=1e-12)
    assert smac["unloading_start_force_N"] == pytest.approx(K * dm, rel=1e-12)
    assert mchenry["recovered_crush_m"] == pytest.approx(e * e * dm, rel=1e-12)
    assert present["returned_energy_J"] == pytest.approx(0.5 * K * (dm - dr) ** 2, rel=1e-12)
    assert smac["returned_energy_J"] == pytest.approx(0.5 * K * (dm**2 - dr**2), rel=1e-12)
    assert mchenry["returned_energy_J"] == pytest.approx(0.5 * K * dm * (dm - dr), rel=1e-12)
    assert present["restitution"] == pytest.approx((dm - dr) / dm, rel=1e-12)


def test_a_test_without_rebound_cannot_fit_conventions(camry):
    _, history = camry
    stuck = replace(history, rebound_speed=0.0, restitution=0.0)
    with pytest.raises(ValueError, match="restitution of the test must be positive"):
        cm.fit_unloading_conventions(stuck, 1e6)
    with pytest.raises(ValueError, match="stiffness must be positive and finite, got -1.0 N/m"):
        cm.fit_unloading_conventions(history, -1.0)


# ----------------------------------------------------------------------
# the one-test method

PROFILE = np.array([0.30, 0.40, 0.50, 0.40, 0.30, 0.20])  # m
# by hand: (0.15 + 0.40 + 0.50 + 0.40 + 0.30 + 0.10) / 5 = 0.37 m
PROFILE_MEAN = 0.37


def test_average_crush_by_hand():
    assert cm.average_crush(PROFILE) == pytest.approx(PROFILE_MEAN, rel=1e-12)
    assert cm.average_crush([0.2, 0.4]) == pytest.approx(0.3, rel=1e-12)
    np.testing.assert_allclose(
        cm.average_crush(np.stack([PROFILE, 2 * PROFILE])),
        [PROFILE_MEAN, 2 * PROFILE_MEAN],
        rtol=1e-12,
    )


def test_the_one_test_coefficients_by_hand():
    mass, speed, width, b0 = 1500.0, 15.0, 1.5, 2.0
    b1 = (speed - b0) / PROFILE_MEAN
    A, B = mass * b0 * b1 / width, mass * b1**2 / width
    result = cm.crash_coefficients_from_test(mass, speed, PROFILE, width, b0)
    assert result.average_crush == pytest.approx(PROFILE_MEAN, rel=1e-12)
    assert result.b1 == pytest.approx(b1, rel=1e-12)
    assert pytest.approx(A, rel=1e-12) == result.A
    assert pytest.approx(B, rel=1e-12) == result.B
    assert pytest.approx(A * A / (2 * B), rel=1e-12) == result.G
    assert result.b0 == b0
    assert all(isinstance(x, float) for x in result)


def test_the_default_b0_is_the_conventional_8_kmh():
    assert pytest.approx(8.0 / KMH, rel=1e-15) == cm.CONVENTIONAL_B0
    default = cm.crash_coefficients_from_test(1500.0, 15.0, PROFILE, 1.5)
    assert default.b0 == pytest.approx(8.0 / KMH, rel=1e-15)


@pytest.mark.parametrize("b0", [8.0 / KMH, 2.69])
def test_round_trip_through_the_linear_model(b0):
    mass, speed, width = 1719.0, 57.09 / KMH, 1.26
    result = cm.crash_coefficients_from_test(mass, speed, PROFILE, width, b0)
    car = cm.LinearCrushModel.from_crash_coefficients(mass, result.A, result.B, width)
    assert car.limit_speed == pytest.approx(b0, rel=1e-12)
    assert car.b1 == pytest.approx(result.b1, rel=1e-12)
    assert car.residual_crush(speed) == pytest.approx(PROFILE_MEAN, rel=1e-12)
    back = car.crash_coefficients(width)
    assert pytest.approx(result.A, rel=1e-12) == back.A
    assert pytest.approx(result.B, rel=1e-12) == back.B
    assert pytest.approx(result.G, rel=1e-12) == back.G


def test_the_one_test_method_is_vectorised_over_tests():
    profiles = np.stack([PROFILE, 1.5 * PROFILE, 0.5 * PROFILE])
    speeds = np.array([15.0, 12.0, 20.0])
    b0 = np.array([2.0, 2.5, 3.0])
    together = cm.crash_coefficients_from_test(1500.0, speeds, profiles, 1.5, b0)
    for k in range(3):
        alone = cm.crash_coefficients_from_test(1500.0, speeds[k], profiles[k], 1.5, b0[k])
        for field in together._fields:
            assert getattr(together, field)[k] == pytest.approx(getattr(alone, field), rel=1e-12)
    one_b0 = cm.crash_coefficients_from_test(1500.0, speeds, profiles, 1.5)
    assert one_b0.b0.shape == (3,)


def test_the_one_test_method_rejects_bad_input():
    with pytest.raises(ValueError, match="impact_speed must exceed b0, got 2.0 m/s <= 2.0 m/s"):
        cm.crash_coefficients_from_test(1500.0, 2.0, PROFILE, 1.5, 2.0)
    with pytest.raises(ValueError, match="at least 2 equally spaced depths"):
        cm.crash_coefficients_from_test(1500.0, 15.0, [0.3], 1.5)
    with pytest.raises(ValueError, match="at least 2 equally spaced depths"):
        cm.average_crush(0.3)
    with pytest.raises(ValueError, match="crush must be non-negative and finite, got -0.1 m"):
        cm.average_crush([0.2, -0.1])
    with pytest.raises(ValueError, match="average crush of the profile must be positive"):
        cm.crash_coefficients_from_test(1500.0, 15.0, [0.0, 0.0, 0.0], 1.5)
    with pytest.raises(ValueError, match="mass must be positive and finite, got 0.0 kg"):
        cm.crash_coefficients_from_test(0.0, 15.0, PROFILE, 1.5)
    with pytest.raises(ValueError, match="damage_width must be positive"):
        cm.crash_coefficients_from_test(1500.0, 15.0, PROFILE, 0.0)
    with pytest.raises(ValueError, match="b0 must be non-negative"):
        cm.crash_coefficients_from_test(1500.0, 15.0, PROFILE, 1.5, -1.0)
    with pytest.raises(ValueError, match="do not broadcast"):
        cm.crash_coefficients_from_test([1500.0, 1600.0], 15.0, np.stack([PROFILE] * 3), 1.5)


def test_the_table2_classes_of_a_wheelbase():
    table = cm.table2()
    for wheelbase in (2.2, 2.825, 3.0):
        rows = cm.table2_classes_for_wheelbase(wheelbase)
        inside = table[
            (table["wheelbase_from_m"] <= wheelbase) & (table["wheelbase_to_m"] >= wheelbase)
        ]
        assert list(rows["class"]) == list(inside["class"])
        assert len(rows) >= 1
    assert list(cm.table2_classes_for_wheelbase(2.825)["class"]) == [4, 6]
    with pytest.raises(TypeError, match="single number"):
        cm.table2_classes_for_wheelbase([2.0, 3.0])


# ----------------------------------------------------------------------
# bad tests


def test_a_test_without_barrier_channels_cannot_give_a_barrier_force(tmp_path):
    time = sample_times()
    ev5 = ev5_text(
        ev5_test_record(configuration="VTV"),
        [vehicle_record()],
        [channel_record(1, 1, "AC", "FLLR", "XG", "G'S", "LEFT REAR SEAT X")],
    )
    test = cm.read_nhtsa_test(write_test(tmp_path, ev5, {1: channel_text(time, 0 * time)}))
    with pytest.raises(
        ValueError,
        match=r"v99999.EV5 lists no barrier load-cell Fx channels "
        r"\(INSTRUMENTATION records with vehicle 0, sensor LC, "
        r"axis XG, units NWT\): test 99999 \(VTV\) cannot give "
        r"a barrier force",
    ):
        cm.barrier_test_history(test)


def _synthetic_folder(tmp_path, acceleration_g, time=None, extra_channels=()):
    time = sample_times() if time is None else time
    cells = -np.ones((1, time.size)) * 1e3
    ev5, files = barrier_test_files(time, acceleration_g(time), cells, 50.0, 1000.0)
    for number, record, text in extra_channels:
        ev5 = ev5.replace("----- END -----", record + "\n----- END -----")
        files[number] = text
    return cm.read_nhtsa_test(write_test(tmp_path, ev5, files))


def test_no_default_accelerometer_or_all_without_data(tmp_path):
    time = sample_times()
    ev5 = ev5_text(
        ev5_test_record(),
        [vehicle_record()],
        [
            channel_record(5, 1, "AC", "ENGN", "XG", "G'S", "ENGINE X: No valid data"),
            channel_record(10, 0, "LC", "LC0101", "XG", "NWT", "BARRIER A-01 Fx"),
        ],
    )
    files = {5: channel_text(time, 0 * time), 10: channel_text(time, 0 * time)}
    test = cm.read_nhtsa_test(write_test(tmp_path, ev5, files))
    with pytest.raises(
        ValueError,
        match="lists no rear-seat cross-member X accelerometer of "
        "vehicle 1 .* name the accelerometers to use",
    ):
        cm.barrier_test_history(test)
    with pytest.raises(
        ValueError,
        match=r"every accelerometer named \(5\) is marked without "
        r"valid data in v99999.EV5",
    ):
        cm.barrier_test_history(test, accelerometers=5)


def test_an_accelerometer_not_in_the_files(camry):
    test, _ = camry
    with pytest.raises(
        ValueError,
        match=r"channel 96 \(BOTTOM OF ENGINE X: No valid data after "
        r"67ms\) is listed in v10146.EV5",
    ):
        cm.barrier_test_history(test, accelerometers=[96])


def test_a_record_that_ends_before_the_car_stops(tmp_path):
    test = _synthetic_folder(tmp_path, lambda t: np.where(t >= 0, -1.0, 0.0))
    with pytest.raises(ValueError, match="test 99999: the record ends before the car stops"):
        cm.barrier_test_history(test)


def test_a_record_without_samples_after_contact(tmp_path):
    time = np.round(-0.01 + 1e-4 * np.arange(100), 6)
    time = time[time < 0]
    test = _synthetic_folder(tmp_path, lambda t: 0 * t, time=time)
    with pytest.raises(ValueError, match="fewer than 2 samples from first contact"):
        cm.barrier_test_history(test)


@pytest.mark.parametrize("time", [np.array([0.0, 1e-4, 3e-4, 4e-4, 5e-4, 6e-4]), np.array([0.0])])
def test_unequal_or_too_few_samples(tmp_path, time):
    test = _synthetic_folder(tmp_path, lambda t: 0 * t, time=time)
    with pytest.raises(
        ValueError,
        match="v99999.EV5: (the time samples must be equally spaced|a "
        "channel needs at least 2 samples)",
    ):
        cm.barrier_test_history(test)


def test_a_car_that_does_not_rebound_has_zero_rebound_speed(tmp_path):
    def pulse(t):  # stops within the record and stays: a constant deceleration, then nothing
        speed = 50.0 / KMH
        stop = speed / (20 * G)
        return np.where((t >= 0) & (t <= stop), -20.0, 0.0)

    history = cm.barrier_test_history(_synthetic_folder(tmp_path, pulse), cfc=1000)
    assert history.rebound_speed < 0.05 and history.restitution == history.rebound_speed / (
        50 / KMH
    )


# ----------------------------------------------------------------------
# the comparisons the book shows

NOTE_REGRESSION_V0_KMH = 4.0  # the note's Figure 4 regression (tests' own copy)


def test_the_spring_back_to_a_force_level(camry):
    _, history = camry
    peak = history.maximal_index
    level = 0.5 * history.barrier_force[peak]
    recovered = history.recovered_crush_at_force(level)
    after = history.barrier_force[peak:]
    first = peak + int(np.argmax(after <= level))
    assert recovered == pytest.approx(history.maximal_crush - history.crush[first], rel=1e-12)
    assert history.barrier_force[first - 1] > level >= history.barrier_force[first]
    assert history.recovered_crush_at_force(history.barrier_force[peak]) == 0.0
    pressed = replace(history, barrier_force=np.full_like(history.barrier_force, 1e5))
    with pytest.raises(ValueError, match="stays above 50000.0 N after maximal crush"):
        pressed.recovered_crush_at_force(5e4)
    with pytest.raises(ValueError, match="force must be non-negative"):
        history.recovered_crush_at_force(-1.0)


def test_the_crush_comparison(camry):
    test, history = camry
    car = test.vehicle()
    crush = cm.residual_crush_comparison(history, car)
    assert crush["maximal_dynamic_crush"] == history.maximal_crush
    assert crush["crush_at_separation"] == history.crush_at_separation
    assert crush["present_model_residual_crush"] == pytest.approx(
        history.maximal_crush
        - history.rebound_speed / math.sqrt(cm.stiffness_from_test(history).energy / history.mass),
        rel=1e-12,
    )
    assert crush["static_maximal_crush"] == pytest.approx(0.518, rel=1e-12)
    assert crush["static_average_crush"] == pytest.approx(
        (0.190 + 0.466 + 0.511 + 0.518 + 0.489 + 0.185) / 5, rel=1e-12
    )


def test_the_rebound_comparison(camry):
    test, history = camry
    speeds = cm.rebound_comparison(history, test.vehicle())
    assert speeds["measured_rebound"] == history.rebound_speed
    assert speeds["note_regression_v0"] == pytest.approx(NOTE_REGRESSION_V0_KMH / KMH, rel=1e-12)
    assert speeds["note_bmw_rebound"] == pytest.approx(7.5 / KMH, rel=1e-12)
    assert speeds["conventional_b0"] == pytest.approx(8.0 / KMH, rel=1e-12)
    # class 4: v0 = sqrt(B w / m) A / B from its inputs (eq. 12)
    assert speeds["table2_class_4_v0"] == pytest.approx(
        math.sqrt(234726 * 1.956 / 1794) * 62426 / 234726, rel=1e-12
    )
    assert "table2_class_6_v0" in speeds.index


def test_the_one_test_comparison(camry):
    test, history = camry
    car = test.vehicle()
    table = cm.one_test_comparison(history, car)
    assert list(table.index) == [
        "b0 = 8 km/h",
        "b0 = rebound speed",
        "Table 2 class 4",
        "Table 2 class 6",
    ]
    mean = (0.190 + 0.466 + 0.511 + 0.518 + 0.489 + 0.185) / 5
    for label, b0 in (("b0 = 8 km/h", 8.0 / KMH), ("b0 = rebound speed", history.rebound_speed)):
        b1 = (57.09 / KMH - b0) / mean
        row = table.loc[label]
        assert row["A_N_per_m"] == pytest.approx(1719 * b0 * b1 / 1.26, rel=1e-12)
        assert row["B_N_per_m2"] == pytest.approx(1719 * b1**2 / 1.26, rel=1e-12)
        assert row["stiffness_N_per_m"] == pytest.approx(1719 * b1**2, rel=1e-12)
        assert row["G_N"] == pytest.approx(row["A_N_per_m"] ** 2 / (2 * row["B_N_per_m2"]))
    class4 = table.loc["Table 2 class 4"]
    assert class4["A_N_per_m"] == 62426 and class4["B_N_per_m2"] == 234726
    assert class4["G_N"] == pytest.approx(62426**2 / (2 * 234726), rel=1e-12)
    assert class4["stiffness_N_per_m"] == pytest.approx(234726 * 1.956, rel=1e-12)


def test_a_wheelbase_on_a_band_edge_belongs_to_both_classes():
    # Table 2's wheelbase ranges are closed: the wheelbase where one class ends and the next
    # begins belongs to both
    table = cm.table2()
    edges = sorted(set(table["wheelbase_from_m"]) | set(table["wheelbase_to_m"]))
    shared = 0
    for wheelbase in edges:
        classes = list(cm.table2_classes_for_wheelbase(float(wheelbase))["class"])
        ends = set(table.loc[table["wheelbase_to_m"] == wheelbase, "class"])
        begins = set(table.loc[table["wheelbase_from_m"] == wheelbase, "class"])
        assert ends | begins <= set(classes), (wheelbase, classes)
        shared += bool(ends) and bool(begins)
    assert shared >= 3  # classes 1-5 tile the axis edge to edge


def test_a_load_cell_named_as_an_accelerometer(camry):
    test, _ = camry
    with pytest.raises(
        ValueError,
        match=r"accelerometers: channel 107 \(BARRIER .* Fx, v10146.EV5 line \d+\) is sensor "
        r"'LC' of vehicle 0, not an accelerometer \(sensor 'AC'\) of vehicle 1",
    ):
        cm.barrier_test_history(test, accelerometers=[93, 107])
    with pytest.raises(ValueError, match=r"accelerometers: channel 93 is named twice"):
        cm.barrier_test_history(test, accelerometers=[93, 93, 94])


def test_a_car_at_rest_is_not_a_barrier_test(tmp_path):
    time = sample_times()
    ev5, files = barrier_test_files(time, 0 * time, -np.ones((1, time.size)), 0.0, 1000.0)
    test = cm.read_nhtsa_test(write_test(tmp_path, ev5, files))
    with pytest.raises(
        ValueError,
        match=r"test 99999: vehicle 1's impact speed VEHSPD in "
        r"v99999.EV5 is 0.0 m/s: a barrier test needs a car that moves",
    ):
        cm.barrier_test_history(test)


def test_a_cell_whose_comment_marks_it_without_data_is_left_out(tmp_path):
    time = sample_times()
    text = channel_text(time, -5e3 * np.ones(time.size))
    marked = channel_record(
        50, 0, "LC", "LC0150", "XG", "NWT", "BARRIER A-50 Fx", comment="NO VALID DATA"
    )

    def pulse(t):  # a constant 20 g deceleration until the car stops
        return np.where((t >= 0) & (t <= 50.0 / KMH / (20 * G)), -20.0, 0.0)

    test = _synthetic_folder(tmp_path, pulse, extra_channels=[(50, marked, text)])
    history = cm.barrier_test_history(test, cfc=1000)
    assert 50 not in history.load_cells
    assert list(history.channels_without_data["number"]) == [99, 50]


def test_a_load_cell_of_the_car_named_as_an_accelerometer(tmp_path):
    # a sensor of the right vehicle but not an accelerometer: the sensor type decides
    time = sample_times()
    ev5, files = barrier_test_files(time, 0 * time, -np.ones((1, time.size)), 50.0, 1000.0)
    femur = channel_record(9, 1, "LC", "FMRL", "XG", "NWT", "LEFT FEMUR FX")
    ev5 = ev5.replace("----- END -----", femur + "\n----- END -----")
    files[9] = channel_text(time, np.zeros(time.size))
    test = cm.read_nhtsa_test(write_test(tmp_path, ev5, files))
    with pytest.raises(
        ValueError,
        match=r"accelerometers: channel 9 \(LEFT FEMUR FX, v99999.EV5 line \d+\) is sensor 'LC' "
        r"of vehicle 1, not an accelerometer \(sensor 'AC'\) of vehicle 1",
    ):
        cm.barrier_test_history(test, accelerometers=[1, 9])


def test_a_channel_table_with_missing_text_gives_the_same_history(camry):
    """A channel table built by hand may hold missing values (pandas.NA in a string
    column, None): such a row is simply not one of the channels looked for."""
    test, history = camry
    import pandas as pd

    channels = test.channels.astype({"sensor": "string", "axis": "string", "location": "string"})
    # a channel of the car that is no accelerometer: the queries look at its sensor (after its
    # vehicle, for the accelerometers) and at its axis (first, for the load cells)
    unused = int(np.flatnonzero((channels["vehicle"] == 1) & (channels["sensor"] != "AC"))[-1])
    channels.loc[unused, ["sensor", "axis"]] = pd.NA
    channels.loc[unused, "location"] = None
    by_hand = copy.copy(test)
    by_hand.channels = channels
    again = cm.barrier_test_history(by_hand)
    assert again.impact_speed == history.impact_speed
    np.testing.assert_array_equal(again.barrier_force, history.barrier_force)
