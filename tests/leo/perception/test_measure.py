"""The measurement of Leo's eyes on a few layouts (in full: python -m leo.perception.measure)."""

from leo.perception.measure import (
    POINTING_ERRORS,
    colour_layouts,
    generated_layouts,
    measure_layouts,
    table,
)


def test_generated_layouts_have_two_to_five_buttons_of_the_generators_palette() -> None:
    layouts = generated_layouts(12)
    assert {len(layout) for layout in layouts} <= {2, 3, 4, 5}
    assert {b.state for layout in layouts for b in layout} == {"ON", "OFF"}
    assert len({b.color for layout in colour_layouts(40) for b in layout}) == 7  # every colour


def test_a_few_layouts_seen_right_and_pointing_read_right_up_to_four_degrees() -> None:
    layouts = generated_layouts(3)
    results = measure_layouts(layouts, ["normal light", "LED 0.1"], pointing=True)
    normal = results["conditions"]["normal light"]
    assert normal["buttons"] == sum(len(layout) for layout in layouts)
    assert (normal["color"], normal["location"], normal["state"]) == (1.0, 1.0, 1.0)
    lit = sum(b.state == "ON" for layout in layouts for b in layout)
    dim = results["conditions"]["LED 0.1"]
    assert lit and dim["state"] < 1.0  # an LED at a tenth of its brightness is missed
    assert dim["color"] == 1.0 and dim["location"] == 1.0
    assert list(results["pointing"]) == list(POINTING_ERRORS)
    for error in range(5):
        assert results["pointing"][error]["right"] == 1.0, error
    lines = list(table(results))
    assert lines[2].startswith("| normal light | ")
    assert "| 100.0 % | 100.0 % | 100.0 % |" in lines[2]
