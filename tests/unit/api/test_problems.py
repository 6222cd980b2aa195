"""Problem details: one type per error class, the right status, diagnostics as extension members."""

from __future__ import annotations

from gmmgrasp import errors
from gmmgrasp.boundary.problems import (
    documented_types,
    problem_from_error,
    problem_from_validation,
    problem_type,
    status_for,
)


def _all_error_classes() -> list[type[errors.GmmGraspError]]:
    out: list[type[errors.GmmGraspError]] = []
    todo: list[type[errors.GmmGraspError]] = [errors.GmmGraspError]
    while todo:
        k = todo.pop()
        if not k.__name__.startswith("_"):
            out.append(k)
        todo.extend(k.__subclasses__())
    return out


def test_every_error_class_has_its_own_documented_type() -> None:
    classes = _all_error_classes()
    codes = [k.code for k in classes]
    assert len(codes) == len(set(codes)), f"two error classes share a code: {sorted(codes)}"
    table = documented_types()
    for k in classes:
        assert k.code in table
        assert 400 <= status_for(k) <= 599


def test_statuses_of_the_main_classes() -> None:
    assert status_for(errors.InvalidInputError) == 422
    assert status_for(errors.LimitExceededError) == 413
    assert status_for(errors.UnknownRobotError) == 404
    assert status_for(errors.ServiceBusyError) == 503
    assert status_for(errors.NoTableError) == 409


def test_limit_problem_names_the_bound() -> None:
    p = problem_from_error(errors.LimitExceededError("max_poses_per_request", 10, 11), instance="/x")
    assert p.status == 413
    assert p.type == problem_type("limit-exceeded")
    assert (p.bound, p.limit, p.got) == ("max_poses_per_request", 10, 11)
    assert "max_poses_per_request" in p.detail


def test_unknown_robot_problem_lists_valid_names() -> None:
    p = problem_from_error(errors.UnknownRobotError("nope", ["panda", "ur5"]))
    assert p.status == 404
    assert p.valid == ["panda", "ur5"]


def test_validation_problem_uses_json_pointers() -> None:
    p = problem_from_validation(
        [
            {
                "loc": ("poses", 3, "orientation", "w"),
                "msg": "Input should be a finite number",
                "type": "finite_number",
            }
        ]
    )
    assert p.status == 422
    assert p.errors is not None
    assert p.errors[0].pointer == "/poses/3/orientation/w"
    assert p.field == "/poses/3/orientation/w"
