#include "policies/voting.hpp"

#include <gtest/gtest.h>

#include "plume/lattice_world.hpp"
#include "inference/lattice_likelihood.hpp"
#include "tests/policies/isotropic_fixture.hpp"

namespace olfsearch::policies {
namespace {

using testing::isotropic_params;
using testing::isotropic_search;
using testing::posterior_sum;

TEST(Voting, GivesEachMoveTheMassOfTheHalfSpaceItStepsInto) {
  for (int dims : {1, 2, 3}) {
    const auto search = isotropic_search(isotropic_params(dims, 1.0, 11), 13, 5);
    VotingPolicy policy;
    policy.reset({search.world.get(), search.position, {}, 0});
    policy.act(testing::knowledge_of(search));
    const auto moves = search.world->moves();
    const plume::Site r = search.position;
    for (std::size_t i = 0; i < moves.size(); ++i) {
      const plume::Offset step = moves[i].offset();
      const double brute = posterior_sum(search.posterior, [&](plume::Site s) {
        const plume::Offset e = s - r;
        const long along = 1L * e.x * step.x + 1L * e.y * step.y + 1L * e.z * step.z;
        return along > 0 ? 1.0 : 0.0;
      });
      EXPECT_NEAR(policy.last_scores()[i], brute, 1e-13) << dims << "-D move " << i;
    }
  }
}

TEST(Voting, AgreesWithTheSourceBySourceDefinitionInTheIsotropicWorld) {
  const auto search = isotropic_search(isotropic_params(2, 1.0), 17, 8);
  VotingPolicy policy;
  policy.reset({search.world.get(), search.position, {}, 0});
  policy.act(testing::knowledge_of(search));
  const std::vector<double> reference = votes_by_source(*search.world, search.posterior, search.position);
  ASSERT_EQ(reference.size(), policy.last_scores().size());
  for (std::size_t i = 0; i < reference.size(); ++i) EXPECT_NEAR(policy.last_scores()[i], reference[i], 1e-13);
}

TEST(Voting, GivesNothingToAMoveIntoTheWall) {
  // 1-D, the searcher at cell 0: the move -x leaves it in place.
  const plume::IsotropicWorld world(isotropic_params(1, 2.0));
  auto likelihood = inference::make_isotropic_likelihood(world.params());
  const inference::Posterior p =
      inference::isotropic_prior(likelihood, world.params(), {0, 0, 0}, plume::Observation::hit_count(1));
  const std::vector<double> votes = votes_by_source(world, p, {0, 0, 0});
  EXPECT_EQ(votes[0], 0.0);
  EXPECT_NEAR(votes[1], 1.0, 1e-12);
}

TEST(Voting, OnTheLatticeCountsOnlySourcesTheSearcherCanStillReach) {
  const plume::PlumeParams params;
  const plume::LatticeWorld lattice(params, {0, 10});
  auto likelihood = inference::make_lattice_likelihood("gauss", params, 21);
  inference::Posterior p = inference::lattice_prior(likelihood, {0, 10}, plume::Observation::lattice_hit(0), 20);
  // Stand in the middle of the cone: the rows downwind of the searcher are out of reach.
  const plume::Site r{0, 4};
  const std::vector<double> votes = votes_by_source(lattice, p, r);
  const double reachable = posterior_sum(p, [&](plume::Site s) { return s.y <= r.y && s != r ? 1.0 : 0.0; });
  double most = 0.0;
  for (double v : votes) most = std::max(most, v);
  EXPECT_LE(most, reachable * (1 + 1e-12));
  EXPECT_GT(most, 0.0);
  // The stay (last lattice move) never brings a source nearer.
  EXPECT_EQ(votes.back(), 0.0);
  VotingPolicy policy;
  EXPECT_NO_THROW(policy.reset({&lattice, {0, 10}, plume::Observation::lattice_hit(0), 0}));
}

}  // namespace
}  // namespace olfsearch::policies
