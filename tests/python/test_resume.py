# SPDX-License-Identifier: BSD-3-Clause
"""evaluate and compare run through the library's batch runner (run/batch_runner.hpp), as
the CLI does: checkpoint= resumes a run from the episodes a file holds, db= records it."""

import olfsearch

RUN = dict(start=(2, 20), episodes=400, seed=11)


def cut(path, out, episodes):
    """The checkpoint's header, its run's declaration and its first `episodes` records, as a
    killed run would leave it."""
    lines = path.read_text().splitlines(keepends=True)
    out.write_text("".join(lines[: 2 + episodes]))
    return len(lines)


def columns(report):
    return {name: list(values) for name, values in report["records"].items()}


def test_an_evaluation_resumed_from_a_partial_checkpoint_gives_the_uninterrupted_records(tmp_path):
    full = tmp_path / "full.ckpt"
    uninterrupted = olfsearch.evaluate("pruned:p_c=0.05", checkpoint=str(full), **RUN)
    assert cut(full, tmp_path / "part.ckpt", 150) == 2 + 400
    resumed = olfsearch.evaluate("pruned:p_c=0.05", checkpoint=str(tmp_path / "part.ckpt"), **RUN)
    assert columns(resumed) == columns(uninterrupted)
    assert resumed["search_time"] == uninterrupted["search_time"]
    # The episodes run now were appended: the file holds the whole run again.
    assert len((tmp_path / "part.ckpt").read_text().splitlines()) == 2 + 400
    assert columns(olfsearch.evaluate("pruned:p_c=0.05", **RUN)) == columns(uninterrupted)


def test_a_checkpoint_the_cli_wrote_resumes_from_python(tmp_path, cli):
    checkpoint = tmp_path / "cli.ckpt"
    cli("evaluate", "--policy", "cone", "--start", "2,20", "--episodes", 400, "--seed", 11,
        "--checkpoint", checkpoint)
    cut(checkpoint, checkpoint, 90)
    resumed = olfsearch.evaluate("cone", checkpoint=str(checkpoint), **RUN)
    assert columns(resumed) == columns(olfsearch.evaluate("cone", **RUN))


def test_a_checkpoint_of_another_run_is_refused(tmp_path):
    checkpoint = str(tmp_path / "other.ckpt")
    olfsearch.evaluate("cone", checkpoint=checkpoint, **RUN)
    try:
        olfsearch.evaluate("passive", checkpoint=checkpoint, **RUN)
    except RuntimeError as e:
        assert "other.ckpt" in str(e) or "checkpoint" in str(e), str(e)
    else:
        raise AssertionError("a checkpoint of another run was accepted")


def test_a_resumed_comparison_is_recorded_in_the_store_with_every_record(tmp_path):
    checkpoint = tmp_path / "cmp.ckpt"
    db = str(tmp_path / "results.sqlite")
    olfsearch.compare("passive,cone", checkpoint=str(checkpoint), **RUN)
    # Cut inside the first policy's run: the second is declared again when it begins.
    cut(checkpoint, checkpoint, 100)
    reports = olfsearch.compare("passive,cone", checkpoint=str(checkpoint), db=db, **RUN)
    store = olfsearch.ResultsStore(db)
    (experiment,) = store.experiments()
    assert experiment["command"] == "compare"
    assert experiment["policies"] == ["passive", "cone"]
    for run, report in zip(store.runs(experiment["id"]), reports):
        assert run["policy"] == report["policy_spec"]
        assert list(run["records"]["steps"]) == list(report["records"]["steps"])
        assert list(run["records"]["status"]) == list(report["records"]["status"])
    # Rerun from the finished checkpoint: every episode read back, the same experiment,
    # nothing recorded twice.
    again = olfsearch.compare("passive,cone", checkpoint=str(checkpoint), db=db, **RUN)
    assert [columns(r) for r in again] == [columns(r) for r in reports]
    assert len(store.experiments()) == 1


def test_a_scaling_study_resumed_from_a_partial_checkpoint_gives_the_uninterrupted_study(tmp_path):
    study = dict(y0=[10, 20], episodes=150, seed=4)
    full = tmp_path / "scaling.ckpt"
    uninterrupted = olfsearch.scaling("pruned:p_c=0.05", checkpoint=str(full), **study)
    cut(full, full, 60)  # inside the first y0's run
    db = str(tmp_path / "results.sqlite")
    resumed = olfsearch.scaling("pruned:p_c=0.05", checkpoint=str(full), db=db, **study)
    for a, b in zip(resumed["runs"], uninterrupted["runs"]):
        assert columns(a) == columns(b)
    assert resumed["fit"] == uninterrupted["fit"]
    (experiment,) = olfsearch.ResultsStore(db).experiments()
    assert experiment["command"] == "scaling"


def test_a_tuning_run_resumed_from_a_partial_checkpoint_ends_at_the_uninterrupted_point(tmp_path):
    search = dict(start=(0, 12), episodes=60, seed=2, max_evals=4, fresh_episodes=60)
    full = tmp_path / "tune.ckpt"
    uninterrupted = olfsearch.tune("pruned", ["p_c=0.005:0.2:log"], checkpoint=str(full), **search)
    lines = full.read_text().splitlines(keepends=True)
    full.write_text("".join(lines[: len(lines) // 2]))  # killed part-way through the evaluations
    db = str(tmp_path / "results.sqlite")
    resumed = olfsearch.tune("pruned", ["p_c=0.005:0.2:log"], checkpoint=str(full), db=db, **search)
    strip = lambda trace: [{k: v for k, v in p.items() if k != "wall_seconds"} for p in trace]
    assert strip(resumed["trace"]) == strip(uninterrupted["trace"])
    assert resumed["best"] == uninterrupted["best"]
    (experiment,) = olfsearch.ResultsStore(db).experiments()
    assert experiment["command"] == "tune"
