"""Shading parameters as objects: presets with the JSON keys as attributes (degrees),
JSON in and out, and refusal of bad values with the old value kept."""
import pytest

import cycleshade as cs


def test_a_preset_has_the_json_keys_as_attributes():
    p = cs.preset("fig8b")
    assert p.pattern == "cycle"
    assert p.cycle.mapping.spacing_deg == pytest.approx(10)
    p.cycle.mapping.spacing_deg = 6
    assert cs.Shading.from_json(p.to_json()) == p
    assert cs.Shading.from_json(p.to_json()).cycle.mapping.spacing_deg == 6
    assert "fig8b" in cs.preset_names()


def test_json_may_start_from_a_preset():
    p = cs.Shading.from_json('{"from_preset": "kinks", "cycle": {"strength": 0.25}}')
    assert p.cycle.strength == 0.25
    assert p.cycle.mapping.profile == cs.preset("kinks").cycle.mapping.profile


def test_bad_values_raise_valueerror_and_keep_the_old_value():
    p = cs.preset("default")
    with pytest.raises(ValueError, match="cycle spacing must be between"):
        p.cycle.mapping.spacing_deg = -1
    assert p.cycle.mapping.spacing_deg == 8
    with pytest.raises(ValueError, match="unknown value 'sinc'"):
        p.cycle.mapping.profile = "sinc"
    with pytest.raises(AttributeError, match="no key 'spacing'"):
        p.cycle.spacing = 3
    with pytest.raises(ValueError, match="frobnicate: unknown key"):
        cs.Shading.from_json('{"frobnicate": 1}')
    with pytest.raises(ValueError, match="unknown preset 'fig9z'"):
        cs.preset("fig9z")
    with pytest.raises(ValueError, match="malformed JSON"):
        cs.Shading.from_json("{")
