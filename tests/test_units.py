"""Unit parsing and display: exact conversion factors (NIST SP 811) and round trips."""

from __future__ import annotations

import math

import pytest
from hypothesis import given
from hypothesis import strategies as st

from ipeep import InputError
from ipeep.units import (
    KINDS,
    convert,
    degree_of_curve_to_radius,
    display,
    format_si,
    parse_quantity,
    radius_to_degree_of_curve,
)


@pytest.mark.parametrize(
    ("text", "kind", "si"),
    [
        ("92.5 short_ton", "mass", 92.5 * 907.18474),  # 1 short ton = 2000 lb = 907.18474 kg exactly
        ("120 mph", "speed", 120 * 0.44704),  # 1 mph = 0.44704 m/s exactly
        ("3 in", "small_length", 0.0762),
        ("4400 hp", "power", 4400 * 745.69987158227022),  # mechanical horsepower
        ("25 kV", "voltage", 25_000.0),
        ("1.2 mph/s", "acceleration", 1.2 * 0.44704),
        ("60 lbf", "force", 60 * 4.4482216152605),
        ("110 ft**2", "area", 110 * 0.09290304),
        ("2 deg", "angle", math.radians(2)),
        ("5 %", "ratio", 0.05),
        ("12 permille", "ratio", 0.012),
        ("15 psf", "pressure", 15 * 4.4482216152605 / 0.09290304),
        ("0.8 lbf/short_ton", "specific_resistance", 0.8 * 4.4482216152605 / 907.18474),
    ],
)
def test_parse_exact_factors(text, kind, si):
    assert parse_quantity(text, kind) == pytest.approx(si, rel=1e-12)


def test_plain_numbers_refused_where_a_unit_is_needed():
    with pytest.raises(InputError, match="has no unit"):
        parse_quantity(120, "speed")
    assert parse_quantity(0.3, "ratio") == 0.3


@pytest.mark.parametrize(
    ("text", "kind", "message"),
    [
        ("120 kg", "speed", "dimension"),
        ("abc", "speed", "cannot read"),
        ("3 in", "angle", "angle"),
        ("2 deg", "ratio", "angle"),
        ("nan mph", "speed", "finite"),
    ],
)
def test_bad_quantities(text, kind, message):
    with pytest.raises(InputError, match=message):
        parse_quantity(text, kind, field="x.y")


def test_degree_of_curve_chord_definition():
    # AREMA: a 1-degree curve (100-ft chord) has R = 5729.65 ft; the arc definition would give 5729.58 ft
    assert degree_of_curve_to_radius(math.radians(1.0)) / 0.3048 == pytest.approx(5729.65, abs=0.01)
    assert radius_to_degree_of_curve(degree_of_curve_to_radius(0.07)) == pytest.approx(0.07, rel=1e-12)
    with pytest.raises(InputError):
        radius_to_degree_of_curve(10.0)


def test_display_us_and_si():
    assert display(53.6448, "speed") == "120.0 mph"
    assert display(53.6448, "speed", "si") == "193.1 km/h"
    value, unit = convert(3.6e6, "energy")
    assert (value, unit) == (pytest.approx(1.0), "kWh")


@given(st.data())
def test_si_text_round_trips(data):
    kind = data.draw(st.sampled_from(sorted(KINDS)))
    spec = KINDS[kind]
    low = 0.0 if kind == "temperature" else -spec.limit
    value = data.draw(st.floats(min_value=low, max_value=spec.limit).filter(lambda v: v == 0 or abs(v) >= spec.tiny))
    assert parse_quantity(format_si(value, kind), kind) == pytest.approx(value, rel=1e-12, abs=1e-300)


@given(st.data())
def test_values_outside_the_physical_range_are_refused(data):
    kind = data.draw(st.sampled_from(sorted(KINDS)))
    spec = KINDS[kind]
    too_big = data.draw(st.floats(min_value=spec.limit, exclude_min=True, allow_infinity=False))
    too_small = ([data.draw(st.floats(min_value=0.0, max_value=spec.tiny, exclude_min=True, exclude_max=True))]
                 if spec.tiny else [])
    for value in (too_big, -too_big, *too_small):
        with pytest.raises(InputError, match="physical range|too small"):
            parse_quantity(format_si(value, kind), kind)


@pytest.mark.parametrize("text", ["1 mph**1000000", "1 mph ** -99", "1 m^13", "1 m**(1e9)"])
def test_huge_powers_are_refused_quickly(text):
    with pytest.raises(InputError, match="power"):
        parse_quantity(text, "speed" if "mph" in text else "length")


def test_long_text_is_refused_in_linear_time():
    import time

    start = time.perf_counter()
    for n in (20_000, 100_000):
        with pytest.raises(InputError, match="too long"):
            parse_quantity("1" + "0" * n + " m", "length")
        with pytest.raises(InputError, match="too long"):
            parse_quantity("1 " + "m*" * n + "m", "length")
    assert time.perf_counter() - start < 1.0


UNITS = [("mph", "speed"), ("km/h", "speed"), ("short_ton", "mass"), ("t", "mass"), ("lbf/mph**2", "quadratic_drag"),
         ("N*m*s", "rotational_damping"), ("deg", "angle"), ("%", "ratio"), ("permille", "ratio"), ("ft**2", "area"),
         ("kWh/gallon", "specific_energy_volume"), ("USD/mi", "money_per_distance"), ("s**-1", "frequency"),
         ("in", "small_length"), ("mph/s", "acceleration"), ("hp", "power")]


@given(st.floats(min_value=-1e12, max_value=1e12, allow_nan=False), st.sampled_from(UNITS))
def test_fast_number_unit_path_equals_pint(number, unit_kind):
    from ipeep.units import _parse_text, _parse_with_pint

    unit, kind = unit_kind
    text = f"{number!r} {unit}"
    assert _parse_text(text, kind) == pytest.approx(_parse_with_pint(text, kind), rel=1e-12, abs=1e-300)


def test_sums_and_offsets_take_the_full_parser():
    assert parse_quantity("3 in + 2 in", "small_length") == pytest.approx(5 * 0.0254)
    assert parse_quantity("32 degF", "temperature") == pytest.approx(273.15)
    with pytest.raises(InputError, match="has no unit"):
        parse_quantity("5", "speed")


def test_the_unit_table_holds_pints_own_answers():
    """Every entry of the bundled table (read instead of importing pint) is what pint answers now, and the table
    covers every unit and text of the bundled files and schema defaults, so a run on bundled data never loads
    pint."""
    from ipeep.io.unit_table import bundled_texts
    from ipeep.units import _unit_table, build_unit_table

    table = _unit_table()
    fresh = build_unit_table(bundled_texts())
    for section in ("scale", "whole", "convert", "symbol"):
        assert table[section] == fresh[section], section
    assert table["convert"]["speed"]["us"] == [pytest.approx(1 / 0.44704, rel=1e-15), "mph"]
    assert table["whole"]["temperature"]["-40 degF"] == pytest.approx(233.15, rel=1e-15)


def test_a_run_on_bundled_data_does_not_import_pint():
    import subprocess
    import sys

    code = ("import sys, ipeep\nfrom ipeep.data import bundled_files\nfrom ipeep.units import display\n"
            "for name in bundled_files(): ipeep.load(name)\n"
            "for kind in ('speed', 'mass', 'energy', 'money_per_energy'): display(1.0, kind, 'us'); "
            "display(1.0, kind, 'si')\n"
            "print('pint' in sys.modules, 'pandas' in sys.modules)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True, timeout=120)
    assert out.stdout.split() == ["False", "False"]


@given(st.floats(min_value=0.0, max_value=1e4, allow_nan=False))
def test_temperatures_are_displayed_as_pint_converts_them(kelvin):
    from ipeep.units import _convert_with_pint

    for units, target in (("us", "degF"), ("si", "degC")):
        assert convert(kelvin, "temperature", units) == _convert_with_pint(kelvin, "temperature", target)


def test_units_outside_the_table_go_to_pint():
    from ipeep.units import _unit_table

    assert "yard" not in str(_unit_table())
    assert parse_quantity("3 yard", "distance") == pytest.approx(3 * 0.9144, rel=1e-15)
