from learning.representation.goal import (
    Goal,
    GoalBelief,
    GoalKind,
    combinations,
    common_goal_belief,
    infer_goal,
)

TOY_A = {"type": "toy", "location": "xyz", "label": "A", "color": "blue"}
TOY_B = {"type": "toy", "location": "uvw", "label": "B", "color": "green"}


def f(**features):
    return frozenset(features.items())


def test_paper_task_x_goal():
    """Section IV-B: toy A unchanged, toy B green -> red."""
    before = {"a": TOY_A, "b": TOY_B}
    after = {"a": TOY_A, "b": {**TOY_B, "color": "red"}}
    goal = infer_goal(before, after)
    assert goal.kind is GoalKind.STATE_CHANGE
    assert goal.beliefs == {
        GoalBelief(f(type="toy", location="uvw", label="B"), f(color="red"))
    }


def test_no_change_is_just_do_it_on_the_object_of_attention():
    world = {"a": TOY_A}
    goal = infer_goal(world, world, f(**TOY_A))
    assert goal == Goal.just_do_it(f(**TOY_A))
    assert goal.kind is GoalKind.JUST_DO_IT
    assert not goal.holds(world)
    assert not goal.holds_for_referents(world)


def test_belief_over_one_object_a_class_and_the_world():
    world = {
        "r": {"type": "button", "color": "red", "state": "ON"},
        "g": {"type": "button", "color": "green", "state": "OFF"},
    }
    red_on = GoalBelief(f(type="button", color="red"), f(state="ON"))
    any_on = GoalBelief(f(type="button"), f(state="ON"))
    all_on = GoalBelief(frozenset(), f(state="ON"))
    assert red_on.matches(world["r"]) and red_on.met_by(world["r"])
    assert not red_on.matches(world["g"])
    assert red_on.holds(world) and red_on.pending(world) == []
    assert not any_on.holds(world) and any_on.pending(world) == ["g"]
    assert all_on.pending(world) == ["g"]
    assert Goal.state_change([red_on]).holds(world)
    assert not Goal.state_change([red_on, any_on]).holds(world)


def test_belief_needs_an_object_meeting_its_criteria():
    blue_on = GoalBelief(f(color="blue"), f(state="ON"))
    assert not blue_on.holds({"r": {"color": "red", "state": "ON"}})


def test_holds_for_referents_follows_a_moved_object():
    seen = GoalBelief(f(type="button", color="red", location="left"), f(state="ON"))
    moved = {"g": {"type": "button", "color": "green", "location": "left", "state": "OFF"},
             "r": {"type": "button", "color": "red", "location": "middle", "state": "ON"}}
    goal = Goal.state_change([seen])
    assert not goal.holds(moved)
    assert not goal.holds_for_referents({"g": moved["g"]})
    moved["g"]["location"] = "right"
    assert goal.holds_for_referents(moved)


def test_common_goal_belief_keeps_shared_features_in_their_roles():
    red = GoalBelief(f(type="button", color="red", location="left"), f(state="ON"))
    green = GoalBelief(f(type="button", color="green", location="right"), f(state="ON"))
    assert common_goal_belief([red, green]) == GoalBelief(f(type="button"), f(state="ON"))
    swapped = GoalBelief(f(state="ON"), f(type="button"))
    assert common_goal_belief([red, swapped]) == GoalBelief(frozenset(), frozenset())


def test_combinations_leave_out_subsets_without_expectation():
    cgb = GoalBelief(f(type="button", color="red", location="left"), f(state="ON"))
    found = combinations(cgb)
    assert len(found) == 8  # 2^3 criteria subsets x 1 non-empty expectation subset
    assert found[0] == (cgb.criteria, cgb.expectation)
    assert all(expectation == f(state="ON") for _, expectation in found)
    assert (frozenset(), f(state="ON")) in found
    two = GoalBelief(f(type="button"), f(state="ON", color="red"))
    assert len(combinations(two)) == 2 * 3


def test_specificity_and_describe():
    belief = GoalBelief(f(type="button", color="red"), f(state="ON"))
    goal = Goal.state_change([belief])
    assert belief.specificity == 3 and goal.specificity == 3
    assert goal.describe() == {
        "kind": "state-change",
        "goal": {"color": "red", "state": "ON", "type": "button"},
        "expectation": {"state": "ON"},
    }
    other = GoalBelief(f(color="green"), f(state="OFF"))
    two = Goal.state_change([belief, other]).describe()
    assert two["goal"] == [{"color": "green", "state": "OFF"},
                           {"color": "red", "state": "ON", "type": "button"}]
