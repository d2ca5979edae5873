"""Reading an EV5 the fast way gives what the plain way gives, from zips of every kind.

Two shortcuts of :func:`crashmodel.read_nhtsa_test`, each checked against an
independent reading: the INSTRUMENTATION records read column by column
(against the record-by-record reading, which also names the first bad record),
and the channel table built from arrays (against the frame of one
``pandas.Series`` a column, built here from the EV5's text).  The zips, plain
and unusual, are read as zipfile reads them, or refused with its words.
"""

import contextlib
import io
import struct
import warnings
import zipfile

import numpy as np
import pandas as pd
import pytest
from _nhtsa_files import channel_record, ev5_test_record, ev5_text, vehicle_record, write_test
from _paper import WARNINGS_ARE_ERRORS

import crashmodel as cm
from crashmodel import nhtsa

pytestmark = WARNINGS_ARE_ERRORS

SHIPPED = cm.shipped_test_path()
FIELDS = ("filename", "flag_bits", "compress_type", "CRC", "compress_size", "file_size")
FIELDS += ("header_offset", "extra")


def _infos(infos):
    return [tuple(getattr(info, f) for f in FIELDS) for info in infos]


def _zipfile_infos(path):
    with zipfile.ZipFile(path) as archive:
        return _infos(archive.infolist())


def _ev5(channels=None, test_number=99999):
    channels = channels or [channel_record(1, 1, "AC", "FLLR", "XG", "G'S", "LEFT REAR SEAT X")]
    return ev5_text(ev5_test_record(), [vehicle_record()], channels, test_number=test_number)


def _zip(path, members, comment=b"", member_comment=b"", extra=b"", stream=False):
    """A zip of ``members`` (name -> bytes) written by zipfile, with what is asked added."""
    buffer = io.BytesIO()
    target = _Unseekable(buffer) if stream else buffer
    with zipfile.ZipFile(target, "w", zipfile.ZIP_DEFLATED) as archive:
        for name, data in members.items():
            info = zipfile.ZipInfo(name)
            info.compress_type = zipfile.ZIP_DEFLATED
            info.comment, info.extra = member_comment, extra
            archive.writestr(info, data)
        archive.comment = comment
    path.write_bytes(buffer.getvalue())
    return path


class _Unseekable(io.RawIOBase):
    """A stream zipfile cannot seek back in: it writes data descriptors after the members."""

    def __init__(self, buffer):
        self.buffer = buffer

    def writable(self):
        return True

    def write(self, data):
        return self.buffer.write(data)

    def seekable(self):
        return False

    def tell(self):
        return self.buffer.tell()


def _members():
    return {"v99999.EV5": _ev5().encode(), "v99999.001": b"0.0\t1.0\n0.1\t2.0\n"}


def _written(tmp_path):
    car = cm.LinearCrushModel(1500.0, 1500.0 * 30.0**2, 2.0)
    return cm.write_nhtsa_test(tmp_path / "v00007ascii.zip", car, 15.0, number=7)


# ----------------------------------------------------------------------
# the central directory


KINDS = ["shipped", "written", "subfolder", "descriptors", "extras", "names of three lengths"]


@pytest.mark.parametrize("kind", KINDS)
def test_a_zip_of_every_plain_kind_reads_as_zipfile_lists_it(tmp_path, kind):
    if kind == "shipped":
        path = SHIPPED  # Info-ZIP's extra fields (UT and ux) on every member
    elif kind == "written":
        path = _written(tmp_path)  # zipfile's, no extra fields
    elif kind == "subfolder":
        members = {"test/": b"", **{f"test/{k}": v for k, v in _members().items()}}
        path = _zip(tmp_path / "sub.zip", members)
    elif kind == "descriptors":  # sizes and CRC after each member; the directory says them too
        path = _zip(tmp_path / "descriptors.zip", _members(), stream=True)
    elif kind == "names of three lengths":  # 10, 8, 10 and 12: four records of the first's
        members = {**_members(), "a1234567": b"x", "b12345678901": b"y"}
        path = _zip(tmp_path / "lengths.zip", dict(sorted(members.items(), key=_longest_last)))
    else:  # NTFS times and an empty extended timestamp, whole records of the plain kinds
        extra = struct.pack("<HH", 0x000A, 4) + b"abcd" + struct.pack("<HH", 0x5455, 0)
        path = _zip(tmp_path / "extras.zip", _members(), extra=extra)
    listed = [info for info in _zipfile_infos(path) if not info[0].endswith("/")]
    assert _infos(nhtsa._Archive(path)._infos.values()) == listed
    if kind == "descriptors":
        assert all(info[1] & 0x8 for info in listed)
    if kind != "shipped":
        assert cm.read_nhtsa_test(path).signals([1])[1].shape[0] == 1


def _longest_last(item):
    return {10: 0, 8: 1, 12: 3}.get(len(item[0]), 2)


def _patch(data, offset, fmt, value):
    data[offset : offset + struct.calcsize(fmt)] = struct.pack(fmt, value)


def _end(data):
    return len(data) - 22  # the end record of a zip without a comment


def _first_central(data):
    return data.index(b"PK\x01\x02")


def _unusual(tmp_path, case):
    """A zip of an unusual kind, some of which zipfile reads and some it refuses."""
    path = tmp_path / f"{case}.zip"
    members = _members()
    if case == "comment":
        return _zip(path, members, comment=b"downloaded from NHTSA")
    if case == "member comment":
        return _zip(path, members, member_comment=b"a note")
    if case == "unicode path extra":  # 0x7075, which newer zipfiles read as the name
        return _zip(path, members, extra=struct.pack("<HH", 0x7075, 3) + b"\x01ab")
    if case == "corrupt extra":  # a record longer than the field: zipfile refuses it
        return _zip(path, members, extra=struct.pack("<HH", 0x5455, 9) + b"\x03abc")
    if case == "extra tail":  # 2 bytes after the last whole record
        return _zip(path, members, extra=struct.pack("<HH", 0x5455, 1) + b"\x03" + b"ab")
    if case == "non-ascii name":
        return _zip(path, {f"essai-é/{k}": v for k, v in members.items()})
    if case == "backslash":
        return _zip(path, {f"essai\\{k}": v for k, v in members.items()})
    if case == "empty":
        return _zip(path, {})
    if case == "zip64":
        limit = zipfile.ZIP_FILECOUNT_LIMIT
        zipfile.ZIP_FILECOUNT_LIMIT = 1  # zipfile writes zip64's end records beyond it
        try:
            return _zip(path, members)
        finally:
            zipfile.ZIP_FILECOUNT_LIMIT = limit
    if case == "nul in name":
        members["zzzz"] = b"x"
    data = bytearray(_zip(path, members).read_bytes())
    if case == "nul in name":  # zipfile cuts the name there
        data = bytearray(data.replace(b"zzzz", b"zz\x00z"))
    elif case == "comment past the end":  # the end record says 5 bytes follow; none do
        _patch(data, _end(data) + 20, "<H", 5)
    elif case == "prefixed":
        data[:0] = b"#!/bin/sh\nexit 0\n"  # a self-extractor's stub before the members
    elif case == "not a zip":
        data = bytearray(_ev5().encode())
    elif case == "second disk":
        _patch(data, _end(data) + 4, "<H", 1)
    elif case == "entries of one disk":
        _patch(data, _end(data) + 8, "<H", 1)
    elif case == "more entries than records":
        _patch(data, _end(data) + 8, "<H", 3)
        _patch(data, _end(data) + 10, "<H", 3)
    elif case == "fewer entries than records":
        _patch(data, _end(data) + 8, "<H", 1)
        _patch(data, _end(data) + 10, "<H", 1)
    elif case == "bad magic":
        _patch(data, _first_central(data), "<4s", b"PK\x01\x03")
    elif case == "future version":
        _patch(data, _first_central(data) + 6, "<B", 64)
    elif case == "record past the directory":
        _patch(data, _first_central(data) + 28, "<H", 1000)  # its name's length
    elif case == "empty after a stub":  # no members, and 20 bytes before the end record
        data = bytearray(_zip(path, {}).read_bytes())
        _patch(data, _end(data) + 16, "<L", 20)
        data[:0] = b"#" * 20
    elif case == "short directory":  # the end record names the directory's last 10 bytes
        size, offset = struct.unpack_from("<LL", data, _end(data) + 12)
        _patch(data, _end(data) + 12, "<L", 10)
        _patch(data, _end(data) + 16, "<L", offset + size - 10)
    elif case == "truncated":
        del data[_first_central(data) + 10 : _first_central(data) + 20]
    else:
        raise AssertionError(case)
    path.write_bytes(bytes(data))
    return path


def _outcome(path):
    """What reading the test gives: its members' records, or the error's message."""
    try:
        archive = nhtsa._Archive(path)
    except ValueError as error:
        return str(error)
    members = list(archive.members.items())  # in the zip's order
    try:
        test = cm.read_nhtsa_test(path)
    except ValueError as error:
        return members, str(error)
    return members, _infos(archive._infos.values()), test.number, len(test.channels)


UNUSUAL = [
    "comment",
    "member comment",
    "unicode path extra",
    "corrupt extra",
    "extra tail",
    "non-ascii name",
    "backslash",
    "nul in name",
    "comment past the end",
    "empty",
    "zip64",
    "prefixed",
    "not a zip",
    "second disk",
    "entries of one disk",
    "more entries than records",
    "fewer entries than records",
    "bad magic",
    "future version",
    "record past the directory",
    "short directory",
    "empty after a stub",
    "truncated",
]


def test_the_unusual_zips_read_or_fail_as_zipfile_says(tmp_path):
    # the cases above are what they say: zipfile reads some and refuses others
    said = {case: _outcome(_unusual(tmp_path, case)) for case in UNUSUAL}
    assert said["comment"][2:] == (99999, 1) and said["prefixed"][2:] == (99999, 1)
    assert "BadZipFile: 'Corrupt extra field 5455" in said["corrupt extra"]
    assert "BadZipFile: 'Bad magic number for central directory" in said["bad magic"]
    assert "NotImplementedError: 'zip file version 6.4" in said["future version"]
    assert "BadZipFile: 'File is not a zip file" in said["not a zip"]
    assert "found none" in said["empty"][1] and "found none" in said["empty after a stub"][1]
    assert [base for base, _ in said["non-ascii name"][0]] == ["v99999.EV5", "v99999.001"]
    assert ("zz", "zz") in said["nul in name"][0] and said["comment past the end"][2:] == (99999, 1)


# ----------------------------------------------------------------------
# the INSTRUMENTATION records


def _records(ev5):
    lines = nhtsa._lines(ev5, "v99999.EV5")
    return nhtsa._sections(lines, "v99999.EV5")["INSTRUMENTATION"]


def _shipped_ev5():
    with zipfile.ZipFile(SHIPPED) as archive:
        return archive.read("v10146.EV5").decode("latin-1")


COMMENTED = [
    channel_record(1, 1, "AC", "FLLR", "XG", "G'S", " LEFT X ", comment=" NO | COMMENTS "),
    channel_record(2, 1, "AC", "FLRR", "XG", "G'S", "RIGHT X"),
    channel_record(3, 0, " LC ", "LC01", "XG", "NWT", "A-01 Fx", comment=""),
]


ALL_COMMENTED = [
    channel_record(1, 1, "AC", "FLLR", "XG", "G'S", "LEFT X", comment=" NO COMMENTS "),
    channel_record(2, 0, "LC", "LC01", "XG", "NWT", "A-01 Fx", comment="GAIN | 2"),
]


@pytest.mark.parametrize("ev5", ["shipped", "commented", "all commented"])
def test_the_columns_are_the_records_read_one_by_one(ev5):
    # the shipped EV5: records of 20 fields; then records of 21 and 20, and of 21 and 22
    texts = {"commented": _ev5(COMMENTED), "all commented": _ev5(ALL_COMMENTED)}
    text = _shipped_ev5() if ev5 == "shipped" else texts[ev5]
    records = _records(text)
    files = {1: "v99999.001", 93: "v10146.093"}
    columns = nhtsa._instrumentation(records, files, "v99999.EV5")
    assert columns == nhtsa._instrumentation_rows(records, files, "v99999.EV5")
    if ev5 == "commented":
        assert columns["comment"] == ["NO | COMMENTS", "", ""]
        assert columns["description"][0] == "LEFT X" and columns["sensor"][2] == "LC"
    if ev5 == "all commented":
        assert columns["comment"] == ["NO COMMENTS", "GAIN | 2"]
    uniform = [
        channel_record(n, 1, "AC", "FLLR", "XG", "G'S", f"X{n}", comment=f"C{n}") for n in (1, 2)
    ]
    columns = nhtsa._instrumentation(_records(_ev5(uniform)), {}, "v99999.EV5")
    assert columns["comment"] == ["C1", "C2"] and columns["description"] == ["X1", "X2"]


@pytest.mark.parametrize(
    "first, second, message",
    [
        ("x", "-1", r"line 8: field 2 \(channel number \[-\]\) must be a number, got 'x'"),
        ("-1", "1|2", r"line 8, field 2 \(channel number\): must be 0 or more, got -1"),
        ("-2|1", "x", r"line 8, field 1 \(vehicle number\): must be 0 or more, got -2"),
        ("x|1", "1", r"line 8: field 1 \(vehicle number \[-\]\) must be a number, got 'x'"),
        ("5", "5", r"line 9: channel 5 again \(its first INSTRUMENTATION record is on line 8\)"),
    ],
)
def test_of_several_bad_records_the_first_is_named(tmp_path, first, second, message):
    def record(change):
        vehicle, _, number = change.rpartition("|")  # "vehicle|channel" or "channel"
        fields = channel_record(1, 1, "AC", "FLLR", "XG", "G'S", "X").split("|")
        fields[1] = number
        fields[0] = vehicle or fields[0]
        return "|".join(fields)

    short = "|".join(["0"] * 10)
    write_test(tmp_path, _ev5([record(first), record(second), short]), {})
    with pytest.raises(ValueError, match=message):
        cm.read_nhtsa_test(tmp_path)


# ----------------------------------------------------------------------
# the channel table


def _expected_channels(ev5, files):
    """The channel table as one pandas.Series a column, from the EV5's text read here."""
    lines = [line.removesuffix("\r") for line in ev5.split("\n")]
    start = lines.index("----- INSTRUMENTATION -----") + 1
    end = lines.index("----- END -----")
    rows = []
    for index in range(start, end):
        fields = lines[index].split("|")
        number = int(fields[1])
        rows.append(
            [number, int(fields[0])]
            + [fields[k].strip() for k in (2, 4, 5, 7, 19)]
            + [files.get(number), index + 1, "|".join(fields[20:]).strip()]
        )
    names = ["number", "vehicle", "sensor", "location", "axis", "units", "description"]
    names += ["file", "ev5_line", "comment"]
    return pd.DataFrame(
        {
            name: pd.Series(column, dtype=object if name == "file" else None)
            for name, column in zip(names, map(list, zip(*rows)))
        }
    )


def _channel_files(path):
    """Channel number -> name of the files ``vNNNNN.CCC`` of a zip or a folder."""
    if path.is_dir():
        names = [p.name for p in path.iterdir()]
    else:
        with zipfile.ZipFile(path) as archive:
            names = archive.namelist()
    return {int(n[-3:]): n for n in names if n[-3:].isdigit()}


def _inferring(infer):
    """pandas' options as given (None: as they are; False: text as objects, pandas 3's
    option, which pandas 2.0 has not; True is left out: pandas 2.1 and 2.2 need pyarrow)."""
    if infer is None:
        return contextlib.nullcontext()
    return pd.option_context("future.infer_string", infer)


def _has_string_option():
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # pandas 3 deprecates the option
            pd.get_option("future.infer_string")
    except pd.errors.OptionError:
        return False
    return True


@pytest.mark.parametrize("infer", [None, False] if _has_string_option() else [None])
@pytest.mark.parametrize("case", ["shipped", "written", "commented", "large numbers"])
def test_the_channel_table_is_the_frame_of_one_series_a_column(tmp_path, case, infer):
    if case == "shipped":
        path, text = SHIPPED, _shipped_ev5()
    elif case == "written":
        path = _written(tmp_path)
        with zipfile.ZipFile(path) as archive:
            text = archive.read("v00007.EV5").decode("latin-1")
    else:
        channels = COMMENTED
        if case == "large numbers":  # beyond int64: uint64, and beyond that objects
            channels = [
                channel_record(2**63, 2**64, "AC", "FLLR", "XG", "G'S", "X"),
                channel_record(1, 1, "AC", "FLRR", "XG", "G'S", "Y"),
            ]
        text = _ev5(channels)
        path = write_test(tmp_path, text, {1: "0.0\t1.0\n"})
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        with _inferring(infer):
            channels = cm.read_nhtsa_test(path).channels
            expected = _expected_channels(text, _channel_files(path))
    pd.testing.assert_frame_equal(channels, expected, check_exact=True)
    assert channels["file"].notna().sum() == {"shipped": 178, "written": 6}.get(case, 1)
    if case == "large numbers":
        assert channels["number"].dtype == np.uint64 and channels["vehicle"].dtype == object
    if infer is False:
        assert channels["sensor"].dtype == object


def test_records_of_unequal_widths_are_read_each_by_its_own(tmp_path):
    # 20, 23 and 17 fields: as many as three records of 20, and with the three records
    # joined, the columns of the first record's width would hold numbers where the
    # channel and vehicle numbers are looked for; but the third record is short
    records = [
        channel_record(1, 1, "AC", "FLLR", "XG", "G'S", "X"),
        channel_record(2, 1, "AC", "FLRR", "XG", "G'S", "Y", comment="7|8|9"),
        "|".join(channel_record(3, 1, "AC", "FLRR", "XG", "G'S", "W").split("|")[:17]),
    ]
    write_test(tmp_path, _ev5(records), {})
    with pytest.raises(
        ValueError,
        match=r"v99999.EV5, line 10: truncated INSTRUMENTATION record: expected at least "
        r"20 '\|'-separated fields, got 17",
    ):
        cm.read_nhtsa_test(tmp_path)
    columns = nhtsa._instrumentation(_records(_ev5(records[:2])), {}, "v99999.EV5")
    assert columns["comment"] == ["", "7|8|9"] and columns["description"] == ["X", "Y"]


def test_the_sections_are_the_non_blank_lines_under_each_heading():
    lines = [
        "# a comment before the first heading",  # 1: in no section
        "----- TEST -----",
        "T",
        "",
        "----- INSTRUMENTATION -----",  # 5
        "A",
        "   ",  # blank: not a record
        "B",
        "--- VEHICLE ---",
        "V",  # 10
        "-- not a heading",
        "---INSTRUMENTATION---",  # the heading again: its records add to the first's
        "C",
        "----- END -----",
    ]
    assert nhtsa._sections(lines, "v99999.EV5") == {
        "TEST": [(3, "T")],
        "INSTRUMENTATION": [(6, "A"), (8, "B"), (13, "C")],
        "VEHICLE": [(10, "V"), (11, "-- not a heading")],
        "END": [],
    }


@pytest.mark.parametrize(
    "change, message",
    [
        (("x", "2"), r"line 8: field 2 \(channel number \[-\]\) must be a number, got 'x'"),
        (("1", "y|2"), r"line 9: field 1 \(vehicle number \[-\]\) must be a number, got 'y'"),
    ],
)
def test_a_bad_number_in_records_of_one_width_is_named(tmp_path, change, message):
    # every record of the first one's width: the columns are read at once, and a number
    # that is not one sends the records to the reading one by one, which names it
    def record(text):
        vehicle, _, number = text.rpartition("|")
        fields = channel_record(1, 1, "AC", "FLLR", "XG", "G'S", "X").split("|")
        fields[1], fields[0] = number, vehicle or fields[0]
        return "|".join(fields)

    write_test(tmp_path, _ev5([record(text) for text in change]), {})
    with pytest.raises(ValueError, match=message):
        cm.read_nhtsa_test(tmp_path)
