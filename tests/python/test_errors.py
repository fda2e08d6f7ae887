"""Errors reach Python as exceptions carrying the very line the CLI prints after
"olfsearch: error: "."""

import pytest

import olfsearch

PREFIX = "olfsearch: error: "


def cli_error(cli, *args):
    done = cli(*args, check=False)
    assert done.returncode == 2, done.stderr
    (line,) = done.stderr.strip().splitlines()
    assert line.startswith(PREFIX), line
    return line[len(PREFIX):]


@pytest.mark.parametrize("policy, options", [
    ("no-such-policy", {}),
    ("pruned:p_c=2", {}),
    ("pruned:gain=1", {}),
    ("pruned:p_c=x", {}),
    ("cone", {"likelihood": "poisson"}),
    ("cone", {"wind": "0.5,0.5,0.5"}),
    ("space-aware-infotaxis", {}),
])
def test_the_python_error_is_the_cli_error_line(cli, policy, options):
    args = ["evaluate", "--policy", policy, "--start", "0,10", "--episodes", "5"]
    for key, value in options.items():
        args += ["--" + key, value]
    expected = cli_error(cli, *args)
    with pytest.raises(ValueError) as error:
        olfsearch.evaluate(policy, start=(0, 10), episodes=5, **options)
    assert str(error.value) == expected


def test_an_unknown_tuning_algorithm_is_the_cli_error_line(cli):
    expected = cli_error(cli, "tune", "--policy", "pruned", "--param", "p_c=0.001:0.1", "--algorithm", "magic",
                         "--start", "0,10", "--episodes", "5")
    with pytest.raises(ValueError) as error:
        olfsearch.tune("pruned", ["p_c=0.001:0.1"], start=(0, 10), episodes=5, algorithm="magic")
    assert str(error.value) == expected


def test_an_unreadable_store_is_a_results_store_error_naming_the_file(tmp_path, cli):
    path = tmp_path / "missing.sqlite"
    expected = cli_error(cli, "report", "--db", path)
    with pytest.raises(olfsearch.ResultsStoreError) as error:
        olfsearch.ResultsStore(str(path))
    # The CLI names its option before the store's own message.
    assert expected == "--db: " + str(error.value)
    assert str(path) in str(error.value)
    assert isinstance(error.value, OSError)
