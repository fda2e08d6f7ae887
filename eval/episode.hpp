#pragma once
// The episode loop (DESIGN §1, §4), written once for every world and policy. It reads
// like the reference loop of a POMDP simulator:
//
//   plume = world.start_episode(rng)                 the plume state this episode owns
//   start = plume.first_contact(rng)                 source, searcher r, contact
//   belief = scenario.belief->prior(start)           only if the policy needs a posterior
//   policy.reset(start)
//   loop:
//     decision = policy.act(knowledge)               knowledge holds this step's observation
//     give up                 -> gave_up
//     move not in world.moves() -> error
//     r = world.apply(r, move); ++steps
//     r == source             -> found
//     !world.can_reach(source, r) -> stranded
//     steps == max_steps      -> step_limit
//     plume.advance(rng); o = plume.observe(source, r, rng)   one time step per move
//     belief.update(r, o); remember the last hit
//
// A stateless world's plume is the world itself (plume::StatelessPlume), which draws
// nothing to start and nothing to advance, so its episodes are those of the world alone.
// Every draw of the world comes from stream_for(run_seed, index): episode i of a run is
// the same whatever the thread, rank or order. The policy's own draws (if any) come from
// EpisodeStart::seed, a separate value derived from the same pair, so that the world's
// stream is the same for every policy (common random numbers up to the first divergence).
// An exception inside the episode ends it with status error and its message.

#include <cstdint>
#include <optional>
#include <vector>

#include "eval/episode_record.hpp"
#include "eval/scenario.hpp"
#include "plume/observation.hpp"
#include "plume/site.hpp"
#include "policies/policy.hpp"

namespace olfsearch::eval {

// The seed of episode `index`'s stream, as stored in its record.
std::uint64_t episode_seed(std::uint64_t run_seed, std::uint64_t index);
// The seed handed to the policy for its own draws (EpisodeStart::seed).
std::uint64_t policy_seed(std::uint64_t run_seed, std::uint64_t index);

// A site the searcher stood on, in order; the observation is what it sensed there (the
// contact at step 0). The last point has none when the episode ended on arrival there
// (found, stranded, step_limit).
struct TrajectoryPoint {
  long step = 0;  // moves made before standing here
  plume::Site position;
  std::optional<plume::Observation> observation;
};

struct Trajectory {
  plume::Site source;
  std::vector<TrajectoryPoint> points;
};

// Runs episode `index` of a run seeded with `run_seed`; records every site visited into
// `trajectory` when it is not null (off on the hot path). Never throws for a failure
// inside the episode: that is the record's status.
EpisodeRecord run_episode(const Scenario& scenario, policies::Policy& policy, std::uint64_t run_seed,
                          std::uint64_t index, Trajectory* trajectory = nullptr);

}  // namespace olfsearch::eval
