#include "eval/episode.hpp"

#include <algorithm>
#include <exception>
#include <memory>
#include <stdexcept>
#include <string>

#include "plume/random.hpp"

namespace olfsearch::eval {

namespace {

// Separates the policy's seed from the world's (an arbitrary odd constant).
constexpr std::uint64_t kPolicyStreamSalt = 0x5851f42d4c957f2dULL;

class EpisodeLoop {
 public:
  EpisodeLoop(const Scenario& scenario, policies::Policy& policy, EpisodeRecord& record,
              Trajectory* trajectory)
      : scenario_(scenario), world_(*scenario.world), policy_(policy), record_(record), trajectory_(trajectory) {}

  void run(std::uint64_t run_seed) {
    plume::Rng rng = plume::stream_for(run_seed, record_.index);
    const std::unique_ptr<plume::EpisodePlume> plume = world_.start_episode(rng);
    const plume::Start start = plume->first_contact(rng);
    const plume::Site source = start.source;

    std::optional<inference::Posterior> posterior;
    if (policy_.needs() == policies::BeliefNeed::posterior) {
      if (!scenario_.belief) {
        throw std::invalid_argument("policy '" + policy_.name() + "' needs a posterior, which world '" +
                                    world_.name() + "' does not offer");
      }
      posterior.emplace(scenario_.belief->prior(start));
    }
    policy_.reset({&world_, start.searcher, start.contact, policy_seed(run_seed, record_.index)});

    policies::Knowledge k;
    k.world = &world_;
    k.position = start.searcher;
    k.observation = start.contact;
    k.last_contact = {start.searcher, start.contact, 0};
    k.posterior = posterior ? &*posterior : nullptr;
    if (trajectory_) {
      trajectory_->source = source;
      trajectory_->points.clear();
      trajectory_->points.push_back({0, k.position, k.observation});
    }
    if (k.position == source) return finish(EpisodeStatus::found);

    const std::span<const plume::Move> moves = world_.moves();
    while (true) {
      const policies::Decision decision = policy_.act(k);
      if (decision.give_up) return finish(EpisodeStatus::gave_up);
      if (std::find(moves.begin(), moves.end(), decision.move) == moves.end()) {
        throw std::invalid_argument("policy '" + policy_.name() + "' chose the move " +
                                    plume::to_string(decision.move) + ", which world '" + world_.name() +
                                    "' does not allow");
      }
      k.position = world_.apply(k.position, decision.move);
      record_.steps = ++k.step;
      if (k.position == source) return arrive(k, EpisodeStatus::found);
      if (!world_.can_reach(source, k.position)) return arrive(k, EpisodeStatus::stranded);
      if (k.step >= scenario_.max_steps) return arrive(k, EpisodeStatus::step_limit);

      plume->advance(rng);
      k.observation = plume->observe(source, k.position, rng);
      if (posterior) posterior->update(k.position, k.observation);
      if (k.observation.is_hit()) {
        ++record_.hits;
        k.last_contact = {k.position, k.observation, k.step};
      }
      if (trajectory_) trajectory_->points.push_back({k.step, k.position, k.observation});
    }
  }

 private:
  void finish(EpisodeStatus status) { record_.status = status; }
  void arrive(const policies::Knowledge& k, EpisodeStatus status) {
    if (trajectory_) trajectory_->points.push_back({k.step, k.position, std::nullopt});
    finish(status);
  }

  const Scenario& scenario_;
  const plume::World& world_;
  policies::Policy& policy_;
  EpisodeRecord& record_;
  Trajectory* trajectory_;
};

}  // namespace

std::uint64_t episode_seed(std::uint64_t run_seed, std::uint64_t index) {
  // The seed stream_for() gives the engine (plume/random.hpp).
  return plume::mix64(run_seed ^ plume::mix64(index));
}

std::uint64_t policy_seed(std::uint64_t run_seed, std::uint64_t index) {
  return plume::mix64(episode_seed(run_seed, index) ^ kPolicyStreamSalt);
}

EpisodeRecord run_episode(const Scenario& scenario, policies::Policy& policy, std::uint64_t run_seed,
                          std::uint64_t index, Trajectory* trajectory) {
  EpisodeRecord record;
  record.index = index;
  record.seed = episode_seed(run_seed, index);
  try {
    scenario.validate();
    EpisodeLoop(scenario, policy, record, trajectory).run(run_seed);
  } catch (const std::exception& e) {
    record.status = EpisodeStatus::error;
    record.error = e.what();
  } catch (...) {
    record.status = EpisodeStatus::error;
    record.error = "an exception of unknown type";
  }
  return record;
}

}  // namespace olfsearch::eval
