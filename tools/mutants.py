"""A small mutation check of crashmodel's core: does the unit-test suite catch realistic bugs?

Each mutant is one realistic single-point change of a core module (a wrong
operator, an off-by-one, ``<`` for ``<=``, a dropped clip or check, a wrong
constant).  For each one the package and its tests are copied to a temporary
folder, the change is applied there (never to the working tree), and the unit
tests -- not nbval, not the book build, not the browser test -- run against the
copy with a time limit.  A mutant is *killed* when the tests fail (or time out);
it *survives* when they pass.

Usage::

    python tools/mutants.py                # all mutants, kill ratio at the end
    python tools/mutants.py --only fit_    # mutants whose id contains "fit_"
    python tools/mutants.py --list         # the mutants, without running them
    python tools/mutants.py --timeout 300  # seconds per mutant (default 300)
    python tools/mutants.py --only nhtsa. --tests test_nhtsa,test_crash_test
                                           # a quick first pass on some test files; a
                                           # survivor of it must be run again on all of them

A mutant whose original text is no longer found in its module is reported as
*stale* (the code moved on: update its ``old`` text) and counted neither way.
The exit status is 0 when the kill ratio reaches ``--target`` (default 0.95).
"""

from __future__ import annotations

import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


@dataclass(frozen=True)
class Mutant:
    id: str
    module: str  # path under crashmodel/
    old: str  # text that must occur exactly once in the module
    new: str
    why: str


M = Mutant
MUTANTS = [
    # --- the four that survived the suite in issue 12 -------------------------------
    M(
        "fit_limit_speed.skip_first_interval",
        "fitting.py",
        "    for k in range(n):\n",
        "    for k in range(1, n):\n",
        "never considers a v0 below the slowest test",
    ),
    M(
        "fit_limit_speed.no_clip",
        "fitting.py",
        "candidate = np.clip(s_ev[k] / s_vv[k], low, high)",
        "candidate = s_ev[k] / s_vv[k]",
        "a candidate v0 not clipped to its interval",
    ),
    M(
        "from_barrier_test.equal_speeds",
        "linear_model.py",
        "slow = np.asarray(impact_speed <= rebound_speed)",
        "slow = np.asarray(impact_speed < rebound_speed)",
        "impact speed equal to the rebound speed accepted",
    ),
    M(
        "barrier_pulse.max_crush_instant",
        "pulse.py",
        "        t <= loading,\n",
        "        t < loading,\n",
        "unloading force at the instant of maximal crush",
    ),
    # --- linear_model.py ------------------------------------------------------------
    M(
        "maximal_crush.times_b1",
        "linear_model.py",
        "return self._result(impact_speed / self.b1, impact_speed)",
        "return self._result(impact_speed * self.b1, impact_speed)",
        "operator",
    ),
    M(
        "residual_crush.abs_not_clip",
        "linear_model.py",
        "crush = np.maximum(impact_speed - self._limit_speed, 0.0) / self.b1",
        "crush = np.abs(impact_speed - self._limit_speed) / self.b1",
        "dropped clip",
    ),
    M(
        "recoverable_energy.half",
        "linear_model.py",
        "0.5 * self._mass * self._limit_speed",
        "self._mass * self._limit_speed",
        "wrong constant",
    ),
    M(
        "absorbed_energy.half",
        "linear_model.py",
        "energy = 0.5 * self._stiffness *",
        "energy = 1.0 * self._stiffness *",
        "wrong constant",
    ),
    M(
        "impact_speed.minus",
        "linear_model.py",
        "self._limit_speed + self.b1 * residual_crush",
        "self._limit_speed - self.b1 * residual_crush",
        "operator",
    ),
    M(
        "speed_ratio.inverted",
        "_kernels.py",
        "return limit_speed / impact_speed if",
        "return impact_speed / limit_speed if",
        "inverted ratio (scalar path)",
    ),
    M(
        "rebound_speed.maximum",
        "linear_model.py",
        "np.minimum(impact_speed, self._limit_speed)",
        "np.maximum(impact_speed, self._limit_speed)",
        "min for max",
    ),
    M(
        "crash_coefficients.G",
        "linear_model.py",
        "A * A / (2.0 * B)",
        "A * A / B",
        "wrong constant",
    ),
    M(
        "from_crash_coefficients.width",
        "linear_model.py",
        "stiffness = B * width",
        "stiffness = B / width",
        "operator",
    ),
    M(
        "from_campbell.square",
        "linear_model.py",
        "mass * b1 * b1,\n            b0,",
        "mass * b1,\n            b0,",
        "dropped square",
    ),
    M(
        "from_barrier_test.no_rebound",
        "linear_model.py",
        "b1 = (impact_speed - rebound_speed) / residual_crush",
        "b1 = impact_speed / residual_crush",
        "dropped term",
    ),
    M(
        "stiffness_from_crush.square",
        "linear_model.py",
        "mass * np.square(impact_speed / maximal_crush)",
        "mass * (impact_speed / maximal_crush)",
        "dropped square",
    ),
    M(
        "equivalent_barrier_speed.two",
        "linear_model.py",
        "np.sqrt(2.0 * energy / mass)",
        "np.sqrt(energy / mass)",
        "wrong constant",
    ),
    M(
        "force_crush_path.smac_n3",
        "linear_model.py",
        'if convention == "smac" and n >= 3:',
        'if convention == "smac" and n > 3:',
        "off by one",
    ),
    M(
        "force_crush_path.last_zero",
        "linear_model.py",
        "        unloading_force[..., -1] = 0.0\n",
        "",
        "dropped line",
    ),
    # --- restitution.py --------------------------------------------------------------
    M(
        "smac_c_from_restitution.square",
        "restitution.py",
        "1.0 - np.sqrt(1.0 - e * e)",
        "1.0 - np.sqrt(1.0 - e)",
        "dropped square",
    ),
    M(
        "restitution_from_smac_c.two",
        "restitution.py",
        "np.sqrt(c * (2.0 - c))",
        "np.sqrt(c * (1.0 - c))",
        "wrong constant",
    ),
    M(
        "returned_energy.smac_sign",
        "_kernels.py",
        "recovered_crush * (maximal_crush + residual_crush)",
        "recovered_crush * (maximal_crush - residual_crush)",
        "operator",
    ),
    M(
        "returned_energy.mchenry_dr",
        "_kernels.py",
        "return half_stiffness * maximal_crush * recovered_crush",
        "return half_stiffness * residual_crush * recovered_crush",
        "wrong variable",
    ),
    M(
        "restitution_fraction.mchenry_sqrt",
        "_kernels.py",
        "    return np.sqrt(fraction)\n",
        "    return fraction\n",
        "dropped sqrt",
    ),
    M(
        "unloading_force.smac_boundary",
        "_kernels.py",
        "np.where(crush > residual_crush, stiffness * crush, 0.0)",
        "np.where(crush >= residual_crush, stiffness * crush, 0.0)",
        "boundary < / <=",
    ),
    M(
        "unloading_force.mchenry_dr",
        "_kernels.py",
        "stiffness * maximal_crush / (maximal_crush - residual_crush) * above",
        "stiffness * residual_crush / (maximal_crush - residual_crush) * above",
        "wrong variable",
    ),
    M(
        "crush_pair.equal_rejected",
        "restitution.py",
        "excess = np.asarray(recoverable < 0)",
        "excess = np.asarray(recoverable <= 0)",
        "boundary < / <=",
    ),
    # --- fitting.py ------------------------------------------------------------------
    M(
        "fit_campbell.dof",
        "fitting.py",
        "sigma2 = ss_res / (n - 2)",
        "sigma2 = ss_res / (n - 1)",
        "off by one",
    ),
    M(
        "fit_campbell.b0_sign",
        "fitting.py",
        "b0 = float(speed_mean - b1 * crush_mean)",
        "b0 = float(speed_mean + b1 * crush_mean)",
        "operator",
    ),
    M(
        "fit_campbell.r_squared",
        "fitting.py",
        "r_squared = 1.0 - ss_res / ss_tot",
        "r_squared = ss_res / ss_tot",
        "dropped term",
    ),
    M(
        "fit_campbell.minimum",
        "fitting.py",
        'v.nonnegative, "m", 3, "crush")',
        'v.nonnegative, "m", 2, "crush")',
        "off by one",
    ),
    M(
        "fit_limit_speed.residual_dof",
        "fitting.py",
        "residual_std = float(np.sqrt(ss / (n - 1)))",
        "residual_std = float(np.sqrt(ss / n))",
        "off by one",
    ),
    M(
        "fit_limit_speed.maximum",
        "fitting.py",
        "if ss < best[0]:",
        "if ss > best[0]:",
        "comparison",
    ),
    M(
        "fit_stiffness.peak",
        "fitting.py",
        "loading_crush = crush[: peak + 1]",
        "loading_crush = crush[:peak]",
        "off by one",
    ),
    M(
        "fit_stiffness.ss_tot_mean",
        "fitting.py",
        "np.sum((loading_force - loading_force.mean()) ** 2)",
        "np.sum(loading_force ** 2)",
        "dropped term",
    ),
    M(
        "synthetic_sample.no_clip",
        "fitting.py",
        "return np.clip(exact + rng.normal(0.0, noise, speed.size), 0.0, 1.0)",
        "return exact + rng.normal(0.0, noise, speed.size)",
        "dropped clip",
    ),
    # --- simulation.py ---------------------------------------------------------------
    M(
        "simulation.residual_clip",
        "simulation.py",
        "residual = max(maximal - model.recoverable_crush, 0.0)",
        "residual = maximal - model.recoverable_crush",
        "dropped clip",
    ),
    M(
        "simulation.rebound_sign",
        "simulation.py",
        "rebound = float(-y_sep[1])",
        "rebound = float(y_sep[1])",
        "sign",
    ),
    M(
        "simulation.returned_energy",
        "simulation.py",
        "returned_energy=float(y_max[2] - y_sep[2])",
        "returned_energy=float(y_sep[2])",
        "dropped term",
    ),
    M(
        "simulation.last_force",
        "simulation.py",
        "    force2[-1] = 0.0  # the car has left the barrier\n",
        "",
        "dropped line",
    ),
    # --- pulse.py --------------------------------------------------------------------
    M(
        "pulse.smac_arcsin",
        "pulse.py",
        "np.arccos(residual / maximal)",
        "np.arcsin(residual / maximal)",
        "wrong function",
    ),
    M(
        "pulse.mchenry_omega",
        "pulse.py",
        "np.sqrt(model.stiffness * maximal / recovered / model.mass)",
        "np.sqrt(model.stiffness / model.mass)",
        "dropped factor",
    ),
    M(
        "pulse.recovered_clip",
        "pulse.py",
        "recovered = min(maximal, model.recoverable_crush)",
        "recovered = model.recoverable_crush",
        "dropped clip",
    ),
    # --- crash3_energy.py ------------------------------------------------------------
    M(
        "crush_energy.third",
        "crash3_energy.py",
        "(squares + neighbours) / 3.0",
        "(squares + neighbours) / 2.0",
        "wrong constant",
    ),
    M(
        "crush_energy.step",
        "crash3_energy.py",
        "step = damage_width / (n - 1)",
        "step = damage_width / n",
        "off by one",
    ),
    M(
        "crush_energy.pdof_square",
        "crash3_energy.py",
        "(1.0 + tangent * tangent)",
        "(1.0 + tangent)",
        "dropped square",
    ),
    M(
        "crush_energy.pdof_boundary",
        "crash3_energy.py",
        "if largest > PDOF_LIMIT + _PDOF_TOLERANCE:",
        "if largest >= PDOF_LIMIT:",
        "boundary < / <=",
    ),
    # --- collinear.py ----------------------------------------------------------------
    M(
        "collinear.impulse",
        "collinear.py",
        "impulse = (1.0 + e_energy) * mu * closing",
        "impulse = e_energy * mu * closing",
        "dropped term",
    ),
    M(
        "collinear.residual_clip",
        "collinear.py",
        "    residual = np.maximum(maximal - recoverable, 0.0)\n    # delta_m",
        "    residual = maximal - recoverable\n    # delta_m",
        "dropped clip",
    ),
    M(
        "collinear.closing_boundary",
        "collinear.py",
        "slow = np.asarray(closing <= 0)",
        "slow = np.asarray(closing < 0)",
        "boundary < / <=",
    ),
    M(
        "collinear.e_stiffness_swap",
        "collinear.py",
        "np.sqrt((k2 * e_each[0] ** 2 + k1 * e_each[1] ** 2) / (k1 + k2))",
        "np.sqrt((k1 * e_each[0] ** 2 + k2 * e_each[1] ** 2) / (k1 + k2))",
        "swapped variables",
    ),
    # --- planar.py -------------------------------------------------------------------
    M(
        "planar.normal_impulse",
        "planar.py",
        "p_n = -(1.0 + e) * g.u_n / inverse_mass",
        "p_n = -e * g.u_n / inverse_mass",
        "dropped term",
    ),
    M(
        "planar.compliance_nt",
        "planar.py",
        "self.w_nt = a1n * a1t * self.inv_i1",
        "self.w_nt = a1n * a1n * self.inv_i1",
        "wrong variable",
    ),
    M(
        "planar.contact_velocity_sign",
        "planar.py",
        "uy = v1y + body1.yaw_rate * self.r1x",
        "uy = v1y - body1.yaw_rate * self.r1x",
        "wrong sign",
    ),
    M(
        "planar.approach_boundary",
        "planar.py",
        "receding = np.asarray(u_n >= 0.0)",
        "receding = np.asarray(u_n > 0.0)",
        "boundary < / <=",
    ),
    M(
        "planar.tangent_turn",
        "planar.py",
        "self.tx, self.ty = -self.ny, self.nx",
        "self.tx, self.ty = self.ny, -self.nx",
        "tangent turned the wrong way",
    ),
    M(
        "planar.pdof_heading",
        "planar.py",
        "pdof1 = _wrap(np.arctan2(py, px) - body1.heading)",
        "pdof1 = _wrap(np.arctan2(py, px) + body1.heading)",
        "wrong sign",
    ),
    M(
        "planar.yaw_rate2_sign",
        "planar.py",
        "dw2 = -_cross(g.r2x, g.r2y, px, py) * g.inv_i2",
        "dw2 = _cross(g.r2x, g.r2y, px, py) * g.inv_i2",
        "wrong sign",
    ),
    M(
        "planar.critical_denominator",
        "planar.py",
        "denominator = g.u_t * g.w_nt - (1.0 + e) * g.u_n * g.w_tt",
        "denominator = g.u_t * g.w_nt - (1.0 + e) * g.u_n * g.w_nn",
        "wrong variable",
    ),
    M(
        "planar.energy_cross_term",
        "planar.py",
        "2.0 * g.w_nt * p_n * p_t",
        "g.w_nt * p_n * p_t",
        "dropped factor",
    ),
    M(
        "planar.vehicle_frame",
        "planar.py",
        "-s * x + c * y",
        "s * x + c * y",
        "wrong sign",
    ),
    M(
        "planar.model_e_stiffness",
        "planar.py",
        "e2 = np.minimum(1.0, models[1].recoverable_crush * k2 / peak)",
        "e2 = np.minimum(1.0, models[1].recoverable_crush * k1 / peak)",
        "swapped variables",
    ),
    M(
        "planar.sticking_ratio",
        "planar.py",
        "        return -g.w_nt / g.w_tt\n",
        "        return -g.w_nt / g.w_nn\n",
        "wrong variable",
    ),
    M(
        "planar.sticks_bound",
        "planar.py",
        "return abs(g.w_nt) <= (friction + _ROUNDING) * g.w_tt",
        "return abs(g.w_nt) <= (friction + _ROUNDING) * g.w_nn",
        "wrong variable",
    ),
    M(
        "planar.yaw_inertia_fraction",
        "planar.py",
        "inertia = m * length * length * fraction * (1.0 - fraction)",
        "inertia = m * length * length * fraction * fraction",
        "wrong variable",
    ),
    M(
        "reconstruction.effective_mass_arm",
        "reconstruction.py",
        "return self._result(gyration / (gyration + arm * arm))",
        "return self._result(gyration / (gyration + arm))",
        "dropped factor",
    ),
    M(
        "reconstruction.delta_v_effective",
        "reconstruction.py",
        "dv1, dv2 = impulse / m1, impulse / m2",
        "dv1, dv2 = impulse / (m1 * gamma1), impulse / m2",
        "Delta V of the effective mass, not the car's",
    ),
    # --- uncertainty.py --------------------------------------------------------------
    M(
        "propagate.n_minimum",
        "uncertainty.py",
        'n = v.integer(n, "n", 2, "monte carlo samples")',
        'n = v.integer(n, "n", 1, "monte carlo samples")',
        "off by one",
    ),
    M(
        "propagation.std_ddof",
        "uncertainty.py",
        "np.std(self.samples, axis=0, ddof=1)",
        "np.std(self.samples, axis=0, ddof=0)",
        "off by one",
    ),
    M(
        "propagation.interval_tail",
        "uncertainty.py",
        "tail = 50.0 * (1.0 - level)",
        "tail = 100.0 * (1.0 - level)",
        "wrong constant",
    ),
    M(
        "uniform.equal_bounds",
        "uncertainty.py",
        'np.any(np.asarray(self.low) >= np.asarray(self.high)):\n            raise ValueError(f"Uniform',
        'np.any(np.asarray(self.low) > np.asarray(self.high)):\n            raise ValueError(f"Uniform',
        "boundary < / <=",
    ),
    # --- units.py, _validation.py, tables.py ------------------------------------------
    M(
        "units.kmh_to_ms",
        "units.py",
        '1.0 / KMH_PER_MS, "speed_kmh"',
        'KMH_PER_MS, "speed_kmh"',
        "inverted factor",
    ),
    M(
        "validation.positive_zero",
        "_validation.py",
        '0.0, math.inf, False, False, "positive and finite"',
        '0.0, math.inf, True, False, "positive and finite"',
        "boundary < / <=",
    ),
    M(
        "validation.unit_interval_one",
        "_validation.py",
        '0.0, 1.0, True, True, "between 0 and 1"',
        '0.0, 1.0, True, False, "between 0 and 1"',
        "boundary < / <=",
    ),
    # --- the guards of issue 12 --------------------------------------------------------
    M(
        "domain.low_edge",
        "_validation.py",
        "if lo >= bounds.low and hi <= bounds.high:",
        "if lo > bounds.low and hi <= bounds.high:",
        "boundary < / <= at the domain's lower edge",
    ),
    M(
        "domain.high_edge",
        "_validation.py",
        "if lo >= bounds.low and hi <= bounds.high:",
        "if lo >= bounds.low and hi < bounds.high:",
        "boundary < / <= at the domain's upper edge",
    ),
    M(
        "output.finite_guard",
        "_validation.py",
        "        if not math.isfinite(result):\n            raise _not_finite(result)\n",
        "",
        "dropped finite-result check",
    ),
    M(
        "integration.tolerance_warning",
        "_integration.py",
        "if rtol > ACCURATE_RTOL:",
        "if rtol >= ACCURATE_RTOL:",
        "boundary < / <=",
    ),
    M(
        "integration.resolvable",
        "_integration.py",
        "if recoverable_crush < SMALLEST_RECOVERED_FRACTION * maximal_crush:",
        "if recoverable_crush < SMALLEST_RECOVERED_FRACTION * recoverable_crush:",
        "wrong variable",
    ),
    M(
        "fit_stiffness.positive_k",
        "fitting.py",
        "if not stiffness > 0:",
        "if not stiffness >= 0:",
        "boundary < / <=",
    ),
    M(
        "unloading_force.beyond",
        "restitution.py",
        "beyond = np.asarray(crush > dm)",
        "beyond = np.asarray(crush > dr)",
        "wrong variable",
    ),
    M(
        "collinear.recovered",
        "collinear.py",
        "recovered = np.minimum(maximal, recoverable)",
        "recovered = maximal - residual",
        "the precision-losing difference",
    ),
    M(
        "tables.printed_tolerance",
        "tables.py",
        "return 0.5 * 10.0 ** (-decimals)",
        "return 5.0 * 10.0 ** (-decimals)",
        "wrong constant",
    ),
    # --- nhtsa.py (issue 29) ---------------------------------------------------------
    M(
        "nhtsa.pdof_in_degrees",
        "nhtsa.py",
        "pdof=math.radians(pdof_deg),",
        "pdof=pdof_deg,",
        "PDOF left in degrees",
    ),
    M(
        "nhtsa.record_one_field_short",
        "nhtsa.py",
        "    if len(fields) < expected:\n",
        "    if len(fields) < expected - 1:\n",
        "a record one field short accepted",
    ),
    M(
        "nhtsa.file_stem_check_dropped",
        "nhtsa.py",
        "        if base.lower() == lowered:\n",
        "        if True:\n",
        "another test's channel files taken as this test's",
    ),
    M(
        "nhtsa.last_member_wins",
        "nhtsa.py",
        "            if other is not None:\n",
        "            if False:\n",
        "two members of one name: the last one wins",
    ),
    M(
        "nhtsa.final_newline_padding_dropped",
        "nhtsa.py",
        'if not blob.endswith(b"\\n"):  # a file without final newline must not run into the next',
        "if False:",
        "a file without final newline runs into the next one",
    ),
    M(
        "nhtsa.test_number_from_file_name_only",
        "nhtsa.py",
        "    for number in (commented, from_name):\n",
        "    for number in (from_name,):\n",
        "the comment's test number ignored",
    ),
    M(
        "nhtsa.test_numbers_disagree_silently",
        "nhtsa.py",
        "if commented is not None and from_name is not None and commented != from_name:",
        "if False:",
        "comment and file name disagree, no word said",
    ),
    M(
        "nhtsa.member_read_unbounded",
        "nhtsa.py",
        "data = inflater.decompress(packed, MAX_FILE_BYTES + 1)  # never more",
        "data = inflater.decompress(packed)",
        "a zip bomb decompressed whole",
    ),
    M(
        "nhtsa.declared_size_trusted_only",
        "nhtsa.py",
        "        info = self._infos[member]\n        if info.file_size > MAX_FILE_BYTES:\n"
        "            raise _too_big(name, info.file_size, self.path)\n",
        "        info = self._infos[member]\n",
        "the declared member size not checked before reading",
    ),
    M(
        "nhtsa.crc_unchecked",
        "nhtsa.py",
        "        if len(data) != info.file_size or _CRC32(data) != info.CRC:\n",
        "        if False:\n",
        "a member's flipped bytes read as data",
    ),
    M(
        "nhtsa.fast_path_point_unchecked",
        "nhtsa.py",
        "    if np.bitwise_or.reduce(decimals) & _POINT_AND_END:  # no point where it belongs\n",
        "    if False:\n",
        "a value without its point read as fixed-point millionths",
    ),
    M(
        "nhtsa.fast_path_time_text_unchecked",
        "nhtsa.py",
        "    if np.not_equal(head_words, time_text.words, out=differs).any():\n",
        "    if False:\n",
        "a file's time column taken from the first file's without a look",
    ),
    M(
        "nhtsa.fast_path_digits_unchecked",
        "nhtsa.py",
        "    if words.view(np.uint8).max() > 9:  # a byte that is no digit\n",
        "    if False:\n",
        "a byte that is no digit read as one",
    ),
    M(
        "nhtsa.fast_path_time_sign_dropped",
        "nhtsa.py",
        "        negative = text[starts] == 45\n",
        "        negative = text[starts] == 0\n",
        "the first file's negative times read as positive",
    ),
    M(
        "nhtsa.fast_path_value_sign_dropped",
        "nhtsa.py",
        "    np.bitwise_or(bits, sign, out=bits)\n",
        "    pass\n",
        "the values' minus signs dropped",
    ),
    M(
        "nhtsa.fast_path_two_newlines_a_word",
        "nhtsa.py",
        "    if found.size != np.count_nonzero(is_newline):  # a word of two newlines\n",
        "    if False:\n",
        "a word of two newlines taken for one: a line lost",
    ),
    M(
        "nhtsa.long_channel_line_accepted",
        "nhtsa.py",
        "if newlines.size and np.diff(newlines, prepend=-1).max() > MAX_LINE_BYTES + 1:",
        "if False:",
        "no line limit in the channel files",
    ),
    M(
        "nhtsa.long_ev5_line_accepted",
        "nhtsa.py",
        "    if lines and max(map(len, lines)) > MAX_LINE_BYTES:  # one pass; then find the first\n",
        "    if False:\n",
        "no line limit in the EV5",
    ),
    M(
        "nhtsa.no_end_check",
        "nhtsa.py",
        '    if "END" not in sections:\n',
        "    if False:\n",
        "an EV5 cut at a line boundary read as whole",
    ),
    M(
        "nhtsa.no_curve_count_check",
        "nhtsa.py",
        "if curves.isdigit() and int(curves) not in (0, len(records)):",
        "if False:",
        "TOTCRV not held against the records",
    ),
    M(
        "nhtsa.channel_twice",
        "nhtsa.py",
        "        if number in lines_of:\n",
        "        if False:\n",
        "a channel listed twice accepted",
    ),
    M(
        "nhtsa.vehicle_twice",
        "nhtsa.py",
        "        if vehicle.number in seen:\n",
        "        if False:\n",
        "a vehicle listed twice: the first one returned",
    ),
    M(
        "nhtsa.second_test_record",
        "nhtsa.py",
        '    if len(sections["TEST"]) > 1:\n',
        "    if False:\n",
        "two TEST records accepted",
    ),
    M(
        "nhtsa.mass_any_finite",
        "nhtsa.py",
        "        v.positive,\n        number(11,",
        "        v.finite,\n        number(11,",
        "a negative or zero test mass accepted",
    ),
    M(
        "nhtsa.speed_any_finite",
        "nhtsa.py",
        "        v.nonnegative,\n        number(42,",
        "        v.finite,\n        number(42,",
        "a negative impact speed accepted",
    ),
    M(
        "nhtsa.pdof_nan_passes",
        "nhtsa.py",
        "    if not abs(pdof_deg) <= _PDOF_LIMIT_DEG:  # NaN fails too\n",
        "    if abs(pdof_deg) > _PDOF_LIMIT_DEG:\n",
        "a PDOF of NaN accepted",
    ),
    M(
        "nhtsa.width_unchecked",
        "nhtsa.py",
        "    if value == 0.0 or low <= value <= high:\n",
        "    if True:\n",
        "a width in the wrong unit accepted",
    ),
    M(
        "nhtsa.width_from_wheelbase_field",
        "nhtsa.py",
        'width=_span(number(15, "VEHWID", "mm")',
        'width=_span(number(13, "VEHWID", "mm")',
        "the width read from field 13",
    ),
    M(
        "nhtsa.description_from_last_field",
        "nhtsa.py",
        "                f[19].strip(),\n",
        "                f[-1].strip(),\n",
        "the description read from the comment field",
    ),
    M(
        "nhtsa.si_overflow_unchecked",
        "nhtsa.py",
        "        if not np.isfinite(total) and not np.isfinite(converted).all():\n",
        "        if False:\n",
        "a sample of 1e308 g returned as inf",
    ),
    M(
        "nhtsa.degrees_not_converted",
        "nhtsa.py",
        '"DEG": (math.pi / 180.0, "rad"),',
        '"DEG": (1.0, "rad"),',
        "wrong constant",
    ),
    M(
        "nhtsa.kph_inverted",
        "nhtsa.py",
        '"KPH": (1.0 / KMH_PER_MS, "m/s"),',
        '"KPH": (KMH_PER_MS, "m/s"),',
        "inverted conversion",
    ),
    M(
        "nhtsa.time_values_not_compared",
        "nhtsa.py",
        "        if (times_of == times_of[0]).all():\n",
        "        if True:\n",
        "channels of one length but different times read together",
    ),
    M(
        "nhtsa.excerpt_whole_line",
        "nhtsa.py",
        'return f"{text[:EXCERPT_CHARACTERS]!r}... ({len(text):,} characters)"',
        'return f"{text!r}... ({len(text):,} characters)"',
        "messages copy the whole bad line",
    ),
    M(
        "nhtsa.crlf_kept",
        "nhtsa.py",
        '    return [line.removesuffix("\\r") for line in lines]\n',
        "    return lines\n",
        "CRLF line ends kept in the EV5's fields",
    ),
    M(
        "nhtsa.members_unlimited",
        "nhtsa.py",
        "        if len(members) > MAX_MEMBERS:\n",
        "        if False:\n",
        "a zip of any number of files",
    ),
    M(
        "nhtsa.empty_path_reads_cwd",
        "nhtsa.py",
        "    if isinstance(path, str) and not path.strip():\n",
        "    if False:\n",
        "read_nhtsa_test('') reads the current folder",
    ),
    M(
        "nhtsa.closing_speed_negative",
        "nhtsa.py",
        "        v.nonnegative,\n        _number(test_fields, 15,",
        "        v.finite,\n        _number(test_fields, 15,",
        "a negative closing speed accepted",
    ),
    # --- filters.py ------------------------------------------------------------------
    M(
        "filters.no_edge_padding",
        "filters.py",
        "pad = min(samples - 1, int(math.ceil(_PAD_DURATION * float(sample_rate))))",
        "pad = 0",
        "edge padding set to 0",
    ),
    M(
        "filters.even_padding",
        "filters.py",
        'padtype="odd"',
        'padtype="even"',
        "even reflection at the ends",
    ),
    M(
        "filters.pad_1ms",
        "filters.py",
        "_PAD_DURATION = 0.010  # s",
        "_PAD_DURATION = 0.001  # s",
        "1 ms of padding",
    ),
    M(
        "filters.twice_design_frequency_accepted",
        "filters.py",
        "    if not checked_rate > 2.0 * design_frequency:\n",
        "    if checked_rate < 2.0 * design_frequency:\n",
        "a sample rate of exactly twice the design frequency accepted",
    ),
    M(
        "filters.design_factor",
        "filters.py",
        "_DESIGN_FACTOR = 2.0775",
        "_DESIGN_FACTOR = 2.0",
        "wrong constant",
    ),
    M(
        "filters.no_prewarp",
        "filters.py",
        "wa = math.tan(math.pi * design_frequency / checked_rate)",
        "wa = math.pi * design_frequency / checked_rate",
        "the bilinear prewarp dropped",
    ),
    M(
        "filters.numerator_middle",
        "filters.py",
        "b = np.array([a0, 2.0 * a0, a0])",
        "b = np.array([a0, a0, a0])",
        "wrong constant",
    ),
    M(
        "filters.damping",
        "filters.py",
        "denominator = 1.0 + math.sqrt(2.0) * wa + wa * wa",
        "denominator = 1.0 + 2.0 * wa + wa * wa",
        "wrong constant",
    ),
    # --- crash_test.py ---------------------------------------------------------------
    M(
        "crash_test.wheelbase_band_edge",
        "crash_test.py",
        '(wheelbase <= table["wheelbase_to_m"])',
        '(wheelbase < table["wheelbase_to_m"])',
        "a wheelbase on a band's upper edge left out",
    ),
    M(
        "crash_test.average_over_n",
        "crash_test.py",
        "+ interior) / (crush.shape[-1] - 1)",
        "+ interior) / crush.shape[-1]",
        "off by one",
    ),
    M(
        "crash_test.b0_equal_accepted",
        "crash_test.py",
        "slow = np.asarray(impact_speed <= b0)",
        "slow = np.asarray(impact_speed < b0)",
        "an impact speed equal to b0 accepted",
    ),
    M(
        "crash_test.A_without_b0",
        "crash_test.py",
        "A = mass * b0 * b1 / damage_width",
        "A = mass * b1 / damage_width",
        "dropped factor",
    ),
    M(
        "crash_test.G_without_half",
        "crash_test.py",
        "out(A * A / (2.0 * B))",
        "out(A * A / B)",
        "wrong constant",
    ),
    M(
        "crash_test.car_at_rest",
        "crash_test.py",
        "    if not car.impact_speed > 0.0:\n",
        "    if car.impact_speed < 0.0:\n",
        "a car at rest divides by zero",
    ),
    M(
        "crash_test.load_cell_as_accelerometer",
        "crash_test.py",
        'if row["sensor"] != "AC" or row["vehicle"] != vehicle:',
        'if row["vehicle"] != vehicle:',
        "a load cell accepted as an accelerometer",
    ),
    M(
        "crash_test.no_data_in_comment_ignored",
        "crash_test.py",
        '    if "comment" in test.channels.columns:\n        comments = test._column("comment")\n'
        '        text = [f"{t} {comments[k]}" for t, k in zip(text, positions)]\n',
        "",
        "the no-data mark of the comment ignored",
    ),
    M(
        "crash_test.force_sign",
        "crash_test.py",
        "barrier_force = -cfc_filter(values[count:].sum(axis=0), rate, cfc)",
        "barrier_force = cfc_filter(values[count:].sum(axis=0), rate, cfc)",
        "sign",
    ),
    M(
        "crash_test.rebound_from_peak",
        "crash_test.py",
        "lowest = peak + int(np.argmin(velocity[peak:]))",
        "lowest = peak",
        "rebound read at maximal crush",
    ),
    # --- reconstruction.py -----------------------------------------------------------
    M(
        "reconstruction.impulse_without_1_plus_e",
        "reconstruction.py",
        "impulse = (1.0 + e) * mu * closing",
        "impulse = mu * closing",
        "impulse without (1 + e)",
    ),
    M(
        "reconstruction.impulse_property",
        "reconstruction.py",
        "return (1.0 + self.restitution) * self.reduced_mass * self.closing_speed",
        "return self.reduced_mass * self.closing_speed",
        "impulse without (1 + e)",
    ),
    M(
        "reconstruction.negative_depths_unclipped",
        "reconstruction.py",
        "else np.maximum(measured, 0.0)",
        "else measured",
        "a depth in front of the reference line refused",
    ),
    M(
        "reconstruction.closing_speed_half",
        "reconstruction.py",
        "return mu, absorbed, np.sqrt(2.0 * absorbed / mu)",
        "return mu, absorbed, np.sqrt(absorbed / mu)",
        "wrong constant",
    ),
    M(
        "reconstruction.separation_speed",
        "reconstruction.py",
        "return self.restitution * self.closing_speed",
        "return self.closing_speed",
        "dropped factor",
    ),
    # --- measurements.py -------------------------------------------------------------
    M(
        "measurements.rebound_equal_to_impact",
        "measurements.py",
        'values["rebound_speed"] >= values["impact_speed"]',
        'values["rebound_speed"] > values["impact_speed"]',
        "a rebound equal to the impact speed accepted",
    ),
    M(
        "measurements.header_strip_dropped",
        "measurements.py",
        "frame.columns = [str(c).strip() for c in frame.columns]",
        "frame.columns = [str(c) for c in frame.columns]",
        "a header with a space after it not found",
    ),
    M(
        "measurements.campbell_b0_stderr_in_m_per_s",
        "measurements.py",
        "fit.b0_stderr * KMH_PER_MS",
        "fit.b0_stderr",
        "the b0 standard error left in m/s under a km/h label",
    ),
    M(
        "measurements.km_per_h_inverted",
        "measurements.py",
        '"km_per_h": ("km/h", 1.0 / KMH_PER_MS),',
        '"km_per_h": ("km/h", KMH_PER_MS),',
        "inverted conversion",
    ),
    M(
        "measurements.extra_cells_accepted",
        "measurements.py",
        "        if len(row) > len(header):\n",
        "        if False:\n",
        "an extra cell becomes the index",
    ),
    M(
        "measurements.column_twice_accepted",
        "measurements.py",
        "    if repeated:\n",
        "    if False:\n",
        "a column named twice resolved silently",
    ),
    M(
        "measurements.two_units_accepted",
        "measurements.py",
        "    if len(present) > 1:\n",
        "    if False:\n",
        "one quantity in two units resolved silently",
    ),
    M(
        "measurements.domain_unchecked",
        "measurements.py",
        "    if spec.domain is not None:\n",
        "    if False:\n",
        "width_m = 1500 taken as 1500 m",
    ),
    M(
        "measurements.cells_unstripped",
        "measurements.py",
        'text = frame[header].fillna("").str.strip()',
        'text = frame[header].fillna("")',
        "cells with spaces around them",
    ),
]

#: test files that need the book layer, a notebook kernel, a book build or a browser
_BOOK_IMPORT = re.compile(
    r"^\s*(import|from)\s+(matplotlib|ipywidgets|playwright|nbformat|nbclient|"
    r"crashmodel\.book|crashmodel\.figures|crashmodel\.sliders)\b",
    re.M,
)


def unit_test_files(tests_dir):
    files = []
    for name in sorted(os.listdir(tests_dir)):
        if not (name.startswith("test_") and name.endswith(".py")):
            continue
        with open(os.path.join(tests_dir, name)) as fh:
            text = fh.read()
        if _BOOK_IMPORT.search(text) or "jupyter-book" in text or "jupyter_book" in text:
            continue
        if re.search(r"^pytestmark = .*BOOK_ENVIRONMENT", text, re.M):  # as .ci/floors
            continue  # the book's environment: node_modules, a built book, a browser
        files.append(name)
    return files


def _module_path(root, module):
    return os.path.join(root, "crashmodel", module)


def make_copy(root):
    """Copy the repository's tracked files (the working-tree versions) to ``root``.

    The unit tests read some files beside the package (the book's pages, the book's
    configuration, data provenance); a copy of every tracked file keeps them true.
    Untracked files (build output, virtual environments) are left out.
    """
    listed = subprocess.run(["git", "ls-files", "-z"], cwd=REPO, capture_output=True)
    if listed.returncode == 0:
        names = [n for n in listed.stdout.decode().split("\0") if n]
    else:  # not a git checkout: the package, its tests and the pages they read
        names = [
            os.path.relpath(os.path.join(d, f), REPO)
            for top in ("crashmodel", "tests", "book", "data")
            for d, _, fs in os.walk(os.path.join(REPO, top))
            for f in fs
            if "__pycache__" not in d
        ] + ["pyproject.toml"]
    for name in names:
        source = os.path.join(REPO, name)
        if not os.path.isfile(source):  # deleted in the working tree
            continue
        target = os.path.join(root, name)
        os.makedirs(os.path.dirname(target), exist_ok=True)
        shutil.copy2(source, target)


def run_tests(root, files, timeout):
    env = dict(
        os.environ,
        PYTHONPATH=root,
        PYTHONDONTWRITEBYTECODE="1",
        OPENBLAS_NUM_THREADS="1",
        OMP_NUM_THREADS="1",
    )
    command = [
        sys.executable,
        "-m",
        "pytest",
        "-x",
        "-q",
        "-p",
        "no:cacheprovider",
        "--no-cov",
        "-o",
        "addopts=",
        "--rootdir",
        root,
    ] + [os.path.join("tests", f) for f in files]
    started = time.time()
    try:
        done = subprocess.run(
            command, cwd=root, env=env, capture_output=True, text=True, timeout=timeout
        )
    except subprocess.TimeoutExpired:
        return "timeout", time.time() - started, ""
    tail = (done.stdout or "").strip().splitlines()
    return (
        ("passed" if done.returncode == 0 else "failed"),
        time.time() - started,
        (tail[-1] if tail else done.stderr[-300:]),
    )


#: test files (stems) that exercise a module most directly, tried first
_TESTS_FIRST = {
    "_kernels.py": ("test_restitution", "test_boundaries", "test_simulation"),
    "_validation.py": ("test_validation", "test_edges"),
    "_integration.py": ("test_edges", "test_simulation"),
    "linear_model.py": ("test_linear_model", "test_boundaries"),
    "fitting.py": ("test_boundaries", "test_fitting"),
    "pulse.py": ("test_boundaries", "test_pulse"),
    "simulation.py": ("test_boundaries", "test_simulation"),
    "uncertainty.py": ("test_boundaries", "test_uncertainty"),
    "collinear.py": ("test_collinear", "test_edges"),
    "restitution.py": ("test_restitution", "test_edges"),
    "crash3_energy.py": ("test_crush_energy",),
    "nhtsa.py": ("test_nhtsa", "test_crash_test"),
    "filters.py": ("test_filters", "test_crash_test"),
    "crash_test.py": ("test_crash_test",),
    "measurements.py": ("test_measurements",),
    "planar.py": ("test_planar",),
    "reconstruction.py": ("test_reconstruction", "test_planar"),
}


def _ordered(files, module):
    """Tests of the mutated module first, so that -x stops early."""
    stem = module[:-3].lstrip("_")
    hints = _TESTS_FIRST.get(module, ())
    first = [f for hint in hints for f in files if f == hint + ".py"]
    first += [f for f in files if stem in f and f not in first]
    return first + [f for f in files if f not in first]


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--only", help="substrings of mutant ids, comma-separated")
    parser.add_argument("--list", action="store_true")
    parser.add_argument("--timeout", type=float, default=300.0)
    parser.add_argument("--target", type=float, default=0.95)
    parser.add_argument(
        "--tests",
        help="comma-separated test-file stems to run instead of every unit-test file "
        "(a quick first pass: its survivors must be run again without it)",
    )
    args = parser.parse_args(argv)
    only = args.only.split(",") if args.only else []
    mutants = [m for m in MUTANTS if not only or any(o in m.id for o in only)]
    if args.list:
        for m in mutants:
            print(f"{m.id:40s} {m.module:18s} {m.why}")
        print(f"{len(mutants)} mutants")
        return 0

    with tempfile.TemporaryDirectory(prefix="crashmodel-mutants-") as root:
        make_copy(root)
        files = unit_test_files(os.path.join(root, "tests"))
        if args.tests:
            chosen = [stem.strip() + ".py" for stem in args.tests.split(",") if stem.strip()]
            unknown = [name for name in chosen if name not in files]
            if unknown:
                print(f"--tests: not unit-test files: {', '.join(unknown)}")
                return 2
            files = chosen
        check = subprocess.run(
            [sys.executable, "-c", "import crashmodel; print(crashmodel.__file__)"],
            cwd=root,
            env=dict(os.environ, PYTHONPATH=root),
            capture_output=True,
            text=True,
        )
        if not check.stdout.strip().startswith(root):
            print(f"the copy is not the package imported: {check.stdout} {check.stderr}")
            return 2
        status, seconds, tail = run_tests(root, files, args.timeout)
        print(f"unmutated unit tests ({len(files)} files): {status} in {seconds:.0f} s  {tail}")
        if status != "passed":
            return 2
        killed, survived, stale = [], [], []
        started = time.time()
        for m in mutants:
            path = _module_path(root, m.module)
            with open(path) as fh:
                original = fh.read()
            if original.count(m.old) != 1:
                stale.append(m)
                print(f"  STALE     {m.id} (text found {original.count(m.old)} times)")
                continue
            with open(path, "w") as fh:
                fh.write(original.replace(m.old, m.new))
            try:
                status, seconds, tail = run_tests(root, _ordered(files, m.module), args.timeout)
            finally:
                with open(path, "w") as fh:
                    fh.write(original)
            (survived if status == "passed" else killed).append(m)
            word = {"passed": "SURVIVED", "failed": "killed", "timeout": "killed (timeout)"}
            print(f"  {word[status]:9s} {m.id}  [{m.why}]  {seconds:.0f} s", flush=True)
        counted = len(killed) + len(survived)
        ratio = len(killed) / counted if counted else 0.0
        print(
            f"\n{len(killed)} of {counted} mutants killed ({100 * ratio:.1f} %), "
            f"{len(stale)} stale, {time.time() - started:.0f} s"
        )
        for m in survived:
            print(f"  survived: {m.id} ({m.module}): {m.why}")
        return 0 if ratio >= args.target else 1


if __name__ == "__main__":
    sys.exit(main())
