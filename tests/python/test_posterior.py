# SPDX-License-Identifier: BSD-3-Clause
"""The posterior from Python: its weights as a numpy view of the library's array (no copy),
its entropy, predictive law and update."""

import numpy as np
import pytest

import olfsearch


@pytest.fixture()
def episode():
    return olfsearch.Episode("max-likelihood", start=(0, 12), seed=4)


def test_the_weights_are_a_read_only_view_that_follows_the_updates(episode):
    posterior = episode.posterior
    weights = posterior.weights
    assert not weights.flags.owndata and not weights.flags.writeable
    lo, hi = posterior.box
    assert weights.shape == (hi[2] - lo[2] + 1, hi[1] - lo[1] + 1, hi[0] - lo[0] + 1)
    before = weights.copy()
    while not episode.step():
        if not np.array_equal(before, weights):
            break
    # The same array object, never fetched again, shows the weights after the update.
    assert not np.array_equal(before, weights)
    with pytest.raises(ValueError):
        weights[0, 0, 0] = 1.0


def test_the_probabilities_sum_to_one_and_give_the_entropy(episode):
    posterior = episode.posterior
    p = posterior.probabilities()
    assert abs(p.sum() - 1.0) < 1e-12
    assert np.allclose(p, posterior.weights * posterior.scale, rtol=0, atol=0)
    live = p[p > 0]
    assert posterior.entropy() == pytest.approx(-(live * np.log(live)).sum(), rel=1e-10)
    assert posterior.entropy_bits() == pytest.approx(posterior.entropy() / np.log(2), rel=1e-12)
    assert posterior.live_cells() == live.size


def test_the_map_site_holds_the_largest_mass(episode):
    posterior = episode.posterior
    p = posterior.probabilities()
    site = posterior.map_site()
    assert posterior.mass(site) == pytest.approx(p.max(), rel=1e-12)


def test_the_predictive_law_sums_to_one_and_updates_follow_bayes_rule():
    scenario = olfsearch.scenario(start=(0, 12))
    start = scenario.world.first_contact(seed=4)
    a, b = scenario.prior(start), scenario.prior(start)
    searcher = olfsearch.Site(0, 11)
    law = a.predictive(searcher)
    assert law["found"] + sum(law["outcome"]) == pytest.approx(1.0, abs=1e-12)
    assert law["found"] == pytest.approx(a.mass(searcher), rel=1e-12)
    # Bayes' rule commutes: two observations applied in either order give one posterior.
    first = (searcher, olfsearch.Observation.nothing())
    second = (olfsearch.Site(1, 10), olfsearch.Observation.lattice_hit(1))
    a.update(*first)
    a.update(*second)
    b.update(*second)
    b.update(*first)
    assert a.mass(searcher) == 0.0
    assert a.total() == pytest.approx(1.0, abs=1e-12)
    assert np.allclose(a.probabilities(), b.probabilities(), rtol=1e-12, atol=1e-300)


def test_a_contact_only_policy_has_no_posterior():
    assert olfsearch.Episode("cone", start=(0, 12)).posterior is None


def test_an_isotropic_posteriors_view_skips_the_zero_margins_of_its_rows():
    # The isotropic posterior stores each row with zero cells on either side (for the folded
    # look); the view shows the box's sites only, each the weight mass() reports.
    scenario = olfsearch.scenario("isotropic", dims=2, lam=1.0, intensity=2.0)
    episode = olfsearch.Episode("infotaxis", scenario, seed=3)
    for _ in range(5):
        if episode.step():
            break
    posterior = episode.posterior
    weights = posterior.weights
    lo, hi = posterior.box
    assert weights.shape == (1, hi[1] - lo[1] + 1, hi[0] - lo[0] + 1)
    assert weights.strides[1] > weights.shape[2] * weights.itemsize  # rows lie apart: margins
    for y in range(lo[1], hi[1] + 1):
        for x in range(lo[0], hi[0] + 1):
            assert weights[0, y - lo[1], x - lo[0]] * posterior.scale == posterior.mass((x, y, 0))
    assert abs(posterior.probabilities().sum() - 1.0) < 1e-12
