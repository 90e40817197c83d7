from learning import Action


def test_action_defaults_to_no_target_and_is_a_value():
    assert Action("look").target is None
    assert Action("press", "button0") == Action("press", "button0")
    assert len({Action("press", "button0"), Action("press", "button0"), Action("point", "b")}) == 2
