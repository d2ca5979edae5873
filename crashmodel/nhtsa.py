"""Crash tests as NHTSA distributes them: an EV5 metadata file and one text file per channel.

NHTSA's Vehicle Crash Test Database gives a test in its "ASCII X-Y" form: a
zip (or the folder it unpacks to) holding ``vNNNNN.EV5`` -- pipe-separated
records under ``----- TEST -----``, ``----- VEHICLE -----``,
``----- INSTRUMENTATION -----`` and other headings -- and one file per channel,
``vNNNNN.CCC`` with CCC the channel number, of two tab-separated columns:
time [s] and value.

:func:`read_nhtsa_test` parses the EV5 only; a channel's file is read when
:meth:`~crashmodel.NHTSATest.signal` or :meth:`~crashmodel.NHTSATest.signals` asks for it.  Every
value comes out in SI (kg, m, s, N, rad, m/s, m/s²).

The EV5 fields read, counted from 1 after splitting a record on ``|``:

- TEST: 2 title, 9 configuration (VTB vehicle into barrier, VTV vehicle into
  vehicle), 15 closing speed [km/h].
- VEHICLE: 1 vehicle number, 4 model year, 11 test mass VEHTWT [kg],
  13 wheelbase [mm], 15 width VEHWID [mm], 42 impact speed VEHSPD [km/h],
  44 PDOF [deg], 48-53 crush profile DPD1-DPD6 [mm], 55 damage length LENCNT
  [mm], 56 damage offset DAMDST [mm], 57 maximum crush CRHDST [mm].
- INSTRUMENTATION: 1 vehicle number (0 the barrier), 2 channel number,
  3 sensor type (AC accelerometer, LC load cell, ...), 5 location, 6 axis,
  8 units, 20 the channel's description; anything after field 20 (newer
  files add a comment field, often "NO COMMENTS") is kept as ``comment``.

What the reader accepts, and what it refuses with a ``ValueError`` naming the
file, the line (or record) and the field, the value and what was expected:

- *Limits.*  A file of at most :data:`MAX_FILE_BYTES` (64 MiB; the largest
  channel file NHTSA distributes is a few MB), a line of at most
  :data:`MAX_LINE_BYTES` (64 KiB; EV5 records are a few hundred bytes, channel
  lines some twenty) and a zip of at most :data:`MAX_MEMBERS` files.  Zip
  members are read streamed, and no more than the limit is ever
  decompressed, whatever size the zip declares (a zip bomb stops at the
  limit).  Messages quote at most :data:`EXCERPT_CHARACTERS` characters of a
  bad value.
- *Complete, unambiguous files.*  The EV5 must end with its ``----- END -----``
  line and hold as many INSTRUMENTATION records as its TEST record's field 19
  (TOTCRV, the number of curves) says when that is given (not 0); one TEST
  record, no vehicle or channel number twice, no two files of one name (in two
  folders of a zip), and the channel files named as the EV5 (``v10146.EV5``,
  ``v10146.093``; the case of the name may differ).  The test number of the
  ``# ... Test Number: N`` comment and that of the file name must agree.
- *Values in range.*  Test mass positive (kg), impact and closing speeds zero
  or positive and at most 100 m/s, PDOF within +-360 degrees, width and
  wheelbase 0 (NHTSA's "not recorded") or in a vehicle's range, damage length
  and maximal crush zero or positive, each channel sample a finite number
  whose value in SI is finite.
- *A documented reading:* a crush depth DPD1-DPD6 below zero is data: NHTSA
  records the point in front of the undamaged reference line (a bumper that
  stands proud); it is read as it is, and
  :class:`~crashmodel.DamagedVehicle` clips it at zero in the energy integral.
"""

from __future__ import annotations

import io
import math
import os
import re
import threading
import zipfile
import zlib
from collections import Counter
from collections.abc import Callable, Iterable, Iterator, Sequence
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import Any, BinaryIO, NamedTuple, TypeVar, overload

import numpy as np
import numpy.typing as npt
import pandas as pd

from . import _validation as v
from .units import KMH_PER_MS, STANDARD_GRAVITY

try:  # ISA-L's inflate, twice zlib's speed and the same bytes, when installed (the [fast] extra)
    from isal import isal_zlib as _INFLATE
except ImportError:  # pragma: no cover - the standard library's
    _INFLATE = zlib  # type: ignore[misc]
_INFLATE_ERRORS: tuple[type[Exception], ...] = (zlib.error, getattr(_INFLATE, "error", zlib.error))
# ISA-L's CRC-32 is zlib's (the same checksum), some ten times faster
_CRC32: Callable[[bytes], int] = getattr(_INFLATE, "crc32", zlib.crc32)

__all__ = [
    "NHTSATest",
    "NHTSAVehicle",
    "ChannelSignal",
    "UNITS",
    "MAX_FILE_BYTES",
    "MAX_LINE_BYTES",
    "MAX_MEMBERS",
    "EXCERPT_CHARACTERS",
    "read_nhtsa_test",
    "shipped_test_path",
]

#: NHTSA unit codes and their conversion to SI: code -> (factor, SI unit).
UNITS = {
    "G'S": (STANDARD_GRAVITY, "m/s^2"),
    "NWT": (1.0, "N"),
    "NWM": (1.0, "N*m"),
    "MM": (1e-3, "m"),
    "DPS": (math.pi / 180.0, "rad/s"),
    "DEG": (math.pi / 180.0, "rad"),
    "KPH": (1.0 / KMH_PER_MS, "m/s"),
}

#: The largest file (EV5 or channel, in a zip or a folder) the reader accepts [bytes]:
#: 64 MiB, ten times NHTSA's largest channel files (a few MB).
MAX_FILE_BYTES = 64 * 2**20
#: The longest line of a file the reader accepts [bytes]: 64 KiB, a hundred times the
#: longest EV5 record of a real test (about 400 bytes); a channel line has some 20.
MAX_LINE_BYTES = 64 * 2**10
#: The most files a test's zip or folder may hold: 20,000, twenty times a test's channels.
MAX_MEMBERS = 20_000
#: The most characters of a bad value or line an error message quotes.
EXCERPT_CHARACTERS = 60

_SHIPPED_TEST = "v10146ascii.zip"
#: The buffer a zip is read through [bytes]: the members after a member are read from it.
_READ_BUFFER_BYTES = 256 * 2**10
#: Bytes a member's read takes beyond what the central directory says its local header, name
#: and extra field hold: a local extra field longer by as much is read in the same call.
_LOCAL_EXTRA_SLACK = 64
_TEST_FIELDS = 15
_VEHICLE_FIELDS = 57
_INSTRUMENTATION_FIELDS = 20
_CHANNEL_COLUMNS = [
    "number",
    "vehicle",
    "sensor",
    "location",
    "axis",
    "units",
    "description",
    "file",
    "ev5_line",
    "comment",
]
# a vehicle's width and wheelbase [m] when recorded (0 is NHTSA's "not recorded")
_VEHICLE_SPAN = (0.3, 30.0)
_PDOF_LIMIT_DEG = 360.0
_ZIP_ERRORS = (
    zipfile.BadZipFile,
    zlib.error,
    RuntimeError,
    NotImplementedError,
    EOFError,
    OSError,
    ValueError,
)


def shipped_test_path() -> Path:
    """Path of the NHTSA test shipped with the package (test 10146, a zip).

    See ``data/README.md`` of the repository for its provenance.
    """
    return Path(str(resources.files("crashmodel") / "data" / "nhtsa" / _SHIPPED_TEST))


def _excerpt(text: str | bytes) -> str:
    """``repr`` of at most :data:`EXCERPT_CHARACTERS` characters, saying how long the rest is."""
    if isinstance(text, bytes):
        text = text.decode("latin-1")
    if len(text) <= EXCERPT_CHARACTERS:
        return repr(text)
    return f"{text[:EXCERPT_CHARACTERS]!r}... ({len(text):,} characters)"


class ChannelSignal(NamedTuple):
    """One channel's samples.

    Attributes
    ----------
    time : ndarray, shape (n,)
        Time from first contact [s].
    values : ndarray, shape (n,)
        Samples in SI, in the unit given by ``unit``.
    unit : str
        The SI unit of the values, e.g. ``"m/s^2"`` or ``"N"``.
    """

    time: npt.NDArray[np.float64]
    values: npt.NDArray[np.float64]
    unit: str


@dataclass(frozen=True)
class NHTSAVehicle:
    """One VEHICLE record of an EV5.

    Attributes
    ----------
    number : int
        Vehicle number in the test.
    model_year : int
    mass : float
        Test mass VEHTWT [kg].
    width : float
        Width VEHWID [m]; 0 when the EV5 does not record it.
    wheelbase : float
        Wheelbase [m]; 0 when the EV5 does not record it.
    impact_speed : float
        VEHSPD [m/s]; 0 for a vehicle at rest (the struck car of a vehicle-to-vehicle test).
    pdof : float
        Principal direction of force [rad].
    crush_profile : ndarray, shape (6,)
        DPD1-DPD6 [m], equally spaced over the damage length.  A depth below
        zero is a point in front of the undamaged reference line, as NHTSA
        records it (see the module's notes).
    damage_length : float
        LENCNT, the length of the crushed region [m].
    damage_offset : float
        DAMDST, offset of the damage centre from the vehicle's centre line [m].
    max_crush : float
        CRHDST, the largest static crush [m].
    """

    number: int
    model_year: int
    mass: float
    width: float
    wheelbase: float
    impact_speed: float
    pdof: float
    crush_profile: npt.NDArray[np.float64] = field(repr=False)
    damage_length: float
    damage_offset: float
    max_crush: float


def _too_big(name: str, size: int, where: object) -> ValueError:
    return ValueError(
        f"{name} in {where} is {size:,} bytes, more than the {MAX_FILE_BYTES:,} bytes a file of "
        f"an NHTSA test may have (crashmodel.nhtsa.MAX_FILE_BYTES; the largest real channel "
        f"files are a few MB): a damaged or hostile file"
    )


class _Archive:
    """The files of a test: a zip or a folder, by base name, read within the declared limits."""

    def __init__(self, path: Path):
        self.path = path
        self.is_zip = path.is_file()
        if self.is_zip:
            try:
                with zipfile.ZipFile(path) as archive:
                    infos = archive.infolist()
            except _ZIP_ERRORS as exc:
                raise ValueError(
                    f"{path} is not a zip archive or a folder of NHTSA test files "
                    f"({type(exc).__name__}: {_excerpt(str(exc))})"
                ) from None
            infos = [info for info in infos if not info.filename.endswith("/")]
            members = [info.filename for info in infos]
            self._infos = {info.filename: info for info in infos}
        elif path.is_dir():
            members = sorted(p.name for p in path.iterdir() if p.is_file())
        else:
            raise FileNotFoundError(f"no NHTSA test at {path}: expected a zip or a folder")
        if len(members) > MAX_MEMBERS:
            raise ValueError(
                f"{path} holds {len(members):,} files, more than the {MAX_MEMBERS:,} an NHTSA "
                f"test may have (crashmodel.nhtsa.MAX_MEMBERS)"
            )
        self.members: dict[str, str] = {}
        seen: dict[str, str] = {}
        for member in members:
            base = member.rsplit("/", 1)[-1]
            other = seen.get(base.lower())
            if other is not None:
                raise ValueError(
                    f"{path} holds two files named {base!r} ({other!r} and {member!r}): which "
                    f"one belongs to the test is ambiguous; keep one"
                )
            seen[base.lower()] = member
            self.members[base] = member

    def read(self, names: Sequence[str]) -> list[bytes]:
        """Bytes of each named file, in order; none larger than :data:`MAX_FILE_BYTES`."""
        return list(self.each(names))

    def declared_size(self, names: Sequence[str]) -> int:
        """The bytes the named files hold, as a zip's directory declares them (a hint,
        checked as each member is read); 0 for a folder's files, not looked at yet."""
        if not self.is_zip:
            return 0
        return sum(self._infos[self.members[name]].file_size for name in names)

    def each(self, names: Sequence[str]) -> Iterator[bytes]:
        """As :meth:`read`, one file at a time (each may be dropped before the next is read)."""
        if not self.is_zip:
            for name in names:
                yield self._read_file(name)
            return
        # one read of the file's buffer serves many members' headers and bytes (a test's
        # members are some 17 kB each): not two system calls a member
        with open(self.path, "rb", buffering=_READ_BUFFER_BYTES) as file:
            for name in names:
                yield self._inflate(file, name)

    def _inflate(self, file: BinaryIO, name: str) -> bytes:
        """A member's bytes, read at its offset and inflated in one call (the fast path).

        The central directory was read once, when the archive was opened; each
        member is then one seek, one read of its compressed bytes and one
        inflate, bounded by :data:`MAX_FILE_BYTES`, its CRC-32 checked.  A
        member zipfile must handle itself (encrypted, or compressed other than
        stored or deflated) goes through :meth:`_read_member`.
        """
        member = self.members[name]
        info = self._infos[member]
        if info.file_size > MAX_FILE_BYTES:
            raise _too_big(name, info.file_size, self.path)
        method = info.compress_type
        if info.flag_bits & 0x1 or method not in (zipfile.ZIP_STORED, zipfile.ZIP_DEFLATED):
            with zipfile.ZipFile(self.path) as archive:
                return self._read_member(archive, name)
        # deflate never grows a file by more than 5 bytes in 16 KiB: a larger member is too big
        if info.compress_size > MAX_FILE_BYTES + MAX_FILE_BYTES // 1024:
            raise _too_big(name, info.compress_size, self.path)
        file.seek(info.header_offset)
        # the local header, its name and extra field and the member's bytes in one read (the
        # local extra field is often a little longer than the central directory's: 28 bytes
        # against 24 in NHTSA's zips); read again where they are not all in it
        chunk = file.read(
            30 + len(info.filename) + len(info.extra) + _LOCAL_EXTRA_SLACK + info.compress_size
        )
        if len(chunk) < 30 or chunk[:4] != b"PK\x03\x04":
            raise self._damaged(member, "its local header is missing")
        start = 30 + int.from_bytes(chunk[26:28], "little") + int.from_bytes(chunk[28:30], "little")
        packed: bytes | memoryview = memoryview(chunk)[start : start + info.compress_size]
        if len(packed) != info.compress_size:
            file.seek(info.header_offset + start)
            packed = file.read(info.compress_size)
        if len(packed) != info.compress_size:
            raise self._damaged(member, "the zip ends inside it")
        if method == zipfile.ZIP_STORED:
            data = bytes(packed)
        else:
            inflater = _INFLATE.decompressobj(-zlib.MAX_WBITS)
            try:
                data = inflater.decompress(packed, MAX_FILE_BYTES + 1)  # never more
            except _INFLATE_ERRORS as exc:
                raise self._damaged(member, f"zlib.error: {_excerpt(str(exc))}") from None
            if len(data) > MAX_FILE_BYTES:
                raise _too_big(name, len(data), self.path)
        # a stream cut short, or bytes changed on the disk, give another size or CRC
        if len(data) != info.file_size or _CRC32(data) != info.CRC:
            raise self._damaged(member, "its size or CRC-32 differs from the zip's record")
        return data

    def _damaged(self, member: str, why: str) -> ValueError:
        return ValueError(
            f"member {member!r} of {self.path} cannot be decompressed ({why}): the test's "
            f"files must be readable (download the test again)"
        )

    def _read_file(self, name: str) -> bytes:
        path = self.path / self.members[name]
        size = path.stat().st_size
        if size > MAX_FILE_BYTES:
            raise _too_big(name, size, self.path)
        with open(path, "rb") as file:
            data = file.read(MAX_FILE_BYTES + 1)
        if len(data) > MAX_FILE_BYTES:  # grew while read
            raise _too_big(name, len(data), self.path)
        return data

    def _read_member(self, archive: zipfile.ZipFile, name: str) -> bytes:
        member = self.members[name]
        info = archive.getinfo(member)
        if info.file_size > MAX_FILE_BYTES:
            raise _too_big(name, info.file_size, self.path)
        try:
            with archive.open(info) as stream:
                data = stream.read(MAX_FILE_BYTES + 1)  # never more, whatever the zip declares
        except _ZIP_ERRORS as exc:
            problem = (
                "is encrypted (a password-protected zip)"
                if info.flag_bits & 0x1
                else f"cannot be decompressed ({type(exc).__name__}: {_excerpt(str(exc))})"
            )
            raise ValueError(
                f"member {member!r} of {self.path} {problem}: the test's files must be "
                f"readable (download the test again)"
            ) from None
        if len(data) > MAX_FILE_BYTES:
            raise _too_big(name, len(data), self.path)
        return data


def _text(blob: bytes, name: str) -> str:
    """An EV5 as text: ASCII (read as Latin-1), a UTF-8 byte-order mark dropped."""
    if blob.startswith((b"\xff\xfe", b"\xfe\xff")) or b"\x00" in blob:
        what = "UTF-16 text" if blob.startswith((b"\xff\xfe", b"\xfe\xff")) else "NUL bytes"
        raise ValueError(
            f"{name} holds {what}, not the ASCII text of an NHTSA file: save it as ASCII "
            f"(or UTF-8) text"
        )
    return blob.removeprefix(b"\xef\xbb\xbf").decode("latin-1")


def _lines(text: str, name: str) -> list[str]:
    lines = text.split("\n")
    if lines and lines[-1] == "":
        lines.pop()
    if lines and max(map(len, lines)) > MAX_LINE_BYTES:  # one pass; then find the first
        for line_number, line in enumerate(lines, start=1):
            if len(line) > MAX_LINE_BYTES:
                raise _long_line(name, line_number, line)
    if "\r" not in text:
        return lines
    return [line.removesuffix("\r") for line in lines]


def _long_line(name: str, line_number: int, line: str | bytes) -> ValueError:
    return ValueError(
        f"{name}, line {line_number}: {len(line):,} characters, more than the "
        f"{MAX_LINE_BYTES:,} a line may have (crashmodel.nhtsa.MAX_LINE_BYTES): "
        f"{_excerpt(line)}"
    )


def _fields(line_number: int, line: str, section: str, expected: int, source: str) -> list[str]:
    fields = line.split("|")
    if len(fields) < expected:
        raise ValueError(
            f"{source}, line {line_number}: truncated {section} record: expected at least "
            f"{expected} '|'-separated fields, got {len(fields)}"
        )
    return fields


_N = TypeVar("_N", int, float)


@overload
def _number(
    fields: list[str], index: int, name: str, unit: str, line_number: int, source: str
) -> float: ...
@overload
def _number(
    fields: list[str],
    index: int,
    name: str,
    unit: str,
    line_number: int,
    source: str,
    kind: Callable[[str], _N],
) -> _N: ...
def _number(
    fields: list[str],
    index: int,
    name: str,
    unit: str,
    line_number: int,
    source: str,
    kind: Callable[[str], float] = float,
) -> float:
    text = fields[index - 1].strip()
    try:
        return kind(text)
    except ValueError:
        raise ValueError(
            f"{source}, line {line_number}: field {index} ({name} [{unit}]) must be a number, "
            f"got {_excerpt(text)}"
        ) from None


def _heading(line: str) -> str | None:
    """The name of a ``----- NAME -----`` heading line, else None (linear in the line)."""
    if not line.startswith("---"):
        return None
    stripped = line.rstrip()
    if not stripped.endswith("---"):
        return None
    name = stripped.strip("-").strip()
    if not name or not all(c.isascii() and (c.isupper() or c.isdigit() or c == " ") for c in name):
        return None
    return " ".join(name.split())


def _sections(lines: list[str], source: str) -> dict[str, list[tuple[int, str]]]:
    # the headings first (lines of "---..."), then each heading's lines at once: its
    # records are the lines up to the next heading that are not blank, numbered from 1
    sections: dict[str, list[tuple[int, str]]] = {}
    headings = [
        (index, heading)
        for index in [k for k, line in enumerate(lines) if line[:3] == "---"]
        if (heading := _heading(lines[index])) is not None
    ]
    for (index, heading), (end, _) in zip(headings, [*headings[1:], (len(lines), "")]):
        records = sections.setdefault(heading, [])  # a heading again adds to its records
        chunk = lines[index + 1 : end]
        if "" in map(str.strip, chunk):
            records.extend((n, line) for n, line in enumerate(chunk, index + 2) if line.strip())
        else:
            records.extend(enumerate(chunk, index + 2))
    for required in ("TEST", "VEHICLE", "INSTRUMENTATION"):
        if not sections.get(required):
            raise ValueError(
                f"{source} has no {required} record (a '----- {required} -----' "
                f"heading followed by records)"
            )
    if "END" not in sections:
        raise ValueError(
            f"{source} ends at line {len(lines)} without its '----- END -----' line: the file "
            f"is cut short (a partial download?); its records cannot be trusted to be complete"
        )
    if len(sections["TEST"]) > 1:
        raise ValueError(
            f"{source}, line {sections['TEST'][1][0]}: a second TEST record (the first is on "
            f"line {sections['TEST'][0][0]}): an EV5 describes one test"
        )
    return sections


def _checked(
    check: Callable[..., Any], value: float, context: str, name: str, unit: str, **bounds: str
) -> Any:
    """Run a check of crashmodel._validation, its message prefixed by where the value is."""
    try:
        return check(value, name, unit, **bounds)
    except ValueError as error:
        raise ValueError(f"{context}: {error}") from None


def _span(value: float, context: str, name: str) -> float:
    """A width or wheelbase [m]: 0 (not recorded) or in a vehicle's range."""
    low, high = _VEHICLE_SPAN
    if value == 0.0 or low <= value <= high:
        return value
    raise ValueError(
        f"{context}: {name} must be 0 (not recorded) or between {low:g} and {high:g} m "
        f"(a vehicle's), got {value!r} m: is the field in mm, as NHTSA's are?"
    )


def _count(value: int, context: str) -> int:
    if value < 0:
        raise ValueError(f"{context}: must be 0 or more, got {value!r}")
    return value


def _field_count(fields: list[str], index: int, name: str, line_number: int, source: str) -> int:
    """Field ``index`` of a record as a count, an integer 0 or more, as :func:`_count`
    checks it (the message, naming the file, line and field, is written only when needed:
    an EV5 has hundreds of records)."""
    value = _number(fields, index, name, "-", line_number, source, int)
    if value < 0:
        _count(value, f"{source}, line {line_number}, field {index} ({name})")
    return value


def _vehicle(line_number: int, line: str, source: str) -> NHTSAVehicle:
    f = _fields(line_number, line, "VEHICLE", _VEHICLE_FIELDS, source)

    @overload
    def number(index: int, name: str, unit: str) -> float: ...
    @overload
    def number(index: int, name: str, unit: str, kind: Callable[[str], _N]) -> _N: ...
    def number(index: int, name: str, unit: str, kind: Callable[[str], float] = float) -> float:
        return _number(f, index, name, unit, line_number, source, kind)

    def where(index: int, name: str, unit: str) -> str:
        return f"{source}, line {line_number}, field {index} ({name} [{unit}])"

    def depth(index: int, name: str, check: Callable[..., Any], domain: str) -> float:
        return _checked(
            check,
            number(index, name, "mm") * 1e-3,
            where(index, name, "mm"),
            name,
            "m",
            domain=domain,
        )

    profile = np.array([depth(48 + k, f"DPD{k + 1}", v.finite, "measured crush") for k in range(6)])
    # the damage fields follow the profile's VDI: LENCNT, DAMDST, CRHDST in fields 55-57
    lencnt = 55
    length = depth(lencnt, "LENCNT", v.nonnegative, "crush")
    offset = depth(lencnt + 1, "DAMDST", v.finite, "measured crush")
    deepest = depth(lencnt + 2, "CRHDST", v.nonnegative, "crush")
    mass = _checked(
        v.positive,
        number(11, "VEHTWT", "kg"),
        where(11, "VEHTWT", "kg"),
        "VEHTWT",
        "kg",
        domain="mass",
    )
    speed = _checked(
        v.nonnegative,
        number(42, "VEHSPD", "km/h") / KMH_PER_MS,
        where(42, "VEHSPD", "km/h"),
        "VEHSPD",
        "m/s",
        domain="speed",
    )
    pdof_deg = number(44, "PDOF", "deg")
    if not abs(pdof_deg) <= _PDOF_LIMIT_DEG:  # NaN fails too
        raise ValueError(
            f"{where(44, 'PDOF', 'deg')}: PDOF must lie within +-{_PDOF_LIMIT_DEG:g} degrees, "
            f"got {pdof_deg!r} deg"
        )
    return NHTSAVehicle(
        number=_count(number(1, "vehicle number", "-", int), where(1, "vehicle number", "-")),
        model_year=number(4, "model year", "-", int),
        mass=mass,
        width=_span(number(15, "VEHWID", "mm") * 1e-3, where(15, "VEHWID", "mm"), "VEHWID"),
        wheelbase=_span(
            number(13, "wheelbase", "mm") * 1e-3, where(13, "wheelbase", "mm"), "wheelbase"
        ),
        impact_speed=speed,
        pdof=math.radians(pdof_deg),
        crush_profile=profile,
        damage_length=length,
        damage_offset=offset,
        max_crush=deepest,
    )


def _instrumentation(
    records: list[tuple[int, str]], files: dict[int, str], source: str
) -> dict[str, list[Any]]:
    """The INSTRUMENTATION records as the channel table's columns (see :class:`NHTSATest`).

    Read column by column, each column in one pass of a builtin: an EV5 has hundreds of
    records, and the calls per record and field cost more than the fields.  When every
    record has as many fields, 20 or 21 (a comment), the records are joined, a marker
    field between two, and split on ``|`` at once: a column is then every so many fields.
    Otherwise each record is split into at most 21 parts (the 21st the fields after the
    20th joined by ``|``: the comment).  A record with fewer than 20 fields, a channel or
    vehicle number that is not an integer 0 or more, or a channel listed twice sends the
    records through :func:`_instrumentation_rows`, record by record, which raises naming
    the first bad one.
    """
    lines = [line for _, line in records]
    width = lines[0].count("|") + 1  # the first record's fields
    stride = width + 1
    fields = "|\n|".join(lines).split("|")
    # a line holds no newline: the fields "\n" are the n - 1 markers, and when every
    # stride-th field is one, every record has the first record's width
    if (
        width in (_INSTRUMENTATION_FIELDS, _INSTRUMENTATION_FIELDS + 1)
        and len(fields) == len(lines) * stride - 1
        and fields[width::stride].count("\n") == len(lines) - 1
    ):

        def column(index: int) -> Sequence[str]:
            return fields[index::stride]

        comments = (
            list(map(str.strip, column(_INSTRUMENTATION_FIELDS)))
            if width > _INSTRUMENTATION_FIELDS
            else [""] * len(lines)
        )
    else:
        parts = [line.split("|", _INSTRUMENTATION_FIELDS) for line in lines]
        if min(map(len, parts)) < _INSTRUMENTATION_FIELDS:
            return _instrumentation_rows(records, files, source)
        split = list(zip(*parts))  # the first 20 fields of every record (zip stops there)

        def column(index: int) -> Sequence[str]:
            return split[index]

        comments = [
            p[_INSTRUMENTATION_FIELDS].strip() if len(p) > _INSTRUMENTATION_FIELDS else ""
            for p in parts
        ]
    try:
        numbers = list(map(int, map(str.strip, column(1))))
        vehicles = list(map(int, map(str.strip, column(0))))
    except ValueError:
        return _instrumentation_rows(records, files, source)
    if min(numbers) < 0 or min(vehicles) < 0 or len(set(numbers)) < len(numbers):
        return _instrumentation_rows(records, files, source)
    return {
        "number": numbers,
        "vehicle": vehicles,
        "sensor": list(map(str.strip, column(2))),
        "location": list(map(str.strip, column(4))),
        "axis": list(map(str.strip, column(5))),
        "units": list(map(str.strip, column(7))),
        "description": list(map(str.strip, column(19))),
        "file": list(map(files.get, numbers)),
        "ev5_line": [line_number for line_number, _ in records],
        "comment": comments,
    }


def _instrumentation_rows(
    records: list[tuple[int, str]], files: dict[int, str], source: str
) -> dict[str, list[Any]]:
    """As :func:`_instrumentation`, record by record: the first bad record is the one named."""
    rows = []
    lines_of: dict[int, int] = {}
    for line_number, line in records:
        f = _fields(line_number, line, "INSTRUMENTATION", _INSTRUMENTATION_FIELDS, source)
        number = _field_count(f, 2, "channel number", line_number, source)
        if number in lines_of:
            raise ValueError(
                f"{source}, line {line_number}: channel {number} again (its first "
                f"INSTRUMENTATION record is on line {lines_of[number]}): a channel is one record"
            )
        lines_of[number] = line_number
        rows.append(
            (
                number,
                _field_count(f, 1, "vehicle number", line_number, source),
                f[2].strip(),
                f[4].strip(),
                f[5].strip(),
                f[7].strip(),
                f[19].strip(),
                files.get(number),
                line_number,
                "|".join(f[20:]).strip(),
            )
        )
    return dict(zip(_CHANNEL_COLUMNS, map(list, zip(*rows))))


def _channel_frame(columns: dict[str, list[Any]]) -> pd.DataFrame:
    """The channel table: each column of the dtype pandas infers for it, ``file`` of objects.

    Built from arrays, not from a Series a column: a frame of Series aligns their
    indexes (a union and a reindex, most of the cost of a table of a few hundred rows).
    The dtypes are those ``pd.Series(column)`` gives: int64 for the numbers (uint64 or
    object when one is beyond int64, which only inference says), and pandas' string
    dtype for the text, as pandas and its options infer it (``str`` in pandas 3, object
    before), taken from the first text value (strings, all of them: one is enough).
    """
    text = pd.Series(columns["sensor"][:1]).dtype
    arrays: dict[str, Any] = {}
    for name, values in columns.items():
        if name == "file":  # names and None: objects, as they always were
            arrays[name] = pd.Series(values, dtype=object)
        elif name in ("number", "vehicle", "ev5_line"):
            try:
                arrays[name] = np.array(values, dtype=np.int64)
            except OverflowError:
                arrays[name] = pd.Series(values)
        else:
            arrays[name] = pd.array(values, dtype=text)
    return pd.DataFrame(arrays, copy=False)


class NHTSATest:
    """An NHTSA crash test read from its EV5; channels are read on demand.

    Build it with :func:`read_nhtsa_test`.

    Attributes
    ----------
    number : int
        NHTSA test number (0 when neither the EV5's comment nor its file name gives one).
    title : str
    configuration : str
        ``"VTB"`` (vehicle into barrier), ``"VTV"`` (vehicle into vehicle), ...
    closing_speed : float
        [m/s].
    vehicles : tuple of NHTSAVehicle
    channels : pandas.DataFrame
        One row per INSTRUMENTATION record, in EV5 order, with columns
        ``number``, ``vehicle`` (0 the barrier), ``sensor``, ``location``,
        ``axis``, ``units`` (NHTSA's code, see :data:`UNITS`),
        ``description`` (field 20), ``file`` (the channel's file name, or
        ``None`` when the test's files do not include it), ``ev5_line`` and
        ``comment`` (the fields after the 20th, ``""`` when there are none).
        Read as it is when first needed: to change it, assign a new table.
    source : pathlib.Path
        The zip or folder read.
    ev5_name : str
        The EV5's file name.
    """

    def __init__(
        self,
        archive: _Archive,
        ev5_name: str,
        number: int,
        title: str,
        configuration: str,
        closing_speed: float,
        vehicles: Sequence[NHTSAVehicle],
        channels: pd.DataFrame,
    ):
        self._archive = v.instance(archive, "archive", _Archive, "read_nhtsa_test builds one")
        v.instance(channels, "channels", pd.DataFrame)
        if not isinstance(vehicles, (list, tuple)):
            raise TypeError(
                f"vehicles must be a list or tuple of NHTSAVehicle, got {type(vehicles).__name__}"
            )
        for i, vehicle in enumerate(vehicles):
            v.instance(vehicle, f"vehicles[{i}]", NHTSAVehicle)
        self.source = archive.path
        self.ev5_name = ev5_name
        self.number = number
        self.title = title
        self.configuration = configuration
        self.closing_speed = closing_speed
        self.vehicles = tuple(vehicles)
        self.channels = channels

    @property
    def channels(self) -> pd.DataFrame:
        """The channel table (see the class's Attributes)."""
        return self._channels

    @channels.setter
    def channels(self, table: pd.DataFrame) -> None:
        self._channels = table
        # the table's columns as lists, where each channel number's row is, and the rows
        # asked for as dicts: built on first use, each once (a test lists hundreds)
        self._lists: dict[str, list[Any]] = {}
        self._positions: dict[Any, int] | None = None
        self._records: dict[int, dict[str, Any]] = {}

    def __repr__(self) -> str:
        return (
            f"NHTSATest(number={self.number}, configuration={self.configuration!r}, "
            f"vehicles={len(self.vehicles)}, channels={len(self.channels)})"
        )

    def vehicle(self, number: int = 1) -> NHTSAVehicle:
        """The VEHICLE record of the given vehicle number."""
        number = v.integer(number, "number", 0)
        for vehicle in self.vehicles:
            if vehicle.number == number:
                return vehicle
        listed = ", ".join(str(v.number) for v in self.vehicles)
        raise ValueError(f"number: {self.ev5_name} has no vehicle {number!r} (vehicles: {listed})")

    def _column(self, name: str) -> list[Any]:
        """The channel table's column ``name`` as a list."""
        column = self._lists.get(name)
        if column is None:
            column = self._lists[name] = self.channels[name].tolist()
        return column

    @property
    def _position(self) -> dict[Any, int]:
        """The row of each channel number (the last row of that number)."""
        if self._positions is None:
            self._positions = {n: k for k, n in enumerate(self._column("number"))}
        return self._positions

    def _record(self, number: int) -> dict[str, Any] | None:
        """The channel's row as a dict of its columns (the last row of that number), or None."""
        row = self._records.get(number)
        if row is not None:
            return row
        position = self._position.get(number)
        if position is None:
            return None
        columns = [c for c in _CHANNEL_COLUMNS if c in self.channels.columns]
        row = {c: self._column(c)[position] for c in columns}
        self._records[number] = row
        return row

    def _files_and_units(self, numbers: object, name: str) -> tuple[list[str], list[str]]:
        """The file and the unit code of each channel: looked up in the table's columns,
        and checked as :meth:`_rows` checks them, which says what is wrong when one is not
        listed, has no file or an unknown unit (naming the first, in order)."""
        checked = v.integers(numbers, name, 0, "channel")
        position, files_of, units_of = self._position, self._column("file"), self._column("units")
        if all(number in position for number in checked):
            rows = [position[number] for number in checked]
            files = [files_of[row] for row in rows]
            units = [units_of[row] for row in rows]
            if None not in files and set(units) <= UNITS.keys():
                return files, units
        self._rows(checked, name)  # raises, naming the first channel that is not as read
        raise AssertionError("_rows took a channel _files_and_units refused")  # pragma: no cover

    def _rows(self, numbers: object, name: str = "numbers") -> list[dict[str, Any]]:
        stem = self.ev5_name.rpartition(".")[0] or self.ev5_name
        rows = []
        for number in v.integers(numbers, name, 0, "channel"):
            row = self._record(number)
            if row is None:
                raise ValueError(
                    f"{name}: channel {number} is not listed in {self.ev5_name} "
                    f"({len(self._position)} instrumentation records)"
                )
            if row["file"] is None:
                raise ValueError(
                    f"{name}: channel {number} ({row['description']}) is listed in {self.ev5_name} "
                    f"(line {row['ev5_line']}) but its file {stem}.{number:03d} is not "
                    f"in {self.source}"
                )
            if row["units"] not in UNITS:
                raise ValueError(
                    f"channel {number} ({row['description']}): unknown NHTSA unit code "
                    f"{_excerpt(row['units'])}; known: {', '.join(UNITS)}"
                )
            rows.append(row)
        return rows

    def signal(self, number: int) -> ChannelSignal:
        """One channel: time [s] and values in SI.

        Accelerations recorded in g are converted to m/s² (times
        :data:`crashmodel.units.STANDARD_GRAVITY`), millimetres to metres, degrees to radians;
        forces stay in N.  See :data:`UNITS`.

        Raises
        ------
        ValueError
            If the channel is not listed in the EV5, its file is missing,
            larger than :data:`MAX_FILE_BYTES` or unreadable, or a line of the
            file is not two finite numbers or too long (the message names the
            file and the line), or a sample is too large to convert to SI.
        """
        time, values, units = self._signals([v.integer(number, "channel number", 0)], "number")
        return ChannelSignal(time, values[0], units[0])

    def signals(
        self, numbers: Sequence[int]
    ) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64], tuple[str, ...]]:
        """Several channels on one time base, read in one pass.

        Parameters
        ----------
        numbers : sequence of int
            Channel numbers, at least one.

        Returns
        -------
        time : ndarray, shape (n,)
            [s].
        values : ndarray, shape (len(numbers), n)
            Each channel in SI.
        units : tuple of str
            The SI unit of each row.

        Raises
        ------
        ValueError
            As :meth:`signal`; also when the channels' time columns differ
            (the message names the files whose time column differs from the
            one most of the channels share).
        """
        return self._signals(numbers, "numbers")

    def _signals(
        self, numbers: object, name: str
    ) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64], tuple[str, ...]]:
        names, unit_codes = self._files_and_units(numbers, name)
        time, converted = _parse_channels(
            self._archive.each(names), names, self._archive.declared_size(names)
        )
        factors = np.array([UNITS[code][0] for code in unit_codes])
        # in place (the parsed values are this call's own), only the channels not in SI; the
        # parsed values are finite, so only a factor above 1 can make one too large
        scaled, growing = np.flatnonzero(factors != 1.0), np.flatnonzero(factors > 1.0)
        with np.errstate(over="ignore", invalid="ignore"):
            if scaled.size:
                converted[scaled] *= factors[scaled, None]
            total = converted[growing].sum()  # finite only if every sample is: one pass
        if not np.isfinite(total) and not np.isfinite(converted).all():
            channel, sample = (int(i[0]) for i in np.nonzero(~np.isfinite(converted)))
            code = unit_codes[channel]
            # the value as read: the channel's file again (the parsed values are converted)
            file = names[channel : channel + 1]
            _, read = _parse_channels(self._archive.each(file), file)
            raise ValueError(
                f"{names[channel]}, line {sample + 1}: the value {float(read[0, sample])!r} "
                f"{code} is {float(converted[channel, sample])!r} {UNITS[code][1]} in SI, "
                f"beyond the largest finite number: not a measured sample"
            )
        return time, converted, tuple(UNITS[code][1] for code in unit_codes)


# a decimal number: one way to match each string, so that matching is linear in its length
_NUMBER = re.compile(r"[+-]?(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][+-]?\d+)?")


def _diagnose(blob: bytes, name: str) -> None:
    """Locate the first line of a channel file that is not two finite numbers; raise naming it."""
    if blob.startswith((b"\xff\xfe", b"\xfe\xff")) or b"\x00" in blob:
        raise ValueError(
            f"{name} holds NUL bytes (UTF-16 text or a binary file), not the ASCII lines of "
            f"time [s] and value of an NHTSA channel file"
        )
    if not blob.strip():
        raise ValueError(f"{name} is empty: expected lines of time [s] and value")
    lines = blob.split(b"\n")
    if lines[-1] == b"":
        lines.pop()
    for line_number, raw in enumerate(lines, start=1):
        if len(raw) > MAX_LINE_BYTES:
            raise _long_line(name, line_number, raw)
        line = raw.decode("latin-1").removesuffix("\r")
        parts = line.split("\t")
        if len(parts) != 2:
            raise ValueError(
                f"{name}, line {line_number}: expected two tab-separated columns "
                f"(time [s], value), got {_excerpt(line)}"
            )
        for column, part in zip(("time", "value"), parts):
            text = part.strip()
            if not _NUMBER.fullmatch(text):
                raise ValueError(
                    f"{name}, line {line_number}: {column} {_excerpt(text)} is not a number"
                )
            if not math.isfinite(float(text)):
                raise ValueError(
                    f"{name}, line {line_number}: {column} {_excerpt(text)} is beyond the "
                    f"largest finite number (about 1.8e308)"
                )


def _describe_time(time: np.ndarray) -> str:
    if time.size == 0:
        return "no samples"
    return f"{time.size} samples from {float(time[0])!r} to {float(time[-1])!r} s"


def _parse_channels(
    blobs: Iterable[bytes], names: list[str], size: int = 0
) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]:
    """The shared time [s] and the values of each channel file, shape (files, n): new
    arrays, the caller's own.

    The files (a file without a final newline gets one) are copied one after
    the other into one buffer as they come (``size``, the bytes they are
    expected to hold, sizes it at once); files of NHTSA's fixed-point lines
    (six decimals) are read from it by :func:`_fixed_point_joined`, all at
    once; any other files by :func:`_parse_general`.
    """
    buffer, lengths = _joined(blobs, size + len(names))
    return _fixed_point_joined(buffer, lengths, names) or _parse_general(
        _split(buffer, lengths), names
    )


# The fixed-point fast path of the channel files (issue 26).  NHTSA writes every sample as
# ``[-]digits.dddddd``: six decimals after a point.  Such files are read with a few numpy
# passes over all of them at once, not a float parser per field: the 16 bytes that end at
# a line's newline hold its value, whose digits become an integer ten times the value's
# integer M of millionths (eight digits at a time, SWAR in uint64 words), and the value is
# that integer over 10**7: one correctly rounded division of two exact doubles, the double
# nearest the decimal text (as pandas' parser gives; tests/test_nhtsa.py compares them).
# The time column is parsed once, in the first file, the same way (the 16 bytes that end
# at each line's tab; by the general path when its text is not fixed-point); each other
# file's time text must be the first file's, byte for byte, so it is the same numbers.
# Anything else (another count of decimals, an exponent, a '+', spaces, CR-LF, a blank or
# long line, more than 8 integer digits, files of unlike lengths) sends the files to the
# general path, which reads or refuses them as it always did.
_WINDOW = 16  # bytes: two uint64 words, the integer digits and the point with the decimals
_FIELD_PAD = b"\0" * _WINDOW  # before and after the joined files: every window is inside
_DIGIT_XOR = np.uint64(0x3030303030303030)  # ASCII '0' off each byte: a digit becomes 0-9
# the first and last bytes of the decimals' word, the point and the field's end
_POINT_AND_END = np.uint64(0xFF000000000000FF)


def _point_and_end_xor(end: int) -> np.uint64:
    """What turns the point and the field's end (a tab or a newline: bytes 0 and 7 of the
    decimals' word ``.dddddd`` + ``end``), once ``'0'`` is off each byte, into zeros."""
    return np.uint64(((end ^ ord("0")) << (7 * 8)) | (ord(".") ^ ord("0")))


_POINT_AND_END_XORS = {end: _point_and_end_xor(end) for end in (9, 10)}
_ALL_BYTES = np.uint64(0xFFFFFFFFFFFFFFFF)
_TEN_MILLION = np.uint64(10**7)
_TOP_BIT_SHIFT = np.uint64(63)  # the sign bit of a double
# (multiplier, shift, mask of the next step): two digits, then four, then eight, at once
_SWAR_STEPS = (
    (np.uint64(10 << 8 | 1), np.uint64(8), np.uint64(0x00FF00FF00FF00FF)),
    (np.uint64(100 << 16 | 1), np.uint64(16), np.uint64(0x0000FFFF0000FFFF)),
    (np.uint64(10_000 << 32 | 1), np.uint64(32), None),
)


def _digits_value(words: npt.NDArray[np.uint64]) -> npt.NDArray[np.uint64]:
    """The integer each uint64 spells in eight digits (a digit 0-9 per byte, the first,
    lowest, byte the most significant digit: text read as little-endian words), in place.

    Each step joins neighbouring groups of digits with one multiplication
    (``high * 10**k + low`` lands in the upper group) and a shift; the
    products' bits above 64 are those of groups already joined.
    """
    for scale, shift, mask in _SWAR_STEPS:
        words *= scale
        words >>= shift
        if mask is not None:
            words &= mask
    return words


#: The largest joined text [bytes] a thread's :class:`_Workspace` keeps for the next test's
#: files: a fresh buffer of a test's 12 MB costs as much again in page faults as the copy.
_SCRATCH_BYTES = 64 * 2**20


def _joined(blobs: Iterable[bytes], size: int = 0) -> tuple[bytearray, list[int]]:
    """The blobs one after the other between two :data:`_FIELD_PAD`, each ending with a
    newline (one is added where a file has none), and the length of each so ended.

    The buffer may be longer than its contents: it is the text of this
    thread's :class:`_Workspace`, reused while it is large enough (kept up to
    :data:`_SCRATCH_BYTES`), else one of ``size`` bytes (what the blobs are
    expected to hold, up to :data:`_SCRATCH_BYTES`), grown if they hold more.
    Each blob is copied in as it comes, so that a caller streaming them never
    holds more than one.
    """
    wanted = max(2**20, min(size, _SCRATCH_BYTES) + 2 * _WINDOW)
    work = _workspace()
    buffer = work.text
    if buffer is None or len(buffer) < wanted:  # one buffer, not one for each doubling
        buffer = bytearray(wanted)
    lengths: list[int] = []
    at = _WINDOW
    for blob in blobs:
        needed = at + len(blob) + 1 + _WINDOW
        if needed > len(buffer):  # a new one, never resized: a view of the old may live
            larger = bytearray(max(needed, 2 * len(buffer)))
            larger[:at] = buffer[:at]
            buffer = larger
        buffer[at : at + len(blob)] = blob
        length = len(blob)
        if not blob.endswith(b"\n"):  # a file without final newline must not run into the next
            buffer[at + length] = 10
            length += 1
        lengths.append(length)
        at += length
    buffer[:_WINDOW] = _FIELD_PAD
    buffer[at : at + _WINDOW] = _FIELD_PAD
    if len(buffer) <= _SCRATCH_BYTES:
        work.text = buffer
    return buffer, lengths


def _split(buffer: bytearray, lengths: list[int]) -> list[bytes]:
    """The files of a :func:`_joined` buffer again."""
    ends = np.cumsum([_WINDOW, *lengths]).tolist()
    return [bytes(buffer[start:stop]) for start, stop in zip(ends[:-1], ends[1:])]


class _Workspace:
    """Arrays the fast path writes its intermediate results in, and the buffer the files
    are joined in (:func:`_joined`), reused from one pass and one test to the next (one
    workspace a thread: :func:`_workspace`).

    A pass allocates only the positions of its newlines and its gather of
    windows; all else it writes in these.  glibc hands large freed blocks back
    to the system when the free space passes a threshold it adapts as it
    goes, and each new block is paid again in page faults (as much as the
    pass itself), so that a pass's many temporaries made its cost depend on
    what had run before it.
    """

    def __init__(self) -> None:
        self._arrays: dict[str, npt.NDArray[Any]] = {}
        self.text: bytearray | None = None  # the joined files

    def array(self, name: str, size: int, dtype: npt.DTypeLike) -> npt.NDArray[Any]:
        """The workspace's array ``name``: ``size`` items of ``dtype``, contents undefined
        (a new one, not kept, beyond :data:`_WORKSPACE_BYTES`: a pass over one huge file)."""
        array = self._arrays.get(name)
        if array is None or array.size < size or array.dtype != np.dtype(dtype):
            array = np.empty(max(size, 1024), dtype)
            if array.nbytes <= _WORKSPACE_BYTES:
                self._arrays[name] = array
        return array[:size]


#: The largest array a :class:`_Workspace` keeps [bytes]: a pass of :data:`_CHUNK_LINES`
#: lines needs 16 bytes a line at most (one of a file of more lines, as many as it has).
_WORKSPACE_BYTES = 8 * 2**20


_WORKSPACES = threading.local()


def _workspace() -> _Workspace:
    """This thread's :class:`_Workspace`."""
    work: _Workspace | None = getattr(_WORKSPACES, "work", None)
    if work is None:
        work = _WORKSPACES.work = _Workspace()
    return work


# times a word with one byte 1 (at byte i): byte i lands in the top byte, which is then i
_BYTE_INDEX = np.uint64(0x0001020304050607)
_TOP_BYTE_SHIFT = np.uint64(7 * 8)


def _newlines(data: npt.NDArray[np.uint8], work: _Workspace | None = None) -> npt.NDArray[np.intp]:
    """Positions of the newlines of ``data``, whose length is a multiple of 8 or which
    ends with :data:`_FIELD_PAD`.

    Searched eight bytes at a time (as numpy finds nonzero words faster than
    nonzero bytes): a word holds at most one newline where lines are longer
    than 8 bytes, and its byte is then found by one multiplication; where a
    word holds two (fewer words than newlines), byte by byte.
    """
    work = work or _Workspace()
    is_newline = np.equal(data, 10, out=work.array("is_newline", data.size, np.bool_))
    words = is_newline[: data.size // 8 * 8].view(np.uint64)  # the pad: no newline left out
    found = np.flatnonzero(np.not_equal(words, 0, out=work.array("word", words.size, np.bool_)))
    if found.size != np.count_nonzero(is_newline):  # a word of two newlines
        return np.flatnonzero(is_newline)
    byte = np.take(words, found, out=work.array("byte", found.size, np.uint64))
    byte *= _BYTE_INDEX
    byte >>= _TOP_BYTE_SHIFT  # the top byte: the newline's in its word
    found *= 8
    found += byte.view(np.intp)
    return found


def _newlines_between(
    data: npt.NDArray[np.uint8], begin: int, end: int, work: _Workspace
) -> npt.NDArray[np.intp]:
    """Positions in ``data`` of the newlines of ``data[begin:end]``, which ``data`` follows
    with :data:`_FIELD_PAD` or more.

    :func:`_newlines` of the whole words about the span (so that a pass over
    some files stays in the processor's cache), cut to the span.
    """
    first = begin - begin % 8
    found = _newlines(data[first : end + (-end) % 8], work)
    found += first
    return found[np.searchsorted(found, begin) : np.searchsorted(found, end)]


def _windows(data: npt.NDArray[np.uint8], firsts: npt.NDArray[np.intp]) -> npt.NDArray[np.uint64]:
    """The 16 bytes from each position of ``firsts`` on, as two little-endian uint64 words
    (shape (n, 2)): one gather of overlapping 16-byte views of ``data``."""
    every = np.ndarray((data.size - _WINDOW + 1,), f"V{_WINDOW}", data, strides=(1,))
    return every[firsts].view("<u8").reshape(-1, 2)


def _window_numbers(
    words: npt.NDArray[np.uint64],
    first_digit: npt.NDArray[np.intp],
    negative: npt.NDArray[np.bool_],
    end: int,
    out: npt.NDArray[np.float64],
    work: _Workspace | None = None,
) -> bool:
    """Write in ``out`` the numbers ``[-]digits.dddddd`` that end each window of
    :func:`_windows` (the byte ``end`` closes each, a tab or a newline); False if one is not.

    ``first_digit`` is the column of each number's first digit in its window
    (after a '-' where ``negative``): at most 7, so that the integer digits,
    one to eight, fill the first word up to the point.  ``words`` (contiguous,
    shape (n, 2)) and ``first_digit`` are overwritten.
    """
    work = work or _Workspace()
    columns = first_digit.view(np.uint64)  # a number longer than the window: above 7
    if np.greater(columns, 7, out=work.array("flag", columns.size, np.bool_)).any():
        return False
    # each byte its digit value, the point and the end zero; the bytes before the first
    # digit (the time text or the sign) masked off
    integers, decimals = words[:, 0], words[:, 1]
    flat = words.reshape(-1)
    flat ^= _DIGIT_XOR
    decimals ^= _POINT_AND_END_XORS[end]
    columns <<= np.uint64(3)  # the mask's shift: eight bits a column
    integers &= np.left_shift(_ALL_BYTES, columns, out=columns)
    if words.view(np.uint8).max() > 9:  # a byte that is no digit
        return False
    if np.bitwise_or.reduce(decimals) & _POINT_AND_END:  # no point where it belongs
        return False
    _digits_value(words)  # the integer digits, ten times the six decimals
    # ten times the millionths, exact in integers (below 10**15), in contiguous words
    tenfold = np.multiply(integers, _TEN_MILLION, out=work.array("tenfold", out.size, np.uint64))
    tenfold += decimals
    np.divide(tenfold, 1e7, out=out)  # each exact as a double: one correctly rounded division
    # -x / 1e7 is exactly -(x / 1e7): the sign bit set where the text has a '-'
    sign = np.left_shift(negative, _TOP_BIT_SHIFT, out=tenfold, dtype=np.uint64)
    bits = out.view(np.uint64)
    np.bitwise_or(bits, sign, out=bits)
    return True


def _reference_time(
    data: npt.NDArray[np.uint8], length: int, names: list[str]
) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.intp], npt.NDArray[np.intp]] | None:
    """The first file's time [s], and where its lines start and its tabs are (counted from
    the file's first byte); None if the general path refuses the file.

    The first file is the buffer's ``data[16 : 16 + length]``.  Its time text
    is read as :func:`_window_numbers` reads values, from the 16 bytes that
    end at each tab; when it is not fixed-point, by the general path.
    """
    text = data[_WINDOW : _WINDOW + length]
    newlines = np.flatnonzero(text == 10)
    tabs = np.flatnonzero(text == 9)
    starts = np.empty_like(newlines)
    starts[:1] = 0
    starts[1:] = newlines[:-1] + 1
    if newlines.size and tabs.size == newlines.size and (tabs < newlines).all():
        time = np.empty(newlines.size)
        negative = text[starts] == 45
        first_digit = starts - tabs  # the column of the time's first digit in the window
        first_digit += _WINDOW - 1 + negative
        # the window of 16 bytes that ends at a tab starts at data's tabs + 16 - 15
        if _window_numbers(_windows(data, tabs + 1), first_digit, negative, 9, time):
            return time, starts, tabs
    try:
        time, _ = _parse_general([bytes(text)], names[:1])
    except ValueError:  # the general path over all the files names the bad one
        return None
    return time, starts, tabs


class _TimeText(NamedTuple):
    """The first file's time column as every file's lines must begin: the 16 bytes from
    each line's start, masked after its tab, and where each line's value starts."""

    words: npt.NDArray[np.uint64]  # (lines, 2): each line's time text and tab, zeros after
    kept: npt.NDArray[np.uint64]  # (lines, 2): the mask of those bytes
    value_column: npt.NDArray[np.intp]  # (lines,): the column after each line's tab


def _fixed_point_joined(
    buffer: bytearray, lengths: list[int], names: list[str]
) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]] | None:
    """Time [s] and values (files, n) of files of fixed-point lines; None for other files.

    ``buffer`` and ``lengths`` as :func:`_joined` gives them.  None whenever a
    byte of a file is not as the fast path reads it; the caller then reads the
    files the general way.  The files are read some at a time by
    :func:`_fixed_point_pass` (their arrays stay in the processor's cache).
    """
    if not lengths:
        return None
    data = np.frombuffer(buffer, np.uint8, count=sum(lengths) + 2 * _WINDOW)
    reference = _reference_time(data, lengths[0], names)
    if reference is None:
        return None
    time, first_starts, tabs = reference
    lines, files = time.size, len(lengths)
    if tabs.size != lines or first_starts.size != lines:
        return None
    tab_column = tabs - first_starts
    if not (tab_column < _WINDOW).all():
        return None
    kept = np.where(np.arange(_WINDOW) <= tab_column[:, None], np.uint8(255), np.uint8(0))
    kept_words = kept.view("<u8")
    time_text = _TimeText(
        _windows(data, first_starts + _WINDOW) & kept_words, kept_words, tab_column + 1
    )
    bounds = np.cumsum([_WINDOW, *lengths])  # each file's first byte, and the end
    values = np.empty((files, lines))
    group = max(1, _CHUNK_LINES // lines)  # files a pass takes: its arrays stay in the cache
    work = _workspace()
    for begin in range(0, files, group):
        stop = min(files, begin + group)
        if not _fixed_point_pass(
            data, bounds[begin : stop + 1], time_text, values[begin:stop], work
        ):
            return None
    return time, values


def _fixed_point_pass(
    data: npt.NDArray[np.uint8],
    bounds: npt.NDArray[np.intp],
    time_text: _TimeText,
    out: npt.NDArray[np.float64],
    work: _Workspace,
) -> bool:
    """Read the files of ``data`` between ``bounds`` (each file's first byte, and the end of
    the last) into ``out`` (files, lines); False if one is not as the fast path reads it.

    Their newlines, each line's head against the first file's time text, and
    the values.  The pass allocates its newlines and its gather (freed when it
    returns); all else is written in ``work``.
    """
    files, lines = out.shape
    count = files * lines  # lines of the pass
    newlines = _newlines_between(data, int(bounds[0]), int(bounds[-1]), work)
    # as many lines in each file as in the first, each file's last one ending it
    if newlines.size != count or not (newlines[lines - 1 :: lines] == bounds[1:] - 1).all():
        return False
    # one gather of 32 bytes about each newline: the 16 that end a line (its value) and
    # the 16 that start the next one (its time text); the first about the newline before
    # the files' first line (or the pad)
    around = work.array("around", count + 1, np.intp)
    around[0] = bounds[0] - _WINDOW
    np.subtract(newlines, _WINDOW - 1, out=around[1:])
    pairs = np.ndarray((data.size - 2 * _WINDOW + 1,), f"V{2 * _WINDOW}", data, strides=(1,))
    windows = pairs[around].view(f"V{_WINDOW}").reshape(-1, 2)
    # every line's time text and tab, byte for byte those of the first file's line (a copy
    # of 16-byte items: numpy's passes over contiguous words are the fast ones)
    heads = work.array("words", 2 * count, np.uint64).view(f"V{_WINDOW}")
    np.copyto(heads, windows[:-1, 1])
    head_words = heads.view("<u8").reshape(files, lines, 2)
    head_words &= time_text.kept
    differs = work.array("differs", 2 * count, np.bool_).reshape(head_words.shape)
    if np.not_equal(head_words, time_text.words, out=differs).any():
        return False
    # every value: [-]digits.dddddd, right-aligned on its newline in a window of 16 bytes
    value_starts = work.array("value_start", count, np.intp)
    value_starts[0] = bounds[0]
    np.add(newlines[:-1], 1, out=value_starts[1:])  # each line's first byte
    line_starts = value_starts.reshape(files, lines)
    line_starts += time_text.value_column
    signs = np.take(data, value_starts, out=work.array("sign", count, np.uint8))
    negative = np.equal(signs, 45, out=work.array("negative", count, np.bool_))
    first_digit = np.subtract(value_starts, newlines, out=value_starts)
    first_digit += _WINDOW - 1  # the column of the value's first digit in the window
    first_digit += negative
    digits = heads  # the time texts are checked: their words take the values' digits
    np.copyto(digits, windows[1:, 0])
    words = digits.view("<u8").reshape(-1, 2)
    return _window_numbers(words, first_digit, negative, 10, out.reshape(-1), work)


#: Lines a pass of the fast path reads at a time: its arrays (a few hundred kB) stay in the
#: processor's cache.
_CHUNK_LINES = 1 << 15


def _parse_general(
    blobs: list[bytes], names: list[str]
) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]:
    """As :func:`_parse_channels`, for any files (each blob ends with a newline).

    The files are parsed as one text by pandas' C parser; each file's rows are
    then those of its lines (the files are cut where each file's lines end).
    Only when the parse fails is each file read line by line, to name the
    first bad line.
    """
    joined = b"".join(blobs)
    newlines = np.flatnonzero(np.frombuffer(joined, np.uint8) == 10)
    # the line each file starts on: the newlines before its first byte
    edges = np.searchsorted(newlines, np.cumsum([0] + [len(blob) for blob in blobs]))
    if newlines.size and np.diff(newlines, prepend=-1).max() > MAX_LINE_BYTES + 1:
        file = int(np.searchsorted(edges, int(np.argmax(np.diff(newlines, prepend=-1))), "right"))
        _diagnose(blobs[file - 1], names[file - 1])
    try:
        frame = pd.read_csv(
            io.BytesIO(joined),
            sep="\t",
            header=None,
            dtype=np.float64,
            engine="c",
            skip_blank_lines=False,
            na_filter=False,
        )
        data = frame.to_numpy()
        ok = data.shape == (newlines.size, 2) and bool(np.isfinite(data).all())
    except (ValueError, pd.errors.ParserError):
        ok = False
    if not ok:
        for blob, name in zip(blobs, names):
            _diagnose(blob, name)
        raise ValueError(f"could not read {', '.join(names)} as numbers")  # pragma: no cover
    counts = np.diff(edges)
    if (counts == counts[0]).all():  # the usual case: one time base, compared in one pass
        size = int(counts[0])
        times_of = data[:, 0].reshape(len(blobs), size)
        if (times_of == times_of[0]).all():
            return times_of[0].copy(), data[:, 1].reshape(len(blobs), size).copy()
    # the time bases differ: name the files whose time column differs from most channels'
    times = [data[start:stop, 0] for start, stop in zip(edges[:-1], edges[1:])]
    shapes = Counter(
        (t.size, t.tobytes()) for t in times
    )  # the time base most of the channels share
    (size, common), _ = shapes.most_common(1)[0]
    reference = next(k for k, t in enumerate(times) if t.size == size and t.tobytes() == common)
    for name, time in zip(names, times):
        if time.size != size or time.tobytes() != common:
            raise ValueError(
                f"{name} has a time column different from {names[reference]}'s "
                f"({_describe_time(time)} against {_describe_time(times[reference])}"
                + (
                    f", shared by {shapes[(size, common)]} of the {len(names)} channels"
                    if len(names) > 2
                    else ""
                )
                + "): channels must share one time base to be read together"
            )
    return times[reference].copy(), data[:, 1].reshape(len(blobs), size).copy()


def _test_number(lines: list[str], stem: str, source: str) -> int:
    """The test number of the ``# ... Test Number: N`` comment and of the file name; they agree."""
    commented = None
    for line in lines:
        if _heading(line) is not None:
            break
        if line.startswith("#"):
            match = re.search(r"Test Number:\s*(\d{1,9})\b", line)
            if match:
                commented = int(match.group(1))
    named = re.fullmatch(r"[A-Za-z]*(\d{1,9})", stem)
    from_name = int(named.group(1)) if named else None
    if commented is not None and from_name is not None and commented != from_name:
        raise ValueError(
            f"{source}: its comment says Test Number {commented} but the file is named for "
            f"test {from_name}: files of two tests mixed up?"
        )
    for number in (commented, from_name):
        if number is not None:
            return number
    return 0


def _channel_files(archive: _Archive, stem: str, source: str) -> dict[int, str]:
    """Channel number -> file name of the files ``{stem}.NNN`` (the stem's case may differ)."""
    files: dict[int, str] = {}
    others: Counter[str] = Counter()
    lowered = stem.lower()
    for name in archive.members:
        base, _, extension = name.rpartition(".")
        if not (base and extension.isdigit() and extension.isascii()):
            continue
        if base.lower() == lowered:
            number = int(extension)
            if number in files:
                raise ValueError(
                    f"{archive.path} holds {files[number]!r} and {name!r}: two files of "
                    f"channel {number}"
                )
            files[number] = name
        else:
            others[base] += 1
    if not files and others:
        listed = ", ".join(f"{base}.NNN ({count} files)" for base, count in others.most_common(3))
        raise ValueError(
            f"{archive.path}: the channel files are named {listed}, not {stem}.NNN as the EV5 "
            f"{source} is: name the EV5 as its channel files (vNNNNN.EV5 beside vNNNNN.001, ...)"
        )
    return files


def read_nhtsa_test(path: str | os.PathLike[str]) -> NHTSATest:
    """Read an NHTSA test's EV5 from the zip as downloaded or its unpacked folder.

    Parameters
    ----------
    path : str or os.PathLike
        The zip (``vNNNNNascii.zip``) or the folder holding ``vNNNNN.EV5``
        and the channel files.

    Returns
    -------
    NHTSATest
        Test, vehicle and instrumentation records in SI; channel files are
        listed, not parsed.

    Raises
    ------
    FileNotFoundError
        If ``path`` is neither a file nor a folder.
    ValueError
        If ``path`` is empty; if there is no EV5 or more than one, a file is
        larger than :data:`MAX_FILE_BYTES`, a line longer than
        :data:`MAX_LINE_BYTES`, the zip damaged or encrypted; if the EV5 is cut
        short, a record truncated or holding a non-numeric or out-of-range
        value where a number belongs, a vehicle or channel listed twice, or
        the test numbers of the comment and the file name disagree; the
        message names the file, the line and the field (see the module's notes).
    """
    if isinstance(path, str) and not path.strip():
        raise ValueError(
            f"path must name an NHTSA test (a zip or a folder), got {path!r}: an empty path "
            f"would read the current folder"
        )
    path = v.path(path)
    archive = _Archive(Path(path))
    ev5_names = [name for name in archive.members if name.lower().endswith(".ev5")]
    if len(ev5_names) != 1:
        found = "none" if not ev5_names else ", ".join(sorted(ev5_names))
        raise ValueError(
            f"path {archive.path} must hold exactly one EV5 metadata file "
            f"(vNNNNN.EV5), found {found}"
        )
    ev5_name = ev5_names[0]
    lines = _lines(_text(archive.read([ev5_name])[0], ev5_name), ev5_name)
    sections = _sections(lines, ev5_name)

    line_number, line = sections["TEST"][0]
    test_fields = _fields(line_number, line, "TEST", _TEST_FIELDS, ev5_name)
    closing_speed = _checked(
        v.nonnegative,
        _number(test_fields, 15, "closing speed", "km/h", line_number, ev5_name) / KMH_PER_MS,
        f"{ev5_name}, line {line_number}, field 15 (closing speed [km/h])",
        "closing speed",
        "m/s",
        domain="speed",
    )
    stem = ev5_name[: -len(".ev5")]
    test_number = _test_number(lines, stem, ev5_name)

    vehicles = [_vehicle(n, record, ev5_name) for n, record in sections["VEHICLE"]]
    seen: dict[int, int] = {}
    for (line_number, _), vehicle in zip(sections["VEHICLE"], vehicles):
        if vehicle.number in seen:
            raise ValueError(
                f"{ev5_name}, line {line_number}: vehicle {vehicle.number} again (its first "
                f"VEHICLE record is on line {seen[vehicle.number]}): which one holds is ambiguous"
            )
        seen[vehicle.number] = line_number

    files = _channel_files(archive, stem, ev5_name)
    records = sections["INSTRUMENTATION"]
    columns = _instrumentation(records, files, ev5_name)
    curves = test_fields[18].strip() if len(test_fields) > 18 else ""
    if curves.isdigit() and int(curves) not in (0, len(records)):
        raise ValueError(
            f"{ev5_name}, line {sections['TEST'][0][0]}, field 19 (TOTCRV, the number of "
            f"curves): the TEST record lists {int(curves)} channels but the EV5 holds "
            f"{len(records)} INSTRUMENTATION records: records are missing or added"
        )
    channels = _channel_frame(columns)
    return NHTSATest(
        archive,
        ev5_name,
        test_number,
        test_fields[1].strip(),
        test_fields[8].strip(),
        closing_speed,
        vehicles,
        channels,
    )
