"""`navplan ros` without ROS: the command exists, parses ROS arguments, and says how to install
ROS 2 in one line (exit 2) when rclpy is missing. Runs with or without the `ros` extra."""
import sys

from navplan.apps.cli import build_parser, main


def test_ros_args_go_to_ros():
    args = build_parser().parse_args(["ros", "--map", "floor.json", "--start", "O-0",
                                      "--ros-args", "-p", "decoder:=greedy", "-r",
                                      "__ns:=/robot1"])
    assert (args.map, args.start, args.model) == ("floor.json", "O-0", None)
    assert args.ros_args == ["-p", "decoder:=greedy", "-r", "__ns:=/robot1"]


def test_the_flags_are_the_node_parameters_with_their_ranges(capsys):
    import pytest
    from navplan.apps.ros.parameters import PARAMETERS
    args = build_parser().parse_args(["ros", "--alternatives", "2", "--publish-guesses",
                                      "--tf-base-frame", "base_link", "--beam", "4"])
    assert (args.alternatives, args.publish_guesses, args.tf_base_frame, args.beam) == \
        (2, True, "base_link", 4)
    assert {p.name for p in PARAMETERS} <= set(vars(args))
    with pytest.raises(SystemExit):
        build_parser().parse_args(["ros", "--alternatives", "99"])
    assert "alternatives must be between 1 and" in capsys.readouterr().err


def test_without_rclpy_one_line_says_how_to_install(monkeypatch, capsys):
    monkeypatch.setitem(sys.modules, "rclpy", None)   # makes `import rclpy` fail
    assert main(["ros", "--map", "floor.json"]) == 2
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0 and "rclpy is missing" in err and "pip install -e '.[ros]'" in err


def test_ros_args_ros_cannot_parse_are_one_line(capsys):
    import pytest
    pytest.importorskip("rclpy")
    assert main(["ros", "--map", "floor.json", "--ros-args", "-p", ":::"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") <= 1 and "--ros-args -p :::" in err and "parameter override" in err


def test_the_node_parameters_are_config_options():
    """Declared as config.option fields (NodeParameters), checked by config's one rule."""
    import dataclasses
    from navplan.apps.ros.parameters import PARAMETERS, NodeParameters
    from navplan.core.config import ALPHAS, field_problem
    assert [p.name for p in PARAMETERS] == [f.name for f in dataclasses.fields(NodeParameters)]
    assert field_problem(NodeParameters, "alternatives", 99) == "must be between 1 and 6"
    by_name = {p.name: p for p in PARAMETERS}
    assert by_name["alternatives"].problem(99) == \
        "parameter alternatives must be between 1 and 6, not 99"
    assert by_name["decoder"].problem("sampling").startswith("unknown decoder 'sampling'")
    assert by_name["start"].problem("") is None and by_name["map"].read_only
    from navplan.apps.ros.parameters import beam_parameters
    from navplan.decode.dispatch import DecodeSpec
    alpha = {p.name: p for p in beam_parameters(DecodeSpec("beam", alpha=1.0))}["alpha"]
    assert alpha.range == ALPHAS and alpha.problem(500.0) == \
        "parameter alpha must be >= 0 and <= 10, not 500.0"
