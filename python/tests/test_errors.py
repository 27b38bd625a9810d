"""Bad input raises ValueError / FileNotFoundError with the message `discoverage run` prints."""

import discoverage as dc
import pytest

from conftest import OFFICE, OFFICE_MAP, cli_error

CASES = [
    # (keywords of Simulation, flags of `discoverage run`)
    ({"range": -1}, ["--range", "-1"]),
    ({"speed": "fast"}, ["--speed", "fast"]),
    ({"strategy": "nosuch"}, ["--strategy", "nosuch"]),
    ({"dynamics": "hovercraft"}, ["--dynamics", "hovercraft"]),
    ({"theta": 0}, ["--theta", "0"]),
    ({"sigma": "often"}, ["--sigma", "often"]),
    ({"start": "1,2;x"}, ["--start", "1,2;x"]),
    ({"start": "0.05,0.05"}, ["--start", "0.05,0.05"]),  # inside the outer wall
    ({"robots": 0}, ["--robots", "0"]),
    ({"params": {"nosuch": 1}}, ["--param", "nosuch=1"]),
    ({"set": {"robots.unicycle.turn_rate": -2}}, ["--set", "robots.unicycle.turn_rate=-2"]),
    ({"set": {"limits.nosuch": 1}}, ["--set", "limits.nosuch=1"]),
]


@pytest.mark.parametrize("keywords,flags", CASES, ids=[" ".join(f) for _, f in CASES])
def test_bad_options_raise_the_clis_message(cli, keywords, flags, tmp_path):
    expected = cli_error(cli("run", OFFICE, *flags, "--out", tmp_path, check=False))
    # The CLI knows the built-in strategies; this process also those other tests registered.
    builtin = {"discoverage", "mindist", "coordinated", "discoverage-endgame"}
    registered = [s["name"] for s in dc.strategies() if s["name"] not in builtin]
    if "(available: " in expected and registered:
        end = expected.index(")", expected.index("(available: "))
        expected = expected[:end] + ", " + ", ".join(registered) + expected[end:]
    with pytest.raises(ValueError) as raised:
        dc.Simulation(str(OFFICE), **keywords)
    assert str(raised.value) == expected


def test_missing_files_raise_file_not_found(cli, tmp_path):
    missing = tmp_path / "nosuch.yaml"
    with pytest.raises(FileNotFoundError, match="file does not exist"):
        dc.load_scenario(missing)
    with pytest.raises(FileNotFoundError, match="nosuch.yaml: file does not exist"):
        dc.load_map(missing)
    with pytest.raises(FileNotFoundError):
        dc.Simulation(map=tmp_path / "nosuch.txt")


def test_a_broken_scenario_file_raises_the_clis_message(cli, tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text(f"map: {OFFICE_MAP}\nrobots:\n  range: [1, 2]\n")
    expected = cli_error(cli("run", bad, "--out", tmp_path / "out", check=False))
    with pytest.raises(ValueError) as raised:
        dc.Simulation(bad)
    assert str(raised.value) == expected
    with pytest.raises(ValueError) as raised:
        dc.load_scenario(bad)
    assert str(raised.value) == expected


def test_a_broken_map_raises_the_clis_message(cli, tmp_path):
    bad = tmp_path / "bad.txt"
    bad.write_text("this is not a map\n")
    expected = cli_error(cli("run", "--map", bad, "--out", tmp_path / "out", check=False))
    with pytest.raises(ValueError) as raised:
        dc.Simulation(map=bad)
    assert str(raised.value) == expected


def test_unknown_keywords_and_values_are_type_errors():
    with pytest.raises(TypeError, match="unknown option 'ranges'"):
        dc.Simulation(str(OFFICE), ranges=2)
    with pytest.raises(TypeError):
        dc.Simulation(str(OFFICE), range=object())


def test_scenario_set_rejects_and_keeps_the_value():
    s = dc.Scenario(str(OFFICE))
    with pytest.raises(ValueError, match="robots.range"):
        s.set("robots.range", -3)
    assert s.sensor_range == 2.0
    s.set("robots.range", 3.5)
    assert s.sensor_range == 3.5


def test_bad_arrays_raise_value_errors():
    import numpy as np
    with pytest.raises(ValueError, match="expected -1"):
        dc.Map.from_array(np.full((3, 3), 101, np.int16), 0.1)
    with pytest.raises(ValueError, match="resolution"):
        dc.Map.from_array(np.zeros((3, 3), np.int8), 0.0)
    with pytest.raises(ValueError, match="convention"):
        dc.Map.from_array(np.zeros((3, 3), np.int8), 0.1, convention="png")


def test_every_scenario_flag_of_run_is_a_keyword(cli, tmp_path):
    """Each `discoverage run` flag that sets a scenario key is a keyword setting the same key."""
    import re
    flags = re.findall(r"^\s+--([a-z-]+) \S+\s.*\[scenario key ([a-z_.]+)\]", cli("run", "--help").stdout, re.M)
    assert len(flags) >= 14
    for flag, key in flags:
        keyword = flag.replace("-", "_")
        expected = cli_error(cli("run", OFFICE, f"--{flag}", "%bad%", "--out", tmp_path, check=False))
        with pytest.raises(ValueError) as raised:
            dc.Simulation(str(OFFICE), **{keyword: "%bad%"})
        assert str(raised.value).startswith(f"--{flag}:"), (flag, str(raised.value))
        if "(available: " not in expected:
            assert str(raised.value) == expected


def test_a_run_over_the_memory_limit_is_refused_before_it_starts(cli, tmp_path):
    expected = cli_error(cli("run", OFFICE, "--memory-limit", "1K", "--out", tmp_path, check=False))
    with pytest.raises(ValueError) as raised:
        dc.Simulation(str(OFFICE), memory_limit="1K")
    message = str(raised.value)
    # The same refusal as the CLI's, with the keyword in place of the flag.
    assert message.startswith(expected.split("; raise the limit")[0]), (message, expected)
    assert "more than the memory limit 1.00 KiB; raise the limit with memory_limit='SIZE'" in message
    with pytest.raises(ValueError) as raised:  # a loaded Map is checked too
        dc.Simulation(map=dc.load_map(OFFICE_MAP), memory_limit="1K")
    assert "more than the memory limit 1.00 KiB" in str(raised.value)
    with pytest.raises(ValueError, match="memory_limit: expected a size such as 4G"):
        dc.Simulation(str(OFFICE), memory_limit="lots")
    assert dc.Simulation(str(OFFICE), memory_limit="1G").step()  # within the limit it runs


def test_a_batch_over_the_memory_limit_is_refused_before_it_runs(tmp_path):
    sweep = tmp_path / "sweep.yaml"
    sweep.write_text(f"maps: [{OFFICE_MAP}]\nstrategies: [mindist]\nteam_sizes: [1]\nstarts: 1\n")
    with pytest.raises(ValueError, match=r"office.txt: .*more than the memory limit 1.00 KiB; raise "
                                         r"the limit with memory_limit='SIZE'"):
        dc.batch(sweep, tmp_path / "out", memory_limit="1K", jobs=1)
    assert not (tmp_path / "out" / "runs.csv").exists()
