"""The task learner on a world without buttons: a kitchen table with cups and a lamp.

`learning` knows nothing of MuJoCo, buttons or Leo: a world is {object id: {feature: value}}
and an action is (name, target). Here the teacher shows "tidy-up" twice: each dirty cup is
washed (its state goes dirty -> clean); the lamp is left alone. Leo then tidies a table it
has never seen, with more cups, in an order it chooses.

    python examples/learner_on_a_kitchen_table.py
"""

from learning import Action, TaskLearner


def cup(colour: str, state: str) -> dict[str, str]:
    return {"type": "cup", "color": colour, "state": state}


def wash(world: dict, target: str) -> dict:
    """The world after washing one cup."""
    return {**world, target: {**world[target], "state": "clean"}}


def demonstrate(learner: TaskLearner, world: dict, cups: list[str]) -> None:
    """One example of tidy-up: the teacher has Leo wash these cups, in this order."""
    learner.begin("tidy-up", world)
    for target in cups:
        after = wash(world, target)
        learner.record_action(Action("wash", target), world, after)
        world = after
    learner.end(world, "tidy-up")


def main() -> None:
    learner = TaskLearner()
    lamp = {"type": "lamp", "color": "white", "state": "off"}
    demonstrate(learner, {"c1": cup("blue", "dirty"), "c2": cup("red", "dirty"), "lamp": lamp},
                ["c1", "c2"])
    demonstrate(learner, {"c3": cup("green", "dirty"), "c4": cup("blue", "clean"),
                          "lamp": lamp}, ["c3"])
    hypothesis, confidence = learner.best("tidy-up")
    print(f"tidy-up: {hypothesis.executable} until {hypothesis.describe()['goal']}, "
          f"confidence {confidence:.2f}")

    world = {"a": cup("yellow", "dirty"), "b": cup("red", "clean"), "c": cup("white", "dirty"),
             "lamp": {**lamp, "state": "on"}}
    execution = learner.execute("tidy-up", world)
    while (action := execution.next(world)) is not None:
        print(f"Leo: {action.name} {action.target}")
        world = wash(world, action.target)
    print("cups:", {k: v["state"] for k, v in world.items() if v["type"] == "cup"})
    print("lamp:", world["lamp"]["state"])


if __name__ == "__main__":
    main()
