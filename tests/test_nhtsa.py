"""Reading NHTSA tests: the shipped test 10146 against its EV5 facts, laziness, every bad input."""

import importlib.util
import io
import math
import time
import types
import zipfile
import zlib

import numpy as np
import pytest
from _nhtsa_files import (
    G,
    channel_record,
    channel_text,
    ev5_test_record,
    ev5_text,
    vehicle_record,
    write_test,
)
from _paper import WARNINGS_ARE_ERRORS

import crashmodel as cm

pytestmark = WARNINGS_ARE_ERRORS

SHIPPED = cm.shipped_test_path()

# The facts of the shared data's README for test 10146, in its units (kg, mm, km/h).
FACTS = dict(
    records=634,
    mass_kg=1719.0,
    width_mm=1837.0,
    profile_mm=[380, 466, 511, 518, 489, 370],
    lencnt_mm=1260.0,
    crhdst_mm=518.0,
    closing_speed_kmh=57.09,
    wheelbase_mm=2825.0,
)
REAR_SEAT = [93, 94, 99, 100]


@pytest.fixture(scope="module")
def camry():
    return cm.read_nhtsa_test(SHIPPED)


def _member(name):
    """A channel file of the shipped zip, parsed with numpy, independently of the package."""
    with zipfile.ZipFile(SHIPPED) as archive:
        return np.loadtxt(io.BytesIO(archive.read(name)), delimiter="\t")


def test_the_shipped_test_reproduces_the_ev5_facts(camry):
    assert camry.number == 10146
    assert camry.configuration == "VTB"
    assert "CAMRY" in camry.title
    assert camry.closing_speed == pytest.approx(FACTS["closing_speed_kmh"] / 3.6, rel=1e-12)
    assert len(camry.channels) == FACTS["records"]
    assert list(camry.channels.columns[:7]) == [
        "number",
        "vehicle",
        "sensor",
        "location",
        "axis",
        "units",
        "description",
    ]
    (car,) = camry.vehicles
    assert car.number == 1 and car.model_year == 2018
    assert car.mass == FACTS["mass_kg"]
    assert car.width == pytest.approx(FACTS["width_mm"] / 1000, rel=1e-12)
    assert car.wheelbase == pytest.approx(FACTS["wheelbase_mm"] / 1000, rel=1e-12)
    np.testing.assert_allclose(car.crush_profile, np.array(FACTS["profile_mm"]) / 1000, rtol=1e-12)
    assert car.damage_length == pytest.approx(FACTS["lencnt_mm"] / 1000, rel=1e-12)
    assert car.max_crush == pytest.approx(FACTS["crhdst_mm"] / 1000, rel=1e-12)
    assert car.impact_speed == pytest.approx(FACTS["closing_speed_kmh"] / 3.6, rel=1e-12)
    assert car.pdof == 0.0 and car.damage_offset == 0.0
    assert camry.vehicle(1) is car


def test_the_channel_table_lists_every_record_and_which_files_exist(camry):
    with zipfile.ZipFile(SHIPPED) as archive:
        extensions = sorted(
            int(n.rsplit(".", 1)[1]) for n in archive.namelist() if not n.endswith(".EV5")
        )
    present = camry.channels[camry.channels["file"].notna()]
    assert sorted(present["number"]) == extensions
    assert len(extensions) == 178
    cells = present[present["vehicle"] == 0]
    assert len(cells) == 174
    assert set(cells["sensor"]) == {"LC"} and set(cells["units"]) == {"NWT"}
    assert all(d.endswith("Fx") for d in cells["description"])
    assert sorted(present[present["vehicle"] == 1]["number"]) == REAR_SEAT
    assert camry.channels["number"].is_unique
    first = camry.channels.iloc[0]
    assert first["ev5_line"] == 21 and first["description"] == "DRIVER HEAD X"


def test_reading_a_test_parses_only_its_ev5(monkeypatch):
    read = []
    original = cm.nhtsa._Archive.each  # every read of a file goes through it

    def spy(self, names):
        read.extend(names)
        return original(self, names)

    monkeypatch.setattr(cm.nhtsa._Archive, "each", spy)
    test = cm.read_nhtsa_test(SHIPPED)
    assert read == ["v10146.EV5"]
    test.signal(93)
    assert read == ["v10146.EV5", "v10146.093"]


def test_an_acceleration_comes_out_in_metres_per_second_squared(camry):
    raw = _member("v10146.093")
    signal = camry.signal(93)
    assert signal.unit == "m/s^2"
    np.testing.assert_array_equal(signal.time, raw[:, 0])
    np.testing.assert_allclose(signal.values, raw[:, 1] * G, rtol=1e-15)
    assert signal.time.size == 3500 and signal.time[0] == -0.05
    assert np.diff(signal.time) == pytest.approx(1e-4, rel=1e-6)


def test_a_load_cell_stays_in_newtons_and_several_share_a_time_base(camry):
    time, values, units = camry.signals([107, 632, 93])
    assert units == ("N", "N", "m/s^2")
    np.testing.assert_array_equal(values[0], _member("v10146.107")[:, 1])
    np.testing.assert_array_equal(values[1], _member("v10146.632")[:, 1])
    np.testing.assert_allclose(values[2], _member("v10146.093")[:, 1] * G, rtol=1e-15)
    assert values.shape == (3, time.size)


def test_the_unpacked_folder_reads_as_the_zip(tmp_path, camry):
    with zipfile.ZipFile(SHIPPED) as archive:
        archive.extractall(tmp_path)
    folder = cm.read_nhtsa_test(tmp_path)
    assert folder.number == camry.number
    assert folder.channels.drop(columns="file").equals(camry.channels.drop(columns="file"))
    np.testing.assert_array_equal(folder.signal(100).values, camry.signal(100).values)
    assert "NHTSATest(number=10146" in repr(folder)


def test_a_zip_with_a_subfolder_reads_by_base_name(tmp_path):
    ev5 = ev5_text(
        ev5_test_record(),
        [vehicle_record()],
        [channel_record(7, 1, "DS", "STWL", "XG", "MM", "DISPLACEMENT")],
    )
    path = tmp_path / "nested.zip"
    with zipfile.ZipFile(path, "w") as archive:
        archive.writestr("v99999/", b"")
        archive.writestr("v99999/v99999.EV5", ev5)
        archive.writestr("v99999/v99999.007", channel_text([0.0, 0.001], [5.0, 10.0]))
    signal = cm.read_nhtsa_test(path).signal(7)
    assert signal.unit == "m"
    np.testing.assert_allclose(signal.values, [0.005, 0.010], rtol=1e-15)


def _one_channel_test(tmp_path, text, units="G'S", as_zip=False):
    ev5 = ev5_text(
        ev5_test_record(),
        [vehicle_record()],
        [channel_record(1, 1, "AC", "FLLR", "XG", units, "LEFT REAR SEAT X")],
    )
    return cm.read_nhtsa_test(write_test(tmp_path, ev5, {1: text}, as_zip=as_zip))


def test_every_unit_code_converts_to_si(tmp_path):
    factors = {
        "G'S": G,
        "NWT": 1.0,
        "NWM": 1.0,
        "MM": 1e-3,
        "DPS": math.pi / 180,
        "DEG": math.pi / 180,
        "KPH": 1 / 3.6,
    }
    for k, (code, factor) in enumerate(factors.items()):
        test = _one_channel_test(tmp_path / str(k), "0.0\t2.0\n0.1\t4.0", units=code)
        np.testing.assert_allclose(test.signal(1).values, [2 * factor, 4 * factor], rtol=1e-15)


# ----------------------------------------------------------------------
# bad input


def test_a_path_that_is_neither_zip_nor_folder(tmp_path):
    with pytest.raises(FileNotFoundError, match="no NHTSA test at"):
        cm.read_nhtsa_test(tmp_path / "missing.zip")
    (tmp_path / "text.zip").write_text("not a zip")
    with pytest.raises(ValueError, match="text.zip is not a zip archive"):
        cm.read_nhtsa_test(tmp_path / "text.zip")


@pytest.mark.parametrize("as_zip", [False, True])
def test_a_test_without_an_ev5(tmp_path, as_zip):
    path = tmp_path / "t.zip" if as_zip else tmp_path
    if as_zip:
        with zipfile.ZipFile(path, "w") as archive:
            archive.writestr("v1.001", "0\t0\n")
    else:
        (tmp_path / "v1.001").write_text("0\t0\n")
    with pytest.raises(
        ValueError, match=r"exactly one EV5 metadata file \(vNNNNN.EV5\), found none"
    ):
        cm.read_nhtsa_test(path)


def test_a_folder_with_two_ev5s(tmp_path):
    (tmp_path / "v1.EV5").write_text("x")
    (tmp_path / "v2.ev5").write_text("x")
    with pytest.raises(ValueError, match="found v1.EV5, v2.ev5"):
        cm.read_nhtsa_test(tmp_path)


def _ev5_lines():
    return ev5_text(
        ev5_test_record(),
        [vehicle_record()],
        [channel_record(1, 1, "AC", "FLLR", "XG", "G'S", "LEFT REAR SEAT X")],
    ).splitlines()


@pytest.mark.parametrize(
    "line, section, expected", [(3, "TEST", 15), (5, "VEHICLE", 57), (7, "INSTRUMENTATION", 20)]
)
def test_a_truncated_record_names_file_line_and_field_count(tmp_path, line, section, expected):
    lines = _ev5_lines()
    lines[line] = "|".join(lines[line].split("|")[:9])
    write_test(tmp_path, "\n".join(lines), {})
    message = (
        f"v99999.EV5, line {line + 1}: truncated {section} record: expected at least "
        f"{expected} '|'-separated fields, got 9"
    )
    with pytest.raises(ValueError, match=message):
        cm.read_nhtsa_test(tmp_path)


def test_a_non_numeric_field_names_it(tmp_path):
    lines = _ev5_lines()
    fields = lines[5].split("|")
    fields[10] = "heavy"
    lines[5] = "|".join(fields)
    write_test(tmp_path, "\n".join(lines), {})
    with pytest.raises(
        ValueError,
        match=r"v99999.EV5, line 6: field 11 \(VEHTWT \[kg\]\) must "
        r"be a number, got 'heavy'",
    ):
        cm.read_nhtsa_test(tmp_path)


def test_a_missing_section_is_named(tmp_path):
    lines = [line for line in _ev5_lines() if "VEHICLE" not in line and not line.startswith("1|0")]
    write_test(tmp_path, "\n".join(lines), {})
    with pytest.raises(ValueError, match=r"v99999.EV5 has no VEHICLE record"):
        cm.read_nhtsa_test(tmp_path)


def test_the_test_number_falls_back_to_the_file_name(tmp_path):
    lines = [line for line in _ev5_lines() if not line.startswith("#")]
    write_test(tmp_path, "\n".join(lines), {}, stem="v12345")
    assert cm.read_nhtsa_test(tmp_path).number == 12345


def test_a_channel_listed_but_missing_from_the_files(camry):
    with pytest.raises(
        ValueError,
        match=r"channel 1 \(DRIVER HEAD X\) is listed in v10146.EV5 "
        r"\(line 21\) but its file v10146.001 is not in",
    ):
        camry.signal(1)


def test_a_channel_not_listed_or_not_an_integer(camry):
    with pytest.raises(
        ValueError,
        match=r"channel 9999 is not listed in v10146.EV5 "
        r"\(634 instrumentation records\)",
    ):
        camry.signal(9999)
    with pytest.raises(
        TypeError, match="channel number must be an integer of at least 0, got 93.0"
    ):
        camry.signal(93.0)
    with pytest.raises(TypeError, match="must be an integer of at least 0, got True"):
        camry.signal(True)
    with pytest.raises(ValueError, match="at least one channel"):
        camry.signals([])
    with pytest.raises(ValueError, match=r"v10146.EV5 has no vehicle 2 \(vehicles: 1\)"):
        camry.vehicle(2)


@pytest.mark.parametrize("as_zip", [False, True])
def test_a_non_numeric_sample_names_file_and_line(tmp_path, as_zip):
    test = _one_channel_test(tmp_path, "0.0\t1.0\n0.1\tn/a\n0.2\t1.0\n", as_zip=as_zip)
    with pytest.raises(ValueError, match=r"v99999.001, line 2: value 'n/a' is not a number"):
        test.signal(1)


@pytest.mark.parametrize(
    "text, message",
    [
        (
            "0.0\t1.0\n0.1 2.0\n",
            r"v99999.001, line 2: expected two tab-separated columns "
            r"\(time \[s\], value\), got '0.1 2.0'",
        ),
        ("0.0\t1.0\n\n0.2\t2.0\n", r"line 2: expected two tab-separated columns"),
        ("0.0\t1.0\t7\n", r"line 1: expected two tab-separated columns"),
        ("0.0\t1.0\n0.1\tinf\n", r"line 2: value 'inf' is not a number"),
        ("0.0\t1_0\n", r"line 1: value '1_0' is not a number"),
        ("", r"v99999.001 is empty: expected lines of time \[s\] and value"),
    ],
)
def test_a_malformed_channel_file_names_the_line(tmp_path, text, message):
    with pytest.raises(ValueError, match=message):
        _one_channel_test(tmp_path, text).signal(1)


def test_a_file_without_final_newline_or_with_crlf_reads(tmp_path):
    np.testing.assert_allclose(
        _one_channel_test(tmp_path / "a", "0.0\t1.0\n0.1\t2.0").signal(1).values, [G, 2 * G]
    )
    np.testing.assert_allclose(
        _one_channel_test(tmp_path / "b", "0.0\t1.0\r\n0.1\t2.0\r\n").signal(1).values, [G, 2 * G]
    )


def test_an_unknown_unit_code(tmp_path):
    test = _one_channel_test(tmp_path, "0.0\t1.0\n", units="FURLONG")
    with pytest.raises(ValueError, match="channel 1 .*unknown NHTSA unit code 'FURLONG'"):
        test.signal(1)


def _two_channels(tmp_path, second):
    ev5 = ev5_text(
        ev5_test_record(),
        [vehicle_record()],
        [
            channel_record(1, 1, "AC", "FLLR", "XG", "G'S", "LEFT"),
            channel_record(2, 1, "AC", "FLRR", "XG", "G'S", "RIGHT"),
        ],
    )
    return cm.read_nhtsa_test(write_test(tmp_path, ev5, {1: "0.0\t1.0\n0.1\t1.0\n", 2: second}))


@pytest.mark.parametrize(
    "second",
    [
        "0.0\t1.0\n0.2\t1.0\n",  # another time step
        "0.0\t1.0\n0.1\t1.0\n0.2\t1.0\n",  # longer
        "0.2\t1.0\n0.3\t1.0\n",  # starts later
        "0.1\t1.0\n0.0\t1.0\n",
    ],
)  # runs backwards
def test_channels_on_different_time_bases_are_not_read_together(tmp_path, second):
    test = _two_channels(tmp_path, second)
    with pytest.raises(
        ValueError, match="v99999.002 has a time column different from v99999.001's"
    ):
        test.signals([1, 2])
    assert test.signal(2).values.size >= 2


# ----------------------------------------------------------------------
# files from the wild (issue 29): limits, damaged and ambiguous files, values out of range


def _synthetic(tmp_path, channels=None, vehicles=None, files=None, test=None, **options):
    """A test of one rear-seat accelerometer (channel 1) unless told otherwise."""
    channels = channels or [channel_record(1, 1, "AC", "FLLR", "XG", "G'S", "LEFT REAR SEAT X")]
    ev5 = ev5_text(test or ev5_test_record(), vehicles or [vehicle_record()], channels)
    if files is None:
        files = {1: "0.0\t1.0\n0.1\t2.0\n"}
    return write_test(tmp_path, ev5, files, **options)


def test_a_long_digit_run_is_refused_in_linear_time(tmp_path):
    # 60,000 digits and an x: the old number pattern backtracked over every split of the
    # digits (quadratic: minutes); a linear one decides at once
    test = _one_channel_test(tmp_path, "0.0\t1.0\n0.1\t" + "1" * 60_000 + "x\n")
    started = time.perf_counter()
    with pytest.raises(ValueError, match=r"v99999.001, line 2: value '1111.*is not a number") as e:
        test.signal(1)
    assert time.perf_counter() - started < 2.0
    assert "(60,001 characters)" in str(e.value) and len(str(e.value)) < 200


def test_a_line_longer_than_the_limit_is_refused_with_a_short_message(tmp_path):
    long = "0.0\t" + "7" * (cm.nhtsa.MAX_LINE_BYTES + 10) + "\n"
    test = _one_channel_test(tmp_path / "channel", "0.0\t1.0\n" + long)
    with pytest.raises(
        ValueError,
        match=r"v99999.001, line 2: 65,550 characters, more than the "
        r"65,536 a line may have",
    ) as e:
        test.signal(1)
    assert len(str(e.value)) < 300
    lines = _ev5_lines()
    lines.insert(1, "# " + "x" * 2_000_000)
    write_test(tmp_path / "ev5", "\n".join(lines), {})
    with pytest.raises(ValueError, match=r"v99999.EV5, line 2: 2,000,002 characters") as e:
        cm.read_nhtsa_test(tmp_path / "ev5")
    assert len(str(e.value)) < 300


@pytest.mark.parametrize("declared", [True, False])
def test_a_member_larger_than_the_limit_is_not_decompressed(tmp_path, monkeypatch, declared):
    # a highly compressible member (a bomb in small): 2 MB of digits in a few kB
    monkeypatch.setattr(cm.nhtsa, "MAX_FILE_BYTES", 1_000_000)
    path = _synthetic(tmp_path, files={1: "0.0\t1.0\n" * 250_000}, as_zip=declared)
    test = cm.read_nhtsa_test(path)
    read = []
    original = zipfile.ZipExtFile.read

    def spy(self, n=-1):
        data = original(self, n)
        read.append(len(data))
        return data

    monkeypatch.setattr(zipfile.ZipExtFile, "read", spy)
    with pytest.raises(
        ValueError,
        match=r"v99999.001 in .* is 2,000,000 bytes, more than the "
        r"1,000,000 bytes a file of an NHTSA test may have",
    ):
        test.signal(1)
    assert sum(read) <= 1_000_001


def test_a_zip_of_too_many_files(tmp_path, monkeypatch):
    monkeypatch.setattr(cm.nhtsa, "MAX_MEMBERS", 3)
    path = _synthetic(tmp_path, files={1: "0\t0\n", 2: "0\t0\n", 3: "0\t0\n"}, as_zip=True)
    with pytest.raises(ValueError, match=r"holds 4 files, more than the 3 an NHTSA test may have"):
        cm.read_nhtsa_test(path)


def _shipped_members():
    with zipfile.ZipFile(SHIPPED) as archive:
        return {name: archive.read(name) for name in archive.namelist()}


def _write_zip(path, members):
    with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as archive:
        for name, data in members.items():
            archive.writestr(name, data)
    return path


def test_an_ev5_cut_at_a_line_boundary_is_refused(tmp_path):
    members = _shipped_members()
    lines = members["v10146.EV5"].decode("latin-1").splitlines(keepends=True)
    members["v10146.EV5"] = "".join(lines[:120]).encode("latin-1")  # 71 of the 174 cells
    with pytest.raises(
        ValueError,
        match=r"v10146.EV5 ends at line 120 without its "
        r"'----- END -----' line: the file is cut short",
    ):
        cm.read_nhtsa_test(_write_zip(tmp_path / "cut.zip", members))


def test_the_number_of_curves_must_match_the_records(tmp_path):
    _synthetic(tmp_path / "right", test=ev5_test_record(curves=1))
    assert len(cm.read_nhtsa_test(tmp_path / "right").channels) == 1
    _synthetic(tmp_path / "wrong", test=ev5_test_record(curves=2))
    with pytest.raises(
        ValueError,
        match=r"v99999.EV5, line 4, field 19 \(TOTCRV.*lists 2 "
        r"channels but the EV5 holds 1 INSTRUMENTATION records",
    ):
        cm.read_nhtsa_test(tmp_path / "wrong")


def test_a_channel_or_vehicle_listed_twice_is_refused(tmp_path):
    record = channel_record(10, 0, "LC", "LC0101", "XG", "NWT", "BARRIER A-01 Fx")
    _synthetic(tmp_path / "cell", channels=[record, record])
    with pytest.raises(
        ValueError,
        match=r"v99999.EV5, line 9: channel 10 again \(its first "
        r"INSTRUMENTATION record is on line 8\)",
    ):
        cm.read_nhtsa_test(tmp_path / "cell")
    _synthetic(tmp_path / "car", vehicles=[vehicle_record(), vehicle_record(mass_kg=900.0)])
    with pytest.raises(ValueError, match=r"v99999.EV5, line 7: vehicle 1 again"):
        cm.read_nhtsa_test(tmp_path / "car")


def test_two_members_of_one_name_are_ambiguous(tmp_path):
    members = _shipped_members()
    members["aaa/v10146.093"] = b"0.0\t0.0\n" * 3500
    with pytest.raises(
        ValueError,
        match=r"holds two files named 'v10146.093' \('v10146.093' "
        r"and 'aaa/v10146.093'\)",
    ):
        cm.read_nhtsa_test(_write_zip(tmp_path / "two.zip", members))


def test_the_test_numbers_of_comment_and_file_name_must_agree(tmp_path):
    ev5 = ev5_text(ev5_test_record(), [vehicle_record()], [], test_number=12345)
    ev5 = ev5.replace(
        "----- END -----", channel_record(1, 1, "AC", "A", "XG", "G'S", "X") + "\n----- END -----"
    )
    write_test(tmp_path / "mixed", ev5, {}, stem="v99999")
    with pytest.raises(
        ValueError,
        match=r"v99999.EV5: its comment says Test Number 12345 but "
        r"the file is named for test 99999",
    ):
        cm.read_nhtsa_test(tmp_path / "mixed")
    write_test(tmp_path / "named", ev5, {}, stem="crash")  # no number in the name
    assert cm.read_nhtsa_test(tmp_path / "named").number == 12345
    write_test(tmp_path / "padded", ev5.replace("12345", "07292"), {}, stem="v07292")
    assert cm.read_nhtsa_test(tmp_path / "padded").number == 7292


def test_a_missing_channel_is_named_as_the_test_names_its_files(tmp_path):
    ev5 = ev5_text(
        ev5_test_record(),
        [vehicle_record()],
        [channel_record(1, 1, "AC", "FLLR", "XG", "G'S", "LEFT REAR SEAT X")],
        test_number=7292,
    )
    write_test(tmp_path, ev5, {}, stem="v07292")
    with pytest.raises(ValueError, match=r"its file v07292.001 is not in"):
        cm.read_nhtsa_test(tmp_path).signal(1)


def _vehicle_with(**change):
    return [vehicle_record(**change)]


@pytest.mark.parametrize(
    "change, match",
    [
        (
            dict(mass_kg="nan"),
            r"field 11 \(VEHTWT \[kg\]\): VEHTWT must be positive and finite, "
            r"got nan kg",
        ),
        (dict(mass_kg="inf"), r"VEHTWT must be positive and finite, got inf kg"),
        (dict(mass_kg=-1719), r"VEHTWT must be positive and finite, got -1719.0 kg"),
        (dict(mass_kg=0), r"VEHTWT must be positive and finite, got 0.0 kg"),
        (
            dict(speed_kmh="1e400"),
            r"field 42 \(VEHSPD \[km/h\]\): VEHSPD must be non-negative "
            r"and finite, got inf m/s",
        ),
        (dict(speed_kmh=-57.09), r"VEHSPD must be non-negative and finite, got -15.858"),
        (dict(speed_kmh="nan"), r"VEHSPD must be non-negative and finite, got nan m/s"),
        (dict(speed_kmh=400), r"VEHSPD must lie between 0 and 100 m/s"),
        (
            dict(pdof_deg=999),
            r"field 44 \(PDOF \[deg\]\): PDOF must lie within \+-360 degrees, "
            r"got 999.0 deg",
        ),
        (dict(pdof_deg="nan"), r"PDOF must lie within \+-360 degrees, got nan deg"),
        (
            dict(width_mm=57.09),
            r"field 15 \(VEHWID \[mm\]\): VEHWID must be 0 \(not recorded\) "
            r"or between 0.3 and 30 m \(a vehicle's\), got 0.05709 m",
        ),
        (dict(wheelbase_mm=2.825), r"field 13 \(wheelbase \[mm\]\): wheelbase must be 0"),
        (dict(damage_length_mm=-5), r"field 55 \(LENCNT \[mm\]\): LENCNT must be non-negative"),
        (dict(max_crush_mm="nan"), r"field 57 \(CRHDST \[mm\]\): CRHDST must be non-negative"),
        (dict(profile_mm=(1, 2, "inf", 4, 5, 6)), r"field 50 \(DPD3 \[mm\]\): DPD3 must be finite"),
    ],
)
def test_vehicle_values_out_of_range_are_refused(tmp_path, change, match):
    _synthetic(tmp_path, vehicles=_vehicle_with(**change))
    with pytest.raises(ValueError, match=r"^v99999.EV5, line 6, .*" + match):
        cm.read_nhtsa_test(tmp_path)


def test_a_closing_speed_out_of_range_is_refused(tmp_path):
    _synthetic(tmp_path, test=ev5_test_record(closing_speed_kmh=-50.0))
    with pytest.raises(
        ValueError,
        match=r"line 4, field 15 \(closing speed \[km/h\]\): closing "
        r"speed must be non-negative",
    ):
        cm.read_nhtsa_test(tmp_path)


def test_values_nhtsa_leaves_unrecorded_and_negative_depths_read_as_data(tmp_path):
    # a point in front of the reference line is recorded as a negative depth (-33 and -16 mm
    # at DPD1 of a real vehicle-to-vehicle test); 0 is "not recorded" for width and wheelbase
    vehicles = [
        vehicle_record(profile_mm=(-33, 120, 240, 250, 130, -16), pdof_deg=30),
        vehicle_record(number=2, speed_kmh=0.0, width_mm=0, wheelbase_mm=0),
    ]
    _synthetic(tmp_path, vehicles=vehicles)
    test = cm.read_nhtsa_test(tmp_path)
    struck, at_rest = test.vehicles
    np.testing.assert_allclose(struck.crush_profile, [-0.033, 0.12, 0.24, 0.25, 0.13, -0.016])
    assert struck.pdof == pytest.approx(math.pi / 6, rel=1e-12)
    assert at_rest.impact_speed == 0.0 and at_rest.width == 0.0 and at_rest.wheelbase == 0.0
    car = cm.DamagedVehicle(
        struck.mass, 50e3, 400e3, struck.crush_profile, struck.damage_length, struck.pdof * 0
    )
    assert car.crush_energy > 0.0


def test_a_record_with_exactly_its_fields_reads_and_one_fewer_does_not(tmp_path):
    lines = _ev5_lines()
    lines[5] = "|".join(lines[5].split("|")[:57])
    write_test(tmp_path / "exact", "\n".join(lines), {})
    assert cm.read_nhtsa_test(tmp_path / "exact").vehicle(1).max_crush == 0.4
    lines[5] = "|".join(lines[5].split("|")[:56])
    write_test(tmp_path / "short", "\n".join(lines), {})
    with pytest.raises(ValueError, match=r"expected at least 57 '\|'-separated fields, got 56"):
        cm.read_nhtsa_test(tmp_path / "short")


def test_the_description_is_field_20_and_a_comment_follows_it(tmp_path):
    _synthetic(
        tmp_path,
        channels=[
            channel_record(
                1, 1, "AC", "FLLR", "XG", "G'S", "LEFT REAR SEAT X", comment="NO COMMENTS"
            )
        ],
    )
    row = cm.read_nhtsa_test(tmp_path).channels.iloc[0]
    assert row["description"] == "LEFT REAR SEAT X" and row["comment"] == "NO COMMENTS"


@pytest.mark.parametrize(
    "encoding, match", [("utf-16", "holds UTF-16 text"), ("utf-16-be", "holds NUL bytes")]
)
def test_an_ev5_in_another_encoding_says_so(tmp_path, encoding, match):
    _synthetic(tmp_path)
    ev5 = tmp_path / "v99999.EV5"
    ev5.write_bytes(ev5.read_text().encode(encoding))
    with pytest.raises(ValueError, match=f"v99999.EV5 {match}, not the ASCII text"):
        cm.read_nhtsa_test(tmp_path)
    ev5.write_bytes(b"\xef\xbb\xbf" + ev5.read_bytes().decode(encoding).encode())  # UTF-8 BOM
    assert cm.read_nhtsa_test(tmp_path).number == 99999


def test_a_utf16_channel_file_says_so(tmp_path):
    test = _one_channel_test(tmp_path, "0.0\t1.0\n".encode("utf-16"))
    with pytest.raises(ValueError, match=r"v99999.001 holds NUL bytes \(UTF-16 text"):
        test.signal(1)


def test_a_sample_beyond_the_finite_numbers_names_its_line(tmp_path):
    test = _one_channel_test(tmp_path / "a", "0.0\t1.0\n0.1\t1e999\n")
    with pytest.raises(
        ValueError,
        match=r"v99999.001, line 2: value '1e999' is beyond the "
        r"largest finite number",
    ):
        test.signal(1)
    test = _one_channel_test(tmp_path / "b", "0.0\t1.0\n0.1\t1e308\n")  # finite in g, not in SI
    with pytest.raises(
        ValueError,
        match=r"v99999.001, line 2: the value 1e\+308 G'S is inf "
        r"m/s\^2 in SI",
    ):
        test.signal(1)


def test_the_channel_whose_time_base_differs_is_the_one_named(tmp_path):
    ev5 = ev5_text(
        ev5_test_record(),
        [vehicle_record()],
        [channel_record(n, 1, "AC", "FLLR", "XG", "G'S", f"X{n}") for n in (1, 2, 3)],
    )
    good, short = "0.0\t1.0\n0.1\t1.0\n0.2\t1.0\n", "0.0\t1.0\n0.1\t1.0\n"
    write_test(tmp_path, ev5, {1: short, 2: good, 3: good})
    with pytest.raises(
        ValueError,
        match=r"v99999.001 has a time column different from "
        r"v99999.002's \(2 samples from 0.0 to 0.1 s against 3 samples from 0.0 "
        r"to 0.2 s, shared by 2 of the 3 channels\)",
    ):
        cm.read_nhtsa_test(tmp_path).signals([1, 2, 3])


def test_files_without_a_final_newline_read_together(tmp_path):
    test = _two_channels(tmp_path, "0.0\t3.0\n0.1\t4.0")
    (tmp_path / "v99999.001").write_text("0.0\t1.0\n0.1\t2.0")
    time_, values, _ = cm.read_nhtsa_test(tmp_path).signals([1, 2])
    np.testing.assert_array_equal(time_, [0.0, 0.1])
    np.testing.assert_allclose(values, np.array([[1.0, 2.0], [3.0, 4.0]]) * G, rtol=1e-15)
    assert test.signal(2).values.size == 2


def test_an_empty_path_is_not_the_current_folder(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    _synthetic(tmp_path)
    for empty in ("", "  "):
        with pytest.raises(ValueError, match="path must name an NHTSA test .*got ''|got '  '"):
            cm.read_nhtsa_test(empty)


def _patched(data, old, new):
    assert data.count(old) == 1
    return data.replace(old, new)


def test_a_damaged_member_is_a_value_error_naming_it(tmp_path):
    path = _synthetic(tmp_path, files={1: "0.0\t1.0\n" * 2000}, as_zip=True)
    data = bytearray(path.read_bytes())
    with zipfile.ZipFile(path) as archive:
        info = archive.getinfo("v99999.001")
    start = info.header_offset + 30 + len(info.filename) + len(info.extra)
    data[start + 10 : start + 30] = b"\xff" * 20  # corrupt the deflate stream
    path.write_bytes(bytes(data))
    test = cm.read_nhtsa_test(path)
    with pytest.raises(ValueError, match=r"member 'v99999.001' of .* cannot be decompressed"):
        test.signal(1)


def test_an_encrypted_member_is_a_value_error_naming_it(tmp_path):
    path = _synthetic(tmp_path, as_zip=True)
    with zipfile.ZipFile(path) as archive:
        info = archive.getinfo("v99999.001")
    data = bytearray(path.read_bytes())
    data[info.header_offset + 6] |= 0x1  # the local header's "encrypted" flag
    central = data.index(b"PK\x01\x02")
    while data[central + 46 : central + 56] != b"v99999.001":
        central = data.index(b"PK\x01\x02", central + 4)
    data[central + 8] |= 0x1  # and the central directory's
    path.write_bytes(bytes(data))
    test = cm.read_nhtsa_test(path)
    with pytest.raises(ValueError, match=r"member 'v99999.001' of .* is encrypted"):
        test.signal(1)


def test_an_ev5_named_unlike_its_channel_files(tmp_path):
    _synthetic(tmp_path / "other", stem="v99999")
    (tmp_path / "other" / "v99999.EV5").rename(tmp_path / "other" / "test.EV5")
    with pytest.raises(
        ValueError,
        match=r"the channel files are named v99999.NNN \(1 files\), "
        r"not test.NNN as the EV5 test.EV5 is",
    ):
        cm.read_nhtsa_test(tmp_path / "other")
    _synthetic(tmp_path / "case", stem="v99999")
    (tmp_path / "case" / "v99999.EV5").rename(tmp_path / "case" / "V99999.EV5")
    np.testing.assert_allclose(cm.read_nhtsa_test(tmp_path / "case").signal(1).values, [G, 2 * G])


def test_files_of_another_test_beside_are_not_its_channels(tmp_path):
    ev5 = ev5_text(
        ev5_test_record(),
        [vehicle_record()],
        [channel_record(n, 1, "AC", "FLLR", "XG", "G'S", f"X{n}") for n in (1, 2)],
    )
    write_test(tmp_path, ev5, {1: "0.0\t1.0\n"})
    (tmp_path / "v88888.002").write_text("0.0\t5.0\n")
    test = cm.read_nhtsa_test(tmp_path)
    assert test.channels["file"].tolist() == ["v99999.001", None]


# ---------------------------------------------------------------------------
# the fast path (issue 26): the zip's members inflated at their offsets, parsed as one text


# isal is the optional [fast] extra (requirements.txt installs it; the floors job does not):
# where it is installed the reader must use it, and both inflaters must give the same numbers
_INFLATERS = ["zlib"] + (["isal"] if importlib.util.find_spec("isal") is not None else [])


@pytest.mark.parametrize("inflate", _INFLATERS)
def test_the_fast_path_gives_every_channel_as_a_plain_parse_does(inflate, monkeypatch):
    if inflate == "zlib":
        monkeypatch.setattr(cm.nhtsa, "_INFLATE", zlib)
    else:
        assert cm.nhtsa._INFLATE.__name__.startswith("isal")  # isal installed: the reader uses it
    camry = cm.read_nhtsa_test(SHIPPED)
    numbers = [int(n) for n in camry.channels["number"][camry.channels["file"].notna()]]
    time_, values, _ = camry.signals(numbers)
    with zipfile.ZipFile(SHIPPED) as archive:  # the standard library's reader, file by file
        for row, number in enumerate(numbers):
            name = camry.channels["file"][camry.channels["number"] == number].item()
            plain = np.loadtxt(io.BytesIO(archive.read(name)), delimiter="\t")
            factor = (
                G
                if camry.channels["units"][camry.channels["number"] == number].item() == ("G'S")
                else 1.0
            )
            np.testing.assert_array_equal(time_, plain[:, 0])
            np.testing.assert_array_equal(values[row], plain[:, 1] * factor)
    assert len(numbers) == 178


def test_a_bomb_that_declares_a_small_size_is_inflated_no_further_than_the_limit(
    tmp_path, monkeypatch
):
    monkeypatch.setattr(cm.nhtsa, "MAX_FILE_BYTES", 1_000_000)
    path = _synthetic(tmp_path, files={1: "0.0\t1.0\n" * 250_000}, as_zip=True)
    data = bytearray(path.read_bytes())
    with zipfile.ZipFile(path) as archive:
        info = archive.getinfo("v99999.001")
    central = data.index(b"PK\x01\x02")
    while data[central + 46 : central + 56] != b"v99999.001":
        central = data.index(b"PK\x01\x02", central + 4)
    data[central + 24 : central + 28] = (16).to_bytes(4, "little")  # declares 16 bytes
    path.write_bytes(bytes(data))
    test = cm.read_nhtsa_test(path)
    inflated = []
    original = cm.nhtsa._INFLATE.decompressobj

    class Spy:
        def __init__(self, *args):
            self.inner = original(*args)

        def decompress(self, packed, limit=0):
            out = self.inner.decompress(packed, limit)
            inflated.append(len(out))
            return out

        @property
        def eof(self):
            return self.inner.eof

    monkeypatch.setattr(
        cm.nhtsa, "_INFLATE", types.SimpleNamespace(decompressobj=Spy, error=zlib.error)
    )
    with pytest.raises(ValueError, match=r"v99999.001 in .* is 1,000,001 bytes, more than the"):
        test.signal(1)
    assert inflated == [1_000_001] and info.file_size == 2_000_000


@pytest.mark.parametrize("where", ["data", "crc"])
def test_a_member_whose_bytes_differ_from_its_crc_is_refused(tmp_path, where):
    path = tmp_path / "v99999ascii.zip"
    _synthetic(tmp_path / "folder")
    with zipfile.ZipFile(path, "w", zipfile.ZIP_STORED) as archive:  # stored: bytes as they are
        for file in sorted((tmp_path / "folder").iterdir()):
            archive.write(file, file.name)
    data = bytearray(path.read_bytes())
    with zipfile.ZipFile(path) as archive:
        info = archive.getinfo("v99999.001")
    if where == "data":
        start = info.header_offset + 30 + len(info.filename) + len(info.extra)
        data[start] = ord("7")  # "0.0" -> "7.0": a flipped bit on the disk
    else:
        central = data.index(b"PK\x01\x02")
        while data[central + 46 : central + 56] != b"v99999.001":
            central = data.index(b"PK\x01\x02", central + 4)
        data[central + 16] ^= 0xFF
    path.write_bytes(bytes(data))
    with pytest.raises(
        ValueError, match=r"member 'v99999.001' of .* cannot be decompressed \(its size or CRC-32"
    ):
        cm.read_nhtsa_test(path).signal(1)


def test_a_zip_cut_inside_a_member_is_refused(tmp_path):
    path = _synthetic(tmp_path, files={1: "0.0\t1.0\n" * 2000}, as_zip=True)
    with zipfile.ZipFile(path) as archive:
        info = archive.getinfo("v99999.001")
    test = cm.read_nhtsa_test(path)
    data = path.read_bytes()
    start = info.header_offset + 30 + len(info.filename) + len(info.extra)
    path.write_bytes(data[: start + info.compress_size // 2])
    with pytest.raises(ValueError, match=r"member 'v99999.001' of .* \(the zip ends inside it\)"):
        test.signal(1)


def test_an_ev5_of_two_test_records_is_refused(tmp_path):
    ev5 = ev5_text(
        ev5_test_record() + "\n" + ev5_test_record(closing_speed_kmh=30.0),
        [vehicle_record()],
        [channel_record(1, 1, "AC", "FLLR", "XG", "G'S", "LEFT REAR SEAT X")],
    )
    write_test(tmp_path, ev5, {1: "0.0\t1.0\n"})
    with pytest.raises(
        ValueError,
        match=r"v99999.EV5, line 5: a second TEST record \(the first is on line 4\): an EV5 "
        r"describes one test",
    ):
        cm.read_nhtsa_test(tmp_path)


def test_a_long_line_of_a_finite_number_is_refused_too(tmp_path):
    # 0.111... with 70,000 digits is a finite number that the parser would accept
    test = _one_channel_test(tmp_path, "0.0\t1.0\n0.1\t0." + "1" * 70_000 + "\n")
    with pytest.raises(ValueError, match=r"v99999.001, line 2: 70,006 characters, more than the"):
        test.signal(1)


# ----------------------------------------------------------------------
# the fixed-point fast path of the channel files (issue 26): the same numbers as a
# correctly rounding parser (Python's float) and as the general path, or the general path


def _fixed_point_files(rng, files=5, lines=400):
    """Channel texts as NHTSA writes them: time and value with six decimals; the values
    with 1 to 7 integer digits (some after leading zeros), either sign, and -0.000000: each
    fits the 16 bytes the fast path reads from a value's newline back."""
    times = [f"{t:.6f}" for t in -0.05 + 1e-4 * np.arange(lines)]
    texts = []
    for _ in range(files):
        digits = rng.integers(1, 6, lines)
        integer = [int(rng.integers(0, 10**d)) for d in digits]
        decimals = rng.integers(0, 10**6, lines)
        signs = rng.choice(["", "-"], lines)
        padding = rng.choice(["", "0", "00"], lines, p=[0.8, 0.1, 0.1])
        values = [f"{s}{p}{i}.{f:06d}" for s, p, i, f in zip(signs, padding, integer, decimals)]
        values[:4] = ["-0.000000", "0.000000", "-9999999.999999", "99999999.999999"]
        texts.append([list(times), values])
    return texts


def _blobs(texts):
    return ["".join(f"{t}\t{v}\n" for t, v in zip(*text)).encode() for text in texts]


def _parse_fixed_point(blobs, names):
    """The fast path alone on these files: time and values, or None for the general path."""
    return cm.nhtsa._fixed_point_joined(*cm.nhtsa._joined(blobs), names)


def _bits(array):
    return np.ascontiguousarray(array, np.float64).view(np.uint64)


def test_fixed_point_texts_read_as_the_nearest_doubles(monkeypatch):
    rng = np.random.default_rng(26)
    texts = _fixed_point_files(rng)
    blobs, names = _blobs(texts), [f"v1.{k:03d}" for k in range(len(texts))]
    general_path = cm.nhtsa._parse_general

    def not_here(*args):
        raise AssertionError("fixed-point files, the time column too, take no general path")

    monkeypatch.setattr(cm.nhtsa, "_parse_general", not_here)
    fast = _parse_fixed_point(blobs, names)
    monkeypatch.setattr(cm.nhtsa, "_parse_general", general_path)
    assert fast is not None  # these are the texts the fast path reads
    time_, values = fast
    expected_time = np.array([float(t) for t in texts[0][0]])
    expected = np.array([[float(v) for v in text[1]] for text in texts])
    np.testing.assert_array_equal(_bits(time_), _bits(expected_time))
    np.testing.assert_array_equal(_bits(values), _bits(expected))  # -0.0 included
    assert np.signbit(values[:, 0]).all() and not np.signbit(values[:, 1]).any()
    general_time, general = cm.nhtsa._parse_general(blobs, names)  # pandas' parser
    np.testing.assert_array_equal(_bits(general_time), _bits(time_))
    np.testing.assert_array_equal(_bits(general), _bits(values))


def test_a_time_column_of_other_text_is_read_the_general_way_and_the_values_fast():
    rng = np.random.default_rng(27)
    texts = _fixed_point_files(rng, lines=60)
    for text in texts:  # four decimals, as some tests write the time
        text[0] = [f"{t:.4f}" for t in -0.05 + 1e-4 * np.arange(60)]
    blobs, names = _blobs(texts), [f"v1.{k:03d}" for k in range(len(texts))]
    fast = _parse_fixed_point(blobs, names)
    assert fast is not None
    general = cm.nhtsa._parse_general(blobs, names)
    for got, want in zip(fast, general):
        np.testing.assert_array_equal(_bits(got), _bits(want))
    np.testing.assert_array_equal(_bits(fast[0]), _bits(np.array([float(t) for t in texts[0][0]])))


@pytest.mark.parametrize(
    "value",
    [
        "1.5e-3",  # an exponent
        "0.12345",  # five decimals
        "1.0000000",  # seven
        "+1.000000",
        " 1.000000",
        "1.000000\r",
        "123456789.000000",  # nine integer digits: more than the window holds
        ".500000",
        "-.500000",
        "1",
        "12345678",  # no point, as long as a fixed-point value: the point is checked
        "-1234567",
        "1234567.",
    ],
)
@pytest.mark.parametrize("file", [0, 2, 4])
def test_other_numbers_take_the_general_path_and_read_as_before(value, file):
    rng = np.random.default_rng(29)
    texts = _fixed_point_files(rng, lines=50)
    texts[file][1][17] = value
    blobs, names = _blobs(texts), [f"v1.{k:03d}" for k in range(len(texts))]
    assert _parse_fixed_point(blobs, names) is None
    time_, values = cm.nhtsa._parse_channels(blobs, names)
    assert values[file, 17] == float(value)
    expected = np.array([[float(v) for v in text[1]] for text in texts])
    np.testing.assert_array_equal(_bits(values), _bits(expected))


@pytest.mark.parametrize(
    "change",
    [
        lambda texts: texts[3][0].__setitem__(5, "-0.0496"),  # the same time, other text
        lambda texts: texts[3][0].__setitem__(5, "-0.049700"),  # another time, as long
        lambda texts: texts[4][0].__setitem__(49, "9.999999"),
        lambda texts: texts[3][0].__setitem__(5, "-0.049600 "),
        lambda texts: texts[1][1].__setitem__(9, "1.2.3456"),  # not a number
        # a character for the point whose byte, '0' off, is a digit's (less than 10)
        lambda texts: texts[1][1].__setitem__(9, "7/250000"),
        lambda texts: texts[0][1].__setitem__(9, "-7,250000"),
        lambda texts: texts[0][0].__setitem__(9, "-0/049100"),  # the first file's time
        lambda texts: texts[0][0].__setitem__(7, "-0.04930"),  # read by the general path
        lambda texts: texts[0][0].__setitem__(7, "-4.93e-2"),
        lambda texts: texts[4][1].__setitem__(49, ""),  # an empty value
        lambda texts: texts[2][1].__setitem__(0, "-"),
        lambda texts: texts[2].__setitem__(0, texts[2][0][:-1]),  # a line fewer
    ],
)
def test_any_other_text_gives_what_the_general_path_gives(change):
    rng = np.random.default_rng(30)
    texts = _fixed_point_files(rng, lines=50)
    change(texts)
    if len(texts[2][0]) < 50:
        texts[2][1] = texts[2][1][:-1]
    blobs, names = _blobs(texts), [f"v1.{k:03d}" for k in range(len(texts))]
    assert _parse_fixed_point(blobs, names) is None
    try:
        expected = cm.nhtsa._parse_general(blobs, names)
    except ValueError as error:
        with pytest.raises(ValueError) as raised:
            cm.nhtsa._parse_channels(blobs, names)
        assert str(raised.value) == str(error)
    else:
        for got, want in zip(cm.nhtsa._parse_channels(blobs, names), expected):
            np.testing.assert_array_equal(_bits(got), _bits(want))


@pytest.mark.parametrize("spacing", [1, 3, 8, 9, 25])
def test_the_newlines_are_found_however_close(spacing):
    rng = np.random.default_rng(spacing)
    text = rng.integers(32, 127, 10_000).astype(np.uint8)
    text[rng.integers(0, text.size, text.size // spacing)] = 10  # some words hold two or more
    text[::spacing] = 10
    data = np.concatenate([text, np.zeros(16, np.uint8)])
    np.testing.assert_array_equal(cm.nhtsa._newlines(data), np.flatnonzero(data == 10))


def test_reading_the_channels_allocates_little_beyond_what_it_returns():
    # A pass of the fast path writes its intermediate arrays in this thread's workspace and
    # allocates only its newlines and its gather of 32 bytes a line; the joined text is
    # this thread's buffer too.  Whatever a read allocates beyond its result is freed, and
    # large freed blocks go back to the system (their pages faulted in again the next
    # time): the peak of a second read, beyond its result, stays within a few passes'.
    import tracemalloc

    test = cm.read_nhtsa_test(SHIPPED)
    numbers = [int(n) for n in test.channels["number"][test.channels["file"].notna()]]
    test.signals(numbers)  # the workspace and the buffer, as a first read leaves them
    tracemalloc.start()
    try:
        time_, values, _ = test.signals(numbers)
        _, peak = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    result = time_.nbytes + values.nbytes  # 178 channels of 3,500 samples: 5 MB
    lines_a_pass = max(cm.nhtsa._CHUNK_LINES, time_.size)
    # the gather (32 bytes a line and one), the newlines (8 bytes a line) and the
    # positions of the words that hold them, and one member's bytes (at most 80 kB here)
    bound = 48 * (lines_a_pass + 1) + 80_000
    assert peak - result <= bound, (peak - result, bound)


def test_a_pass_too_large_for_the_workspace_reads_the_same_and_is_not_kept(monkeypatch):
    rng = np.random.default_rng(31)
    texts = _fixed_point_files(rng, lines=300)
    blobs, names = _blobs(texts), [f"v1.{k:03d}" for k in range(len(texts))]
    kept = cm.nhtsa._Workspace()
    monkeypatch.setattr(cm.nhtsa, "_workspace", lambda: kept)
    monkeypatch.setattr(cm.nhtsa, "_WORKSPACE_BYTES", 1023)  # less than any array's 1024 items
    fast = _parse_fixed_point(blobs, names)
    assert fast is not None and not kept._arrays  # every array new, none kept
    for got, want in zip(fast, cm.nhtsa._parse_general(blobs, names)):
        np.testing.assert_array_equal(_bits(got), _bits(want))
    monkeypatch.setattr(cm.nhtsa, "_WORKSPACE_BYTES", 8 * 2**20)
    again = _parse_fixed_point(blobs, names)  # now kept, and reused: the same numbers
    assert kept._arrays and _parse_fixed_point(blobs, names) is not None
    for got, want in zip(again, fast):
        np.testing.assert_array_equal(_bits(got), _bits(want))


def _with_local_extra(path, extra_length):
    """The zip again, each local header with an extra field of ``extra_length`` bytes that the
    central directory does not record (zip writers differ there: NHTSA's local fields are 4
    bytes longer than its central ones): the local header is then longer than its record."""
    import struct

    out, central = bytearray(), bytearray()
    with zipfile.ZipFile(path) as archive:
        raw = path.read_bytes()
        for info in archive.infolist():
            start = info.header_offset + 30 + len(info.filename) + len(info.extra)
            start += int.from_bytes(
                raw[info.header_offset + 28 : info.header_offset + 30], "little"
            )
            start -= len(info.extra)
            packed = raw[start : start + info.compress_size]
            name = info.filename.encode()
            extra = struct.pack("<HH", 0x5455, extra_length - 4) + b"\0" * (extra_length - 4)
            fields = (20, 0, info.compress_type, 0, 0, info.CRC, len(packed), info.file_size)
            central += struct.pack("<4s2H4H3L5H2L", b"PK\x01\x02", 20, *fields, len(name),
                                   0, 0, 0, 0, 0, len(out)) + name  # fmt: skip
            out += struct.pack("<4s5H3L2H", b"PK\x03\x04", *fields, len(name), len(extra))
            out += name + extra + packed
    count = len(archive.infolist())
    end = struct.pack("<4s4H2LH", b"PK\x05\x06", 0, 0, count, count, len(central), len(out), 0)
    path.write_bytes(bytes(out + central + end))
    return path


@pytest.mark.parametrize("extra_length", [28, 200])  # within the read's slack, and beyond it
def test_a_local_header_longer_than_its_record_reads_the_same(tmp_path, extra_length):
    files = {1: "".join(f"{k * 1e-4:.6f}\t{k % 97 - 40.5:.6f}\n" for k in range(3000))}
    plain = cm.read_nhtsa_test(_synthetic(tmp_path / "a", files=files, as_zip=True))
    longer = _with_local_extra(_synthetic(tmp_path / "b", files=files, as_zip=True), extra_length)
    with zipfile.ZipFile(longer) as archive:  # the zip is as zipfile reads it
        assert archive.testzip() is None
    test = cm.read_nhtsa_test(longer)
    for got, want in zip(test.signal(1), plain.signal(1)):
        np.testing.assert_array_equal(got, want)


def test_the_joined_files_grow_past_what_they_were_expected_to_hold(monkeypatch):
    # a folder's files are not sized before they are read (and a zip's declared sizes are a
    # hint until each member is checked): the buffer grows to hold them, the old one copied
    work = cm.nhtsa._Workspace()  # no buffer kept yet
    monkeypatch.setattr(cm.nhtsa, "_workspace", lambda: work)
    blobs = [bytes([65 + k]) * (700_000 + k) for k in range(3)]  # 2.1 MB, the last unended
    buffer, lengths = cm.nhtsa._joined(iter(blobs), size=1000)
    assert lengths == [len(blob) + 1 for blob in blobs]
    assert cm.nhtsa._split(buffer, lengths) == [blob + b"\n" for blob in blobs]
    assert work.text is buffer  # kept for the next test's files
