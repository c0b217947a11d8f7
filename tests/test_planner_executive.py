"""The back-chaining executive and the dependency graph, on hand-made laws."""

from __future__ import annotations

import networkx as nx
import numpy as np
import pydot
import pytest

from learner.conjunction import Atom
from planner.dependency import dependency_graph, draw, layers, to_dot
from planner.errors import UnknownLaw
from planner.executive import Chaining, Executive
from tests.support import hand_law

MOTOR_SET = [(0.15, 0.0), (0.0, 0.3), (0.0, -0.3)]


law = hand_law


PUSH = law("object-position", "direction[robot-heading]", [Atom("min-distance", "<=", 0.2)], 0.15)
APPROACH = law(
    "min-distance",
    "down",
    [Atom("mean-index", "<=", 0.7), Atom("mean-index", ">=", -0.7)],
    drive=0.15,
)
LEFT = law("mean-index", "up", [Atom("mean-index", "<=", 1.1)], turn=-0.3)
RIGHT = law("mean-index", "down", [Atom("mean-index", ">=", -1.1)], turn=0.3)
LAWS = [PUSH, APPROACH, LEFT, RIGHT]


def executive(laws=LAWS, seed=0) -> Executive:
    return Executive(laws, MOTOR_SET, ("drive", "turn"), np.random.default_rng(seed))


def test_a_law_whose_context_holds_sends_its_own_command():
    decision = executive().decide(PUSH.id, {"min-distance": 0.19, "mean-index": 0.0})
    assert decision.command == (0.15, 0.0)
    assert decision.law == PUSH.id
    assert decision.chain == (PUSH.id,)
    assert decision.unmet is None


def test_an_unmet_atom_is_handed_down_the_chain():
    # too far, and the object off to the left: push -> approach -> turn so mean-index falls
    decision = executive().decide(PUSH.id, {"min-distance": 0.6, "mean-index": 0.9})
    assert decision.chain == (PUSH.id, APPROACH.id, RIGHT.id)
    assert decision.law == RIGHT.id
    assert decision.command == (0.0, 0.3)
    # far but ahead: the approach law drives
    decision = executive().decide(PUSH.id, {"min-distance": 0.6, "mean-index": 0.1})
    assert decision.chain == (PUSH.id, APPROACH.id)
    assert decision.command == (0.15, 0.0)


def test_a_missing_law_or_an_unseen_feature_gives_a_random_command():
    without_approach = executive([PUSH, LEFT, RIGHT])
    decision = without_approach.decide(PUSH.id, {"min-distance": 0.6, "mean-index": 0.0})
    assert decision.law is None
    assert decision.unmet == Atom("min-distance", "<=", 0.2)
    assert decision.command in MOTOR_SET
    # the object out of sight: its features are NaN and no law says which way to go
    decision = executive().decide(PUSH.id, {"min-distance": np.nan, "mean-index": np.nan})
    assert decision.law is None
    assert decision.chain == (PUSH.id,)


def test_random_commands_cover_the_motor_set_and_follow_the_generator():
    ex = executive([PUSH], seed=3)
    commands = [ex.decide(PUSH.id, {"min-distance": 1.0}).command for _ in range(60)]
    assert set(commands) == set(MOTOR_SET)
    again = executive([PUSH], seed=3)
    assert [again.decide(PUSH.id, {"min-distance": 1.0}).command for _ in range(60)] == commands


def test_a_cycle_ends_in_a_random_command():
    # a needs b <= 0 (met by b down); b down needs a >= 1 (met by a up, the target itself)
    a_up = law("a", "up", [Atom("b", "<=", 0.0)], drive=0.15)
    b_down = law("b", "down", [Atom("a", ">=", 1.0)], turn=0.3)
    decision = executive([a_up, b_down]).decide(a_up.id, {"a": 0.0, "b": 1.0})
    assert decision.chain == (a_up.id, b_down.id)
    assert decision.law is None
    assert decision.unmet == Atom("a", ">=", 1.0)


def test_an_unknown_target_is_named():
    with pytest.raises(UnknownLaw, match="'x:up'"):
        executive().decide("x:up", {})


def test_the_graph_links_each_atom_to_the_law_that_meets_it():
    graph = dependency_graph(LAWS)
    edges = {(s, t, str(a.op)) for s, t, a in graph.edges(data="atom")}
    assert edges == {
        (PUSH.id, APPROACH.id, "<="),
        (APPROACH.id, RIGHT.id, "<="),
        (APPROACH.id, LEFT.id, ">="),
        (LEFT.id, RIGHT.id, "<="),
        (RIGHT.id, LEFT.id, ">="),
    }
    layer = layers(graph)
    assert layer[PUSH.id] > layer[APPROACH.id] > layer[LEFT.id] == layer[RIGHT.id]


def test_the_dot_text_parses_back_with_every_law_and_edge():
    text = to_dot(dependency_graph(LAWS))
    (parsed,) = pydot.graph_from_dot_data(text)
    labels = {
        n.get_label().strip('"') for n in parsed.get_nodes() if n.get_name().startswith("law")
    }
    assert "object-position\\ndirection[robot-heading]" in labels
    assert len(labels) == len(LAWS)
    assert len(parsed.get_edges()) == 5
    again = nx.nx_pydot.from_pydot(parsed)
    assert again.number_of_edges() == 5


@pytest.mark.parametrize("suffix", [".svg", ".png"])
def test_drawing_writes_a_valid_picture(tmp_path, suffix):
    path = tmp_path / f"graph{suffix}"
    draw(dependency_graph(LAWS), path)
    data = path.read_bytes()
    if suffix == ".png":
        assert data.startswith(b"\x89PNG\r\n\x1a\n")
    else:
        assert b"<svg" in data[:2000]
        assert b"min-distance" in data  # labels stay text


def test_the_last_stretch_runs_a_law_past_its_own_bound_towards_the_goal():
    # the approach law is learned only where one step closes a significant change
    # (min-distance >= 0.25); the push law needs contact (<= 0.2). In between, the
    # approach law's drive still closes the gap, if by less than its eps
    approach = law(
        "min-distance",
        "down",
        [Atom("mean-index", "<=", 0.7), Atom("min-distance", ">=", 0.25)],
        drive=0.15,
    )
    laws = [PUSH, approach, LEFT, RIGHT]
    between = {"min-distance": 0.22, "mean-index": 0.0}
    plain = Executive(laws, MOTOR_SET, ("drive", "turn"), np.random.default_rng(0))
    assert plain.decide(PUSH.id, between).law is None  # stuck: a random command
    stretch = Executive(
        laws, MOTOR_SET, ("drive", "turn"), np.random.default_rng(0), Chaining(last_stretch=True)
    )
    decision = stretch.decide(PUSH.id, between)
    assert decision.chain == (PUSH.id, approach.id)
    assert decision.command == (0.15, 0.0)
    # only the bound on the side the law moves towards is passed: the others still hold it
    aside = stretch.decide(PUSH.id, {"min-distance": 0.22, "mean-index": 0.9})
    assert aside.chain == (PUSH.id, approach.id, RIGHT.id)
    # and a law run as the target itself keeps its whole context
    assert stretch.decide(approach.id, between).law is None


def test_memory_turns_back_to_an_object_that_slid_out_of_view():
    unseen = {"min-distance": np.nan, "mean-index": np.nan}
    last = {"min-distance": 0.6, "mean-index": 1.3}  # last seen far, off to the left
    plain = executive()
    assert plain.decide(PUSH.id, unseen, last).law is None  # the paper's: search at random
    remembering = Executive(
        LAWS, MOTOR_SET, ("drive", "turn"), np.random.default_rng(0), Chaining(memory=True)
    )
    decision = remembering.decide(PUSH.id, unseen, last)
    # push needs contact -> approach needs the object ahead -> the turn that lowers mean-index,
    # run though its own bound (mean-index >= -1.1) cannot be checked while the object is unseen
    assert decision.chain == (PUSH.id, APPROACH.id, RIGHT.id)
    assert decision.command == (0.0, 0.3)
    # last seen to the right: the other turn
    assert remembering.decide(PUSH.id, unseen, {**last, "mean-index": -1.3}).law == LEFT.id
    # nothing seen yet: nothing to remember
    assert remembering.decide(PUSH.id, unseen, {}).law is None


def test_memory_never_makes_the_target_run_on_what_it_cannot_see():
    remembering = Executive(
        LAWS, MOTOR_SET, ("drive", "turn"), np.random.default_rng(0), Chaining(memory=True)
    )
    last = {"min-distance": 0.19, "mean-index": 0.0}  # in contact when last seen
    decision = remembering.decide(PUSH.id, {"min-distance": np.nan, "mean-index": np.nan}, last)
    assert decision.law == APPROACH.id  # it drives on towards where the object was
    assert decision.law != PUSH.id  # but the push is not said to run


def test_the_stretch_passes_only_the_bound_a_law_has_gone_past():
    # a turning law learned inside the view by a margin (|mean-index| <= 1.1), called to
    # bring in an object at the very edge (1.3), has yet to reach its bound: not passed
    # (measured: passing it too lowered the push law's precision, docs/decisions.md)
    down = law(
        "mean-index",
        "down",
        [Atom("mean-index", ">=", -1.1), Atom("mean-index", "<=", 1.1)],
        turn=0.3,
    )
    laws = [PUSH, APPROACH, LEFT, down]
    stretch = Executive(
        laws, MOTOR_SET, ("drive", "turn"), np.random.default_rng(0), Chaining(last_stretch=True)
    )
    assert stretch.decide(PUSH.id, {"min-distance": 0.6, "mean-index": 1.3}).law is None
